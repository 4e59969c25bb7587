// SPDX-License-Identifier: MIT
#include "runlimits.h"

#include "numbertext.h"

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

bool readTraceLimit(const QString& megabytesText, RunLimits& limits, QString& error)
{
    long long megabytes = 0;
    if (readWholeNumber(megabytesText.trimmed().toStdString(), megabytes) != NumberProblem::None ||
        megabytes < 1 || megabytes > 1LL << 40) {
        error = QStringLiteral("--trace-limit must be a whole number of MB, 1 or more, got '%1'")
                    .arg(megabytesText);
        return false;
    }
    limits.maxTraceBytes = static_cast<uint64_t>(megabytes) * 1000000u;
    return true;
}

} // namespace pipestep
