// From the command line to what a run does, checked before any window opens: bad usage ends
// here (UsageError, status 2), and so do --help, --list-params, a missing shader folder and an
// unwritable screenshot path.
#pragma once

#include "common/app/app.hpp"
#include "common/app/compare_mode.hpp"

#include <optional>
#include <string>

namespace water {

struct RunPlan {
    Options options;
    CameraView startView;
    std::string shaderRoot;      // shaders/ (or --shaders DIR), absolute
    std::string chapterShaders;  // <shaderRoot>/<chapter id>
    int frameLimit = -1;         // -1: until the window closes
    bool headless = false;
    bool benchmark = false;
};

// Parses and checks the command line into `plan`. Returns an exit status when the run ends here;
// throws UsageError.
std::optional<int> planRun(int argc, char** argv, const std::string& program,
                           const ChapterInfo& info, Params& params, const CompareSwitch& compare,
                           RunPlan& plan);

}  // namespace water
