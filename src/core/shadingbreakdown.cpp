#include "shadingbreakdown.h"

#include <glm/common.hpp>

namespace pipestep {

ShadingBreakdown shadingBreakdown(const Trace& trace, int polygon)
{
    ShadingBreakdown b;
    const PolygonRecord& record = trace.polygons[polygon];
    b.ambient = trace.settings.ambient;
    b.reflectance = trace.scene->polygons[polygon].reflectance;
    b.light = b.ambient;
    for (int k = 0; k < trace.lightCount(); ++k) {
        LightTerm term;
        term.intensity = trace.viewLights[k].intensity;
        term.cosine = glm::dot(record.unitNormal, trace.viewLights[k].direction);
        term.lit = glm::max(0.0f, term.cosine);
        term.contribution = term.intensity * term.lit;
        b.light += term.contribution;
        b.lights.push_back(term);
    }
    b.fraction = b.reflectance / 255.0f;
    b.unclamped = b.light * b.fraction;
    b.colour = glm::min(glm::vec3(1.0f), b.unclamped);
    for (int c = 0; c < 3; ++c)
        b.clamped[c] = b.unclamped[c] > 1.0f;
    return b;
}

} // namespace pipestep
