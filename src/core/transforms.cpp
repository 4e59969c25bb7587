// SPDX-License-Identifier: MIT
#include "transforms.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pipestep {

// | 1 0 0 dx |
// | 0 1 0 dy |
// | 0 0 1 dz |
// | 0 0 0 1  |
glm::dmat4 translation(glm::dvec3 d)
{
    glm::dmat4 m(1.0);
    m[3][0] = d.x;
    m[3][1] = d.y;
    m[3][2] = d.z;
    return m;
}

// | sx 0  0  0 |
// | 0  sy 0  0 |
// | 0  0  sz 0 |
// | 0  0  0  1 |
glm::dmat4 scaling(glm::dvec3 s)
{
    glm::dmat4 m(1.0);
    m[0][0] = s.x;
    m[1][1] = s.y;
    m[2][2] = s.z;
    return m;
}

// | 1 0    0     0 |
// | 0 cos -sin   0 |
// | 0 sin  cos   0 |
// | 0 0    0     1 |
glm::dmat4 rotationX(double radians)
{
    const double c = std::cos(radians), s = std::sin(radians);
    glm::dmat4 m(1.0);
    m[1][1] = c;
    m[2][1] = -s;
    m[1][2] = s;
    m[2][2] = c;
    return m;
}

// |  cos 0 sin 0 |
// |  0   1 0   0 |
// | -sin 0 cos 0 |
// |  0   0 0   1 |
glm::dmat4 rotationY(double radians)
{
    const double c = std::cos(radians), s = std::sin(radians);
    glm::dmat4 m(1.0);
    m[0][0] = c;
    m[2][0] = s;
    m[0][2] = -s;
    m[2][2] = c;
    return m;
}

// | cos -sin 0 0 |
// | sin  cos 0 0 |
// | 0    0   1 0 |
// | 0    0   0 1 |
glm::dmat4 rotationZ(double radians)
{
    const double c = std::cos(radians), s = std::sin(radians);
    glm::dmat4 m(1.0);
    m[0][0] = c;
    m[1][0] = -s;
    m[0][1] = s;
    m[1][1] = c;
    return m;
}

double toRadians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

glm::dmat4 operationMatrix(const Operation& op)
{
    switch (op.kind) {
    case OperationKind::Translate:
        return translation(op.amount);
    case OperationKind::Scale:
        return scaling(op.amount);
    case OperationKind::RotateX:
        return rotationX(toRadians(op.degrees));
    case OperationKind::RotateY:
        return rotationY(toRadians(op.degrees));
    case OperationKind::RotateZ:
        return rotationZ(toRadians(op.degrees));
    }
    return glm::dmat4(1.0);
}

glm::dmat4 viewRotation(double pitchDegrees, double yawDegrees)
{
    return rotationX(toRadians(pitchDegrees)) * rotationY(toRadians(yawDegrees));
}

// | s 0 0 tx |   s = min(W / width, H / height) of the box
// | 0 s 0 ty |   tx, ty centre the scaled box in the window
// | 0 0 s 0  |
// | 0 0 0 1  |
glm::dmat4 fitToWindow(const BoundingBox& box, int width, int height)
{
    if (box.empty())
        return glm::dmat4(1.0);
    const double boxWidth = box.max.x - box.min.x;
    const double boxHeight = box.max.y - box.min.y;
    double s = 1.0;
    if (boxWidth > 0.0 && boxHeight > 0.0)
        s = std::min(width / boxWidth, height / boxHeight);
    else if (boxWidth > 0.0)
        s = width / boxWidth;
    else if (boxHeight > 0.0)
        s = height / boxHeight;
    const double tx = (width - s * boxWidth) / 2.0 - s * box.min.x;
    const double ty = (height - s * boxHeight) / 2.0 - s * box.min.y;
    glm::dmat4 m = scaling(glm::dvec3(s));
    m[3][0] = tx;
    m[3][1] = ty;
    return m;
}

} // namespace pipestep
