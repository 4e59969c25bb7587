#include "zbufferreplay.h"

#include <algorithm>

namespace pipestep {

const FrameBuffer& ZBufferReplay::moveTo(const Trace& trace, size_t logPosition)
{
    logPosition = std::min(logPosition, trace.log.size());
    const size_t pixels = static_cast<size_t>(trace.width()) * trace.height();
    const bool here = m_trace == &trace && m_buffers.pixelCount() == pixels;

    // The latest checkpoint at or before the target; copying it costs about one write a pixel.
    const auto after = std::upper_bound(
        trace.checkpoints.begin(), trace.checkpoints.end(), logPosition,
        [](size_t position, const Checkpoint& c) { return position < c.logPosition; });
    const Checkpoint* checkpoint = after == trace.checkpoints.begin() ? nullptr : &*(after - 1);
    const size_t restartCost = pixels + logPosition - (checkpoint ? checkpoint->logPosition : 0);

    if (!(here && m_position <= logPosition && logPosition - m_position <= restartCost)) {
        if (checkpoint) {
            m_buffers = checkpoint->buffers;
            m_position = checkpoint->logPosition;
        } else {
            m_buffers.reset(trace.width(), trace.height(), trace.perPixelColour());
            m_position = 0;
        }
        m_trace = &trace;
    }

    trace.log.replay(m_buffers, m_position, logPosition);
    m_position = logPosition;
    return m_buffers;
}

} // namespace pipestep
