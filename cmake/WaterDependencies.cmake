# Finds every dependency from the system's packages. A missing one stops configure with
# the Debian/Ubuntu package that provides it. The browser build (emcc) has its own list:
# cmake/WaterWebDependencies.cmake.

function(water_require_package found package what)
    if(NOT ${found})
        message(FATAL_ERROR
            "${what} was not found. Install it with:  sudo apt-get install ${package}\n"
            "(or run scripts/install-deps.sh, which installs everything this project needs)")
    endif()
endfunction()

if(EMSCRIPTEN)
    include(WaterWebDependencies)
    return()
endif()

find_package(PkgConfig QUIET)
water_require_package(PKG_CONFIG_FOUND pkg-config "pkg-config")

find_package(Threads REQUIRED)

find_package(glfw3 3.3 QUIET)
water_require_package(glfw3_FOUND libglfw3-dev "GLFW 3.3 (CMake package glfw3)")

find_package(glm QUIET)
water_require_package(glm_FOUND libglm-dev "GLM (CMake package glm)")

find_package(OpenGL QUIET)
water_require_package(OPENGL_FOUND libgl-dev "OpenGL")

pkg_check_modules(IMGUI QUIET IMPORTED_TARGET imgui>=1.86)
water_require_package(IMGUI_FOUND libimgui-dev "Dear ImGui 1.86 (pkg-config imgui)")

pkg_check_modules(STB QUIET IMPORTED_TARGET stb)
water_require_package(STB_FOUND libstb-dev "stb (pkg-config stb)")

if(WATER_BUILD_TESTS)
    find_package(Catch2 2 QUIET)
    water_require_package(Catch2_FOUND catch2 "Catch2 2 (CMake package Catch2)")
endif()

# glad 2: the loader is generated into the build tree at configure time, never committed.
# Debian's generator lives in the system Python, which may not be the first python3 on PATH.
set(WATER_GLAD_PYTHON /usr/bin/python3 CACHE FILEPATH "Python interpreter that has the glad 2 generator")
set(_glad_dir ${CMAKE_BINARY_DIR}/glad)
set(_glad_args --api gl:core=3.3 --extensions GL_KHR_debug,GL_ARB_copy_image --out-path ${_glad_dir} --reproducible --quiet c)
if(NOT EXISTS ${_glad_dir}/src/gl.c OR NOT "${_glad_args}" STREQUAL "${WATER_GLAD_ARGS_USED}")
    execute_process(
        COMMAND ${WATER_GLAD_PYTHON} -m glad ${_glad_args}
        RESULT_VARIABLE _glad_result
        OUTPUT_VARIABLE _glad_output
        ERROR_VARIABLE _glad_output)
    if(NOT _glad_result EQUAL 0)
        message(FATAL_ERROR
            "Generating the glad loader with '${WATER_GLAD_PYTHON} -m glad' failed:\n${_glad_output}\n"
            "Install the generator with:  sudo apt-get install python3-glad")
    endif()
    set(WATER_GLAD_ARGS_USED "${_glad_args}" CACHE INTERNAL "")
endif()

add_library(glad STATIC ${_glad_dir}/src/gl.c)
target_include_directories(glad SYSTEM PUBLIC ${_glad_dir}/include)
target_link_libraries(glad PUBLIC ${CMAKE_DL_LIBS})
set_target_properties(glad PROPERTIES POSITION_INDEPENDENT_CODE ON)

# What the layers link for the window and GL, the same names as in the browser build.
add_library(water_gl_platform INTERFACE)
target_link_libraries(water_gl_platform INTERFACE glad OpenGL::GL)
add_library(water_window_platform INTERFACE)
target_link_libraries(water_window_platform INTERFACE glfw)
