// SPDX-License-Identifier: MIT
#include "explanation.h"

#include "explanationparts.h"
#include "shadingbreakdown.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <tuple>

namespace pipestep {

using namespace explain;

Explanation shadingExplanation(const Trace& trace, int polygon)
{
    Explanation e;
    addShadingWorking(e, trace, trace.polygons[polygon].shadingNormal(trace.rules.shade),
                      shadingBreakdown(trace, polygon));
    return e;
}

Explanation smoothShadingExplanation(const Trace& trace, int polygon)
{
    Explanation e;
    const Shading shading = trace.settings.shading;
    if (shading == Shading::Flat)
        return e;
    addLine(e, shading == Shading::Gouraud
                   ? "Gouraud shading interpolates the colour at each vertex, worked out with the "
                     "vertex normal (the unit normals of the polygons that share the vertex, added "
                     "and made unit length):"
                   : "Phong shading interpolates the vertex normals and applies the formula at "
                     "every pixel. The vertex normals:");
    ExplanationBlock table;
    table.headings = {"vertex", "n^ at the vertex"};
    if (shading == Shading::Gouraud)
        table.headings.push_back("colour there");
    const Polygon& p = trace.scene->polygons[polygon];
    for (uint32_t k = 0; k < p.vertexCount; ++k) {
        const uint32_t vertex = trace.scene->vertexIndex(polygon, static_cast<int>(k));
        // (Appended, not "v" + ...: GCC 12 warns, wrongly, about a + on a literal.)
        std::vector<ExplanationCell> cells{cell(std::string("v").append(std::to_string(k + 1))),
                                           cell(vector4(trace.vertexNormals[vertex]))};
        if (shading == Shading::Gouraud)
            cells.push_back(cell(vector4(trace.cornerColours[p.firstIndex + k])));
        table.rows.push_back(std::move(cells));
    }
    e.blocks.push_back(std::move(table));
    return e;
}

Explanation cosineExplanation(const Trace& trace, int polygon, int light)
{
    Explanation e;
    const RunRules& m = trace.rules;
    addLine(e,
            std::string(!m.shade.unitNormal ? "n = " : "n^ = ")
                .append(vector4(trace.polygons[polygon].shadingNormal(m.shade)))
                .append(!m.light.unitLength ? ", d_{" : ", d^_{")
                .append(std::to_string(light + 1))
                .append("} = ")
                .append(vector4(trace.viewLights[light].direction))
                .append(m.light.towardsLight ? " (towards the light, " : " (away from the light, ")
                .append(lightDirectionHeading(m).substr(lightDirectionHeading(m).find('(') + 1)));
    addLine(e, cosineLine(trace, polygon, light));
    return e;
}

Explanation normalExplanation(const Trace& trace, int polygon)
{
    const PolygonRecord& record = trace.polygons[polygon];
    // The first three corners in turn that are not on one line: v1 v2 v3 nearly always.
    const int k = record.normalFrom;
    const glm::dvec3 v1 = trace.screenVertex(polygon, k), v2 = trace.screenVertex(polygon, k + 1),
                     v3 = trace.screenVertex(polygon, k + 2);
    const glm::dvec3 a = v2 - v1, b = v3 - v2;
    const glm::dvec3& n = record.normal;
    Explanation e;
    const auto name = [](int corner) {
        std::string text = "v";
        text += std::to_string(corner + 1);
        return text;
    };
    if (k > 0) {
        std::string line = "v1 to ";
        line += name(k + 1);
        line += " lie on one line, so n is taken from ";
        line += name(k);
        line += ", ";
        line += name(k + 1);
        line += " and ";
        line += name(k + 2);
        line += ", the first three corners in turn that do not:";
        addLine(e, line);
    }
    std::string line = "a = ";
    line += name(k + 1);
    line += " - ";
    line += name(k);
    line += " = ";
    line += vector4(a);
    line += ", b = ";
    line += name(k + 2);
    line += " - ";
    line += name(k + 1);
    line += " = ";
    line += vector4(b);
    addLine(e, line);
    // The normal-reversed mistake takes b x a, each component's products the other way round.
    const bool reversed = trace.rules.facing.reversed;
    addLine(e, std::string(reversed ? "n = b \u00d7 a (the normal-reversed mistake) = (a_{z} "
                                      "b_{y} - a_{y} b_{z}, a_{x} b_{z} - a_{z} b_{x}, a_{y} "
                                      "b_{x} - a_{x} b_{y}) = "
                                    : "n = a \u00d7 b = (a_{y} b_{z} - a_{z} b_{y}, a_{z} b_{x} "
                                      "- a_{x} b_{z}, a_{x} b_{y} - a_{y} b_{x}) = ")
                   .append(vector4(n)));
    std::string z(reversed ? "n.z = a_{y} b_{x} - a_{x} b_{y} = "
                           : "n.z = a_{x} b_{y} - a_{y} b_{x} = ");
    const double first[2] = {reversed ? a.y : a.x, reversed ? b.x : b.y};
    const double second[2] = {reversed ? a.x : a.y, reversed ? b.y : b.x};
    z.append(factor(first[0])).append(" \u00d7 ").append(factor(first[1])).append(" - ");
    z.append(factor(second[0]))
        .append(" \u00d7 ")
        .append(factor(second[1]))
        .append(" = ")
        .append(n4(n.z));
    addLine(e, z);
    if (record.status != PolygonStatus::Degenerate)
        addLine(e, std::string("|n| = ")
                       .append(n4(glm::length(n)))
                       .append(", n^ = n / |n| = ")
                       .append(vector4(record.unitNormal())));
    // The decision, as the Cull stage made it (n.z > 0 faces away).
    addLine(e, "**" + trace.statusReason(polygon) + "**");
    return e;
}

namespace {
// Which pixels of a row a span rule takes, in its own words.
std::string spanRuleText(SpanRule rule)
{
    switch (rule) {
    case SpanRule::Centres:
        break;
    case SpanRule::Rounded:
        return "round(xL) <= x <= round(xR), the rounded-spans mistake, the pixels";
    case SpanRule::Cut:
        return "ceil(xL) <= x < (int) xR, the truncated-spans mistake, the pixels";
    case SpanRule::Whole:
        return "the whole x with xL <= x < xR";
    case SpanRule::CentresThrough:
        return "the centres with xL <= x + 0.5 <= xR (last-column-drawn)";
    case SpanRule::WholeThrough:
        return "the whole x with xL <= x <= xR (last-column-drawn)";
    }
    return "the centres with xL <= x + 0.5 < xR";
}
} // namespace

Explanation rowExplanation(const Trace& trace, int polygon, const EdgeRow& row)
{
    Explanation e;
    const bool whole = trace.settings.convention == Convention::Comp261;
    const double centre = row.y + sampleOffset(trace.settings.convention);
    addLine(
        e,
        "Scanline " + std::to_string(row.y) +
            (whole ? ", sampled at y itself (the comp261 convention) = " : ", centre y + 0.5 = ") +
            n4(centre),
        true);
    if (row.endRow)
        addLine(e, "The row at y_{max} = " + n4(centre) +
                       ": the comp261 convention keeps it in the edge list, as the course's tests "
                       "ask for it, with the polygon's bottom from x = " +
                       n4(row.xL) + " to " + n4(row.xR) +
                       ", but does not draw it: the rows drawn are y_{min} <= y < y_{max}.");
    if (row.lastRow)
        addLine(e, "The row at y_{max}, drawn by the last-row-drawn mistake: no edge crosses "
                   "its centre; it holds the polygon's bottom, from x = " +
                       n4(row.xL) + " to " + n4(row.xR) +
                       ", and draws every pixel that bottom touches (x = floor(xL) to floor(xR)).");
    // Each crossing along its edge, a to b downwards: t = (y + 0.5 - a.y) / (b.y - a.y); x and
    // z are the row's own, as stage 4b found them.
    const int count = static_cast<int>(trace.scene->polygons[polygon].vertexCount);
    const std::tuple<const char*, int, double, double> sides[] = {
        {"left", row.leftEdge, row.xL, row.zL}, {"right", row.rightEdge, row.xR, row.zR}};
    for (const auto& [side, edge, x, z] : sides) {
        if (edge < 0)
            continue;
        glm::dvec3 a = trace.screenVertex(polygon, edge);
        glm::dvec3 b = trace.screenVertex(polygon, (edge + 1) % count);
        if (a.y > b.y)
            std::swap(a, b);
        const double along = (centre - a.y) / (b.y - a.y);
        std::string text(side);
        text.append(" edge v").append(std::to_string(edge + 1)).append(" - v");
        text.append(std::to_string((edge + 1) % count + 1)).append(", from ").append(vector4(a));
        text.append(" down to ").append(vector4(b)).append(": t = (").append(n4(centre));
        text.append(" - ").append(factor(a.y)).append(") / (").append(n4(b.y)).append(" - ");
        text.append(factor(a.y)).append(") = ").append(n4(along)).append(", x = ").append(n4(a.x));
        text.append(" + t (").append(n4(b.x)).append(" - ").append(factor(a.x)).append(") = **");
        if (trace.rules.edgeList.flatDepth) // the first vertex's z, not interpolated
            text.append(n4(x))
                .append("**, z = z_{1} = **")
                .append(n4(z))
                .append("** (flat-depth: the first vertex's depth for the whole polygon)");
        else {
            text.append(n4(x)).append("**, z = ").append(n4(a.z)).append(" + t (");
            text.append(n4(b.z)).append(" - ").append(factor(a.z)).append(") = **");
            text.append(n4(z)).append("**");
        }
        addLine(e, text);
    }
    const PixelSpan span = coveredPixels(row, trace.width(), trace.rules.span);
    std::string covered = "xL = " + n4(row.xL) + ", xR = " + n4(row.xR) + ": " +
                          spanRuleText(trace.rules.span) + " are ";
    if (span.count() > 0)
        covered.append("x = ")
            .append(std::to_string(span.first))
            .append(" to ")
            .append(std::to_string(span.end - 1))
            .append(", **")
            .append(std::to_string(span.count()))
            .append(span.count() == 1 ? " pixel**" : " pixels**");
    else
        covered.append("**none**");
    addLine(e, covered);
    return e;
}
Explanation inputExplanation(const Trace& trace)
{
    const Settings& s = trace.settings;
    Explanation e;
    addLine(e, std::to_string(trace.polygonCount()) +
                   (trace.polygonCount() == 1 ? " polygon" : " polygons") + "; the window is " +
                   std::to_string(s.width) + " x " + std::to_string(s.height) +
                   "; ambient a = " + vector4(s.ambient) + ".");
    // A mistaken run says so first, wherever it is explained.
    for (const MistakeInfo& info : mistakeTable())
        if (has(s.mistakes, info.mistake))
            addLine(e, std::string("A mistake on purpose, ") + info.name + ": " + info.wrote + ".",
                    true);
    ExplanationBlock lights;
    lights.headings = {"light", "d (towards the light, in the world)", "I (r, g, b)"};
    for (size_t k = 0; k < trace.lights.size(); ++k)
        lights.rows.push_back({cell(std::to_string(k + 1)),
                               cell(vector4(trace.lights[k].direction)),
                               cell(vector4(trace.lights[k].intensity))});
    if (!lights.rows.empty())
        e.blocks.push_back(std::move(lights));
    else
        addLine(e, "No lights: every polygon gets the ambient light only.");
    return e;
}

namespace {
Explanation cullTable(const Trace& trace, const std::vector<int>& polygons)
{
    Explanation e;
    addLine(e, std::to_string(trace.statusCount(PolygonStatus::Visible)) + " visible, " +
                   std::to_string(trace.statusCount(PolygonStatus::Culled)) + " culled, " +
                   std::to_string(trace.statusCount(PolygonStatus::Degenerate)) + " degenerate, " +
                   std::to_string(trace.statusCount(PolygonStatus::Clipped)) + " clipped.");
    ExplanationBlock table;
    table.headings = {"polygon", "n = (v2 - v1) \u00d7 (v3 - v2)", "decision"};
    for (const int p : polygons)
        if (p >= 0 && p < trace.polygonCount())
            table.rows.push_back({cell(std::to_string(p)), cell(vector4(trace.polygons[p].normal)),
                                  cell(trace.statusReason(p))});
    if (!table.rows.empty())
        e.blocks.push_back(std::move(table));
    return e;
}
} // namespace

Explanation cullExplanation(const Trace& trace, int shown)
{
    const int count = std::min(trace.polygonCount(), std::max(0, shown));
    std::vector<int> polygons(count);
    for (int p = 0; p < count; ++p)
        polygons[p] = p;
    Explanation e = cullTable(trace, polygons);
    if (count > 0 && count < trace.polygonCount())
        addLine(e, "... and " + std::to_string(trace.polygonCount() - count) + " more.");
    return e;
}

Explanation cullExplanation(const Trace& trace, const std::vector<int>& polygons)
{
    return cullTable(trace, polygons);
}

Explanation edgeListExplanation(const Trace& trace, const std::vector<EdgeRow>& rows, int currentY)
{
    Explanation e;
    ExplanationBlock table;
    table.headings = {"y", "xL", "zL", "xR", "zR", "pixels x"};
    for (const EdgeRow& row : rows) {
        const PixelSpan span = coveredPixels(row, trace.width(), trace.rules.span);
        std::vector<ExplanationCell> cells{
            cell(std::to_string(row.y)),
            cell(n4(row.xL)),
            cell(n4(row.zL)),
            cell(n4(row.xR)),
            cell(n4(row.zR)),
            cell(span.count() > 0
                     ? std::to_string(span.first) + " to " + std::to_string(span.end - 1)
                     : std::string("none"))};
        // The step's own row in bold.
        if (row.y == currentY)
            for (ExplanationCell& c : cells)
                c.result = true;
        table.rows.push_back(std::move(cells));
    }
    if (table.rows.empty())
        addLine(e, "No scanline centre lies inside the polygon within the window: no rows.");
    else
        e.blocks.push_back(std::move(table));
    return e;
}

std::string depthText(float depth)
{
    return std::isinf(depth) ? std::string(depth > 0 ? "+inf" : "-inf") : numberText(depth);
}

std::string depthTestResult(const PixelAttempt& attempt, bool shown, bool farthest)
{
    if (!attempt.passed)
        return "not written: " + depthText(attempt.depth) +
               (farthest ? " is not > " : " is not < ") + depthText(attempt.depthBefore);
    return shown ? "written, and shown" : "written, later covered";
}

std::string pixelSummary(const Trace& trace, const FrameBuffer& buffers,
                         const PixelHistory& history, int x, int y)
{
    const double offset = sampleOffset(trace.settings.convention);
    std::string text = "Pixel (" + std::to_string(x) + ", " + std::to_string(y) +
                       (offset > 0 ? "), centre (" : "), sampled at (") + numberText(x + offset) +
                       ", " + numberText(y + offset) + ").";
    if (history.attempts.empty())
        return text + " No polygon has covered it up to this step: depth " +
               depthText(history.rule.empty) + ", no owner (-1), background grey.";
    const size_t i = static_cast<size_t>(y) * trace.width() + x;
    const glm::dvec3 c = trace.pixelColour(buffers, i);
    text.append(" ").append(std::to_string(history.attempts.size()));
    text.append(" polygon(s) covered it up to this step; it shows polygon ");
    text.append(std::to_string(buffers.owner[i])).append(" at depth ");
    text.append(depthText(buffers.depth[i])).append(", colour (").append(fixedText(c.r, 3));
    text.append(", ").append(fixedText(c.g, 3)).append(", ").append(fixedText(c.b, 3)).append(").");
    return text;
}

Explanation depthTestExplanation(const Trace& trace, const FrameBuffer& buffers,
                                 const PixelHistory& history, int x, int y)
{
    Explanation e;
    addLine(e, pixelSummary(trace, buffers, history, x, y));
    if (history.attempts.empty())
        return e;
    if (history.rule.farthest)
        addLine(e, "A polygon writes the pixel when its z at the centre is farther: z > the "
                   "z-buffer's value (-inf at first), the depth-reversed mistake.");
    else
        addLine(e, "A polygon writes the pixel when its z at the centre is nearer: z < the "
                   "z-buffer's value (" +
                       depthText(history.rule.empty) +
                       (history.rule.empty == 0.0f ? " at first, the depth-starts-at-zero mistake)."
                                                   : " at first)."));
    ExplanationBlock table;
    table.headings = {"attempt", "polygon", "z at the centre", "z-buffer held", "depth test"};
    for (size_t k = 0; k < history.attempts.size(); ++k) {
        const PixelAttempt& a = history.attempts[k];
        const bool shown = static_cast<int>(k) == history.winner;
        table.rows.push_back({cell(std::to_string(k + 1)),
                              cell(std::to_string(a.polygon)),
                              cell(depthText(a.depth)),
                              cell(depthText(a.depthBefore)),
                              {depthTestResult(a, shown), shown, {}}});
    }
    e.blocks.push_back(std::move(table));
    return e;
}

} // namespace pipestep
