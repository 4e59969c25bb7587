// SPDX-License-Identifier: MIT
#pragma once

#include "edgelist.h"
#include "framebuffer.h"
#include "scene.h"
#include "settings.h"
#include "trace.h"

#include <atomic>
#include <cstdint>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace pipestep {

// Lets another thread follow a long run and stop it part way.
struct RunControl {
    std::atomic<bool> cancelled{false};
    std::atomic<int> polygonsDone{0};
};

// What a traced run may cost: a run whose trace would be larger is refused before any of it is
// made (the machine's memory is the caller's to know; core never asks the system).
struct RunLimits {
    uint64_t maxTraceBytes = std::numeric_limits<uint64_t>::max();
    std::string allowedBy; // where it comes from, for the refusal: " (what ulimit -v leaves...)"
};

enum class RunStatus { Done, Cancelled, Refused };

struct RunOutcome {
    RunStatus status = RunStatus::Done;
    std::string refusal; // why it was refused, in a sentence for the user

    bool done() const { return status == RunStatus::Done; }
};

// Runs the whole pipeline and records everything it does. Null when the run is refused (use
// the next form to hear why).
std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings);

// The same, with the outcome: why it was refused or cancelled (null then). The trace, once
// made, is never written again: whatever holds it holds it const.
std::shared_ptr<const Trace> run(std::shared_ptr<const Scene> scene, const Settings& settings,
                                 RunOutcome& outcome, RunControl* control = nullptr,
                                 const RunLimits& limits = {});

// The same, into a Trace whose storage is reused (benchmarks render many frames). Refused,
// before anything is drawn, when a setting is out of its limits, a vertex lands beyond what
// the arithmetic holds, or the trace would not fit the limits; cancelled through `control`.
// Unless done, the Trace is incomplete and must not be shown.
RunOutcome run(std::shared_ptr<const Scene> scene, const Settings& settings, Trace& trace,
               RunControl* control = nullptr, const RunLimits& limits = {});

// An untraced render: only the image and the z-buffer, plus the scratch space it reuses.
struct Frame {
    FrameBuffer buffers;
    std::vector<glm::dvec3> polygonColours;   // flat colour of each polygon, 0-1
    std::vector<glm::dvec3> screenVertices;   // scratch
    std::vector<glm::dvec3> vertexAttributes; // scratch: smooth shading's, per corner
    std::vector<EdgeRow> rows;                // scratch
    std::vector<double> cosines;              // scratch
    std::vector<double> reflections;          // scratch
};

// False, with nothing drawn, for the runs `run` refuses for their settings or vertices.
bool render(const Scene& scene, const Settings& settings, Frame& frame);

// The lights the pipeline uses: the settings' when given, else the scene's.
const std::vector<Light>& effectiveLights(const Scene& scene, const Settings& settings);

// How far from the origin a screen-space coordinate may land: a file's largest coordinate
// scaled by the largest factor. Beyond it a float depth, or a double's squares in the
// degenerate test, would no longer hold the numbers.
constexpr double maxScreenCoordinate = 1e21;

} // namespace pipestep
