# The shared library every chapter links: what no chapter teaches, in three layers, each a
# target and a folder:
#   water_core   core/   pure C++ (command line, parameters, camera, meshes, images, the
#                        procedural pool assets, plots): no GL, unit-tested without a context
#                        (test label "unit")
#   water_gl     gl/     OpenGL wrappers: objects, shaders, meshes, timers, texture insets
#                        (tested on the driver, label "gl")
#   water_app    app/    the run loop, the window, the UI panel and the calibration pass
# Each layer uses only the layers above it in this list. The chapters' lessons stand on them
# (chapters/NN_name/, cmake/WaterTargets.cmake). The browser build (EMSCRIPTEN) differs in a
# few files only: its stb, its GL copy of encoded bytes, and a UI layer without ImGui.

add_library(water_core STATIC
    core/bitmap_font.cpp
    core/camera.cpp
    core/cli.cpp
    core/color_space.cpp
    core/frame_clock.cpp
    core/image.cpp
    core/image_compose.cpp
    core/lesson_off.cpp
    core/mesh_data.cpp
    core/params.cpp
    core/params_json.cpp
    core/plot.cpp
    core/procedural.cpp
    core/shader_source.cpp
    core/slices.cpp
    core/split_view.cpp)
target_include_directories(water_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(water_core PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB water_warnings)
target_compile_definitions(water_core PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

add_library(water_gl STATIC
    gl/clip_distance.cpp
    gl/edge_smoothing.cpp
    gl/frame.cpp
    gl/frame_limits.cpp
    gl/gl_objects.cpp
    gl/gpu_timer.cpp
    gl/mesh.cpp
    gl/shader.cpp
    gl/texture_insets.cpp
    gl/uniform_check.cpp)
if(EMSCRIPTEN)
    # WebGL2 has no switch for the sRGB encoding: encoded bytes are copied by a draw.
    target_sources(water_gl PRIVATE gl/encoded_copy.cpp)
endif()
target_link_libraries(water_gl PUBLIC water_core water_gl_platform PRIVATE water_warnings)

add_library(water_app STATIC
    app/app.cpp
    app/benchmark_report.cpp
    app/calibration.cpp
    app/camera_input.cpp
    app/compare_mode.cpp
    app/frame_target.cpp
    app/gl_diagnostics.cpp
    app/readback.cpp
    app/panel_json.cpp
    app/run_plan.cpp
    app/session.cpp
    app/window.cpp
    app/window_keys.cpp)
target_link_libraries(water_app PUBLIC water_gl PRIVATE water_window_platform water_warnings)
target_compile_definitions(water_app PRIVATE WATER_SHADER_DIR="${WATER_RUN_SHADER_DIR}")
if(EMSCRIPTEN)
    # The panel is the page's (HTML), not ImGui's.
    target_sources(water_app PRIVATE app/ui_web.cpp app/web_panel.cpp)
else()
    target_sources(water_app PRIVATE app/ui.cpp)
    # ImGui is public: chapters draw their own widgets and overlay labels with it.
    target_link_libraries(water_app PUBLIC PkgConfig::IMGUI)
    # ImGui's headers are third-party: keep their warnings out of ours.
    target_include_directories(water_app SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS})
endif()
