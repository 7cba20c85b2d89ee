// The run loop's own shaders (the benchmark's calibration pass, the anti-aliasing), copied into a
// test chapter's shader root, so that a test can run a chapter of its own through the real run
// loop. Shared by tests/gl/test_run_loop.cpp and test_frame_target.cpp.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

#include <unistd.h>

namespace water::testing {

// A folder of this process's own under the system's temporary folder (ctest runs the test cases
// side by side, each in its process), removed when the process ends.
inline std::filesystem::path processScratch() {
    struct Removed {
        std::filesystem::path folder;
        ~Removed() {
            std::error_code ignored;
            std::filesystem::remove_all(folder, ignored);
        }
    };
    static const Removed scratch{std::filesystem::temp_directory_path() /
                                 ("water_test_" + std::to_string(::getpid()))};
    std::filesystem::create_directories(scratch.folder);
    return scratch.folder;
}

inline void copyRunLoopShaders(const std::filesystem::path& root) {
    namespace fs = std::filesystem;
    fs::create_directories(root / "common");
    for (const char* file :
         {"fullscreen.vert", "calibration.frag", "edge_smoothing.frag", "color_space.glsl"}) {
        fs::copy_file(fs::path(WATER_SHADER_DIR) / "common" / file, root / "common" / file,
                      fs::copy_options::overwrite_existing);
    }
}

}  // namespace water::testing
