// SPDX-License-Identifier: MIT
#pragma once

#include "scene.h"

#include <glm/vec3.hpp>

#include <cstdint>
#include <vector>

namespace pipestep {

// A polygon's vertices where they lie, vertices[corners[0]] ... vertices[corners[count - 1]]:
// the stages read them in place rather than copying each polygon out first.
struct PolygonCorners {
    const glm::dvec3* vertices;
    const uint32_t* corners;
    int count;

    const glm::dvec3& operator[](int k) const { return vertices[corners[k]]; }
};

// Polygon `polygon`'s corners among `vertices` (the scene's, through some matrix).
inline PolygonCorners cornersOf(const Scene& scene, const std::vector<glm::dvec3>& vertices,
                                const Polygon& polygon)
{
    return {vertices.data(), &scene.indices[polygon.firstIndex],
            static_cast<int>(polygon.vertexCount)};
}

} // namespace pipestep
