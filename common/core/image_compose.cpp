#include "common/core/image_compose.hpp"

#include "common/core/bitmap_font.hpp"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>

namespace water {
namespace {

std::size_t offset(const Image& image, int x, int y) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(image.channels);
}

std::string sizeText(int width, int height) {
    return std::to_string(width) + "x" + std::to_string(height);
}

Image blank(int width, int height, int channels) {
    Image image{width, height, channels, {}};
    image.pixels.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) *
                            static_cast<std::size_t>(channels),
                        0);
    return image;
}

}  // namespace

Image crop(const Image& image, int x, int y, int width, int height) {
    if (width <= 0 || height <= 0 || x < 0 || y < 0 || x + width > image.width ||
        y + height > image.height) {
        throw std::invalid_argument("cannot crop " + sizeText(width, height) + " at " +
                                    std::to_string(x) + "," + std::to_string(y) + " from a " +
                                    sizeText(image.width, image.height) + " image");
    }
    Image part = blank(width, height, image.channels);
    const std::size_t row =
        static_cast<std::size_t>(width) * static_cast<std::size_t>(image.channels);
    for (int r = 0; r < height; ++r) {
        const auto from =
            image.pixels.begin() + static_cast<std::ptrdiff_t>(offset(image, x, y + r));
        std::copy_n(from, row,
                    part.pixels.begin() + static_cast<std::ptrdiff_t>(offset(part, 0, r)));
    }
    return part;
}

Image zoom(const Image& image, int factor) {
    if (factor < 1) {
        throw std::invalid_argument("cannot zoom by " + std::to_string(factor));
    }
    Image large = blank(image.width * factor, image.height * factor, image.channels);
    const auto channels = static_cast<std::size_t>(image.channels);
    for (int y = 0; y < large.height; ++y) {
        for (int x = 0; x < large.width; ++x) {
            std::copy_n(image.pixels.begin() +
                            static_cast<std::ptrdiff_t>(offset(image, x / factor, y / factor)),
                        channels,
                        large.pixels.begin() + static_cast<std::ptrdiff_t>(offset(large, x, y)));
        }
    }
    return large;
}

void paste(Image& target, const Image& source, int x, int y) {
    if (source.channels != target.channels || x < 0 || y < 0 || x + source.width > target.width ||
        y + source.height > target.height) {
        throw std::invalid_argument("cannot paste a " + sizeText(source.width, source.height) +
                                    " image at " + std::to_string(x) + "," + std::to_string(y) +
                                    " into a " + sizeText(target.width, target.height) + " one");
    }
    const std::size_t row =
        static_cast<std::size_t>(source.width) * static_cast<std::size_t>(source.channels);
    for (int r = 0; r < source.height; ++r) {
        const auto from = source.pixels.begin() + static_cast<std::ptrdiff_t>(offset(source, 0, r));
        std::copy_n(from, row,
                    target.pixels.begin() + static_cast<std::ptrdiff_t>(offset(target, x, y + r)));
    }
}

Image amplifiedDifference(const Image& a, const Image& b, int gain) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        throw std::invalid_argument("cannot take the difference of a " +
                                    sizeText(a.width, a.height) + " and a " +
                                    sizeText(b.width, b.height) + " image");
    }
    Image d = blank(a.width, a.height, 4);
    const auto channels = static_cast<std::size_t>(a.channels);
    const std::size_t pixels =
        static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    for (std::size_t p = 0; p < pixels; ++p) {
        int largest = 0;
        for (std::size_t c = 0; c < channels; ++c) {
            largest = std::max(largest, std::abs(int{a.pixels[p * channels + c]} -
                                                 int{b.pixels[p * channels + c]}));
        }
        const auto grey = static_cast<std::uint8_t>(std::min(255, largest * gain));
        d.pixels[p * 4] = d.pixels[p * 4 + 1] = d.pixels[p * 4 + 2] = grey;
        d.pixels[p * 4 + 3] = 255;
    }
    return d;
}

Image sideBySide(const std::vector<LabelledPanel>& panels) {
    if (panels.empty()) {
        throw std::invalid_argument("no panels to put side by side");
    }
    const int width = panels.front().image.width;
    const int height = panels.front().image.height;
    for (const LabelledPanel& panel : panels) {
        if (panel.image.width != width || panel.image.height != height ||
            panel.image.channels != 4) {
            throw std::invalid_argument("the panels differ: " + sizeText(width, height) + " and " +
                                        sizeText(panel.image.width, panel.image.height) +
                                        " (all must be the same size, RGBA)");
        }
    }
    const int count = static_cast<int>(panels.size());
    Image row = blank(width * count, kLabelBarHeight + height, 4);
    constexpr Rgb kBar{34, 36, 42};
    constexpr Rgb kText{236, 236, 236};
    constexpr Rgb kSeparator{90, 94, 104};
    for (int y = 0; y < kLabelBarHeight; ++y) {
        for (int x = 0; x < row.width; ++x) {
            // A separator column in the bar where each panel after the first begins.
            const Rgb c = (x % width == 0 && x > 0) ? kSeparator : kBar;
            const std::size_t i = offset(row, x, y);
            row.pixels[i] = c.r;
            row.pixels[i + 1] = c.g;
            row.pixels[i + 2] = c.b;
            row.pixels[i + 3] = 255;
        }
    }
    constexpr int kMargin = 8;
    for (int k = 0; k < count; ++k) {
        const std::string& label = panels[static_cast<std::size_t>(k)].label;
        const int left = k * width;
        const int scale = textWidth(label, 2) <= width - 2 * kMargin ? 2 : 1;
        const int top = (kLabelBarHeight - kGlyphHeight * scale) / 2;
        drawText(row, left + kMargin, top, label, scale, kText, left + 1, left + width - 1);
        paste(row, panels[static_cast<std::size_t>(k)].image, left, kLabelBarHeight);
    }
    return row;
}

}  // namespace water
