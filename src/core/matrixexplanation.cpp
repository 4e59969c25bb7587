// SPDX-License-Identifier: MIT
#include "explanation.h"
#include "explanationparts.h"

#include <algorithm>

namespace pipestep {

using namespace explain;

namespace {
// An operation as a heading reads it: degrees to four decimals at most (0.3 radians are
// 17.1887 degrees, not 17.188733853924695).
std::string operationHeading(const Operation& op)
{
    if (!op.isRotation())
        return operationText(op);
    std::string degrees = fixedText(op.degrees, 4);
    while (degrees.find('.') != std::string::npos && degrees.back() == '0')
        degrees.pop_back();
    if (degrees.back() == '.')
        degrees.pop_back();
    return operationName(op.kind) + " " + degrees;
}
} // namespace

Explanation transformExplanation(const Trace& trace)
{
    const Settings& s = trace.settings;
    Explanation e;
    for (size_t i = 0; i < s.operations.size(); ++i)
        addMatrix(e, "Op " + std::to_string(i + 1) + ": " + operationHeading(s.operations[i]),
                  trace.operationMatrices[i]);
    std::string view("V = Rx(");
    view.append(numberText(s.viewPitchDegrees)).append("\u00b0) Ry(");
    view.append(numberText(s.viewYawDegrees)).append("\u00b0), the view rotation");
    addMatrix(e, view, trace.view);
    return e;
}

Explanation fitScaleExplanation(const Trace& trace)
{
    const Settings& settings = trace.settings;
    Explanation e;
    if (!settings.fit) {
        addLine(e, "Fit is off: F is the identity (s = 1, no shift), so the screen is view space.");
        return e;
    }
    const BoundingBox& box = trace.viewBox;
    if (box.empty()) {
        addLine(e, "There are no vertices to fit: F is the identity.");
        return e;
    }
    // The numbers F holds are the Trace's; the box and the window are what they come from.
    const double s = trace.fit[0][0], tx = trace.fit[3][0], ty = trace.fit[3][1];
    const double width = box.max.x - box.min.x, height = box.max.y - box.min.y;
    const std::string W = std::to_string(settings.width), H = std::to_string(settings.height);
    std::string text("The box of the vertices after V and the operations: x from ");
    text.append(n4(box.min.x)).append(" to ").append(n4(box.max.x)).append(" (width ");
    text.append(n4(width)).append("), y from ").append(n4(box.min.y)).append(" to ");
    text.append(n4(box.max.y)).append(" (height ").append(n4(height)).append(")");
    addLine(e, text);
    if (width > 0 && height > 0)
        text = "s = min(W / width, H / height) = min(" + W + " / " + n4(width) + ", " + H + " / " +
               n4(height) + ") = **" + n4(s) + "**";
    else if (width > 0)
        text = "The box has no height: s = W / width = " + W + " / " + n4(width) + " = **" + n4(s) +
               "**";
    else if (height > 0)
        text = "The box has no width: s = H / height = " + H + " / " + n4(height) + " = **" +
               n4(s) + "**";
    else
        text = "The box is a single point: s = **1**";
    addLine(e, text);
    text = "t_{x} = (W - s width) / 2 - s x_{min} = (" + W + " - " + n4(s) + " \u00d7 " +
           n4(width) + ") / 2 - " + n4(s) + " \u00d7 " + factor(box.min.x) + " = **" + n4(tx) +
           "**";
    addLine(e, text);
    text = "t_{y} = (H - s height) / 2 - s y_{min} = (" + H + " - " + n4(s) + " \u00d7 " +
           n4(height) + ") / 2 - " + n4(s) + " \u00d7 " + factor(box.min.y) + " = **" + n4(ty) +
           "**";
    addLine(e, text);
    addLine(e, "z is scaled by s as well (so normals keep their direction) and not shifted.");
    return e;
}

Explanation fitExplanation(const Trace& trace)
{
    const Settings& s = trace.settings;
    Explanation e = fitScaleExplanation(trace);
    addMatrix(e,
              s.fit
                  ? "F, fit to the " + std::to_string(s.width) + " x " + std::to_string(s.height) +
                        " window: x' = s x + t_{x}, y' = s y + t_{y}, "
                        "z' = s z"
                  : std::string("F, fit switched off"),
              trace.fit);
    const bool translates =
        std::any_of(s.operations.begin(), s.operations.end(),
                    [](const Operation& op) { return op.kind == OperationKind::Translate; });
    if (s.fit && translates)
        addLine(e, "Fit is on: F centres the scene again, so a translation of the whole scene "
                   "does not move it on the screen (look at F's last column). Switch fit off to "
                   "see it move.");
    std::string product = "M = F V";
    for (size_t i = s.operations.size(); i > 0; --i)
        product += " Op" + std::to_string(i);
    addMatrix(e, product + ", the combined matrix", trace.combined);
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
    // (Appended piece by piece: GCC 12 warns, wrongly, about a chain of + on a literal.)
    const char* names[] = {"x'", "y'", "z'"};
    const char* times = " \u00d7 ";
    for (int r = 0; r < 3; ++r) {
        std::string text(names[r]);
        text.append(" = ").append(n4(mathsEntry(m, r, 0))).append(times).append(factor(model.x));
        text.append(signedTerm(mathsEntry(m, r, 1))).append(times).append(factor(model.y));
        text.append(signedTerm(mathsEntry(m, r, 2))).append(times).append(factor(model.z));
        text.append(signedTerm(mathsEntry(m, r, 3)));
        text.append(" = **").append(n4(screen[r])).append("**");
        addLine(e, text);
    }
    addLine(e, "w' = 1 (the last row is 0 0 0 1)");
    return e;
}

Explanation combinedComparisonExplanation(const Trace& a, const Trace& b)
{
    Explanation e;
    std::vector<std::string> differ;
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            if (mathsEntry(a.combined, r, c) != mathsEntry(b.combined, r, c))
                differ.push_back("row " + std::to_string(r + 1) + ", column " +
                                 std::to_string(c + 1) + ": " +
                                 numberText(mathsEntry(a.combined, r, c)) + " in A, " +
                                 numberText(mathsEntry(b.combined, r, c)) + " in B");
    for (const auto& [title, trace] : {std::pair{"M of run A", &a}, std::pair{"M of run B", &b}}) {
        addMatrix(e, title, trace->combined);
        // The entries that differ in bold (the HTML's; the text lists them below).
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                e.blocks.back().rows[r][c].result =
                    mathsEntry(a.combined, r, c) != mathsEntry(b.combined, r, c);
    }
    if (differ.empty())
        addLine(e, "The combined matrices of A and B are the same, entry for entry.");
    for (const std::string& entry : differ)
        addLine(e, "M differs at " + entry);
    return e;
}

} // namespace pipestep
