#pragma once

#include "scene.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pipestep {

enum class OperationKind { Translate, Scale, RotateX, RotateY, RotateZ };

// One model operation as the user wrote it: translate/scale use `amount`, rotations `degrees`.
struct Operation {
    OperationKind kind = OperationKind::Translate;
    glm::vec3 amount{0.0f, 0.0f, 0.0f};
    float degrees = 0.0f;

    static Operation translate(glm::vec3 d) { return {OperationKind::Translate, d, 0.0f}; }
    static Operation scale(glm::vec3 s) { return {OperationKind::Scale, s, 0.0f}; }
    static Operation rotate(OperationKind axis, float degrees) { return {axis, {}, degrees}; }
};

enum class Shading { Flat, Gouraud, Phong };

// Everything the user can set around a scene. Angles are degrees, colours 0-1.
struct Settings {
    int width = 600; // the course canvas
    int height = 600;
    std::vector<Operation> operations; // applied in this order
    float viewPitchDegrees = 0.0f;     // V = Rx(pitch) * Ry(yaw)
    float viewYawDegrees = 0.0f;
    std::optional<std::vector<Light>> lights; // replaces the scene's lights when set
    glm::vec3 ambient{0.5f, 0.5f, 0.5f};      // the course's ambient slider default, 128 of 255
    bool fit = true;
    Shading shading = Shading::Flat;
};

constexpr int maxWindowSide = 16384;

std::string operationName(OperationKind kind);  // "translate", "rotate-x", ...
std::string operationText(const Operation& op); // "translate 10, 0, 0", "rotate-y 30"
std::string shadingName(Shading shading);       // "flat", "gouraud", "phong"
std::optional<Shading> shadingFromName(const std::string& name);

} // namespace pipestep
