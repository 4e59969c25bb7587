#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <string>

namespace pipestep {

// What stage 3 decided for a polygon, checked in this order: degenerate, culled, clipped.
enum class PolygonStatus : uint8_t { Visible, Culled, Degenerate, Clipped };

std::string statusName(PolygonStatus status); // "visible", "culled", ...

// n = (v2 - v1) x (v3 - v2), the lecture's normal from the first three vertices.
glm::vec3 polygonNormal(glm::vec3 v1, glm::vec3 v2, glm::vec3 v3);

// No area up to rounding: |n| <= 1e-6 |v2 - v1| |v3 - v2|. Never produces a NaN.
bool isDegenerate(glm::vec3 normal, glm::vec3 v1, glm::vec3 v2, glm::vec3 v3);
constexpr float degenerateTolerance = 1e-6f;

// The viewer looks along +z, so a face whose normal has n.z > 0 faces away.
inline bool isFacingAway(glm::vec3 normal)
{
    return normal.z > 0.0f;
}

// Wholly outside 0 <= x < W, 0 <= y < H: no part of the polygon has area in the window.
bool isOutsideWindow(const glm::vec3* screenVertices, int count, int width, int height);

// Stage 3 for one polygon in screen space; `normal` receives n whatever the outcome.
PolygonStatus classifyPolygon(const glm::vec3* screenVertices, int count, int width, int height,
                              glm::vec3& normal);

} // namespace pipestep
