// PNG output and image comparison.
#include "common/core/image.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <stdexcept>

#include <sys/resource.h>
#include <sys/stat.h>

using namespace water;
namespace fs = std::filesystem;

namespace {
Image gradient(int w, int h) {
    Image image{w, h, 4, {}};
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            image.pixels.push_back(static_cast<std::uint8_t>(x * 16));
            image.pixels.push_back(static_cast<std::uint8_t>(y * 16));
            image.pixels.push_back(128);
            image.pixels.push_back(255);
        }
    }
    return image;
}

// A fresh folder for one test, removed afterwards.
struct ShotFolder {
    fs::path root = fs::temp_directory_path() /
                    ("water_shot_test_" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    ShotFolder() { fs::create_directories(root); }
    ~ShotFolder() { fs::remove_all(root); }
    std::string operator/(const std::string& name) const { return (root / name).string(); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(root / name, std::ios::binary) << text;
    }
    std::string read(const std::string& name) const {
        std::ifstream in(root / name, std::ios::binary);
        std::ostringstream text;
        text << in.rdbuf();
        return text.str();
    }
    // The names in the folder: what a test expects, and nothing left behind.
    std::set<std::string> names() const {
        std::set<std::string> all;
        for (const auto& entry : fs::directory_iterator(root)) {
            all.insert(entry.path().filename().string());
        }
        return all;
    }
};

// Noise compresses badly: its PNG is larger than the file-size limit set below.
Image noise(int side) {
    Image image{side, side, 4, {}};
    std::uint32_t state = 12345;
    for (int i = 0; i < side * side * 4; ++i) {
        state = state * 1664525u + 1013904223u;
        image.pixels.push_back(static_cast<std::uint8_t>(state >> 24));
    }
    return image;
}
}  // namespace

TEST_CASE("a PNG written is read back unchanged", "[image]") {
    const fs::path path = fs::temp_directory_path() / "water_image_test.png";
    const Image image = gradient(8, 4);
    writePng(path.string(), image);
    const Image back = readPng(path.string());
    CHECK(back.width == 8);
    CHECK(back.height == 4);
    CHECK(back.pixels == image.pixels);
    CHECK_FALSE(fs::exists(path.string() + ".tmp"));
    fs::remove(path);
}

TEST_CASE("an unwritable path throws and leaves no file", "[image]") {
    const std::string path = "/nonexistent-folder/shot.png";
    std::string reason;
    CHECK_FALSE(canCreateFile(path, reason));
    CHECK_THAT(reason, Catch::Contains("does not exist"));
    CHECK_THROWS_WITH(writePng(path, gradient(2, 2)), Catch::Contains(path));
    CHECK_FALSE(fs::exists(path));
    CHECK_FALSE(canCreateFile(fs::temp_directory_path().string(), reason));  // a folder
    CHECK(canCreateFile((fs::temp_directory_path() / "ok.png").string(), reason));
}

TEST_CASE("a screenshot leaves the user's FILE.tmp untouched", "[image]") {
    ShotFolder f;
    f.write("keep.png.tmp", "the user's own file");
    std::string reason;
    CHECK(canCreateFile(f / "keep.png", reason));
    writePng(f / "keep.png", gradient(4, 4));
    CHECK(f.read("keep.png.tmp") == "the user's own file");
    CHECK(readPng(f / "keep.png").pixels == gradient(4, 4).pixels);
    CHECK(f.names() == std::set<std::string>{"keep.png", "keep.png.tmp"});
}

TEST_CASE("a symbolic link is refused, whatever it points to, and left as it was", "[image]") {
    ShotFolder f;
    f.write("real.txt", "data");
    fs::create_symlink(f.root / "real.txt", f.root / "link.png");
    fs::create_symlink(f.root / "nowhere.png", f.root / "dangling.png");
    for (const char* name : {"link.png", "dangling.png"}) {
        std::string reason;
        CHECK_FALSE(canCreateFile(f / name, reason));
        CHECK_THAT(reason, Catch::Contains("symbolic link"));
        CHECK_THROWS_WITH(writePng(f / name, gradient(2, 2)),
                          Catch::Contains(f / name) && Catch::Contains("symbolic link"));
        CHECK(fs::is_symlink(f.root / name));
    }
    CHECK(fs::read_symlink(f.root / "link.png") == f.root / "real.txt");
    CHECK(f.read("real.txt") == "data");
    CHECK(f.names() == std::set<std::string>{"real.txt", "link.png", "dangling.png"});
}

TEST_CASE("a FIFO is refused and left as it was", "[image]") {
    ShotFolder f;
    REQUIRE(mkfifo((f / "pipe.png").c_str(), 0600) == 0);
    std::string reason;
    CHECK_FALSE(canCreateFile(f / "pipe.png", reason));
    CHECK_THAT(reason, Catch::Contains("FIFO"));
    CHECK_THROWS_WITH(writePng(f / "pipe.png", gradient(2, 2)), Catch::Contains("FIFO"));
    CHECK(fs::is_fifo(fs::symlink_status(f.root / "pipe.png")));
    CHECK(f.names() == std::set<std::string>{"pipe.png"});
}

TEST_CASE("a folder is refused and left as it was", "[image]") {
    ShotFolder f;
    fs::create_directory(f.root / "shot.png");
    std::string reason;
    CHECK_FALSE(canCreateFile(f / "shot.png", reason));
    CHECK_THAT(reason, Catch::Contains("folder"));
    CHECK_THROWS_WITH(writePng(f / "shot.png", gradient(2, 2)), Catch::Contains("folder"));
    CHECK(fs::is_directory(f.root / "shot.png"));
    CHECK(fs::is_empty(f.root / "shot.png"));
    CHECK(f.names() == std::set<std::string>{"shot.png"});
}

TEST_CASE("an existing regular file is replaced and a new path is created", "[image]") {
    ShotFolder f;
    f.write("old.png", "an old screenshot");
    std::string reason;
    CHECK(canCreateFile(f / "old.png", reason));
    CHECK(canCreateFile(f / "new.png", reason));
    CHECK(f.names() == std::set<std::string>{"old.png"});  // the checks leave nothing
    writePng(f / "old.png", gradient(4, 2));
    writePng(f / "new.png", gradient(2, 4));
    CHECK(readPng(f / "old.png").width == 4);
    CHECK(readPng(f / "new.png").width == 2);
    CHECK(f.names() == std::set<std::string>{"old.png", "new.png"});
    // With the mode of any new file (mkstemp's temporary file is private).
    const mode_t mask = umask(022);
    writePng(f / "new.png", gradient(2, 4));
    umask(mask);
    CHECK((fs::status(f.root / "new.png").permissions() & fs::perms::all) ==
          (fs::perms::owner_read | fs::perms::owner_write | fs::perms::group_read |
           fs::perms::others_read));
}

TEST_CASE("a failed write leaves nothing behind and the old file as it was", "[image]") {
    ShotFolder f;
    f.write("shot.png", "an old screenshot");
    // Files may grow to 4 KiB only (this holds for root too): writing the PNG fails midway.
    rlimit saved{};
    REQUIRE(getrlimit(RLIMIT_FSIZE, &saved) == 0);
    const auto previous = std::signal(SIGXFSZ, SIG_IGN);
    rlimit small = saved;
    small.rlim_cur = 4096;
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string message;
    try {
        writePng(f / "shot.png", noise(64));
    } catch (const std::runtime_error& error) {
        message = error.what();
    }
    setrlimit(RLIMIT_FSIZE, &saved);
    std::signal(SIGXFSZ, previous);
    CHECK_THAT(message, Catch::Contains("cannot write " + f / "shot.png"));
    CHECK(f.read("shot.png") == "an old screenshot");
    CHECK(f.names() == std::set<std::string>{"shot.png"});
}

TEST_CASE("image comparison measures mean, max and share of differing pixels", "[image]") {
    const Image a = gradient(4, 4);
    Image b = a;
    b.pixels[0] = static_cast<std::uint8_t>(b.pixels[0] + 40);  // one channel of one pixel
    const ImageDifference d = compareImages(a, b, 10);
    CHECK(d.maxAbs == 40);
    // 40 over 4*4 pixels * 4 channels = 40 / 64 = 0.625
    CHECK(d.meanAbs == Approx(0.625));
    CHECK(d.pixelsAbove == 1);
    CHECK(d.fractionAbove == Approx(1.0 / 16.0));
    CHECK(compareImages(a, b, 40).pixelsAbove == 0);  // "beyond" the threshold, not at it
    CHECK(compareImages(a, a, 0).maxAbs == 0);
    CHECK_THROWS(compareImages(a, gradient(2, 2), 0));
}

TEST_CASE("a region's mean colour averages its pixels, channel by channel", "[image]") {
    const Image image = gradient(4, 4);  // R = 16 x, G = 16 y, B = 128, A = 255
    // Pixels (1, 2) and (2, 2): R is 16 and 32, G is 32 for both.
    const std::vector<double> mean = meanColor(image, ImageRegion{1, 2, 2, 1});
    REQUIRE(mean.size() == 4);
    CHECK(mean[0] == Approx(24.0));
    CHECK(mean[1] == Approx(32.0));
    CHECK(mean[2] == Approx(128.0));
    CHECK(mean[3] == Approx(255.0));
    // The whole image: R and G are each the mean of 0, 16, 32, 48.
    const std::vector<double> all = meanColor(image, wholeImage(image));
    CHECK(all[0] == Approx(24.0));
    CHECK(all[1] == Approx(24.0));
    CHECK_THROWS_AS(meanColor(image, ImageRegion{3, 0, 2, 1}), std::invalid_argument);
    CHECK_THROWS_AS(meanColor(image, ImageRegion{0, 0, 0, 1}), std::invalid_argument);
    CHECK_THROWS_AS(meanColor(image, ImageRegion{-1, 0, 1, 1}), std::invalid_argument);
}

TEST_CASE("regions are compared pixel by pixel, also between two images", "[image]") {
    const Image image = gradient(4, 4);
    // Shifted one pixel to the right, only R changes, by 16 at each of the 4 pixels: the mean
    // over 4 pixels x 4 channels is 16 * 4 / 16 = 4.
    CHECK(regionDifference(image, ImageRegion{0, 0, 2, 2}, image, ImageRegion{1, 0, 2, 2}) ==
          Approx(4.0));
    // Pixel (0, 0) against (3, 3): R and G each differ by 48, so (48 + 48) / 4 = 24.
    CHECK(regionDifference(image, ImageRegion{0, 0, 1, 1}, image, ImageRegion{3, 3, 1, 1}) ==
          Approx(24.0));
    Image other = image;
    other.pixels[(2 * 4 + 1) * 4 + 2] = 0;  // pixel (1, 2): blue from 128 to 0
    CHECK(regionDifference(image, wholeImage(image), other, wholeImage(other)) ==
          Approx(128.0 / 64.0));
    // A region that leaves that pixel out sees no difference.
    CHECK(regionDifference(image, ImageRegion{2, 0, 2, 4}, other, ImageRegion{2, 0, 2, 4}) == 0.0);
    CHECK_THROWS_AS(
        regionDifference(image, ImageRegion{0, 0, 2, 2}, image, ImageRegion{0, 0, 2, 1}),
        std::invalid_argument);
    CHECK_THROWS_AS(regionDifference(image, wholeImage(image), gradient(2, 2), wholeImage(image)),
                    std::invalid_argument);
}

TEST_CASE("a mip level is the rounded mean of each 2x2 block, down to one pixel", "[image]") {
    // 4x2, one channel: the blocks are {0, 10, 20, 31} and {100, 101, 200, 201}.
    const Image image{4, 2, 1, {0, 10, 100, 101, 20, 31, 200, 201}};
    const Image half = halveImage(image);
    CHECK(half.width == 2);
    CHECK(half.height == 1);
    CHECK(half.channels == 1);
    // 61 / 4 = 15.25 rounds down, 602 / 4 = 150.5 rounds up.
    CHECK(half.pixels == std::vector<std::uint8_t>{15, 151});
    // A side already at 1 pixel stays there; the other halves: (15 + 151) / 2 = 83.
    const Image last = halveImage(half);
    CHECK(last.width == 1);
    CHECK(last.height == 1);
    CHECK(last.pixels == std::vector<std::uint8_t>{83});

    SECTION("every channel on its own") {
        const Image rgba = halveImage(gradient(2, 2));  // x*16, y*16, 128, 255
        CHECK(rgba.pixels == std::vector<std::uint8_t>{8, 8, 128, 255});
    }
    SECTION("a chain from 8x4 has 4 levels and keeps a flat image flat") {
        Image level{8, 4, 4, std::vector<std::uint8_t>(8 * 4 * 4, 77)};
        int levels = 1;
        while (level.width > 1 || level.height > 1) {
            level = halveImage(level);
            ++levels;
            for (std::uint8_t value : level.pixels) {
                REQUIRE(value == 77);
            }
        }
        CHECK(levels == 4);
    }
    SECTION("sides that are not powers of two, and a single pixel, are refused") {
        CHECK_THROWS_AS(halveImage(Image{6, 4, 1, std::vector<std::uint8_t>(24)}),
                        std::invalid_argument);
        CHECK_THROWS_AS(halveImage(last), std::invalid_argument);
    }
}
