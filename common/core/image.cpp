#include "common/core/image.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <stdexcept>

namespace water {

void writePng(const std::string& path, const Image& image) {
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) *
                                   static_cast<std::size_t>(image.height) *
                                   static_cast<std::size_t>(image.channels)) {
        throw std::runtime_error("cannot write " + path + ": the image is empty or malformed");
    }
    const std::string temp = path + ".tmp";
    const int ok = stbi_write_png(temp.c_str(), image.width, image.height, image.channels,
                                  image.pixels.data(), image.width * image.channels);
    if (ok == 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + reason);
    }
    if (std::rename(temp.c_str(), path.c_str()) != 0) {
        const std::string reason = std::strerror(errno);
        std::remove(temp.c_str());
        throw std::runtime_error("cannot write " + path + ": " + reason);
    }
}

Image halveImage(const Image& image) {
    const auto powerOfTwo = [](int n) { return n > 0 && (n & (n - 1)) == 0; };
    if (!powerOfTwo(image.width) || !powerOfTwo(image.height) ||
        (image.width == 1 && image.height == 1)) {
        throw std::invalid_argument("halveImage: " + std::to_string(image.width) + "x" +
                                    std::to_string(image.height) +
                                    " is not a power-of-two image larger than 1x1");
    }
    // Each axis halves until it reaches 1; then the block is one pixel wide along it.
    const int stepX = image.width > 1 ? 2 : 1;
    const int stepY = image.height > 1 ? 2 : 1;
    Image half{image.width / stepX, image.height / stepY, image.channels, {}};
    const auto channels = static_cast<std::size_t>(image.channels);
    half.pixels.resize(static_cast<std::size_t>(half.width) *
                       static_cast<std::size_t>(half.height) * channels);
    const auto at = [&](int x, int y, std::size_t c) -> int {
        return image.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                             static_cast<std::size_t>(x)) *
                                channels +
                            c];
    };
    std::size_t out = 0;
    for (int y = 0; y < half.height; ++y) {
        for (int x = 0; x < half.width; ++x) {
            const int x0 = x * stepX;
            const int y0 = y * stepY;
            for (std::size_t c = 0; c < channels; ++c) {
                const int sum = at(x0, y0, c) + at(x0 + stepX - 1, y0, c) +
                                at(x0, y0 + stepY - 1, c) + at(x0 + stepX - 1, y0 + stepY - 1, c);
                // Four reads even for a 2x1 block (each pixel twice): the same mean.
                half.pixels[out++] = static_cast<std::uint8_t>((sum + 2) / 4);
            }
        }
    }
    return half;
}

Image readPng(const std::string& path, int channels) {
    int width = 0;
    int height = 0;
    int fileChannels = 0;
    unsigned char* data = stbi_load(path.c_str(), &width, &height, &fileChannels, channels);
    if (data == nullptr) {
        throw std::runtime_error("cannot read " + path + ": " + stbi_failure_reason());
    }
    Image image{width, height, channels, {}};
    image.pixels.assign(data, data + static_cast<std::size_t>(width) *
                                         static_cast<std::size_t>(height) *
                                         static_cast<std::size_t>(channels));
    stbi_image_free(data);
    return image;
}

bool canCreateFile(const std::string& path, std::string& reason) {
    namespace fs = std::filesystem;
    const fs::path file(path);
    std::error_code error;
    if (fs::is_directory(file, error)) {
        reason = "it is a folder";
        return false;
    }
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    if (!fs::is_directory(folder, error)) {
        reason = "folder " + folder.string() + " does not exist";
        return false;
    }
    // Try it: creating and removing a probe file is the only portable test of write access.
    const std::string probe = path + ".tmp";
    std::FILE* f = std::fopen(probe.c_str(), "wb");
    if (f == nullptr) {
        reason = std::strerror(errno);
        return false;
    }
    std::fclose(f);
    std::remove(probe.c_str());
    return true;
}

ImageDifference compareImages(const Image& a, const Image& b, int threshold) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels) {
        throw std::runtime_error("images differ in size: " + std::to_string(a.width) + "x" +
                                 std::to_string(a.height) + " vs " + std::to_string(b.width) + "x" +
                                 std::to_string(b.height));
    }
    ImageDifference d;
    const std::size_t pixels =
        static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    const std::size_t channels = static_cast<std::size_t>(a.channels);
    double sum = 0.0;
    std::size_t above = 0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int pixelMax = 0;
        for (std::size_t c = 0; c < channels; ++c) {
            const int diff =
                std::abs(int{a.pixels[p * channels + c]} - int{b.pixels[p * channels + c]});
            sum += diff;
            pixelMax = std::max(pixelMax, diff);
        }
        d.maxAbs = std::max(d.maxAbs, pixelMax);
        if (pixelMax > threshold) {
            ++above;
        }
    }
    d.pixelsAbove = static_cast<int>(above);
    d.meanAbs = pixels == 0 ? 0.0 : sum / static_cast<double>(pixels * channels);
    d.fractionAbove = pixels == 0 ? 0.0 : static_cast<double>(above) / static_cast<double>(pixels);
    return d;
}

namespace {
void requireInside(const Image& image, ImageRegion r) {
    if (r.width <= 0 || r.height <= 0 || r.x < 0 || r.y < 0 || r.x + r.width > image.width ||
        r.y + r.height > image.height) {
        throw std::invalid_argument("region " + std::to_string(r.x) + "," + std::to_string(r.y) +
                                    "," + std::to_string(r.width) + "," + std::to_string(r.height) +
                                    " is empty or not inside a " + std::to_string(image.width) +
                                    "x" + std::to_string(image.height) + " image");
    }
}

// Index of channel 0 of pixel (x, y) of the image.
std::size_t pixelIndex(const Image& image, int x, int y) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(image.channels);
}
}  // namespace

ImageRegion wholeImage(const Image& image) {
    return ImageRegion{0, 0, image.width, image.height};
}

std::vector<double> meanColor(const Image& image, ImageRegion region) {
    requireInside(image, region);
    const std::size_t channels = static_cast<std::size_t>(image.channels);
    std::vector<double> sum(channels, 0.0);
    for (int y = region.y; y < region.y + region.height; ++y) {
        for (int x = region.x; x < region.x + region.width; ++x) {
            const std::size_t i = pixelIndex(image, x, y);
            for (std::size_t c = 0; c < channels; ++c) {
                sum[c] += image.pixels[i + c];
            }
        }
    }
    const double count = static_cast<double>(region.width) * static_cast<double>(region.height);
    for (double& s : sum) {
        s /= count;
    }
    return sum;
}

double regionDifference(const Image& a, ImageRegion regionA, const Image& b, ImageRegion regionB) {
    requireInside(a, regionA);
    requireInside(b, regionB);
    if (regionA.width != regionB.width || regionA.height != regionB.height ||
        a.channels != b.channels) {
        throw std::invalid_argument(
            "regions of different sizes or channel counts: " + std::to_string(regionA.width) + "x" +
            std::to_string(regionA.height) + " vs " + std::to_string(regionB.width) + "x" +
            std::to_string(regionB.height));
    }
    const std::size_t channels = static_cast<std::size_t>(a.channels);
    double sum = 0.0;
    for (int y = 0; y < regionA.height; ++y) {
        for (int x = 0; x < regionA.width; ++x) {
            const std::size_t i = pixelIndex(a, regionA.x + x, regionA.y + y);
            const std::size_t j = pixelIndex(b, regionB.x + x, regionB.y + y);
            for (std::size_t c = 0; c < channels; ++c) {
                sum += std::abs(int{a.pixels[i + c]} - int{b.pixels[j + c]});
            }
        }
    }
    return sum / (static_cast<double>(regionA.width) * static_cast<double>(regionA.height) *
                  static_cast<double>(channels));
}

}  // namespace water
