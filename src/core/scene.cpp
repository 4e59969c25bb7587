#include "scene.h"

namespace pipestep {

void Scene::addPolygon(std::initializer_list<glm::vec3> modelVertices, glm::vec3 reflectance,
                       int sourceLine)
{
    Polygon polygon;
    polygon.firstVertex = static_cast<uint32_t>(vertices.size());
    polygon.vertexCount = static_cast<uint32_t>(modelVertices.size());
    polygon.reflectance = reflectance;
    polygon.sourceLine = sourceLine;
    vertices.insert(vertices.end(), modelVertices.begin(), modelVertices.end());
    polygons.push_back(polygon);
}

} // namespace pipestep
