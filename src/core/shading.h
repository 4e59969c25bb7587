#pragma once

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace pipestep {

// A light after the view rotation: unit direction towards it, intensity per channel.
struct ViewLight {
    glm::dvec3 direction{0.0, 0.0, -1.0};
    glm::dvec3 intensity{1.0, 1.0, 1.0};
};

// Flat Lambert shading: O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c), R_c = reflectance/255.
// Writes cos_k = n^ . d^_k into `cosines` when it is given (one per light); per-pixel (Phong)
// shading passes none.
// Inline: it runs for every polygon, and for every pixel under Phong shading.
inline glm::dvec3 lambert(glm::dvec3 unitNormal, std::span<const ViewLight> lights,
                          glm::dvec3 ambient, glm::dvec3 reflectance,
                          std::span<double> cosines = {})
{
    glm::dvec3 light = ambient;
    for (size_t k = 0; k < lights.size(); ++k) {
        const double cosine = glm::dot(unitNormal, lights[k].direction);
        if (!cosines.empty())
            cosines[k] = cosine;
        light += lights[k].intensity * glm::max(0.0, cosine); // a face lit from behind gets none
    }
    return glm::min(glm::dvec3(1.0), light * (reflectance / 255.0));
}

// The background of the image where no polygon was drawn: the course's grey.
constexpr double backgroundGrey = 0.5;

} // namespace pipestep
