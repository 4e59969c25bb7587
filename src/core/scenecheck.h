// SPDX-License-Identifier: MIT
#pragma once

#include "scene.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace pipestep {

// What is wrong with a polygon of more than three vertices, if anything: the pipeline's
// edge lists and normals assume convex, planar polygons. Empty when it is fine.
std::string polygonShapeProblem(const glm::dvec3* modelVertices, int count);

// Things worth knowing about a scene that still loads: a light that is not unit length, a
// polygon with no area.
struct SceneWarning {
    int line = 0;
    std::string what;
};
std::vector<SceneWarning> sceneWarnings(const Scene& scene);

} // namespace pipestep
