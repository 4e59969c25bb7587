// SPDX-License-Identifier: MIT
#pragma once

#include "edgelist.h"
#include "step.h"
#include "trace.h"
#include "zbufferreplay.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace pipestep {

// One polygon's attempt to write a pixel.
struct PixelAttempt {
    int polygon = -1;
    float depth = 0.0f;       // z of this polygon at the pixel centre
    float depthBefore = 0.0f; // what the z-buffer held: it writes iff depth < depthBefore
    bool passed = false;
    glm::dvec3 colour{0.0}; // the colour it carried
};

// Every attempt to write one pixel, in order, up to a step; `winner` indexes the attempt that
// the pixel shows (-1 when none passed).
struct PixelHistory {
    std::vector<PixelAttempt> attempts;
    int winner = -1;
    ZBufferRule rule; // how the run's depth test went (the lecture's, or a mistaken one)
};

// A position in a Trace: one step index orders every (stage, polygon, scanline) of the run.
class Cursor {
public:
    explicit Cursor(std::shared_ptr<const Trace> trace);

    const Trace& trace() const { return *m_trace; }
    std::shared_ptr<const Trace> tracePointer() const { return m_trace; }
    int64_t index() const { return m_index; }
    int64_t stepCount() const { return m_trace->stepCount; }
    Step step() const { return stepAt(*m_trace, m_index); }
    bool atEnd() const { return m_index == stepCount() - 1; }

    void seek(int64_t index); // clamped to the run
    bool stepForward(Granularity granularity);
    bool stepBack(Granularity granularity);

    // What the pipeline knew at this step: a view of the step shows only that.
    bool hasTransformed() const { return transformedAt(m_index); }
    bool hasFitted() const { return fittedAt(m_index); }
    bool hasCulled() const { return culledAt(m_index); }
    bool hasShaded(int polygon) const { return shadedAt(*m_trace, m_index, polygon); }
    bool hasEdgeList(int polygon) const { return edgeListAt(*m_trace, m_index, polygon); }
    bool isFinished() const { return m_index == stepCount() - 1; }

    // Queries at this step.
    size_t logPosition() const { return logPositionAt(*m_trace, m_index); }
    // The z-buffer at this step: depth, owner and colour; valid until the cursor moves.
    const FrameBuffer& buffers() const;
    PixelHistory pixelHistory(int x, int y) const;
    uint32_t pixelsDrawnSoFar(int polygon) const
    {
        return pixelsDrawnAt(*m_trace, logPosition(), polygon);
    }
    // The writes of a polygon that passed the depth test among the log's first `logPosition`.
    static uint32_t pixelsDrawnAt(const Trace& trace, size_t logPosition, int polygon);
    // Per polygon, the pixels it owns in the z-buffer at this step; valid until the cursor moves.
    const std::vector<uint32_t>& pixelsOwned() const;
    // The polygon's edge list as stage 4b made it (the crossings; the smooth shadings'
    // attributes are left out, as nothing shows them).
    std::vector<EdgeRow> edgeList(int polygon) const;

    // What is known at a step, as pure functions of it: the operations' matrices, V and the
    // view-space vertices from the Transform step on; F, M and the screen vertices from Fit on;
    // every polygon's n, status and unit normal from Cull on; a polygon's cosines and colour
    // from its Shade step on, its rows from its Edge list step on.
    static bool transformedAt(int64_t index) { return index >= static_cast<int>(Stage::Transform); }
    static bool fittedAt(int64_t index) { return index >= static_cast<int>(Stage::Fit); }
    static bool culledAt(int64_t index) { return index >= static_cast<int>(Stage::Cull); }
    static bool shadedAt(const Trace& trace, int64_t index, int polygon);
    static bool edgeListAt(const Trace& trace, int64_t index, int polygon);

    // The timeline, as pure functions of a Trace.
    static Step stepAt(const Trace& trace, int64_t index);
    static int64_t indexOf(const Trace& trace, const Step& step); // -1 when not in the run
    static size_t logPositionAt(const Trace& trace, int64_t index);
    // The step at which polygons 0..count-1 are all drawn and no later one has begun: the end
    // of the last visible polygon before `count`, the cull stage if none, the image when all.
    static int64_t indexAfterPolygons(const Trace& trace, int count);
    // The step of another run that means the same as `step` did: the same stage of the same
    // polygon, the scanline kept within its rows; where the polygon is no longer drawn, the
    // state after every polygon before it.
    static int64_t nearestIndex(const Trace& trace, const Step& step);

private:
    std::shared_ptr<const Trace> m_trace;
    int64_t m_index = 0;
    // The z-buffer replayed from the trace when asked for, and kept for the next question: a
    // cache, so the cursor's queries are const though the first one at a step replays.
    mutable ZBufferReplay m_replay;
};

} // namespace pipestep
