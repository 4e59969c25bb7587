#pragma once

#include "polygoncorners.h"

#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>

namespace pipestep {

// What stage 3 decided for a polygon, checked in this order: degenerate, culled, clipped.
enum class PolygonStatus : uint8_t { Visible, Culled, Degenerate, Clipped };

std::string statusName(PolygonStatus status); // "visible", "culled", ...

// The stage runs for every polygon, so its tests are inline.

// n = (v2 - v1) x (v3 - v2), the lecture's normal from the first three vertices.
inline glm::vec3 polygonNormal(glm::vec3 v1, glm::vec3 v2, glm::vec3 v3)
{
    return glm::cross(v2 - v1, v3 - v2);
}

constexpr float degenerateTolerance = 1e-6f;

// No area up to rounding: |n| <= 1e-6 |v2 - v1| |v3 - v2|. Never produces a NaN.
inline bool isDegenerate(glm::vec3 normal, glm::vec3 v1, glm::vec3 v2, glm::vec3 v3)
{
    // Relative to the edge lengths, so the test means the same at any scale; compared squared,
    // which is the same test without three square roots.
    const glm::vec3 a = v2 - v1, b = v3 - v2;
    const float tolerance = degenerateTolerance * degenerateTolerance;
    const float bound = tolerance * glm::dot(a, a) * glm::dot(b, b);
    const float area = glm::dot(normal, normal);
    if (std::isfinite(bound) && std::isfinite(area))
        return area <= bound;
    // Far-off (unfitted) coordinates overflow a float's squares; doubles do not.
    const glm::dvec3 nd = normal, ad = a, bd = b;
    return glm::dot(nd, nd) <= double(tolerance) * glm::dot(ad, ad) * glm::dot(bd, bd);
}

// The viewer looks along +z, so a face whose normal has n.z > 0 faces away.
inline bool isFacingAway(glm::vec3 normal)
{
    return normal.z > 0.0f;
}

// Wholly outside 0 <= x < W, 0 <= y < H: no part of the polygon has area in the window.
inline bool isOutsideWindow(PolygonCorners screen, int width, int height)
{
    float minX = screen[0].x, maxX = minX;
    float minY = screen[0].y, maxY = minY;
    for (int k = 1; k < screen.count; ++k) {
        minX = std::min(minX, screen[k].x);
        maxX = std::max(maxX, screen[k].x);
        minY = std::min(minY, screen[k].y);
        maxY = std::max(maxY, screen[k].y);
    }
    return maxX <= 0.0f || minX >= width || maxY <= 0.0f || minY >= height;
}

// Stage 3 for one polygon in screen space; `normal` receives n whatever the outcome.
inline PolygonStatus classifyPolygon(PolygonCorners screen, int width, int height,
                                     glm::vec3& normal)
{
    const glm::vec3 v1 = screen[0], v2 = screen[1], v3 = screen[2];
    normal = polygonNormal(v1, v2, v3);
    if (isDegenerate(normal, v1, v2, v3))
        return PolygonStatus::Degenerate;
    if (isFacingAway(normal))
        return PolygonStatus::Culled;
    if (isOutsideWindow(screen, width, height))
        return PolygonStatus::Clipped;
    return PolygonStatus::Visible;
}

} // namespace pipestep
