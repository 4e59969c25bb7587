#include "shading.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

namespace pipestep {

glm::vec3 lambert(glm::vec3 unitNormal, std::span<const ViewLight> lights, glm::vec3 ambient,
                  glm::vec3 reflectance, std::span<float> cosines)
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

} // namespace pipestep
