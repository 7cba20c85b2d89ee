// Per-pass timing on the real driver: queries are read back per named pass, in the order the
// frames ran them, and a pass that does much more work measures longer than one that does
// almost none. Benchmarks also time each finished pass on the clock.
#include "common/gl/gpu_timer.hpp"
#include "common/gl/mesh.hpp"
#include "common/gl/shader.hpp"
#include "gl_context.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace water;

namespace {
// A full-screen pass whose cost grows with `iterations` (a loop per fragment the compiler
// cannot remove: its result is the colour).
Program makeBusyProgram() {
    const std::string root = test::shaderRoot();
    return Program::fromSources(loadShaderSource(root + "/common/fullscreen.vert", root),
                                shaderSourceFromText("<busy pass>",
                                                     "#version 330 core\n"
                                                     "in vec2 uv;\n"
                                                     "uniform int iterations;\n"
                                                     "out vec4 colour;\n"
                                                     "void main() {\n"
                                                     "    vec2 v = uv;\n"
                                                     "    for (int i = 0; i < iterations; ++i) {\n"
                                                     "        v = sin(v * 1.7 + vec2(0.3, 0.1));\n"
                                                     "    }\n"
                                                     "    colour = vec4(v, 0.0, 1.0);\n"
                                                     "}\n",
                                                     root));
}
}  // namespace

TEST_CASE("each pass gets its own query time, frame by frame, in the order they ran",
          "[gl][timer]") {
    test::requireGlContext();
    const Program busy = makeBusyProgram();
    const FullscreenTriangle triangle;
    // Two framebuffers: llvmpipe's queries only separate passes that draw into different
    // framebuffers (common/gl/gpu_timer.hpp).
    Framebuffer busyTarget(GL_RGBA8);
    busyTarget.resize(512, 512);
    Framebuffer idleTarget(GL_RGBA8);
    idleTarget.resize(512, 512);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_BLEND);
    // Warm up: llvmpipe compiles a shader at its first draw, which would count in frame 0.
    busyTarget.bind();
    busy.use();
    busy.set("iterations", 1);
    triangle.draw();
    glFinish();

    // The busy pass does 10x more work each frame, so its samples must rise frame by frame
    // if they are stored in the order the frames ran.
    const int iterations[] = {4, 40, 400};
    GpuTimer timer;
    timer.setFinishEachPass(true);
    for (int work : iterations) {
        {
            auto pass = timer.pass("busy");
            busyTarget.bind();
            busy.use();
            busy.set("iterations", work);
            triangle.draw();
        }
        {
            auto pass = timer.pass("idle");
            idleTarget.bind();
            glClear(GL_COLOR_BUFFER_BIT);
        }
    }
    glFinish();
    timer.collect(true);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    CHECK(glGetError() == GL_NO_ERROR);

    REQUIRE(timer.passes().size() == 2);
    const GpuTimer::PassTimes& busyTimes = timer.passes()[0];
    const GpuTimer::PassTimes& idleTimes = timer.passes()[1];
    CHECK(busyTimes.name == "busy");
    CHECK(idleTimes.name == "idle");
    REQUIRE(busyTimes.milliseconds.size() == 3);
    REQUIRE(idleTimes.milliseconds.size() == 3);
    REQUIRE(busyTimes.finishedMilliseconds.size() == 3);
    REQUIRE(idleTimes.finishedMilliseconds.size() == 3);
    for (std::size_t frame = 0; frame < 3; ++frame) {
        INFO("frame " << frame << ": busy " << busyTimes.milliseconds[frame] << " ms, idle "
                      << idleTimes.milliseconds[frame] << " ms (query); busy "
                      << busyTimes.finishedMilliseconds[frame] << " ms, idle "
                      << idleTimes.finishedMilliseconds[frame] << " ms (clock)");
        CHECK(std::isfinite(busyTimes.milliseconds[frame]));
        CHECK(std::isfinite(idleTimes.milliseconds[frame]));
        CHECK(busyTimes.milliseconds[frame] > 0.0);
        // The query of a finished pass lies within the clock around it (a query read from
        // another pass, or not finished, would not).
        CHECK(idleTimes.milliseconds[frame] <= idleTimes.finishedMilliseconds[frame] + 0.5);
        // The clock around a finished pass includes at least what the GPU spent on it.
        CHECK(busyTimes.finishedMilliseconds[frame] > 0.0);
    }
    // 400 iterations over 512x512 fragments take milliseconds even on fast hardware; a clear
    // takes far less. The factor 2 leaves room for noise on a busy machine.
    const double heaviest = busyTimes.milliseconds[2];
    CHECK(heaviest > 2.0 * idleTimes.milliseconds[2]);
    CHECK(busyTimes.finishedMilliseconds[2] > 2.0 * idleTimes.finishedMilliseconds[2]);
    // In frame order: 10x the work each frame; 1.5x per step leaves room for a noisy clock.
    CHECK(busyTimes.milliseconds[1] > 1.5 * busyTimes.milliseconds[0]);
    CHECK(busyTimes.milliseconds[2] > 1.5 * busyTimes.milliseconds[1]);
    // Milliseconds on both: around a pass this long (over 100 ms on llvmpipe) the clock of
    // the finished pass is the GPU's time plus a little, so the query is most of it.
    CHECK(heaviest <= busyTimes.finishedMilliseconds[2] + 1.0);
    CHECK(heaviest >= 0.5 * busyTimes.finishedMilliseconds[2]);
    CHECK(timer.latest("busy") == heaviest);
    CHECK(timer.latest("nothing") < 0.0);
}

TEST_CASE("queries are read without waiting once they are done", "[gl][timer]") {
    test::requireGlContext();
    GpuTimer timer;
    Framebuffer target(GL_RGBA8);
    target.resize(64, 64);
    for (int frame = 0; frame < 2; ++frame) {
        auto pass = timer.pass("clear");
        target.bind();
        glClear(GL_COLOR_BUFFER_BIT);
    }
    CHECK(timer.latest("clear") < 0.0);  // nothing collected yet
    glFinish();                          // every query is done now
    timer.collect(false);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    REQUIRE(timer.passes().size() == 1);
    CHECK(timer.passes()[0].milliseconds.size() == 2);
    CHECK(timer.passes()[0].finishedMilliseconds.empty());  // not a benchmark: no clock
    CHECK(timer.latest("clear") >= 0.0);
}

TEST_CASE("timer scopes must not nest", "[gl][timer]") {
    test::requireGlContext();
    GpuTimer timer;
    auto outer = timer.pass("outer");
    CHECK_THROWS_AS(timer.pass("inner"), std::logic_error);
}

TEST_CASE("a benchmark's warm-up samples can be discarded, the passes stay in order",
          "[gl][timer]") {
    test::requireGlContext();
    GpuTimer timer;
    timer.setFinishEachPass(true);
    Framebuffer target(GL_RGBA8);
    target.resize(64, 64);
    auto frame = [&] {
        for (const char* name : {"first", "second"}) {
            auto pass = timer.pass(name);
            target.bind();
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glFinish();
        timer.collect(true);
    };
    frame();
    REQUIRE(timer.passes().size() == 2);
    CHECK(timer.passes()[0].milliseconds.size() == 1);
    timer.discardSamples();
    CHECK(timer.passes()[0].milliseconds.empty());
    CHECK(timer.passes()[1].finishedMilliseconds.empty());
    CHECK(timer.latest("first") < 0.0);
    frame();
    frame();
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    REQUIRE(timer.passes().size() == 2);
    CHECK(timer.passes()[0].name == "first");
    CHECK(timer.passes()[1].name == "second");
    CHECK(timer.passes()[0].milliseconds.size() == 2);
    CHECK(timer.passes()[1].finishedMilliseconds.size() == 2);
}
