// SPDX-License-Identifier: MIT
#include "zbufferreplay.h"

#include <algorithm>

namespace pipestep {

const FrameBuffer& ZBufferReplay::moveTo(const Trace& trace, size_t logPosition)
{
    // At the end the z-buffer is the run's own final one: no copy of a large window's.
    if (logPosition >= trace.log.size() && !m_counting &&
        trace.finalBuffers.pixelCount() ==
            static_cast<size_t>(trace.width()) * static_cast<size_t>(trace.height()))
        return trace.finalBuffers;
    return replayTo(trace, logPosition);
}

const FrameBuffer& ZBufferReplay::replayTo(const Trace& trace, size_t logPosition)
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
        if (m_trace != &trace)
            m_checkpointOwned.assign(trace.checkpoints.size(), {});
        m_trace = &trace;
        if (checkpoint) {
            m_buffers = checkpoint->buffers;
            m_position = checkpoint->logPosition;
            if (m_counting) {
                std::vector<uint32_t>& kept =
                    m_checkpointOwned[static_cast<size_t>(checkpoint - trace.checkpoints.data())];
                if (kept.empty()) {
                    countAll();
                    kept = m_owned;
                } else {
                    m_owned = kept;
                }
            }
        } else {
            m_buffers.reset(trace.width(), trace.height(), trace.perPixelColour(),
                            trace.rules.zBuffer);
            m_position = 0;
            if (m_counting)
                m_owned.assign(trace.polygons.size(), 0);
        }
    }

    trace.log.replay(m_buffers, m_position, logPosition, m_counting ? m_owned.data() : nullptr);
    m_position = logPosition;
    return m_buffers;
}

const std::vector<uint32_t>& ZBufferReplay::ownedAt(const Trace& trace, size_t logPosition)
{
    // At the end, what the run counted: no replay into a copy of the z-buffer.
    if (logPosition >= trace.log.size() && !m_counting) {
        m_finalOwned.resize(trace.polygons.size());
        for (size_t p = 0; p < trace.polygons.size(); ++p)
            m_finalOwned[p] = trace.polygons[p].pixelsFinal;
        return m_finalOwned;
    }
    if (!m_counting || m_trace != &trace) {
        replayTo(trace, logPosition);
        countAll();
        m_counting = true;
    }
    replayTo(trace, logPosition);
    return m_owned;
}

void ZBufferReplay::countAll()
{
    m_owned.assign(m_trace->polygons.size(), 0);
    for (const int32_t owner : m_buffers.owner)
        if (owner >= 0)
            ++m_owned[owner];
}

} // namespace pipestep
