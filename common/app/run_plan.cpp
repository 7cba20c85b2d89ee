#include "common/app/run_plan.hpp"

#include "common/app/panel_json.hpp"
#include "common/core/image.hpp"

#include <algorithm>
#include <filesystem>
#include <iostream>

namespace water {
namespace {

// --help: the chapter, the shared flags, its views and parameters, what compare mode shows.
void printHelp(const std::string& program, const ChapterInfo& info, const Params& params,
               const CompareSwitch& compare) {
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
}

// Every --set, in order (a preset's onChange runs at once, so a later --set still wins).
void applySettings(const Options& options, Params& params) {
    for (const auto& [name, value] : options.sets) {
        try {
            params.set(name, value);
        } catch (const ParamError& error) {
            throw UsageError("bad argument '--set " + printable(name + "=" + value) +
                             "': " + error.what());
        }
    }
}

// The chapter's first view, or the one --view names.
CameraView chooseView(const ChapterInfo& info, const std::string& name) {
    if (name.empty()) {
        return info.views.empty() ? CameraView{"default", {0, 2, 6}, {0, 0, 0}}
                                  : info.views.front();
    }
    const auto it = std::find_if(info.views.begin(), info.views.end(),
                                 [&](const CameraView& v) { return v.name == name; });
    if (it == info.views.end()) {
        std::string names;
        for (const CameraView& v : info.views) {
            names += (names.empty() ? "" : ", ") + v.name;
        }
        throw UsageError("bad argument '--view " + printable(name) + "': expected one of " + names);
    }
    return *it;
}

// The shader folders, absolute. Checked before any window opens, so a bad path fails fast with
// the full path.
bool locateShaders(const std::string& program, const ChapterInfo& info, RunPlan& plan) {
    const Options& options = plan.options;
    plan.shaderRoot =
        std::filesystem::absolute(options.shaderDir.empty() ? std::string(WATER_SHADER_DIR)
                                                            : options.shaderDir)
            .lexically_normal()
            .string();
    plan.chapterShaders = plan.shaderRoot + "/" + info.id;
    if (!std::filesystem::is_directory(plan.chapterShaders)) {
        std::cerr << program << ": shader folder not found: " << printable(plan.chapterShaders)
                  << (options.shaderDir.empty() ? "" : " (from --shaders)") << "\n";
        return false;
    }
    return true;
}

bool screenshotWritable(const std::string& program, const Options& options) {
    std::string reason;
    if (!options.screenshot.empty() && !canCreateFile(options.screenshot, reason)) {
        std::cerr << program << ": cannot write screenshot " << printable(options.screenshot)
                  << ": " << reason << "\n";
        return false;
    }
    return true;
}

// How many frames: --benchmark N (and its warm-up frame) or --frames N; one headless or for a
// screenshot; else until the window closes.
int frameLimit(const Options& options) {
    if (options.benchmarkFrames > 0) {
        return options.benchmarkFrames + 1;
    }
    if (options.frames) {
        return *options.frames;
    }
    return options.headless || !options.screenshot.empty() ? 1 : -1;
}

}  // namespace

std::optional<int> planRun(int argc, char** argv, const std::string& program,
                           const ChapterInfo& info, Params& params, const CompareSwitch& compare,
                           RunPlan& plan) {
    const Options& options = plan.options = parseCommandLine(argc, argv, info.flags);
    if (options.help) {
        printHelp(program, info, params, compare);
        return 0;
    }
    applySettings(options, params);
    compare.check(params);
    if (options.listParams) {
        std::cout << params.listing();
        return 0;
    }
    if (options.paramsJson) {
        std::cout << chapterPanelJson(info, params) << "\n";
        return 0;
    }
    plan.startView = chooseView(info, options.view);
    if (!locateShaders(program, info, plan) || !screenshotWritable(program, options)) {
        return 1;
    }
    plan.headless = options.headless;
    plan.benchmark = options.benchmarkFrames > 0;
    plan.frameLimit = frameLimit(options);
    return std::nullopt;
}

}  // namespace water
