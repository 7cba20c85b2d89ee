#include "common/gl/clip_distance.hpp"

#include "common/core/shader_source.hpp"
#include "common/gl/gl.hpp"

namespace water {

#ifdef __EMSCRIPTEN__
namespace {

// The browser's switch, where GL has none: state of the one GL context, as GL's own would be.
bool& clipping() {
    static bool on = false;
    return on;
}

}  // namespace

void setClipDistance0(bool on) {
    clipping() = on;
    // The program in use sees it now; Program::use() gives it to the next one.
    GLint program = 0;
    glGetIntegerv(GL_CURRENT_PROGRAM, &program);
    if (program != 0) {
        glUniform1i(glGetUniformLocation(static_cast<GLuint>(program), kClipDistanceSwitch),
                    on ? 1 : 0);
    }
}

bool clipDistance0On() {
    return clipping();
}
#else
void setClipDistance0(bool on) {
    if (on) {
        glEnable(GL_CLIP_DISTANCE0);
    } else {
        glDisable(GL_CLIP_DISTANCE0);
    }
}

bool clipDistance0On() {
    return glIsEnabled(GL_CLIP_DISTANCE0) == GL_TRUE;
}
#endif

}  // namespace water
