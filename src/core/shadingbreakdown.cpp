// SPDX-License-Identifier: MIT
#include "shadingbreakdown.h"

#include <glm/common.hpp>

#include <cmath>

namespace pipestep {

namespace {

// The sum of the terms once each light's cosine and r . v are known.
ShadingBreakdown sum(const Trace& trace, glm::dvec3 n, glm::dvec3 reflectance,
                     const std::vector<double>& cosines, const std::vector<double>& reflections)
{
    ShadingBreakdown b;
    b.ambient = trace.settings.ambient;
    b.reflectance = reflectance;
    b.rule = trace.rules.shade;
    b.light = b.rule.ambientTwice ? b.ambient + b.ambient : b.ambient;
    b.specular = trace.settings.specular;
    for (int k = 0; k < trace.lightCount(); ++k) {
        LightTerm term;
        term.intensity = trace.viewLights[k].intensity;
        term.cosine = cosines[k];
        term.lit = glm::max(0.0, term.cosine);
        term.contribution = term.intensity * term.lit;
        b.light += term.contribution;
        if (b.specular.on()) {
            term.mirror = mirrorDirection(n, trace.viewLights[k].direction, term.cosine);
            term.rDotV = reflections[k];
            term.power = highlightPower(b.specular, term.cosine, term.rDotV);
            term.highlight = b.specular.strength * term.intensity * term.power; // as highlight()
            b.highlight += term.highlight;
        }
        b.lights.push_back(term);
    }
    b.fraction = b.reflectance / 255.0;
    b.clampFirst = trace.rules.shade.clampFirst;
    b.lightUsed = b.clampFirst ? glm::min(glm::dvec3(1.0), b.light) : b.light;
    // In the order stage 4a adds them, so the colour is the Trace's to the last bit.
    b.diffuse = b.lightUsed * b.fraction;
    b.unclamped = b.specular.on() ? b.diffuse + b.highlight : b.diffuse;
    b.colour = b.rule.clamped ? glm::min(glm::dvec3(1.0), b.unclamped) : b.unclamped;
    for (int c = 0; c < 3; ++c)
        b.clamped[c] = b.rule.clamped && b.unclamped[c] > 1.0;
    return b;
}

} // namespace

ShadingBreakdown shadingBreakdownAt(const Trace& trace, glm::dvec3 unitNormal,
                                    glm::dvec3 reflectance)
{
    std::vector<double> cosines(trace.lightCount()), reflections(trace.lightCount());
    illumination(unitNormal, trace.viewLights, trace.settings.ambient, reflectance,
                 trace.settings.specular, cosines, reflections, trace.rules.shade);
    return sum(trace, unitNormal, reflectance, cosines, reflections);
}

ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon)
{
    std::vector<double> cosines(trace.lightCount()), reflections(trace.lightCount());
    for (int k = 0; k < trace.lightCount(); ++k) {
        cosines[k] = trace.cosine(polygon, k);
        reflections[k] = trace.shiny() ? trace.reflection(polygon, k) : 0.0;
    }
    return sum(trace, trace.polygons[polygon].shadingNormal(trace.rules.shade),
               trace.scene->polygons[polygon].reflectance, cosines, reflections);
}

} // namespace pipestep
