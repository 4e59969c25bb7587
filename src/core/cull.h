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

// n = (v2 - v1) x (v3 - v2), the lecture's normal from three corners in turn.
inline glm::dvec3 polygonNormal(const glm::dvec3& v1, const glm::dvec3& v2, const glm::dvec3& v3)
{
    return glm::cross(v2 - v1, v3 - v2);
}

constexpr double degenerateTolerance = 1e-6;

// The exponent of a power of two that brings `largest` into [0.5, 1): vectors divided by it
// keep their squares and cross products far from underflow and overflow at any scale, and the
// division is exact, so a test on them decides as it would on the vectors themselves.
inline int scaleExponent(double largest)
{
    int exponent = 0;
    std::frexp(largest, &exponent);
    return exponent;
}
inline glm::dvec3 scaledDown(const glm::dvec3& v, int exponent)
{
    return {std::ldexp(v.x, -exponent), std::ldexp(v.y, -exponent), std::ldexp(v.z, -exponent)};
}
inline double largestComponent(const glm::dvec3& v)
{
    return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)});
}

// Three corners on one line up to rounding: |(b - a) x (c - b)| <= 1e-6 |b - a| |c - b|, at any
// scale (a triangle of 1e-300 has the same answer as one of 1). Never produces a NaN.
inline bool onOneLine(const glm::dvec3& a, const glm::dvec3& b, const glm::dvec3& c)
{
    glm::dvec3 e1 = b - a, e2 = c - b;
    const double largest = std::max(largestComponent(e1), largestComponent(e2));
    if (!(largest > 0.0))
        return true;
    const int exponent = scaleExponent(largest);
    e1 = scaledDown(e1, exponent);
    e2 = scaledDown(e2, exponent);
    const glm::dvec3 n = glm::cross(e1, e2);
    // Compared squared: the same test without three square roots.
    const double bound =
        degenerateTolerance * degenerateTolerance * glm::dot(e1, e1) * glm::dot(e2, e2);
    return glm::dot(n, n) <= bound;
}

// The lecture's n of a polygon: (v2 - v1) x (v3 - v2) from its first three corners in turn that
// are not on one line (v1 v2 v3, else v2 v3 v4, ...); `from` is the first of them, from 0.
struct LectureNormal {
    glm::dvec3 n{0.0};
    int from = 0;
};
inline LectureNormal lectureNormal(PolygonCorners c)
{
    // (When every three in turn are on one line, so is the whole polygon: it is degenerate.)
    for (int k = 0; k + 2 < c.count; ++k)
        if (!onOneLine(c[k], c[k + 1], c[k + 2]))
            return {polygonNormal(c[k], c[k + 1], c[k + 2]), k};
    return {polygonNormal(c[0], c[1], c[2]), 0};
}

// Newell's normal of the whole polygon, scaled down by 2^exponent (scaleExponent): twice its
// area as a vector, sum of (v_k - v1) x (v_k+1 - v1). For a triangle it is n.
inline glm::dvec3 newellNormalScaled(PolygonCorners c, int& exponent)
{
    double largest = 0.0;
    for (int k = 1; k < c.count; ++k)
        largest = std::max(largest, largestComponent(c[k] - c[0]));
    exponent = largest > 0.0 ? scaleExponent(largest) : 0;
    glm::dvec3 sum(0.0);
    for (int k = 1; k + 1 < c.count; ++k)
        sum += glm::cross(scaledDown(c[k] - c[0], exponent), scaledDown(c[k + 1] - c[0], exponent));
    return sum;
}

// The product of a polygon's two longest edges, scaled down by 2^exponent: what its area is
// measured against (for a triangle, the lecture's |v2 - v1| |v3 - v2|).
inline double areaScale(PolygonCorners c, int exponent)
{
    if (c.count == 3)
        return glm::length(scaledDown(c[1] - c[0], exponent)) *
               glm::length(scaledDown(c[2] - c[1], exponent));
    double first = 0.0, second = 0.0;
    for (int k = 0; k < c.count; ++k) {
        const double edge = glm::length(scaledDown(c[(k + 1) % c.count] - c[k], exponent));
        if (edge > first) {
            second = first;
            first = edge;
        } else if (edge > second) {
            second = edge;
        }
    }
    return first * second;
}

// No area up to rounding, the whole polygon's (Newell's): |N| <= 1e-6 times its two longest
// edges; for a triangle the lecture's |n| <= 1e-6 |v2 - v1| |v3 - v2|. At any scale, never a NaN.
inline bool isDegenerate(PolygonCorners c)
{
    if (c.count == 3)
        return onOneLine(c[0], c[1], c[2]);
    int exponent = 0;
    const glm::dvec3 n = newellNormalScaled(c, exponent);
    const double bound = degenerateTolerance * areaScale(c, exponent);
    return !(glm::dot(n, n) > bound * bound);
}

// The facing test a run makes: the lecture's n.z > 0 (the viewer looks along +z), or a mistake's on
// purpose (n.y > 0 for slide-nz, the slide's shifted 'nz'; n.z < 0 for cull-sign; none for
// no-cull). The one place it is decided: stage 3 culls by it, and the ledger's reason words it.
struct FacingTest {
    int component = 2;             // of n: 1 for y, 2 for z
    int sign = 1;                  // away iff sign * n[component] > 0; 0: never away
    const char* mistake = nullptr; // the mistake's name, or none
    bool reversed = false;         // n = b x a (normal-reversed), not a x b

    bool operator==(const FacingTest&) const = default;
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

// Stage 3 for one polygon in screen space; `normal` receives n whatever the outcome (and
// `from`, the first of the three corners it is taken from), and the facing test is the run's
// (FacingTest).
inline PolygonStatus classifyPolygon(PolygonCorners screen, int width, int height,
                                     glm::dvec3& normal, const FacingTest& facing = {},
                                     int* from = nullptr)
{
    const LectureNormal lecture = lectureNormal(screen);
    normal = facing.reversed ? -lecture.n : lecture.n;
    if (from)
        *from = lecture.from;
    // (An n of exactly 0 with area left: operations shrank the polygon below what a double
    // holds, and no direction can be told.)
    if (isDegenerate(screen) || normal == glm::dvec3(0.0))
        return PolygonStatus::Degenerate;
    if (facing.away(normal))
        return PolygonStatus::Culled;
    if (isOutsideWindow(screen, width, height))
        return PolygonStatus::Clipped;
    return PolygonStatus::Visible;
}

} // namespace pipestep
