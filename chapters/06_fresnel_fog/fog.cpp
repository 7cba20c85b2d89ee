#include "chapters/06_fresnel_fog/fog.hpp"

#include <glm/exponential.hpp>

#include <algorithm>
#include <cmath>

namespace water {

float linearFog(float distance, float start, float end) {
    if (end <= start) {
        return distance < start ? 1.0f : 0.0f;
    }
    return std::clamp((end - distance) / (end - start), 0.0f, 1.0f);
}

float expFog(float distance, float density) {
    return std::exp(-density * distance);
}

float exp2Fog(float distance, float density) {
    const float x = density * distance;
    return std::exp(-x * x);
}

float skyFog(float directionY, float skyHeight) {
    // smoothstep(0, h, y) written out, as GLSL defines it.
    const float t = std::clamp(directionY / std::max(skyHeight, 1e-4f), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

glm::vec3 clearWaterAbsorption() {
    return {0.340f, 0.0565f, 0.00922f};  // Pope & Fry 1997 at 650, 550, 450 nm, in 1/m
}

glm::vec3 beerLambertTransmittance(glm::vec3 sigma, float distance) {
    return glm::exp(-sigma * distance);
}

}  // namespace water
