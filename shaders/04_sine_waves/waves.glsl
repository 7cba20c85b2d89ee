// Sine-wave superposition: the GLSL twins of chapters/04_sine_waves/waves.cpp, and the exact
// normal that chapter 05 compares its estimates with (analyticWaveNormal, twin of
// chapters/05_wave_normals/height_normals.cpp; tested in tests/gl/test_parity_waves.cpp).
// Uniform-free: the caller passes the waves, e.g. from `uniform Wave waves[kMaxWaves]`.
//
//   W(x, z, t) = A * (sin(u) + b)^p,   u = phi*t - omega*(cos(theta)*x + sin(theta)*z) + c
//
// x, z in the course paper's units (pool metres times the scale), t in seconds; crests travel along
// theta. p is an integer >= 1: the power is repeated multiplication, defined for a negative base.

const int kMaxWaves = 8;

struct Wave {
    float amplitude;         // A
    float directionDegrees;  // theta
    float spatialFrequency;  // omega
    float timeFrequency;     // phi
    float phase;             // c
    float bias;              // b
    int exponent;            // p >= 1
};

float wavePhase(Wave w, vec2 xz, float t) {
    float theta = radians(w.directionDegrees);
    return w.timeFrequency * t - w.spatialFrequency * dot(vec2(cos(theta), sin(theta)), xz) +
           w.phase;
}

// y^p for an integer p >= 0.
float integerPower(float y, int p) {
    float r = 1.0;
    for (int e = 0; e < p; ++e) {
        r *= y;
    }
    return r;
}

float waveHeight(Wave w, vec2 xz, float t) {
    return w.amplitude * integerPower(sin(wavePhase(w, xz, t)) + w.bias, w.exponent);
}

// The first `count` waves (at most kMaxWaves).
float waveSum(Wave waves[kMaxWaves], int count, vec2 xz, float t) {
    float sum = 0.0;
    for (int i = 0; i < min(count, kMaxWaves); ++i) {
        sum += waveHeight(waves[i], xz, t);
    }
    return sum;
}

// The exact upward normal of y = heightScale * waveSum(waves, scale * xz, t), world xz in
// metres: (-dh/dx, 1, -dh/dz) normalised, with dW/du = A*p*(sin u + b)^(p-1)*cos u and
// du/d(x, z) = -omega*scale*(cos theta, sin theta).
vec3 analyticWaveNormal(Wave waves[kMaxWaves], int count, vec2 xz, float t, float heightScale,
                        float scale) {
    vec2 slope = vec2(0.0);
    for (int i = 0; i < min(count, kMaxWaves); ++i) {
        Wave w = waves[i];
        float theta = radians(w.directionDegrees);
        vec2 k = w.spatialFrequency * scale * vec2(cos(theta), sin(theta));
        float u = w.timeFrequency * t - dot(k, xz) + w.phase;
        float dWdu = w.amplitude * float(w.exponent) *
                     integerPower(sin(u) + w.bias, w.exponent - 1) * cos(u);
        slope -= dWdu * k;
    }
    return normalize(vec3(-heightScale * slope.x, 1.0, -heightScale * slope.y));
}
