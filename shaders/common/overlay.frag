#version 330 core
// The labels over the image in the browser build (common/app/ui_web.cpp): an image of the
// target's size, its rows from the top, in display colours with their coverage in alpha. The
// browser's target encodes what it is given (an sRGB target always does in WebGL2): the colours
// are decoded first, and the blend mixes them in linear light.
#include "common/color_space.glsl"

uniform sampler2D overlay;
out vec4 fragColor;

void main() {
    ivec2 size = textureSize(overlay, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 label = texelFetch(overlay, ivec2(p.x, size.y - 1 - p.y), 0);
    if (label.a == 0.0) {
        discard;
    }
    fragColor = vec4(linearFromSrgb(label.rgb), label.a);
}
