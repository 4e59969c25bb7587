// SPDX-License-Identifier: MIT
#pragma once

#include "framebuffer.h"
#include "trace.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pipestep {

// Rebuilds the z-buffer as it was after the first N writes of a Trace's log: from where it
// stands when that is on the way, else from the nearest checkpoint before N.
//
// Once asked for ownedAt, it also keeps the pixels each polygon owns in the buffers, counted
// as the replay writes them; a checkpoint's counts are counted pixel by pixel the first time
// it is restored, and kept.
class ZBufferReplay {
public:
    // The z-buffer at that position: the trace's final one itself at the end (no copy), else
    // its own, replayed.
    const FrameBuffer& moveTo(const Trace& trace, size_t logPosition);
    const std::vector<uint32_t>& ownedAt(const Trace& trace, size_t logPosition);

private:
    const FrameBuffer& replayTo(const Trace& trace, size_t logPosition);
    void countAll();

    FrameBuffer m_buffers;
    const Trace* m_trace = nullptr;
    size_t m_position = 0;
    bool m_counting = false;
    std::vector<uint32_t> m_owned;                        // valid while m_counting
    std::vector<uint32_t> m_finalOwned;                   // the run's own counts, at its end
    std::vector<std::vector<uint32_t>> m_checkpointOwned; // by checkpoint, empty until counted
};

} // namespace pipestep
