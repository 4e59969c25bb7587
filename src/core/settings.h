// SPDX-License-Identifier: MIT
#pragma once

#include "convention.h"
#include "mistakes.h"
#include "scene.h"
#include "shading.h"

#include <glm/vec3.hpp>

#include <optional>
#include <string>
#include <vector>

namespace pipestep {

enum class OperationKind { Translate, Scale, RotateX, RotateY, RotateZ };

// One model operation as the user wrote it: translate/scale use `amount`, rotations `degrees`.
struct Operation {
    OperationKind kind = OperationKind::Translate;
    glm::dvec3 amount{0.0, 0.0, 0.0};
    double degrees = 0.0;

    static Operation translate(glm::dvec3 d) { return {OperationKind::Translate, d, 0.0}; }
    static Operation scale(glm::dvec3 s) { return {OperationKind::Scale, s, 0.0}; }
    static Operation rotate(OperationKind axis, double degrees) { return {axis, {}, degrees}; }
    bool isRotation() const
    {
        return kind != OperationKind::Translate && kind != OperationKind::Scale;
    }
    bool operator==(const Operation&) const = default;
};

enum class Shading { Flat, Gouraud, Phong };

// Everything the user can set around a scene. Angles are degrees, colours 0-1.
struct Settings {
    int width = 600; // the course canvas
    int height = 600;
    std::vector<Operation> operations; // applied in this order
    double viewPitchDegrees = 0.0;     // V = Rx(pitch) * Ry(yaw)
    double viewYawDegrees = 0.0;
    std::optional<std::vector<Light>> lights; // replaces the scene's lights when set
    glm::dvec3 ambient{0.5, 0.5, 0.5};        // the lecture's (comp261's is 128/255: see below)
    bool fit = true;
    Shading shading = Shading::Flat;
    Specular specular;     // off: the lecture's matte surfaces
    Mistakes mistakes = 0; // none: the lecture's pipeline
    Convention convention = Convention::PixelCentres;

    bool operator==(const Settings&) const = default;
};

// The limits of every setting, wherever it comes from (a lesson, an option, a panel): within
// them the pipeline's arithmetic holds, with room to spare.
constexpr int maxWindowSide = 16384;
constexpr long long maxWindowPixels = 8192LL * 8192LL;
constexpr double maxCoordinate = 1e15; // a vertex, a translation, a light direction
constexpr double maxScaleFactor = 1e6; // each of a scale's x, y, z
constexpr double maxDegrees = 1e6;     // a rotation, the view's angles
constexpr double maxIntensity = 100.0; // a light's intensity per channel; ambient is 0-1
constexpr double maxSpecularExponent = 10000.0;

// What is wrong with one setting: `field` names it as the settings' JSON does ("size",
// "ambient", "operations[2]", "lights[1].intensity"), `what` says why.
struct SettingsProblem {
    std::string field;
    std::string what;
    int line = 0; // where a file gives the field, when it comes from one
};
std::optional<SettingsProblem> validate(const Settings& settings);
// The same checks for the parts, for editors that take one value at a time.
std::optional<std::string> windowSizeProblem(long long width, long long height);
std::optional<std::string> operationProblem(const Operation& op);
std::optional<std::string> lightProblem(const Light& light);
std::optional<std::string> ambientProblem(glm::dvec3 ambient);
std::optional<std::string> degreesProblem(double degrees);
std::optional<std::string> specularStrengthProblem(double strength);
std::optional<std::string> specularExponentProblem(double exponent);

// What differs from the defaults, in words ("12 x 12 window, fit off, 2 operations"); empty
// when nothing does.
std::string settingsDifferences(const Settings& settings);
// What `b` changes from `a`, in words, with b's values ("gouraud shading; fit off"); empty
// when nothing differs. settingsChange(b, a) says the same of `a`.
std::string settingsChange(const Settings& a, const Settings& b);

std::string operationName(OperationKind kind); // "translate", "rotate-x", ...
std::optional<OperationKind> operationFromName(const std::string& name);
std::string operationText(const Operation& op); // "translate 10, 0, 0", "rotate-y 30"
std::string shadingName(Shading shading);       // "flat", "gouraud", "phong"
std::optional<Shading> shadingFromName(const std::string& name);
std::string conventionName(Convention convention); // "pixel-centres", "comp261"
std::optional<Convention> conventionFromName(const std::string& name);
std::string conventionMeaning(Convention convention); // what it samples and rounds, a line
// The ambient light a run has when none is given: the lecture's 0.5, or under comp261 the
// course GUI's slider where it starts, 128 of 255 (a slider of whole levels has no 0.5).
glm::dvec3 defaultAmbient(Convention convention);
// Sets the convention; an ambient at the other convention's default takes this one's.
void setConvention(Settings& settings, Convention convention);

} // namespace pipestep
