// One run of a chapter, once the command line is checked: the chapter's resources and the
// loop, in a window whose GL context exists. Each frame is the same few steps (Session::run).
#pragma once

#include "common/app/app.hpp"
#include "common/app/calibration.hpp"
#include "common/app/camera_input.hpp"
#include "common/app/compare_mode.hpp"
#include "common/app/frame_target.hpp"
#include "common/app/gl_diagnostics.hpp"
#include "common/app/run_plan.hpp"
#include "common/app/ui.hpp"
#include "common/app/window.hpp"
#include "common/app/window_keys.hpp"
#include "common/core/frame_clock.hpp"
#include "common/gl/uniform_check.hpp"

#include <chrono>
#include <optional>
#include <string>
#include <vector>

namespace water {

// What the window allows the loop to do next: draw a frame, wait for an event (a minimised
// window has nothing to show: it must not take the CPU), or stop (the window closes).
enum class LoopStep { Draw, Wait, Stop };
struct WindowState {
    bool headless = false;  // headless frames never wait
    bool closing = false;
    bool iconified = false;
    int framebufferWidth = 0;  // 0x0 where a minimised window's framebuffer shrinks
    int framebufferHeight = 0;
};
LoopStep nextLoopStep(const WindowState& window);

class Session {
  public:
    Session(std::string program, Chapter& chapter, const ChapterInfo& info, Params& params,
            const CompareSwitch& compare, const FrameSettings& frameSettings, const RunPlan& plan,
            Window& window, GlDiagnostics& diagnostics);

    // Runs the frames; returns the exit status (1 at the first OpenGL error of a headless run).
    int run();
    // The same loop one turn at a time, for a caller that owns the loop (the browser's page):
    // start(), then step() for each frame until it returns false; then exitStatus().
    void start();
    bool step();
    int exitStatus() const { return exitStatus_; }

    // What a page's own panel changes (the browser's, web/panel.js), as the window's panel and
    // keys would: a parameter as --set takes it (returns "" or why not), one of the chapter's
    // views by name (false if it has none of that name), the clock paused or moved.
    std::string setParam(const std::string& name, const std::string& text);
    bool setView(const std::string& name);
    void setPaused(bool paused);
    void setTime(double seconds);

  private:
    LoopStep waitForFrame() const;
    void chooseTarget(Frame& frame);
    void advanceClock(Frame& frame);
    void handleInput();
    void placeCamera(Frame& frame);
    void render(const Frame& frame, bool split);
    void drawUi(const Frame& frame, bool split);
    bool checkErrors(long index);
    void finishFrame(const Frame& frame, std::chrono::steady_clock::time_point cpuStart);
    void recordBenchmark(const Frame& frame, double ms);
    void checkUniforms();
    void report() const;

    std::string program_;
    Chapter& chapter_;
    const ChapterInfo& info_;
    Params& params_;
    const CompareSwitch& compare_;
    const FrameSettings& frameSettings_;
    const RunPlan& plan_;
    const Options& options_;
    Window& window_;
    GlDiagnostics& diagnostics_;
    ShaderLibrary shaders_;
    UiLayer ui_;
    FrameClock clock_;
    SplitRender splitRender_;
    std::optional<FrameTarget> frameTarget_;
    Camera camera_;
    CameraView view_;  // the view chosen (--view, or a page's panel): a moving one is followed
    GpuTimer timer_;
    CameraInput cameraInput_;
    WindowKeys keys_;
    bool showUi_ = false;
    long uiFrames_ = 0;
    double startClock_ = 0.0;
    double wallDelta_ = 0.0;
    double lastReloadCheck_ = 0.0;
    double smoothedFrameMs_ = 0.0;
    std::vector<double> frameTimes_;
    std::optional<CalibrationPass> calibration_;
    int benchmarkWidth_ = 0;  // the calibration pass's size, the frame's at the start
    int benchmarkHeight_ = 0;
    std::vector<double> calibrationTimes_;
    UniformCheck uniformCheck_;
    std::vector<std::string> uniformWarnings_;
    long frameIndex_ = 0;
    int exitStatus_ = 0;
};

}  // namespace water
