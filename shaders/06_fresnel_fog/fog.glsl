// Fog and absorption: the GLSL twins of chapters/06_fresnel_fog/fog.cpp (tested against
// it in tests/gl/test_parity_fog.cpp). Fog factors are visibilities: 1 = no fog, 0 = all fog, so
// colour = mix(fogColour, colour, factor).

// 1 up to start, 0 from end on, linear in between (a step at start when end <= start).
float linearFog(float distance, float start, float end) {
    if (end <= start) {
        return distance < start ? 1.0 : 0.0;
    }
    return clamp((end - distance) / (end - start), 0.0, 1.0);
}

// exp(-density d)
float expFog(float distance, float density) {
    return exp(-density * distance);
}

// exp(-(density d)^2)
float exp2Fog(float distance, float density) {
    float x = density * distance;
    return exp(-x * x);
}

// The sky's visibility for a unit view direction: smoothstep(0, skyHeight, direction.y).
float skyFog(float directionY, float skyHeight) {
    float t = clamp(directionY / max(skyHeight, 1e-4), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// Pure water's absorption in 1/m at 650, 550, 450 nm (Pope & Fry 1997; see fog.hpp).
vec3 clearWaterAbsorption() {
    return vec3(0.340, 0.0565, 0.00922);
}

// exp(-sigma d) per channel.
vec3 beerLambertTransmittance(vec3 sigma, float distance) {
    return exp(-sigma * distance);
}
