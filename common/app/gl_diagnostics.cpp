#include "common/app/gl_diagnostics.hpp"

#include "common/gl/gl.hpp"

#include <iostream>

namespace water {
namespace {

#ifndef __EMSCRIPTEN__
void GLAPIENTRY onDebugMessage(GLenum source, GLenum type, GLuint /*id*/, GLenum severity,
                               GLsizei /*length*/, const GLchar* message, const void* user) {
    auto* diagnostics = static_cast<GlDiagnostics*>(const_cast<void*>(user));
    if (source == GL_DEBUG_SOURCE_SHADER_COMPILER) {
        return;  // compile errors are reported by the shader loader, with file and line
    }
    if (type == GL_DEBUG_TYPE_ERROR) {
        if (diagnostics->errors++ == 0) {
            diagnostics->first = std::string("OpenGL error: ") + message;
        }
        std::cerr << "OpenGL error: " << message << "\n";
    } else if (severity == GL_DEBUG_SEVERITY_HIGH) {
        std::cerr << "OpenGL: " << message << "\n";
    }
}
#endif

const char* errorName(GLenum error) {
    switch (error) {
        case GL_INVALID_ENUM:
            return "GL_INVALID_ENUM";
        case GL_INVALID_VALUE:
            return "GL_INVALID_VALUE";
        case GL_INVALID_OPERATION:
            return "GL_INVALID_OPERATION";
        case GL_INVALID_FRAMEBUFFER_OPERATION:
            return "GL_INVALID_FRAMEBUFFER_OPERATION";
        case GL_OUT_OF_MEMORY:
            return "GL_OUT_OF_MEMORY";
        default:
            return "unknown OpenGL error";
    }
}

}  // namespace

void enableDebugOutput(GlDiagnostics& diagnostics) {
#ifdef __EMSCRIPTEN__
    // WebGL2 has no debug output: the errors are read each frame (checkGlErrors), and the
    // browser's console shows its own warnings.
    (void)diagnostics;
#else
    if (GLAD_GL_KHR_debug) {
        glEnable(GL_DEBUG_OUTPUT);
        glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageCallback(onDebugMessage, &diagnostics);
    }
#endif
}

void checkGlErrors(GlDiagnostics& diagnostics, long frame) {
    for (GLenum error = glGetError(); error != GL_NO_ERROR; error = glGetError()) {
        if (diagnostics.errors++ == 0) {
            diagnostics.first =
                std::string(errorName(error)) + " in frame " + std::to_string(frame);
        }
    }
}

}  // namespace water
