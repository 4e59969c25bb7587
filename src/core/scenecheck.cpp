// SPDX-License-Identifier: MIT
#include "scenecheck.h"

#include "cull.h"
#include "numbertext.h"

#include <glm/geometric.hpp>

#include <cmath>

namespace pipestep {

std::string polygonShapeProblem(const glm::dvec3* v, int count)
{
    if (count <= 3)
        return {};
    // The pipeline takes its normal from the first three vertices; the rest must lie in their
    // plane and keep turning the same way.
    const glm::dvec3 n = polygonNormal(v[0], v[1], v[2]);
    if (isDegenerate(n, v[0], v[1], v[2]))
        return {}; // the pipeline reports it as degenerate
    const glm::dvec3 normal = glm::normalize(n);
    double size = 0.0;
    for (int k = 0; k < count; ++k)
        size = std::max(size, glm::length(v[(k + 1) % count] - v[k]));
    for (int k = 3; k < count; ++k) {
        const double off = std::abs(glm::dot(normal, v[k] - v[0]));
        if (off > 1e-4 * size)
            return "not planar: vertex " + std::to_string(k + 1) + " is " + significantText(off) +
                   " off the plane of vertices 1 to 3";
    }
    for (int k = 0; k < count; ++k) {
        const glm::dvec3 a = v[k], b = v[(k + 1) % count], c = v[(k + 2) % count];
        if (glm::dot(glm::cross(b - a, c - b), normal) < -1e-6 * size * size)
            return "not convex: it turns the other way at vertex " +
                   std::to_string((k + 1) % count + 1);
    }
    return {};
}

std::vector<SceneWarning> sceneWarnings(const Scene& scene)
{
    std::vector<SceneWarning> warnings;
    for (const Light& light : scene.lights) {
        const double length = glm::length(light.direction);
        if (std::abs(length - 1.0) > 1e-3)
            warnings.push_back({light.sourceLine, "the light direction has length " +
                                                      significantText(length, 4) +
                                                      ", not 1; it is normalised for the cosine"});
    }
    for (size_t p = 0; p < scene.polygons.size(); ++p) {
        const Polygon& polygon = scene.polygons[p];
        const int index = static_cast<int>(p);
        const glm::dvec3 &v1 = scene.vertex(index, 0), &v2 = scene.vertex(index, 1),
                         &v3 = scene.vertex(index, 2);
        if (isDegenerate(polygonNormal(v1, v2, v3), v1, v2, v3))
            warnings.push_back({polygon.sourceLine, "polygon " + std::to_string(p) +
                                                        " has no area (degenerate); it is "
                                                        "never drawn"});
    }
    return warnings;
}

} // namespace pipestep
