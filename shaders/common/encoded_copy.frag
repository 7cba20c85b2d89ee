#version 330 core
// The bytes of an sRGB picture, written into a target that does not encode (the browser build's
// copy, common/gl/encoded_copy.hpp): the sampler decodes each stored byte to linear light, and
// encoding it again gives the byte back.
#include "common/color_space.glsl"

uniform sampler2D picture;
out vec4 fragColor;

void main() {
    vec4 stored = texelFetch(picture, ivec2(gl_FragCoord.xy), 0);
    fragColor = vec4(srgbFromLinear(stored.rgb), stored.a);
}
