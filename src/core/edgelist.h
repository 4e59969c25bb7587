// SPDX-License-Identifier: MIT
#pragma once

#include "convention.h"
#include "mistakes.h"
#include "polygoncorners.h"

#include <glm/vec3.hpp>

#include <cmath>
#include <vector>

namespace pipestep {

// One row of a polygon's edge list: where scanline y's centre crosses the left and right edges.
// aL/aR carry the vertex attribute the smooth shadings interpolate (colour or normal). In
// double, so which pixel centres a row covers is what working it out exactly gives.
struct EdgeRow {
    int y = 0;
    double xL = 0.0, zL = 0.0, xR = 0.0, zR = 0.0;
    glm::dvec3 aL{0.0}, aR{0.0};
    int leftEdge = -1, rightEdge = -1; // edge k runs from vertex k to vertex k + 1
    // The row at ymax a last-row-drawn run adds below the others: it holds the bottom vertex
    // (or edge) itself, at y = ymax, and draws the pixels its span touches.
    bool lastRow = false;
    // The comp261 convention's row y = ymax (a whole number): in the edge list, as the course's
    // tests ask for it, but not drawn (rows ymin <= y < ymax are).
    bool endRow = false;
};

// How stage 4b samples: the convention, and the last-row-drawn mistake.
struct EdgeListRule {
    bool wholeNumbers = false; // comp261: rows sampled at y, not y + 0.5
    bool lastRowDrawn = false;
    bool flatDepth = false; // flat-depth: every crossing takes the first vertex's z
    bool operator==(const EdgeListRule&) const = default;
};

// The first whole number k whose centre k + 0.5 is at or after v. Coverage is half-open: the
// centres from firstCentreAtOrAfter(lo) up to, not including, firstCentreAtOrAfter(hi); two
// polygons sharing the edge value v therefore never both take, nor both miss, a centre.
inline int firstCentreAtOrAfter(double v, int limit)
{
    // Clamped before converting, so a far-off vertex cannot overflow an int (no NaN reaches
    // here: the pipeline refuses vertices it cannot hold).
    const double high = static_cast<double>(limit) + 1.0;
    const double clamped = v < -1.0 ? -1.0 : (v > high ? high : v);
    return static_cast<int>(std::ceil(clamped - 0.5));
}
// The same for samples at k + offset: centres (0.5), or whole numbers (0), the first k >= v.
inline int firstSampleAtOrAfter(double v, int limit, double offset)
{
    const double high = static_cast<double>(limit) + 1.0;
    const double clamped = v < -1.0 ? -1.0 : (v > high ? high : v);
    return static_cast<int>(std::ceil(clamped - offset));
}

// Stage 4b: scanline y (0 <= y < height) is covered iff ymin <= y + 0.5 < ymax; an edge from a
// to b (a.y < b.y) crosses it iff a.y <= y + 0.5 < b.y. `rows` is cleared and refilled, so a
// caller that reuses it does not allocate. `attributes`, when given, has one per vertex.
// `lastRowDrawn` is the mistake of that name: one more row, the one after the last, sampled
// at ymax (see EdgeRow::lastRow).
// Under the comp261 convention (`rule.wholeNumbers`) row y is sampled at y itself: rows
// ceil(ymin) <= y < ymax are drawn, and the row y = ymax, when ymax is whole, is kept as an
// end row (EdgeRow::endRow).
void edgeList(PolygonCorners screen, int height, std::vector<EdgeRow>& rows,
              const glm::dvec3* attributes = nullptr, EdgeListRule rule = {});

// Stage 4c's coverage of one row: the pixels x in [first, end) with xL <= x + 0.5 < xR, inside
// the window.
struct PixelSpan {
    int first = 0;
    int end = 0;
    int count() const { return end > first ? end - first : 0; }
};

// Which pixels a row covers: the lecture's pixel centres, or a mistaken renderer's whole-number
// ends (mistakes.h): rounded, both ends drawn; or cut, from the first whole x after xL to the
// last before xR.
// Which pixels of a row a span covers: the lecture's centres in [xL, xR), rounded-spans,
// truncated-spans, the comp261 convention's whole x in [xL, xR), and last-column-drawn's
// closed [xL, xR] of either.
enum class SpanRule : uint8_t { Centres, Rounded, Cut, Whole, CentresThrough, WholeThrough };

// The whole number nearest v (halves up), clamped as firstCentreAtOrAfter is.
inline int roundedWithin(double v, int limit)
{
    const double high = static_cast<double>(limit) + 1.0;
    const double clamped = v < -1.0 ? -1.0 : (v > high ? high : v);
    return static_cast<int>(std::floor(clamped + 0.5));
}

inline PixelSpan coveredPixels(const EdgeRow& row, int width, SpanRule rule = SpanRule::Centres)
{
    int first = 0, end = 0;
    if (row.endRow)
        return {};
    if (row.lastRow) { // the pixels the bottom touches: floor(xL) to floor(xR), both drawn
        first = roundedWithin(std::floor(row.xL), width);
        end = roundedWithin(std::floor(row.xR), width) + 1;
        return {first < 0 ? 0 : first, end > width ? width : end};
    }
    switch (rule) {
    case SpanRule::Centres:
        first = firstCentreAtOrAfter(row.xL, width);
        end = firstCentreAtOrAfter(row.xR, width);
        break;
    case SpanRule::Rounded: // round(xL) to round(xR), both drawn
        first = roundedWithin(row.xL, width);
        end = roundedWithin(row.xR, width) + 1;
        break;
    case SpanRule::Cut: // ceil(xL) up to, not including, (int) xR
        first = roundedWithin(std::ceil(row.xL), width);
        end = roundedWithin(std::floor(row.xR), width);
        break;
    case SpanRule::Whole: // xL <= x < xR: ceil(xL) up to, not including, ceil(xR)
        first = firstSampleAtOrAfter(row.xL, width, 0.0);
        end = firstSampleAtOrAfter(row.xR, width, 0.0);
        break;
    case SpanRule::CentresThrough: // xL <= x + 0.5 <= xR: the last centre is floor(xR - 0.5)
        first = firstCentreAtOrAfter(row.xL, width);
        end = roundedWithin(row.xR, width);
        break;
    case SpanRule::WholeThrough: // xL <= x <= xR: ceil(xL) to floor(xR), both drawn
        first = firstSampleAtOrAfter(row.xL, width, 0.0);
        end = roundedWithin(std::floor(row.xR), width) + 1;
        break;
    }
    return {first < 0 ? 0 : first, end > width ? width : end};
}

// The rows edgeList would fill, [first, first + count), without computing them.
struct RowRange {
    int first = 0;
    int count = 0;
};
RowRange edgeListRows(PolygonCorners screen, int height, double offset = 0.5);

} // namespace pipestep
