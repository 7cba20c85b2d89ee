#include "common/app/session.hpp"

#include "common/app/benchmark_report.hpp"
#include "common/app/readback.hpp"
#include "common/core/image.hpp"
#include "common/gl/gl.hpp"

#include <GLFW/glfw3.h>

#include <algorithm>
#include <filesystem>
#include <iostream>
#include <utility>

namespace water {

Session::Session(std::string program, Chapter& chapter, const ChapterInfo& info, Params& params,
                 const CompareSwitch& compare, const FrameSettings& frameSettings,
                 const RunPlan& plan, Window& window, GlDiagnostics& diagnostics)
    : program_(std::move(program)),
      chapter_(chapter),
      info_(info),
      params_(params),
      compare_(compare),
      frameSettings_(frameSettings),
      plan_(plan),
      options_(plan.options),
      window_(window),
      diagnostics_(diagnostics),
      shaders_(plan.shaderRoot, plan.chapterShaders),
      ui_(window.handle(), shaders_),
      clock_(FrameClock::fromOptions(options_.fixedTime, plan.headless || plan.benchmark)),
      splitRender_(chapter, info, params, compare) {}

LoopStep nextLoopStep(const WindowState& window) {
    if (window.headless) {
        return LoopStep::Draw;
    }
    if (window.closing) {
        return LoopStep::Stop;
    }
    if (window.iconified || window.framebufferWidth <= 0 || window.framebufferHeight <= 0) {
        return LoopStep::Wait;
    }
    return LoopStep::Draw;
}

int Session::run() {
    start();
    while (step()) {
    }
    return exitStatus_;
}

// A page's panel (the browser's): each change as the window's panel and keys would make it.
std::string Session::setParam(const std::string& name, const std::string& text) {
    const Param* param = params_.find(name);
    if (param == nullptr) {
        return "unknown parameter '" + name + "' (--list-params lists them)";
    }
    const ParamValue before = param->value();
    try {
        params_.set(name, text);
        compare_.check(params_);  // compare=on needs the chapter's lesson-off settings
    } catch (const std::exception& error) {
        params_.restore(name, before);
        return error.what();
    }
    return "";
}

bool Session::setView(const std::string& name) {
    for (const CameraView& view : info_.views) {
        if (view.name == name) {
            view_ = view;
            camera_.setView(view_);
            return true;
        }
    }
    return false;
}

void Session::setPaused(bool paused) {
    if (clock_.paused() != paused) {
        clock_.togglePause();
    }
}

void Session::setTime(double seconds) {
    clock_.setTime(seconds);
}

// GL debug output, the input callbacks, the chapter's own resources, the headless target.
void Session::start() {
    enableDebugOutput(diagnostics_);
    cameraInput_.attach(window_.handle());

    SetupContext context{shaders_, options_};
    chapter_.setup(context);

    // Every frame is drawn offscreen (common/app/frame_target.hpp); a window's is copied to it.
    frameTarget_.emplace(frameSettings_, shaders_);
    view_ = plan_.startView;
    camera_.setView(view_);
    if (plan_.benchmark) {
        int width = options_.width;
        int height = options_.height;
        if (!plan_.headless) {
            window_.framebufferSize(width, height);
        }
        if (width <= 0 || height <= 0) {  // a browser's canvas may not have its size yet
            width = options_.width;
            height = options_.height;
        }
        calibration_.emplace(shaders_, width, height);
        benchmarkWidth_ = width;
        benchmarkHeight_ = height;
    }
    showUi_ = !plan_.headless || options_.ui;
    startClock_ = glfwGetTime();
}

// One turn of the loop: a frame, unless the window has none to show now. False when the run is
// over: all its frames drawn (then the benchmark's report), the window closed, or an error.
bool Session::step() {
    if (plan_.frameLimit >= 0 && frameIndex_ >= plan_.frameLimit) {
        report();
        return false;
    }
    const auto cpuStart = std::chrono::steady_clock::now();
    const LoopStep next = waitForFrame();
    if (next == LoopStep::Stop) {
        report();
        return false;
    }
    if (next == LoopStep::Wait) {
        return true;
    }
    Frame frame;
    frame.index = frameIndex_++;
    chooseTarget(frame);
    advanceClock(frame);
    handleInput();
    placeCamera(frame);
    const bool split = compare_.active();  // read once: the panel may change it
    render(frame, split);
    drawUi(frame, split);
    if (!checkErrors(frame.index)) {
        exitStatus_ = 1;
        return false;
    }
    finishFrame(frame, cpuStart);
    checkUniforms();
    return true;
}

// The window's events since the last frame, and whether to draw. A minimised window sleeps
// until an event comes (at most half a second, then it looks again): no frames, no CPU.
LoopStep Session::waitForFrame() const {
    glfwPollEvents();
    WindowState state;
    state.headless = plan_.headless;
    state.closing = window_.shouldClose();
    state.iconified = glfwGetWindowAttrib(window_.handle(), GLFW_ICONIFIED) == GLFW_TRUE;
    window_.framebufferSize(state.framebufferWidth, state.framebufferHeight);
    const LoopStep step = nextLoopStep(state);
    if (step == LoopStep::Wait) {
        glfwWaitEventsTimeout(0.5);
    }
    return step;
}

// The surface this frame draws into and its size: headless --size, or the window's.
void Session::chooseTarget(Frame& frame) {
    if (plan_.headless) {
        frame.width = options_.width;
        frame.height = options_.height;
    } else {
        window_.framebufferSize(frame.width, frame.height);
        // (Resized to 0x0 since waitForFrame() looked: drawn at 1x1, the next frame waits.)
        frame.width = std::max(frame.width, 1);
        frame.height = std::max(frame.height, 1);
    }
    frameTarget_->prepare(frame);
}

void Session::advanceClock(Frame& frame) {
    const FrameTimes times = clock_.tick(glfwGetTime() - startClock_);
    frame.time = times.time;
    frame.deltaTime = times.delta;
    wallDelta_ = times.wallDelta;
}

// Window keys, the camera's mouse and keys, and hot reload of changed shaders.
void Session::handleInput() {
    if (plan_.headless) {
        return;
    }
    const bool uiKeyboard = showUi_ && ui_.wantsKeyboard();
    keys_.handle(window_.handle(), uiKeyboard, showUi_, camera_, clock_);
    cameraInput_.drive(window_.handle(), camera_, wallDelta_, showUi_ && ui_.wantsMouse(),
                       uiKeyboard);
    if (glfwGetTime() - lastReloadCheck_ > 0.5) {
        shaders_.reloadChanged();
        lastReloadCheck_ = glfwGetTime();
    }
}

void Session::placeCamera(Frame& frame) {
    if (view_.path) {  // a view that moves with the clock
        camera_.setView(view_.path(frame.time));
    }
    frame.camera = &camera_;
    frame.view = camera_.viewMatrix();
    frame.projection = camera_.projectionMatrix(frame.aspect());
}

// The chapter's update and render, in linear light; in compare mode its lesson-off render first
// and the split. Each picture is finished (its edges smoothed) before the split puts the two
// together.
void Session::render(const Frame& frame, bool split) {
    // Benchmarks finish every pass in odd frames (the cost of each pass) and none in even ones
    // (the cost of the whole frame, with the passes overlapping as usual), counted after the
    // warm-up frame.
    timer_.setFinishEachPass(plan_.benchmark && frame.index > 0 && (frame.index - 1) % 2 == 1);
    timer_.collect(false);
    if (split) {
        frameTarget_->beginLinear();
        splitRender_.renderLessonOff(frame, timer_);
        timer_.setPassPrefix("off:");
        frameTarget_->finishPicture(splitRender_.lessonOffPicture(), timer_);
        timer_.setPassPrefix("");
    }
    frameTarget_->beginLinear();
    chapter_.update(frame);
    frame.bindTarget();
    chapter_.render(frame, timer_);
    frameTarget_->finishPicture(frameTarget_->shown(), timer_);
    if (split) {
        splitRender_.composeSplit(frame, timer_);
    }
}

// The overlay labels (every frame) and the panel (in a window, or with --ui), in display
// colours over the encoded picture.
void Session::drawUi(const Frame& frame, bool split) {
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
                          compare_.on() && !split,
                          uniformWarnings_};
    // ImGui sizes a new window in its first frame and shows it from the second: a single
    // headless frame builds one frame to throw away first.
    for (int pass = (uiFrames_++ == 0 && plan_.headless) ? 0 : 1; pass < 2; ++pass) {
        ui_.beginFrame(frame.width, frame.height, plan_.headless);
        if (split) {
            splitRender_.drawOverlays(frame);
        } else {
            chapter_.overlay(frame);
        }
        if (showUi_ && panelOverImage()) {
            drawChapterPanel(panel, params_, timer_, [this] { chapter_.ui(); });
        }
        if (pass == 0) {
            ui_.discardFrame();
        }
    }
    ui_.endFrame();
}

// No OpenGL error is allowed: headless runs and benchmarks stop at the first one.
bool Session::checkErrors(long index) {
    checkGlErrors(diagnostics_, index);
    if (diagnostics_.errors > 0 && (plan_.headless || plan_.benchmark)) {
        std::cerr << program_ << ": " << diagnostics_.first << "\n";
        return false;
    }
    return true;
}

// The screenshot of the last frame, the benchmark's samples, the window's buffer swap.
void Session::finishFrame(const Frame& frame, std::chrono::steady_clock::time_point cpuStart) {
    const bool last = plan_.frameLimit > 0 && frame.index == plan_.frameLimit - 1;
    if (last && !options_.screenshot.empty()) {
        writePng(options_.screenshot,
                 readTarget(frameTarget_->shown().id(), frame.width, frame.height));
        std::cout << "wrote " << std::filesystem::absolute(options_.screenshot).string() << " ("
                  << frame.width << "x" << frame.height << ")\n";
    }
    if (plan_.benchmark) {
        finishGpu();
        timer_.collect(true);
    }
    if (!plan_.headless) {
        frameTarget_->present();
        window_.swapBuffers();
    }
    const double ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - cpuStart)
            .count();
    smoothedFrameMs_ = smoothedFrameMs_ == 0.0 ? ms : smoothedFrameMs_ * 0.95 + ms * 0.05;
    if (plan_.benchmark) {
        recordBenchmark(frame, ms);
    }
}

// A benchmark's samples of one frame. Its first frame is a warm-up (it compiles the shaders
// and uploads the textures) and is not counted; of the others, the even ones time the whole
// frame and the odd ones each pass (render()).
void Session::recordBenchmark(const Frame& frame, double ms) {
    const double unit = calibration_->measure();  // the unit, in the same run
    if (frame.index == 0) {
        timer_.discardSamples();
        return;
    }
    calibrationTimes_.push_back(unit);
    if ((frame.index - 1) % 2 == 0) {
        frameTimes_.push_back(ms);
    }
}

// Once the first frame has linked and drawn with the chapter's programs, and whenever the
// library holds new ones: each uniform no parameter reaches, once, on stderr and in the panel.
void Session::checkUniforms() {
    if (!uniformCheck_.due(shaders_)) {
        return;
    }
    for (const std::string& warning : uniformCheck_.check(params_, shaders_)) {
        std::cerr << program_ << ": warning: " << warning << "\n";
        uniformWarnings_.push_back(warning);
    }
}

// The --benchmark table, once the frames are done.
void Session::report() const {
    if (!plan_.benchmark) {
        return;
    }
    printBenchmark(BenchmarkSamples{info_.id, options_.benchmarkFrames, benchmarkWidth_,
                                    benchmarkHeight_, frameTimes_, calibrationTimes_},
                   timer_);
}

}  // namespace water
