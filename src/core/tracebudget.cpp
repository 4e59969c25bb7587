// SPDX-License-Identifier: MIT
#include "tracebudget.h"

#include "cull.h"
#include "numbertext.h"
#include "pipeline.h"
#include "polygoncorners.h"
#include "tracerecord.h"

#include <algorithm>

namespace pipestep {

namespace {

// The most z-buffer writes a polygon can make and their log: its rows times the pixel centres
// across its box. Cheap, and never less than the edge lists will give.
LogSize mostWrites(PolygonCorners screen, int width, int height, bool smooth, const RunRules& rules)
{
    const SpanRule rule = rules.span;
    // (Whole-number samples can take a row or a column the centres do not.)
    const bool lastRow = rules.edgeList.lastRowDrawn || rules.edgeList.wholeNumbers;
    double minX = screen[0].x, maxX = minX, minY = screen[0].y, maxY = minY;
    for (int k = 1; k < screen.count; ++k) {
        const glm::dvec3& v = screen[k];
        minX = v.x < minX ? v.x : minX;
        maxX = v.x > maxX ? v.x : maxX;
        minY = v.y < minY ? v.y : minY;
        maxY = v.y > maxY ? v.y : maxY;
    }
    // (Every span rule but the centres' and the cut one can draw a pixel more at an end, the
    // last row drawn one row more.)
    const bool beyond = rule != SpanRule::Centres && rule != SpanRule::Cut;
    const int more = beyond || lastRow ? 1 : 0;
    const int columns = std::min(width, firstCentreAtOrAfter(maxX, width) + more) -
                        std::max(0, firstCentreAtOrAfter(minX, width) - more);
    const int rows = std::min(height, firstCentreAtOrAfter(maxY, height) + (lastRow ? 1 : 0)) -
                     std::max(0, firstCentreAtOrAfter(minY, height));
    if (columns <= 0 || rows <= 0)
        return {};
    const uint64_t writes = static_cast<uint64_t>(columns) * static_cast<uint64_t>(rows);
    const RowCounts box{writes, static_cast<uint64_t>(rows),
                        static_cast<uint64_t>(rows) * ((columns + 63) / 64)};
    return {writes, box.mostBytes(smooth)};
}

// How many z-buffer writes the visible polygons make exactly, and the most their log takes:
// their edge lists' spans, without drawing (asked for only when the cheap bound says a trace
// may not fit).
LogSize countWrites(const Scene& scene, const Settings& settings, const RunRules& rules,
                    const std::vector<glm::dvec3>& screenVertices, std::vector<EdgeRow>& rows)
{
    LogSize size;
    glm::dvec3 normal;
    for (const Polygon& polygon : scene.polygons) {
        const PolygonCorners screen = cornersOf(scene, screenVertices, polygon);
        if (classifyPolygon(screen, settings.width, settings.height, normal, rules.facing) !=
            PolygonStatus::Visible)
            continue;
        edgeList(screen, settings.height, rows, nullptr, rules.edgeList);
        const RowCounts counts = countRows(rows, settings.width, rules.span);
        size.writes += counts.writes;
        size.bytes += counts.mostBytes(settings.shading != Shading::Flat);
    }
    return size;
}

// What a trace takes besides its write log: per polygon and vertex, the final buffers and the
// checkpoints a run of that many writes takes (see Trace::checkpoints).
uint64_t traceBytesBesidesLog(const Scene& scene, const Settings& settings, uint64_t writes)
{
    const bool smooth = settings.shading != Shading::Flat;
    const uint64_t pixels = static_cast<uint64_t>(settings.width) * settings.height;
    const uint64_t perPixel = bufferBytesPerPixel(smooth);
    const uint64_t checkpoints = std::min<uint64_t>(
        Trace::kMaxCheckpoints, pixels ? writes / (Trace::kCheckpointWindows * pixels) : 0);
    const uint64_t lights = effectiveLights(scene, settings).size();
    const uint64_t perPolygon = sizeof(PolygonRecord) +
                                lights * sizeof(double) * (settings.specular.on() ? 2 : 1) +
                                3 * sizeof(size_t) + 2 * sizeof(int64_t);
    const uint64_t perVertex = sizeof(glm::dvec3) * (smooth ? 3 : 2);
    return (checkpoints + 1) * pixels * perPixel + scene.polygons.size() * perPolygon +
           scene.vertices.size() * perVertex +
           scene.indices.size() * (smooth ? sizeof(glm::dvec3) : 0);
}

uint64_t traceBytes(const Scene& scene, const Settings& settings, LogSize log)
{
    return log.bytes + traceBytesBesidesLog(scene, settings, log.writes);
}

} // namespace

std::string byteText(uint64_t bytes)
{
    const double b = static_cast<double>(bytes);
    if (b >= 1e9)
        return fixedText(b / 1e9, 1) + " GB";
    if (b >= 1e6)
        return fixedText(b / 1e6, 0) + " MB";
    return fixedText(b / 1e3, 0) + " kB";
}

TraceBudget traceBudget(const Scene& scene, const Settings& settings, const RunRules& rules,
                        const std::vector<glm::dvec3>& screenVertices, const RunLimits& limits,
                        std::vector<EdgeRow>& rows)
{
    TraceBudget budget;
    const size_t n = scene.polygons.size();
    const bool smooth = settings.shading != Shading::Flat;
    const uint64_t fixed = traceBytesBesidesLog(scene, settings, 0);
    budget.logAllowed = limits.maxTraceBytes > fixed ? limits.maxTraceBytes - fixed : 0;
    const size_t stride = n > 4096 ? 64 : 1;
    glm::dvec3 normal;
    for (size_t p = 0; p < n; p += stride) {
        const PolygonCorners screen = cornersOf(scene, screenVertices, scene.polygons[p]);
        // What is not drawn makes no writes: a closed mesh's far side halves the estimate.
        if (classifyPolygon(screen, settings.width, settings.height, normal, rules.facing) !=
            PolygonStatus::Visible)
            continue;
        const LogSize most = mostWrites(screen, settings.width, settings.height, smooth, rules);
        budget.estimate.writes += stride * most.writes;
        budget.estimate.bytes += stride * most.bytes;
    }
    budget.estimatedBytes = traceBytes(scene, settings, budget.estimate);
    if ((fixed > limits.maxTraceBytes || budget.estimatedBytes > limits.maxTraceBytes / 2) &&
        traceBytes(scene, settings, countWrites(scene, settings, rules, screenVertices, rows)) >
            limits.maxTraceBytes)
        budget.refusal = traceTooLarge(scene, settings, rules, screenVertices, limits, rows);
    return budget;
}

std::string traceTooLarge(const Scene& scene, const Settings& settings, const RunRules& rules,
                          const std::vector<glm::dvec3>& screenVertices, const RunLimits& limits,
                          std::vector<EdgeRow>& rows)
{
    const LogSize log = countWrites(scene, settings, rules, screenVertices, rows);
    return "the trace of this run would take up to " + byteText(traceBytes(scene, settings, log)) +
           " (" + std::to_string(log.writes) + " z-buffer writes), more than the " +
           byteText(limits.maxTraceBytes) + " allowed" + limits.allowedBy +
           ": try a smaller window, or fewer polygons covering each other";
}

} // namespace pipestep
