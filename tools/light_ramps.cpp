// light_ramps: the figure of docs/01_ads_lighting.md on linear light, made with the colour
// functions every frame uses (common/core/color_space.hpp).
//
//   light_ramps OUT.png
//
// Three panels under labels. Left: black to white in equal steps of light, each pixel encoded
// as the frame encodes it. Middle: equal steps of display value, what lighting computed on
// display values gives. Right: half the light three ways: black and white lines one pixel
// apart, with a patch of linear 0.5 encoded (188) on the left and of display 0.5 (128) on the
// right. From a step back the lines and the left patch are one grey.
// Exit status: 0 success, 1 the file cannot be written, 2 bad usage.
#include "common/core/color_space.hpp"
#include "common/core/image.hpp"
#include "common/core/image_compose.hpp"

#include <cstdint>
#include <cstdio>
#include <exception>

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 120;
constexpr int kBands = 16;  // the lower third of each ramp, in steps

water::Image blank() {
    return water::Image{kWidth, kHeight, 4,
                        std::vector<std::uint8_t>(std::size_t{kWidth} * kHeight * 4, 255)};
}

void setGrey(water::Image& image, int x, int y, std::uint8_t grey) {
    const std::size_t i = (static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4;
    image.pixels[i] = image.pixels[i + 1] = image.pixels[i + 2] = grey;
}

// A ramp from black to white: continuous above, in kBands steps below. `encode` makes a pixel
// of the share t of the way.
template <typename Encode>
water::Image ramp(Encode encode) {
    water::Image image = blank();
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            float t = static_cast<float>(x) / static_cast<float>(kWidth - 1);
            if (y >= kHeight * 2 / 3) {
                t = static_cast<float>(x * kBands / kWidth) / static_cast<float>(kBands - 1);
            }
            setGrey(image, x, y, encode(t));
        }
    }
    return image;
}

water::Image halfTheLight() {
    water::Image image = blank();
    const std::uint8_t linearHalf = water::srgbByteFromLinear(0.5f);  // 188
    for (int y = 0; y < kHeight; ++y) {
        for (int x = 0; x < kWidth; ++x) {
            const bool patch = y >= 30 && y < 90 && ((x >= 40 && x < 130) || (x >= 190 && x < 280));
            const std::uint8_t lines = (y % 2 == 0) ? 0 : 255;
            setGrey(image, x, y, !patch ? lines : x < 160 ? linearHalf : std::uint8_t{128});
        }
    }
    return image;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: light_ramps OUT.png\n");
        return 2;
    }
    try {
        const water::Image figure = water::sideBySide(
            {{"equal steps of light", ramp([](float t) { return water::srgbByteFromLinear(t); })},
             {"steps of display value",
              ramp([](float t) { return static_cast<std::uint8_t>(t * 255.0f + 0.5f); })},
             {"half light: 188 | 128", halfTheLight()}});
        water::writePng(argv[1], figure);
    } catch (const std::exception& error) {
        std::fprintf(stderr, "light_ramps: %s\n", error.what());
        return 1;
    }
    std::printf("wrote %s\n", argv[1]);
    return 0;
}
