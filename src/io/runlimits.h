// SPDX-License-Identifier: MIT
#pragma once

#include "pipeline.h"

#include <QString>

#include <cstdint>
#include <string>

namespace pipestep {

// The memory this machine has, in bytes (0 when the system does not say).
uint64_t machineMemoryBytes();

// What is said when the system refuses memory part way through (std::bad_alloc): the run or
// export is given up, nothing half written, the earlier state kept.
inline const std::string notEnoughMemory =
    "there is not enough memory for this: the system refused to give more (try a smaller "
    "window, or close what else takes memory)";

// What this process may still allocate, and what says so: the least of the machine's memory,
// what an address-space or data limit (ulimit -v, ulimit -d) leaves and what a memory cgroup
// (a container's, a systemd slice's) leaves. 0 when nothing says.
struct MemoryLeft {
    uint64_t bytes = 0;
    std::string by; // "ulimit -v", "the memory cgroup", "" for the machine's memory
};
MemoryLeft memoryLeft();

// What a traced run may take unless the user says otherwise: a quarter of the machine's
// memory, so a run too large for it is refused before it starts rather than taking it all.
RunLimits defaultRunLimits();

// The same limits, never more than what the process has left once a snapshot's pictures of a
// window of `pixels` are set aside (about 11 bytes a pixel: the image, the heatmap and its
// copy on the way to a PNG).
void keepRoomForPictures(RunLimits& limits, uint64_t pixels);

// The limits with a trace limit given in MB ("--trace-limit MB", for the CLI and the window):
// false, with why, unless it is a whole number from 1 to 2^40.
bool readTraceLimit(const QString& megabytesText, RunLimits& limits, QString& error);

} // namespace pipestep
