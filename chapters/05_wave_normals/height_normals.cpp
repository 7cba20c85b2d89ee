#include "chapters/05_wave_normals/height_normals.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "chapters/03_noise/volume_sampler.hpp"

namespace water {

glm::vec3 threePointNormal(const HeightField& h, float x, float z, glm::vec2 step) {
    const float ex = step.x, ez = step.y;
    const float hA = h(x, z + ez), hB = h(x - ex, z - ez), hC = h(x + ex, z - ez);
    // The triangle's edges from B, its lower left corner: to A (up and to the right), to C.
    const glm::vec3 toA(ex, hA - hB, 2.0f * ez);
    const glm::vec3 toC(2.0f * ex, hC - hB, 0.0f);
    // cross(toA, toC) = (-2ez*(hC - hB), 4ex*ez, ex*(hB + hC - 2hA)): y > 0, so it points up.
    return glm::normalize(glm::cross(toA, toC));
}

glm::vec3 threePointNormal(const HeightField& h, float x, float z, float step) {
    return threePointNormal(h, x, z, glm::vec2(step));
}

glm::vec3 forwardNormal(const HeightField& h, float x, float z, glm::vec2 step) {
    const float h0 = h(x, z);
    const glm::vec3 tangent(step.x, h(x + step.x, z) - h0, 0.0f);
    const glm::vec3 bitangent(0.0f, h(x, z + step.y) - h0, step.y);
    // cross(B, T) = (-ez*dhx, ez*ex, -ex*dhz): y > 0, so it points up.
    return glm::normalize(glm::cross(bitangent, tangent));
}

glm::vec3 forwardNormal(const HeightField& h, float x, float z, float step) {
    return forwardNormal(h, x, z, glm::vec2(step));
}

glm::vec3 centralNormal(const HeightField& h, float x, float z, glm::vec2 step) {
    const float slopeX = (h(x + step.x, z) - h(x - step.x, z)) / (2.0f * step.x);
    const float slopeZ = (h(x, z + step.y) - h(x, z - step.y)) / (2.0f * step.y);
    return glm::normalize(glm::vec3(-slopeX, 1.0f, -slopeZ));
}

glm::vec3 centralNormal(const HeightField& h, float x, float z, float step) {
    return centralNormal(h, x, z, glm::vec2(step));
}

glm::vec3 analyticWaveNormal(const std::vector<Wave>& waves, float x, float z, float t,
                             float heightScale, float scale) {
    constexpr double kDegrees = 3.14159265358979323846 / 180.0;
    double slopeX = 0.0, slopeZ = 0.0;
    for (const Wave& w : waves) {
        const double theta = static_cast<double>(w.directionDegrees) * kDegrees;
        const double kx = static_cast<double>(w.spatialFrequency) * std::cos(theta) * scale;
        const double kz = static_cast<double>(w.spatialFrequency) * std::sin(theta) * scale;
        const double u = static_cast<double>(w.timeFrequency) * t - (kx * x + kz * z) + w.phase;
        double base = 1.0;  // (sin u + b)^(p-1)
        for (int e = 1; e < w.exponent; ++e) {
            base *= std::sin(u) + w.bias;
        }
        const double dWdu = static_cast<double>(w.amplitude) * w.exponent * base * std::cos(u);
        slopeX -= dWdu * kx;
        slopeZ -= dWdu * kz;
    }
    const double s = heightScale;
    return glm::normalize(
        glm::vec3(static_cast<float>(-s * slopeX), 1.0f, static_cast<float>(-s * slopeZ)));
}

float volumeHeight(const HeightVolume& field, float x, float z) {
    const glm::vec3 str(x / field.poolWidth + 0.5f, z / field.poolWidth + 0.5f, field.slice);
    return field.heightScale * (sampleVolumeLinear(*field.volume, str) - field.mean);
}

glm::vec2 volumeWorldStep(const HeightVolume& field, float stepTexels) {
    return stepTexels * field.poolWidth /
           glm::vec2(static_cast<float>(field.volume->width),
                     static_cast<float>(field.volume->height));
}

glm::vec3 volumeThreePointNormal(const HeightVolume& field, float x, float z, float stepTexels) {
    const auto h = [&field](float px, float pz) { return volumeHeight(field, px, pz); };
    return threePointNormal(h, x, z, volumeWorldStep(field, stepTexels));
}

glm::vec3 volumeForwardNormal(const HeightVolume& field, float x, float z, float stepTexels) {
    const auto h = [&field](float px, float pz) { return volumeHeight(field, px, pz); };
    return forwardNormal(h, x, z, volumeWorldStep(field, stepTexels));
}

glm::vec3 volumeCentralNormal(const HeightVolume& field, float x, float z, float stepTexels) {
    const auto h = [&field](float px, float pz) { return volumeHeight(field, px, pz); };
    return centralNormal(h, x, z, volumeWorldStep(field, stepTexels));
}

}  // namespace water
