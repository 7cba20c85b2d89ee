// The sRGB transfer function both ways, and a mip level of display colours averaged as light.
#include "common/core/color_space.hpp"
#include "common/core/image.hpp"

#include <catch2/catch.hpp>

using namespace water;

TEST_CASE("sRGB decodes and encodes as IEC 61966-2-1 says", "[color]") {
    // The published values: display 0.5 is 21.4% of the light, light 0.5 shows as 73.5%.
    CHECK(linearFromSrgb(0.5f) == Approx(0.214041).margin(1e-6));
    CHECK(srgbFromLinear(0.5f) == Approx(0.735357).margin(1e-6));
    CHECK(srgbFromLinear(0.18f) == Approx(0.461356).margin(1e-6));  // mid grey
    // The linear toe near black, and the ends.
    CHECK(linearFromSrgb(0.02f) == Approx(0.02 / 12.92).margin(1e-7));
    CHECK(linearFromSrgb(0.0f) == 0.0f);
    CHECK(linearFromSrgb(1.0f) == Approx(1.0f));
    CHECK(srgbFromLinear(1.0f) == Approx(1.0f));
    // Out of range: clamped.
    CHECK(srgbFromLinear(2.0f) == Approx(1.0f));
    CHECK(linearFromSrgb(-1.0f) == 0.0f);
    const glm::vec3 tint = linearFromSrgb(glm::vec3(0.0f, 0.5f, 1.0f));
    CHECK(tint.y == Approx(0.214041).margin(1e-6));
}

TEST_CASE("a display byte survives the round trip through linear light", "[color]") {
    for (int byte = 0; byte < 256; ++byte) {
        const auto value = static_cast<std::uint8_t>(byte);
        REQUIRE(srgbByteFromLinear(linearFromSrgbByte(value)) == value);
    }
    CHECK(srgbByteFromLinear(0.5f) == 188);  // 187.5 rounds up
}

TEST_CASE("a colour parameter is the byte the picker shows, decoded", "[color]") {
    // 0.5 shows as 128 (127.5 rounds up), whose light is 0.2158605.
    const glm::vec3 light = linearFromDisplayColor(glm::vec3(0.5f, 0.0f, 1.0f));
    CHECK(light.r == Approx(0.2158605).margin(1e-6));
    CHECK(srgbByteFromLinear(light.r) == 128);
    CHECK(light.g == 0.0f);
    CHECK(light.b == Approx(1.0f));
    // Out of range: clamped.
    CHECK(linearFromDisplayColor(glm::vec3(-1.0f, 2.0f, 0.25f)).y == Approx(1.0f));
}

TEST_CASE("a mip level of display colours is the mean of their light", "[color][image]") {
    // Black and white side by side: half the light is 188 on the display, not 128.
    const Image stripes{2, 1, 4, {0, 0, 0, 255, 255, 255, 255, 0}};
    const Image half = halveImage(stripes, ColorSpace::Srgb);
    CHECK(half.pixels == std::vector<std::uint8_t>{188, 188, 188, 128});  // alpha as it is
    CHECK(halveImage(stripes).pixels == std::vector<std::uint8_t>{128, 128, 128, 128});
    // A flat colour stays itself.
    const Image flat{2, 2, 3, std::vector<std::uint8_t>(12, 77)};
    CHECK(halveImage(flat, ColorSpace::Srgb).pixels == std::vector<std::uint8_t>{77, 77, 77});
}
