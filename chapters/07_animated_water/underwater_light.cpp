#include "chapters/07_animated_water/underwater_light.hpp"

#include "chapters/06_fresnel_fog/fog.hpp"
#include "chapters/06_fresnel_fog/optics.hpp"

#include <glm/geometric.hpp>

#include <algorithm>

namespace water {

namespace {

// -direction.y, kept away from zero (see waterPathLength).
float downwardCosine(glm::vec3 direction) {
    return std::max(-direction.y, 1e-4f);
}

}  // namespace

glm::vec3 refractedSunDirection(glm::vec3 toSun, glm::vec3 normal, float iorWater) {
    if (glm::dot(toSun, normal) <= 0.0f) {
        return glm::vec3(0.0f);  // the sun is behind the surface
    }
    return refractDirection(-toSun, normal, kIorAir / iorWater);
}

float sunTransmittance(glm::vec3 toSun, glm::vec3 normal, float iorWater) {
    const float cosTheta = glm::dot(toSun, normal);
    if (cosTheta <= 0.0f) {
        return 0.0f;
    }
    return 1.0f - exactFresnel(cosTheta, kIorAir, iorWater);
}

float waterPathLength(glm::vec3 refractedDirection, float depth) {
    return depth / downwardCosine(refractedDirection);
}

glm::vec3 surfaceEntryPoint(glm::vec3 point, glm::vec3 refractedDirection, float surfaceHeight) {
    return point -
           refractedDirection * ((surfaceHeight - point.y) / downwardCosine(refractedDirection));
}

float refractedBeamWidening(glm::vec3 toSun, glm::vec3 normal, float iorWater) {
    const float cosI = glm::dot(toSun, normal);
    if (cosI <= 0.0f) {
        return 0.0f;
    }
    const float cosT = -glm::dot(refractedSunDirection(toSun, normal, iorWater), normal);
    return cosT / cosI;
}

glm::vec3 underwaterSunLight(glm::vec3 toSun, glm::vec3 normal, float iorWater, float depth,
                             glm::vec3 sigma) {
    const float widening = refractedBeamWidening(toSun, normal, iorWater);
    if (widening <= 0.0f) {
        return glm::vec3(0.0f);
    }
    const glm::vec3 refracted = refractedSunDirection(toSun, normal, iorWater);
    return sunTransmittance(toSun, normal, iorWater) / widening *
           beerLambertTransmittance(sigma, waterPathLength(refracted, depth));
}

}  // namespace water
