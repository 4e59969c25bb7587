// SPDX-License-Identifier: MIT
#include "scene.h"

namespace pipestep {

void Scene::addPolygon(std::initializer_list<glm::dvec3> modelVertices, glm::dvec3 reflectance,
                       int sourceLine)
{
    Polygon polygon;
    polygon.firstIndex = static_cast<uint32_t>(indices.size());
    polygon.vertexCount = static_cast<uint32_t>(modelVertices.size());
    polygon.reflectance = reflectance;
    polygon.sourceLine = sourceLine;
    for (const glm::dvec3& v : modelVertices) {
        indices.push_back(static_cast<uint32_t>(vertices.size()));
        vertices.push_back(v);
    }
    polygons.push_back(polygon);
}

} // namespace pipestep
