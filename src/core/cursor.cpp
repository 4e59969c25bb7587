// SPDX-License-Identifier: MIT
#include "cursor.h"

#include <algorithm>
#include <limits>

namespace pipestep {

namespace {

constexpr int64_t cullIndex = 3; // Input, Transform, Fit, Cull come first

// The visible polygon (index into Trace::visiblePolygons) whose steps contain `index`, or -1.
int loopSlot(const Trace& trace, int64_t index)
{
    if (index <= cullIndex || index >= trace.stepCount - 1)
        return -1;
    const auto& first = trace.visibleFirstStep;
    return static_cast<int>(std::upper_bound(first.begin(), first.end(), index) - first.begin()) -
           1;
}

int64_t zBufferSteps(const Trace& trace, int slot)
{
    return std::max(1, trace.polygons[trace.visiblePolygons[slot]].rowCount);
}

// The last step of a visible polygon: its z-buffer complete.
int64_t polygonEnd(const Trace& trace, int slot)
{
    return trace.visibleFirstStep[slot] + 2 + zBufferSteps(trace, slot) - 1;
}

// A stage group: one step, except a polygon's z-buffer, which has one per scanline.
struct Group {
    int64_t first, last;
};

Group groupOf(const Trace& trace, int64_t index)
{
    const int slot = loopSlot(trace, index);
    if (slot < 0)
        return {index, index};
    const int64_t zFirst = trace.visibleFirstStep[slot] + 2;
    if (index < zFirst)
        return {index, index};
    return {zFirst, polygonEnd(trace, slot)};
}

} // namespace

Cursor::Cursor(std::shared_ptr<const Trace> trace) : m_trace(std::move(trace)) {}

namespace {
// The step index of a visible polygon's Shade step, or -1 when it is not drawn.
int64_t shadeStep(const Trace& trace, int polygon)
{
    const auto& visible = trace.visiblePolygons;
    const auto found = std::lower_bound(visible.begin(), visible.end(), polygon);
    if (found == visible.end() || *found != polygon)
        return -1;
    return trace.visibleFirstStep[found - visible.begin()];
}
} // namespace

bool Cursor::shadedAt(const Trace& trace, int64_t index, int polygon)
{
    const int64_t shade = shadeStep(trace, polygon);
    return shade >= 0 && index >= shade;
}

bool Cursor::edgeListAt(const Trace& trace, int64_t index, int polygon)
{
    const int64_t shade = shadeStep(trace, polygon);
    return shade >= 0 && index >= shade + 1;
}

void Cursor::seek(int64_t index)
{
    m_index = std::clamp<int64_t>(index, 0, stepCount() - 1);
}

bool Cursor::stepForward(Granularity granularity)
{
    const Trace& t = *m_trace;
    const int64_t last = stepCount() - 1;
    if (m_index >= last)
        return false;
    int64_t next = m_index + 1;
    if (granularity == Granularity::Stage) {
        const Group group = groupOf(t, m_index);
        next = m_index < group.last ? group.last : groupOf(t, m_index + 1).last;
    } else if (granularity == Granularity::Polygon && m_index >= cullIndex) {
        // Before the loop a polygon step is a stage step; in it, it finishes a polygon.
        const int slot = loopSlot(t, m_index);
        if (slot < 0)
            next = t.visiblePolygons.empty() ? last : polygonEnd(t, 0);
        else if (m_index < polygonEnd(t, slot))
            next = polygonEnd(t, slot);
        else if (slot + 1 < static_cast<int>(t.visiblePolygons.size()))
            next = polygonEnd(t, slot + 1);
        else
            next = last;
    }
    m_index = next;
    return true;
}

bool Cursor::stepBack(Granularity granularity)
{
    const Trace& t = *m_trace;
    if (m_index <= 0)
        return false;
    int64_t previous = m_index - 1;
    if (granularity == Granularity::Stage) {
        previous = groupOf(t, m_index).first - 1;
    } else if (granularity == Granularity::Polygon && m_index > cullIndex) {
        const int slot = m_index == stepCount() - 1 ? static_cast<int>(t.visiblePolygons.size())
                                                    : loopSlot(t, m_index);
        previous = slot == 0 ? cullIndex : polygonEnd(t, slot - 1);
    }
    m_index = std::max<int64_t>(0, previous);
    return true;
}

Step Cursor::stepAt(const Trace& trace, int64_t index)
{
    index = std::clamp<int64_t>(index, 0, trace.stepCount - 1);
    if (index == trace.stepCount - 1)
        return {Stage::Image};
    if (index <= cullIndex)
        return {static_cast<Stage>(index)};
    const int slot = loopSlot(trace, index);
    const int polygon = trace.visiblePolygons[slot];
    const int64_t local = index - trace.visibleFirstStep[slot];
    if (local == 0)
        return {Stage::Shade, polygon};
    if (local == 1)
        return {Stage::EdgeList, polygon};
    const PolygonRecord& record = trace.polygons[polygon];
    const int scanline = record.rowCount > 0 ? record.firstRow + static_cast<int>(local - 2) : -1;
    return {Stage::ZBuffer, polygon, scanline};
}

int64_t Cursor::indexOf(const Trace& trace, const Step& step)
{
    switch (step.stage) {
    case Stage::Input:
    case Stage::Transform:
    case Stage::Fit:
    case Stage::Cull:
        return static_cast<int64_t>(step.stage);
    case Stage::Image:
        return trace.stepCount - 1;
    default:
        break;
    }
    const auto& visible = trace.visiblePolygons;
    const auto found = std::lower_bound(visible.begin(), visible.end(), step.polygon);
    if (found == visible.end() || *found != step.polygon)
        return -1;
    const int slot = static_cast<int>(found - visible.begin());
    const int64_t first = trace.visibleFirstStep[slot];
    if (step.stage == Stage::Shade)
        return first;
    if (step.stage == Stage::EdgeList)
        return first + 1;
    const PolygonRecord& record = trace.polygons[step.polygon];
    if (step.scanline < 0)
        return polygonEnd(trace, slot); // the z-buffer stage of this polygon, complete
    if (step.scanline < record.firstRow || step.scanline >= record.firstRow + record.rowCount)
        return -1;
    return first + 2 + (step.scanline - record.firstRow);
}

int64_t Cursor::indexAfterPolygons(const Trace& trace, int count)
{
    if (count >= trace.polygonCount())
        return trace.stepCount - 1;
    const auto& visible = trace.visiblePolygons;
    const int slot =
        static_cast<int>(std::lower_bound(visible.begin(), visible.end(), count) - visible.begin());
    return slot == 0 ? cullIndex : polygonEnd(trace, slot - 1);
}

int64_t Cursor::nearestIndex(const Trace& trace, const Step& step)
{
    if (step.polygon < 0 || step.stage == Stage::Image)
        return indexOf(trace, {step.stage});
    if (step.polygon >= trace.polygonCount() ||
        trace.polygons[step.polygon].status != PolygonStatus::Visible)
        return indexAfterPolygons(trace, step.polygon);
    Step kept = step;
    const PolygonRecord& record = trace.polygons[step.polygon];
    if (kept.stage == Stage::ZBuffer && kept.scanline >= 0) {
        if (record.rowCount == 0)
            kept.scanline = -1;
        else
            kept.scanline =
                std::clamp(kept.scanline, record.firstRow, record.firstRow + record.rowCount - 1);
    }
    return indexOf(trace, kept);
}

size_t Cursor::logPositionAt(const Trace& trace, int64_t index)
{
    const Step s = stepAt(trace, index);
    if (s.stage == Stage::Image)
        return trace.log.size();
    if (s.polygon < 0)
        return 0;
    if (s.stage != Stage::ZBuffer)
        return trace.log.polygonBegin(s.polygon);
    if (s.scanline < 0)
        return trace.log.polygonEnd(s.polygon);
    // The polygon's writes go scanline by scanline: stop after the rows up to this one.
    return trace.log.endOfRow(s.polygon, s.scanline);
}

const FrameBuffer& Cursor::buffers() const
{
    return m_replay.moveTo(*m_trace, logPosition());
}

PixelHistory Cursor::pixelHistory(int x, int y) const
{
    PixelHistory history;
    const Trace& t = *m_trace;
    if (x < 0 || y < 0 || x >= t.width() || y >= t.height())
        return history;
    const uint32_t pixel = static_cast<uint32_t>(y) * t.width() + x;
    history.rule = t.rules.zBuffer;
    float depth = history.rule.empty;
    t.log.forEachAttempt(pixel, logPosition(), [&](size_t i, int polygon, const DepthWrite& w) {
        history.attempts.push_back(
            {polygon, w.depth, depth, w.passed,
             t.log.hasColours() ? glm::dvec3(t.log.colourAt(i)) : t.polygons[polygon].colour});
        if (w.passed) {
            history.winner = static_cast<int>(history.attempts.size()) - 1;
            depth = w.depth;
        }
    });
    return history;
}

uint32_t Cursor::pixelsDrawnAt(const Trace& t, size_t position, int polygon)
{
    if (position >= t.log.polygonEnd(polygon))
        return t.polygons[polygon].pixelsDrawn;
    return t.log.passedBefore(polygon, position);
}

const std::vector<uint32_t>& Cursor::pixelsOwned() const
{
    return m_replay.ownedAt(*m_trace, logPosition());
}

std::vector<EdgeRow> Cursor::edgeList(int polygon) const
{
    const Trace& t = *m_trace;
    std::vector<EdgeRow> rows;
    const PolygonCorners screen{t.screenVertices.data(),
                                &t.scene->indices[t.scene->polygons[polygon].firstIndex],
                                t.polygonVertexCount(polygon)};
    pipestep::edgeList(screen, t.height(), rows, nullptr, t.rules.edgeList);
    return rows;
}

} // namespace pipestep
