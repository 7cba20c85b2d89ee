#include "chapters/06_fresnel_fog/optics.hpp"

#include <glm/geometric.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace water {

namespace {

float clampCosine(float cosTheta) {
    return std::clamp(cosTheta, 0.0f, 1.0f);
}

}  // namespace

float fresnelF0(float n1, float n2) {
    const float r = (n1 - n2) / (n1 + n2);
    return r * r;
}

float schlickFresnel(float cosTheta, float f0) {
    const float m = 1.0f - clampCosine(cosTheta);
    const float m2 = m * m;
    return f0 + (1.0f - f0) * m2 * m2 * m;
}

float exactFresnel(float cosThetaI, float n1, float n2) {
    if (n1 == n2) {
        return 0.0f;  // no change of index, no surface: nothing is reflected (and at grazing
                      // incidence the equations below would divide 0 by 0)
    }
    const float cosI = clampCosine(cosThetaI);
    const float ratio = n1 / n2;
    const float sinT2 = ratio * ratio * (1.0f - cosI * cosI);
    if (sinT2 > 1.0f) {
        return 1.0f;  // total internal reflection
    }
    const float cosT = std::sqrt(1.0f - sinT2);
    const float rs = (n1 * cosI - n2 * cosT) / (n1 * cosI + n2 * cosT);
    const float rp = (n1 * cosT - n2 * cosI) / (n1 * cosT + n2 * cosI);
    return 0.5f * (rs * rs + rp * rp);
}

float schlickFresnelDirectional(float cosThetaI, float n1, float n2) {
    float cosTheta = clampCosine(cosThetaI);
    if (n1 > n2) {
        const float ratio = n1 / n2;
        const float sinT2 = ratio * ratio * (1.0f - cosTheta * cosTheta);
        if (sinT2 > 1.0f) {
            return 1.0f;  // total internal reflection
        }
        cosTheta = std::sqrt(1.0f - sinT2);
    }
    return schlickFresnel(cosTheta, fresnelF0(n1, n2));
}

float textbookFresnel(float cosTheta) {
    // The port feeds acos an unclamped dot product; clamping only keeps acos defined.
    const float theta = std::acos(std::clamp(cosTheta, -1.0f, 1.0f));
    const float t = std::clamp(theta - 0.3f, 0.0f, 1.0f);
    return t * t * t;
}

glm::vec3 refractDirection(glm::vec3 incident, glm::vec3 normal, float eta) {
    const float cosI = glm::dot(normal, incident);
    const float k = 1.0f - eta * eta * (1.0f - cosI * cosI);
    if (k < 0.0f) {
        return glm::vec3(0.0f);
    }
    return eta * incident - (eta * cosI + std::sqrt(k)) * normal;
}

float criticalAngleDegrees(float n1, float n2) {
    if (n1 <= n2) {
        return 90.0f;
    }
    return glm::degrees(std::asin(n2 / n1));
}

float snellWindowDegrees(float nWater, float nAir) {
    return 2.0f * criticalAngleDegrees(nWater, nAir);
}

}  // namespace water
