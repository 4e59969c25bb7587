#pragma once

#include "settings.h"

#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

namespace pipestep {

// The 4x4 affine matrices of the lecture, in homogeneous coordinates (x, y, z, 1).
// GLM stores them column-major; the comments show them in row-major maths form.

glm::mat4 translation(glm::vec3 d);
glm::mat4 scaling(glm::vec3 s);
glm::mat4 rotationX(float radians);
glm::mat4 rotationY(float radians);
glm::mat4 rotationZ(float radians);

float toRadians(float degrees);

glm::mat4 operationMatrix(const Operation& op);

// V = Rx(pitch) * Ry(yaw): turns the world so the viewer looks along +z.
glm::mat4 viewRotation(float pitchDegrees, float yawDegrees);

struct BoundingBox {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};
    bool empty = true;

    void add(glm::vec3 p);
};

// F: one scale for x, y and z and a translation, so `box` lies in 0 <= x <= W, 0 <= y <= H,
// centred and filling the window in one direction. z is scaled but not moved.
glm::mat4 fitToWindow(const BoundingBox& box, int width, int height);

// (x, y, z, 1) -> M (x, y, z, 1), dropping the 1 (every matrix here is affine).
glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p);
// A direction has w = 0: only the rotation and scale act on it.
glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d);

} // namespace pipestep
