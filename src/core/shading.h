#pragma once

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/vec3.hpp>

#include <span>

namespace pipestep {

// A light after the view rotation: unit direction towards it, intensity per channel.
struct ViewLight {
    glm::vec3 direction{0.0f, 0.0f, -1.0f};
    glm::vec3 intensity{1.0f, 1.0f, 1.0f};
};

// Flat Lambert shading: O_c = min(1, (a_c + sum_k I_kc max(0, cos_k)) R_c), R_c = reflectance/255.
// Writes cos_k = n^ . d^_k into `cosines` when it is given (one per light); per-pixel (Phong)
// shading passes none.
// Inline: it runs for every polygon, and for every pixel under Phong shading.
inline glm::vec3 lambert(glm::vec3 unitNormal, std::span<const ViewLight> lights, glm::vec3 ambient,
                         glm::vec3 reflectance, std::span<float> cosines = {})
{
    glm::vec3 light = ambient;
    for (size_t k = 0; k < lights.size(); ++k) {
        const float cosine = glm::dot(unitNormal, lights[k].direction);
        if (!cosines.empty())
            cosines[k] = cosine;
        light += lights[k].intensity * glm::max(0.0f, cosine); // a face lit from behind gets none
    }
    return glm::min(glm::vec3(1.0f), light * (reflectance / 255.0f));
}

// The background of the image where no polygon was drawn: the course's grey.
constexpr float backgroundGrey = 0.5f;

} // namespace pipestep
