// The command line and --set under fuzzing, in-process: thousands of generated argument lists
// (tests/cli_fuzz_cases.hpp, seeded) either parse into options that keep every limit, or are
// refused with a UsageError of one line that names the argument; each --set either sets a
// value inside its parameter's range or is refused with a ParamError of one line. Nothing else
// may escape. (tests/tools/cli_fuzz.cpp runs such lists against a chapter as real processes.)
#include "cli_fuzz_cases.hpp"
#include "common/core/cli.hpp"
#include "common/core/params.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <vector>

using namespace water;

namespace {

// Every kind of parameter a chapter declares.
struct ChapterParams {
    float intensity = 0.0f;
    float tiny = 0.0f;
    int count = 0;
    int size = 0;
    bool enabled = false;
    glm::vec3 color{0.0f};
    int model = 0;
    Params params;
    ChapterParams() {
        params.addFloat("light.intensity", &intensity, 1.0f, 0.0f, 3.0f, "a float");
        params.addFloat("wave.direction", &tiny, 0.0f, -360.0f, 360.0f, "a signed float");
        params.addInt("waves.count", &count, 3, 1, 8, "an int");
        params.addPowerOfTwo("noise.size", &size, 64, 16, 256, "a power of two");
        params.addBool("debug.insets", &enabled, true, "a bool");
        params.addColor("water.tint", &color, {0.1f, 0.3f, 0.4f}, "a colour");
        params.addChoice("shading.model", &model, {"phong", "blinn-phong"}, 1, "a choice");
    }
};

std::vector<std::string> names(const Params& params) {
    std::vector<std::string> out;
    for (const Param& p : params.all()) {
        out.push_back(p.name);
    }
    return out;
}

bool oneLine(const std::string& message) {
    return !message.empty() && message.find('\n') == std::string::npos &&
           message.find('\r') == std::string::npos;
}

bool startsWith(const std::string& text, const std::string& prefix) {
    return text.rfind(prefix, 0) == 0;
}

// The options keep every limit the command line states.
void checkOptions(const Options& o) {
    CHECK(o.width >= 1);
    CHECK(o.height >= 1);
    CHECK(o.width <= kMaxFrameSide);
    CHECK(o.height <= kMaxFrameSide);
    CHECK(static_cast<long>(o.width) * o.height <= kMaxFramePixels);
    if (o.frames) {
        CHECK(*o.frames >= 1);
        CHECK(*o.frames <= 1000000);
        CHECK(o.benchmarkFrames == 0);
    }
    CHECK((o.benchmarkFrames == 0 || (o.benchmarkFrames >= 2 && o.benchmarkFrames <= 100000)));
    if (o.fixedTime) {
        CHECK(std::isfinite(*o.fixedTime));
        CHECK(*o.fixedTime >= 0.0);
    }
    for (const auto& [name, value] : o.sets) {
        CHECK_FALSE(name.empty());
    }
}

// A value set is in its parameter's range; a refusal is one line.
void checkSet(ChapterParams& chapter, const std::string& name, const std::string& value) {
    try {
        chapter.params.set(name, value);
    } catch (const ParamError& error) {
        const std::string message = error.what();
        CHECK(oneLine(message));
        CHECK((startsWith(message, "bad value '") || startsWith(message, "unknown parameter '")));
        return;
    }
    const Param* p = chapter.params.find(name);
    REQUIRE(p != nullptr);
    const ParamValue v = p->value();
    switch (p->type) {
        case ParamType::Float:
            CHECK(std::isfinite(std::get<float>(v)));
            CHECK(std::get<float>(v) >= static_cast<float>(p->min));
            CHECK(std::get<float>(v) <= static_cast<float>(p->max));
            break;
        case ParamType::Int: {
            const int i = std::get<int>(v);
            CHECK(i >= p->min);
            CHECK(i <= p->max);
            CHECK((!p->powerOfTwo || (i & (i - 1)) == 0));
            break;
        }
        case ParamType::Color:
            for (int k = 0; k < 3; ++k) {
                CHECK(std::get<glm::vec3>(v)[k] >= 0.0f);
                CHECK(std::get<glm::vec3>(v)[k] <= 1.0f);
            }
            break;
        case ParamType::Choice:
            CHECK(std::get<int>(v) >= 0);
            CHECK(static_cast<std::size_t>(std::get<int>(v)) < p->choices.size());
            break;
        case ParamType::Bool:
            break;
    }
}

}  // namespace

TEST_CASE("fuzz: every generated command line parses within its limits or is refused in one line",
          "[cli][fuzz]") {
    ChapterParams chapter;
    fuzz::ArgGenerator generator(20240601u, names(chapter.params), {"front", "side", "top"},
                                 fuzz::Limits{false, "/tmp", "/tmp"});
    int parsed = 0;
    int refused = 0;
    int settings = 0;
    for (int i = 0; i < 10000; ++i) {
        const std::vector<std::string> args = generator.next();
        std::vector<const char*> argv{"chapter"};
        for (const std::string& arg : args) {
            argv.push_back(arg.c_str());
        }
        try {
            const Options options =
                parseCommandLine(static_cast<int>(argv.size()), argv.data(),
                                 {{"--export-noise", "FILE.nrrd", "a chapter's own flag"}});
            ++parsed;
            checkOptions(options);
            for (const auto& [name, value] : options.sets) {
                ++settings;
                checkSet(chapter, name, value);
            }
        } catch (const UsageError& error) {
            ++refused;
            const std::string message = error.what();
            INFO("case " << i << ": " << printable(message));
            CHECK(oneLine(message));
            CHECK(message.size() < 1000);
            CHECK((startsWith(message, "bad argument '") ||
                   startsWith(message, "missing value for '") ||
                   startsWith(message, "unknown argument '")));
        }
    }
    // The generator reaches both sides, and --set of every kind.
    CHECK(parsed > 400);
    CHECK(refused > 400);
    CHECK(settings > 400);
}

TEST_CASE("fuzz: --set of every parameter with generated values", "[params][fuzz]") {
    ChapterParams chapter;
    const std::vector<std::string> all = names(chapter.params);
    fuzz::ArgGenerator generator(7u, all, {}, fuzz::Limits{});
    int set = 0;
    for (int i = 0; i < 5000; ++i) {
        for (const std::string& arg : generator.next()) {
            const auto eq = arg.find('=');
            if (eq == std::string::npos || arg.rfind("--", 0) == 0) {
                continue;
            }
            ++set;
            checkSet(chapter, arg.substr(0, eq), arg.substr(eq + 1));
        }
        // And each name with the same generated value.
        for (const std::string& name : all) {
            checkSet(chapter, name, std::to_string(i % 300) + (i % 2 == 0 ? "" : ".5"));
        }
    }
    CHECK(set > 1000);
}
