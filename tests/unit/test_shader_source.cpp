// The GLSL loader's #include and the mapping of driver errors back to files and lines.
#include "common/core/shader_source.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>

using namespace water;
namespace fs = std::filesystem;

namespace {
struct TempShaders {
    fs::path root = fs::temp_directory_path() /
                    ("water_shader_test_" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    TempShaders() {
        fs::create_directories(root / "common");
        fs::create_directories(root / "01_chapter");
    }
    ~TempShaders() { fs::remove_all(root); }
    std::string write(const std::string& name, const std::string& text) const {
        std::ofstream(root / name) << text;
        return (root / name).string();
    }
};
}  // namespace

TEST_CASE("#include expands once and keeps line numbers with #line", "[shader]") {
    TempShaders t;
    t.write("common/a.glsl", "float a() { return 1.0; }\n");
    const std::string main = t.write("01_chapter/x.frag",
                                     "#version 330 core\n#include \"common/a.glsl\"\n#include "
                                     "\"common/a.glsl\"\nvoid main() {}\n");
    const ShaderSource s = loadShaderSource(main, t.root.string());
    REQUIRE(s.files.size() == 2);
    CHECK(s.files[0] == main);
    CHECK(s.files[1] == (t.root / "common/a.glsl").string());
    CHECK(s.text ==
          "#version 330 core\n"
          "#line 1 1\n"
          "float a() { return 1.0; }\n"
          "#line 3 0\n"
          "#line 4 0\n"
          "void main() {}\n");
}

TEST_CASE("#include looks next to the including file first, then under the root", "[shader]") {
    TempShaders t;
    fs::create_directories(t.root / "common/pool");
    t.write("common/pool/hooks.glsl", "// the pool's own hooks\n");
    t.write("common/pool/body.glsl", "#include \"hooks.glsl\"\n#include \"common/a.glsl\"\n");
    t.write("common/a.glsl", "// a\n");
    t.write("01_chapter/hooks.glsl", "// the chapter's hooks\n");
    const std::string main = t.write(
        "01_chapter/x.frag", "#include \"hooks.glsl\"\n#include \"common/pool/body.glsl\"\n");
    const ShaderSource s = loadShaderSource(main, t.root.string());
    REQUIRE(s.files.size() == 5);
    // The chapter's neighbour, then the shared body from the root, whose own "hooks.glsl" is
    // the one beside it, and "common/a.glsl", not beside body.glsl, from the root.
    CHECK(s.files[1] == (t.root / "01_chapter/hooks.glsl").string());
    CHECK(s.files[2] == (t.root / "common/pool/body.glsl").string());
    CHECK(s.files[3] == (t.root / "common/pool/hooks.glsl").string());
    CHECK(s.files[4] == (t.root / "common/a.glsl").string());
    CHECK(s.text.find("the chapter's hooks") < s.text.find("the pool's own hooks"));
}

TEST_CASE("a missing shader or include names its full path", "[shader]") {
    TempShaders t;
    const std::string missing = (t.root / "01_chapter/none.frag").string();
    CHECK_THROWS_WITH(loadShaderSource(missing, t.root.string()), Catch::Contains(missing));
    const std::string main = t.write("01_chapter/y.frag", "#include \"common/gone.glsl\"\n");
    CHECK_THROWS_WITH(loadShaderSource(main, t.root.string()),
                      Catch::Contains((t.root / "common/gone.glsl").string()));
}

TEST_CASE("driver logs are rewritten as file:line", "[shader]") {
    const std::vector<std::string> files{"shaders/01/x.frag", "shaders/common/a.glsl"};
    // Mesa
    CHECK(mapShaderLog("0:12(5): error: `foo' undeclared\n", files) ==
          "shaders/01/x.frag:12: error: `foo' undeclared\n");
    CHECK(mapShaderLog("1:3(10): error: syntax error\n", files) ==
          "shaders/common/a.glsl:3: error: syntax error\n");
    // NVIDIA
    CHECK(mapShaderLog("0(7) : error C1008: undefined variable \"x\"\n", files) ==
          "shaders/01/x.frag:7: error C1008: undefined variable \"x\"\n");
    // AMD / Apple
    CHECK(mapShaderLog("ERROR: 1:4: 'y' : undeclared identifier\n", files) ==
          "shaders/common/a.glsl:4: error: 'y' : undeclared identifier\n");
    // Lines without a location pass through.
    CHECK(mapShaderLog("link failed\n", files) == "link failed\n");
}

TEST_CASE("defines go after #version and keep the file's line numbers", "[shader]") {
    ShaderSource s;
    s.text = "#version 330 core\nvoid main() {}\n";
    s.files = {"x.frag"};
    addDefines(s, "#define NORMALS_METHOD 1\n#define WATER_SIDE 0");
    CHECK(s.text ==
          "#version 330 core\n"
          "#define NORMALS_METHOD 1\n"
          "#define WATER_SIDE 0\n"
          "#line 2 0\n"
          "void main() {}\n");
    ShaderSource plain;
    plain.text = "#version 330 core\nvoid main() {}\n";
    addDefines(plain, "");
    CHECK(plain.text == "#version 330 core\nvoid main() {}\n");
}

// Hostile input: each of these crashed (std::regex overflowed the stack) or misled before.
TEST_CASE("a line of 100 000 spaces is copied, not a crash", "[shader]") {
    TempShaders t;
    const std::string spaces(100000, ' ');
    const std::string main =
        t.write("01_chapter/x.frag", "#version 330 core\n" + spaces + "\nvoid main() {}\n");
    const ShaderSource s = loadShaderSource(main, t.root.string());
    CHECK(s.text == "#version 330 core\n" + spaces + "\nvoid main() {}\n");
    // The same spaces around an include still make an include line.
    t.write("common/a.glsl", "// a\n");
    const std::string spaced =
        t.write("01_chapter/y.frag",
                spaces + "#" + spaces + "include" + spaces + "\"common/a.glsl\"" + spaces + "\n");
    CHECK(loadShaderSource(spaced, t.root.string()).files.size() == 2);
}

TEST_CASE("a 200 000-character identifier in a driver log is mapped and cut", "[shader]") {
    const std::vector<std::string> files{"shaders/01/x.frag"};
    const std::string name(200000, 'a');
    const std::string mapped =
        mapShaderLog("0:3(11): error: `" + name + "' undeclared\n0:4(1): error: next\n", files);
    CHECK(mapped.rfind("shaders/01/x.frag:3: error: `aaaa", 0) == 0);
    CHECK_THAT(mapped, Catch::Contains("more characters)\nshaders/01/x.frag:4: error: next\n"));
    CHECK(mapped.size() < 2 * kMaxLogLineChars);
    // NVIDIA's and AMD's forms, a long line without a location, and an index past any file.
    CHECK(mapShaderLog("0(3) : error C0000: " + name + "\n", files).size() < 2 * kMaxLogLineChars);
    CHECK(mapShaderLog("ERROR: 0:3: " + name + "\n", files).size() < 2 * kMaxLogLineChars);
    CHECK(mapShaderLog(name, files).size() < 2 * kMaxLogLineChars);
    CHECK(mapShaderLog("99999999999999999999999:3(1): error: x\n", files) ==
          "<source 99999999999999999999999>:3: error: x\n");
}

TEST_CASE("a shader file over the size limit is refused, naming the file", "[shader]") {
    TempShaders t;
    const std::string big = std::string(kMaxShaderFileBytes, '/') + "\n";
    const std::string main = t.write("01_chapter/big.frag", big);
    CHECK_THROWS_WITH(loadShaderSource(main, t.root.string()),
                      Catch::Contains(main) && Catch::Contains("1 MiB"));
    // Included, it is named too, with the line that includes it.
    t.write("common/big.glsl", big);
    const std::string includer =
        t.write("01_chapter/x.frag", "#version 330 core\n#include \"common/big.glsl\"\n");
    CHECK_THROWS_WITH(loadShaderSource(includer, t.root.string()),
                      Catch::Contains((t.root / "common/big.glsl").string() + ": shader file is") &&
                          Catch::Contains("included from " + includer + ":2"));
    // Exactly at the limit is fine.
    const std::string limit = t.write("01_chapter/limit.frag", big.substr(1));
    CHECK(loadShaderSource(limit, t.root.string()).text.size() == kMaxShaderFileBytes);
    CHECK_THROWS_WITH(shaderSourceFromText("mem.frag", big, t.root.string()),
                      Catch::Contains("mem.frag: shader file is larger"));
}

TEST_CASE("#include of a folder is an error naming the path", "[shader]") {
    TempShaders t;
    const std::string main = t.write("01_chapter/x.frag", "#include \"common\"\n");
    CHECK_THROWS_WITH(loadShaderSource(main, t.root.string()),
                      Catch::Contains((t.root / "common").string() + ": cannot read shader file: "
                                                                     "it is a folder") &&
                          Catch::Contains("included from " + main + ":1"));
    CHECK_THROWS_WITH(loadShaderSource(t.root.string(), t.root.string()),
                      Catch::Contains("it is a folder"));
}

TEST_CASE("a missing include names its path and the line that includes it", "[shader]") {
    TempShaders t;
    const std::string main =
        t.write("01_chapter/x.frag", "#version 330 core\n\n#include \"missing.glsl\"\n");
    CHECK_THROWS_WITH(loadShaderSource(main, t.root.string()),
                      Catch::Contains((t.root / "missing.glsl").string() + ": cannot read") &&
                          Catch::Contains("included from " + main + ":3"));
}

TEST_CASE("a NUL byte is refused with its file and line", "[shader]") {
    CHECK_THROWS_WITH(
        shaderSourceFromText("x.frag", std::string("#version 330 core\nfloat\0 a;\n", 28), "/"),
        Catch::Contains("x.frag:2: a NUL byte"));
}

TEST_CASE("an included complete shader loses its #version, not its line numbers", "[shader]") {
    TempShaders t;
    fs::create_directories(t.root / "02_chapter");
    t.write("01_chapter/water.frag", "  #  version 330 core\r\nfloat water() { return 1.0; }\n");
    const std::string main =
        t.write("02_chapter/water.frag",
                "#version 330 core\n#include \"01_chapter/water.frag\"\nvoid main() {}\n");
    const ShaderSource s = loadShaderSource(main, t.root.string());
    CHECK(s.text ==
          "#version 330 core\n"
          "#line 1 1\n"
          "\n"
          "float water() { return 1.0; }\n"
          "#line 3 0\n"
          "void main() {}\n");
    // One #version, first: the defines still go right after it.
    ShaderSource defined = s;
    addDefines(defined, "#define X 1");
    CHECK(defined.text.rfind("#version 330 core\n#define X 1\n#line 2 0\n#line 1 1\n", 0) == 0);
    std::size_t versions = 0;
    for (std::size_t at = s.text.find("version"); at != std::string::npos;
         at = s.text.find("version", at + 1)) {
        ++versions;
    }
    CHECK(versions == 1);
    // An error on line 2 of the included file maps to that file and line.
    REQUIRE(s.files.size() == 2);
    CHECK(mapShaderLog("1:2(8): error: x\n", s.files) ==
          (t.root / "01_chapter/water.frag").string() + ":2: error: x\n");
    // "#versionx" is not a #version line.
    t.write("01_chapter/v.glsl", "#versionx 1\n");
    CHECK_THAT(shaderSourceFromText("x", "#include \"01_chapter/v.glsl\"\n", t.root.string()).text,
               Catch::Contains("\n#versionx 1\n"));
}

namespace {
ShaderSource sourceOf(const std::string& name, const std::string& text) {
    return ShaderSource{text, {name}};
}
std::size_t lineCount(const std::string& text) {
    return static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
}
}  // namespace

TEST_CASE("GLSL ES 3.00 for the browser: the version line, precisions, line numbers kept",
          "[shader]") {
    const std::string body =
        "in vec2 uv;\nout vec4 fragColor;\nvoid main() { fragColor = vec4(uv, 0.0, 1.0); }\n";
    const GlslEsProgram es = glslEs300(sourceOf("a.vert", "#version 330 core\nvoid main() {}\n"),
                                       sourceOf("a.frag", "#version 330 core\n" + body));
    CHECK(es.vertex.rfind("#version 300 es\n", 0) == 0);
    CHECK(es.fragment.find("precision highp float;\n") != std::string::npos);
    CHECK(es.fragment.find("precision highp sampler3D;\n") != std::string::npos);
    // The file's second line follows `#line 2 0`, and the rest is the file's own text.
    const std::string tail = "#line 2 0\n" + body;
    CHECK(es.fragment.size() >= tail.size());
    CHECK(es.fragment.compare(es.fragment.size() - tail.size(), tail.size(), tail) == 0);
    CHECK(es.fragment.find("discard") == std::string::npos);  // no clip distance: no clipping
}

TEST_CASE("GLSL ES 3.00: gl_ClipDistance[0] becomes a varying, discarded on in main's first line",
          "[shader]") {
    const ShaderSource vertex = sourceOf(
        "c.vert",
        "#version 330 core\nuniform vec4 plane;\nvoid main() {\n"
        "    gl_ClipDistance[0] = dot(plane, vec4(1.0));\n    gl_Position = vec4(0.0);\n}\n");
    const ShaderSource fragment =
        sourceOf("c.frag",
                 "#version 330 core\nout vec4 fragColor;\nvoid main ( void )\n{\n"
                 "    fragColor = vec4(1.0);\n}\n");
    const GlslEsProgram es = glslEs300(vertex, fragment);
    CHECK(es.vertex.find("gl_ClipDistance") == std::string::npos);
    CHECK(es.vertex.find(std::string("out float ") + kClipDistanceVarying + ";\n#line 2 0\n") !=
          std::string::npos);
    CHECK(es.vertex.find(std::string("    ") + kClipDistanceVarying + " = dot(plane") !=
          std::string::npos);
    CHECK(es.fragment.find(std::string("in float ") + kClipDistanceVarying + ";\n") !=
          std::string::npos);
    CHECK(es.fragment.find(std::string("uniform bool ") + kClipDistanceSwitch + ";\n") !=
          std::string::npos);
    // The discard goes on the line of main's brace: the lines after it keep their numbers.
    CHECK(es.fragment.find(std::string("{ if (") + kClipDistanceSwitch + " && " +
                           kClipDistanceVarying + " < 0.0) discard;\n    fragColor") !=
          std::string::npos);
    const std::size_t fromLine2 = es.fragment.find("#line 2 0\n") + 10;
    CHECK(lineCount(es.fragment.substr(fromLine2)) + 1 == lineCount(fragment.text));
}

TEST_CASE("GLSL ES 3.00: another #version, or no main() to clip in, names the file", "[shader]") {
    const ShaderSource fine = sourceOf("f.frag", "#version 330 core\nvoid main() {}\n");
    CHECK_THROWS_WITH(glslEs300(sourceOf("old.vert", "#version 120\nvoid main() {}\n"), fine),
                      Catch::Contains("old.vert:1:"));
    const ShaderSource clipping =
        sourceOf("c.vert", "#version 330 core\nvoid main() { gl_ClipDistance[0] = 1.0; }\n");
    CHECK_THROWS_WITH(glslEs300(clipping, sourceOf("nomain.frag", "#version 330 core\n")),
                      Catch::Contains("nomain.frag"));
}
