// SPDX-License-Identifier: MIT
#pragma once

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <cmath>
#include <span>

namespace pipestep {

// A light after the view rotation: unit direction towards it, intensity per channel.
struct ViewLight {
    glm::dvec3 direction{0.0, 0.0, -1.0};
    glm::dvec3 intensity{1.0, 1.0, 1.0};
};

// Shiny surfaces: Phong's reflection model, a highlight of strength ks (0-1, 0 for the
// lecture's matte surfaces) and exponent p (>= 1, larger for a smaller, sharper highlight).
struct Specular {
    double strength = 0.0;  // ks
    double exponent = 20.0; // p
    bool on() const { return strength > 0.0; }
    bool operator==(const Specular&) const = default;
};

// The viewer looks along +z, so the direction towards the viewer is v = (0, 0, -1). For the
// light's unit direction d and the unit normal n, the mirror direction is r = 2 (n . d) n - d,
// worked out in that order wherever it is shown.
inline glm::dvec3 mirrorDirection(glm::dvec3 unitNormal, glm::dvec3 direction, double nDotD)
{
    return 2.0 * nDotD * unitNormal - direction;
}
inline double dotView(glm::dvec3 r)
{
    return -r.z; // r . (0, 0, -1)
}
// max(0, r . v)^p, none when the light is behind the surface (n . d <= 0). A whole p (the
// usual 10, 20, 50) is multiplied out by squaring, a few multiplications where std::pow
// took a third of a Phong pixel's time.
inline double highlightPower(const Specular& specular, double nDotD, double rDotV)
{
    if (nDotD <= 0.0 || rDotV <= 0.0)
        return 0.0;
    const double p = specular.exponent;
    if (p != std::floor(p) || p > 1024.0)
        return std::pow(rDotV, p);
    double power = 1.0, square = rDotV;
    for (auto n = static_cast<unsigned>(p); n; n >>= 1, square *= square)
        if (n & 1u)
            power *= square;
    return power;
}
// A light's highlight per channel: ks I max(0, r . v)^p.
inline glm::dvec3 highlight(const Specular& specular, glm::dvec3 intensity, double nDotD,
                            double rDotV)
{
    return specular.strength * intensity * highlightPower(specular, nDotD, rDotV);
}

// Stage 4a's shading rule: with n^, the colour clamped at the end, the ambient once; each field
// a mistake that changes it.
struct ShadeRule {
    bool unitNormal = true;    // false: normal-not-normalised
    bool clampFirst = false;   // clamp-before-reflectance
    bool ambientTwice = false; // ambient-twice: O_c = (2 a_c + ...) R_c
    bool clamped = true;       // false: no-clamp, O_c left above 1

    bool operator==(const ShadeRule&) const = default;
};

// Illumination at one point of a surface:
//   O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c + sum_k ks I_kc max(0, r_k . v)^p),
// R_c = reflectance / 255; the highlight takes the light's colour, not the surface's, and is
// left out (not added as zero) when ks = 0, so a matte run is the lecture's Lambert formula.
// Writes cos_k = n^ . d^_k into `cosines` and r_k . v into `reflections` when they are given
// (one per light); per-pixel (Phong) shading passes none. `rule` carries the mistakes that
// change the sum: clamp-before-reflectance, O_c = min(1, a_c + sum_k I_kc max(0, cos_k)) R_c;
// ambient-twice, 2 a_c in place of a_c; no-clamp, no min(1, ...) at the end.
// Inline: it runs for every polygon, and for every pixel under Phong shading.
inline glm::dvec3 illumination(glm::dvec3 unitNormal, std::span<const ViewLight> lights,
                               glm::dvec3 ambient, glm::dvec3 reflectance, const Specular& specular,
                               std::span<double> cosines = {}, std::span<double> reflections = {},
                               const ShadeRule& rule = {})
{
    glm::dvec3 light = rule.ambientTwice ? ambient + ambient : ambient;
    glm::dvec3 shine(0.0);
    for (size_t k = 0; k < lights.size(); ++k) {
        const double cosine = glm::dot(unitNormal, lights[k].direction);
        if (!cosines.empty())
            cosines[k] = cosine;
        light += lights[k].intensity * glm::max(0.0, cosine); // a face lit from behind gets none
        if (specular.on()) {
            const double rDotV = dotView(mirrorDirection(unitNormal, lights[k].direction, cosine));
            if (!reflections.empty())
                reflections[k] = rDotV;
            shine += highlight(specular, lights[k].intensity, cosine, rDotV);
        }
    }
    const glm::dvec3 diffuse =
        (rule.clampFirst ? glm::min(glm::dvec3(1.0), light) : light) * (reflectance / 255.0);
    const glm::dvec3 colour = specular.on() ? diffuse + shine : diffuse;
    return rule.clamped ? glm::min(glm::dvec3(1.0), colour) : colour;
}

// Flat Lambert shading, the lecture's matte surfaces: O_c = min(1, (a_c + sum_k I_kc
// max(0, cos_k)) R_c).
inline glm::dvec3 lambert(glm::dvec3 unitNormal, std::span<const ViewLight> lights,
                          glm::dvec3 ambient, glm::dvec3 reflectance,
                          std::span<double> cosines = {})
{
    return illumination(unitNormal, lights, ambient, reflectance, Specular{}, cosines);
}

// The background of the image where no polygon was drawn: the course's grey.
constexpr double backgroundGrey = 0.5;

} // namespace pipestep
