#include "chapters/03_noise/nrrd.hpp"

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <charconv>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

namespace water {

namespace {

// The raw data is IEEE-754 binary32. Bytes are written and read with explicit
// shifts of the float's bit pattern, so the file is little-endian whatever the
// host's byte order (this assumes, as every current platform does, that floats
// and 32-bit integers share a byte order).
static_assert(std::numeric_limits<float>::is_iec559 && sizeof(float) == 4,
              "NRRD float I/O assumes IEEE-754 32-bit floats");

constexpr std::size_t kChunkFloats = 16384;

std::string reason(int err) {
    return err != 0 ? std::strerror(err) : "unknown error";
}

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw std::runtime_error("nrrd: " + what + " '" + path + "': " + reason(err));
}

[[noreturn]] void badFile(const std::string& path, const std::string& what) {
    throw std::runtime_error("nrrd: '" + path + "' is not a supported NRRD file: " + what);
}

std::string header(const NoiseVolume& v, std::uint32_t seed, int zoom) {
    return "NRRD0004\n"
           "type: float\n"
           "dimension: 3\n"
           "sizes: " +
           std::to_string(v.width) + " " + std::to_string(v.height) + " " +
           std::to_string(v.depth) +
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

float decodeLittleEndian(const unsigned char* b) {
    const std::uint32_t bits =
        static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
        (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

// A name beside `path` that no one else is using right now.
std::string temporaryName(const std::string& path) {
    static std::atomic<unsigned> counter{0};
    const auto ticks = std::chrono::steady_clock::now().time_since_epoch().count();
    return path + ".tmp-" + std::to_string(ticks) + "-" + std::to_string(counter++);
}

std::vector<std::string> splitWords(const std::string& text) {
    std::vector<std::string> words;
    std::size_t i = 0;
    while (i < text.size()) {
        while (i < text.size() && text[i] == ' ') {
            ++i;
        }
        std::size_t j = i;
        while (j < text.size() && text[j] != ' ') {
            ++j;
        }
        if (j > i) {
            words.push_back(text.substr(i, j - i));
        }
        i = j;
    }
    return words;
}

bool parsePositive(const std::string& word, int& out) {
    const char* end = word.data() + word.size();
    const auto result = std::from_chars(word.data(), end, out);
    return result.ec == std::errc() && result.ptr == end && out > 0;
}

}  // namespace

void writeNrrd(const std::string& path, const NoiseVolume& volume, std::uint32_t seed, int zoom) {
    if (volume.width <= 0 || volume.height <= 0 || volume.depth <= 0 ||
        volume.values.size() != static_cast<std::size_t>(volume.width) *
                                    static_cast<std::size_t>(volume.height) *
                                    static_cast<std::size_t>(volume.depth)) {
        throw std::invalid_argument("nrrd: volume size does not match its values, not writing '" +
                                    path + "'");
    }
    const std::string text = header(volume, seed, zoom);

    // "x": create exclusively, never truncate someone else's file.
    std::string tmp;
    std::FILE* file = nullptr;
    int err = 0;
    for (int attempt = 0; attempt < 8 && file == nullptr; ++attempt) {
        tmp = temporaryName(path);
        errno = 0;
        file = std::fopen(tmp.c_str(), "wbx");
        err = errno;
        if (file == nullptr && err != EEXIST) {
            break;
        }
    }
    if (file == nullptr) {
        fail("cannot create a temporary file for", path, err);
    }

    auto abandon = [&](const char* what, int error) {
        std::fclose(file);
        std::remove(tmp.c_str());
        fail(what, path, error);
    };

    errno = 0;
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size()) {
        abandon("cannot write", errno);
    }
    std::vector<unsigned char> bytes(4 * kChunkFloats);
    for (std::size_t first = 0; first < volume.values.size(); first += kChunkFloats) {
        const std::size_t count = std::min(kChunkFloats, volume.values.size() - first);
        encodeLittleEndian(volume.values.data() + first, count, bytes.data());
        errno = 0;
        if (std::fwrite(bytes.data(), 1, 4 * count, file) != 4 * count) {
            abandon("cannot write", errno);
        }
    }
    errno = 0;
    if (std::fflush(file) != 0) {
        abandon("cannot write", errno);
    }
    errno = 0;
    if (std::fclose(file) != 0) {
        err = errno;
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

NoiseVolume readNrrd(const std::string& path, std::map<std::string, std::string>* keyValues) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) {
        fail("cannot open", path, errno);
    }
    std::vector<unsigned char> data;
    std::vector<unsigned char> buffer(1 << 16);
    for (;;) {
        const std::size_t got = std::fread(buffer.data(), 1, buffer.size(), file);
        data.insert(data.end(), buffer.begin(), buffer.begin() + static_cast<std::ptrdiff_t>(got));
        if (got < buffer.size()) {
            break;
        }
    }
    const bool readError = std::ferror(file) != 0;
    const int err = errno;
    std::fclose(file);
    if (readError) {
        fail("cannot read", path, err);
    }

    // Header: lines up to the first empty line.
    std::size_t pos = 0;
    auto nextLine = [&](std::string& line) {
        const unsigned char* begin = data.data() + pos;
        const unsigned char* end = data.data() + data.size();
        const unsigned char* nl = static_cast<const unsigned char*>(
            std::memchr(begin, '\n', static_cast<std::size_t>(end - begin)));
        if (nl == nullptr) {
            return false;
        }
        line.assign(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(nl - begin));
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        pos = static_cast<std::size_t>(nl - data.data()) + 1;
        return true;
    };

    std::string line;
    if (!nextLine(line) || line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 ||
        line[7] < '1' || line[7] > '5') {
        badFile(path, "missing the NRRD000x magic line");
    }

    NoiseVolume v;
    bool haveType = false, haveDimension = false, haveSizes = false, haveEncoding = false,
         haveEndian = false;
    for (;;) {
        if (!nextLine(line)) {
            badFile(path, "the header does not end with an empty line");
        }
        if (line.empty()) {
            break;
        }
        if (line[0] == '#') {
            continue;
        }
        const std::size_t kv = line.find(":=");
        const std::size_t field = line.find(": ");
        if (kv != std::string::npos && (field == std::string::npos || kv < field)) {
            if (keyValues != nullptr) {
                (*keyValues)[line.substr(0, kv)] = line.substr(kv + 2);
            }
            continue;
        }
        if (field == std::string::npos) {
            badFile(path, "malformed header line '" + line + "'");
        }
        const std::string key = line.substr(0, field);
        const std::string value = line.substr(field + 2);
        if (key == "type") {
            if (value != "float") {
                badFile(path, "type '" + value + "' (only float is supported)");
            }
            haveType = true;
        } else if (key == "dimension") {
            if (value != "3") {
                badFile(path, "dimension '" + value + "' (only 3 is supported)");
            }
            haveDimension = true;
        } else if (key == "sizes") {
            const std::vector<std::string> words = splitWords(value);
            if (words.size() != 3 || !parsePositive(words[0], v.width) ||
                !parsePositive(words[1], v.height) || !parsePositive(words[2], v.depth)) {
                badFile(path, "sizes '" + value + "' (expected three positive integers)");
            }
            haveSizes = true;
        } else if (key == "encoding") {
            if (value != "raw") {
                badFile(path, "encoding '" + value + "' (only raw is supported)");
            }
            haveEncoding = true;
        } else if (key == "endian") {
            if (value != "little") {
                badFile(path, "endian '" + value + "' (only little is supported)");
            }
            haveEndian = true;
        } else {
            badFile(path, "unsupported field '" + key + "'");
        }
    }
    if (!haveType || !haveDimension || !haveSizes || !haveEncoding || !haveEndian) {
        badFile(path, "the header needs type, dimension, sizes, encoding and endian");
    }

    // Sizes come from the file: compare without overflowing.
    const std::size_t payload = data.size() - pos;
    const std::size_t w = static_cast<std::size_t>(v.width);
    const std::size_t h = static_cast<std::size_t>(v.height);
    const std::size_t d = static_cast<std::size_t>(v.depth);
    const std::size_t available = payload / 4;
    if (payload % 4 != 0 || available % w != 0 || available / w % h != 0 ||
        available / w / h != d) {
        badFile(path, "sizes " + std::to_string(w) + " " + std::to_string(h) + " " +
                          std::to_string(d) + " do not match the " + std::to_string(payload) +
                          " bytes of data");
    }
    const std::size_t count = available;
    v.values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        v.values[i] = decodeLittleEndian(data.data() + pos + 4 * i);
    }
    return v;
}

}  // namespace water
