#version 330 core
// The labels and plots over the image in the browser build (common/app/ui_web.cpp): an image
// of the target's size, its rows from the top, in display colours with their coverage in
// alpha, mixed in display colours over `under`, a copy of the target, as ImGui mixes them on
// the desktop. The target is sRGB and encodes what it is given (WebGL2 has no switch to turn
// that off): the mix is decoded to linear light for it to give the display colour back.
#include "common/color_space.glsl"

uniform sampler2D overlay;
uniform sampler2D under;
out vec4 fragColor;

void main() {
    ivec2 size = textureSize(overlay, 0);
    ivec2 p = ivec2(gl_FragCoord.xy);
    vec4 label = texelFetch(overlay, ivec2(p.x, size.y - 1 - p.y), 0);
    if (label.a == 0.0) {
        discard;
    }
    vec4 below = texelFetch(under, p, 0);  // decoded by the sampler: linear light
    vec3 display = mix(srgbFromLinear(below.rgb), label.rgb, label.a);
    fragColor = vec4(linearFromSrgb(display), mix(below.a, 1.0, label.a));
}
