#include "common/core/color_space.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace water {

float linearFromSrgb(float display) {
    const float v = std::clamp(display, 0.0f, 1.0f);
    return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f);
}

float srgbFromLinear(float linear) {
    const float v = std::clamp(linear, 0.0f, 1.0f);
    return v <= 0.0031308f ? v * 12.92f : 1.055f * std::pow(v, 1.0f / 2.4f) - 0.055f;
}

glm::vec3 linearFromSrgb(glm::vec3 display) {
    return {linearFromSrgb(display.r), linearFromSrgb(display.g), linearFromSrgb(display.b)};
}

float linearFromSrgbByte(std::uint8_t display) {
    static const std::array<float, 256> table = [] {
        std::array<float, 256> values{};
        for (std::size_t i = 0; i < values.size(); ++i) {
            values[i] = linearFromSrgb(static_cast<float>(i) / 255.0f);
        }
        return values;
    }();
    return table[display];
}

std::uint8_t srgbByteFromLinear(float linear) {
    return static_cast<std::uint8_t>(std::lround(srgbFromLinear(linear) * 255.0f));
}

glm::vec3 linearFromDisplayColor(glm::vec3 display) {
    const auto light = [](float v) {
        const float byte = std::floor(std::clamp(v, 0.0f, 1.0f) * 255.0f + 0.5f);
        return linearFromSrgbByte(static_cast<std::uint8_t>(byte));
    };
    return {light(display.r), light(display.g), light(display.b)};
}

}  // namespace water
