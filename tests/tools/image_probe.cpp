// image_probe IMAGE.png CHECK ...: one check of a rendered image, for the command-line tests.
//   size W H                             the image is W x H pixels
//   color REGION R,G,B TOLERANCE         the region's mean colour is within TOLERANCE levels
//                                        (0..255) of R,G,B in every channel
//   samecolor REGION OTHER.png REGION TOLERANCE   the two regions' mean colours are within
//                                        TOLERANCE levels in every channel (images of the same
//                                        scene at different sizes have about the same means)
//   differs REGION OTHER.png REGION MIN  the two regions differ by at least MIN on average,
//                                        pixel by pixel (mean absolute channel difference)
//   same REGION OTHER.png REGION MAX     ... by at most MAX (0: the same pixels)
//   fewdark REGION LEVEL MAX             at most MAX pixels of the region have every channel at
//                                        or below LEVEL (a hole in the picture, or a NaN written
//                                        as 0, shows as black)
//   changed REGION OTHER.png LEVELS MINSHARE   at least MINSHARE (0..1) of the region's pixels
//                                        differ from OTHER's same pixels by more than LEVELS in
//                                        some channel
//   luminance REGION MIN                 the region's mean luminance (0.2126 R + 0.7152 G +
//                                        0.0722 B, in levels) is at least MIN
//   stripes REGION MAX                   the standard deviation of the region's column means of
//                                        luminance is at most MAX levels (broad bright stripes
//                                        make it large)
//   grid REGION FLAT.png AXIS MINRATIO  a tile grid shows: the region's luminance averaged
//                                        along AXIS (rows: one mean per row, where horizontal
//                                        lines add up; columns) has, at the frequency where
//                                        FLAT's is strongest (the grid under flat water), a
//                                        peak at least MINRATIO times the median power of the
//                                        frequencies 1.5 to 6 cycles either side
//   newred REGION OTHER.png MAX          at most MAX pixels of the region are red-dominant (red
//                                        above green and blue by 8 levels) where OTHER's are not
// REGION is X,Y,W,H in pixels from the top-left corner, or "all". Prints what it measured;
// exit 0 when the check holds, 1 when not (or a file cannot be read), 2 on bad usage.
#include "common/core/image.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <functional>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

// Bad usage: exit status 2.
struct UsageError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

using Args = std::vector<std::string>;

std::vector<double> numbers(const std::string& text, std::size_t count, const char* what) {
    std::vector<double> values;
    std::stringstream in(text);
    std::string item;
    while (std::getline(in, item, ',')) {
        char* end = nullptr;
        const double v = std::strtod(item.c_str(), &end);
        if (item.empty() || *end != '\0') {
            throw UsageError(std::string("bad ") + what + " '" + text + "'");
        }
        values.push_back(v);
    }
    if (values.size() != count) {
        throw UsageError(std::string("bad ") + what + " '" + text + "'");
    }
    return values;
}

double number(const std::string& text, const char* what) {
    return numbers(text, 1, what)[0];
}

water::ImageRegion region(const std::string& text, const water::Image& image) {
    if (text == "all") {
        return water::wholeImage(image);
    }
    const std::vector<double> v = numbers(text, 4, "region (X,Y,W,H or all)");
    const water::ImageRegion r{static_cast<int>(v[0]), static_cast<int>(v[1]),
                               static_cast<int>(v[2]), static_cast<int>(v[3])};
    if (r.x < 0 || r.y < 0 || r.width < 1 || r.height < 1 || r.x + r.width > image.width ||
        r.y + r.height > image.height) {
        throw UsageError("region '" + text + "' is not inside the image");
    }
    return r;
}

// The channels of pixel (x, y), an RGB image.
const std::uint8_t* pixel(const water::Image& image, int x, int y) {
    return image.pixels.data() +
           (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(x)) *
               3;
}

double luminanceAt(const water::Image& image, int x, int y) {
    const std::uint8_t* p = pixel(image, x, y);
    return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2];
}

// Calls `visit(x, y)` for every pixel of the region.
void forEach(const water::ImageRegion& r, const std::function<void(int, int)>& visit) {
    for (int y = r.y; y < r.y + r.height; ++y) {
        for (int x = r.x; x < r.x + r.width; ++x) {
            visit(x, y);
        }
    }
}

bool sizeCheck(const water::Image& image, const Args& a) {
    std::printf("%s is %dx%d\n", a[0].c_str(), image.width, image.height);
    return image.width == std::atoi(a[2].c_str()) && image.height == std::atoi(a[3].c_str());
}

bool fewDark(const water::Image& image, const Args& a) {
    const int level = std::atoi(a[3].c_str());
    const long limit = std::atol(a[4].c_str());
    long dark = 0;
    forEach(region(a[2], image), [&](int x, int y) {
        const std::uint8_t* p = pixel(image, x, y);
        dark += p[0] <= level && p[1] <= level && p[2] <= level ? 1 : 0;
    });
    std::printf("%ld pixels of %s at or below %d in every channel (at most %ld)\n", dark,
                a[2].c_str(), level, limit);
    return dark <= limit;
}

bool color(const water::Image& image, const Args& a) {
    const std::vector<double> mean = water::meanColor(image, region(a[2], image));
    const std::vector<double> expected = numbers(a[3], 3, "colour (R,G,B)");
    const double tolerance = number(a[4], "tolerance");
    std::printf("mean colour of %s: %.1f,%.1f,%.1f (expected %s within %g)\n", a[2].c_str(),
                mean[0], mean[1], mean[2], a[3].c_str(), tolerance);
    for (std::size_t c = 0; c < 3; ++c) {
        if (std::abs(mean[c] - expected[c]) > tolerance) {
            return false;
        }
    }
    return true;
}

bool sameColor(const water::Image& image, const Args& a) {
    const water::Image other = water::readPng(a[3], 3);
    const std::vector<double> m = water::meanColor(image, region(a[2], image));
    const std::vector<double> n = water::meanColor(other, region(a[4], other));
    const double tolerance = number(a[5], "tolerance");
    std::printf("mean colour of %s: %.1f,%.1f,%.1f; of %s of %s: %.1f,%.1f,%.1f (within %g)\n",
                a[2].c_str(), m[0], m[1], m[2], a[4].c_str(), a[3].c_str(), n[0], n[1], n[2],
                tolerance);
    for (std::size_t c = 0; c < 3; ++c) {
        if (std::abs(m[c] - n[c]) > tolerance) {
            return false;
        }
    }
    return true;
}

bool differsOrSame(const water::Image& image, const Args& a) {
    const water::Image other = water::readPng(a[3], 3);
    const double d =
        water::regionDifference(image, region(a[2], image), other, region(a[4], other));
    const double limit = number(a[5], "limit");
    const bool differs = a[1] == "differs";
    std::printf("%s of %s against %s of %s: mean difference %.3f (%s %g)\n", a[2].c_str(),
                a[0].c_str(), a[4].c_str(), a[3].c_str(), d, differs ? "at least" : "at most",
                limit);
    return differs ? d >= limit : d <= limit;
}

bool changed(const water::Image& image, const Args& a) {
    const water::Image other = water::readPng(a[3], 3);
    if (other.width != image.width || other.height != image.height) {
        throw UsageError("'changed' compares images of the same size");
    }
    const double levels = number(a[4], "levels");
    const double least = number(a[5], "share");
    long count = 0;
    long total = 0;
    forEach(region(a[2], image), [&](int x, int y) {
        const std::uint8_t* p = pixel(image, x, y);
        const std::uint8_t* q = pixel(other, x, y);
        int most = 0;
        for (int c = 0; c < 3; ++c) {
            most = std::max(most, std::abs(static_cast<int>(p[c]) - static_cast<int>(q[c])));
        }
        count += most > levels ? 1 : 0;
        ++total;
    });
    const double share = static_cast<double>(count) / static_cast<double>(total);
    std::printf("%.2f%% of %s changed by more than %g levels against %s (at least %.2f%%)\n",
                100.0 * share, a[2].c_str(), levels, a[3].c_str(), 100.0 * least);
    return share >= least;
}

bool luminance(const water::Image& image, const Args& a) {
    double sum = 0.0;
    long n = 0;
    forEach(region(a[2], image), [&](int x, int y) {
        sum += luminanceAt(image, x, y);
        ++n;
    });
    const double mean = sum / static_cast<double>(n);
    const double least = number(a[3], "luminance");
    std::printf("mean luminance of %s: %.1f levels (at least %g)\n", a[2].c_str(), mean, least);
    return mean >= least;
}

// The mean luminance of each column of the region.
std::vector<double> columnMeans(const water::Image& image, const water::ImageRegion& r) {
    std::vector<double> means(static_cast<std::size_t>(r.width), 0.0);
    forEach(r, [&](int x, int y) {
        means[static_cast<std::size_t>(x - r.x)] += luminanceAt(image, x, y) / r.height;
    });
    return means;
}

bool stripes(const water::Image& image, const Args& a) {
    const std::vector<double> means = columnMeans(image, region(a[2], image));
    double mean = 0.0;
    for (double m : means) {
        mean += m / static_cast<double>(means.size());
    }
    double variance = 0.0;
    for (double m : means) {
        variance += (m - mean) * (m - mean) / static_cast<double>(means.size());
    }
    const double deviation = std::sqrt(variance);
    const double most = number(a[3], "levels");
    std::printf("column means of %s: standard deviation %.2f levels (at most %g)\n", a[2].c_str(),
                deviation, most);
    return deviation <= most;
}

// The region's luminance averaged along one axis: one mean per row ("rows": the profile
// down the region, where horizontal lines show) or per column ("columns"). Averaging first
// adds up what repeats at the same place in every row and averages out what does not.
std::vector<double> profile(const water::Image& image, const water::ImageRegion& r,
                            const std::string& axis) {
    const bool rows = axis == "rows";
    if (!rows && axis != "columns") {
        throw UsageError("'grid' needs the axis rows or columns, not '" + axis + "'");
    }
    std::vector<double> means(static_cast<std::size_t>(rows ? r.height : r.width), 0.0);
    const double count = rows ? r.width : r.height;
    forEach(r, [&](int x, int y) {
        means[static_cast<std::size_t>(rows ? y - r.y : x - r.x)] +=
            luminanceAt(image, x, y) / count;
    });
    return means;
}

// The power of a profile at `cycles` (not necessarily whole) across it, its mean removed and
// a Hann window applied so that a frequency between two whole ones does not leak far.
double powerAt(const std::vector<double>& values, double cycles) {
    const double pi = 3.14159265358979323846;
    const auto n = static_cast<double>(values.size());
    double mean = 0.0;
    for (double v : values) {
        mean += v / n;
    }
    double re = 0.0;
    double im = 0.0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        const double t = static_cast<double>(i);
        const double window = 0.5 - 0.5 * std::cos(2.0 * pi * t / (n - 1.0));
        const double angle = 2.0 * pi * cycles * t / n;
        re += (values[i] - mean) * window * std::cos(angle);
        im -= (values[i] - mean) * window * std::sin(angle);
    }
    return re * re + im * im;
}

constexpr double kGridStep = 0.25;      // the frequencies looked at, in cycles across the region
constexpr double kGridLowest = 8.0;     // below: the region's own large shapes, not a grid
constexpr double kGridPeakReach = 0.5;  // the peak here may lie this far from the reference's
constexpr double kGridNear = 1.5;       // the frequencies around the peak: from here ...
constexpr double kGridFar = 6.0;        // ... to here either side

bool grid(const water::Image& image, const Args& a) {
    const water::ImageRegion r = region(a[2], image);
    const water::Image flat = water::readPng(a[3], 3);
    if (flat.width != image.width || flat.height != image.height) {
        throw UsageError("'grid' compares images of the same size");
    }
    const std::vector<double> here = profile(image, r, a[4]);
    const std::vector<double> reference = profile(flat, r, a[4]);
    const double least = number(a[5], "ratio");
    const double highest = static_cast<double>(here.size()) / 2.0 - kGridFar;
    if (highest < kGridLowest) {
        throw UsageError("'grid' needs a region at least 28 pixels along its axis");
    }
    // The grid's frequency: the reference's strongest, where nothing moves the lines.
    double cycles = kGridLowest;
    double strongest = -1.0;
    for (double f = kGridLowest; f <= highest; f += kGridStep) {
        const double p = powerAt(reference, f);
        if (p > strongest) {
            strongest = p;
            cycles = f;
        }
    }
    double peak = 0.0;
    std::vector<double> around;
    for (double d = -kGridFar; d <= kGridFar; d += kGridStep) {
        const double p = powerAt(here, cycles + d);
        if (std::abs(d) <= kGridPeakReach) {
            peak = std::max(peak, p);
        } else if (std::abs(d) >= kGridNear && cycles + d > 0.0) {
            around.push_back(p);
        }
    }
    std::sort(around.begin(), around.end());
    const double median = around[around.size() / 2];
    const double ratio = peak / std::max(median, 1e-12);
    std::printf(
        "%s of %s: the grid of %s at %.2f cycles (%.1f pixels) is %.1f times the "
        "median power around it (at least %g)\n",
        a[4].c_str(), a[2].c_str(), a[3].c_str(), cycles, static_cast<double>(here.size()) / cycles,
        ratio, least);
    return ratio >= least;
}

bool redDominant(const std::uint8_t* p) {
    return p[0] > p[1] + 8 && p[0] > p[2] + 8;
}

bool newRed(const water::Image& image, const Args& a) {
    const water::Image other = water::readPng(a[3], 3);
    if (other.width != image.width || other.height != image.height) {
        throw UsageError("'newred' compares images of the same size");
    }
    const long most = std::atol(a[4].c_str());
    long count = 0;
    forEach(region(a[2], image), [&](int x, int y) {
        count += redDominant(pixel(image, x, y)) && !redDominant(pixel(other, x, y)) ? 1 : 0;
    });
    std::printf("%ld pixels of %s red-dominant where %s's are not (at most %ld)\n", count,
                a[2].c_str(), a[3].c_str(), most);
    return count <= most;
}

bool check(const Args& args) {
    // Each check: its function and how many arguments the command line has with it.
    static const std::map<std::string,
                          std::pair<bool (*)(const water::Image&, const Args&), std::size_t>>
        checks = {{"size", {sizeCheck, 4}},        {"fewdark", {fewDark, 5}},
                  {"color", {color, 5}},           {"samecolor", {sameColor, 6}},
                  {"differs", {differsOrSame, 6}}, {"same", {differsOrSame, 6}},
                  {"changed", {changed, 6}},       {"luminance", {luminance, 4}},
                  {"stripes", {stripes, 4}},       {"grid", {grid, 6}},
                  {"newred", {newRed, 5}}};
    const auto found = checks.find(args.at(1));
    if (found == checks.end() || found->second.second != args.size()) {
        throw UsageError("unknown check or wrong number of arguments: " + args.at(1));
    }
    return found->second.first(water::readPng(args[0], 3), args);
}

}  // namespace

int main(int argc, char** argv) {
    const Args args(argv + 1, argv + argc);
    try {
        if (args.size() < 2) {
            throw UsageError("no check given");
        }
        if (check(args)) {
            return 0;
        }
        std::printf("image_probe: the check does not hold\n");
        return 1;
    } catch (const UsageError& error) {
        std::fprintf(
            stderr,
            "image_probe: %s\nusage: image_probe IMAGE.png size W H | color REGION "
            "R,G,B TOLERANCE | samecolor REGION OTHER.png REGION TOLERANCE | differs "
            "REGION OTHER.png REGION MIN | same REGION OTHER.png REGION MAX | fewdark "
            "REGION LEVEL MAX | changed REGION OTHER.png LEVELS MINSHARE | luminance "
            "REGION MIN | stripes REGION MAX | grid REGION FLAT.png AXIS MINRATIO | newred "
            "REGION OTHER.png MAX\n",
            error.what());
        return 2;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "image_probe: %s\n", error.what());
        return 1;
    }
}
