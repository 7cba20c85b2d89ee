// What every chapter is: a few hooks that the shared run loop calls.
//
//   class MyChapter : public water::Chapter { ... };
//   int main(int argc, char** argv) { return water::run<MyChapter>(argc, argv); }
//
// run() owns the window, the clock, the command line, the camera, the UI panel, screenshots,
// benchmarks and compare mode (the chapter beside itself with its lesson off), so a chapter's
// main.cpp holds only its lesson.
#pragma once

#include "common/core/camera.hpp"
#include "common/core/cli.hpp"
#include "common/core/lesson_off.hpp"
#include "common/core/params.hpp"
#include "common/gl/frame.hpp"  // Frame, drawSideBySide and GpuTimer, for the chapters
#include "common/gl/gl_objects.hpp"
#include "common/gl/gpu_timer.hpp"
#include "common/gl/shader.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace water {

struct ChapterInfo {
    std::string id;       // "01_ads_lighting": its folder in chapters/, shaders/ and docs/
    std::string title;    // "ADS lighting"
    std::string summary;  // one line: what the chapter shows
    std::vector<CameraView> views;  // camera presets; the first is the default
    std::vector<ExtraFlag> flags;   // command-line flags of this chapter only
    // The settings that turn this chapter's lesson off, so that it looks like the chapter
    // before it (compare mode: `--set compare=on`), or one line on why that is not meaningful.
    // Only cheap settings: uniforms or CPU-only switches, never one that rebuilds a volume
    // (compare mode applies and undoes them in every frame; common/core/lesson_off.hpp).
    LessonOff lessonOff{};
};

// Everything a chapter may use while it sets up (after the GL context exists).
struct SetupContext {
    ShaderLibrary& shaders;
    const Options& options;  // the parsed command line, including the chapter's own flags
};

class Chapter {
  public:
    virtual ~Chapter() = default;
    virtual ChapterInfo info() const = 0;
    // Declares the parameters (bound to members). Runs before the command line is applied.
    virtual void declare(Params& params) = 0;
    // Creates GL resources. Throw on failure: run() reports it and exits with status 1.
    virtual void setup(SetupContext& context) = 0;
    // Advances the chapter's own state (no drawing).
    virtual void update(const Frame& frame) { (void)frame; }
    // Draws the frame. Time each pass with `auto scope = timer.pass("scene");`.
    // In compare mode update() and render() run twice a frame: first with the lesson-off
    // settings applied, deltaTime 0 and an offscreen target (frame.target), then as usual.
    virtual void render(const Frame& frame, GpuTimer& timer) = 0;
    // Extra ImGui widgets below the parameter panel (optional).
    virtual void ui() {}
    // Labels drawn over the image in every frame, headless ones included (optional; use
    // ImGui::GetBackgroundDrawList(), which lies under the panel). In compare mode it runs
    // once per half, clipped to it, with that half's settings.
    virtual void overlay(const Frame& frame) { (void)frame; }
};

using ChapterFactory = std::function<std::unique_ptr<Chapter>()>;

// Runs a chapter: returns the process exit status (0 success, 2 bad usage, 1 failure).
// The chapter is made inside, so its GL objects go before the GL context does. A test may
// call it in its own process.
int runChapter(int argc, char** argv, const ChapterFactory& makeChapter);

// A chapter's main(): `return water::run<MyChapter>(argc, argv);`
template <typename ChapterType>
int run(int argc, char** argv) {
    return runChapter(argc, argv, [] { return std::make_unique<ChapterType>(); });
}

}  // namespace water
