// Planar water helpers: the GLSL twins of chapters/02_reflection_refraction/water_math.cpp (tested
// in tests/gl/test_parity_water.cpp).

// Signed distance to a clip plane (a, b, c, d): >= 0 on the kept side. Written to
// gl_ClipDistance[0] by every vertex shader that the reflection and refraction passes use.
float clipDistance(vec4 plane, vec3 worldPosition) {
    return dot(plane, vec4(worldPosition, 1.0));
}

// Screen-space texture coordinate of a clip-space position: (0,0) bottom-left, (1,1) top-right.
// Both the reflection and the refraction texture are sampled at it.
vec2 projectedTexCoord(vec4 clipPosition) {
    return clipPosition.xy / clipPosition.w * 0.5 + 0.5;
}
