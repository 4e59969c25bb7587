// SPDX-License-Identifier: MIT
#pragma once

#include "settings.h"

#include <glm/common.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec3.hpp>

#include <limits>

namespace pipestep {

// The 4x4 affine matrices of the lecture, in homogeneous coordinates (x, y, z, 1).
// GLM stores them column-major; the comments show them in row-major maths form. Doubles
// throughout, so every number a student reads agrees with working it out by hand.

// Row r, column c (from 0) of M as the slides write it: GLM's m[c][r]. Every table, prompt
// and file that shows a matrix reads its entries through this one convention.
inline double mathsEntry(const glm::dmat4& m, int row, int column)
{
    return m[column][row];
}

glm::dmat4 translation(glm::dvec3 d);
glm::dmat4 scaling(glm::dvec3 s);
glm::dmat4 rotationX(double radians);
glm::dmat4 rotationY(double radians);
glm::dmat4 rotationZ(double radians);

double toRadians(double degrees);

glm::dmat4 operationMatrix(const Operation& op);

// V = Rx(pitch) * Ry(yaw): turns the world so the viewer looks along +z.
glm::dmat4 viewRotation(double pitchDegrees, double yawDegrees);

struct BoundingBox {
    glm::dvec3 min{std::numeric_limits<double>::infinity()};
    glm::dvec3 max{-std::numeric_limits<double>::infinity()};

    bool empty() const { return min.x > max.x; }
    void add(glm::dvec3 p)
    {
        min = glm::min(min, p);
        max = glm::max(max, p);
    }
};

// F: one scale for x, y and z and a translation, so `box` lies in 0 <= x <= W, 0 <= y <= H,
// centred and filling the window in one direction. z is scaled but not moved.
glm::dmat4 fitToWindow(const BoundingBox& box, int width, int height);

// (x, y, z, 1) -> M (x, y, z, 1), dropping the 1 (every matrix here is affine). Inline: it
// runs for every vertex.
inline glm::dvec3 transformPoint(const glm::dmat4& m, glm::dvec3 p)
{
    return glm::dvec3(m[0]) * p.x + glm::dvec3(m[1]) * p.y + glm::dvec3(m[2]) * p.z +
           glm::dvec3(m[3]);
}

// A direction has w = 0: only the rotation and scale act on it.
inline glm::dvec3 transformDirection(const glm::dmat4& m, glm::dvec3 d)
{
    return glm::dvec3(m[0]) * d.x + glm::dvec3(m[1]) * d.y + glm::dvec3(m[2]) * d.z;
}

} // namespace pipestep
