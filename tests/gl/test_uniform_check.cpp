// A mistyped uniform does not fail silently: a parameter that reaches no uniform, and a
// params.glsl member that no parameter sets, are named once each (common/gl/uniform_check.hpp).
#include "common/gl/uniform_check.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>

using namespace water;
namespace fs = std::filesystem;

namespace {

void writeFile(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    std::ofstream(path) << text;
}

// A chapter's shader folder whose params.glsl spells `member` for light.intensity (the
// parameter's name is light.intensity); the fragment shader reads it by that spelling.
std::string shaderFolder(const std::string& name, const std::string& member) {
    const fs::path root = fs::temp_directory_path() / ("water_uniform_check_" + name);
    writeFile(root / "99_check/params.glsl",
              "// The chapter's parameters as uniforms.\n"
              "struct LightParams {\n"
              "    float " +
                  member +
                  ";  /* I_light */\n"
                  "    vec3 color;\n"
                  "};\n"
                  "uniform LightParams light;\n"
                  "struct SunParams {\n"
                  "    vec3 direction;  // set by the program, not a parameter\n"
                  "    vec3 color;\n"
                  "};\n"
                  "uniform SunParams sun;\n");
    writeFile(root / "99_check/object.vert",
              "#version 330 core\n"
              "layout(location = 0) in vec3 position;\n"
              "void main() { gl_Position = vec4(position, 1.0); }\n");
    writeFile(root / "99_check/object.frag",
              "#version 330 core\n"
              "#include \"params.glsl\"\n"
              "uniform float exposure;\n"
              "out vec4 colour;\n"
              "void main() {\n"
              "    vec3 lit = light.color * light." +
                  member +
                  " * exposure;\n"
                  "    colour = vec4(lit + sun.color * max(sun.direction.y, 0.0), 1.0);\n"
                  "}\n");
    return root.string();
}

struct ChapterParams {
    float intensity = 0.0f;
    float exposure = 0.0f;
    glm::vec3 lightColor{0.0f};
    glm::vec3 sunColor{0.0f};
    bool cpuOnly = false;
    Params params;
    ChapterParams() {
        params.addFloat("light.intensity", &intensity, 1.0f, 0.0f, 3.0f, "I_light");
        params.addColor("light.color", &lightColor, glm::vec3(1.0f), "the light's colour");
        params.addColor("sun.color", &sunColor, glm::vec3(1.0f), "the sun's colour");
        params.addFloat("exposure", &exposure, 1.0f, 0.0f, 4.0f, "a plain uniform");
        // A CPU-side parameter is never a uniform: it never counts.
        params.addBool("debug.cpuOnly", &cpuOnly, false, "CPU only").uniform = false;
    }
};

// Draws with the program as a chapter does: its parameters, and sun.direction by code.
void drawWith(const Program& program, const Params& params, bool setSunByCode = true) {
    program.use();
    program.setParams(params);
    if (setSunByCode) {
        program.set("sun.direction", glm::vec3(0.0f, 1.0f, 0.0f));
    }
}

const std::string kUnknownParameter =
    "parameter 'light.intensity' is a uniform in none of the chapter's programs (is its name "
    "misspelt here or in the GLSL?)";
const std::string kUnsetMember =
    "uniform 'light.intensty' of 99_check/params.glsl is set by no parameter (is its name "
    "misspelt here or in the parameter's declaration?)";

}  // namespace

TEST_CASE("uniform struct members are read from GLSL by their full names", "[gl][uniforms]") {
    const std::string glsl =
        "// struct Commented { float no; };\n"
        "struct Inner { float depth; };\n"
        "struct Fog {\n"
        "    int model;  // 0 off\n"
        "    highp float start, end;\n"
        "    float weights[4];\n"
        "    Inner inner; /* nested */\n"
        "};\n"
        "uniform Fog fog;\n"
        "uniform Fog fogs[2];\n"
        "uniform float plain;\n"
        "/* uniform Fog commented; */\n";
    CHECK(uniformStructMembers(glsl) ==
          std::vector<std::string>{"fog.model", "fog.start", "fog.end", "fog.weights",
                                   "fog.inner.depth", "fogs[0].model", "fogs[0].start",
                                   "fogs[0].end", "fogs[0].weights", "fogs[0].inner.depth"});
    CHECK(uniformStructMembers("uniform float a; uniform vec3 b;").empty());
}

TEST_CASE("a misspelt params.glsl member is named, and the parameter it misses", "[gl][uniforms]") {
    test::requireGlContext();
    const std::string root = shaderFolder("misspelt", "intensty");
    ShaderLibrary shaders(root, root + "/99_check");
    ChapterParams chapter;
    UniformCheck check;
    CHECK_FALSE(check.due(shaders));  // nothing loaded: nothing to check

    const Program& program = shaders.load("99_check/object.vert", "99_check/object.frag");
    REQUIRE(check.due(shaders));
    // Not drawn with yet: only the parameter that reaches no uniform.
    CHECK(check.check(chapter.params, shaders) == std::vector<std::string>{kUnknownParameter});

    drawWith(program, chapter.params);
    REQUIRE(check.due(shaders));
    CHECK(check.check(chapter.params, shaders) == std::vector<std::string>{kUnsetMember});
    // Once per name: checked again (a new variant), nothing new.
    CHECK_FALSE(check.due(shaders));
    drawWith(shaders.load("99_check/object.vert", "99_check/object.frag", "#define VARIANT 1\n"),
             chapter.params);
    REQUIRE(check.due(shaders));
    CHECK(check.check(chapter.params, shaders).empty());
    CHECK(glGetError() == GL_NO_ERROR);
}

TEST_CASE("spelt right, set by parameters and code, nothing is reported", "[gl][uniforms]") {
    test::requireGlContext();
    const std::string root = shaderFolder("right", "intensity");
    ShaderLibrary shaders(root, root + "/99_check");
    ChapterParams chapter;
    drawWith(shaders.load("99_check/object.vert", "99_check/object.frag"), chapter.params);
    UniformCheck check;
    CHECK(check.check(chapter.params, shaders).empty());
}

TEST_CASE("a params.glsl member that neither a parameter nor code sets is named",
          "[gl][uniforms]") {
    test::requireGlContext();
    const std::string root = shaderFolder("unset", "intensity");
    ShaderLibrary shaders(root, root + "/99_check");
    ChapterParams chapter;
    drawWith(shaders.load("99_check/object.vert", "99_check/object.frag"), chapter.params, false);
    UniformCheck check;
    CHECK(check.check(chapter.params, shaders) ==
          std::vector<std::string>{"uniform 'sun.direction' of 99_check/params.glsl is set by no "
                                   "parameter (is its name misspelt here or in the parameter's "
                                   "declaration?)"});
}
