cmake_minimum_required(VERSION 3.25)
project(water_rendering VERSION 0.1 LANGUAGES C CXX
        DESCRIPTION "Water rendering in OpenGL, chapter by chapter")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Every executable lands in <build>/bin/.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)

option(WATER_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" ON)
option(WATER_BUILD_TESTS "Build the tests" ON)

# The shader root is fixed at configure time so that a chapter runs from any directory;
# `--shaders DIR` overrides it at run time.
set(WATER_SHADER_DIR "${CMAKE_SOURCE_DIR}/shaders" CACHE PATH "Root folder of the GLSL sources")
# Where a chapter finds them when it runs: that folder, or in the browser the copy packaged with
# the chapter (its .data file, in emscripten's file system).
if(EMSCRIPTEN)
    set(WATER_RUN_SHADER_DIR /shaders)
else()
    set(WATER_RUN_SHADER_DIR ${WATER_SHADER_DIR})
endif()

list(APPEND CMAKE_MODULE_PATH ${CMAKE_SOURCE_DIR}/cmake)
include(WaterDependencies)
include(WaterTargets)

add_subdirectory(common)
add_subdirectory(chapters)
if(NOT EMSCRIPTEN)  # the tools and the benchmarks run on the desktop only
    add_subdirectory(tools)
    add_subdirectory(bench)
endif()

if(WATER_BUILD_TESTS AND NOT EMSCRIPTEN)  # the tests run on the desktop's GL
    enable_testing()
    add_subdirectory(tests)
endif()
