// SPDX-License-Identifier: MIT
#include "runlimits.h"

#include "numbertext.h"

#include <QFile>

#include <algorithm>
#include <sys/resource.h>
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

namespace {

// A number of a file under /proc or /sys, or 0 ("max", absent, unreadable).
uint64_t numberIn(const char* path, const char* key = nullptr)
{
    QFile file(QString::fromLatin1(path));
    if (!file.open(QIODevice::ReadOnly))
        return 0;
    for (const QByteArray& line : file.readAll().split('\n')) {
        if (key && !line.startsWith(key))
            continue;
        const QByteArray value = key ? line.mid(qstrlen(key)).trimmed() : line.trimmed();
        bool ok = false;
        const qulonglong n = value.split(' ').value(0).toULongLong(&ok);
        const bool kilobytes = value.endsWith("kB");
        return ok ? (kilobytes ? n * 1024 : n) : 0;
    }
    return 0;
}

} // namespace

MemoryLeft memoryLeft()
{
    MemoryLeft left{machineMemoryBytes(), {}};
    const auto least = [&left](uint64_t bytes, const char* by) {
        if (bytes > 0 && (left.bytes == 0 || bytes < left.bytes))
            left = {bytes, by};
    };
    // What an address-space or data limit leaves of what the process holds already.
    rlimit limit{};
    const uint64_t mapped = numberIn("/proc/self/status", "VmSize:");
    if (::getrlimit(RLIMIT_AS, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        least(limit.rlim_cur > mapped ? limit.rlim_cur - mapped : 1, "ulimit -v");
    const uint64_t data = numberIn("/proc/self/status", "VmData:");
    if (::getrlimit(RLIMIT_DATA, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY)
        least(limit.rlim_cur > data ? limit.rlim_cur - data : 1, "ulimit -d");
    // A memory cgroup (version 2, else version 1): its limit less what it holds.
    uint64_t most = numberIn("/sys/fs/cgroup/memory.max");
    uint64_t used = numberIn("/sys/fs/cgroup/memory.current");
    if (most == 0) {
        most = numberIn("/sys/fs/cgroup/memory/memory.limit_in_bytes");
        used = numberIn("/sys/fs/cgroup/memory/memory.usage_in_bytes");
    }
    if (most > 0 && most < (uint64_t(1) << 60))
        least(most > used ? most - used : 1, "the memory cgroup");
    return left;
}

void keepRoomForPictures(RunLimits& limits, uint64_t pixels)
{
    const MemoryLeft left = memoryLeft();
    if (left.bytes == 0)
        return;
    const uint64_t pictures = pixels * 11 + (uint64_t(64) << 20);
    const uint64_t room = left.bytes > pictures ? left.bytes - pictures : 0;
    if (room < limits.maxTraceBytes) {
        limits.maxTraceBytes = std::max<uint64_t>(room, 1);
        limits.allowedBy = " (what " +
                           (left.by.empty() ? std::string("this machine's memory") : left.by) +
                           " leaves once the pictures are made)";
    }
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
