// The noise on the water (noise.onWater): the water's colour brightened and darkened by the
// volume's value at this point, 0.5 leaving it as it was.
#include "03_noise/params.glsl"

vec3 noiseOnWater(vec3 color, float value) {
    return color * (1.0 + noise.onWater * (value - 0.5) * 2.0);
}

// The volume's value at pool (x, z): a step of the water (03_noise/water.frag) that the chapters
// after this one change (chapter 04: the height volume).
float surfaceValue(vec2 xz);
