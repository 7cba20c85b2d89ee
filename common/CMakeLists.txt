# The shared library every chapter links: the math helpers (pure C++, unit-tested without a
# GL context) and the GL, window and UI wrappers.

add_library(water_math STATIC
    camera.cpp
    cli.cpp
    image.cpp
    lighting.cpp
    mesh_data.cpp
    noise.cpp
    nrrd.cpp
    params.cpp
    procedural.cpp
    shader_source.cpp
    water_math.cpp)
target_include_directories(water_math PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(water_math PUBLIC glm::glm Threads::Threads PRIVATE PkgConfig::STB water_warnings)
target_compile_definitions(water_math PUBLIC GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

add_library(water_common STATIC
    app.cpp
    gl_objects.cpp
    gpu_timer.cpp
    mesh.cpp
    noise_texture.cpp
    pool_scene.cpp
    shader.cpp
    texture_insets.cpp
    ui.cpp
    window.cpp)
# ImGui is public: chapters draw their own widgets and overlay labels with it.
target_link_libraries(water_common
    PUBLIC water_math glad OpenGL::GL PkgConfig::IMGUI
    PRIVATE glfw water_warnings)
# ImGui's headers are third-party: keep their warnings out of ours.
target_include_directories(water_common SYSTEM PUBLIC ${IMGUI_INCLUDE_DIRS})
target_compile_definitions(water_common PRIVATE WATER_SHADER_DIR="${WATER_SHADER_DIR}")
