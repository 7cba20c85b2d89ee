#include "common/app/app.hpp"

#include "common/app/calibration.hpp"
#include "common/app/ui.hpp"
#include "common/app/window.hpp"
#include "common/core/frame_clock.hpp"
#include "common/core/image.hpp"
#include "common/core/lesson_off.hpp"
#include "common/core/split_view.hpp"
#include "common/gl/gl.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace water {

void Frame::bindTarget() const {
    glBindFramebuffer(GL_FRAMEBUFFER, target);
    glViewport(0, 0, width, height);
}

void drawSideBySide(const Frame& frame, Framebuffer& leftTarget,
                    const std::function<void(const Frame&)>& drawLeft,
                    const std::function<void(const Frame&)>& drawRight) {
    leftTarget.resize(frame.width, frame.height);
    Frame left = frame;
    left.target = leftTarget.id();
    left.bindTarget();
    drawLeft(left);
    frame.bindTarget();
    drawRight(frame);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, leftTarget.id());
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, frame.target);
    glBlitFramebuffer(0, 0, frame.width / 2, frame.height, 0, 0, frame.width / 2, frame.height,
                      GL_COLOR_BUFFER_BIT, GL_NEAREST);
    frame.bindTarget();
}

namespace {

// OpenGL errors seen so far, from KHR_debug (where the driver has it) and glGetError.
struct GlDiagnostics {
    int errors = 0;
    std::string first;
};

void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint /*id*/, GLenum severity,
                               GLsizei /*length*/, const GLchar* message, const void* user) {
    auto* diagnostics = static_cast<GlDiagnostics*>(const_cast<void*>(user));
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        return;  // compile errors are reported by the shader loader, with file and line
    }
    if (type == GL_DEBUG_TYPE_ERROR) {
        if (diagnostics->errors++ == 0) {
            diagnostics->first = std::string("OpenGL error: ") + message;
        }
        std::cerr << "OpenGL error: " << message << "\n";
    } else if (severity == GL_DEBUG_SEVERITY_HIGH) {
        std::cerr << "OpenGL: " << message << "\n";
    }
}

const char* errorName(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            return "unknown OpenGL error";
    }
}

// The glGetError check run after every frame.
void checkGlErrors(GlDiagnostics& diagnostics, long frame) {
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
        if (diagnostics.errors++ == 0) {
            diagnostics.first =
                std::string(errorName(error)) + " in frame " + std::to_string(frame);
        }
    }
}

// Mouse and keyboard state for the camera, owned by run() and reached from GLFW callbacks
// through the window's user pointer.
struct InputState {
    double scroll = 0.0;
};

void onScroll(GLFWwindow* window, double /*dx*/, double dy) {
    static_cast<InputState*>(glfwGetWindowUserPointer(window))->scroll += dy;
}

// Orbit (left drag), zoom (wheel), move (WASD, Q/E down/up), roll (Z/C), Shift: faster.
// Tab switches between orbiting the target and flying (handled in the loop, on key press).
void driveCamera(GLFWwindow* window, Camera& camera, InputState& input, double dt, bool uiHasMouse,
                 bool uiHasKeyboard, glm::dvec2& lastMouse) {
    glm::dvec2 mouse;
    glfwGetCursorPos(window, &mouse.x, &mouse.y);
    const glm::dvec2 delta = mouse - lastMouse;
    lastMouse = mouse;
    if (!uiHasMouse) {
        if (glfwGetMouseButton(window, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS) {
            const float sign = camera.mode == Camera::Mode::Orbit ? 1.0f : -1.0f;
            camera.rotate(sign * static_cast<float>(delta.x) * 0.25f,
                          -sign * static_cast<float>(delta.y) * 0.25f);
        }
        camera.zoom(static_cast<float>(input.scroll) * 0.1f);
    }
    input.scroll = 0.0;
    if (uiHasKeyboard) {
        return;
    }
    auto down = [&](int key) { return glfwGetKey(window, key) == GLFW_PRESS ? 1.0f : 0.0f; };
    const float speed = static_cast<float>(dt) * 3.0f * (1.0f + 3.0f * down(GLFW_KEY_LEFT_SHIFT));
    camera.move(glm::vec3(down(GLFW_KEY_D) - down(GLFW_KEY_A), down(GLFW_KEY_E) - down(GLFW_KEY_Q),
                          down(GLFW_KEY_W) - down(GLFW_KEY_S)) *
                speed);
    camera.roll((down(GLFW_KEY_C) - down(GLFW_KEY_Z)) * static_cast<float>(dt) * 45.0f);
}

struct Stats {
    double min = 0.0;
    double median = 0.0;
    double max = 0.0;
};

Stats stats(std::vector<double> samples) {
    if (samples.empty()) {
        return {};
    }
    std::sort(samples.begin(), samples.end());
    const std::size_t n = samples.size();
    const double median = n % 2 == 1 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
    return {samples.front(), median, samples.back()};
}

Image readTarget(GLuint target, int width, int height) {
    Image image{width, height, 4, {}};
    image.pixels.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4);
    glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
    if (target == 0) {
        glReadBuffer(GL_BACK);
    }
    glPixelStorei(GL_PACK_ALIGNMENT, 1);
    glReadPixels(0, 0, width, height, GL_RGBA, GL_UNSIGNED_BYTE, image.pixels.data());
    // GL's rows start at the bottom, PNG's at the top; the image is opaque.
    const std::size_t row = static_cast<std::size_t>(width) * 4;
    std::vector<std::uint8_t> flipped(image.pixels.size());
    for (int y = 0; y < height; ++y) {
        std::copy_n(image.pixels.begin() + static_cast<std::ptrdiff_t>(row) * y, row,
                    flipped.begin() + static_cast<std::ptrdiff_t>(row) * (height - 1 - y));
    }
    for (std::size_t i = 3; i < flipped.size(); i += 4) {
        flipped[i] = 255;
    }
    image.pixels = std::move(flipped);
    return image;
}

std::string programName(const char* argv0) {
    return std::filesystem::path(argv0 ? argv0 : "chapter").filename().string();
}

// The `compare` parameter every chapter has, what it says, and its checks. Its frames are drawn
// by Session (renderLessonOff, composeSplit, drawOverlays).
class CompareSwitch {
  public:
    explicit CompareSwitch(const ChapterInfo& info) : info_(info) {}

    void declare(Params& params) {
        params
            .addBool("compare", &on_, false,
                     "split the frame: left, this chapter with its lesson off (as chapter " +
                         previousChapter() + "); right, as it is")
            .uniform = false;
    }

    // Once the command line is applied: the lesson-off settings must be ones the chapter has
    // (else the chapter is wrong: status 1), and compare=on needs them (else bad usage).
    void check(Params& params) const {
        if (info_.lessonOff.available()) {
            try {
                const ScopedSettings probe(params, info_.lessonOff.settings);
            } catch (const ParamError& error) {
                throw std::runtime_error(
                    "chapter " + info_.id +
                    " declares a lesson-off setting it cannot take: " + error.what());
            }
        } else if (on_) {
            throw UsageError("bad argument '--set compare=on': " + unavailableReason());
        }
    }

    bool on() const { return on_; }
    bool active() const { return on_ && info_.lessonOff.available(); }
    const std::vector<std::string>& settings() const { return info_.lessonOff.settings; }
    std::string leftLabel() const { return "lesson off, as " + previousChapter(); }

    // For --help and the panel.
    std::string note() const {
        if (!info_.lessonOff.available()) {
            return "compare: " + unavailableReason();
        }
        std::string settings;
        for (const std::string& setting : info_.lessonOff.settings) {
            settings += (settings.empty() ? "" : " ") + setting;
        }
        return "compare: the left half is this chapter with its lesson off (" + settings +
               "), as chapter " + previousChapter() + " looks; the right half as it is";
    }

  private:
    std::string unavailableReason() const {
        const std::string& why = info_.lessonOff.unavailableBecause;
        return "no comparison in this chapter: " +
               (why.empty() ? std::string("it declares no lesson-off settings") : why);
    }

    // "03_noise" -> "02".
    std::string previousChapter() const {
        const int number = std::atoi(info_.id.substr(0, 2).c_str());
        char text[16];
        std::snprintf(text, sizeof text, "%02d", std::max(number - 1, 0));
        return text;
    }

    const ChapterInfo& info_;
    bool on_ = false;
};

// What the command line asks for, checked before any window opens.
struct RunPlan {
    Options options;
    CameraView startView;
    std::string shaderRoot;      // shaders/ (or --shaders DIR), absolute
    std::string chapterShaders;  // <shaderRoot>/<chapter id>
    int frameLimit = -1;         // -1: until the window closes
    bool headless = false;
    bool benchmark = false;
};

// Parses and checks the command line. Returns an exit status when the run ends here (--help,
// --list-params, a missing shader folder, an unwritable screenshot path); throws UsageError.
std::optional<int> planRun(int argc, char** argv, const std::string& program,
                           const ChapterInfo& info, Params& params, const CompareSwitch& compare,
                           RunPlan& plan) {
    const Options& options = plan.options = parseCommandLine(argc, argv, info.flags);
    if (options.help) {
        std::cout << info.title << ": " << info.summary << "\n"
                  << usageText(program, info.flags) << "views:";
        for (const CameraView& view : info.views) {
            std::cout << " " << view.name;
        }
        std::cout << "\nparameters (--list-params for values and ranges):";
        for (const Param& p : params.all()) {
            std::cout << " " << p.name;
        }
        std::cout << "\n" << compare.note() << "\n";
        if (!info.lessonOff.settings.empty()) {
            // One line a script can read (the compare-mode tests do).
            std::cout << "lesson off:";
            for (const std::string& setting : info.lessonOff.settings) {
                std::cout << " " << setting;
            }
            std::cout << "\n";
        }
        return 0;
    }
    for (const auto& [name, value] : options.sets) {
        try {
            params.set(name, value);
        } catch (const ParamError& error) {
            throw UsageError("bad argument '--set " + name + "=" + value + "': " + error.what());
        }
    }
    compare.check(params);
    if (options.listParams) {
        std::cout << params.listing();
        return 0;
    }

    plan.startView =
        info.views.empty() ? CameraView{"default", {0, 2, 6}, {0, 0, 0}} : info.views.front();
    if (!options.view.empty()) {
        auto it = std::find_if(info.views.begin(), info.views.end(),
                               [&](const CameraView& v) { return v.name == options.view; });
        if (it == info.views.end()) {
            std::string names;
            for (const CameraView& v : info.views) {
                names += (names.empty() ? "" : ", ") + v.name;
            }
            throw UsageError("bad argument '--view " + options.view + "': expected one of " +
                             names);
        }
        plan.startView = *it;
    }

    // Checked before any window opens, so a bad path fails fast with the full path.
    plan.shaderRoot =
        std::filesystem::absolute(options.shaderDir.empty() ? std::string(WATER_SHADER_DIR)
                                                            : options.shaderDir)
            .lexically_normal()
            .string();
    plan.chapterShaders = plan.shaderRoot + "/" + info.id;
    if (!std::filesystem::is_directory(plan.chapterShaders)) {
        std::cerr << program << ": shader folder not found: " << plan.chapterShaders
                  << (options.shaderDir.empty() ? "" : " (from --shaders)") << "\n";
        return 1;
    }
    if (!options.screenshot.empty()) {
        std::string reason;
        if (!canCreateFile(options.screenshot, reason)) {
            std::cerr << program << ": cannot write screenshot " << options.screenshot << ": "
                      << reason << "\n";
            return 1;
        }
    }

    plan.headless = options.headless;
    plan.benchmark = options.benchmarkFrames > 0;
    if (plan.benchmark) {
        plan.frameLimit = options.benchmarkFrames;
    } else if (options.frames) {
        plan.frameLimit = *options.frames;
    } else if (plan.headless || !options.screenshot.empty()) {
        plan.frameLimit = 1;
    }
    return std::nullopt;
}

// Keys that belong to the run loop rather than the camera: F1 (panel), Tab (orbit / fly),
// P (pause the animation clock), N (one 1/60 s step while paused). Each acts on the press.
struct WindowKeys {
    bool wasDown[4] = {false, false, false, false};

    void handle(GLFWwindow* window, bool uiHasKeyboard, bool& showUi, Camera& camera,
                FrameClock& clock) {
        if (pressed(window, 0, GLFW_KEY_F1)) {
            showUi = !showUi;
        }
        const bool tab = pressed(window, 1, GLFW_KEY_TAB);
        const bool pause = pressed(window, 2, GLFW_KEY_P);
        const bool step = pressed(window, 3, GLFW_KEY_N);
        if (uiHasKeyboard) {  // typing into the panel
            return;
        }
        if (tab) {
            camera.mode =
                camera.mode == Camera::Mode::Orbit ? Camera::Mode::Fly : Camera::Mode::Orbit;
        }
        if (pause) {
            clock.togglePause();
        }
        if (step) {
            clock.step();
        }
    }

  private:
    bool pressed(GLFWwindow* window, int slot, int key) {
        const bool down = glfwGetKey(window, key) == GLFW_PRESS;
        const bool press = down && !wasDown[slot];
        wasDown[slot] = down;
        return press;
    }
};

// The --benchmark table. The first frame pays for shader compilation and uploads: it is left
// out when there are more. Every figure is in ms and in the calibration unit U measured in the
// same run (common/app/calibration.hpp).
void printBenchmark(const ChapterInfo& info, const RunPlan& plan, const GpuTimer& timer,
                    std::vector<double> frameTimes, std::vector<double> calibrationTimes) {
    auto withoutFirst = [](std::vector<double> samples) {
        if (samples.size() > 1) {
            samples.erase(samples.begin());
        }
        return samples;
    };
    const Options& options = plan.options;
    std::printf("benchmark: %s, %d frames at %dx%d, %s\n", info.id.c_str(), options.benchmarkFrames,
                plan.headless ? options.width : 0, plan.headless ? options.height : 0,
                glVersionLine().c_str());
    const Stats unit = stats(withoutFirst(std::move(calibrationTimes)));
    const double u = unit.median > 0.0 ? unit.median : 1.0;
    std::printf(
        "calibration: 1.00 U = %.3f ms (min %.3f, max %.3f): one full-screen pass, a "
        "bilinear RGBA8 fetch lit with diffuse + Blinn-Phong\n",
        unit.median, unit.min, unit.max);
    // Per pass: the timer query (GPU), and the clock around the finished pass, which is the
    // honest figure on a software renderer (see common/gl/gpu_timer.hpp).
    // The name column fits the longest pass (compare mode's are "off:reflection", ...).
    int nameWidth = 12;
    for (const GpuTimer::PassTimes& pass : timer.passes()) {
        nameWidth = std::max(nameWidth, static_cast<int>(pass.name.size()));
    }
    std::printf("%-*s %28s  %28s  %7s\n", nameWidth, "", "GPU timer query, ms",
                "pass finished, clock, ms", "units");
    std::printf("%-*s %9s %9s %9s  %9s %9s %9s  %7s\n", nameWidth, "pass", "min", "median", "max",
                "min", "median", "max", "U");
    for (const GpuTimer::PassTimes& pass : timer.passes()) {
        const Stats gpu = stats(pass.milliseconds);
        const Stats clock = stats(withoutFirst(pass.finishedMilliseconds));
        std::printf("%-*s %9.3f %9.3f %9.3f  %9.3f %9.3f %9.3f  %7.2f\n", nameWidth,
                    pass.name.c_str(), gpu.min, gpu.median, gpu.max, clock.min, clock.median,
                    clock.max, clock.median / u);
    }
    const Stats cpu = stats(withoutFirst(std::move(frameTimes)));
    std::printf("%-*s %9s %9s %9s  %9.3f %9.3f %9.3f  %7.2f\n", nameWidth, "whole frame", "", "",
                "", cpu.min, cpu.median, cpu.max, cpu.median / u);
    std::printf("frame time: median %.2f ms = %.2f U, %.1f frames per second\n", cpu.median,
                cpu.median / u, cpu.median > 0.0 ? 1000.0 / cpu.median : 0.0);
}

// One run of a chapter, once the command line is checked: the window and GL context, the
// chapter's resources, and the loop. Each frame is the same few steps (run() below).
class Session {
  public:
    Session(std::string program, Chapter& chapter, const ChapterInfo& info, Params& params,
            const CompareSwitch& compare, const RunPlan& plan, Window& window,
            GlDiagnostics& diagnostics)
        : program_(std::move(program)),
          chapter_(chapter),
          info_(info),
          params_(params),
          compare_(compare),
          plan_(plan),
          options_(plan.options),
          window_(window),
          diagnostics_(diagnostics),
          shaders_(plan.shaderRoot, plan.chapterShaders),
          ui_(window.handle()),
          clock_(FrameClock::fromOptions(options_.fixedTime, plan.headless || plan.benchmark)) {}

    int run() {
        setUp();
        for (long index = 0; plan_.frameLimit < 0 || index < plan_.frameLimit; ++index) {
            const auto cpuStart = std::chrono::steady_clock::now();
            Frame frame;
            frame.index = index;
            glfwPollEvents();
            if (!plan_.headless && window_.shouldClose()) {
                break;
            }
            if (!chooseTarget(frame)) {  // a minimised window: nothing to draw
                glfwWaitEventsTimeout(0.1);
                --index;
                continue;
            }
            advanceClock(frame);
            handleInput();
            placeCamera(frame);

            // Benchmarks finish every pass in odd frames (the cost of each pass) and none in
            // even ones (the cost of the whole frame, with the passes overlapping as usual).
            timer_.setFinishEachPass(plan_.benchmark && index % 2 == 1);
            timer_.collect(false);
            const bool split = compare_.active();  // read once: the panel may change it
            if (split) {
                renderLessonOff(frame);
            }
            chapter_.update(frame);
            frame.bindTarget();
            chapter_.render(frame, timer_);
            if (split) {
                composeSplit(frame);
            }
            drawUi(frame, split);

            if (!checkErrors(index)) {
                return 1;
            }
            finishFrame(frame, cpuStart);
        }
        if (plan_.benchmark) {
            printBenchmark(info_, plan_, timer_, frameTimes_, calibrationTimes_);
        }
        return 0;
    }

  private:
    // GL debug output, the input callbacks, the chapter's own resources, the headless target.
    void setUp() {
        if (GLAD_GL_KHR_debug) {
            glEnable(GL_DEBUG_OUTPUT);
            glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
            glDebugMessageCallback(onDebugMessage, &diagnostics_);
        }
        glfwSetWindowUserPointer(window_.handle(), &input_);
        glfwSetScrollCallback(window_.handle(), onScroll);

        SetupContext context{shaders_, options_};
        chapter_.setup(context);

        // Headless frames go into an offscreen framebuffer of --size; windowed ones to the
        // window.
        if (plan_.headless) {
            offscreen_.emplace(GL_RGBA8);
            offscreen_->resize(options_.width, options_.height);
        }
        camera_.setView(plan_.startView);
        if (plan_.benchmark) {
            int width = options_.width;
            int height = options_.height;
            if (!plan_.headless) {
                window_.framebufferSize(width, height);
            }
            calibration_.emplace(shaders_, std::max(width, 1), std::max(height, 1));
        }
        showUi_ = !plan_.headless || options_.ui;
        glfwGetCursorPos(window_.handle(), &lastMouse_.x, &lastMouse_.y);
        startClock_ = glfwGetTime();
    }

    // The surface this frame draws into and its size. False for a minimised window.
    bool chooseTarget(Frame& frame) const {
        if (plan_.headless) {
            frame.width = options_.width;
            frame.height = options_.height;
            frame.target = offscreen_->id();
            return true;
        }
        window_.framebufferSize(frame.width, frame.height);
        return frame.width > 0 && frame.height > 0;
    }

    void advanceClock(Frame& frame) {
        const FrameTimes times = clock_.tick(glfwGetTime() - startClock_);
        frame.time = times.time;
        frame.deltaTime = times.delta;
        wallDelta_ = times.wallDelta;
    }

    // Window keys, the camera's mouse and keys, and hot reload of changed shaders.
    void handleInput() {
        if (plan_.headless) {
            return;
        }
        const bool uiKeyboard = showUi_ && ui_.wantsKeyboard();
        keys_.handle(window_.handle(), uiKeyboard, showUi_, camera_, clock_);
        driveCamera(window_.handle(), camera_, input_, wallDelta_, showUi_ && ui_.wantsMouse(),
                    uiKeyboard, lastMouse_);
        if (glfwGetTime() - lastReloadCheck_ > 0.5) {
            shaders_.reloadChanged();
            lastReloadCheck_ = glfwGetTime();
        }
    }

    void placeCamera(Frame& frame) {
        if (plan_.startView.path) {  // a view that moves with the clock
            camera_.setView(plan_.startView.path(frame.time));
        }
        frame.camera = &camera_;
        frame.view = camera_.viewMatrix();
        frame.projection = camera_.projectionMatrix(frame.aspect());
    }

    // Compare mode, first render: the chapter with its lesson-off settings applied, into an
    // offscreen target of the frame's size, its passes timed as "off:<pass>". The settings are
    // undone exactly before the normal render. deltaTime is 0 so that a simulation steps once
    // per frame, in the normal update.
    void renderLessonOff(const Frame& frame) {
        if (!lessonOffTarget_) {
            lessonOffTarget_.emplace(GL_RGBA8);
        }
        lessonOffTarget_->resize(frame.width, frame.height);
        Frame off = frame;
        off.target = lessonOffTarget_->id();
        off.deltaTime = 0.0;
        const ScopedSettings lessonOff(params_, compare_.settings());
        timer_.setPassPrefix("off:");
        chapter_.update(off);
        off.bindTarget();
        chapter_.render(off, timer_);
        timer_.setPassPrefix("");
    }

    // Compare mode, after the normal render: the left columns copied over from the lesson-off
    // render, pixel for pixel, and the divider. The labels come with the UI (drawOverlays).
    void composeSplit(const Frame& frame) {
        auto pass = timer_.pass("split");
        const SplitView split = splitView(frame.width, frame.height);
        const GLboolean scissorWasOn = glIsEnabled(GL_SCISSOR_TEST);
        GLfloat clearColor[4] = {0.0f, 0.0f, 0.0f, 0.0f};
        glGetFloatv(GL_COLOR_CLEAR_VALUE, clearColor);
        glDisable(GL_SCISSOR_TEST);  // it would clip the copy
        glBindFramebuffer(GL_READ_FRAMEBUFFER, lessonOffTarget_->id());
        glBindFramebuffer(GL_DRAW_FRAMEBUFFER, frame.target);
        if (split.leftWidth > 0) {
            glBlitFramebuffer(0, 0, split.leftWidth, frame.height, 0, 0, split.leftWidth,
                              frame.height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
        }
        if (split.dividerWidth > 0) {
            glEnable(GL_SCISSOR_TEST);
            glScissor(split.dividerX, 0, split.dividerWidth, frame.height);
            glClearColor(0.92f, 0.92f, 0.92f, 1.0f);
            glClear(GL_COLOR_BUFFER_BIT);
        }
        glClearColor(clearColor[0], clearColor[1], clearColor[2], clearColor[3]);
        if (scissorWasOn == GL_TRUE) {
            glEnable(GL_SCISSOR_TEST);
        } else {
            glDisable(GL_SCISSOR_TEST);
        }
        frame.bindTarget();
    }

    // The chapter's overlay labels. In compare mode each half gets its own, clipped to it and
    // drawn with that half's settings, and a label naming what the half shows.
    void drawOverlays(const Frame& frame, bool split) {
        if (!split) {
            chapter_.overlay(frame);
            return;
        }
        const SplitView view = splitView(frame.width, frame.height);
        const float rightStart = static_cast<float>(view.dividerX + view.dividerWidth);
        {
            const ScopedSettings lessonOff(params_, compare_.settings());
            pushLabelClip(0.0f, static_cast<float>(view.dividerX));
            chapter_.overlay(frame);
            drawScreenLabel(static_cast<float>(view.labelInset), 4.0f, compare_.leftLabel());
            popLabelClip();
        }
        pushLabelClip(rightStart, static_cast<float>(frame.width));
        chapter_.overlay(frame);
        drawScreenLabel(rightStart + static_cast<float>(view.labelInset), 4.0f, info_.title);
        popLabelClip();
    }

    // The overlay labels (every frame) and the panel (in a window, or with --ui).
    void drawUi(const Frame& frame, bool split) {
        auto scope = timer_.pass("ui");
        frame.bindTarget();
        // Headless frames show no measured times: the image must not depend on the machine.
        const double shownFrameMs = plan_.headless ? 0.0 : smoothedFrameMs_;
        const PanelInfo panel{info_.title,
                              info_.summary,
                              "docs/" + info_.id + ".md",
                              shaders_.lastError(),
                              diagnostics_.first,
                              shownFrameMs > 0.0 ? 1000.0 / shownFrameMs : 0.0,
                              shownFrameMs,
                              frame.time,
                              clock_.paused(),
                              compare_.note(),
                              compare_.on() && !split};
        // ImGui sizes a new window in its first frame and shows it from the second: a single
        // headless frame builds one frame to throw away first.
        for (int pass = (uiFrames_++ == 0 && plan_.headless) ? 0 : 1; pass < 2; ++pass) {
            ui_.beginFrame(frame.width, frame.height, plan_.headless);
            drawOverlays(frame, split);
            if (showUi_) {
                drawChapterPanel(panel, params_, timer_, [this] { chapter_.ui(); });
            }
            if (pass == 0) {
                ui_.discardFrame();
            }
        }
        ui_.endFrame();
    }

    // No OpenGL error is allowed: headless runs and benchmarks stop at the first one.
    bool checkErrors(long index) {
        checkGlErrors(diagnostics_, index);
        if (diagnostics_.errors > 0 && (plan_.headless || plan_.benchmark)) {
            std::cerr << program_ << ": " << diagnostics_.first << "\n";
            return false;
        }
        return true;
    }

    // The screenshot of the last frame, the benchmark's samples, the window's buffer swap.
    void finishFrame(const Frame& frame, std::chrono::steady_clock::time_point cpuStart) {
        const bool last = plan_.frameLimit > 0 && frame.index == plan_.frameLimit - 1;
        if (last && !options_.screenshot.empty()) {
            writePng(options_.screenshot, readTarget(frame.target, frame.width, frame.height));
            std::cout << "wrote " << std::filesystem::absolute(options_.screenshot).string() << " ("
                      << frame.width << "x" << frame.height << ")\n";
        }
        if (plan_.benchmark) {
            glFinish();
            timer_.collect(true);
        }
        if (!plan_.headless) {
            window_.swapBuffers();
        }
        const double ms =
            std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpuStart)
                .count();
        if (!plan_.benchmark || frame.index % 2 == 0) {
            frameTimes_.push_back(ms);
        }
        smoothedFrameMs_ = smoothedFrameMs_ == 0.0 ? ms : smoothedFrameMs_ * 0.95 + ms * 0.05;
        if (calibration_) {
            calibrationTimes_.push_back(calibration_->measure());  // the unit, in the same run
        }
    }

    std::string program_;
    Chapter& chapter_;
    const ChapterInfo& info_;
    Params& params_;
    const CompareSwitch& compare_;
    const RunPlan& plan_;
    const Options& options_;
    Window& window_;
    GlDiagnostics& diagnostics_;
    ShaderLibrary shaders_;
    UiLayer ui_;
    FrameClock clock_;
    std::optional<Framebuffer> offscreen_;
    std::optional<Framebuffer> lessonOffTarget_;  // compare mode's left half, made when needed
    Camera camera_;
    GpuTimer timer_;
    InputState input_;
    WindowKeys keys_;
    glm::dvec2 lastMouse_{0.0};
    bool showUi_ = false;
    long uiFrames_ = 0;
    double startClock_ = 0.0;
    double wallDelta_ = 0.0;
    double lastReloadCheck_ = 0.0;
    double smoothedFrameMs_ = 0.0;
    std::vector<double> frameTimes_;
    std::optional<CalibrationPass> calibration_;
    std::vector<double> calibrationTimes_;
};

int runChecked(int argc, char** argv, const ChapterFactory& makeChapter) {
    const std::string program = programName(argc > 0 ? argv[0] : nullptr);
    // Declared before the chapter, so that they outlive its GL objects: the window (with the
    // GL context, opened only once the command line is checked) and the diagnostics that the
    // GL debug callback writes to.
    std::optional<Window> window;
    GlDiagnostics diagnostics;
    const std::unique_ptr<Chapter> chapter = makeChapter();
    const ChapterInfo info = chapter->info();
    Params params;
    chapter->declare(params);
    CompareSwitch compare(info);
    compare.declare(params);

    RunPlan plan;
    if (const std::optional<int> status =
            planRun(argc, argv, program, info, params, compare, plan)) {
        return *status;
    }
    const Options& options = plan.options;
    window.emplace(plan.headless ? 64 : options.width, plan.headless ? 64 : options.height,
                   info.title + " - water rendering chapter " + info.id.substr(0, 2),
                   !plan.headless);
    // The session (and with it the shader library and the UI) goes before the chapter's GL
    // objects do, and those before the window and its context.
    Session session(program, *chapter, info, params, compare, plan, *window, diagnostics);
    return session.run();
}

}  // namespace

int runChapter(int argc, char** argv, const ChapterFactory& makeChapter) {
    const std::string program = programName(argc > 0 ? argv[0] : nullptr);
    try {
        return runChecked(argc, argv, makeChapter);
    } catch (const UsageError& error) {
        std::cerr << program << ": " << error.what() << "\n";
        return 2;
    } catch (const std::exception& error) {
        std::cerr << program << ": " << error.what() << "\n";
        return 1;
    }
}

}  // namespace water
