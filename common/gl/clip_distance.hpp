// The switch of gl_ClipDistance[0], the same call on the desktop and in the browser. On the
// desktop it is glEnable(GL_CLIP_DISTANCE0). WebGL2 has no clip distances: there the shader
// loader turns a vertex shader's gl_ClipDistance[0] into an output, and the fragment shader
// discards the fragments where it is negative while the switch is on (glslEs300,
// common/core/shader_source.hpp): the same pixels are kept as where the GPU clips.
#pragma once

namespace water {

void setClipDistance0(bool on);
bool clipDistance0On();

}  // namespace water
