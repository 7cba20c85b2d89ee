// Frames put together for scripts/compare.sh: crops, the label bar, the difference panel,
// and the 5x7 font of the labels.
#include "common/core/bitmap_font.hpp"
#include "common/core/image_compose.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace water;

namespace {
// Pixel (x, y) has red x, green y, blue `tag`: every pixel says where it came from.
Image labelled(int width, int height, std::uint8_t tag) {
    Image image{width, height, 4, {}};
    image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    std::size_t i = 0;
    for (int y = 0; y < height; ++y) {
        for (int x = 0; x < width; ++x) {
            image.pixels[i++] = static_cast<std::uint8_t>(x);
            image.pixels[i++] = static_cast<std::uint8_t>(y);
            image.pixels[i++] = tag;
            image.pixels[i++] = 255;
        }
    }
    return image;
}

std::array<int, 4> pixel(const Image& image, int x, int y) {
    const std::size_t i = (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                           static_cast<std::size_t>(x)) *
                          4;
    return {image.pixels[i], image.pixels[i + 1], image.pixels[i + 2], image.pixels[i + 3]};
}
}  // namespace

TEST_CASE("crop takes the rectangle, rows from the top", "[compose]") {
    const Image image = labelled(10, 6, 7);
    const Image part = crop(image, 3, 2, 4, 3);
    CHECK(part.width == 4);
    CHECK(part.height == 3);
    CHECK(pixel(part, 0, 0) == std::array<int, 4>{3, 2, 7, 255});
    CHECK(pixel(part, 3, 2) == std::array<int, 4>{6, 4, 7, 255});
    CHECK(crop(image, 0, 0, 10, 6).pixels == image.pixels);
    CHECK_THROWS_AS(crop(image, 7, 0, 4, 1), std::invalid_argument);  // past the right edge
    CHECK_THROWS_AS(crop(image, 0, 0, 0, 1), std::invalid_argument);
}

TEST_CASE("zoom makes each pixel a block", "[compose]") {
    const Image image = labelled(3, 2, 5);
    const Image large = zoom(image, 3);
    CHECK(large.width == 9);
    CHECK(large.height == 6);
    CHECK(pixel(large, 0, 0) == std::array<int, 4>{0, 0, 5, 255});
    CHECK(pixel(large, 2, 2) == std::array<int, 4>{0, 0, 5, 255});
    CHECK(pixel(large, 3, 2) == std::array<int, 4>{1, 0, 5, 255});
    CHECK(pixel(large, 8, 5) == std::array<int, 4>{2, 1, 5, 255});
    CHECK(zoom(image, 1).pixels == image.pixels);
    CHECK_THROWS_AS(zoom(image, 0), std::invalid_argument);
}

TEST_CASE("paste puts a frame back where crop took it", "[compose]") {
    Image target = labelled(8, 8, 1);
    const Image source = labelled(3, 2, 9);
    paste(target, source, 5, 6);
    CHECK(crop(target, 5, 6, 3, 2).pixels == source.pixels);
    CHECK(pixel(target, 4, 6) == std::array<int, 4>{4, 6, 1, 255});  // untouched beside it
    CHECK_THROWS_AS(paste(target, source, 6, 6), std::invalid_argument);
}

TEST_CASE("the difference panel is gain times the largest channel difference", "[compose]") {
    Image a = labelled(3, 1, 0);
    Image b = a;
    b.pixels[0] = static_cast<std::uint8_t>(b.pixels[0] + 3);   // pixel 0: red +3,
    b.pixels[1] = static_cast<std::uint8_t>(b.pixels[1] + 10);  // green +10 -> 10 * 8 = 80
    b.pixels[4 + 2] = 40;                                       // pixel 1: blue 40 -> clamped
    const Image d = amplifiedDifference(a, b, 8);
    CHECK(pixel(d, 0, 0) == std::array<int, 4>{80, 80, 80, 255});
    CHECK(pixel(d, 1, 0) == std::array<int, 4>{255, 255, 255, 255});
    CHECK(pixel(d, 2, 0) == std::array<int, 4>{0, 0, 0, 255});  // unchanged: black
    CHECK_THROWS_AS(amplifiedDifference(a, labelled(2, 1, 0), 8), std::invalid_argument);
}

TEST_CASE("side by side: panels untouched under a label bar", "[compose]") {
    const Image left = labelled(40, 12, 1);
    const Image right = labelled(40, 12, 2);
    const Image row = sideBySide({{"I", left}, {"", right}});
    REQUIRE(row.width == 80);
    REQUIRE(row.height == kLabelBarHeight + 12);
    CHECK(crop(row, 0, kLabelBarHeight, 40, 12).pixels == left.pixels);
    CHECK(crop(row, 40, kLabelBarHeight, 40, 12).pixels == right.pixels);

    // "I" fits at twice its size: 14 pixels tall, centred in the bar (top row 5), 8 pixels in.
    // Its top row ".###." is ink from column 8 + 2 to 8 + 7.
    const std::array<int, 4> bar = pixel(row, 30, 2);
    CHECK(pixel(row, 10, 5) != bar);
    CHECK(pixel(row, 15, 6) != bar);
    CHECK(pixel(row, 8, 5) == bar);   // the glyph's first column is paper
    CHECK(pixel(row, 10, 4) == bar);  // above the glyph
    CHECK(pixel(row, 40, 2) != bar);  // the separator where the second panel starts
    CHECK_THROWS_AS(sideBySide({{"a", left}, {"b", labelled(41, 12, 2)}}), std::invalid_argument);
    CHECK_THROWS_AS(sideBySide({}), std::invalid_argument);
}

TEST_CASE("a label that does not fit twice as large is drawn at its own size", "[compose]") {
    // 4 characters at scale 2 are 46 pixels: more than a 50-pixel panel less 2 x 8 margin.
    const Image row = sideBySide({{"WWWW", labelled(50, 4, 0)}});
    const std::array<int, 4> bar = pixel(row, 49, 0);
    // Scale 1: 7 rows from (24 - 7) / 2 = 8; 'W' has ink in column 0 of every row 8..13.
    CHECK(pixel(row, 8, 8) != bar);
    CHECK(pixel(row, 8, 7) == bar);
    CHECK(pixel(row, 8, 15) == bar);
}

TEST_CASE("the 5x7 font: widths, glyphs and clipping", "[compose][font]") {
    CHECK(textWidth("", 2) == 0);
    CHECK(textWidth("A", 1) == 5);
    CHECK(textWidth("AB", 1) == 11);  // 5 + 1 blank + 5
    CHECK(textWidth("AB", 2) == 22);
    CHECK(std::string(glyphRows('A')[3]) == "#####");
    CHECK(std::string(glyphRows('\n')[1]) == "#...#");  // not printable: a hollow box

    // Every printable character has its own picture of 7 rows of 5.
    std::set<std::string> pictures;
    for (char c = 32; c < 127; ++c) {
        std::string picture;
        for (const char* row : glyphRows(c)) {
            REQUIRE(std::string(row).size() == 5);
            REQUIRE(std::string(row).find_first_not_of("#.") == std::string::npos);
            picture += row;
        }
        pictures.insert(picture);
    }
    CHECK(pictures.size() == 95);

    Image image = labelled(12, 7, 0);
    const Image before = image;
    drawText(image, 0, 0, "HH", 1, Rgb{255, 255, 255}, 0, 4);  // clipped at column 4
    CHECK(pixel(image, 0, 0) == std::array<int, 4>{255, 255, 255, 255});
    CHECK(pixel(image, 4, 0) == pixel(before, 4, 0));  // H's last column, clipped away
    CHECK(pixel(image, 6, 0) == pixel(before, 6, 0));  // the second H, clipped away
}
