// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>

namespace pipestep {

// A polygon's vertices where they lie, vertices[corners[0]] ... vertices[corners[count - 1]]:
// the stages read them in place rather than copying each polygon out first.
struct PolygonCorners {
    const glm::dvec3* vertices;
    const uint32_t* corners;
    int count;

    const glm::dvec3& operator[](int k) const { return vertices[corners[k]]; }
};

} // namespace pipestep
