// SPDX-License-Identifier: MIT
#include "edgelist.h"

#include <algorithm>

namespace pipestep {

RowRange edgeListRows(PolygonCorners screen, int height, double offset)
{
    double minY = screen[0].y, maxY = minY;
    for (int k = 1; k < screen.count; ++k) {
        minY = std::min(minY, screen[k].y);
        maxY = std::max(maxY, screen[k].y);
    }
    const int first = std::max(0, firstSampleAtOrAfter(minY, height, offset));
    const int end = std::min(height, firstSampleAtOrAfter(maxY, height, offset));
    return {first, std::max(0, end - first)};
}

namespace {

// The last-row-drawn mistake's row: the one after the edge list's last, with the bottom of the
// polygon (its vertices at ymax) from left to right.
// Under the comp261 convention, the row y = ymax when ymax is whole: the bottom, an end row
// (not drawn) unless the last row is drawn by mistake.
void addLastRow(PolygonCorners screen, int height, const glm::dvec3* attributes,
                std::vector<EdgeRow>& rows, EdgeListRule rule)
{
    double maxY = screen[0].y;
    for (int k = 1; k < screen.count; ++k)
        maxY = std::max(maxY, screen[k].y);
    int y = firstCentreAtOrAfter(maxY, height);
    if (rule.wholeNumbers) {
        if (maxY != std::floor(maxY) || maxY < 0.0 || maxY >= height)
            return;
        y = static_cast<int>(maxY);
    }
    if (y < 0 || y >= height || (!rows.empty() && rows.back().y >= y))
        return;
    EdgeRow row;
    row.y = y;
    row.lastRow = !rule.wholeNumbers;
    row.endRow = rule.wholeNumbers && !rule.lastRowDrawn;
    bool first = true;
    for (int k = 0; k < screen.count; ++k) {
        const glm::dvec3& v = screen[k];
        if (v.y != maxY)
            continue;
        const double z = rule.flatDepth ? screen[0].z : v.z;
        if (first || v.x < row.xL) {
            row.xL = v.x;
            row.zL = z;
            if (attributes)
                row.aL = attributes[k];
        }
        if (first || v.x > row.xR) {
            row.xR = v.x;
            row.zR = z;
            if (attributes)
                row.aR = attributes[k];
        }
        first = false;
    }
    rows.push_back(row);
}

} // namespace

void edgeList(PolygonCorners screen, int height, std::vector<EdgeRow>& rows,
              const glm::dvec3* attributes, EdgeListRule rule)
{
    const double offset = rule.wholeNumbers ? 0.0 : 0.5;
    const RowRange range = edgeListRows(screen, height, offset);
    rows.resize(static_cast<size_t>(range.count));
    for (int i = 0; i < range.count; ++i) {
        // Field by field: a whole EdgeRow copied in costs more than the row's crossings.
        EdgeRow& row = rows[i];
        row.y = range.first + i;
        row.xL = row.zL = row.xR = row.zR = 0.0;
        row.leftEdge = row.rightEdge = -1;
        row.lastRow = row.endRow = false;
    }
    const int end = range.first + range.count;
    const int count = screen.count;
    // Edge by edge, each to the scanlines it crosses; the rows keep the leftmost and the
    // rightmost crossing (the first found of equal ones).
    for (int k = 0; k < count; ++k) {
        int ia = k, ib = k + 1 < count ? k + 1 : 0;
        if (screen[ia].y > screen[ib].y)
            std::swap(ia, ib); // always walk an edge downwards, so shared edges agree
        const glm::dvec3& a = screen[ia];
        const glm::dvec3& b = screen[ib];
        // The rows whose centre y + 0.5 it crosses: a.y <= y + 0.5 < b.y (a horizontal edge
        // crosses none).
        const int firstRow = std::max(range.first, firstSampleAtOrAfter(a.y, height, offset));
        const int endRow = std::min(end, firstSampleAtOrAfter(b.y, height, offset));
        for (int y = firstRow; y < endRow; ++y) {
            const double t = (y + offset - a.y) / (b.y - a.y);
            const double x = a.x + t * (b.x - a.x);
            EdgeRow& row = rows[y - range.first];
            const bool first = row.leftEdge < 0;
            if (!first && !(x < row.xL) && !(x > row.xR))
                continue;
            const double z = rule.flatDepth ? screen[0].z : a.z + t * (b.z - a.z);
            if (first || x < row.xL) {
                row.xL = x;
                row.zL = z;
                row.leftEdge = k;
                if (attributes)
                    row.aL = attributes[ia] + t * (attributes[ib] - attributes[ia]);
            }
            if (first || x > row.xR) {
                row.xR = x;
                row.zR = z;
                row.rightEdge = k;
                if (attributes)
                    row.aR = attributes[ia] + t * (attributes[ib] - attributes[ia]);
            }
        }
    }
    if (rule.lastRowDrawn || rule.wholeNumbers)
        addLastRow(screen, height, attributes, rows, rule);
}

} // namespace pipestep
