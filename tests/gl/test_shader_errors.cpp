// Shader errors on the real driver: file and line, and hot reload that keeps the last good
// program.
#include "common/gl/shader.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

using namespace water;
namespace fs = std::filesystem;

namespace {
struct Folder {
    fs::path root = fs::temp_directory_path() /
                    ("water_gl_shader_test_" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    Folder() {
        fs::create_directories(root / "common");
        fs::create_directories(root / "99_test");
        write("99_test/quad.vert", "#version 330 core\nvoid main() { gl_Position = vec4(0.0); }\n");
        write("99_test/good.frag",
              "#version 330 core\nout vec4 c;\nuniform float v;\nvoid main() { c = vec4(v); }\n");
    }
    ~Folder() { fs::remove_all(root); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(root / name) << text;
    }
};
}  // namespace

TEST_CASE("a compile error names the file and the line", "[gl][shader]") {
    test::requireGlContext();
    Folder f;
    f.write("common/helper.glsl", "float helper() {\n    return undefinedThing;\n}\n");
    f.write("99_test/bad.frag",
            "#version 330 core\n#include \"common/helper.glsl\"\nout vec4 c;\n"
            "void main() { c = vec4(helper()); }\n");
    ShaderLibrary library(f.root.string(), (f.root / "99_test").string());
    try {
        library.load("99_test/quad.vert", "99_test/bad.frag");
        FAIL("the broken shader compiled");
    } catch (const ShaderError& error) {
        // The error is on line 2 of the included helper, not of the file that includes it.
        CHECK_THAT(error.what(), Catch::Contains((f.root / "common/helper.glsl").string() + ":2:"));
    }
}

TEST_CASE("hot reload keeps the last good program and reports the error", "[gl][shader]") {
    test::requireGlContext();
    Folder f;
    ShaderLibrary library(f.root.string(), (f.root / "99_test").string());
    Program& program = library.load("99_test/quad.vert", "99_test/good.frag");
    const GLuint goodId = program.id();
    REQUIRE(goodId != 0);
    // good.frag has the uniform `v`; the versions below do not, so the uniform tells which
    // source the program in use was built from.
    CHECK(glGetUniformLocation(program.id(), "v") >= 0);

    // Break the file (with a newer modification time) and reload: the same program object
    // stays, still the one built from good.frag.
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
    f.write("99_test/good.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = oops; }\n");
    fs::last_write_time(f.root / "99_test/good.frag",
                        fs::file_time_type::clock::now() + std::chrono::seconds(1));
    library.reloadChanged();
    CHECK(program.id() == goodId);
    CHECK(glGetUniformLocation(program.id(), "v") >= 0);
    CHECK_THAT(library.lastError(), Catch::Contains("good.frag:3:"));

    // Mend it: a new program, built from the new source, replaces the old one, which is
    // deleted, and the error clears.
    f.write("99_test/good.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1); }\n");
    fs::last_write_time(f.root / "99_test/good.frag",
                        fs::file_time_type::clock::now() + std::chrono::seconds(2));
    library.reloadChanged();
    CHECK(library.lastError().empty());
    CHECK(program.id() != goodId);
    CHECK(glIsProgram(program.id()) == GL_TRUE);
    CHECK(glIsProgram(goodId) == GL_FALSE);
    CHECK(glGetUniformLocation(program.id(), "v") == -1);
    CHECK(glGetError() == GL_NO_ERROR);
}

// A hostile file saved while the window runs: the loader used to overflow the stack on it
// (std::regex), killing the program. Now it is one more error shown in the panel.
TEST_CASE("hot reload of a hostile shader keeps the last good program", "[gl][shader]") {
    test::requireGlContext();
    Folder f;
    ShaderLibrary library(f.root.string(), (f.root / "99_test").string());
    Program& program = library.load("99_test/quad.vert", "99_test/good.frag");
    const GLuint goodId = program.id();
    int step = 0;
    const auto save = [&](const std::string& text) {
        f.write("99_test/good.frag", text);
        fs::last_write_time(f.root / "99_test/good.frag",
                            fs::file_time_type::clock::now() + std::chrono::seconds(++step));
        library.reloadChanged();
    };

    // A line of 100 000 spaces, then a 200 000-character identifier the driver quotes in its
    // error on line 4.
    save("#version 330 core\nout vec4 c;\n" + std::string(100000, ' ') +
         "\nvoid main() { c = " + std::string(200000, 'q') + "; }\n");
    CHECK(program.id() == goodId);
    CHECK(glGetUniformLocation(program.id(), "v") >= 0);
    CHECK_THAT(library.lastError(), Catch::Contains("good.frag:4:"));
    CHECK(library.lastError().size() < 4 * kMaxLogLineChars);

    // A file over the size limit: refused by the loader, named in the error.
    save("#version 330 core\n" + std::string(kMaxShaderFileBytes, '/') + "\n");
    CHECK(program.id() == goodId);
    CHECK_THAT(library.lastError(), Catch::Contains((f.root / "99_test/good.frag").string() +
                                                    ": shader file is larger"));

    // An include of a folder.
    save("#version 330 core\n#include \"common\"\nout vec4 c;\nvoid main() { c = vec4(1); }\n");
    CHECK(program.id() == goodId);
    CHECK_THAT(library.lastError(), Catch::Contains("it is a folder"));
    CHECK(glGetError() == GL_NO_ERROR);
}
