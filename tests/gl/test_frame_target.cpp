// The run loop's frame: linear light encoded to sRGB on its way to the PNG, colour parameters
// decoded on their way to the shader, and the anti-aliasing switch. A chapter made for the test
// draws flat colours and one slanted triangle, through the real run loop.
#include "common/app/app.hpp"
#include "common/core/image.hpp"
#include "tests/gl/run_loop_shaders.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;

namespace {

// Left half: the clear colour, linear 0.5. Right half: `test.color` drawn unlit.
// With test.triangle on: a black triangle on white instead.
class FlatChapter : public water::Chapter {
  public:
    water::ChapterInfo info() const override {
        return {"98_frame_target", "frame target test", "flat colours", {}, {}};
    }
    void declare(water::Params& params) override {
        params.addColor("test.color", &color_, {0.5f, 0.5f, 0.5f}, "a display colour");
        params.addBool("test.triangle", &triangle_, false, "a black triangle on white").uniform =
            false;
        params_ = &params;
    }
    void setup(water::SetupContext& context) override {
        flat_ = &context.shaders.load("common/fullscreen.vert", "98_frame_target/flat.frag");
        slanted_ =
            &context.shaders.load("98_frame_target/triangle.vert", "98_frame_target/black.frag");
        vertexArray_ = water::makeVertexArray();
    }
    void render(const water::Frame& frame, water::GpuTimer& /*timer*/) override {
        glDisable(GL_DEPTH_TEST);
        glDisable(GL_CULL_FACE);
        glBindVertexArray(vertexArray_.id());
        if (triangle_) {
            glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
            slanted_->use();
            glDrawArrays(GL_TRIANGLES, 0, 3);
            return;
        }
        glClearColor(0.5f, 0.5f, 0.5f, 1.0f);  // linear light
        glClear(GL_COLOR_BUFFER_BIT);
        glViewport(frame.width / 2, 0, frame.width - frame.width / 2, frame.height);
        flat_->use();
        flat_->setParams(*params_);
        glDrawArrays(GL_TRIANGLES, 0, 3);
    }

  private:
    glm::vec3 color_{0.0f};
    bool triangle_ = false;
    const water::Params* params_ = nullptr;
    const water::Program* flat_ = nullptr;
    const water::Program* slanted_ = nullptr;
    water::VertexArray vertexArray_;
};

void writeFile(const fs::path& path, const std::string& text) {
    std::ofstream(path) << text;
}

fs::path scratch() {
    return water::testing::processScratch();
}

// The run loop's shaders, and the test chapter's own.
std::string shaderRoot() {
    const fs::path root = scratch() / "shaders";
    fs::create_directories(root / "98_frame_target");
    water::testing::copyRunLoopShaders(root);
    writeFile(root / "98_frame_target" / "flat.frag",
              "#version 330 core\nuniform struct { vec3 color; } test;\nout vec4 fragColor;\n"
              "void main() { fragColor = vec4(test.color, 1.0); }\n");
    writeFile(root / "98_frame_target" / "black.frag",
              "#version 330 core\nout vec4 fragColor;\n"
              "void main() { fragColor = vec4(0.0, 0.0, 0.0, 1.0); }\n");
    // Edges at slants that a pixel grid can only draw as steps.
    writeFile(
        root / "98_frame_target" / "triangle.vert",
        "#version 330 core\n"
        "const vec2 corners[3] = vec2[](vec2(-0.8, -0.7), vec2(0.7, -0.5), vec2(-0.1, 0.8));\n"
        "void main() { gl_Position = vec4(corners[gl_VertexID], 0.0, 1.0); }\n");
    return root.string();
}

water::Image render(const std::vector<std::string>& settings) {
    const std::string root = shaderRoot();
    const std::string png = (scratch() / "frame.png").string();
    std::vector<std::string> args = {"frame_target_test", "--headless", "--size",       "96x64",
                                     "--shaders",         root,         "--screenshot", png};
    for (const std::string& setting : settings) {
        args.insert(args.end(), {"--set", setting});
    }
    std::vector<char*> argv;
    for (std::string& arg : args) {
        argv.push_back(arg.data());
    }
    REQUIRE(water::runChapter(static_cast<int>(argv.size()), argv.data(),
                              [] { return std::make_unique<FlatChapter>(); }) == 0);
    water::Image image = water::readPng(png, 4);
    fs::remove_all(scratch());
    return image;
}

int red(const water::Image& image, int x, int y) {
    return image.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
                         static_cast<std::size_t>(x)) *
                        4];
}

// Pixels neither black nor white: the steps smoothed into shades.
int shadesOfGrey(const water::Image& image) {
    int count = 0;
    for (std::size_t i = 0; i < image.pixels.size(); i += 4) {
        count += image.pixels[i] > 0 && image.pixels[i] < 255 ? 1 : 0;
    }
    return count;
}

}  // namespace

TEST_CASE("linear light reaches the PNG sRGB-encoded, a colour parameter as it is shown",
          "[gl][run][color]") {
    for (const char* antialias : {"antialias=on", "antialias=off"}) {
        INFO(antialias);
        const water::Image image = render({antialias});
        // Linear 0.5 is 187.5 encoded: 188.
        CHECK(red(image, 10, 30) == 188);
        // The display colour 0.5 is the light 0.214, which the encoding shows as 0.5 again.
        CHECK(red(image, 80, 30) == 128);
    }
}

TEST_CASE("the antialias switch smooths the steps of an edge", "[gl][run][antialias]") {
    const int off = shadesOfGrey(render({"test.triangle=on", "antialias=off"}));
    const int on = shadesOfGrey(render({"test.triangle=on", "antialias=on"}));
    INFO("pixels in shades between black and white: off " << off << ", on " << on);
    CHECK(off == 0);
    // The triangle's three edges are about 200 pixels long at 96x64: most of their pixels.
    CHECK(on > 100);
}
