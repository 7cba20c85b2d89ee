// runChapter: the command line checked into a plan, then the window and one session. On the
// desktop the session's loop runs here; in the browser the page runs it, one frame at a time.
#include "common/app/app.hpp"

#include "common/app/compare_mode.hpp"
#include "common/app/frame_target.hpp"
#include "common/app/gl_diagnostics.hpp"
#include "common/app/run_plan.hpp"
#include "common/app/session.hpp"
#include "common/app/window.hpp"
#include "common/gl/frame_limits.hpp"

#ifdef __EMSCRIPTEN__
#include "common/app/web_panel.hpp"

#include <emscripten/emscripten.h>
#endif

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

namespace water {
namespace {

std::string programName(const char* argv0) {
    return std::filesystem::path(argv0 ? argv0 : "chapter").filename().string();
}

// What one run holds. The members go in the reverse order of their declaration: the session
// (and with it the shader library and the UI) first, then the chapter's GL objects, and only
// then the diagnostics that the GL debug callback writes to and the window with the GL context.
struct ChapterRun {
    ChapterRun(std::string name, const ChapterFactory& makeChapter)
        : program(std::move(name)), chapter(makeChapter()), info(chapter->info()), compare(info) {}

    std::string program;
    std::optional<Window> window;
    GlDiagnostics diagnostics;
    std::unique_ptr<Chapter> chapter;
    ChapterInfo info;
    Params params;
    FrameSettings frameSettings;
    CompareSwitch compare;
    RunPlan plan;
    std::optional<Session> session;
};

// The parameters, the plan, the window (opened only once the command line is checked) and the
// session. Returns an exit status when the run ends before its first frame (--help, ...).
std::optional<int> prepare(ChapterRun& run, int argc, char** argv) {
    run.chapter->declare(run.params);
    run.frameSettings.declare(run.params);
    run.compare.declare(run.params);  // last: the panel shows its note below it
    if (const std::optional<int> status =
            planRun(argc, argv, run.program, run.info, run.params, run.compare, run.plan)) {
        return status;
    }
    const Options& options = run.plan.options;
    run.window.emplace(run.plan.headless ? 64 : options.width,
                       run.plan.headless ? 64 : options.height,
                       run.info.title + " - water rendering chapter " + run.info.id.substr(0, 2),
                       !run.plan.headless);
    // --size is within the command line's limit; the driver may allow less.
    const std::string refusal =
        frameSizeRefusal(options.width, options.height, queryDriverLimits());
    if (!refusal.empty()) {
        throw std::runtime_error(refusal);
    }
    run.session.emplace(run.program, *run.chapter, run.info, run.params, run.compare,
                        run.frameSettings, run.plan, *run.window, run.diagnostics);
    return std::nullopt;
}

#ifdef __EMSCRIPTEN__
// The browser asks for each frame when it can show one (requestAnimationFrame). The run lives
// on the heap from its first frame to its last, then goes as it does on the desktop.
void browserFrame(void* data) {
    auto* run = static_cast<ChapterRun*>(data);
    bool more = false;
    int status = 1;  // unless the session ends of itself
    try {
        more = run->session->step();
        status = run->session->exitStatus();
    } catch (const std::exception& error) {
        std::cerr << run->program << ": " << error.what() << "\n";
    }
    if (!more) {
        emscripten_cancel_main_loop();
        attachWebPanel(nullptr, nullptr, nullptr);
        std::cout << run->program << ": done, exit status " << status << "\n";
        delete run;
    }
}
#endif

int runChecked(int argc, char** argv, const ChapterFactory& makeChapter) {
    auto run = std::make_unique<ChapterRun>(programName(argc > 0 ? argv[0] : nullptr), makeChapter);
    if (const std::optional<int> status = prepare(*run, argc, argv)) {
        return *status;
    }
#ifdef __EMSCRIPTEN__
    run->session->start();
    attachWebPanel(&*run->session, &run->info, &run->params);
    emscripten_set_main_loop_arg(browserFrame, run.release(), 0, false);
    return 0;
#else
    return run->session->run();
#endif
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
