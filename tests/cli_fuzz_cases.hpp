// Argument lists for the command-line fuzz tests: seeded and repeatable, a mix of valid flags,
// bad values, extreme numbers, unicode, empty and huge strings, repeated flags, and --set of
// every parameter name with generated values. Test-only (tests/unit/test_cli_fuzz.cpp parses
// thousands in-process; tests/tools/cli_fuzz.cpp runs a few hundred as real processes).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace water::fuzz {

// What a case may ask for. For real processes every case renders headless, at most 64x64, at
// most a few frames, so that a run that gets past the command line still ends in a moment.
struct Limits {
    bool process = false;
    std::string workDir;    // screenshots go here (or to paths that cannot be written)
    std::string shaderDir;  // the real shader folder, one of the --shaders values
};

class ArgGenerator {
  public:
    ArgGenerator(std::uint32_t seed, std::vector<std::string> paramNames,
                 std::vector<std::string> views, Limits limits)
        : random_(seed),
          params_(std::move(paramNames)),
          views_(std::move(views)),
          limits_(std::move(limits)) {}

    // The next argument list, without argv[0].
    std::vector<std::string> next() {
        std::vector<std::string> args;
        if (limits_.process) {
            args = {"--size", "16x16"};
        }
        const int count = pick(0, 6);
        for (int i = 0; i < count; ++i) {
            addFlag(args);
        }
        if (limits_.process) {
            // Anywhere: a value is never taken from a flag, so it always counts.
            args.insert(args.begin() + pick(0, static_cast<int>(args.size())), "--headless");
        }
        return args;
    }

  private:
    int pick(int min, int max) { return std::uniform_int_distribution<int>(min, max)(random_); }
    bool chance(double p) { return std::bernoulli_distribution(p)(random_); }
    template <typename T>
    const T& oneOf(const std::vector<T>& items) {
        return items[static_cast<std::size_t>(pick(0, static_cast<int>(items.size()) - 1))];
    }

    // Text that is no number or no value at all: empty, spaces, unicode, control characters,
    // flags in the place of values, and huge strings.
    std::string junk() {
        static const std::vector<std::string> words{"",
                                                    " ",
                                                    "x",
                                                    "-",
                                                    "--",
                                                    "=",
                                                    "==",
                                                    "on",
                                                    "yes",
                                                    "\xc3\xa9",
                                                    "\xf0\x9f\x8c\x8a",
                                                    "\xef\xbc\x91",
                                                    "\xd9\xa3",
                                                    "\xff\xfe",
                                                    "a\nb",
                                                    "\t",
                                                    "\x01",
                                                    "\x7f",
                                                    "--headless",
                                                    "-h",
                                                    "'",
                                                    "\"",
                                                    "\\",
                                                    "%s%n",
                                                    "$(echo)",
                                                    "null",
                                                    "NaN",
                                                    "1e",
                                                    "0x",
                                                    "#",
                                                    ",,"};
        switch (pick(0, 5)) {
            case 0:
                return std::string(static_cast<std::size_t>(pick(1000, 100000)), 'x');
            case 1:
                return std::string(static_cast<std::size_t>(pick(1, 64)), '9');
            case 2:
                return oneOf(words) + oneOf(words);
            default:
                return oneOf(words);
        }
    }

    std::string number() {
        static const std::vector<std::string> numbers{"0",
                                                      "1",
                                                      "2",
                                                      "3",
                                                      "-1",
                                                      "+1",
                                                      "2.5",
                                                      ".5",
                                                      "1.",
                                                      "-0",
                                                      "1e-310",
                                                      "1e-400",
                                                      "1e308",
                                                      "1e309",
                                                      "-1e309",
                                                      "3.4e38",
                                                      "3.5e38",
                                                      "0x10",
                                                      "0X1p3",
                                                      "inf",
                                                      "-inf",
                                                      "nan",
                                                      "1e3",
                                                      "007",
                                                      " 1",
                                                      "1 ",
                                                      "1 0",
                                                      "9223372036854775807",
                                                      "9223372036854775808",
                                                      "-9223372036854775809",
                                                      "2147483648",
                                                      "-2147483649",
                                                      "0.30000000000000004",
                                                      "4.0",
                                                      "1,5",
                                                      "\xef\xbc\x91",
                                                      "100000",
                                                      "100001"};
        if (chance(0.3)) {
            return std::to_string(pick(-100, 300));
        }
        if (chance(0.2)) {
            return std::to_string(std::uniform_real_distribution<double>(-10.0, 10.0)(random_));
        }
        return oneOf(numbers);
    }

    std::string size() {
        static const std::vector<std::string> bad{"0x0",
                                                  "8193x1",
                                                  "1x8193",
                                                  "8192x8192",
                                                  "16384x16384",
                                                  "-1x10",
                                                  "16x",
                                                  "x16",
                                                  "16x16x16",
                                                  "16X16",
                                                  " 16x16",
                                                  "16x16 ",
                                                  "0x10x10",
                                                  "1e1x10",
                                                  "16x0x10",
                                                  "x",
                                                  "99999999999999999999x1",
                                                  "16*16",
                                                  "16,16"};
        if (limits_.process || chance(0.5)) {
            if (chance(0.5)) {
                return std::to_string(pick(1, 64)) + "x" + std::to_string(pick(1, 64));
            }
            return chance(0.5) ? oneOf(bad) : junk();
        }
        static const std::vector<std::string> large{"8192x4096", "4096x8192", "7680x4320", "1x8192",
                                                    "8192x1"};
        return chance(0.5) ? oneOf(large) : number() + "x" + number();
    }

    std::string colour() {
        static const std::vector<std::string> colours{
            "#ff8000", "#FF8000",   "#000000", "#-00001", "#0x00ff", "#ff800", "#ff80000",
            "#gg0000", "1,1,1",     "0,0.5,1", "1,1,1,",  ",1,1",    "1,,1",   "1,2,3",
            "-0,0,0",  "1e-1,.5,1", "nan,0,0", " 1,1,1",  "1, 1,1"};
        return chance(0.7) ? oneOf(colours) : number() + "," + number() + "," + number();
    }

    std::string setValue() {
        switch (pick(0, 4)) {
            case 0:
                return colour();
            case 1:
                return junk();
            case 2: {
                static const std::vector<std::string> words{
                    "on",   "off",    "ON",    "true", "no",   "maybe", "phong",   "blinn-phong",
                    "gold", "Silver", "pearl", "jade", "ruby", "sum",   "ambient", "flat"};
                return oneOf(words);
            }
            default:
                return number();
        }
    }

    std::string setting() {
        const int kind = pick(0, 9);
        if (kind == 0) {
            return junk();  // no '=' (usually)
        }
        if (kind == 1) {
            return "=" + setValue();
        }
        const std::string name = kind == 2 || params_.empty() ? junk() : oneOf(params_);
        return name + "=" + setValue();
    }

    std::string screenshot() {
        if (chance(0.3)) {
            return junk();
        }
        static const std::vector<std::string> names{"shot.png", "\xc3\xa9\xf0\x9f\x8c\x8a.png",
                                                    "a b.png", "no-extension", ".png"};
        static const std::vector<std::string> unwritable{"/nonexistent-dir/a.png",
                                                         "/proc/version/a.png", "/", ""};
        if (chance(0.3)) {
            return oneOf(unwritable);
        }
        return limits_.workDir + "/" + oneOf(names);
    }

    // Appends one flag (and its value, as a separate argument or after '=').
    void addFlag(std::vector<std::string>& args) {
        const bool inlineValue = chance(0.2);
        auto withValue = [&](const std::string& flag, const std::string& value) {
            if (inlineValue) {
                args.push_back(flag + "=" + value);
            } else {
                args.push_back(flag);
                if (!chance(0.05)) {  // sometimes the value is missing
                    args.push_back(value);
                }
            }
        };
        switch (pick(0, 15)) {
            case 0:
                withValue("--size", size());
                break;
            case 1:
                withValue("--time", number());
                break;
            case 2:
                withValue("--frames",
                          limits_.process && chance(0.7) ? std::to_string(pick(1, 2)) : number());
                break;
            case 3:
                withValue("--benchmark",
                          limits_.process && chance(0.7) ? std::to_string(pick(1, 3)) : number());
                break;
            case 4:
                withValue("--screenshot", screenshot());
                break;
            case 5:
                withValue("--view", chance(0.6) && !views_.empty() ? oneOf(views_) : junk());
                break;
            case 6:
            case 7:
            case 8:
                withValue("--set", setting());
                break;
            case 9:
                withValue("--shaders", chance(0.3)   ? limits_.shaderDir
                                       : chance(0.5) ? "/nonexistent/shaders"
                                                     : junk());
                break;
            case 10:
                args.push_back(chance(0.8) ? "--ui" : "--ui=" + junk());
                break;
            case 11:
                args.push_back(chance(0.8) ? "--headless" : "--headless=" + junk());
                break;
            case 12:
                args.push_back(chance(0.5) ? "--list-params" : "--help");
                break;
            case 13:
                args.push_back(chance(0.5) ? "--" + junk() : junk());  // unknown
                break;
            default:
                if (!args.empty()) {
                    args.push_back(args[static_cast<std::size_t>(
                        pick(0, static_cast<int>(args.size()) - 1))]);  // repeated
                }
                break;
        }
    }

    std::mt19937 random_;
    std::vector<std::string> params_;
    std::vector<std::string> views_;
    Limits limits_;
};

}  // namespace water::fuzz
