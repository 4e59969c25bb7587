#include "shadingbreakdown.h"

#include <glm/common.hpp>

namespace pipestep {

ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon)
{
    ShadingBreakdown b;
    b.ambient = trace.settings.ambient;
    b.reflectance = trace.scene->polygons[polygon].reflectance;
    b.light = b.ambient;
    for (int k = 0; k < trace.lightCount(); ++k) {
        LightTerm term;
        term.intensity = trace.viewLights[k].intensity;
        term.cosine = trace.cosine(polygon, k);
        term.lit = glm::max(0.0, term.cosine);
        term.contribution = term.intensity * term.lit;
        b.light += term.contribution;
        b.lights.push_back(term);
    }
    b.fraction = b.reflectance / 255.0;
    b.unclamped = b.light * b.fraction;
    b.colour = glm::min(glm::dvec3(1.0), b.unclamped);
    for (int c = 0; c < 3; ++c)
        b.clamped[c] = b.unclamped[c] > 1.0;
    return b;
}

} // namespace pipestep
