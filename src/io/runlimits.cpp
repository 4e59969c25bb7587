#include "runlimits.h"

#include <unistd.h>

namespace pipestep {

uint64_t machineMemoryBytes()
{
    const long pages = ::sysconf(_SC_PHYS_PAGES);
    const long pageSize = ::sysconf(_SC_PAGESIZE);
    if (pages <= 0 || pageSize <= 0)
        return 0;
    return static_cast<uint64_t>(pages) * static_cast<uint64_t>(pageSize);
}

RunLimits defaultRunLimits()
{
    RunLimits limits;
    if (const uint64_t memory = machineMemoryBytes())
        limits.maxTraceBytes = memory / 4;
    return limits;
}

} // namespace pipestep
