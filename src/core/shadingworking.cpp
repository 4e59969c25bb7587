// SPDX-License-Identifier: MIT
// Stage 4a's working: the lights' cosines, the highlight's mirror vectors and the Lambert sum
// per channel, as the panels, the handouts and a prompt's working print it.
#include "explanationparts.h"
#include "shadingbreakdown.h"

#include <glm/geometric.hpp>

namespace pipestep {

using namespace explain;

namespace {

std::string cosineHeading(const RunRules& m)
{
    const bool rawN = !m.shade.unitNormal;
    const bool rawD = !m.light.unitLength;
    return std::string("cos = ") + (rawN ? "n" : "n^") + " . " + (rawD ? "d" : "d^");
}

// cos_k = n^ . d^ written out, its value the pipeline's.
std::string cosineTerms(glm::dvec3 n, glm::dvec3 d, int light, double cosine, const RunRules& m)
{
    const std::string k = std::to_string(light + 1);
    std::string text = "cos_{" + k + "} = " + (!m.shade.unitNormal ? "n" : "n^") + " . " +
                       (!m.light.unitLength ? "d" : "d^") + "_{" + k + "} = ";
    for (int i = 0; i < 3; ++i) {
        text.append(i ? signedTerm(n[i]) : n4(n[i])).append(" \u00d7 ").append(factor(d[i]));
    }
    return text.append(" = **").append(n4(cosine)).append("**");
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

// The lights' table: each one's direction, intensity and cosine (and, shiny, r . v).
ExplanationBlock lightsTable(const Trace& trace, const ShadingBreakdown& b)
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
    return lights;
}

// The colour's formula, as the run's rules make it, each mistake that changes it named.
void addColourFormula(Explanation& e, const ShadingBreakdown& b)
{
    const ShadeRule& rule = b.rule;
    const std::string light = std::string(rule.ambientTwice ? "2 a_{c}" : "a_{c}") +
                              " + \u03a3_{k} I_{kc} max(0, cos_{k})";
    std::string sum =
        b.clampFirst ? "min(1, " + light + ") \u00d7 R_{c}" : "(" + light + ") \u00d7 R_{c}";
    if (b.specular.on())
        sum += " + \u03a3_{k} k_{s} I_{kc} max(0, r_{k} . v)^{p}";
    std::string text =
        "O_{c} = " + (rule.clamped ? "min(1, " + sum + ")" : sum) + ", R_{c} = reflectance / 255";
    if (b.specular.on())
        text += ", k_{s} = " + numberText(b.specular.strength) +
                ", p = " + numberText(b.specular.exponent) + ", v = (0, 0, -1) towards the viewer";
    std::vector<std::string> mistakes;
    if (b.clampFirst)
        mistakes.push_back("the light clamped before the reflectance (clamp-before-reflectance)");
    if (rule.ambientTwice)
        mistakes.push_back("the ambient added twice (ambient-twice)");
    if (!rule.clamped)
        mistakes.push_back("no clamp at the end, so a colour above 1 wraps round in 8 bits "
                           "(no-clamp)");
    for (size_t k = 0; k < mistakes.size(); ++k)
        text += (k ? "; " : ": ") + mistakes[k];
    addLine(e, text, true);
}

// The sum worked per channel: a column per channel and a row per term, so the table stays
// narrow; then the 8 bits the convention writes.
ExplanationBlock sumTable(const Trace& trace, const ShadingBreakdown& b)
{
    const bool shiny = b.specular.on();
    ExplanationBlock sum;
    sum.headings = {"", "red", "green", "blue"};
    auto row = [&](const std::string& term, auto each) {
        std::vector<ExplanationCell> cells{cell(term)};
        for (int c = 0; c < 3; ++c)
            cells.push_back(each(c));
        sum.rows.push_back(cells);
    };
    row("ambient a", [&](int c) { return cell(n4(b.ambient[c])); });
    if (b.rule.ambientTwice)
        row("+ a again, the ambient-twice mistake",
            [&](int c) { return cell("+ " + n4(b.ambient[c])); });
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
    if (b.rule.clamped) {
        row("= before the clamp", [&](int c) { return cell(n4(b.unclamped[c])); });
        row("O = min(1, \u00b7)", [&](int c) {
            return ExplanationCell{n4(b.colour[c]), true, b.clamped[c] ? "clamped" : ""};
        });
    } else
        row("O, not clamped: the no-clamp mistake", [&](int c) {
            return ExplanationCell{n4(b.colour[c]), true, b.colour[c] > 1.0 ? "above 1" : ""};
        });
    // The image's 8 bits, as the convention in force writes them (wrapped round under no-clamp).
    const bool truncate = trace.settings.convention == Convention::Comp261;
    const std::string bits = truncate ? "(int) (255 O)" : "round(255 O)";
    row(b.rule.clamped ? "in 8 bits: " + bits + (truncate ? ", comp261" : "")
                       : "in 8 bits: " + bits + " mod 256",
        [&](int c) {
            return cell(std::to_string(b.rule.clamped ? colourByte(b.colour[c], truncate)
                                                      : wrappedByte(b.colour[c], truncate)));
        });
    return sum;
}

} // namespace

std::string explain::lightDirectionHeading(const RunRules& m)
{
    const std::string d = !m.light.unitLength ? "d (not unit length)" : "d^";
    const std::string reversed = m.light.towardsLight ? "" : ", turned round: light-reversed";
    if (!m.light.turnsWithView)
        return d + " (as the file gave it: light-not-rotated" + reversed + ")";
    if (m.light.movesWithFit)
        return d + " (after the view rotation, plus the fit's t: light-translated" + reversed + ")";
    return d + " (after the view rotation" + reversed + ")";
}

std::string explain::cosineLine(const Trace& trace, int polygon, int light)
{
    return cosineTerms(trace.polygons[polygon].shadingNormal(trace.rules.shade),
                       trace.viewLights[light].direction, light, trace.cosine(polygon, light),
                       trace.rules);
}

void explain::addShadingWorking(Explanation& e, const Trace& trace, glm::dvec3 n,
                                const ShadingBreakdown& b)
{
    const bool shiny = b.specular.on();
    e.blocks.push_back(lightsTable(trace, b));
    for (size_t k = 0; k < b.lights.size(); ++k) {
        const int light = static_cast<int>(k);
        addLine(e, cosineTerms(n, trace.viewLights[k].direction, light, b.lights[k].cosine,
                               trace.rules));
        if (shiny)
            mirrorLines(e, trace, n, light, b.lights[k]);
    }
    addColourFormula(e, b);
    e.blocks.push_back(sumTable(trace, b));
}

} // namespace pipestep
