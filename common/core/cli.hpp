// The command line every chapter shares (see README "Running a chapter").
// Pure C++: parsing is tested without a window or a GL context.
#pragma once

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace water {

// Bad usage: the message names the bad argument and the form it takes. Exit status 2.
class UsageError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// A flag that only one chapter understands, e.g. chapter 03's `--export-noise FILE`.
struct ExtraFlag {
    std::string name;     // "--export-noise"
    std::string metavar;  // "FILE.nrrd"
    std::string help;     // one line
};

// The largest frame: 8192 pixels on a side and 32 Mpixel in all (8192x4096; 8K UHD, 7680x4320,
// fits). A chapter's targets grow with the frame (the frame and its depth, the reflection and
// the refraction with theirs, compare mode's second frame): on llvmpipe the largest frame takes
// 0.5 GB (chapter 08) to 0.9 GB (chapter 02 with full-size reflection and refraction), where
// 16384x16384 took 5.5 GB. The driver's own limits are checked once the context exists.
constexpr int kMaxFrameSide = 8192;
constexpr long kMaxFramePixels = 8192L * 4096L;

struct Options {
    bool headless = false;
    int width = 1280;
    int height = 720;
    std::optional<double> fixedTime;  // --time: every frame at that time
    std::optional<int> frames;        // --frames: render N frames, then exit
    std::string screenshot;           // --screenshot: PNG of the last frame
    std::string view;                 // --view: empty means the chapter's default view
    std::vector<std::pair<std::string, std::string>> sets;  // --set NAME=VALUE, in order
    bool listParams = false;
    bool paramsJson = false;  // --params-json: the views and parameters as JSON (the web panel's)
    bool ui = false;
    int benchmarkFrames = 0;  // --benchmark N; 0 = off
    std::string shaderDir;    // --shaders DIR; empty = the configured directory
    bool help = false;
    std::vector<std::pair<std::string, std::string>> extra;  // chapter flags and their values

    // The value given for a chapter flag, or empty.
    std::string extraValue(const std::string& flag) const;
};

// Parses argv[1..argc). Throws UsageError on any bad argument. A flag given twice takes the
// last value.
Options parseCommandLine(int argc, const char* const* argv,
                         const std::vector<ExtraFlag>& extraFlags = {});

// The --help text, with the grammar of numbers and colours.
std::string usageText(const std::string& program, const std::vector<ExtraFlag>& extraFlags = {});

// The one grammar for numbers, in every flag and in --set:
//   a real number is decimal: an optional sign, digits with an optional fraction, and an
//   optional exponent ("2", "-0.5", ".5", "1e-3", "+2.5E2"); a whole number is decimal digits
//   with an optional sign ("42", "-3").
// Nothing else: no spaces, no hexadecimal, no "inf" or "nan". Each returns nothing for text
// not of its form, or whose value does not fit (a real beyond the double range, a whole number
// beyond 64 bits). A real too small for a double reads as 0 (or the nearest denormal).
std::optional<double> parseReal(const std::string& text);
std::optional<long long> parseWhole(const std::string& text);

// Text from the command line as a message shows it: on one line, control characters written as
// \n, \t or \xNN, and cut after 200 characters with "...".
std::string printable(const std::string& text);

}  // namespace water
