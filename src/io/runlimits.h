#pragma once

#include "pipeline.h"

#include <cstdint>

namespace pipestep {

// The memory this machine has, in bytes (0 when the system does not say).
uint64_t machineMemoryBytes();

// What a traced run may take unless the user says otherwise: a quarter of the machine's
// memory, so a run too large for it is refused before it starts rather than taking it all.
RunLimits defaultRunLimits();

} // namespace pipestep
