// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace pipestep {

// Once, first thing in a program's main: a signal to stop (SIGINT, SIGTERM, SIGHUP) first
// removes what writes under way have staged, then ends the program as that signal does; and a
// file that passes the size limit (SIGXFSZ, `ulimit -f`) fails its write with EFBIG, reported
// like any other write error, instead of ending the program without a word.
void cleanUpOnStopSignals();

// A place a write stages its files in, removed by a stop signal while this lives.
class StagedForRemoval {
public:
    StagedForRemoval() = default;
    explicit StagedForRemoval(const QString& path);
    ~StagedForRemoval();
    StagedForRemoval(const StagedForRemoval&) = delete;
    StagedForRemoval& operator=(const StagedForRemoval&) = delete;

private:
    int m_id = 0;
};

// While one lives, a stop signal waits for it: files being moved into place are not left half
// moved (a journal finishes even that, but a finished commit is better).
class StopSignalsWait {
public:
    StopSignalsWait();
    ~StopSignalsWait();
    StopSignalsWait(const StopSignalsWait&) = delete;
    StopSignalsWait& operator=(const StopSignalsWait&) = delete;
};

} // namespace pipestep
