// 8-bit images in memory and as PNG files (stb_image_write / stb_image).
#pragma once

#include "common/core/color_space.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace water {

// Tightly packed 8-bit pixels, row 0 at the top.
struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<std::uint8_t> pixels;
};

// The next level of a mip chain: each pixel the mean of the 2x2 block of `image` it covers,
// rounded to the nearest value (a 2x1 or 1x2 block once a side is down to 1 pixel). The sides
// must be powers of two, so every level covers the one above exactly; throws
// std::invalid_argument otherwise, or for a 1x1 image, which has no next level.
// ColorSpace::Srgb averages the colour channels (the first three) as light: decoded, averaged,
// encoded again, so that thin dark lines do not darken the distance (alpha as it is).
Image halveImage(const Image& image, ColorSpace space = ColorSpace::Linear);

// Writes a PNG through a temporary file of its own beside `path` (a unique name, created
// exclusively) and a rename, so a failure leaves no file behind and no other file is touched.
// `path` must be new or a regular file: a symbolic link (whatever it points to), a folder, a
// FIFO or a device is refused. Throws std::runtime_error naming the path and the reason.
void writePng(const std::string& path, const Image& image);

// Reads a PNG (converted to `channels` channels). Throws std::runtime_error on failure.
Image readPng(const std::string& path, int channels = 4);

// Whether writePng can write `path` (nothing or a regular file there, its folder exists and is
// writable), so a chapter can refuse a bad --screenshot path before it opens a window. Sets
// `reason` when not. It creates and removes a file of its own, touching nothing else.
bool canCreateFile(const std::string& path, std::string& reason);

// Per-pixel comparison of two images of the same size.
struct ImageDifference {
    double meanAbs = 0.0;        // mean absolute channel difference, 0..255
    int maxAbs = 0;              // largest channel difference, 0..255
    int pixelsAbove = 0;         // pixels with a channel differing > threshold
    double fractionAbove = 0.0;  // the same as a fraction of all pixels
};
ImageDifference compareImages(const Image& a, const Image& b, int threshold);

// A rectangle of pixels, x to the right and y down from the top-left corner (as Image stores
// its rows; glViewport's y runs up from the bottom instead).
struct ImageRegion {
    int x = 0;
    int y = 0;
    int width = 0;
    int height = 0;
};

// The whole image as a region.
ImageRegion wholeImage(const Image& image);

// Mean of each channel over the region, 0..255 (one value per channel). Throws
// std::invalid_argument when the region is empty or reaches outside the image.
std::vector<double> meanColor(const Image& image, ImageRegion region);

// Mean absolute channel difference between `regionA` of `a` and `regionB` of `b`, pixel by
// pixel, 0..255: 0 when the pixels are the same. The regions must have the same size and the
// images the same channel count; throws std::invalid_argument otherwise.
double regionDifference(const Image& a, ImageRegion regionA, const Image& b, ImageRegion regionB);

}  // namespace water
