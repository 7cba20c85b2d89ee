// The shared command line: every flag, and every kind of bad usage.
#include "common/core/cli.hpp"

#include <catch2/catch.hpp>

#include <initializer_list>
#include <string>
#include <vector>

using namespace water;

namespace {
Options parse(std::initializer_list<const char*> args, const std::vector<ExtraFlag>& extra = {}) {
    std::vector<const char*> argv{"chapter"};
    argv.insert(argv.end(), args.begin(), args.end());
    return parseCommandLine(static_cast<int>(argv.size()), argv.data(), extra);
}

std::string usageMessage(std::initializer_list<const char*> args) {
    try {
        parse(args);
    } catch (const UsageError& error) {
        return error.what();
    }
    return "(no error)";
}
}  // namespace

TEST_CASE("defaults when no flag is given", "[cli]") {
    const Options o = parse({});
    CHECK_FALSE(o.headless);
    CHECK(o.width == 1280);
    CHECK(o.height == 720);
    CHECK_FALSE(o.fixedTime.has_value());
    CHECK_FALSE(o.frames.has_value());
    CHECK(o.benchmarkFrames == 0);
}

TEST_CASE("every flag is parsed", "[cli]") {
    const Options o =
        parse({"--headless", "--size", "640x360", "--time", "2.5", "--screenshot", "a.png",
               "--view", "below", "--set", "light.intensity=0.8", "--set=shading.model=phong",
               "--ui", "--benchmark", "20", "--shaders", "/tmp/s", "--list-params"});
    CHECK(o.headless);
    CHECK(o.width == 640);
    CHECK(o.height == 360);
    CHECK(*o.fixedTime == 2.5);
    CHECK(o.screenshot == "a.png");
    CHECK(o.view == "below");
    REQUIRE(o.sets.size() == 2);
    CHECK(o.sets[0] == std::make_pair(std::string("light.intensity"), std::string("0.8")));
    CHECK(o.sets[1] == std::make_pair(std::string("shading.model"), std::string("phong")));
    CHECK(o.ui);
    CHECK(o.benchmarkFrames == 20);
    CHECK(o.shaderDir == "/tmp/s");
    CHECK(o.listParams);
    CHECK(parse({"--params-json"}).paramsJson);
    CHECK(*parse({"--frames", "3"}).frames == 3);
    CHECK(parse({"--size=1x1"}).width == 1);
    CHECK(parse({"--help"}).help);
}

TEST_CASE("bad usage names the argument and the form it takes", "[cli]") {
    CHECK_THAT(usageMessage({"--bogus"}), Catch::Contains("'--bogus'"));
    CHECK_THAT(usageMessage({"--size", "0x0"}),
               Catch::Contains("'--size 0x0'") && Catch::Contains("WxH"));
    CHECK_THAT(usageMessage({"--size", "640"}), Catch::Contains("'--size 640'"));
    CHECK_THAT(usageMessage({"--size", "640x-2"}), Catch::Contains("'--size 640x-2'"));
    CHECK_THAT(usageMessage({"--size", "99999x10"}), Catch::Contains("1..8192"));
    CHECK_THAT(usageMessage({"--size"}), Catch::Contains("missing value for '--size'"));
    CHECK_THAT(usageMessage({"--time", "-1"}), Catch::Contains("'--time -1'"));
    CHECK_THAT(usageMessage({"--time", "soon"}), Catch::Contains("SECONDS"));
    CHECK_THAT(usageMessage({"--time", "nan"}), Catch::Contains("'--time nan'"));
    CHECK_THAT(usageMessage({"--frames", "0"}), Catch::Contains("'--frames 0'"));
    CHECK_THAT(usageMessage({"--frames", "2.5"}), Catch::Contains("whole number"));
    CHECK_THAT(usageMessage({"--benchmark", "x"}), Catch::Contains("'--benchmark x'"));
    CHECK_THAT(usageMessage({"--set", "novalue"}), Catch::Contains("NAME=VALUE"));
    CHECK_THAT(usageMessage({"--set", "=3"}), Catch::Contains("NAME=VALUE"));
    CHECK_THAT(usageMessage({"--headless=yes"}), Catch::Contains("takes no value"));
    CHECK_THAT(usageMessage({"--view", "--headless"}), Catch::Contains("missing value"));
}

TEST_CASE("chapter flags are accepted only where declared", "[cli]") {
    const std::vector<ExtraFlag> extra{{"--export-noise", "FILE.nrrd", "write the volume"}};
    const Options o = parse({"--export-noise", "n.nrrd"}, extra);
    CHECK(o.extraValue("--export-noise") == "n.nrrd");
    CHECK(o.extraValue("--other").empty());
    CHECK_THROWS_AS(parse({"--export-noise", "n.nrrd"}), UsageError);
    CHECK_THAT(usageText("ch03", extra), Catch::Contains("--export-noise FILE.nrrd"));
}

TEST_CASE("real numbers: decimal, with an optional sign, fraction and exponent", "[cli]") {
    CHECK(parseReal("2") == 2.0);
    CHECK(parseReal("-0.5") == -0.5);
    CHECK(parseReal("+2.5E2") == 250.0);
    CHECK(parseReal(".5") == 0.5);
    CHECK(parseReal("1.") == 1.0);
    CHECK(parseReal("1e-3") == 0.001);
    CHECK(parseReal("007") == 7.0);
    // A denormal is a finite number like any other.
    REQUIRE(parseReal("1e-310").has_value());
    CHECK(*parseReal("1e-310") > 0.0);
    CHECK(*parseReal("1e-310") < 1e-300);
    CHECK(parseReal("1e-400") == 0.0);  // below every double: the nearest is 0
    for (const char* bad : {"",       " 1",   "1 ",  "1 0",      "0x10",         "0x1p3",
                            "inf",    "-inf", "nan", "infinity", "1e",           "e5",
                            "1e+",    ".",    "-",   "+",        "1,5",          "1e999",
                            "-1e999", "1..2", "--1", "1e5.5",    "\xef\xbc\x91", "１"}) {
        INFO("'" << bad << "'");
        CHECK_FALSE(parseReal(bad).has_value());
    }
}

TEST_CASE("whole numbers: decimal digits with an optional sign", "[cli]") {
    CHECK(parseWhole("42") == 42);
    CHECK(parseWhole("-3") == -3);
    CHECK(parseWhole("+7") == 7);
    CHECK(parseWhole("0010") == 10);  // decimal, not octal
    CHECK(parseWhole("9223372036854775807") == 9223372036854775807LL);
    CHECK(parseWhole("-9223372036854775808") == -9223372036854775807LL - 1);
    for (const char* bad :
         {"", "0x10", "0X10", "1.0", "1e2", " 1", "1 ", "+", "-", "--1", "9223372036854775808",
          "-9223372036854775809", "99999999999999999999999", "1_000", "٣"}) {
        INFO("'" << bad << "'");
        CHECK_FALSE(parseWhole(bad).has_value());
    }
}

TEST_CASE("every numeric flag takes the one grammar", "[cli]") {
    CHECK(*parse({"--frames", "+2"}).frames == 2);
    CHECK(*parse({"--time", "1e-310"}).fixedTime > 0.0);  // a denormal, in range
    CHECK(*parse({"--time", "2.5e1"}).fixedTime == 25.0);
    CHECK_THAT(usageMessage({"--frames", "0x2"}), Catch::Contains("'--frames 0x2'"));
    CHECK_THAT(usageMessage({"--benchmark", "0x10"}), Catch::Contains("'--benchmark 0x10'"));
    CHECK_THAT(usageMessage({"--size", " 160x 90"}), Catch::Contains("'--size  160x 90'"));
    CHECK_THAT(usageMessage({"--size", "160x90 "}), Catch::Contains("'--size 160x90 '"));
    CHECK_THAT(usageMessage({"--size", "160x 90"}), Catch::Contains("WxH"));
    CHECK_THAT(usageMessage({"--size", "0x10x10"}), Catch::Contains("WxH"));
    CHECK_THAT(usageMessage({"--size", "1e2x10"}), Catch::Contains("WxH"));
    CHECK_THAT(usageMessage({"--time", "0x10"}), Catch::Contains("'--time 0x10'"));
    CHECK_THAT(usageMessage({"--time", " 2"}), Catch::Contains("SECONDS"));
    CHECK_THAT(usageMessage({"--time", "inf"}), Catch::Contains("'--time inf'"));
    CHECK_THAT(usageMessage({"--time", "-1"}), Catch::Contains("a finite number >= 0"));
    CHECK_THAT(usageMessage({"--time", "1e309"}), Catch::Contains("'--time 1e309'"));
    CHECK_THAT(usageMessage({"--frames", "1e3"}), Catch::Contains("whole number"));
    CHECK_THAT(usageMessage({"--frames", "99999999999999999999"}), Catch::Contains("1..1000000"));
}

TEST_CASE("sizes are capped at 8192 on a side and 8192x4096 pixels", "[cli]") {
    const Options largest = parse({"--size", "8192x4096"});
    CHECK(largest.width == 8192);
    CHECK(largest.height == 4096);
    CHECK(parse({"--size", "7680x4320"}).height == 4320);  // 8K UHD
    CHECK(parse({"--size", "1x8192"}).height == 8192);
    CHECK_THAT(usageMessage({"--size", "8193x1"}), Catch::Contains("'--size 8193x1'"));
    CHECK_THAT(usageMessage({"--size", "8192x4097"}),
               Catch::Contains("'--size 8192x4097'") && Catch::Contains("8192x4096"));
    CHECK_THAT(usageMessage({"--size", "16384x16384"}), Catch::Contains("1..8192"));
}

TEST_CASE("no value is empty", "[cli]") {
    CHECK_THAT(usageMessage({"--view", ""}), Catch::Contains("'--view \"\"'"));
    CHECK_THAT(usageMessage({"--view="}), Catch::Contains("'--view \"\"'"));
    CHECK_THAT(usageMessage({"--shaders", ""}), Catch::Contains("--shaders DIR"));
    CHECK_THAT(usageMessage({"--screenshot", ""}), Catch::Contains("FILE.png"));
    CHECK_THAT(usageMessage({"--set", ""}), Catch::Contains("NAME=VALUE"));
    CHECK_THAT(usageMessage({"--size", ""}), Catch::Contains("'--size \"\"'"));
    const std::vector<ExtraFlag> extra{{"--export-noise", "FILE.nrrd", "write the volume"}};
    CHECK_THROWS_WITH(parse({"--export-noise", ""}, extra), Catch::Contains("FILE.nrrd"));
}

TEST_CASE("a benchmark counts its own frames: not with --frames, at least 2", "[cli]") {
    CHECK(parse({"--benchmark", "2"}).benchmarkFrames == 2);
    CHECK_THAT(usageMessage({"--benchmark", "1"}),
               Catch::Contains("'--benchmark 1'") && Catch::Contains("2..100000"));
    CHECK_THAT(usageMessage({"--benchmark", "3", "--frames", "1"}),
               Catch::Contains("'--frames 1'") && Catch::Contains("not both"));
    CHECK_THAT(usageMessage({"--frames", "1", "--benchmark", "3"}), Catch::Contains("not both"));
}

TEST_CASE("a flag given twice takes the last value", "[cli]") {
    const Options o = parse({"--time", "2", "--size", "64x48", "--time", "3", "--size=32x16"});
    CHECK(*o.fixedTime == 3.0);
    CHECK(o.width == 32);
    CHECK(o.height == 16);
}

TEST_CASE("messages stay on one line, whatever the argument holds", "[cli]") {
    const std::string newline = usageMessage({"--bogus\nsecond line"});
    CHECK(newline.find('\n') == std::string::npos);
    CHECK_THAT(newline, Catch::Contains("'--bogus\\nsecond line'"));
    const std::string tab = usageMessage({"--time", "1\t"});
    CHECK(tab.find('\t') == std::string::npos);
    CHECK_THAT(tab, Catch::Contains("'--time 1\\t'"));
    const std::string huge = usageMessage({std::string(100000, 'x').c_str()});
    CHECK(huge.size() < 400);
    CHECK_THAT(huge, Catch::Contains("xxx...'"));
    CHECK(printable(std::string("a\x01\x7f") + "\xc3\xa9") == "a\\x01\\x7f\xc3\xa9");
}

TEST_CASE("--help states the grammar of numbers and colours", "[cli]") {
    const std::string help = usageText("ch01");
    CHECK_THAT(help, Catch::Contains("numbers: decimal only"));
    CHECK_THAT(help, Catch::Contains("#rrggbb"));
    CHECK_THAT(help, Catch::Contains("R,G,B with each in 0..1"));
    CHECK_THAT(help, Catch::Contains("warm-up frame"));
}
