// SPDX-License-Identifier: MIT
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

// The facing test a run makes: the lecture's n.z > 0 (the viewer looks along +z), or a mistake's on
// purpose (n.y > 0 for slide-nz, the slide's shifted 'nz'; n.z < 0 for cull-sign; none for
// no-cull). The one place it is decided: stage 3 culls by it, and the ledger's reason words it.
struct FacingTest {
    int component = 2;             // of n: 1 for y, 2 for z
    int sign = 1;                  // away iff sign * n[component] > 0; 0: never away
    const char* mistake = nullptr; // the mistake's name, or none

    static FacingTest of(Mistakes mistakes)
    {
        if (has(mistakes, Mistake::NoCull))
            return {2, 0, "no-cull"};
        if (has(mistakes, Mistake::SlideNz))
            return {1, 1, "slide-nz"};
        if (has(mistakes, Mistake::CullSign))
            return {2, -1, "cull-sign"};
        return {};
    }
    bool away(const glm::dvec3& normal) const { return sign * normal[component] > 0.0; }
};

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

// Stage 3 for one polygon in screen space; `normal` receives n whatever the outcome, and the
// facing test is the run's (FacingTest).
inline PolygonStatus classifyPolygon(PolygonCorners screen, int width, int height,
                                     glm::dvec3& normal, Mistakes mistakes = 0)
{
    const glm::dvec3 &v1 = screen[0], &v2 = screen[1], &v3 = screen[2];
    normal = polygonNormal(v1, v2, v3);
    if (isDegenerate(normal, v1, v2, v3))
        return PolygonStatus::Degenerate;
    if (FacingTest::of(mistakes).away(normal))
        return PolygonStatus::Culled;
    if (isOutsideWindow(screen, width, height))
        return PolygonStatus::Clipped;
    return PolygonStatus::Visible;
}

} // namespace pipestep
