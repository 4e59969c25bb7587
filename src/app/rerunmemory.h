// SPDX-License-Identifier: MIT
#pragma once

namespace pipestep {

// Keeps the memory a run frees for the next one: a drag of the view re-runs many times a
// second, and every buffer of 1080p (the images, the replay's z-buffer, the trace's arrays)
// taken fresh from the system is first touched page by page, which costs more than the run.
// The C library then returns at most the freed memory above 128 MB of its heap at a time.
void keepFreedMemoryForReRuns();

} // namespace pipestep
