// SPDX-License-Identifier: MIT
#pragma once

#include <atomic>
#include <cstddef>

namespace pipestep {

// Lets another thread follow a long load and stop it part way.
struct LoadControl {
    std::atomic<bool> cancelled{false};
    std::atomic<int> permille{0}; // how far, 0 to 1000
};

// Records that `done` of `total` of a part that runs from `from` to `to` per mille is done;
// false once the load is cancelled. Checked every few thousand lines, so it costs nothing.
inline bool carryOn(LoadControl* control, int from, int to, size_t done, size_t total)
{
    if (!control)
        return true;
    if (total > 0)
        control->permille =
            from + static_cast<int>((to - from) * static_cast<double>(done) / total);
    return !control->cancelled;
}

} // namespace pipestep
