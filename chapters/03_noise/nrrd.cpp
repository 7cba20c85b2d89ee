#include "chapters/03_noise/nrrd.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace water {

namespace {

// The raw data is IEEE-754 binary32. Bytes are written with explicit shifts of the float's bit
// pattern, so the file is little-endian whatever the host's byte order (this assumes, as every
// current platform does, that floats and 32-bit integers share a byte order).
static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
              "NRRD float output assumes IEEE-754 32-bit floats");

std::string reason(int err) {
    return err != 0 ? std::strerror(err) : "unknown error";
}

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw std::runtime_error("nrrd: " + what + " '" + path + "': " + reason(err));
}

std::string header(NoiseSize size, std::uint32_t seed, int zoom) {
    return "NRRD0004\n"
           "type: float\n"
           "dimension: 3\n"
           "sizes: " +
           std::to_string(size.width) + " " + std::to_string(size.height) + " " +
           std::to_string(size.depth) +
           "\n"
           "encoding: raw\n"
           "endian: little\n"
           "noise.seed:=" +
           std::to_string(seed) + "\nnoise.zoom:=" + std::to_string(zoom) + "\n\n";
}

void encodeLittleEndian(const float* values, std::size_t count, unsigned char* bytes) {
    for (std::size_t i = 0; i < count; ++i) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &values[i], sizeof bits);
        bytes[4 * i + 0] = static_cast<unsigned char>(bits & 0xffu);
        bytes[4 * i + 1] = static_cast<unsigned char>((bits >> 8) & 0xffu);
        bytes[4 * i + 2] = static_cast<unsigned char>((bits >> 16) & 0xffu);
        bytes[4 * i + 3] = static_cast<unsigned char>((bits >> 24) & 0xffu);
    }
}

// A name beside `path` that no one else is using right now.
std::string temporaryName(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    return path + ".tmp-" + std::to_string(ticks) + "-" + std::to_string(counter++);
}

// A new temporary file beside `path`, created exclusively ("x": never truncates someone else's
// file), open for writing; its name in `tmp`.
std::FILE* createTemporary(const std::string& path, std::string& tmp) {
    int err = 0;
    for (int attempt = 0; attempt < 8; ++attempt) {
        tmp = temporaryName(path);
        errno = 0;
        std::FILE* file = std::fopen(tmp.c_str(), "wbx");
        err = errno;
        if (file != nullptr) {
            return file;
        }
        if (err != EEXIST) {
            break;
        }
    }
    fail("cannot create a temporary file for", path, err);
}

// The header, then the slices: false, with errno, if a write fails.
bool writeContents(std::FILE* file, NoiseSize size, const std::string& text,
                   const NrrdSliceSource& source) {
    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size()) {
        return false;
    }
    std::vector<float> slice(sliceTexels(size));
    std::vector<unsigned char> bytes(4 * slice.size());
    for (int z = 0; z < size.depth; ++z) {
        source(z, slice.data());
        encodeLittleEndian(slice.data(), slice.size(), bytes.data());
        errno = 0;
        if (std::fwrite(bytes.data(), 1, bytes.size(), file) != bytes.size()) {
            return false;
        }
    }
    errno = 0;
    return std::fflush(file) == 0;
}

}  // namespace

void writeNrrd(const std::string& path, NoiseSize size, std::uint32_t seed, int zoom,
               const NrrdSliceSource& source) {
    if (size.width <= 0 || size.height <= 0 || size.depth <= 0) {
        throw std::invalid_argument("nrrd: a volume of no values, not writing '" + path + "'");
    }
    std::string tmp;
    std::FILE* file = createTemporary(path, tmp);
    bool written = false;
    try {
        written = writeContents(file, size, header(size, seed, zoom), source);
    } catch (...) {
        std::fclose(file);
        std::remove(tmp.c_str());
        throw;
    }
    int err = errno;
    if (std::fclose(file) != 0 && written) {
        err = errno;
        written = false;
    }
    if (!written) {
        std::remove(tmp.c_str());
        fail("cannot write", path, err);
    }
    // On POSIX this atomically replaces an existing file at `path`.
    errno = 0;
    if (std::rename(tmp.c_str(), path.c_str()) != 0) {
        err = errno;
        std::remove(tmp.c_str());
        fail("cannot rename the temporary file onto", path, err);
    }
}

void writeNrrd(const std::string& path, const NoiseVolume& volume, std::uint32_t seed, int zoom) {
    if (volume.width <= 0 || volume.height <= 0 || volume.depth <= 0 ||
        volume.values.size() != volumeTexels(volume.size())) {
        throw std::invalid_argument("nrrd: volume size does not match its values, not writing '" +
                                    path + "'");
    }
    const std::size_t count = sliceTexels(volume.size());
    writeNrrd(path, volume.size(), seed, zoom, [&](int z, float* slice) {
        const auto first = volume.values.begin() + static_cast<std::ptrdiff_t>(count) * z;
        std::copy(first, first + static_cast<std::ptrdiff_t>(count), slice);
    });
}

}  // namespace water
