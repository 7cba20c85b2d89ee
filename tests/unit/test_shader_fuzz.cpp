// The GLSL loader and the log mapping fed generated hostile text: random mixes of include lines
// with odd spacing and quotes, CR/LF, very long lines, #line and #version lines, NUL bytes, and
// files that include each other (nested and in cycles). Seeded, so every run is the same run.
// Whatever the input, the answer is a source or a ShaderError: never a crash or another
// exception.
#include "common/core/shader_source.hpp"

#include <catch2/catch.hpp>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <random>
#include <set>

using namespace water;
namespace fs = std::filesystem;

namespace {

class Generator {
  public:
    explicit Generator(std::uint32_t seed) : random_(seed) {}

    int below(int n) { return std::uniform_int_distribution<int>(0, n - 1)(random_); }
    bool chance(int percent) { return below(100) < percent; }

    template <std::size_t N>
    const char* pick(const char* const (&choices)[N]) {
        return choices[below(static_cast<int>(N))];
    }

    // White space of an odd kind and length: none, a few, or (rarely) a hundred thousand.
    std::string spaces() {
        static const char* const kinds[] = {" ", "\t", "\r", "\v", "\f", "  \t "};
        if (chance(3)) {
            return std::string(100000, ' ');
        }
        std::string s;
        for (int n = below(4); n > 0; --n) {
            s += pick(kinds);
        }
        return s;
    }

    std::string number() {
        static const char* const numbers[] = {
            "0", "1", "2", "3", "17", "4294967296", "99999999999999999999999", "-1", ""};
        return pick(numbers);
    }

    std::string includeLine() {
        static const char* const names[] = {"a.glsl",
                                            "b.glsl",
                                            "common/c.glsl",
                                            "common/sub",
                                            "missing.glsl",
                                            "main.frag",
                                            "../01/a.glsl",
                                            "common/sub/../c.glsl",
                                            "",
                                            "common/c.glsl\"",
                                            "a.glsl\" x",
                                            "/dev/null",
                                            "common"};
        static const char* const opens[] = {"\"", "\"", "\"", "<", "", "\"\""};
        static const char* const closes[] = {"\"", "\"", "\"", ">", "", "\"\""};
        std::string line = spaces() + "#" + spaces() + (chance(90) ? "include" : "includ") +
                           spaces() + pick(opens) + pick(names) + pick(closes) + spaces();
        return line;
    }

    std::string line() {
        switch (below(9)) {
            case 0:
            case 1:
            case 2:
                return includeLine();
            case 3:
                return spaces() + "#" + spaces() + "version" + spaces() + "330 core";
            case 4:
                return "#line " + number() + " " + number();
            case 5:
                return std::string(static_cast<std::size_t>(below(200000)), chance(50) ? 'x' : ' ');
            case 6:
                return std::string("float a") + '\0' + ";";
            case 7:
                return "\"\"\"#include";
            default:
                return "void main() { }";
        }
    }

    std::string text() {
        static const char* const endings[] = {"\n", "\n", "\r\n", "\r", ""};
        std::string text;
        for (int n = below(12); n > 0; --n) {
            text += line();
            text += pick(endings);
        }
        return text;
    }

    std::string logLine() {
        static const char* const pieces[] = {
            "0",        ":",  "(",       ")",  " : ", "ERROR:",
            "WARNING:", "12", "error: ", "\r", " ",   "99999999999999999999",
            "`x'"};
        std::string line;
        for (int n = below(10); n > 0; --n) {
            line += pick(pieces);
        }
        if (chance(5)) {
            line += std::string(static_cast<std::size_t>(below(200000)), 'a');
        }
        return line;
    }

  private:
    std::mt19937 random_;
};

struct Folder {
    fs::path root = fs::temp_directory_path() /
                    ("water_shader_fuzz_" +
                     std::to_string(std::chrono::steady_clock::now().time_since_epoch().count()));
    Folder() {
        fs::create_directories(root / "common/sub");
        fs::create_directories(root / "01");
    }
    ~Folder() { fs::remove_all(root); }
    void write(const std::string& name, const std::string& text) const {
        std::ofstream(root / name, std::ios::binary) << text;
    }
};

}  // namespace

TEST_CASE("generated hostile shaders give a source or a ShaderError", "[shader][fuzz]") {
    Folder f;
    Generator generate(20240601);
    const std::string main = (f.root / "01/main.frag").string();
    int sources = 0;
    int errors = 0;
    for (int round = 0; round < 300; ++round) {
        for (const char* file : {"01/main.frag", "01/a.glsl", "01/b.glsl", "common/c.glsl"}) {
            f.write(file, generate.text());
        }
        try {
            const ShaderSource s = loadShaderSource(main, f.root.string());
            ++sources;
            REQUIRE(!s.files.empty());
            CHECK(s.files.front() == main);
            CHECK(std::set<std::string>(s.files.begin(), s.files.end()).size() == s.files.size());
            CHECK(s.text.find('\0') == std::string::npos);
        } catch (const ShaderError&) {
            ++errors;
        } catch (const std::exception& e) {
            FAIL("round " << round << ": not a ShaderError: " << e.what());
        }
        try {
            shaderSourceFromText("memory.frag", generate.text(), f.root.string());
        } catch (const ShaderError&) {
        } catch (const std::exception& e) {
            FAIL("round " << round << " (from text): not a ShaderError: " << e.what());
        }
    }
    // Both outcomes happen, so the generator reaches both sides.
    CHECK(sources > 10);
    CHECK(errors > 10);
}

TEST_CASE("generated hostile driver logs are mapped line by line", "[shader][fuzz]") {
    Generator generate(7);
    const std::vector<std::string> files{"x.frag", "common/a.glsl"};
    for (int round = 0; round < 300; ++round) {
        std::string log;
        for (int n = generate.below(8); n > 0; --n) {
            log += generate.logLine() + "\n";
        }
        const std::string mapped = mapShaderLog(log, files);
        std::size_t start = 0;
        for (std::size_t end = mapped.find('\n'); end != std::string::npos;
             end = mapped.find('\n', start)) {
            // A cut line ends in " ... (N more characters)".
            CHECK(end - start <= kMaxLogLineChars + 40);
            start = end + 1;
        }
        CHECK(start == mapped.size());  // every line ends in "\n"
    }
}
