// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <cstdint>
#include <initializer_list>
#include <string>
#include <vector>

namespace pipestep {

// A light lives in the world: `direction` points towards it and need not be unit length.
struct Light {
    glm::dvec3 direction{0.0, 0.0, -1.0};
    glm::dvec3 intensity{1.0, 1.0, 1.0};
    int sourceLine = 0; // line of the scene file it came from, 0 when not from a file

    // The same light, wherever it was written.
    bool operator==(const Light& other) const
    {
        return direction == other.direction && intensity == other.intensity;
    }
};

// The most corners a polygon may have: far beyond any real face, and a bound on the work each
// face's shape check takes.
constexpr uint32_t maxPolygonCorners = 1000;

// A convex, planar polygon; its corners are Scene::indices[firstIndex ... + vertexCount).
struct Polygon {
    uint32_t firstIndex = 0;
    uint32_t vertexCount = 0;
    glm::dvec3 reflectance{200.0, 200.0, 200.0}; // 0-255 per channel, as the files write it
    int sourceLine = 0;
};

// Something worth knowing about a scene that still loads, at a line of its file (0: the file).
struct SceneWarning {
    int line = 0;
    std::string what;
};

// The input of the pipeline: polygons in model space and the lights of the file. A vertex
// that several polygons share is stored once, so it is transformed once.
struct Scene {
    std::vector<glm::dvec3> vertices; // model space, as the file wrote it
    std::vector<uint32_t> indices;    // each polygon's corners, into `vertices`
    std::vector<Polygon> polygons;
    std::vector<Light> lights;
    std::string sourcePath;                 // where it was read from, empty when built in code
    std::string format;                     // "comp261-a", "comp261-b", "obj" or "generated"
    std::vector<SceneWarning> readWarnings; // what the reader noticed and read anyway

    // Appends a polygon with vertices of its own (none shared).
    void addPolygon(std::initializer_list<glm::dvec3> modelVertices, glm::dvec3 reflectance,
                    int sourceLine = 0);
    uint32_t vertexIndex(int polygon, int k) const
    {
        return indices[polygons[polygon].firstIndex + k];
    }
    const glm::dvec3& vertex(int polygon, int k) const { return vertices[vertexIndex(polygon, k)]; }
};

} // namespace pipestep
