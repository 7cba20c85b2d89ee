#version 330 core
// The height volume at the current time, one texel per volume texel: the map pass of
// OpticalWater (chapters/06_fresnel_fog/optical_water.cpp). Each fragment reads the volume at
// its texel's centre, where the
// linear filter blends only the two time slices around t, so that sampling this map bilinearly
// anywhere gives exactly what sampling the volume trilinearly at t gives - at the cost of a 2D
// fetch instead of a 3D one, in every pixel that reads the heights afterwards.
uniform sampler3D heightVolume;
uniform float sliceCoordinate;
uniform vec2 mapSize;
out vec4 height;

void main() {
    vec2 st = gl_FragCoord.xy / mapSize;  // texel centres: (i + 0.5) / W
    height = vec4(texture(heightVolume, vec3(st, sliceCoordinate)).r);
}
