// SPDX-License-Identifier: MIT
#pragma once

#include "scene.h"

#include <glm/vec3.hpp>

#include <string>
#include <vector>

namespace pipestep {

// What is wrong with a polygon, if anything: the pipeline's edge lists and normals assume
// convex, planar polygons (`planarToo`: an OBJ face drawn as triangles need not be), and a
// normal a double can hold. Empty when it is fine; a degenerate one is the pipeline's to say.
std::string polygonShapeProblem(const glm::dvec3* modelVertices, int count, bool planarToo = true);

// How far a polygon's corners are off one plane, when more than rounding: "not planar: vertex 4
// is 1.18 off the plane its corners lie in most nearly". Empty when it is planar.
std::string planarityProblem(const glm::dvec3* modelVertices, int count);

// Things worth knowing about a scene that still loads: what its reader noticed (a material
// file missing), a light that is not unit length, a polygon with no area.
std::vector<SceneWarning> sceneWarnings(const Scene& scene);

} // namespace pipestep
