#pragma once

#include "trace.h"

#include <glm/vec3.hpp>

#include <vector>

namespace pipestep {

// One light's part in a polygon's shading: I_k max(0, cos_k).
struct LightTerm {
    glm::vec3 intensity{0.0f};
    float cosine = 0.0f;
    float lit = 0.0f;             // max(0, cos)
    glm::vec3 contribution{0.0f}; // I_k * lit
};

// The Lambert formula for one polygon with its numbers, term by term, for display:
// O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c).
struct ShadingBreakdown {
    glm::vec3 ambient{0.0f};
    std::vector<LightTerm> lights;
    glm::vec3 light{0.0f};       // a + sum of the contributions
    glm::vec3 reflectance{0.0f}; // 0-255, as the file gives it
    glm::vec3 fraction{0.0f};    // R_c = reflectance / 255
    glm::vec3 unclamped{0.0f};   // light * R
    glm::vec3 colour{0.0f};      // min(1, unclamped): the polygon's colour in the Trace
    bool clamped[3] = {false, false, false};
};

// The same arithmetic as stage 4a, in the same order, so `colour` is the Trace's colour.
ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon);

} // namespace pipestep
