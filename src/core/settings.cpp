// SPDX-License-Identifier: MIT
#include "settings.h"

#include "numbertext.h"
#include "runrules.h"

#include <cmath>

namespace pipestep {

namespace {

std::string limitText(double limit)
{
    return significantText(limit, 3);
}

bool within(double value, double limit)
{
    return std::isfinite(value) && std::abs(value) <= limit;
}

} // namespace

std::optional<std::string> windowSizeProblem(long long width, long long height)
{
    if (width < 1 || height < 1 || width > maxWindowSide || height > maxWindowSide ||
        width * height > maxWindowPixels)
        return "a window is 1 to " + std::to_string(maxWindowSide) +
               " pixels a side and at most 8192x8192 pixels in all";
    return std::nullopt;
}

std::optional<std::string> degreesProblem(double degrees)
{
    if (!within(degrees, maxDegrees))
        return "an angle is at most " + limitText(maxDegrees) + " degrees either way, not " +
               significantText(degrees, 6);
    return std::nullopt;
}

std::optional<std::string> operationProblem(const Operation& op)
{
    if (op.isRotation())
        return degreesProblem(op.degrees);
    const bool scale = op.kind == OperationKind::Scale;
    const double limit = scale ? maxScaleFactor : maxCoordinate;
    for (int i = 0; i < 3; ++i)
        if (!within(op.amount[i], limit))
            return std::string(scale ? "a scale factor" : "a translation") + " is at most " +
                   limitText(limit) + " either way, not " + significantText(op.amount[i], 6);
    return std::nullopt;
}

std::optional<std::string> lightProblem(const Light& light)
{
    for (int i = 0; i < 3; ++i)
        if (!within(light.direction[i], maxCoordinate))
            return "a light's direction is at most " + limitText(maxCoordinate) +
                   " either way in each of x, y, z, not " + significantText(light.direction[i], 6);
    if (light.direction == glm::dvec3(0.0))
        return std::string("a light's direction (0, 0, 0) points nowhere");
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(light.intensity[i]) || light.intensity[i] < 0 ||
            light.intensity[i] > maxIntensity)
            return "a light's intensity is 0 to " + limitText(maxIntensity) +
                   " in each channel, not " + significantText(light.intensity[i], 6);
    return std::nullopt;
}

std::optional<std::string> ambientProblem(glm::dvec3 ambient)
{
    for (int i = 0; i < 3; ++i)
        if (!std::isfinite(ambient[i]) || ambient[i] < 0 || ambient[i] > 1)
            return "ambient light is 0 to 1 in each channel, not " + significantText(ambient[i], 6);
    return std::nullopt;
}

std::optional<std::string> specularStrengthProblem(double strength)
{
    if (!std::isfinite(strength) || strength < 0 || strength > 1)
        return "the highlight's strength ks is 0 to 1, not " + significantText(strength, 6);
    return std::nullopt;
}

std::optional<std::string> specularExponentProblem(double exponent)
{
    if (!std::isfinite(exponent) || exponent < 1 || exponent > maxSpecularExponent)
        return "the highlight's exponent p is 1 to " + numberText(maxSpecularExponent) + ", not " +
               significantText(exponent, 6);
    return std::nullopt;
}

std::optional<SettingsProblem> validate(const Settings& s)
{
    if (auto why = windowSizeProblem(s.width, s.height))
        return SettingsProblem{"size", *why};
    for (size_t i = 0; i < s.operations.size(); ++i)
        if (auto why = operationProblem(s.operations[i]))
            return SettingsProblem{"operations[" + std::to_string(i + 1) + "]", *why};
    if (auto why = degreesProblem(s.viewPitchDegrees))
        return SettingsProblem{"view.rotate_x_degrees", *why};
    if (auto why = degreesProblem(s.viewYawDegrees))
        return SettingsProblem{"view.rotate_y_degrees", *why};
    if (s.lights)
        for (size_t i = 0; i < s.lights->size(); ++i)
            if (auto why = lightProblem((*s.lights)[i]))
                return SettingsProblem{"lights[" + std::to_string(i + 1) + "]", *why};
    if (auto why = ambientProblem(s.ambient))
        return SettingsProblem{"ambient", *why};
    if (auto why = specularStrengthProblem(s.specular.strength))
        return SettingsProblem{"specular.strength", *why};
    if (auto why = specularExponentProblem(s.specular.exponent))
        return SettingsProblem{"specular.exponent", *why};
    if (auto why = mistakesConflict(s.mistakes))
        return SettingsProblem{"mistakes", *why};
    return std::nullopt;
}

std::string settingsDifferences(const Settings& s)
{
    const Settings defaults;
    std::vector<std::string> parts;
    if (s.width != defaults.width || s.height != defaults.height)
        parts.push_back(std::to_string(s.width) + " x " + std::to_string(s.height) + " window");
    if (!s.operations.empty())
        parts.push_back(std::to_string(s.operations.size()) +
                        (s.operations.size() == 1 ? " operation" : " operations"));
    if (s.viewPitchDegrees != 0 || s.viewYawDegrees != 0)
        parts.push_back("view rotate-x " + numberText(s.viewPitchDegrees) + ", rotate-y " +
                        numberText(s.viewYawDegrees));
    if (s.lights)
        parts.push_back("lights of their own");
    if (s.ambient != defaults.ambient)
        parts.push_back("ambient " + numberText(s.ambient.r) + ", " + numberText(s.ambient.g) +
                        ", " + numberText(s.ambient.b));
    if (!s.fit)
        parts.push_back("fit off");
    if (s.shading != defaults.shading)
        parts.push_back(shadingName(s.shading) + " shading");
    if (s.specular.on())
        parts.push_back("shiny (ks " + numberText(s.specular.strength) + ", p " +
                        numberText(s.specular.exponent) + ")");
    if (s.mistakes)
        parts.push_back("mistakes on purpose: " + mistakesText(s.mistakes));
    if (s.convention != defaults.convention)
        parts.push_back("the " + conventionName(s.convention) + " convention");
    std::string text;
    for (size_t i = 0; i < parts.size(); ++i)
        text += (i ? ", " : "") + parts[i];
    return text;
}

namespace {
std::string operationsText(const std::vector<Operation>& operations)
{
    if (operations.empty())
        return "no operations";
    std::string text = "the operations ";
    for (size_t i = 0; i < operations.size(); ++i)
        text += (i ? ", then " : "") + operationText(operations[i]);
    return text;
}
} // namespace

std::string settingsChange(const Settings& a, const Settings& b)
{
    std::vector<std::string> parts;
    if (a.width != b.width || a.height != b.height)
        parts.push_back("a " + std::to_string(b.width) + " x " + std::to_string(b.height) +
                        " window");
    if (a.operations != b.operations) {
        // One operation changed: that one, by its number; else the whole list.
        std::vector<size_t> changed;
        for (size_t i = 0; i < a.operations.size() && a.operations.size() == b.operations.size();
             ++i)
            if (!(a.operations[i] == b.operations[i]))
                changed.push_back(i);
        parts.push_back(changed.size() == 1 ? "operation " + std::to_string(changed[0] + 1) + " " +
                                                  operationText(b.operations[changed[0]])
                                            : operationsText(b.operations));
    }
    if (a.viewPitchDegrees != b.viewPitchDegrees || a.viewYawDegrees != b.viewYawDegrees)
        parts.push_back("the view rotate-x " + numberText(b.viewPitchDegrees) + ", rotate-y " +
                        numberText(b.viewYawDegrees));
    if (a.lights != b.lights)
        parts.push_back(b.lights ? "lights of its own" : "the scene's lights");
    if (a.ambient != b.ambient)
        parts.push_back("ambient " + numberText(b.ambient.r) + ", " + numberText(b.ambient.g) +
                        ", " + numberText(b.ambient.b));
    if (a.fit != b.fit)
        parts.push_back(b.fit ? "fit on" : "fit off");
    if (a.shading != b.shading)
        parts.push_back(shadingName(b.shading) + " shading");
    if (!(a.specular == b.specular))
        parts.push_back(b.specular.on() ? "a highlight of ks " + numberText(b.specular.strength) +
                                              ", p " + numberText(b.specular.exponent)
                                        : std::string("no highlight"));
    if (a.mistakes != b.mistakes) {
        const std::string names = mistakesText(b.mistakes);
        const bool several = names.find(',') != std::string::npos;
        parts.push_back(b.mistakes ? (several ? "the mistakes " : "the mistake ") + names
                                   : std::string("no mistakes"));
    }
    if (a.convention != b.convention)
        parts.push_back("the " + conventionName(b.convention) + " convention");
    std::string text;
    for (size_t i = 0; i < parts.size(); ++i)
        text += (i ? "; " : "") + parts[i];
    return text;
}

std::string operationName(OperationKind kind)
{
    switch (kind) {
    case OperationKind::Translate:
        return "translate";
    case OperationKind::Scale:
        return "scale";
    case OperationKind::RotateX:
        return "rotate-x";
    case OperationKind::RotateY:
        return "rotate-y";
    case OperationKind::RotateZ:
        return "rotate-z";
    }
    return "?";
}

std::optional<OperationKind> operationFromName(const std::string& name)
{
    for (OperationKind k : {OperationKind::Translate, OperationKind::Scale, OperationKind::RotateX,
                            OperationKind::RotateY, OperationKind::RotateZ})
        if (operationName(k) == name)
            return k;
    return std::nullopt;
}

std::string operationText(const Operation& op)
{
    if (!op.isRotation())
        return operationName(op.kind) + " " + numberText(op.amount.x) + ", " +
               numberText(op.amount.y) + ", " + numberText(op.amount.z);
    return operationName(op.kind) + " " + numberText(op.degrees);
}

std::string shadingName(Shading shading)
{
    switch (shading) {
    case Shading::Flat:
        return "flat";
    case Shading::Gouraud:
        return "gouraud";
    case Shading::Phong:
        return "phong";
    }
    return "?";
}

std::string conventionName(Convention convention)
{
    return convention == Convention::Comp261 ? "comp261" : "pixel-centres";
}

std::optional<Convention> conventionFromName(const std::string& name)
{
    for (Convention c : {Convention::PixelCentres, Convention::Comp261})
        if (conventionName(c) == name)
            return c;
    return std::nullopt;
}

std::string conventionMeaning(Convention convention)
{
    return convention == Convention::Comp261
               ? "the COMP261 assignment's: rows and pixels sampled at whole y and x, rows "
                 "ceil(ymin) to floor(ymax) in the edge list and ymin <= y < ymax drawn, pixels "
                 "xL <= x < xR, colours truncated to 8 bits"
               : "the lecture's: pixel (x, y) sampled at its centre (x + 0.5, y + 0.5), rows "
                 "ymin <= y + 0.5 < ymax, pixels xL <= x + 0.5 < xR, colours rounded to 8 bits";
}

glm::dvec3 defaultAmbient(Convention convention)
{
    return glm::dvec3(convention == Convention::Comp261 ? 128.0 / 255.0 : 0.5);
}

void setConvention(Settings& settings, Convention convention)
{
    for (Convention other : {Convention::PixelCentres, Convention::Comp261})
        if (other != convention && settings.ambient == defaultAmbient(other))
            settings.ambient = defaultAmbient(convention);
    settings.convention = convention;
}

std::optional<Shading> shadingFromName(const std::string& name)
{
    for (Shading s : {Shading::Flat, Shading::Gouraud, Shading::Phong})
        if (shadingName(s) == name)
            return s;
    return std::nullopt;
}

} // namespace pipestep
