// The shared run loop with a real window: frames follow the window's size when it changes,
// headless frames have --size, a minimised window draws nothing until it is restored, and a
// benchmark leaves its warm-up frame out. A chapter made for the test records what it is given.
#include "common/app/app.hpp"
#include "common/app/session.hpp"
#include "tests/gl/run_loop_shaders.hpp"

#include <GLFW/glfw3.h>
#include <catch2/catch.hpp>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <thread>
#include <vector>

#include <unistd.h>

#ifdef WATER_TEST_X11
#include <X11/Xatom.h>
#include <X11/Xlib.h>
// GLFW's X11 accessors (glfw3native.h would also want the Xrandr headers).
extern "C" Display* glfwGetX11Display(void);
extern "C" Window glfwGetX11Window(GLFWwindow* window);
#endif

namespace fs = std::filesystem;

namespace {

struct Recorded {
    std::vector<glm::ivec2> sizes;
    std::vector<std::chrono::steady_clock::time_point> renderedAt;
    int setups = 0;
    // Called in update() with the frame's index (a test's own step), if set.
    std::function<void(long)> onUpdate;
};

class RecordingChapter : public water::Chapter {
  public:
    explicit RecordingChapter(Recorded& recorded) : recorded_(recorded) {}
    water::ChapterInfo info() const override {
        return {"99_run_loop", "run loop test", "records its frames", {}, {}};
    }
    void declare(water::Params& params) override {
        params.addFloat("test.value", &value_, 0.5f, 0.0f, 1.0f, "unused");
    }
    void setup(water::SetupContext& /*context*/) override { ++recorded_.setups; }
    void update(const water::Frame& frame) override {
        if (recorded_.onUpdate) {
            recorded_.onUpdate(frame.index);
            return;
        }
        if (frame.index == 1) {
            // Ask for a new size, then give the display server a moment to do it.
            glfwSetWindowSize(glfwGetCurrentContext(), 480, 300);
        }
        if (frame.index >= 1) {
            std::this_thread::sleep_for(std::chrono::milliseconds(30));
        }
    }
    void render(const water::Frame& frame, water::GpuTimer& /*timer*/) override {
        recorded_.sizes.emplace_back(frame.width, frame.height);
        recorded_.renderedAt.push_back(std::chrono::steady_clock::now());
        glClearColor(0.2f, 0.3f, 0.4f, 1.0f);
        glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    }

  private:
    Recorded& recorded_;
    float value_ = 0.0f;
};

// A shader root with the (empty) folder the test chapter's id asks for, and the run loop's own
// shaders (the benchmark's calibration pass, the anti-aliasing).
std::string shaderRoot() {
    const fs::path root = water::testing::processScratch() / "shaders";
    fs::create_directories(root / "99_run_loop");
    water::testing::copyRunLoopShaders(root);
    return root.string();
}

int runWith(std::vector<const char*> args, Recorded& recorded) {
    args.insert(args.begin(), "run_loop_test");
    std::vector<char*> argv;
    for (const char* a : args) {
        argv.push_back(const_cast<char*>(a));
    }
    return water::runChapter(static_cast<int>(argv.size()), argv.data(),
                             [&] { return std::make_unique<RecordingChapter>(recorded); });
}

}  // namespace

TEST_CASE("in a window, frames follow the window's new size", "[gl][run]") {
    Recorded recorded;
    const std::string root = shaderRoot();
    REQUIRE(runWith({"--size", "320x200", "--frames", "12", "--shaders", root.c_str()}, recorded) ==
            0);
    REQUIRE(recorded.setups == 1);
    REQUIRE(recorded.sizes.size() == 12);
    CHECK(recorded.sizes.front() == glm::ivec2(320, 200));
    CHECK(recorded.sizes.back() == glm::ivec2(480, 300));
}

TEST_CASE("headless frames have the size of --size", "[gl][run]") {
    Recorded recorded;
    const std::string root = shaderRoot();
    REQUIRE(runWith({"--headless", "--size", "64x48", "--frames", "3", "--shaders", root.c_str()},
                    recorded) == 0);
    REQUIRE(recorded.sizes.size() == 3);
    for (const glm::ivec2 size : recorded.sizes) {
        CHECK(size == glm::ivec2(64, 48));
    }
}

TEST_CASE("bad usage returns 2 before any window opens", "[gl][run]") {
    Recorded recorded;
    CHECK(runWith({"--set", "test.value=2"}, recorded) == 2);
    CHECK(runWith({"--frames", "0"}, recorded) == 2);
    CHECK(recorded.setups == 0);
}

TEST_CASE("the loop waits while the window is minimised, draws while it is not", "[run]") {
    using water::LoopStep;
    using water::nextLoopStep;
    using water::WindowState;
    CHECK(nextLoopStep(WindowState{false, false, false, 640, 360}) == LoopStep::Draw);
    CHECK(nextLoopStep(WindowState{false, false, true, 640, 360}) == LoopStep::Wait);
    CHECK(nextLoopStep(WindowState{false, false, false, 0, 0}) == LoopStep::Wait);
    CHECK(nextLoopStep(WindowState{false, false, false, 640, 0}) == LoopStep::Wait);
    CHECK(nextLoopStep(WindowState{false, true, true, 640, 360}) == LoopStep::Stop);
    CHECK(nextLoopStep(WindowState{false, true, false, 640, 360}) == LoopStep::Stop);
    // Headless frames go to their own target: the hidden window's state does not matter.
    CHECK(nextLoopStep(WindowState{true, false, true, 0, 0}) == LoopStep::Draw);
}

#ifdef WATER_TEST_X11
namespace {
// What a window manager does to minimise or restore a window: it sets the window's WM_STATE
// property (ICCCM 4.1.3.1), which GLFW reads for GLFW_ICONIFIED. Xvfb has no window manager,
// so the test sets it itself; the change also wakes a loop that waits for events.
void setWmState(Display* display, Window window, long state) {
    const Atom wmState = XInternAtom(display, "WM_STATE", False);
    const long data[2] = {state, 0};  // the state, and no icon window
    XChangeProperty(display, window, wmState, wmState, 32, PropModeReplace,
                    reinterpret_cast<const unsigned char*>(data), 2);
    XFlush(display);
}
constexpr long kNormalState = 1;
constexpr long kIconicState = 3;
}  // namespace

TEST_CASE("a minimised window renders no frames until it is restored", "[gl][run]") {
    Recorded recorded;
    std::thread restorer;
    const auto minimisedFor = std::chrono::milliseconds(800);
    recorded.onUpdate = [&](long index) {
        if (index == 4 && restorer.joinable()) {
            restorer.join();  // while the window still exists, after frame 3 is drawn
        }
        if (index != 2) {
            return;
        }
        GLFWwindow* window = glfwGetCurrentContext();
        const Window id = glfwGetX11Window(window);
        setWmState(glfwGetX11Display(), id, kIconicState);
        REQUIRE(glfwGetWindowAttrib(window, GLFW_ICONIFIED) == GLFW_TRUE);
        // Restored later from another connection to the display, as a window manager would.
        restorer = std::thread([id, minimisedFor] {
            std::this_thread::sleep_for(minimisedFor);
            Display* display = XOpenDisplay(nullptr);
            if (display != nullptr) {
                setWmState(display, id, kNormalState);
                XCloseDisplay(display);
            }
        });
    };
    const std::string root = shaderRoot();
    const int status =
        runWith({"--size", "160x100", "--frames", "5", "--shaders", root.c_str()}, recorded);
    if (restorer.joinable()) {
        restorer.join();
    }
    REQUIRE(status == 0);
    REQUIRE(recorded.renderedAt.size() == 5);
    // Frame 2 was drawn as the window went down; frame 3 only once it came back. Without the
    // wait, frames follow each other within milliseconds (vsync is off under Xvfb).
    using Ms = std::chrono::duration<double, std::milli>;
    const double gap = Ms(recorded.renderedAt[3] - recorded.renderedAt[2]).count();
    INFO("between frames 2 and 3: " << gap << " ms");
    CHECK(gap >= 0.9 * Ms(minimisedFor).count());
    for (std::size_t i : {1u, 4u}) {
        CHECK(Ms(recorded.renderedAt[i] - recorded.renderedAt[i - 1]).count() < 500.0);
    }
}
#endif

namespace {
// What a call writes to stdout (the benchmark's table), through a temporary file.
std::string captureStdout(const std::function<void()>& call) {
    std::fflush(stdout);
    const fs::path path = fs::temp_directory_path() / "water_run_loop_stdout.txt";
    std::FILE* file = std::fopen(path.string().c_str(), "w");
    REQUIRE(file != nullptr);
    const int saved = dup(fileno(stdout));
    dup2(fileno(file), fileno(stdout));
    call();
    std::fflush(stdout);
    dup2(saved, fileno(stdout));
    close(saved);
    std::fclose(file);
    std::ifstream in(path);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}
}  // namespace

TEST_CASE("a benchmark does not count its warm-up frame", "[gl][run]") {
    // The first frame is slow, as a first frame that compiles shaders is; the others are quick.
    Recorded recorded;
    recorded.onUpdate = [](long index) {
        std::this_thread::sleep_for(std::chrono::milliseconds(index == 0 ? 600 : 5));
    };
    const std::string root = shaderRoot();
    int status = -1;
    const std::string table = captureStdout([&] {
        status = runWith(
            {"--headless", "--size", "32x32", "--benchmark", "2", "--shaders", root.c_str()},
            recorded);
    });
    INFO(table);
    REQUIRE(status == 0);
    CHECK(recorded.sizes.size() == 3);  // the warm-up and the two counted
    CHECK_THAT(table, Catch::Contains("benchmark: 99_run_loop, 2 frames at 32x32"));
    CHECK_THAT(table, Catch::Contains("warm-up: one frame before these, not counted"));
    // The whole frame's median is a quick frame's (5 ms and the rest), not the warm-up's 600.
    const auto at = table.find("frame time: median ");
    REQUIRE(at != std::string::npos);
    const double median = std::stod(table.substr(at + 19));
    CHECK(median >= 5.0);
    CHECK(median < 300.0);
}
