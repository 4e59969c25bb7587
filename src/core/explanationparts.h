// SPDX-License-Identifier: MIT
#pragma once

// The pieces the explanations are written with, shared by the files that build them: numbers
// to four decimals, as the slides write them, and a line or a matrix more.

#include "explanation.h"
#include "numbertext.h"
#include "shadingbreakdown.h"
#include "transforms.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <string>
#include <utility>

namespace pipestep::explain {

inline std::string n4(double v)
{
    return fixedText(v, 4);
}

inline std::string vector4(glm::dvec3 v)
{
    std::string text("(");
    text.append(n4(v.x)).append(", ").append(n4(v.y)).append(", ").append(n4(v.z)).append(")");
    return text;
}

// "+ -4.3" reads badly: in a sum the sign goes into the operator, a negative factor into
// brackets.
inline std::string signedTerm(double value)
{
    return std::string(value < 0 ? " - " : " + ").append(n4(std::abs(value)));
}

inline std::string factor(double value)
{
    return value < 0 ? std::string("(").append(n4(value)).append(")") : n4(value);
}

// One paragraph more: a line of working.
inline void addLine(Explanation& e, std::string text, bool strong = false)
{
    ExplanationBlock block;
    block.paragraph = std::move(text);
    block.strong = strong;
    e.blocks.push_back(std::move(block));
}

inline ExplanationCell cell(std::string text)
{
    return {std::move(text), false, {}};
}

// A 4x4 under its title, in maths form: row by row, translation in the last column.
inline void addMatrix(Explanation& e, std::string title, const glm::dmat4& m)
{
    addLine(e, std::move(title), true);
    ExplanationBlock block;
    block.matrix = true;
    for (int r = 0; r < 4; ++r) {
        block.rows.emplace_back();
        for (int c = 0; c < 4; ++c)
            block.rows.back().push_back(cell(n4(mathsEntry(m, r, c))));
    }
    e.blocks.push_back(std::move(block));
}

// Stage 4a's working for a unit normal n^ with its breakdown: the lights' table, each cosine
// (and r and r . v on shiny surfaces), the formula, then the sum per channel and the clamp.
// A polygon's n^ (explanation.cpp) or a pixel's under Phong shading (pixelshading.cpp).
void addShadingWorking(Explanation& e, const Trace& trace, glm::dvec3 n, const ShadingBreakdown& b);
// cos_k = n^ . d^ of a polygon written out, its value the pipeline's.
std::string cosineLine(const Trace& trace, int polygon, int light);
// The lights' direction column: as the lecture has it, or as a mistaken run made it.
std::string lightDirectionHeading(const RunRules& rules);

} // namespace pipestep::explain
