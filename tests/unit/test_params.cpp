// Chapter parameters: declaration, --set parsing and validation, listing.
#include "common/core/params.hpp"

#include <catch2/catch.hpp>

using namespace water;

namespace {
struct Fixture {
    float intensity = 0.0f;
    int count = 0;
    int size = 0;
    bool enabled = false;
    glm::vec3 color{0.0f};
    int model = 0;
    Params params;
    Fixture() {
        params.addFloat("light.intensity", &intensity, 1.0f, 0.0f, 3.0f, "light scale");
        params.addInt("waves.count", &count, 3, 1, 8, "number of waves");
        params.addPowerOfTwo("noise.size", &size, 64, 16, 256, "volume size");
        params.addBool("debug.insets", &enabled, true, "show the insets");
        params.addColor("water.tint", &color, {0.1f, 0.3f, 0.4f}, "tint");
        params.addChoice("shading.model", &model, {"phong", "blinn-phong"}, 1, "specular model");
    }
};
}  // namespace

TEST_CASE("declaring a parameter sets the member to its default", "[params]") {
    Fixture f;
    CHECK(f.intensity == 1.0f);
    CHECK(f.count == 3);
    CHECK(f.size == 64);
    CHECK(f.enabled);
    CHECK(f.color.g == Approx(0.3f));
    CHECK(f.model == 1);
    CHECK(f.params.all().size() == 6);
    CHECK_THROWS_AS(f.params.addBool("debug.insets", &f.enabled, false, "again"), std::logic_error);
}

TEST_CASE("a new default sets the value and the default, checked like set", "[params]") {
    Fixture f;
    f.params.setDefault("light.intensity", "2.5");
    CHECK(f.intensity == 2.5f);
    CHECK(std::get<float>(f.params.find("light.intensity")->defaultValue) == 2.5f);
    CHECK(f.params.listing().find("light.intensity  2.5") != std::string::npos);
    f.params.setDefault("shading.model", "phong");
    CHECK(std::get<int>(f.params.find("shading.model")->defaultValue) == 0);
    // A --set afterwards still wins; the default stays.
    f.params.set("light.intensity", "0.5");
    CHECK(f.intensity == 0.5f);
    CHECK(std::get<float>(f.params.find("light.intensity")->defaultValue) == 2.5f);
    CHECK_THROWS_AS(f.params.setDefault("light.intensity", "4"), ParamError);
    CHECK_THROWS_AS(f.params.setDefault("no.such", "1"), ParamError);
    CHECK(std::get<float>(f.params.find("light.intensity")->defaultValue) == 2.5f);
}

TEST_CASE("set parses each type", "[params]") {
    Fixture f;
    const unsigned before = f.params.revision();
    f.params.set("light.intensity", "2.25");
    CHECK(f.intensity == 2.25f);
    CHECK(f.params.revision() == before + 1);
    f.params.set("waves.count", "8");
    CHECK(f.count == 8);
    f.params.set("noise.size", "256");
    CHECK(f.size == 256);
    f.params.set("debug.insets", "off");
    CHECK_FALSE(f.enabled);
    f.params.set("debug.insets", "TRUE");
    CHECK(f.enabled);
    f.params.set("water.tint", "0.5,0.25,1");
    CHECK(f.color == glm::vec3(0.5f, 0.25f, 1.0f));
    // #ff8000: 255/255 = 1, 128/255 = 0.5019608, 0
    f.params.set("water.tint", "#ff8000");
    CHECK(f.color.r == Approx(1.0f));
    CHECK(f.color.g == Approx(0.5019608f));
    CHECK(f.color.b == 0.0f);
    f.params.set("shading.model", "phong");
    CHECK(f.model == 0);
}

TEST_CASE("the ends of a float range are accepted as written", "[params]") {
    float scale = 0.0f;
    Params params;
    params.addFloat("reflection.scale", &scale, 0.5f, 0.1f, 0.35f, "scale");
    // 0.1f and 0.35f are not exactly 0.1 and 0.35: the ends must still be accepted.
    params.set("reflection.scale", "0.1");
    CHECK(scale == 0.1f);
    params.set("reflection.scale", "0.35");
    CHECK(scale == 0.35f);
    CHECK_THROWS_AS(params.set("reflection.scale", "0.3501"), ParamError);
    CHECK(params.find("reflection.scale")->rangeText() == "0.1..0.35");
}

TEST_CASE("set rejects what does not fit, leaving the value", "[params]") {
    Fixture f;
    CHECK_THROWS_WITH(f.params.set("light.intensity", "3.5"), Catch::Contains("0..3"));
    CHECK_THROWS_WITH(f.params.set("light.intensity", "bright"), Catch::Contains("bright"));
    CHECK_THROWS_AS(f.params.set("waves.count", "2.5"), ParamError);
    CHECK_THROWS_AS(f.params.set("waves.count", "0"), ParamError);
    CHECK_THROWS_WITH(f.params.set("noise.size", "48"), Catch::Contains("power of two"));
    CHECK_THROWS_AS(f.params.set("debug.insets", "maybe"), ParamError);
    CHECK_THROWS_AS(f.params.set("water.tint", "1,2,3"), ParamError);
    CHECK_THROWS_AS(f.params.set("water.tint", "0.5,0.5"), ParamError);
    CHECK_THROWS_WITH(f.params.set("shading.model", "gouraud"),
                      Catch::Contains("phong|blinn-phong"));
    CHECK(f.intensity == 1.0f);
    CHECK(f.size == 64);
    CHECK(f.model == 1);
}

TEST_CASE("an unknown name lists the names there are", "[params]") {
    Fixture f;
    CHECK_THROWS_WITH(f.params.set("nosuch.param", "1"),
                      Catch::Contains("'nosuch.param'") && Catch::Contains("light.intensity"));
}

TEST_CASE("the listing shows name, value, range and meaning", "[params]") {
    Fixture f;
    const std::string text = f.params.listing();
    CHECK_THAT(text, Catch::Contains("light.intensity") && Catch::Contains("0..3") &&
                         Catch::Contains("light scale"));
    CHECK_THAT(text, Catch::Contains("blinn-phong") && Catch::Contains("power of two"));
    CHECK_THAT(text, Catch::Contains("on|off"));
    CHECK(f.params.find("water.tint")->valueText() == "0.1,0.3,0.4");
    CHECK(f.params.find("nosuch") == nullptr);
}

TEST_CASE("params: onChange runs when the value is set, so a later --set wins", "[params]") {
    Params params;
    int preset = 0;
    float amplitude = 0.0f;
    params.addFloat("wave.amplitude", &amplitude, 0.1f, 0.0f, 1.0f, "A");
    params.addChoice("wave.preset", &preset, {"paper", "calm"}, 0, "preset").onChange = [&] {
        amplitude = preset == 1 ? 0.02f : 0.1f;
    };
    // Declaring does not call it: the defaults stand as declared.
    CHECK(amplitude == 0.1f);
    params.set("wave.preset", "calm");
    CHECK(amplitude == 0.02f);
    params.set("wave.amplitude", "0.5");  // after the preset: this value stays
    CHECK(amplitude == 0.5f);
    const unsigned before = params.revision();
    CHECK_THROWS_AS(params.set("wave.preset", "rough"), ParamError);
    CHECK(amplitude == 0.5f);  // a refused value changes nothing and calls nothing
    CHECK(params.revision() == before);
}

TEST_CASE("the listing's columns start where their headings do, glsl says uniform or CPU",
          "[params]") {
    Fixture f;
    f.params.all()[3].uniform = false;  // debug.insets: used on the CPU only
    const std::string text = f.params.listing();
    // Widths: the longest name is light.intensity (15), value 0.1,0.3,0.4 (11), range
    // "16..256 (power of two)" (22); each column is that plus two spaces, glsl is 9.
    const std::string header = "name" + std::string(13, ' ') + "value" + std::string(8, ' ') +
                               "range" + std::string(19, ' ') + "glsl" + std::string(5, ' ') +
                               "meaning\n";
    const std::string insets = "debug.insets" + std::string(5, ' ') + "on" + std::string(11, ' ') +
                               "on|off" + std::string(18, ' ') + "CPU" + std::string(6, ' ') +
                               "show the insets\n";
    const std::string intensity = "light.intensity  1" + std::string(12, ' ') + "0..3" +
                                  std::string(20, ' ') + "uniform  light scale\n";
    CHECK(text.substr(0, header.size()) == header);
    CHECK_THAT(text, Catch::Contains(insets) && Catch::Contains(intensity));
}

TEST_CASE("params: a choice is found whatever its case", "[params]") {
    Params params;
    int method = 0;
    params.addChoice("normals.method", &method, {"threePoint", "central"}, 1, "how");
    params.set("normals.method", "threePoint");
    CHECK(method == 0);
    params.set("normals.method", "CENTRAL");
    CHECK(method == 1);
    CHECK_THROWS_AS(params.set("normals.method", "three"), ParamError);
}

TEST_CASE("params: numbers take the command line's grammar", "[params]") {
    Fixture f;
    // Whole numbers are decimal only: hexadecimal is refused, not read as 16.
    CHECK_THROWS_WITH(f.params.set("waves.count", "0x4"), Catch::Contains("'0x4'"));
    CHECK_THROWS_AS(f.params.set("noise.size", "0x20"), ParamError);
    CHECK_THROWS_AS(f.params.set("waves.count", "4.0"), ParamError);
    CHECK_THROWS_AS(f.params.set("waves.count", "4e0"), ParamError);
    CHECK_THROWS_AS(f.params.set("waves.count", " 4"), ParamError);
    CHECK_THROWS_AS(f.params.set("noise.size", "99999999999999999999"), ParamError);
    f.params.set("waves.count", "+4");
    CHECK(f.count == 4);
    f.params.set("noise.size", "0128");
    CHECK(f.size == 128);
    // Reals: a denormal in range is a number like any other; beyond a float is out of range.
    f.params.set("light.intensity", "1e-310");
    CHECK(f.intensity == 0.0f);
    f.params.set("light.intensity", "2.5e-1");
    CHECK(f.intensity == 0.25f);
    CHECK_THROWS_AS(f.params.set("light.intensity", "1e39"), ParamError);
    CHECK_THROWS_AS(f.params.set("light.intensity", "1e999"), ParamError);
    CHECK_THROWS_AS(f.params.set("light.intensity", "0x1"), ParamError);
    CHECK_THROWS_AS(f.params.set("light.intensity", "nan"), ParamError);
    CHECK_THROWS_AS(f.params.set("light.intensity", "1 "), ParamError);
    CHECK(f.intensity == 0.25f);
}

TEST_CASE("params: a colour is #rrggbb or three numbers in 0..1, nothing else", "[params]") {
    Fixture f;
    f.params.set("water.tint", "#FF8000");
    CHECK(f.color == glm::vec3(1.0f, 128.0f / 255.0f, 0.0f));
    f.params.set("water.tint", "1e-1,.5,1");
    CHECK(f.color == glm::vec3(0.1f, 0.5f, 1.0f));
    for (const char* bad : {"#-00001", "#0x00ff", "#ff800", "#ff80000", "#gg8000", "# ff800",
                            "1,1,1,", ",1,1", "1,1", "1,,1", "1,1,1,1", " 1,1,1", "1, 1,1",
                            "0x1,0,0", "-0.1,0,0", "1.1,0,0", "nan,0,0", "", "#"}) {
        INFO("'" << bad << "'");
        CHECK_THROWS_WITH(f.params.set("water.tint", bad), Catch::Contains("#rrggbb"));
    }
    CHECK(f.color == glm::vec3(0.1f, 0.5f, 1.0f));
}
