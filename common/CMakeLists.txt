# The shared library every chapter links, in four layers, each a target and a folder:
#   water_core   core/   pure C++ (math, command line, parameters, images, noise, waves,
#                        normals): no GL,
#                        unit-tested without a context (test label "unit")
#   water_gl     gl/     OpenGL wrappers: objects, shaders, textures, meshes, timers
#                        (tested on the driver, label "gl")
#   water_app    app/    the run loop, the window and the UI panel
#   water_scene  scene/  the pool world of the water chapters and the techniques frozen
#                        after the chapter that teaches them (passes, noise field, insets)
# Each layer uses only the layers above it in this list.

add_library(water_core STATIC
    core/bitmap_font.cpp
    core/camera.cpp
    core/caustics.cpp
    core/cli.cpp
    core/floating.cpp
    core/fog.cpp
    core/frame_clock.cpp
    core/height_normals.cpp
    core/height_windows.cpp
    core/image.cpp
    core/image_compose.cpp
    core/lesson_off.cpp
    core/lighting.cpp
    core/mesh_data.cpp
    core/noise.cpp
    core/nrrd.cpp
    core/optics.cpp
    core/params.cpp
    core/plot.cpp
    core/procedural.cpp
    core/shader_source.cpp
    core/slices.cpp
    core/split_view.cpp
    core/underwater_light.cpp
    core/volume_sampler.cpp
    core/wave_plot.cpp
    core/wave_settings.cpp
    core/water_math.cpp
    core/waves.cpp)
target_include_directories(water_core PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(water_core PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB water_warnings)
target_compile_definitions(water_core PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

add_library(water_gl STATIC
    gl/frame.cpp
    gl/frame_limits.cpp
    gl/gl_objects.cpp
    gl/gpu_timer.cpp
    gl/mesh.cpp
    gl/noise_texture.cpp
    gl/shader.cpp
    gl/uniform_check.cpp)
target_link_libraries(water_gl PUBLIC water_core glad OpenGL::GL PRIVATE water_warnings)

add_library(water_app STATIC
    app/app.cpp
    app/benchmark_report.cpp
    app/calibration.cpp
    app/camera_input.cpp
    app/compare_mode.cpp
    app/gl_diagnostics.cpp
    app/readback.cpp
    app/run_plan.cpp
    app/session.cpp
    app/ui.cpp
    app/window.cpp
    app/window_keys.cpp)
# ImGui is public: chapters draw their own widgets and overlay labels with it.
target_link_libraries(water_app PUBLIC water_gl PkgConfig::IMGUI PRIVATE glfw water_warnings)
# ImGui's headers are third-party: keep their warnings out of ours.
target_include_directories(water_app SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS})
target_compile_definitions(water_app PRIVATE WATER_SHADER_DIR="${WATER_SHADER_DIR}")

add_library(water_scene STATIC
    scene/object_uniforms.cpp
    scene/pool_scene.cpp
    scene/animated_water.cpp
    scene/floating_objects.cpp
    scene/noise_field.cpp
    scene/water_world.cpp
    scene/wave_field.cpp
    scene/wave_normals.cpp
    scene/wave_texture.cpp
    scene/water_optics.cpp
    scene/texture_insets.cpp)
target_link_libraries(water_scene PUBLIC water_app PRIVATE water_warnings)
