// The parameters as JSON for the browser's panel: every kind, its value after a --set, and the
// escaping of what a meaning may hold.
#include "common/core/params_json.hpp"

#include <catch2/catch.hpp>

using namespace water;

TEST_CASE("each kind of parameter becomes one JSON object with its range", "[params][json]") {
    float intensity = 0.0f;
    int size = 0;
    bool insets = false;
    glm::vec3 tint{0.0f};
    int model = 0;
    Params params;
    params.addFloat("light.intensity", &intensity, 1.0f, 0.0f, 3.0f, "light scale");
    params.addPowerOfTwo("noise.size", &size, 64, 16, 256, "volume size");
    params.addBool("passes.insets", &insets, true, "show the insets").uniform = false;
    params.addColor("water.tint", &tint, {0.25f, 0.5f, 1.0f}, "tint");
    params.addChoice("compare", &model, {"off", "on"}, 0, "the lesson \"off\"\\on");
    params.set("light.intensity", "2.5");
    params.set("compare", "on");

    const std::string expected =
        "[\n"
        "  {\"name\": \"light.intensity\", \"group\": \"light\", \"type\": \"float\", \"value\": "
        "2.5, \"default\": 1, \"min\": 0, \"max\": 3, \"uniform\": true, \"meaning\": \"light "
        "scale\"},\n"
        "  {\"name\": \"noise.size\", \"group\": \"noise\", \"type\": \"int\", \"value\": 64, "
        "\"default\": 64, \"min\": 16, \"max\": 256, \"powerOfTwo\": true, \"uniform\": true, "
        "\"meaning\": \"volume size\"},\n"
        "  {\"name\": \"passes.insets\", \"group\": \"passes\", \"type\": \"bool\", \"value\": "
        "true, \"default\": true, \"uniform\": false, \"meaning\": \"show the insets\"},\n"
        "  {\"name\": \"water.tint\", \"group\": \"water\", \"type\": \"color\", \"value\": [0.25, "
        "0.5, 1], \"default\": [0.25, 0.5, 1], \"uniform\": true, \"meaning\": \"tint\"},\n"
        "  {\"name\": \"compare\", \"group\": \"compare\", \"type\": \"choice\", \"value\": "
        "\"on\", "
        "\"default\": \"off\", \"choices\": [\"off\", \"on\"], \"uniform\": true, \"meaning\": "
        "\"the lesson \\\"off\\\"\\\\on\"}\n"
        "]";
    CHECK(paramsJson(params) == expected);
}

TEST_CASE("no parameters are an empty JSON list", "[params][json]") {
    CHECK(paramsJson(Params{}) == "[]");
}

TEST_CASE("JSON strings escape quotes, backslashes and control characters", "[params][json]") {
    CHECK(jsonString("plain") == "\"plain\"");
    CHECK(jsonString("a \"b\" \\ c") == "\"a \\\"b\\\" \\\\ c\"");
    CHECK(jsonString("line\nnext\ttab") == "\"line\\nnext\\ttab\"");
    CHECK(jsonString(std::string("bell\x07", 5)) == "\"bell\\u0007\"");
    CHECK(jsonString("θ 1.333") == "\"θ 1.333\"");  // UTF-8 passes as it is
}

TEST_CASE("a float's JSON gives the float back exactly", "[params][json]") {
    float value = 0.0f;
    Params params;
    params.addFloat("x", &value, 0.1f, 0.0f, 1.0f, "x");
    const std::string json = paramsJson(params);
    const std::size_t at = json.find("\"value\": ") + 9;
    const float parsed = std::stof(json.substr(at, json.find(',', at) - at));
    CHECK(parsed == 0.1f);
}
