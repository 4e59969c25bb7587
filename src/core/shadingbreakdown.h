// SPDX-License-Identifier: MIT
#pragma once

#include "trace.h"

#include <glm/vec3.hpp>

#include <vector>

namespace pipestep {

// One light's part in a polygon's shading: I_k max(0, cos_k), and on a shiny surface its
// highlight ks I_k max(0, r_k . v)^p.
struct LightTerm {
    glm::dvec3 intensity{0.0};
    double cosine = 0.0;
    double lit = 0.0;             // max(0, cos)
    glm::dvec3 contribution{0.0}; // I_k * lit
    glm::dvec3 mirror{0.0};       // r_k = 2 (n^ . d^_k) n^ - d^_k
    double rDotV = 0.0;           // r_k . v
    double power = 0.0;           // max(0, r_k . v)^p, 0 when lit from behind
    glm::dvec3 highlight{0.0};    // ks I_k power
};

// The illumination formula for one polygon with its numbers, term by term, for display:
// O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c [+ sum_k ks I_kc max(0, r_k . v)^p]).
struct ShadingBreakdown {
    glm::dvec3 ambient{0.0};
    std::vector<LightTerm> lights;
    glm::dvec3 light{0.0};       // a + sum of the contributions (2 a + ... under ambient-twice)
    ShadeRule rule;              // the run's: the mistakes that change the sum
    bool clampFirst = false;     // clamp-before-reflectance: the light clamped before x R
    glm::dvec3 lightUsed{0.0};   // light, or min(1, light) when clampFirst
    glm::dvec3 reflectance{0.0}; // 0-255, as the file gives it
    glm::dvec3 fraction{0.0};    // R_c = reflectance / 255
    glm::dvec3 diffuse{0.0};     // lightUsed * R
    Specular specular;           // off for the lecture's matte surfaces
    glm::dvec3 highlight{0.0};   // the sum of the lights' highlights
    glm::dvec3 unclamped{0.0};   // diffuse + highlight
    glm::dvec3 colour{0.0};      // min(1, unclamped), or unclamped under no-clamp: the Trace's
    bool clamped[3] = {false, false, false};
};

// The sum of stage 4a with the Trace's cosines, in the same order, so `colour` is the Trace's
// colour.
ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon);

// The same at one point of a surface with its own unit normal n^ (Phong's at a pixel; n as it
// is in a normal-not-normalised run): the
// cosines and r . v worked out as illumination() works them, in its order, so `colour` is the
// colour the pipeline wrote there, before it was stored as floats.
ShadingBreakdown shadingBreakdownAt(const Trace& trace, glm::dvec3 unitNormal,
                                    glm::dvec3 reflectance);

} // namespace pipestep
