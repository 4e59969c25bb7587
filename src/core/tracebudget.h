// SPDX-License-Identifier: MIT
#pragma once

#include "edgelist.h"
#include "runrules.h"
#include "scene.h"
#include "settings.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace pipestep {

struct RunLimits;

// A run's z-buffer writes and the most bytes its log takes for them.
struct LogSize {
    uint64_t writes = 0;
    uint64_t bytes = 0;
};

// What a traced run may take of the memory its limits allow. A trace too large for the limit
// is refused before it is made: the boxes of every 64th polygon (of all, in a small scene)
// estimate its writes at almost no cost; a run the estimate puts near the limit is counted
// exactly, and refused if it would not fit. While it runs, the log never grows past
// `logAllowed` either: an estimate that fell short stops it (see TraceRecord).
struct TraceBudget {
    uint64_t logAllowed = 0; // the log and the checkpoints get what the rest of the trace leaves
    LogSize estimate;        // the writes the boxes estimate
    uint64_t estimatedBytes = 0;
    std::string refusal; // not empty: the trace would not fit, in a sentence for the user
};

// `screenVertices` are the run's, after M; `rows` is scratch.
TraceBudget traceBudget(const Scene& scene, const Settings& settings, const RunRules& rules,
                        const std::vector<glm::dvec3>& screenVertices, const RunLimits& limits,
                        std::vector<EdgeRow>& rows);

// Why a run is refused whose trace is larger than the limit, with the size counted exactly.
std::string traceTooLarge(const Scene& scene, const Settings& settings, const RunRules& rules,
                          const std::vector<glm::dvec3>& screenVertices, const RunLimits& limits,
                          std::vector<EdgeRow>& rows);

// A size as a person reads it: "512 kB", "38 MB", "1.2 GB".
std::string byteText(uint64_t bytes);

} // namespace pipestep
