#include "cull.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>

namespace pipestep {

std::string statusName(PolygonStatus status)
{
    switch (status) {
    case PolygonStatus::Visible:
        return "visible";
    case PolygonStatus::Culled:
        return "culled";
    case PolygonStatus::Degenerate:
        return "degenerate";
    case PolygonStatus::Clipped:
        return "clipped";
    }
    return "?";
}

glm::vec3 polygonNormal(glm::vec3 v1, glm::vec3 v2, glm::vec3 v3)
{
    return glm::cross(v2 - v1, v3 - v2);
}

bool isDegenerate(glm::vec3 normal, glm::vec3 v1, glm::vec3 v2, glm::vec3 v3)
{
    // Relative to the edge lengths, so the test means the same at any scale.
    return glm::length(normal) <= degenerateTolerance * glm::length(v2 - v1) * glm::length(v3 - v2);
}

bool isOutsideWindow(const glm::vec3* screenVertices, int count, int width, int height)
{
    float minX = screenVertices[0].x, maxX = minX;
    float minY = screenVertices[0].y, maxY = minY;
    for (int k = 1; k < count; ++k) {
        minX = std::min(minX, screenVertices[k].x);
        maxX = std::max(maxX, screenVertices[k].x);
        minY = std::min(minY, screenVertices[k].y);
        maxY = std::max(maxY, screenVertices[k].y);
    }
    return maxX <= 0.0f || minX >= width || maxY <= 0.0f || minY >= height;
}

PolygonStatus classifyPolygon(const glm::vec3* screenVertices, int count, int width, int height,
                              glm::vec3& normal)
{
    const glm::vec3 v1 = screenVertices[0], v2 = screenVertices[1], v3 = screenVertices[2];
    normal = polygonNormal(v1, v2, v3);
    if (isDegenerate(normal, v1, v2, v3))
        return PolygonStatus::Degenerate;
    if (isFacingAway(normal))
        return PolygonStatus::Culled;
    if (isOutsideWindow(screenVertices, count, width, height))
        return PolygonStatus::Clipped;
    return PolygonStatus::Visible;
}

} // namespace pipestep
