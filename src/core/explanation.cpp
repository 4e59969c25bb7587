// SPDX-License-Identifier: MIT
#include "explanation.h"

#include "explanationparts.h"
#include "shadingbreakdown.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <tuple>

namespace pipestep {

using namespace explain;

namespace {

// The lights' direction column: as the lecture has it, or as a mistaken run made it.
std::string lightDirectionHeading(const RunRules& m)
{
    std::string d = !m.light.unitLength ? "d (not unit length)" : "d^";
    if (!m.light.turnsWithView)
        return d + " (as the file gave it: light-not-rotated)";
    if (m.light.movesWithFit)
        return d + " (after the view rotation, plus the fit's t: light-translated)";
    return d + " (after the view rotation)";
}

std::string cosineHeading(const RunRules& m)
{
    const bool rawN = !m.shade.unitNormal;
    const bool rawD = !m.light.unitLength;
    return std::string("cos = ") + (rawN ? "n" : "n^") + " . " + (rawD ? "d" : "d^");
}

// cos_k = n^ . d^ written out, its value the pipeline's.
std::string cosineLine(glm::dvec3 n, glm::dvec3 d, int light, double cosine, const RunRules& m)
{
    const std::string k = std::to_string(light + 1);
    std::string text = "cos_{" + k + "} = " + (!m.shade.unitNormal ? "n" : "n^") + " . " +
                       (!m.light.unitLength ? "d" : "d^") + "_{" + k + "} = ";
    for (int i = 0; i < 3; ++i) {
        text.append(i ? signedTerm(n[i]) : n4(n[i])).append(" \u00d7 ").append(factor(d[i]));
    }
    return text.append(" = **").append(n4(cosine)).append("**");
}

std::string cosineLine(const Trace& trace, int polygon, int light)
{
    return cosineLine(trace.polygons[polygon].shadingNormal(trace.rules.shade),
                      trace.viewLights[light].direction, light, trace.cosine(polygon, light),
                      trace.rules);
}

// r_k = 2 (n^ . d^_k) n^ - d^_k and r_k . v written out, its values the pipeline's.
void mirrorLines(Explanation& e, const Trace& trace, glm::dvec3 n, int light, const LightTerm& t)
{
    const glm::dvec3 d = trace.viewLights[light].direction;
    const std::string k = std::to_string(light + 1);
    addLine(e, std::string("r_{")
                   .append(k)
                   .append("} = 2 (n^ . d^_{")
                   .append(k)
                   .append("}) n^ - d^_{")
                   .append(k)
                   .append("} = 2 \u00d7 ")
                   .append(factor(t.cosine))
                   .append(" \u00d7 ")
                   .append(vector4(n))
                   .append(" - ")
                   .append(vector4(d))
                   .append(" = ")
                   .append(vector4(t.mirror)));
    std::string towards = std::string("r_{") + k + "} . v = -r_{z} = **" + n4(t.rDotV) + "**";
    if (t.cosine <= 0.0)
        towards += ": the light is behind the surface (n^ . d^ <= 0), so no highlight";
    else
        towards += ", max(0, r . v)^{p} = " + n4(glm::max(0.0, t.rDotV)) + "^{" +
                   numberText(trace.settings.specular.exponent) + "} = " + n4(t.power);
    addLine(e, towards);
}

} // namespace

void explain::addShadingWorking(Explanation& e, const Trace& trace, glm::dvec3 n,
                                const ShadingBreakdown& b)
{
    ExplanationBlock lights;
    const bool shiny = b.specular.on();
    lights.headings = {"light", lightDirectionHeading(trace.rules), "I (r, g, b)",
                       cosineHeading(trace.rules), "max(0, cos)"};
    if (shiny)
        lights.headings.insert(lights.headings.end(), {"r . v", "max(0, r . v)^p"});
    for (size_t k = 0; k < b.lights.size(); ++k) {
        const LightTerm& t = b.lights[k];
        std::vector<ExplanationCell> cells{
            cell(std::to_string(k + 1)),
            cell(vector4(trace.viewLights[k].direction)),
            cell(vector4(t.intensity)),
            cell(n4(t.cosine)),
            {n4(t.lit), false, t.cosine < 0 ? "lit from behind" : ""}};
        if (shiny) {
            cells.push_back(cell(n4(t.rDotV)));
            cells.push_back({n4(t.power), false, t.cosine <= 0 ? "behind: none" : ""});
        }
        lights.rows.push_back(std::move(cells));
    }
    e.blocks.push_back(lights);
    for (size_t k = 0; k < b.lights.size(); ++k) {
        const int light = static_cast<int>(k);
        addLine(e, cosineLine(n, trace.viewLights[k].direction, light, b.lights[k].cosine,
                              trace.rules));
        if (shiny)
            mirrorLines(e, trace, n, light, b.lights[k]);
    }
    if (shiny)
        addLine(e,
                "O_{c} = min(1, (a_{c} + \u03a3_{k} I_{kc} max(0, cos_{k})) \u00d7 R_{c} + "
                "\u03a3_{k} k_{s} I_{kc} max(0, r_{k} . v)^{p}), R_{c} = reflectance / 255, "
                "k_{s} = " +
                    numberText(b.specular.strength) + ", p = " + numberText(b.specular.exponent) +
                    ", v = (0, 0, -1) towards the viewer",
                true);
    else if (b.clampFirst)
        addLine(e,
                "O_{c} = min(1, a_{c} + \u03a3_{k} I_{kc} max(0, cos_{k})) \u00d7 R_{c}, "
                "R_{c} = reflectance / 255: the light clamped before the reflectance "
                "(the clamp-before-reflectance mistake)",
                true);
    else
        addLine(e,
                "O_{c} = min(1, (a_{c} + \u03a3_{k} I_{kc} max(0, cos_{k})) \u00d7 R_{c}), "
                "R_{c} = reflectance / 255",
                true);
    // A column per channel and a row per term, so the table stays narrow.
    ExplanationBlock sum;
    sum.headings = {"", "red", "green", "blue"};
    auto row = [&](const std::string& term, auto each) {
        std::vector<ExplanationCell> cells{cell(term)};
        for (int c = 0; c < 3; ++c)
            cells.push_back(each(c));
        sum.rows.push_back(cells);
    };
    row("ambient a", [&](int c) { return cell(n4(b.ambient[c])); });
    for (size_t k = 0; k < b.lights.size(); ++k) {
        const LightTerm& t = b.lights[k];
        const std::string light = std::to_string(k + 1);
        row("+ I_{" + light + "} max(0, cos_{" + light + "})",
            [&](int c) { return cell("+ " + n4(t.intensity[c]) + " \u00d7 " + n4(t.lit)); });
    }
    row("= light", [&](int c) { return cell(n4(b.light[c])); });
    if (b.clampFirst)
        row("min(1, light), the clamp-before-reflectance mistake", [&](int c) {
            return ExplanationCell{n4(b.lightUsed[c]), false, b.light[c] > 1.0 ? "clamped" : ""};
        });
    row("\u00d7 R",
        [&](int c) { return cell(numberText(b.reflectance[c]) + "/255 = " + n4(b.fraction[c])); });
    if (shiny) {
        row("= diffuse", [&](int c) { return cell(n4(b.diffuse[c])); });
        for (size_t k = 0; k < b.lights.size(); ++k) {
            const LightTerm& t = b.lights[k];
            const std::string light = std::to_string(k + 1);
            row("+ k_{s} I_{" + light + "} max(0, r_{" + light + "} . v)^{p}", [&](int c) {
                return cell("+ " + n4(b.specular.strength) + " \u00d7 " + n4(t.intensity[c]) +
                            " \u00d7 " + n4(t.power));
            });
        }
    }
    row("= before the clamp", [&](int c) { return cell(n4(b.unclamped[c])); });
    row("O = min(1, \u00b7)", [&](int c) {
        return ExplanationCell{n4(b.colour[c]), true, b.clamped[c] ? "clamped" : ""};
    });
    // The image's 8 bits, as the convention in force writes them.
    const bool truncate = trace.settings.convention == Convention::Comp261;
    row(truncate ? "in 8 bits: (int) (255 O), comp261" : "in 8 bits: round(255 O)",
        [&](int c) { return cell(std::to_string(colourByte(b.colour[c], truncate))); });
    e.blocks.push_back(sum);
}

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
                .append(" (towards the light, ")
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
    addLine(e,
            std::string("n = a \u00d7 b = (a_{y} b_{z} - a_{z} b_{y}, a_{z} b_{x} - a_{x} b_{z}, "
                        "a_{x} b_{y} - a_{y} b_{x}) = ")
                .append(vector4(n)));
    std::string z("n.z = a_{x} b_{y} - a_{y} b_{x} = ");
    z.append(factor(a.x)).append(" \u00d7 ").append(factor(b.y)).append(" - ");
    z.append(factor(a.y)).append(" \u00d7 ").append(factor(b.x)).append(" = ").append(n4(n.z));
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
        text.append(n4(x)).append("**, z = ").append(n4(a.z)).append(" + t (").append(n4(b.z));
        text.append(" - ").append(factor(a.z)).append(") = **").append(n4(z)).append("**");
        addLine(e, text);
    }
    const PixelSpan span = coveredPixels(row, trace.width(), trace.rules.span);
    std::string covered = "xL = " + n4(row.xL) + ", xR = " + n4(row.xR) +
                          (whole ? ": the whole x with xL <= x < xR are "
                                 : ": the centres with xL <= x + 0.5 < xR are ");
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
