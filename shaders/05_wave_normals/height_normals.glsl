// Normals from a height volume, in world space with y up: the GLSL twins of the volume
// functions in chapters/05_wave_normals/height_normals.cpp (tested in
// tests/gl/test_parity_height_normals.cpp).
//
// The volume (GL_LINEAR, GL_REPEAT) spans the pool once: world (x, z) maps to texture
// (s, t) = (x, z)/poolWidth + 0.5, r is the slice coordinate (time), and the world height is
// heightScale * (value - mean). Steps are given in texels and become world steps per axis.

struct HeightVolume {
    float poolWidth;    // metres
    float heightScale;  // metres per unit of the volume's value
    float mean;         // the volume's mean value: heights centre on the water plane
    float slice;        // r
};

float volumeHeight(sampler3D volume, HeightVolume field, vec2 xz) {
    vec3 str = vec3(xz / field.poolWidth + 0.5, field.slice);
    return field.heightScale * (texture(volume, str).r - field.mean);
}

vec2 volumeWorldStep(sampler3D volume, HeightVolume field, float stepTexels) {
    return stepTexels * field.poolWidth / vec2(textureSize(volume, 0).xy);
}

// The course paper's three points around the point: A = (x, z+ez), B = (x-ex, z-ez),
// C = (x+ex, z-ez); N = normalize(cross(A - B, C - B)), which points up. First order.
vec3 volumeThreePointNormal(sampler3D volume, HeightVolume field, vec2 xz, float stepTexels) {
    vec2 e = volumeWorldStep(volume, field, stepTexels);
    float hA = volumeHeight(volume, field, xz + vec2(0.0, e.y));
    float hB = volumeHeight(volume, field, xz - e);
    float hC = volumeHeight(volume, field, xz + vec2(e.x, -e.y));
    vec3 toA = vec3(e.x, hA - hB, 2.0 * e.y);
    vec3 toC = vec3(2.0 * e.x, hC - hB, 0.0);
    return normalize(cross(toA, toC));
}

// Forward differences: T = (ex, h(x+ex, z) - h, 0), B = (0, h(x, z+ez) - h, ez),
// N = normalize(cross(B, T)), which points up. First order; centred half a step further on.
vec3 volumeForwardNormal(sampler3D volume, HeightVolume field, vec2 xz, float stepTexels) {
    vec2 e = volumeWorldStep(volume, field, stepTexels);
    float h0 = volumeHeight(volume, field, xz);
    vec3 tangent = vec3(e.x, volumeHeight(volume, field, xz + vec2(e.x, 0.0)) - h0, 0.0);
    vec3 bitangent = vec3(0.0, volumeHeight(volume, field, xz + vec2(0.0, e.y)) - h0, e.y);
    return normalize(cross(bitangent, tangent));
}

// Central differences, four taps: second order, centred on the point.
vec3 volumeCentralNormal(sampler3D volume, HeightVolume field, vec2 xz, float stepTexels) {
    vec2 e = volumeWorldStep(volume, field, stepTexels);
    float slopeX = (volumeHeight(volume, field, xz + vec2(e.x, 0.0)) -
                    volumeHeight(volume, field, xz - vec2(e.x, 0.0))) / (2.0 * e.x);
    float slopeZ = (volumeHeight(volume, field, xz + vec2(0.0, e.y)) -
                    volumeHeight(volume, field, xz - vec2(0.0, e.y))) / (2.0 * e.y);
    return normalize(vec3(-slopeX, 1.0, -slopeZ));
}
