#pragma once

#include "mistakes.h"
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
inline glm::dvec3 polygonNormal(const glm::dvec3& v1, const glm::dvec3& v2, const glm::dvec3& v3)
{
    return glm::cross(v2 - v1, v3 - v2);
}

constexpr double degenerateTolerance = 1e-6;

// No area up to rounding: |n| <= 1e-6 |v2 - v1| |v3 - v2|. Never produces a NaN.
inline bool isDegenerate(const glm::dvec3& normal, const glm::dvec3& v1, const glm::dvec3& v2,
                         const glm::dvec3& v3)
{
    // Relative to the edge lengths, so the test means the same at any scale; compared squared,
    // which is the same test without three square roots. The settings' and readers' limits
    // keep every coordinate far below where a double's squares overflow.
    const glm::dvec3 a = v2 - v1, b = v3 - v2;
    const double bound =
        degenerateTolerance * degenerateTolerance * glm::dot(a, a) * glm::dot(b, b);
    return glm::dot(normal, normal) <= bound;
}

// The right-hand side of the degenerate test, 1e-6 |v2 - v1| |v3 - v2|, for showing it.
inline double degenerateBound(const glm::dvec3& v1, const glm::dvec3& v2, const glm::dvec3& v3)
{
    return degenerateTolerance * glm::length(v2 - v1) * glm::length(v3 - v2);
}

// The viewer looks along +z, so a face whose normal has n.z > 0 faces away.
inline bool isFacingAway(const glm::dvec3& normal)
{
    return normal.z > 0.0;
}

// Wholly outside 0 <= x < W, 0 <= y < H: no part of the polygon has area in the window.
inline bool isOutsideWindow(PolygonCorners screen, int width, int height)
{
    double minX = screen[0].x, maxX = minX;
    double minY = screen[0].y, maxY = minY;
    for (int k = 1; k < screen.count; ++k) {
        minX = std::min(minX, screen[k].x);
        maxX = std::max(maxX, screen[k].x);
        minY = std::min(minY, screen[k].y);
        maxY = std::max(maxY, screen[k].y);
    }
    return maxX <= 0.0 || minX >= width || maxY <= 0.0 || minY >= height;
}

// Stage 3 for one polygon in screen space; `normal` receives n whatever the outcome. The
// mistakes on purpose change the facing test: n.y > 0 (slide-nz, the slide's shifted 'nz'),
// n.z < 0 (cull-sign), none (no-cull).
inline PolygonStatus classifyPolygon(PolygonCorners screen, int width, int height,
                                     glm::dvec3& normal, Mistakes mistakes = 0)
{
    const glm::dvec3 &v1 = screen[0], &v2 = screen[1], &v3 = screen[2];
    normal = polygonNormal(v1, v2, v3);
    if (isDegenerate(normal, v1, v2, v3))
        return PolygonStatus::Degenerate;
    const bool away = has(mistakes, Mistake::NoCull)     ? false
                      : has(mistakes, Mistake::SlideNz)  ? normal.y > 0.0
                      : has(mistakes, Mistake::CullSign) ? normal.z < 0.0
                                                         : isFacingAway(normal);
    if (away)
        return PolygonStatus::Culled;
    if (isOutsideWindow(screen, width, height))
        return PolygonStatus::Clipped;
    return PolygonStatus::Visible;
}

} // namespace pipestep
