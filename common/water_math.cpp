#include "common/water_math.hpp"

#include <algorithm>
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

PixelRect waterScreenRect(const glm::mat4& viewProj, float halfWidth, float waterHeight, int width,
                          int height, int margin) {
    const PixelRect whole{0, 0, width, height};
    glm::vec2 low(1e30f);
    glm::vec2 high(-1e30f);
    for (const float x : {-halfWidth, halfWidth}) {
        for (const float z : {-halfWidth, halfWidth}) {
            const glm::vec4 clip = viewProj * glm::vec4(x, waterHeight, z, 1.0f);
            if (clip.w <= 1e-4f) {
                return whole;  // behind the camera (or on its plane): no finite bound
            }
            const glm::vec2 pixel =
                (glm::vec2(clip) / clip.w * 0.5f + 0.5f) *
                glm::vec2(static_cast<float>(width), static_cast<float>(height));
            low = glm::min(low, pixel);
            high = glm::max(high, pixel);
        }
    }
    const auto m = static_cast<float>(margin);
    const int x0 = std::clamp(static_cast<int>(std::floor(low.x - m)), 0, width);
    const int y0 = std::clamp(static_cast<int>(std::floor(low.y - m)), 0, height);
    const int x1 = std::clamp(static_cast<int>(std::ceil(high.x + m)), 0, width);
    const int y1 = std::clamp(static_cast<int>(std::ceil(high.y + m)), 0, height);
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace water
