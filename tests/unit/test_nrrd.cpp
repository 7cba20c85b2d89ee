// Tests of the NRRD output (chapters/03_noise/nrrd.hpp), read back with tests/nrrd_reader.hpp:
// the header byte for byte, the data, failures that leave no file, and files the reader refuses.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/nrrd.hpp"
#include "tests/nrrd_reader.hpp"

namespace fs = std::filesystem;
using water::NoiseSize;
using water::NoiseVolume;
using water::test::readNrrd;

namespace {

// A directory of its own under the system temp dir, removed at the end.
struct TempDir {
    fs::path path;
    TempDir() {
        std::random_device rd;
        path = fs::temp_directory_path() / ("water_noise_test_" + std::to_string(rd()));
        fs::create_directories(path);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(path, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;
};

std::string fileBytes(const fs::path& p) {
    std::string bytes(static_cast<std::size_t>(fs::file_size(p)), '\0');
    std::ifstream in(p, std::ios::binary);
    in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    REQUIRE(in.gcount() == static_cast<std::streamsize>(bytes.size()));
    return bytes;
}

}  // namespace

TEST_CASE("nrrd: written exactly, read back", "[noise]") {
    TempDir dir;
    const NoiseVolume t = water::turbulenceVolume(NoiseSize{16, 32, 64}, 42, 8);
    const fs::path file = dir.path / "noise.nrrd";
    water::writeNrrd(file.string(), t, 42, 8);

    const std::string expectedHeader =
        "NRRD0004\n"
        "type: float\n"
        "dimension: 3\n"
        "sizes: 16 32 64\n"
        "encoding: raw\n"
        "endian: little\n"
        "noise.seed:=42\n"
        "noise.zoom:=8\n"
        "\n";
    const std::string bytes = fileBytes(file);
    REQUIRE(bytes.size() == expectedHeader.size() + 4 * t.values.size());
    CHECK(bytes.substr(0, expectedHeader.size()) == expectedHeader);

    // The first float, byte by byte, least significant first.
    std::uint32_t bits = 0;
    std::memcpy(&bits, &t.values[0], 4);
    for (std::size_t b = 0; b < 4; ++b) {
        CHECK(static_cast<unsigned char>(bytes[expectedHeader.size() + b]) ==
              ((bits >> (8 * b)) & 0xffu));
    }

    std::map<std::string, std::string> keys;
    const NoiseVolume back = readNrrd(file.string(), &keys);
    CHECK(back.width == 16);
    CHECK(back.height == 32);
    CHECK(back.depth == 64);
    CHECK(back.values == t.values);
    CHECK(keys == std::map<std::string, std::string>{{"noise.seed", "42"}, {"noise.zoom", "8"}});

    // Overwriting an existing file works and leaves only that file behind.
    const NoiseVolume t2 = water::turbulenceVolume(NoiseSize{16, 32, 64}, 43, 8);
    water::writeNrrd(file.string(), t2, 43, 8);
    CHECK(readNrrd(file.string()).values == t2.values);
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);
}

TEST_CASE("nrrd: failures throw and leave no file", "[noise]") {
    using Catch::Matchers::Contains;
    TempDir dir;
    const NoiseVolume t = water::turbulenceVolume(NoiseSize{16, 16, 16}, 42, 4);

    // A directory that does not exist.
    const fs::path missing = dir.path / "no_such_dir" / "noise.nrrd";
    CHECK_THROWS_WITH(water::writeNrrd(missing.string(), t, 42, 4),
                      Contains(missing.string()) && Contains("No such file or directory"));
    CHECK_FALSE(fs::exists(missing));
    CHECK_FALSE(fs::exists(missing.parent_path()));

    // The target is a directory: the temporary file is made, the rename fails,
    // and the temporary file is removed again.
    const fs::path isDir = dir.path / "taken";
    fs::create_directories(isDir);
    CHECK_THROWS_AS(water::writeNrrd(isDir.string(), t, 42, 4), std::runtime_error);
    CHECK_THROWS_WITH(water::writeNrrd(isDir.string(), t, 42, 4), Contains(isDir.string()));
    CHECK(fs::is_directory(isDir));
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 1);

    // A volume whose values do not match its size is refused.
    NoiseVolume broken = t;
    broken.values.pop_back();
    CHECK_THROWS_AS(water::writeNrrd((dir.path / "broken.nrrd").string(), broken, 42, 4),
                    std::invalid_argument);
    CHECK_FALSE(fs::exists(dir.path / "broken.nrrd"));
}

TEST_CASE("nrrd: reading rejects what it does not support", "[noise]") {
    using Catch::Matchers::Contains;
    TempDir dir;
    auto write = [&](const std::string& name, const std::string& content) {
        const fs::path p = dir.path / name;
        std::ofstream(p, std::ios::binary) << content;
        return p.string();
    };
    const std::string head =
        "NRRD0004\ntype: float\ndimension: 3\nsizes: 1 1 2\nencoding: raw\nendian: little\n\n";
    const std::string eightBytes(8, '\0');

    CHECK(readNrrd(write("ok.nrrd", head + eightBytes)).values == std::vector<float>{0.0f, 0.0f});
    CHECK_THROWS_WITH(readNrrd((dir.path / "absent.nrrd").string()),
                      Contains("absent.nrrd") && Contains("No such file"));
    CHECK_THROWS_WITH(readNrrd(write("magic.nrrd", "P6\n1 1\n255\n\n")), Contains("magic"));
    CHECK_THROWS_WITH(readNrrd(write("short.nrrd", head + std::string(7, '\0'))),
                      Contains("bytes of data"));
    CHECK_THROWS_WITH(readNrrd(write("long.nrrd", head + std::string(12, '\0'))),
                      Contains("bytes of data"));
    std::string typeUchar = head;
    typeUchar.replace(typeUchar.find("float"), 5, "uchar");
    CHECK_THROWS_WITH(readNrrd(write("uchar.nrrd", typeUchar + eightBytes)), Contains("uchar"));
    std::string gzip = head;
    gzip.replace(gzip.find("raw"), 3, "gzip");
    CHECK_THROWS_WITH(readNrrd(write("gzip.nrrd", gzip + eightBytes)), Contains("gzip"));
    std::string big = head;
    big.replace(big.find("little"), 6, "big");
    CHECK_THROWS_WITH(readNrrd(write("big.nrrd", big + eightBytes)), Contains("big"));
    CHECK_THROWS_WITH(readNrrd(write("nohead.nrrd", "NRRD0004\ntype: float\n")),
                      Contains("empty line"));
}

TEST_CASE("nrrd: written slice by slice, as from a stored volume", "[noise]") {
    using Catch::Matchers::Contains;
    TempDir dir;
    const water::RandomLattice lattice(NoiseSize{16, 32, 64}, 42);
    NoiseVolume stored;
    water::fillTurbulence(lattice, 8, stored);
    const water::TurbulenceSlices slices(lattice, 8);
    auto workspace = slices.workspace();
    const fs::path streamed = dir.path / "streamed.nrrd";
    water::writeNrrd(streamed.string(), slices.size(), 42, 8,
                     [&](int z, float* slice) { slices.compute(z, slice, workspace); });
    const fs::path whole = dir.path / "whole.nrrd";
    water::writeNrrd(whole.string(), stored, 42, 8);
    CHECK(fileBytes(streamed) == fileBytes(whole));

    // A slice that cannot be made: the error reaches the caller, and no file is left.
    const fs::path failed = dir.path / "failed.nrrd";
    CHECK_THROWS_WITH(water::writeNrrd(failed.string(), NoiseSize{16, 16, 16}, 1, 1,
                                       [](int z, float* slice) {
                                           if (z == 9) {
                                               throw std::runtime_error("slice 9 failed");
                                           }
                                           std::fill(slice, slice + 256, 0.5f);
                                       }),
                      "slice 9 failed");
    CHECK(std::distance(fs::directory_iterator(dir.path), fs::directory_iterator()) == 2);
    CHECK_THROWS_AS(
        water::writeNrrd(failed.string(), NoiseSize{0, 16, 16}, 1, 1, [](int, float*) {}),
        std::invalid_argument);
}
