#include "chapters/02_reflection_refraction/water_math.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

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

float clipDistance(glm::vec4 plane, glm::vec3 worldPos) {
    return glm::dot(plane, glm::vec4(worldPos, 1.0f));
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
    // The surface's corners in clip space, in order around it.
    const std::array<glm::vec4, 4> corners = {
        viewProj * glm::vec4(-halfWidth, waterHeight, -halfWidth, 1.0f),
        viewProj * glm::vec4(halfWidth, waterHeight, -halfWidth, 1.0f),
        viewProj * glm::vec4(halfWidth, waterHeight, halfWidth, 1.0f),
        viewProj * glm::vec4(-halfWidth, waterHeight, halfWidth, 1.0f)};
    // Cut away what lies behind the camera (w <= 0 has no projection): clip the polygon
    // against w >= epsilon, one edge at a time. Clip space is linear, so the cut is exact.
    constexpr float kEpsilon = 1e-3f;
    std::vector<glm::vec4> visible;
    for (std::size_t i = 0; i < corners.size(); ++i) {
        const glm::vec4& a = corners[i];
        const glm::vec4& b = corners[(i + 1) % corners.size()];
        if (a.w >= kEpsilon) {
            visible.push_back(a);
        }
        if ((a.w >= kEpsilon) != (b.w >= kEpsilon)) {
            visible.push_back(a + (b - a) * ((kEpsilon - a.w) / (b.w - a.w)));
        }
    }
    if (visible.empty()) {
        return {0, 0, 0, 0};  // the surface is entirely behind the camera
    }
    const glm::vec2 size(static_cast<float>(width), static_cast<float>(height));
    glm::vec2 low(std::numeric_limits<float>::max());
    glm::vec2 high(std::numeric_limits<float>::lowest());
    for (const glm::vec4& clip : visible) {
        const glm::vec2 pixel = (glm::vec2(clip) / clip.w * 0.5f + 0.5f) * size;
        low = glm::min(low, pixel);
        high = glm::max(high, pixel);
    }
    // Grow by the margin and keep inside the viewport (clamped as floats first: a point just
    // in front of the camera projects very far out).
    const auto m = static_cast<float>(margin);
    low = glm::clamp(glm::floor(low - m), glm::vec2(0.0f), size);
    high = glm::clamp(glm::ceil(high + m), glm::vec2(0.0f), size);
    const auto x0 = static_cast<int>(low.x);
    const auto y0 = static_cast<int>(low.y);
    return {x0, y0, std::max(static_cast<int>(high.x) - x0, 0),
            std::max(static_cast<int>(high.y) - y0, 0)};
}

PixelRect unionRect(const PixelRect& a, const PixelRect& b) {
    const bool aEmpty = a.width <= 0 || a.height <= 0;
    const bool bEmpty = b.width <= 0 || b.height <= 0;
    if (aEmpty || bEmpty) {
        return aEmpty ? b : a;
    }
    const int x0 = std::min(a.x, b.x);
    const int y0 = std::min(a.y, b.y);
    const int x1 = std::max(a.x + a.width, b.x + b.width);
    const int y1 = std::max(a.y + a.height, b.y + b.height);
    return {x0, y0, x1 - x0, y1 - y0};
}

}  // namespace water
