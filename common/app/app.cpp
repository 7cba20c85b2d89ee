// runChapter: the command line checked into a plan, then the window and one session.
#include "common/app/app.hpp"

#include "common/app/compare_mode.hpp"
#include "common/app/frame_target.hpp"
#include "common/app/gl_diagnostics.hpp"
#include "common/app/run_plan.hpp"
#include "common/app/session.hpp"
#include "common/app/window.hpp"
#include "common/gl/frame_limits.hpp"

#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

namespace water {
namespace {

std::string programName(const char* argv0) {
    return std::filesystem::path(argv0 ? argv0 : "chapter").filename().string();
}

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
    FrameSettings frameSettings;
    frameSettings.declare(params);
    CompareSwitch compare(info);
    compare.declare(params);  // last: the panel shows its note below it

    RunPlan plan;
    if (const std::optional<int> status =
            planRun(argc, argv, program, info, params, compare, plan)) {
        return *status;
    }
    const Options& options = plan.options;
    window.emplace(plan.headless ? 64 : options.width, plan.headless ? 64 : options.height,
                   info.title + " - water rendering chapter " + info.id.substr(0, 2),
                   !plan.headless);
    // --size is within the command line's limit; the driver may allow less.
    const std::string refusal =
        frameSizeRefusal(options.width, options.height, queryDriverLimits());
    if (!refusal.empty()) {
        throw std::runtime_error(refusal);
    }
    // The session (and with it the shader library and the UI) goes before the chapter's GL
    // objects do, and those before the window and its context.
    Session session(program, *chapter, info, params, compare, frameSettings, plan, *window,
                    diagnostics);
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
