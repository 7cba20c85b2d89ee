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

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace water {

namespace {

// Whether a screenshot may take the place of what is at `path`: nothing, or a regular file.
// lstat does not follow a symbolic link: renaming over one would replace the link itself, so a
// link is refused whatever it points to; so is a folder, a FIFO or a device (/dev/null).
bool replaceable(const std::string& path, std::string& reason) {
    struct stat info {};
    if (lstat(path.c_str(), &info) != 0) {
        if (errno == ENOENT) {
            return true;
        }
        reason = std::strerror(errno);
        return false;
    }
    const mode_t type = info.st_mode & S_IFMT;
    if (type == S_IFREG) {
        return true;
    }
    reason = type == S_IFLNK    ? "it is a symbolic link, not a regular file"
             : type == S_IFDIR  ? "it is a folder"
             : type == S_IFIFO  ? "it is a FIFO (named pipe), not a regular file"
             : type == S_IFCHR  ? "it is a device, not a regular file"
             : type == S_IFBLK  ? "it is a device, not a regular file"
             : type == S_IFSOCK ? "it is a socket, not a regular file"
                                : "it is not a regular file";
    return false;
}

// A file of our own in the target's folder, named "<target>.XXXXXX" with a unique suffix:
// mkstemp creates it with O_CREAT | O_EXCL, so it never opens a file that is already there,
// nor goes through a link. It is removed when it goes out of scope unless it was renamed.
class OwnTempFile {
  public:
    explicit OwnTempFile(const std::string& target) : path_(target + ".XXXXXX") {
        fd_ = mkstemp(path_.data());
        created_ = fd_ >= 0;
        if (!created_) {
            reason_ = std::strerror(errno);
        }
    }
    ~OwnTempFile() {
        if (fd_ >= 0) {
            close(fd_);
        }
        if (created_ && !renamed_) {
            unlink(path_.c_str());
        }
    }
    OwnTempFile(const OwnTempFile&) = delete;
    OwnTempFile& operator=(const OwnTempFile&) = delete;

    bool created() const { return created_; }
    // Why creating it or the last step failed.
    const std::string& reason() const { return reason_; }

    bool write(const std::vector<unsigned char>& bytes) {
        std::size_t done = 0;
        while (done < bytes.size()) {
            const ssize_t n = ::write(fd_, bytes.data() + done, bytes.size() - done);
            if (n < 0 && errno == EINTR) {
                continue;
            }
            if (n <= 0) {
                return fail();
            }
            done += static_cast<std::size_t>(n);
        }
        return true;
    }

    // mkstemp makes the file private (0600); a screenshot gets the mode of any new file here.
    bool useDefaultMode() {
        const mode_t mask = umask(0);
        umask(mask);
        return fchmod(fd_, 0666 & ~mask) == 0 || fail();
    }

    // Flushed to the disk and closed, so the rename never shows a half-written file.
    bool finish() {
        const bool synced = fsync(fd_) == 0 || fail();
        const int fd = fd_;
        fd_ = -1;
        return (close(fd) == 0 || fail()) && synced;
    }

    bool renameTo(const std::string& target) {
        if (std::rename(path_.c_str(), target.c_str()) != 0) {
            return fail();
        }
        renamed_ = true;
        return true;
    }

  private:
    bool fail() {
        reason_ = std::strerror(errno);
        return false;
    }

    std::string path_;
    int fd_ = -1;
    bool created_ = false;
    bool renamed_ = false;
    std::string reason_;
};

void appendBytes(void* context, void* data, int size) {
    auto* bytes = static_cast<std::vector<unsigned char>*>(context);
    const auto* begin = static_cast<const unsigned char*>(data);
    bytes->insert(bytes->end(), begin, begin + size);
}

}  // namespace

void writePng(const std::string& path, const Image& image) {
    const auto fail = [&](const std::string& reason) {
        return std::runtime_error("cannot write " + path + ": " + reason);
    };
    if (image.width <= 0 || image.height <= 0 ||
        image.pixels.size() != static_cast<std::size_t>(image.width) *
                                   static_cast<std::size_t>(image.height) *
                                   static_cast<std::size_t>(image.channels)) {
        throw fail("the image is empty or malformed");
    }
    std::string reason;
    if (!replaceable(path, reason)) {
        throw fail(reason);
    }
    std::vector<unsigned char> png;
    if (stbi_write_png_to_func(appendBytes, &png, image.width, image.height, image.channels,
                               image.pixels.data(), image.width * image.channels) == 0) {
        throw fail("the PNG encoder failed");
    }
    OwnTempFile temp(path);
    if (!temp.created() || !temp.write(png) || !temp.useDefaultMode() || !temp.finish()) {
        throw fail(temp.reason());
    }
    // Checked again just before the rename: the path may have changed while the PNG was written.
    if (!replaceable(path, reason)) {
        throw fail(reason);
    }
    if (!temp.renameTo(path)) {
        throw fail(temp.reason());
    }
}

Image halveImage(const Image& image, ColorSpace space) {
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
                // Four reads even for a 2x1 block (each pixel twice): the same mean.
                const int block[4] = {at(x0, y0, c), at(x0 + stepX - 1, y0, c),
                                      at(x0, y0 + stepY - 1, c),
                                      at(x0 + stepX - 1, y0 + stepY - 1, c)};
                if (space == ColorSpace::Srgb && c < 3) {
                    float light = 0.0f;
                    for (const int value : block) {
                        light += linearFromSrgbByte(static_cast<std::uint8_t>(value));
                    }
                    half.pixels[out++] = srgbByteFromLinear(light / 4.0f);
                } else {
                    const int sum = block[0] + block[1] + block[2] + block[3];
                    half.pixels[out++] = static_cast<std::uint8_t>((sum + 2) / 4);
                }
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
    if (!replaceable(path, reason)) {
        return false;
    }
    const fs::path file(path);
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    std::error_code error;
    if (!fs::is_directory(folder, error)) {
        reason = "folder " + folder.string() + " does not exist";
        return false;
    }
    // Try it: creating and removing a file of our own is the only portable test of write access.
    const OwnTempFile probe(path);
    if (!probe.created()) {
        reason = probe.reason();
        return false;
    }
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
