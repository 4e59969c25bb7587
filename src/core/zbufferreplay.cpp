#include "zbufferreplay.h"

#include <algorithm>

namespace pipestep {

const FrameBuffer& ZBufferReplay::moveTo(const Trace& trace, size_t logPosition)
{
    logPosition = std::min(logPosition, trace.writes.size());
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

    // Polygon by polygon, so each write's polygon comes from the offsets.
    const bool colour = !m_buffers.colour.empty();
    size_t i = m_position;
    for (int polygon = i < logPosition ? trace.writePolygon(i) : 0; i < logPosition; ++polygon) {
        const size_t end = std::min(logPosition, trace.writeOffsets[polygon + 1]);
        for (; i < end; ++i) {
            const DepthWrite& w = trace.writes[i];
            if (!w.passed)
                continue;
            m_buffers.depth[w.pixel] = w.depth;
            m_buffers.owner[w.pixel] = polygon;
            if (colour)
                m_buffers.colour[w.pixel] = trace.writeColours[i];
        }
    }
    m_position = logPosition;
    return m_buffers;
}

} // namespace pipestep
