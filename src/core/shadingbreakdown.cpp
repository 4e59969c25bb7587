#include "shadingbreakdown.h"

#include <glm/common.hpp>

#include <cmath>

namespace pipestep {

ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon)
{
    ShadingBreakdown b;
    b.ambient = trace.settings.ambient;
    b.reflectance = trace.scene->polygons[polygon].reflectance;
    b.light = b.ambient;
    b.specular = trace.settings.specular;
    const glm::dvec3 n = trace.polygons[polygon].unitNormal();
    for (int k = 0; k < trace.lightCount(); ++k) {
        LightTerm term;
        term.intensity = trace.viewLights[k].intensity;
        term.cosine = trace.cosine(polygon, k);
        term.lit = glm::max(0.0, term.cosine);
        term.contribution = term.intensity * term.lit;
        b.light += term.contribution;
        if (b.specular.on()) {
            term.mirror = mirrorDirection(n, trace.viewLights[k].direction, term.cosine);
            term.rDotV = trace.reflection(polygon, k);
            term.highlight = highlight(b.specular, term.intensity, term.cosine, term.rDotV);
            term.power = highlightPower(b.specular, term.cosine, term.rDotV);
            b.highlight += term.highlight;
        }
        b.lights.push_back(term);
    }
    b.fraction = b.reflectance / 255.0;
    // In the order stage 4a adds them, so the colour is the Trace's to the last bit.
    b.diffuse = b.light * b.fraction;
    b.unclamped = b.specular.on() ? b.diffuse + b.highlight : b.diffuse;
    b.colour = glm::min(glm::dvec3(1.0), b.unclamped);
    for (int c = 0; c < 3; ++c)
        b.clamped[c] = b.unclamped[c] > 1.0;
    return b;
}

} // namespace pipestep
