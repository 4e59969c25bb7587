#pragma once

#include "framebuffer.h"
#include "trace.h"

#include <cstddef>

namespace pipestep {

// Rebuilds the z-buffer as it was after the first N writes of a Trace's log: from where it
// stands when that is on the way, else from the nearest checkpoint before N.
class ZBufferReplay {
public:
    const FrameBuffer& moveTo(const Trace& trace, size_t logPosition);
    const FrameBuffer& buffers() const { return m_buffers; }

private:
    FrameBuffer m_buffers;
    const Trace* m_trace = nullptr;
    size_t m_position = 0;
};

} // namespace pipestep
