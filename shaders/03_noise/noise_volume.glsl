// The noise volume as the water reads it: x and z across the pool (repeated noise.tiles times),
// the slice as the third coordinate.
#include "03_noise/params.glsl"

uniform sampler3D noiseVolume;
uniform float sliceCoordinate;  // the slice's texture coordinate (chapter 04 on: the time)
uniform float poolWidth;

vec3 volumeCoordinate(vec2 xz) {
    return vec3((xz / poolWidth + 0.5) * noise.tiles, sliceCoordinate);
}
