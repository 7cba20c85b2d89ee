# The browser build's dependencies (emcc, the `web` preset): GLFW and WebGL2 come with
# emscripten, GLM and stb are Debian's headers. No glad (WebGL2's functions are linked in), no
# ImGui (Debian ships no ImGui sources to compile with emcc), no threads.

function(water_require_header path package what)
    if(NOT EXISTS ${path})
        message(FATAL_ERROR
            "${what} was not found (${path}). Install it with:  sudo apt-get install ${package}")
    endif()
endfunction()

# GLM: only its own folder on the include path. All of /usr/include would put the system's
# libc headers before emscripten's; a folder holding one link to /usr/include/glm does not.
set(WATER_GLM_DIR /usr/include/glm CACHE PATH "Debian's GLM headers (libglm-dev)")
water_require_header(${WATER_GLM_DIR}/glm.hpp libglm-dev "GLM")
set(_glm_include ${CMAKE_BINARY_DIR}/web-include)
file(MAKE_DIRECTORY ${_glm_include})
file(CREATE_LINK ${WATER_GLM_DIR} ${_glm_include}/glm SYMBOLIC)
add_library(glm::glm INTERFACE IMPORTED)
target_include_directories(glm::glm SYSTEM INTERFACE ${_glm_include})

# stb: /usr/include/stb holds stb's headers only. Debian's libstb is built for the host, so the
# browser build compiles the two parts it uses (common/core/stb_web.c).
set(WATER_STB_DIR /usr/include/stb CACHE PATH "Debian's stb headers (libstb-dev)")
water_require_header(${WATER_STB_DIR}/stb_image.h libstb-dev "stb")
add_library(water_stb_web STATIC ${PROJECT_SOURCE_DIR}/common/core/stb_web.c)
target_include_directories(water_stb_web SYSTEM PUBLIC ${WATER_STB_DIR})
add_library(PkgConfig::STB ALIAS water_stb_web)

# Exceptions are how the code reports errors (a bad --set, a shader that fails): emcc turns
# their catching off unless every object and the link ask for it.
add_library(water_web_exceptions INTERFACE)
target_compile_options(water_web_exceptions INTERFACE -fexceptions)
target_link_options(water_web_exceptions INTERFACE -fexceptions)
target_link_libraries(water_stb_web PUBLIC water_web_exceptions)

# Threads: emscripten's libc without -pthread, whose pthread_create refuses; the code that uses
# threads runs on the calling thread when it gets none (chapters/03_noise/noise_threads.cpp).
find_package(Threads REQUIRED)

# emcc links with node scripts that need Debian's node modules; a node that is not Debian's
# own does not look for them in /usr/share/nodejs.
set(WATER_NODE_PATH /usr/share/nodejs CACHE PATH "Debian's node modules, for emcc's link step")
set(WATER_WEB_LINKER_LAUNCHER ${CMAKE_COMMAND} -E env NODE_PATH=${WATER_NODE_PATH})

# The layers' window and GL: emscripten's GLFW on a canvas, WebGL2 (OpenGL ES 3.0).
add_library(water_gl_platform INTERFACE)
target_link_libraries(water_gl_platform INTERFACE water_web_exceptions)
target_link_options(water_gl_platform INTERFACE -sMIN_WEBGL_VERSION=2 -sMAX_WEBGL_VERSION=2)
add_library(water_window_platform INTERFACE)
target_link_options(water_window_platform INTERFACE -sUSE_GLFW=3)
