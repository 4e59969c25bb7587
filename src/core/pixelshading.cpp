// SPDX-License-Identifier: MIT
#include "explanation.h"
#include "explanationparts.h"
#include "shadingbreakdown.h"

#include <glm/geometric.hpp>

namespace pipestep {

using namespace explain;

Explanation pixelShadingExplanation(const Trace& trace, const FrameBuffer& buffers, int x, int y)
{
    Explanation e;
    const Shading shading = trace.settings.shading;
    if (shading == Shading::Flat || x < 0 || y < 0 || x >= trace.width() || y >= trace.height())
        return e;
    const size_t i = static_cast<size_t>(y) * trace.width() + x;
    const int p = buffers.owner[i];
    if (p < 0)
        return e;

    // The polygon's row y as stage 4b made it, with what smooth shading interpolates at each
    // corner: Gouraud's colours, Phong's vertex normals.
    const Polygon& polygon = trace.scene->polygons[p];
    std::vector<glm::dvec3> corners(polygon.vertexCount);
    for (uint32_t k = 0; k < polygon.vertexCount; ++k)
        corners[k] = shading == Shading::Gouraud
                         ? trace.cornerColours[polygon.firstIndex + k]
                         : trace.vertexNormals[trace.scene->vertexIndex(p, static_cast<int>(k))];
    const PolygonCorners screen{trace.screenVertices.data(),
                                &trace.scene->indices[polygon.firstIndex],
                                static_cast<int>(polygon.vertexCount)};
    std::vector<EdgeRow> rows;
    edgeList(screen, trace.height(), rows, corners.data(), trace.rules.edgeList);
    // (A y-up run put scanline y's pixels in row height - 1 - y.)
    const int scanline = trace.rules.zBuffer.rowsFromBottom ? trace.height() - 1 - y : y;
    const EdgeRow* row = nullptr;
    for (const EdgeRow& r : rows)
        if (r.y == scanline)
            row = &r;
    if (!row)
        return e;
    // As the z-buffer works it: a = aL + (x + 0.5 - xL) (aR - aL) / (xR - xL).
    const double offset = sampleOffset(trace.settings.convention);
    const double centre = x + offset;
    const double span = row->xR - row->xL;
    const glm::dvec3 dadx = span > 0.0 ? (row->aR - row->aL) / span : glm::dvec3(0.0);
    const glm::dvec3 a = row->aL + (centre - row->xL) * dadx;
    const std::string what = shading == Shading::Gouraud ? "colour" : "normal";
    addLine(e,
            "Pixel (" + std::to_string(x) + ", " + std::to_string(y) + ") of polygon " +
                std::to_string(p) + ", " + shadingName(shading) + " shading: the " + what +
                (offset > 0 ? " at its centre x + 0.5 = " : " at x itself (comp261) = ") +
                n4(centre) + ", along row " + std::to_string(scanline) +
                " from its left end (x_{L} = " + n4(row->xL) + ", " + what +
                " a_{L} = " + vector4(row->aL) + ") to its right (x_{R} = " + n4(row->xR) +
                ", a_{R} = " + vector4(row->aR) + "):",
            true);
    addLine(e,
            std::string(offset > 0 ? "a = a_{L} + (x + 0.5 - x_{L})" : "a = a_{L} + (x - x_{L})") +
                " (a_{R} - a_{L}) / (x_{R} - x_{L}) = " + vector4(a));
    if (shading == Shading::Gouraud) {
        addLine(e, "The colour is the corners' colours interpolated: a highlight no corner "
                   "catches is not here, one a corner catches spreads over its polygons.");
        addLine(e, "O = " + vector4(a) +
                       " (stored as floats: " + vector4(glm::dvec3(buffers.colour[i])) + ")");
        return e;
    }
    const bool raw = !trace.rules.shade.unitNormal;
    const glm::dvec3 n = raw ? a : glm::normalize(a);
    addLine(e, raw ? "n = a, not made unit length (the normal-not-normalised mistake); then the "
                     "formula, at this pixel:"
                   : "n^ = a / |a| = " + vector4(n) + "; then the formula, at this pixel:");
    const ShadingBreakdown b = shadingBreakdownAt(trace, n, polygon.reflectance);
    addShadingWorking(e, trace, n, b);
    addLine(e, "Stored as floats: " + vector4(glm::dvec3(buffers.colour[i])));
    return e;
}

} // namespace pipestep
