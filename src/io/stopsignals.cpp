// SPDX-License-Identifier: MIT
#include "stopsignals.h"

#include "pathkind.h"

#include <csignal>
#include <fcntl.h>
#include <map>
#include <mutex>
#include <thread>
#include <unistd.h>

namespace pipestep {

namespace {

// The process's own: which staging places exist is a fact about the process, not about a run,
// and a signal handler can reach nothing else.
struct Staged {
    std::recursive_mutex lock; // a commit holds it, and unregisters its staging while it does
    std::map<int, QString> places;
    int next = 1;
};
Staged& staged()
{
    static Staged s;
    return s;
}

int signalPipe[2] = {-1, -1};

// All a handler may do safely: say which signal came. The thread below does the rest.
void onStopSignal(int signal)
{
    const unsigned char which = static_cast<unsigned char>(signal);
    [[maybe_unused]] const ssize_t n = ::write(signalPipe[1], &which, 1);
}

void removeStagedAndStop()
{
    unsigned char which = 0;
    while (::read(signalPipe[0], &which, 1) != 1) {
    }
    Staged& s = staged();
    s.lock.lock(); // held to the end: no commit starts, none is cut short
    for (const auto& [id, place] : s.places) {
        // Renamed first: a file the program is making in it now fails to appear, instead of
        // appearing after the folder was emptied.
        const QString away = place + "-stopping";
        if (::rename(nativePath(place).constData(), nativePath(away).constData()) == 0)
            removeWithoutFollowing(away);
        else
            removeWithoutFollowing(place);
    }
    std::signal(which, SIG_DFL);
    std::raise(which); // ends the program as the signal would have, for the shell to see
    ::_exit(128 + which);
}

} // namespace

void cleanUpOnStopSignals()
{
    std::signal(SIGXFSZ, SIG_IGN);
    if (signalPipe[0] >= 0 || ::pipe2(signalPipe, O_CLOEXEC) != 0)
        return;
    std::thread(removeStagedAndStop).detach();
    struct sigaction action {};
    action.sa_handler = onStopSignal;
    sigemptyset(&action.sa_mask);
    for (const int signal : {SIGINT, SIGTERM, SIGHUP})
        ::sigaction(signal, &action, nullptr);
}

StagedForRemoval::StagedForRemoval(const QString& path)
{
    Staged& s = staged();
    const std::lock_guard<std::recursive_mutex> hold(s.lock);
    m_id = s.next++;
    s.places[m_id] = path;
}

StagedForRemoval::~StagedForRemoval()
{
    if (m_id == 0)
        return;
    Staged& s = staged();
    const std::lock_guard<std::recursive_mutex> hold(s.lock);
    s.places.erase(m_id);
}

StopSignalsWait::StopSignalsWait()
{
    staged().lock.lock();
}

StopSignalsWait::~StopSignalsWait()
{
    staged().lock.unlock();
}

} // namespace pipestep
