#pragma once

#include "edgelist.h"
#include "trace.h"

#include <string>
#include <vector>

namespace pipestep {

// One cell of a worked table: its text as written (a number to four decimals, a term
// "+ 1.0000 x 0.8000", a name), whether it is a result, and a note beside it ("clamped").
struct ExplanationCell {
    std::string text;
    bool result = false;
    std::string note;
};

// A paragraph (`_{...}` marks a subscript, as in O_{c}, `**...**` bold) or a table with its
// headings.
struct ExplanationBlock {
    std::string paragraph;
    bool strong = false;
    std::vector<std::string> headings;
    std::vector<std::vector<ExplanationCell>> rows;
    bool isTable() const { return !headings.empty(); }
};

// Something the debugger works out for the student, as terms and numbers taken from the
// Trace, never recomputed. Panels and handouts show it through explanationHtml, a prompt's
// working through explanationText.
struct Explanation {
    std::vector<ExplanationBlock> blocks;
};

// Stage 4a for a visible polygon: each light's cosine, then the Lambert sum per channel
// with the reflectance and the clamp.
Explanation shadingExplanation(const Trace& trace, int polygon);

// One light's cosine (light from 0) for a visible polygon: n^ . d^ written out.
Explanation cosineExplanation(const Trace& trace, int polygon, int light);

// A vertex of a polygon (from 0) through the combined matrix M, row by row, to its screen
// position: x' = m00 x + m01 y + m02 z + m03, and so on.
Explanation vertexExplanation(const Trace& trace, int polygon, int vertex);

// Stage 3 for a polygon: a = v2 - v1, b = v3 - v2, n = a x b and its z, |n| and the unit
// normal (none when degenerate), and the status the Cull stage gave it, with its reason.
Explanation normalExplanation(const Trace& trace, int polygon);

// Stages 4b and 4c for one row of a visible polygon: where the scanline's centre crosses
// each edge (x and z the row's own), and the pixel centres the half-open span covers.
Explanation rowExplanation(const Trace& trace, int polygon, const EdgeRow& row);

// The one renderer: HTML for the panels and handouts, plain text (a line a row) for prompts.
std::string explanationHtml(const Explanation& explanation);
std::string explanationText(const Explanation& explanation);

} // namespace pipestep
