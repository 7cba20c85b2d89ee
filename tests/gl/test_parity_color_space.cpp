// shaders/common/color_space.glsl against common/core/color_space.cpp, on the real driver.
#include "common/core/color_space.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

using namespace water;

TEST_CASE("GLSL sRGB decoding and encoding match C++", "[parity][color]") {
    std::vector<glm::vec4> input;
    for (int i = 0; i <= 255; ++i) {
        const float v = static_cast<float>(i) / 255.0f;
        input.emplace_back(v, 1.0f - v, v * 0.5f, 0.0f);
    }
    input.emplace_back(-0.5f, 1.5f, 0.04045f, 0.0f);  // clamped, and the toe's end
    const auto gpu = test::evaluateGlsl("common/color_space.glsl",
                                        "result.xyz = linearFromSrgb(in0.xyz);\n"
                                        "    result.w = srgbFromLinear(in0.xyz).x;",
                                        {input});
    float decoding = 0.0f;
    float encoding = 0.0f;
    for (std::size_t i = 0; i < gpu.size(); ++i) {
        const glm::vec3 cpu = linearFromSrgb(glm::vec3(input[i]));
        for (int c = 0; c < 3; ++c) {
            decoding = std::max(decoding, std::abs(gpu[i][c] - cpu[c]));
        }
        encoding = std::max(encoding, std::abs(gpu[i].w - srgbFromLinear(input[i].x)));
    }
    INFO("largest differences: decoding " << decoding << ", encoding " << encoding);
    CHECK(decoding < 1e-6f);
    CHECK(encoding < 1e-5f);
}
