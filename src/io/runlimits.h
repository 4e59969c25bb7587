// SPDX-License-Identifier: MIT
#pragma once

#include "pipeline.h"

#include <QString>

#include <cstdint>

namespace pipestep {

// The memory this machine has, in bytes (0 when the system does not say).
uint64_t machineMemoryBytes();

// What a traced run may take unless the user says otherwise: a quarter of the machine's
// memory, so a run too large for it is refused before it starts rather than taking it all.
RunLimits defaultRunLimits();

// The limits with a trace limit given in MB ("--trace-limit MB", for the CLI and the window):
// false, with why, unless it is a whole number from 1 to 2^40.
bool readTraceLimit(const QString& megabytesText, RunLimits& limits, QString& error);

} // namespace pipestep
