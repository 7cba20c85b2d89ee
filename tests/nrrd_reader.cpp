#include "tests/nrrd_reader.hpp"

#include <cerrno>
#include <charconv>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <vector>

namespace water::test {

namespace {

using Bytes = std::vector<unsigned char>;

[[noreturn]] void fail(const std::string& what, const std::string& path, int err) {
    throw std::runtime_error("nrrd: " + what + " '" + path +
                             "': " + (err != 0 ? std::strerror(err) : "unknown error"));
}

[[noreturn]] void badFile(const std::string& path, const std::string& what) {
    throw std::runtime_error("nrrd: '" + path + "' is not a supported NRRD file: " + what);
}

Bytes readAll(const std::string& path) {
    errno = 0;
    std::FILE* file = std::fopen(path.c_str(), "rb");
    if (file == nullptr) {
        fail("cannot open", path, errno);
    }
    Bytes data;
    Bytes buffer(1 << 16);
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
    return data;
}

// The header's lines, one at a time; pos is where the next one starts.
struct Lines {
    const Bytes& data;
    std::size_t pos = 0;

    bool next(std::string& line) {
        const unsigned char* begin = data.data() + pos;
        const auto rest = static_cast<std::size_t>(data.size() - pos);
        const auto* nl = static_cast<const unsigned char*>(std::memchr(begin, '\n', rest));
        if (nl == nullptr) {
            return false;
        }
        line.assign(reinterpret_cast<const char*>(begin), static_cast<std::size_t>(nl - begin));
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        pos = static_cast<std::size_t>(nl - data.data()) + 1;
        return true;
    }
};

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

// What the header has said so far.
struct Header {
    NoiseSize size{0, 0, 0};
    int fields = 0;  // type, dimension, sizes, encoding and endian: one bit each
};

// One "key: value" field; anything but the subset is refused.
void readField(const std::string& path, const std::string& key, const std::string& value,
               Header& header) {
    auto expect = [&](const char* wanted, int bit, const std::string& what) {
        if (value != wanted) {
            badFile(path, key + " '" + value + "' (" + what + ")");
        }
        header.fields |= bit;
    };
    if (key == "type") {
        expect("float", 1, "only float is supported");
    } else if (key == "dimension") {
        expect("3", 2, "only 3 is supported");
    } else if (key == "sizes") {
        const std::vector<std::string> words = splitWords(value);
        NoiseSize& s = header.size;
        if (words.size() != 3 || !parsePositive(words[0], s.width) ||
            !parsePositive(words[1], s.height) || !parsePositive(words[2], s.depth)) {
            badFile(path, "sizes '" + value + "' (expected three positive integers)");
        }
        header.fields |= 4;
    } else if (key == "encoding") {
        expect("raw", 8, "only raw is supported");
    } else if (key == "endian") {
        expect("little", 16, "only little is supported");
    } else {
        badFile(path, "unsupported field '" + key + "'");
    }
}

// The header up to its empty line: the magic line, then fields, key:=value pairs and comments.
Header readHeader(const std::string& path, Lines& lines,
                  std::map<std::string, std::string>* keyValues) {
    std::string line;
    if (!lines.next(line) || line.size() != 8 || line.compare(0, 7, "NRRD000") != 0 ||
        line[7] < '1' || line[7] > '5') {
        badFile(path, "missing the NRRD000x magic line");
    }
    Header header;
    for (;;) {
        if (!lines.next(line)) {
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
        } else if (field == std::string::npos) {
            badFile(path, "malformed header line '" + line + "'");
        } else {
            readField(path, line.substr(0, field), line.substr(field + 2), header);
        }
    }
    if (header.fields != 31) {
        badFile(path, "the header needs type, dimension, sizes, encoding and endian");
    }
    return header;
}

float decodeLittleEndian(const unsigned char* b) {
    const std::uint32_t bits =
        static_cast<std::uint32_t>(b[0]) | (static_cast<std::uint32_t>(b[1]) << 8) |
        (static_cast<std::uint32_t>(b[2]) << 16) | (static_cast<std::uint32_t>(b[3]) << 24);
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

}  // namespace

NoiseVolume readNrrd(const std::string& path, std::map<std::string, std::string>* keyValues) {
    const Bytes data = readAll(path);
    Lines lines{data};
    const Header header = readHeader(path, lines, keyValues);

    // Sizes come from the file: compare without overflowing.
    const std::size_t payload = data.size() - lines.pos;
    const auto w = static_cast<std::size_t>(header.size.width);
    const auto h = static_cast<std::size_t>(header.size.height);
    const auto d = static_cast<std::size_t>(header.size.depth);
    const std::size_t count = payload / 4;
    if (payload % 4 != 0 || count % w != 0 || count / w % h != 0 || count / w / h != d) {
        badFile(path, "sizes " + std::to_string(w) + " " + std::to_string(h) + " " +
                          std::to_string(d) + " do not match the " + std::to_string(payload) +
                          " bytes of data");
    }
    NoiseVolume v;
    v.width = header.size.width;
    v.height = header.size.height;
    v.depth = header.size.depth;
    v.values.resize(count);
    for (std::size_t i = 0; i < count; ++i) {
        v.values[i] = decodeLittleEndian(data.data() + lines.pos + 4 * i);
    }
    return v;
}

}  // namespace water::test
