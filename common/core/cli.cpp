#include "common/core/cli.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <sstream>

namespace water {
namespace {

bool isDigit(char c) {
    return c >= '0' && c <= '9';
}

// The number of decimal digits at `text[i]`, moving i past them.
std::size_t skipDigits(const std::string& text, std::size_t& i) {
    const std::size_t start = i;
    while (i < text.size() && isDigit(text[i])) {
        ++i;
    }
    return i - start;
}

void skipSign(const std::string& text, std::size_t& i) {
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) {
        ++i;
    }
}

// The arguments, one flag at a time: "--flag VALUE" or "--flag=VALUE".
class ArgReader {
  public:
    ArgReader(int argc, const char* const* argv) : args_(argv + 1, argv + argc) {}

    // Moves to the next flag; false after the last.
    bool next() {
        if (started_) {
            ++i_;
        }
        started_ = true;
        if (i_ >= args_.size()) {
            return false;
        }
        flag_ = args_[i_];
        inlineValue_.reset();
        if (const auto eq = flag_.find('='); flag_.rfind("--", 0) == 0 && eq != std::string::npos) {
            inlineValue_ = flag_.substr(eq + 1);
            flag_.resize(eq);
        }
        return true;
    }

    const std::string& flag() const { return flag_; }
    const std::string& given() const { return args_[i_]; }  // as written, value included

    // The flag's value, never empty; `form` is how the flag is written.
    std::string value(const std::string& form) {
        std::string v;
        if (inlineValue_) {
            v = *inlineValue_;
        } else if (i_ + 1 < args_.size() && args_[i_ + 1].rfind("--", 0) != 0) {
            v = args_[++i_];
        } else {
            throw UsageError("missing value for '" + printable(flag_) + "': expected " + form);
        }
        if (v.empty()) {
            throw UsageError("bad argument '" + flag_ + " \"\"': expected " + form);
        }
        return v;
    }

    void noValue() const {
        if (inlineValue_) {
            throw UsageError("bad argument '" + printable(given()) + "': " + flag_ +
                             " takes no value");
        }
    }

  private:
    std::vector<std::string> args_;
    std::size_t i_ = 0;
    bool started_ = false;
    std::string flag_;
    std::optional<std::string> inlineValue_;
};

[[noreturn]] void refuse(const std::string& flag, const std::string& value,
                         const std::string& form) {
    throw UsageError("bad argument '" + flag + " " + printable(value) + "': expected " + form);
}

int wholeIn(const std::string& flag, const std::string& text, long long min, long long max,
            const std::string& form) {
    const std::optional<long long> v = parseWhole(text);
    if (!v || *v < min || *v > max) {
        refuse(flag, text, form);
    }
    return static_cast<int>(*v);
}

void readSize(ArgReader& args, Options& options) {
    const std::string form = "--size WxH, W and H whole numbers in 1.." +
                             std::to_string(kMaxFrameSide) + ", W*H at most " +
                             std::to_string(kMaxFramePixels) + " (8192x4096), e.g. --size 1280x720";
    const std::string v = args.value(form);
    const auto x = v.find('x');
    if (x == std::string::npos) {
        refuse("--size", v, form);
    }
    const std::optional<long long> w = parseWhole(v.substr(0, x));
    const std::optional<long long> h = parseWhole(v.substr(x + 1));
    if (!w || !h || *w < 1 || *h < 1 || *w > kMaxFrameSide || *h > kMaxFrameSide ||
        *w * *h > kMaxFramePixels) {
        refuse("--size", v, form);
    }
    options.width = static_cast<int>(*w);
    options.height = static_cast<int>(*h);
}

void readTime(ArgReader& args, Options& options) {
    // Any finite time: the chapters wrap it into the period of what it drives.
    const std::string form = "--time SECONDS, a finite number >= 0, e.g. --time 2.5";
    const std::string v = args.value(form);
    const std::optional<double> t = parseReal(v);
    if (!t || *t < 0.0) {
        refuse("--time", v, form);
    }
    options.fixedTime = *t;
}

void readSet(ArgReader& args, Options& options) {
    const std::string form = "--set NAME=VALUE, e.g. --set light.intensity=0.8";
    const std::string v = args.value(form);
    const auto eq = v.find('=');
    if (eq == std::string::npos || eq == 0) {
        refuse("--set", v, form);
    }
    options.sets.emplace_back(v.substr(0, eq), v.substr(eq + 1));
}

using FlagReader = void (*)(ArgReader&, Options&);
struct FlagRule {
    const char* name;
    FlagReader read;
};

// Every shared flag and what it sets.
const FlagRule kFlags[] = {
    {"--headless",
     [](ArgReader& a, Options& o) {
         a.noValue();
         o.headless = true;
     }},
    {"--size", readSize},
    {"--time", readTime},
    {"--frames",
     [](ArgReader& a, Options& o) {
         const std::string form = "--frames N, N a whole number in 1..1000000";
         o.frames = wholeIn("--frames", a.value(form), 1, 1000000, form);
     }},
    {"--screenshot",
     [](ArgReader& a, Options& o) { o.screenshot = a.value("--screenshot FILE.png"); }},
    {"--view",
     [](ArgReader& a, Options& o) { o.view = a.value("--view NAME, one of the chapter's views"); }},
    {"--set", readSet},
    {"--list-params",
     [](ArgReader& a, Options& o) {
         a.noValue();
         o.listParams = true;
     }},
    {"--params-json",
     [](ArgReader& a, Options& o) {
         a.noValue();
         o.paramsJson = true;
     }},
    {"--ui",
     [](ArgReader& a, Options& o) {
         a.noValue();
         o.ui = true;
     }},
    {"--benchmark",
     [](ArgReader& a, Options& o) {
         const std::string form = "--benchmark N, N a whole number in 2..100000";
         o.benchmarkFrames = wholeIn("--benchmark", a.value(form), 2, 100000, form);
     }},
    {"--shaders", [](ArgReader& a, Options& o) { o.shaderDir = a.value("--shaders DIR"); }},
    {"--help", [](ArgReader&, Options& o) { o.help = true; }},
    {"-h", [](ArgReader&, Options& o) { o.help = true; }},
};

// --benchmark N sets the number of frames itself.
void checkCombination(const Options& options) {
    if (options.benchmarkFrames > 0 && options.frames) {
        throw UsageError("bad argument '--frames " + std::to_string(*options.frames) +
                         "': --benchmark N renders N frames (after one warm-up frame); give "
                         "--benchmark N or --frames N, not both");
    }
}

}  // namespace

std::optional<double> parseReal(const std::string& text) {
    std::size_t i = 0;
    skipSign(text, i);
    std::size_t digits = skipDigits(text, i);
    if (i < text.size() && text[i] == '.') {
        ++i;
        digits += skipDigits(text, i);
    }
    if (digits == 0) {
        return std::nullopt;
    }
    if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
        ++i;
        skipSign(text, i);
        if (skipDigits(text, i) == 0) {
            return std::nullopt;
        }
    }
    if (i != text.size()) {
        return std::nullopt;
    }
    // The text is of the form above, which strtod reads whole; ERANGE on underflow is fine.
    const double v = std::strtod(text.c_str(), nullptr);
    if (!std::isfinite(v)) {
        return std::nullopt;
    }
    return v;
}

std::optional<long long> parseWhole(const std::string& text) {
    std::size_t i = 0;
    skipSign(text, i);
    const std::size_t first = i;
    if (skipDigits(text, i) == 0 || i != text.size()) {
        return std::nullopt;
    }
    const bool negative = text[0] == '-';
    unsigned long long magnitude = 0;
    const unsigned long long limit =
        static_cast<unsigned long long>(std::numeric_limits<long long>::max()) + (negative ? 1 : 0);
    for (std::size_t k = first; k < text.size(); ++k) {
        const auto digit = static_cast<unsigned long long>(text[k] - '0');
        if (magnitude > (limit - digit) / 10) {
            return std::nullopt;
        }
        magnitude = magnitude * 10 + digit;
    }
    if (negative) {
        return magnitude == limit ? std::numeric_limits<long long>::min()
                                  : -static_cast<long long>(magnitude);
    }
    return static_cast<long long>(magnitude);
}

std::string printable(const std::string& text) {
    constexpr std::size_t kShown = 200;
    std::string out;
    for (std::size_t i = 0; i < text.size() && i < kShown; ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        if (c == '\n') {
            out += "\\n";
        } else if (c == '\t') {
            out += "\\t";
        } else if (c < 0x20 || c == 0x7f) {
            char escaped[8];
            std::snprintf(escaped, sizeof escaped, "\\x%02x", c);
            out += escaped;
        } else {
            out += static_cast<char>(c);
        }
    }
    return text.size() > kShown ? out + "..." : out;
}

std::string Options::extraValue(const std::string& flag) const {
    for (const auto& [name, value] : extra) {
        if (name == flag) {
            return value;
        }
    }
    return {};
}

Options parseCommandLine(int argc, const char* const* argv,
                         const std::vector<ExtraFlag>& extraFlags) {
    Options options;
    ArgReader args(argc, argv);
    while (args.next()) {
        bool known = false;
        for (const FlagRule& rule : kFlags) {
            if (args.flag() == rule.name) {
                rule.read(args, options);
                known = true;
                break;
            }
        }
        for (const ExtraFlag& flag : extraFlags) {
            if (!known && args.flag() == flag.name) {
                options.extra.emplace_back(flag.name, args.value(flag.name + " " + flag.metavar));
                known = true;
            }
        }
        if (!known) {
            throw UsageError("unknown argument '" + printable(args.given()) +
                             "': see --help for the flags");
        }
    }
    checkCombination(options);
    return options;
}

std::string usageText(const std::string& program, const std::vector<ExtraFlag>& extraFlags) {
    std::ostringstream out;
    out << "usage: " << program << " [options]\n"
        << "  --headless            no visible window; render offscreen (without a display,\n"
        << "                        run under xvfb-run -a)\n"
        << "  --size WxH            framebuffer size, default 1280x720; at most 8192 on a side\n"
        << "                        and 8192x4096 pixels in all\n"
        << "  --time SECONDS        fix the animation clock (every frame at that time), any finite "
           ">= 0\n"
        << "  --frames N            render N frames, then exit\n"
        << "  --screenshot FILE     write the last frame as PNG\n"
        << "  --view NAME           a camera preset of the chapter\n"
        << "  --set NAME=VALUE      set a chapter parameter (names as in --list-params)\n"
        << "  --list-params         print every parameter: name, value, range, uniform/CPU, "
           "meaning\n"
        << "  --params-json         print the views and the parameters as JSON (the browser's "
           "panel)\n"
        << "  --ui                  draw the UI panel in headless frames too\n"
        << "  --benchmark N         render one warm-up frame, then N >= 2 frames, and print the\n"
        << "                        frame time and what each pass costs (not with --frames)\n"
        << "  --shaders DIR         read the GLSL from DIR instead of the configured directory\n";
    for (const ExtraFlag& flag : extraFlags) {
        // The help starts in the column of the others, on the next line if the flag is long.
        const std::string left = flag.name + " " + flag.metavar;
        const std::string column(24, ' ');
        out << "  " << left
            << (left.size() < 22 ? std::string(22 - left.size(), ' ') : "\n" + column) << flag.help
            << "\n";
    }
    out << "  --help                this text\n"
        << "values: a flag's value follows it (--size 640x360) or an = (--size=640x360); none\n"
        << "  is empty, and a flag given twice takes the last one\n"
        << "numbers: decimal only, no spaces; whole numbers (N, W, H, --set of a whole number)\n"
        << "  are digits with an optional sign (42, -3); real numbers (SECONDS, --set of a\n"
        << "  number) may add a fraction and an exponent (2.5, .5, -1e-3)\n"
        << "--set values: a number in the range --list-params shows; on|off (also true|false,\n"
        << "  yes|no, 1|0); a choice by name, in any case; a colour as #rrggbb (six hex digits)\n"
        << "  or R,G,B with each in 0..1 (0.2,0.5,1)\n"
        << "exit status: 0 success, 2 bad usage, 1 failure at run time\n";
    return out.str();
}

}  // namespace water
