#pragma once

#include "settings.h"

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <limits>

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
    glm::vec3 min{std::numeric_limits<float>::infinity()};
    glm::vec3 max{-std::numeric_limits<float>::infinity()};

    bool empty() const { return min.x > max.x; }
    void add(glm::vec3 p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
};

// F: one scale for x, y and z and a translation, so `box` lies in 0 <= x <= W, 0 <= y <= H,
// centred and filling the window in one direction. z is scaled but not moved.
glm::mat4 fitToWindow(const BoundingBox& box, int width, int height);

// (x, y, z, 1) -> M (x, y, z, 1), dropping the 1 (every matrix here is affine). Inline: it
// runs for every vertex.
inline glm::vec3 transformPoint(const glm::mat4& m, glm::vec3 p)
{
    return glm::vec3(m[0]) * p.x + glm::vec3(m[1]) * p.y + glm::vec3(m[2]) * p.z + glm::vec3(m[3]);
}

// A direction has w = 0: only the rotation and scale act on it.
inline glm::vec3 transformDirection(const glm::mat4& m, glm::vec3 d)
{
    return glm::vec3(m[0]) * d.x + glm::vec3(m[1]) * d.y + glm::vec3(m[2]) * d.z;
}

} // namespace pipestep
