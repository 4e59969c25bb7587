// SPDX-License-Identifier: MIT
#include "scenecheck.h"

#include "cull.h"
#include "numbertext.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace pipestep {

namespace {

// The corners 0 ... count - 1 of an array, as the stages read a polygon.
struct OwnCorners {
    std::vector<uint32_t> order;
    PolygonCorners corners;
    OwnCorners(const glm::dvec3* v, int count) : order(static_cast<size_t>(count))
    {
        for (int k = 0; k < count; ++k)
            order[k] = static_cast<uint32_t>(k);
        corners = {v, order.data(), count};
    }
};

} // namespace

std::string planarityProblem(const glm::dvec3* v, int count)
{
    const OwnCorners own(v, count);
    if (count <= 3 || isDegenerate(own.corners))
        return {};
    // The whole polygon's plane: Newell's normal through the mean of its corners.
    int exponent = 0;
    const glm::dvec3 normal = glm::normalize(newellNormalScaled(own.corners, exponent));
    glm::dvec3 centre(0.0);
    double size = 0.0;
    for (int k = 0; k < count; ++k) {
        centre += v[k] / static_cast<double>(count);
        size = std::max(size, glm::length(v[(k + 1) % count] - v[k]));
    }
    int farthest = 0;
    double off = 0.0;
    for (int k = 0; k < count; ++k) {
        const double d = std::abs(glm::dot(normal, v[k] - centre));
        if (d > off * (1.0 + 1e-9)) {
            off = d;
            farthest = k;
        }
    }
    if (off <= 1e-4 * size)
        return {};
    return "not planar: vertex " + std::to_string(farthest + 1) + " is " + significantText(off, 3) +
           " off the plane its corners lie in most nearly";
}

std::string polygonShapeProblem(const glm::dvec3* v, int count, bool planarToo)
{
    const OwnCorners own(v, count);
    const PolygonCorners& c = own.corners;
    if (isDegenerate(c)) {
        // No area though three corners in turn make a triangle: its halves cancel out.
        for (int k = 0; k + 2 < count; ++k)
            if (!onOneLine(v[k], v[k + 1], v[k + 2]))
                return "not convex: its edges cross, so that its area cancels out (a bow tie)";
        return {}; // on one line: the pipeline reports it as degenerate
    }
    if (lectureNormal(c).n == glm::dvec3(0.0))
        return "too small to compute with: its edges are about " +
               significantText(largestComponent(v[1] - v[0]), 3) +
               " long, and its normal (v2 - v1) x (v3 - v2) is below what a double holds";
    if (count <= 3)
        return {};
    if (planarToo)
        if (std::string problem = planarityProblem(v, count); !problem.empty())
            return problem;
    // Convex: it turns the same way at every corner, and once round in all (a star turns the
    // same way at each point, twice round).
    int exponent = 0;
    const glm::dvec3 normal = glm::normalize(newellNormalScaled(c, exponent));
    double size = 0.0;
    for (int k = 0; k < count; ++k)
        size = std::max(size, glm::length(v[(k + 1) % count] - v[k]));
    double turning = 0.0;
    for (int k = 0; k < count; ++k) {
        const glm::dvec3 a = v[k], b = v[(k + 1) % count], e = v[(k + 2) % count];
        const glm::dvec3 in = b - a, out = e - b;
        const double turn = glm::dot(glm::cross(in, out), normal);
        if (turn < -1e-6 * size * size)
            return "not convex: it turns the other way at vertex " +
                   std::to_string((k + 1) % count + 1);
        turning += std::atan2(std::max(turn, 0.0), glm::dot(in, out));
    }
    const double rounds = turning / (2.0 * 3.14159265358979323846);
    if (rounds > 1.5)
        return "not convex: its edges cross, going " + std::to_string(std::lround(rounds)) +
               " times round (a star, not a polygon the edge lists can fill)";
    return {};
}

std::vector<SceneWarning> sceneWarnings(const Scene& scene)
{
    std::vector<SceneWarning> warnings = scene.readWarnings;
    for (const Light& light : scene.lights) {
        const double length = glm::length(light.direction);
        if (std::abs(length - 1.0) > 1e-3)
            warnings.push_back({light.sourceLine, "the light direction has length " +
                                                      significantText(length, 4) +
                                                      ", not 1; it is normalised for the cosine"});
    }
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        const PolygonCorners corners{scene.vertices.data(), &scene.indices[polygon.firstIndex],
                                     static_cast<int>(polygon.vertexCount)};
        if (isDegenerate(corners))
            warnings.push_back({polygon.sourceLine, "polygon " + std::to_string(p) +
                                                        " has no area (degenerate); it is "
                                                        "never drawn"});
    }
    return warnings;
}

} // namespace pipestep
