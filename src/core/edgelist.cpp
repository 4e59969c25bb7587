#include "edgelist.h"

#include <algorithm>

namespace pipestep {

RowRange edgeListRows(PolygonCorners screen, int height)
{
    double minY = screen[0].y, maxY = minY;
    for (int k = 1; k < screen.count; ++k) {
        minY = std::min(minY, screen[k].y);
        maxY = std::max(maxY, screen[k].y);
    }
    const int first = std::max(0, firstCentreAtOrAfter(minY, height));
    const int end = std::min(height, firstCentreAtOrAfter(maxY, height));
    return {first, std::max(0, end - first)};
}

void edgeList(PolygonCorners screen, int height, std::vector<EdgeRow>& rows,
              const glm::dvec3* attributes)
{
    rows.clear();
    const int count = screen.count;
    const RowRange range = edgeListRows(screen, height);
    for (int y = range.first; y < range.first + range.count; ++y) {
        const double centre = y + 0.5;
        EdgeRow row;
        row.y = y;
        bool found = false;
        for (int k = 0; k < count; ++k) {
            int ia = k, ib = (k + 1) % count;
            if (screen[ia].y > screen[ib].y)
                std::swap(ia, ib); // always walk an edge downwards, so shared edges agree
            const glm::dvec3& a = screen[ia];
            const glm::dvec3& b = screen[ib];
            if (!(a.y <= centre && centre < b.y))
                continue; // horizontal edges never pass this test
            const double t = (centre - a.y) / (b.y - a.y);
            const double x = a.x + t * (b.x - a.x);
            const double z = a.z + t * (b.z - a.z);
            glm::dvec3 attribute(0.0);
            if (attributes)
                attribute = attributes[ia] + t * (attributes[ib] - attributes[ia]);
            if (!found || x < row.xL) {
                row.xL = x;
                row.zL = z;
                row.aL = attribute;
                row.leftEdge = k;
            }
            if (!found || x > row.xR) {
                row.xR = x;
                row.zR = z;
                row.aR = attribute;
                row.rightEdge = k;
            }
            found = true;
        }
        rows.push_back(row);
    }
}

} // namespace pipestep
