#include "common/water_math.hpp"

#include <cmath>
#include <stdexcept>

namespace water {

glm::mat4 reflectionMatrix(float waterHeight) {
    // glm is column-major: m[column][row].
    glm::mat4 m(1.0f);
    m[1][1] = -1.0f;
    m[3][1] = 2.0f * waterHeight;
    return m;
}

glm::mat4 reflectionMatrix(glm::vec4 plane) {
    glm::vec3 n(plane);
    float d = plane.w;
    const float length = glm::length(n);
    if (!std::isfinite(length) || !std::isfinite(d) || length < 1e-12f) {
        throw std::invalid_argument("reflectionMatrix: plane normal must be finite and non-zero");
    }
    n /= length;
    d /= length;

    glm::mat4 m(1.0f);
    for (int column = 0; column < 3; ++column) {
        for (int row = 0; row < 3; ++row) {
            m[column][row] -= 2.0f * n[row] * n[column];
        }
        m[3][column] = -2.0f * d * n[column];
    }
    return m;
}

glm::mat4 reflectedView(const glm::mat4& view, float waterHeight) {
    return view * reflectionMatrix(waterHeight);
}

glm::vec3 mirrorPoint(glm::vec3 p, float waterHeight) {
    return glm::vec3(p.x, 2.0f * waterHeight - p.y, p.z);
}

glm::vec4 clipPlaneAbove(float waterHeight, float offset) {
    return glm::vec4(0.0f, 1.0f, 0.0f, offset - waterHeight);
}

glm::vec4 clipPlaneBelow(float waterHeight, float offset) {
    return glm::vec4(0.0f, -1.0f, 0.0f, waterHeight + offset);
}

glm::vec2 projectedTexCoord(const glm::mat4& viewProj, glm::vec3 worldPos) {
    const glm::vec4 clip = viewProj * glm::vec4(worldPos, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return ndc * 0.5f + 0.5f;
}

bool cameraBelowWater(glm::vec3 cameraPos, float waterHeight) {
    return cameraPos.y < waterHeight;
}

}  // namespace water
