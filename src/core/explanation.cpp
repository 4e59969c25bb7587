#include "explanation.h"

#include "numbertext.h"
#include "shadingbreakdown.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <tuple>

namespace pipestep {

namespace {

std::string n4(double v)
{
    return fixedText(v, 4);
}

std::string vector4(glm::dvec3 v)
{
    std::string text("(");
    text.append(n4(v.x)).append(", ").append(n4(v.y)).append(", ").append(n4(v.z)).append(")");
    return text;
}

std::string escaped(const std::string& text)
{
    std::string out;
    for (const char c : text) {
        if (c == '<')
            out += "&lt;";
        else if (c == '>')
            out += "&gt;";
        else if (c == '&')
            out += "&amp;";
        else
            out += c;
    }
    return out;
}

// `_{c}` as a subscript in HTML, as `_c` in text; `**...**` bold in HTML, plain in text.
std::string subscripts(const std::string& text, bool html)
{
    std::string out;
    bool bold = false;
    for (size_t i = 0; i < text.size(); ++i) {
        if (text.compare(i, 2, "**") == 0) {
            if (html)
                out += bold ? "</b>" : "<b>";
            bold = !bold;
            ++i;
            continue;
        }
        if (text.compare(i, 2, "_{") == 0) {
            const size_t close = text.find('}', i);
            if (close != std::string::npos) {
                const std::string inner = text.substr(i + 2, close - i - 2);
                out += html ? "<sub>" + escaped(inner) + "</sub>" : "_" + inner;
                i = close;
                continue;
            }
        }
        out += html ? escaped(std::string(1, text[i])) : std::string(1, text[i]);
    }
    return out;
}

// cos_k = n^ . d^ written out, its value the Trace's.
std::string cosineLine(const Trace& trace, int polygon, int light)
{
    const glm::dvec3 n = trace.polygons[polygon].unitNormal();
    const glm::dvec3 d = trace.viewLights[light].direction;
    const std::string k = std::to_string(light + 1);
    std::string text = "cos_{" + k + "} = n^ . d^_{" + k + "} = ";
    for (int i = 0; i < 3; ++i) {
        // "+ -1" reads badly: the sign goes into the operator, a negative factor in brackets.
        if (i)
            text.append(n[i] < 0 ? " - " : " + ").append(n4(std::abs(n[i])));
        else
            text.append(n4(n[i]));
        text.append(" \u00d7 ").append(d[i] < 0 ? "(" + n4(d[i]) + ")" : n4(d[i]));
    }
    return text.append(" = **").append(n4(trace.cosine(polygon, light))).append("**");
}

// One paragraph more: a line of working.
void addLine(Explanation& e, std::string text, bool strong = false)
{
    ExplanationBlock block;
    block.paragraph = std::move(text);
    block.strong = strong;
    e.blocks.push_back(std::move(block));
}

ExplanationCell cell(std::string text)
{
    return {std::move(text), false, {}};
}

} // namespace

Explanation shadingExplanation(const Trace& trace, int polygon)
{
    const ShadingBreakdown b = shadingBreakdown(trace, polygon);
    Explanation e;
    ExplanationBlock lights;
    lights.headings = {"light", "d^ (after the view rotation)", "I (r, g, b)", "cos = n^ . d^",
                       "max(0, cos)"};
    for (size_t k = 0; k < b.lights.size(); ++k) {
        const LightTerm& t = b.lights[k];
        lights.rows.push_back({cell(std::to_string(k + 1)),
                               cell(vector4(trace.viewLights[k].direction)),
                               cell(vector4(t.intensity)),
                               cell(n4(t.cosine)),
                               {n4(t.lit), false, t.cosine < 0 ? "lit from behind" : ""}});
    }
    e.blocks.push_back(lights);
    for (size_t k = 0; k < b.lights.size(); ++k)
        addLine(e, cosineLine(trace, polygon, static_cast<int>(k)));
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
    row("\u00d7 R",
        [&](int c) { return cell(numberText(b.reflectance[c]) + "/255 = " + n4(b.fraction[c])); });
    row("= before the clamp", [&](int c) { return cell(n4(b.unclamped[c])); });
    row("O = min(1, \u00b7)", [&](int c) {
        return ExplanationCell{n4(b.colour[c]), true, b.clamped[c] ? "clamped" : ""};
    });
    e.blocks.push_back(sum);
    return e;
}

Explanation cosineExplanation(const Trace& trace, int polygon, int light)
{
    Explanation e;
    addLine(e, std::string("n^ = ")
                   .append(vector4(trace.polygons[polygon].unitNormal()))
                   .append(", d^_{")
                   .append(std::to_string(light + 1))
                   .append("} = ")
                   .append(vector4(trace.viewLights[light].direction))
                   .append(" (towards the light, after the view rotation)"));
    addLine(e, cosineLine(trace, polygon, light));
    return e;
}

Explanation vertexExplanation(const Trace& trace, int polygon, int vertex)
{
    const glm::dvec3 model = trace.scene->vertex(polygon, vertex);
    const glm::dvec3 screen = trace.screenVertex(polygon, vertex);
    const glm::dmat4& m = trace.combined;
    Explanation e;
    addLine(e,
            "Polygon " + std::to_string(polygon) + ", vertex " + std::to_string(vertex + 1) +
                ": M (x, y, z, 1)",
            true);
    addLine(e, "(x, y, z, 1) = (" + n4(model.x) + ", " + n4(model.y) + ", " + n4(model.z) + ", 1)");
    // "+ -4.3" reads badly: the sign goes into the operator, a negative factor in brackets.
    // (Appended piece by piece: GCC 12 warns, wrongly, about a chain of + on a literal.)
    auto term = [](double value) {
        return std::string(value < 0 ? " - " : " + ").append(n4(std::abs(value)));
    };
    auto factor = [](double value) {
        return value < 0 ? std::string("(").append(n4(value)).append(")") : n4(value);
    };
    const char* names[] = {"x'", "y'", "z'"};
    const char* times = " \u00d7 ";
    for (int r = 0; r < 3; ++r) {
        std::string text(names[r]);
        text.append(" = ").append(n4(m[0][r])).append(times).append(factor(model.x));
        text.append(" + ").append(n4(m[1][r])).append(times).append(factor(model.y));
        text.append(" + ").append(n4(m[2][r])).append(times).append(factor(model.z));
        text.append(term(m[3][r])).append(" = **").append(n4(screen[r])).append("**");
        addLine(e, text);
    }
    addLine(e, "w' = 1 (the last row is 0 0 0 1)");
    return e;
}

Explanation normalExplanation(const Trace& trace, int polygon)
{
    const PolygonRecord& record = trace.polygons[polygon];
    const glm::dvec3 v1 = trace.screenVertex(polygon, 0), v2 = trace.screenVertex(polygon, 1),
                     v3 = trace.screenVertex(polygon, 2);
    const glm::dvec3 a = v2 - v1, b = v3 - v2;
    const glm::dvec3& n = record.normal;
    Explanation e;
    addLine(e, std::string("a = v2 - v1 = ")
                   .append(vector4(a))
                   .append(", b = v3 - v2 = ")
                   .append(vector4(b)));
    addLine(e,
            std::string("n = a \u00d7 b = (a_{y} b_{z} - a_{z} b_{y}, a_{z} b_{x} - a_{x} b_{z}, "
                        "a_{x} b_{y} - a_{y} b_{x}) = ")
                .append(vector4(n)));
    addLine(e, std::string("n.z = a_{x} b_{y} - a_{y} b_{x} = ")
                   .append(n4(a.x))
                   .append(" \u00d7 ")
                   .append(n4(b.y))
                   .append(" - ")
                   .append(n4(a.y))
                   .append(" \u00d7 ")
                   .append(n4(b.x))
                   .append(" = ")
                   .append(n4(n.z)));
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
    const double centre = row.y + 0.5;
    addLine(e, "Scanline " + std::to_string(row.y) + ", centre y + 0.5 = " + n4(centre), true);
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
        text.append(" - ").append(n4(a.y)).append(") / (").append(n4(b.y)).append(" - ");
        text.append(n4(a.y)).append(") = ").append(n4(along)).append(", x = ").append(n4(a.x));
        text.append(" + t (").append(n4(b.x)).append(" - ").append(n4(a.x)).append(") = **");
        text.append(n4(x)).append("**, z = ").append(n4(a.z)).append(" + t (").append(n4(b.z));
        text.append(" - ").append(n4(a.z)).append(") = **").append(n4(z)).append("**");
        addLine(e, text);
    }
    const PixelSpan span = coveredPixels(row, trace.width());
    std::string covered = "xL = " + n4(row.xL) + ", xR = " + n4(row.xR) +
                          ": the centres with xL <= x + 0.5 < xR are ";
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

std::string explanationHtml(const Explanation& explanation)
{
    std::string html;
    for (const ExplanationBlock& block : explanation.blocks) {
        if (!block.isTable()) {
            const std::string text = subscripts(block.paragraph, true);
            html += block.strong ? "<p><b>" + text + "</b></p>" : "<p>" + text + "</p>";
            continue;
        }
        html += "<table cellspacing='0' cellpadding='3' border='1'><tr>";
        for (const std::string& heading : block.headings)
            html += "<th>" + subscripts(heading, true) + "</th>";
        html += "</tr>";
        for (const auto& cells : block.rows) {
            html += "<tr>";
            for (size_t i = 0; i < cells.size(); ++i) {
                const ExplanationCell& c = cells[i];
                std::string text = subscripts(c.text, true);
                if (c.result)
                    text = "<b>" + text + "</b>";
                if (!c.note.empty())
                    text += " (" + escaped(c.note) + ")";
                html += (i == 0 ? "<td>" : "<td align='right'>") + text + "</td>";
            }
            html += "</tr>";
        }
        html += "</table>";
    }
    return html;
}

std::string explanationText(const Explanation& explanation)
{
    std::string text;
    for (const ExplanationBlock& block : explanation.blocks) {
        if (!block.isTable()) {
            text += subscripts(block.paragraph, false) + "\n";
            continue;
        }
        // A row a line: its first cell, then the others under their headings.
        for (const auto& cells : block.rows) {
            std::string line;
            for (size_t i = 0; i < cells.size(); ++i) {
                const ExplanationCell& c = cells[i];
                if (i > 0)
                    line += i == 1 ? ": " : ", ";
                if (i > 0 && i < block.headings.size() && !block.headings[i].empty() &&
                    !block.headings[0].empty())
                    line += subscripts(block.headings[i], false) + " = ";
                line += subscripts(c.text, false);
                if (!c.note.empty())
                    line += " (" + c.note + ")";
            }
            text += line + "\n";
        }
    }
    return text;
}

} // namespace pipestep
