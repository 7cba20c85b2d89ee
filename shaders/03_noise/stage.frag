#version 330 core
// One of the four stage panels. Random, block and smooth come as 2D slices made on the CPU;
// the turbulence panel samples the 3D texture itself, as the water shader does.
#include "common/color_space.glsl"
in vec2 uv;

// Which kind of panel is compiled in (PANEL_VOLUME, a define from the C++), so that each panel
// pays for its own fetch only.
#ifndef PANEL_VOLUME
#define PANEL_VOLUME 0  // 0: random, block or smooth (a 2D slice); 1: the turbulence volume
#endif
uniform sampler2D sliceImage;
uniform sampler3D noiseVolume;
uniform float sliceCoordinate;  // the slice's z as a texture coordinate (texel centre)
uniform vec2 sizeInPixels;

out vec4 fragColor;

void main() {
    vec2 pixel = uv * sizeInPixels;
    if (min(pixel.x, pixel.y) < 1.0 || min(sizeInPixels.x - pixel.x, sizeInPixels.y - pixel.y) < 1.0) {
        fragColor = vec4(1.0);  // frame
        return;
    }
    // Texture row 0 is y = 0 of the volume: show it at the top, as the slice images in the docs.
    vec2 st = vec2(uv.x, 1.0 - uv.y);
#if PANEL_VOLUME
    float value = texture(noiseVolume, vec3(st, sliceCoordinate)).r;
#else
    float value = texture(sliceImage, st).r;
#endif
    // The value as a grey of the display (decoded: the frame's encoding gives it back).
    fragColor = vec4(linearFromSrgb(vec3(value)), 1.0);
}
