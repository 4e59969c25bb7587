// SPDX-License-Identifier: MIT
#pragma once

#include "cursor.h"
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

// A paragraph (`_{...}` marks a subscript, as in O_{c}, `^{...}` a superscript, `**...**` bold), a
// table with its headings, or a 4x4 matrix (rows of numbers, no headings).
struct ExplanationBlock {
    std::string paragraph;
    bool strong = false;
    std::vector<std::string> headings;
    std::vector<std::vector<ExplanationCell>> rows;
    bool matrix = false;
    bool isTable() const { return !headings.empty() || matrix; }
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

// Gouraud and Phong: each vertex's normal, and for Gouraud the colour worked out there.
// Empty for flat shading.
Explanation smoothShadingExplanation(const Trace& trace, int polygon);

// One light's cosine (light from 0) for a visible polygon: n^ . d^ written out.
Explanation cosineExplanation(const Trace& trace, int polygon, int light);

// Stage 1's matrices: each model operation's 4x4 under its name, then the view rotation V.
Explanation transformExplanation(const Trace& trace);

// Stage 2's scale and shift, worked from the box of the view-space vertices:
// s = min(W / width, H / height), t_x and t_y centring the box (or why F is the identity).
Explanation fitScaleExplanation(const Trace& trace);

// Stage 2 whole: the scale and shift, F, and the combined M = F V Op_n ... Op_1.
Explanation fitExplanation(const Trace& trace);

// Compare mode: the combined matrix M of run A and of run B, the entries that differ marked
// (bold) and listed exactly.
Explanation combinedComparisonExplanation(const Trace& a, const Trace& b);

// A vertex of a polygon (from 0) through the combined matrix M, row by row, to its screen
// position: x' = m00 x + m01 y + m02 z + m03, and so on.
Explanation vertexExplanation(const Trace& trace, int polygon, int vertex);

// Stage 3 for a polygon: a = v2 - v1, b = v3 - v2, n = a x b and its z, |n| and the unit
// normal (none when degenerate), and the status the Cull stage gave it, with its reason.
Explanation normalExplanation(const Trace& trace, int polygon);

// Stages 4b and 4c for one row of a visible polygon: where the scanline's centre crosses
// each edge (x and z the row's own), and the pixel centres the half-open span covers.
Explanation rowExplanation(const Trace& trace, int polygon, const EdgeRow& row);

// The scene going in: the window, the ambient light and each light in the world.
Explanation inputExplanation(const Trace& trace);

// Stage 3's decisions: the counts per status, then each of the first `shown` polygons' n and
// the reason for its status (the rest counted).
Explanation cullExplanation(const Trace& trace, int shown);
// The same with the rows of `polygons` only (a large scene's few a lesson names).
Explanation cullExplanation(const Trace& trace, const std::vector<int>& polygons);

// Stage 4b's table for a polygon: each scanline's xL, zL, xR, zR and the pixels it covers,
// the row at `currentY` marked.
Explanation edgeListExplanation(const Trace& trace, const std::vector<EdgeRow>& rows, int currentY);

// The depth test at one pixel, as far as the step: each polygon that covered its centre, its
// z, what the z-buffer held, and whether it wrote (z < held). `shown` is the pixel's owner.
std::string depthText(float depth); // a z-buffer value: "2.5", "+inf" where nothing is yet
std::string depthTestResult(const PixelAttempt& attempt, bool shown, bool farthest = false);
std::string pixelSummary(const Trace& trace, const FrameBuffer& buffers,
                         const PixelHistory& history, int x, int y);
Explanation depthTestExplanation(const Trace& trace, const FrameBuffer& buffers,
                                 const PixelHistory& history, int x, int y);

// Gouraud and Phong at one pixel of the z-buffer `buffers` (as of a step): its owner's row,
// the colour (Gouraud) or normal (Phong) interpolated at the pixel's centre, and for Phong the
// whole formula with that normal, highlight and all. Empty for flat shading or an empty pixel.
Explanation pixelShadingExplanation(const Trace& trace, const FrameBuffer& buffers, int x, int y);

// The one renderer: HTML for the panels and handouts, plain text (a line a row) for prompts.
std::string explanationHtml(const Explanation& explanation);
std::string explanationText(const Explanation& explanation);

} // namespace pipestep
