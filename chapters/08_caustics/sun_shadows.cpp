#include "chapters/08_caustics/sun_shadows.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace water {

LightView lightView(glm::vec3 towardsLight, glm::vec3 centre, glm::vec3 halfSize) {
    // Any up that is not along the light.
    const glm::vec3 up = std::abs(towardsLight.y) > 0.99f ? glm::vec3(0.0f, 0.0f, 1.0f)
                                                          : glm::vec3(0.0f, 1.0f, 0.0f);
    const glm::mat4 view = glm::lookAt(centre + towardsLight, centre, up);
    glm::vec3 low(1e30f);
    glm::vec3 high(-1e30f);
    for (int corner = 0; corner < 8; ++corner) {
        const glm::vec3 sign((corner & 1) ? 1.0f : -1.0f, (corner & 2) ? 1.0f : -1.0f,
                             (corner & 4) ? 1.0f : -1.0f);
        const glm::vec3 p = glm::vec3(view * glm::vec4(centre + sign * halfSize, 1.0f));
        low = glm::min(low, p);
        high = glm::max(high, p);
    }
    // The view looks down -z: near is the largest z, far the smallest.
    return {view, glm::ortho(low.x, high.x, low.y, high.y, -high.z, -low.z)};
}

glm::mat4 shadowTextureMatrix(const LightView& light) {
    // Clip space [-1, 1]^3 to [0, 1]^3.
    const glm::mat4 bias = glm::translate(glm::mat4(1.0f), glm::vec3(0.5f)) *
                           glm::scale(glm::mat4(1.0f), glm::vec3(0.5f));
    return bias * light.projection * light.view;
}

}  // namespace water
