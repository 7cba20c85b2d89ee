// The one place that includes the OpenGL API: the glad 2 loader (generated at configure time)
// on the desktop, OpenGL ES 3.0 (WebGL2, linked in by emscripten) in the browser.
#pragma once

#ifdef __EMSCRIPTEN__
#include <GLES3/gl3.h>
#else
#include <glad/gl.h>
#endif
