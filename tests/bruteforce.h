// SPDX-License-Identifier: MIT
#pragma once

// A z-buffer worked out the slow way, sharing nothing with the pipeline's: for each pixel
// centre every polygon of a scene in screen space, edge functions and the plane equation in
// double precision.
#include "scene.h"

#include <glm/geometric.hpp>

#include <cmath>
#include <limits>

namespace bruteforce {

using namespace pipestep;

// For one pixel centre: the nearest polygon covering it, found polygon by polygon with edge
// functions and the plane equation in double precision. `ambiguous` when the centre lies
// within `margin` of an edge of a candidate or two candidates are about equally near: there
// rounding, not the rules, decides.
struct Reference {
    int owner = -1;
    double depth = std::numeric_limits<double>::infinity();
    bool ambiguous = false;
};

inline Reference nearestPolygon(const Scene& scene, double px, double py)
{
    const double margin = 1e-3;
    Reference best;
    double second = std::numeric_limits<double>::infinity();
    for (int p = 0; p < static_cast<int>(scene.polygons.size()); ++p) {
        const Polygon& polygon = scene.polygons[p];
        const int n = static_cast<int>(polygon.vertexCount);
        bool inside = true, near = false;
        for (int k = 0; k < n; ++k) {
            const glm::dvec3 a = scene.vertex(p, k), b = scene.vertex(p, (k + 1) % n);
            // Facing the viewer means anticlockwise as seen on a y-down screen: the inside is
            // where (b - a) x (p - a) has z <= 0.
            const double cross = (b.x - a.x) * (py - a.y) - (b.y - a.y) * (px - a.x);
            const double distance = cross / std::hypot(b.x - a.x, b.y - a.y);
            if (distance > margin)
                inside = false;
            else if (distance > -margin)
                near = true;
        }
        if (!inside)
            continue;
        const glm::dvec3 v0 = scene.vertex(p, 0), v1 = scene.vertex(p, 1), v2 = scene.vertex(p, 2);
        const glm::dvec3 normal = glm::cross(v1 - v0, v2 - v1);
        const double z = v0.z - (normal.x * (px - v0.x) + normal.y * (py - v0.y)) / normal.z;
        if (near)
            best.ambiguous = true;
        if (z < best.depth) {
            second = best.depth;
            best.depth = z;
            best.owner = p;
        } else {
            second = std::min(second, z);
        }
    }
    if (std::abs(second - best.depth) < 1e-3)
        best.ambiguous = true;
    return best;
}

} // namespace bruteforce
