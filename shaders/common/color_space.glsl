// The GLSL twin of common/core/color_space.cpp (tested against it in
// tests/gl/test_parity_color_space.cpp). Shaders compute linear light and the frame is encoded
// as it is stored (common/app/frame_target.hpp). A value meant for the display as it is - a
// debug view, a data panel - is first decoded, so that the encoding gives it back.
vec3 linearFromSrgb(vec3 display) {
    vec3 v = clamp(display, 0.0, 1.0);
    return mix(pow((v + 0.055) / 1.055, vec3(2.4)), v / 12.92, lessThanEqual(v, vec3(0.04045)));
}

vec3 srgbFromLinear(vec3 linear) {
    vec3 v = clamp(linear, 0.0, 1.0);
    return mix(1.055 * pow(v, vec3(1.0 / 2.4)) - 0.055, v * 12.92, lessThanEqual(v, vec3(0.0031308)));
}
