// image_compose: puts rendered frames together, for scripts/compare.sh and the tests.
//
//   image_compose side-by-side OUT.png LABEL A.png LABEL B.png ... [--difference [--threshold N]]
//       the frames in a row under a label bar; --difference adds a panel with the first two
//       frames' difference amplified and prints its summary (mean, max, the share of pixels
//       changed by more than N levels of 255 in a channel, default 8, and by any amount)
//   image_compose crop IN.png X Y W H OUT.png     a rectangle, rows from the top
//   image_compose zoom IN.png FACTOR OUT.png      each pixel as a FACTOR x FACTOR block
//   image_compose size IN.png                     prints WxH
//   image_compose equal A.png B.png               every pixel the same, byte for byte
//   image_compose check-split FRAME.png LEFT.png RIGHT.png
//       a compare-mode frame (--set compare=on) against the two renders it is made of: left
//       of the divider and below the labels it must equal LEFT, right of it RIGHT
//
// Exit status: 0 success (or equal), 1 a file that cannot be read or written, or images that
// differ, 2 bad usage. An output file is written whole or not at all.
#include "common/core/image_compose.hpp"
#include "common/core/image.hpp"
#include "common/core/split_view.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

constexpr int kDifferenceGain = 8;
// Rounding alone moves many pixels by a level or two (a different shader computing the same
// colour, a sum in another order): a pixel counts as changed above this many levels.
constexpr int kDefaultThreshold = 8;

class Usage : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

const char* const kUsage =
    "usage: image_compose side-by-side OUT.png LABEL A.png LABEL B.png ... [--difference "
    "[--threshold N]]\n"
    "       image_compose crop IN.png X Y W H OUT.png\n"
    "       image_compose zoom IN.png FACTOR OUT.png\n"
    "       image_compose size IN.png\n"
    "       image_compose equal A.png B.png\n"
    "       image_compose check-split FRAME.png LEFT.png RIGHT.png\n";

int number(const std::string& text, const char* what) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < 0 || v > 1000000) {
        throw Usage(std::string("bad ") + what + " '" + text + "': expected a whole number >= 0");
    }
    return static_cast<int>(v);
}

void write(const std::string& path, const water::Image& image) {
    water::writePng(path, image);
    std::printf("wrote %s (%dx%d)\n", path.c_str(), image.width, image.height);
}

int sideBySide(const std::vector<std::string>& args) {
    std::vector<std::string> rest;
    bool difference = false;
    int threshold = kDefaultThreshold;
    for (std::size_t i = 0; i < args.size(); ++i) {
        if (args[i] == "--difference") {
            difference = true;
        } else if (args[i] == "--threshold") {
            if (i + 1 == args.size()) {
                throw Usage("--threshold takes a number of levels, 0..254");
            }
            threshold = number(args[++i], "threshold");
            if (threshold > 254) {
                throw Usage("bad threshold '" + args[i] + "': expected 0..254 levels");
            }
        } else {
            rest.push_back(args[i]);
        }
    }
    if (rest.size() < 5 || rest.size() % 2 == 0) {
        throw Usage("side-by-side takes OUT.png and then LABEL FILE pairs, at least two");
    }
    std::vector<water::LabelledPanel> panels;
    for (std::size_t i = 1; i + 1 < rest.size(); i += 2) {
        panels.push_back({rest[i], water::readPng(rest[i + 1], 4)});
    }
    if (difference) {
        const water::Image& a = panels[0].image;
        const water::Image& b = panels[1].image;
        const water::ImageDifference d = water::compareImages(a, b, threshold);
        const water::ImageDifference any = water::compareImages(a, b, 0);
        std::printf(
            "difference of the first two: mean %.3f, max %d (of 255), %.2f%% of pixels "
            "changed by more than %d levels (%.2f%% by any amount)\n",
            d.meanAbs, d.maxAbs, d.fractionAbove * 100.0, threshold, any.fractionAbove * 100.0);
        panels.push_back({"difference x" + std::to_string(kDifferenceGain),
                          water::amplifiedDifference(a, b, kDifferenceGain)});
    }
    write(rest[0], water::sideBySide(panels));
    return 0;
}

int equal(const std::string& first, const std::string& second) {
    const water::Image a = water::readPng(first, 4);
    const water::Image b = water::readPng(second, 4);
    if (a.width != b.width || a.height != b.height) {
        std::printf("different sizes: %dx%d and %dx%d\n", a.width, a.height, b.width, b.height);
        return 1;
    }
    const water::ImageDifference d = water::compareImages(a, b, 0);
    std::printf("mean %.3f, max %d, %.2f%% of pixels differ\n", d.meanAbs, d.maxAbs,
                d.fractionAbove * 100.0);
    return d.maxAbs == 0 ? 0 : 1;
}

int checkSplit(const std::string& framePath, const std::string& leftPath,
               const std::string& rightPath) {
    const water::Image frame = water::readPng(framePath, 4);
    const water::Image left = water::readPng(leftPath, 4);
    const water::Image right = water::readPng(rightPath, 4);
    for (const water::Image* other : {&left, &right}) {
        if (other->width != frame.width || other->height != frame.height) {
            std::printf("different sizes: the frame is %dx%d, a render %dx%d\n", frame.width,
                        frame.height, other->width, other->height);
            return 1;
        }
    }
    const water::SplitView split = water::splitView(frame.width, frame.height);
    long leftPixels = 0, leftDiffer = 0, rightPixels = 0, rightDiffer = 0;
    for (int y = 0; y < frame.height; ++y) {
        for (int x = 0; x < frame.width; ++x) {
            const std::size_t i =
                (static_cast<std::size_t>(y) * static_cast<std::size_t>(frame.width) +
                 static_cast<std::size_t>(x)) *
                4;
            auto same = [&](const water::Image& other) {
                return std::equal(frame.pixels.begin() + static_cast<std::ptrdiff_t>(i),
                                  frame.pixels.begin() + static_cast<std::ptrdiff_t>(i + 4),
                                  other.pixels.begin() + static_cast<std::ptrdiff_t>(i));
            };
            if (split.inLeftRender(x, y)) {
                ++leftPixels;
                leftDiffer += same(left) ? 0 : 1;
            } else if (split.inRightRender(x, y)) {
                ++rightPixels;
                rightDiffer += same(right) ? 0 : 1;
            }
        }
    }
    std::printf(
        "left of the divider (x < %d, y >= %d): %ld of %ld pixels differ from %s\n"
        "right of it (x >= %d): %ld of %ld pixels differ from %s\n",
        split.dividerX, split.labelHeight, leftDiffer, leftPixels, leftPath.c_str(),
        split.dividerX + split.dividerWidth, rightDiffer, rightPixels, rightPath.c_str());
    return leftDiffer == 0 && rightDiffer == 0 && leftPixels > 0 && rightPixels > 0 ? 0 : 1;
}

int run(const std::vector<std::string>& args) {
    const std::string command = args.empty() ? "" : args[0];
    const std::vector<std::string> rest(args.begin() + (args.empty() ? 0 : 1), args.end());
    if (command == "side-by-side") {
        return sideBySide(rest);
    }
    if (command == "crop" && rest.size() == 6) {
        const water::Image image = water::readPng(rest[0], 4);
        write(rest[5], water::crop(image, number(rest[1], "X"), number(rest[2], "Y"),
                                   number(rest[3], "W"), number(rest[4], "H")));
        return 0;
    }
    if (command == "zoom" && rest.size() == 3) {
        write(rest[2], water::zoom(water::readPng(rest[0], 4), number(rest[1], "FACTOR")));
        return 0;
    }
    if (command == "size" && rest.size() == 1) {
        const water::Image image = water::readPng(rest[0], 4);
        std::printf("%dx%d\n", image.width, image.height);
        return 0;
    }
    if (command == "equal" && rest.size() == 2) {
        return equal(rest[0], rest[1]);
    }
    if (command == "check-split" && rest.size() == 3) {
        return checkSplit(rest[0], rest[1], rest[2]);
    }
    throw Usage(command.empty() ? "no command" : "bad arguments for '" + command + "'");
}

}  // namespace

int main(int argc, char** argv) {
    try {
        return run(std::vector<std::string>(argv + 1, argv + argc));
    } catch (const Usage& error) {
        std::fprintf(stderr, "image_compose: %s\n%s", error.what(), kUsage);
        return 2;
    } catch (const std::invalid_argument& error) {
        std::fprintf(stderr, "image_compose: %s\n", error.what());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "image_compose: %s\n", error.what());
        return 1;
    }
}
