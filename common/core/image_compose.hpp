// Putting rendered frames together: crops, panels side by side under a label bar, and the
// per-pixel difference of two frames made visible. Used by tools/image_compose.cpp, which
// scripts/compare.sh calls to show two chapters next to each other.
#pragma once

#include "common/core/image.hpp"

#include <string>
#include <vector>

namespace water {

// Height of the bar above the panels that names each one (sideBySide).
constexpr int kLabelBarHeight = 24;

// The rectangle (x, y, width, height) of `image`, rows from the top. Throws
// std::invalid_argument when it is empty or reaches outside the image.
Image crop(const Image& image, int x, int y, int width, int height);

// Each pixel as a `factor` x `factor` block (nearest neighbour), to show single pixels: an
// edge's steps and its anti-aliasing. Throws std::invalid_argument for a factor below 1.
Image zoom(const Image& image, int factor);

// Copies `source` into `target` with its top-left corner at (x, y). Both must have the same
// number of channels and the source must fit; throws std::invalid_argument otherwise.
void paste(Image& target, const Image& source, int x, int y);

// An opaque grey image of two frames' difference: each pixel is gain x the largest of its
// channel differences, clamped to 255, so an unchanged pixel is black. Same sizes required.
Image amplifiedDifference(const Image& a, const Image& b, int gain);

struct LabelledPanel {
    std::string label;
    Image image;  // RGBA; every panel of one row has the same size
};

// The panels in one row, left to right and untouched, under a kLabelBarHeight bar that names
// each one (in the 5x7 font, twice its size where the label fits, else its own size, clipped to
// its panel). The result is (n x panel width) x (kLabelBarHeight + panel height), RGBA.
Image sideBySide(const std::vector<LabelledPanel>& panels);

}  // namespace water
