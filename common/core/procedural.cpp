#include "common/core/procedural.hpp"

#include "common/core/background.hpp"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <future>
#include <stdexcept>

namespace water {

namespace {

// Index of channel 0 of pixel (x, y).
std::size_t pixelOffset(const Image& image, int x, int y) {
    return (static_cast<std::size_t>(y) * static_cast<std::size_t>(image.width) +
            static_cast<std::size_t>(x)) *
           static_cast<std::size_t>(image.channels);
}

float smoothstepf(float edge0, float edge1, float x) {
    const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
    return t * t * (3.0f - 2.0f * t);
}

// Integer hash (xorshift-multiply mixing) of a 2D lattice point -> [0, 1).
float hash2(int x, int y, std::uint32_t seed) {
    std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u;
    h ^= static_cast<std::uint32_t>(y) * 0xd8163841u;
    h ^= seed * 0xcb1ab31fu + 0x9e3779b9u;
    h ^= h >> 16;
    h *= 0x7feb352du;
    h ^= h >> 15;
    h *= 0x846ca68bu;
    h ^= h >> 16;
    return static_cast<float>(h >> 8) * (1.0f / 16777216.0f);
}

// floor() for values well inside the int range; std::floor is often a
// library call on baseline x86-64, and this is the inner loop of the clouds.
int fastFloor(float x) {
    const int i = static_cast<int>(x);
    return (x < static_cast<float>(i)) ? i - 1 : i;
}

// Bilinearly interpolated lattice noise with a smooth (C1) fade, in [0, 1).
float valueNoise(glm::vec2 p, std::uint32_t seed) {
    const int ix = fastFloor(p.x);
    const int iy = fastFloor(p.y);
    float u = p.x - static_cast<float>(ix);
    float v = p.y - static_cast<float>(iy);
    u = u * u * (3.0f - 2.0f * u);
    v = v * v * (3.0f - 2.0f * v);
    const float a = hash2(ix, iy, seed);
    const float b = hash2(ix + 1, iy, seed);
    const float c = hash2(ix, iy + 1, seed);
    const float d = hash2(ix + 1, iy + 1, seed);
    return (a + (b - a) * u) + ((c + (d - c) * u) - (a + (b - a) * u)) * v;
}

// Fractal sum of 5 octaves, normalised back to [0, 1).
float fbm(glm::vec2 p, std::uint32_t seed) {
    float sum = 0.0f;
    float amplitude = 0.5f;
    float total = 0.0f;
    for (std::uint32_t octave = 0; octave < 5; ++octave) {
        sum += amplitude * valueNoise(p, seed + octave * 101u);
        total += amplitude;
        // Double the frequency and shift, so lattice lines of the octaves do
        // not line up.
        p = p * 2.0f + glm::vec2(17.31f, 9.17f);
        amplitude *= 0.5f;
    }
    return sum / total;
}

float compressHighlight(float c) {
    constexpr float knee = 0.8f;
    if (c <= knee) {
        return std::max(c, 0.0f);
    }
    return knee + (1.0f - knee) * (1.0f - std::exp(-(c - knee) / (1.0f - knee)));
}

std::uint8_t toByte(float c) {
    // Round to nearest; the clamp keeps the sum in [0.5, 255.5).
    return static_cast<std::uint8_t>(std::clamp(c, 0.0f, 1.0f) * 255.0f + 0.5f);
}

// Parameters derived once per image rather than once per pixel.
struct SkySetup {
    const SkyParams* params;
    glm::vec3 sun;
    float cosDiscInner;
    float cosDiscOuter;
};

SkySetup prepareSky(const SkyParams& params, glm::vec3 sunDirection) {
    const float length = glm::length(sunDirection);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        throw std::invalid_argument("sky: sun direction must be non-zero and finite");
    }
    SkySetup setup;
    setup.params = &params;
    setup.sun = sunDirection / length;
    setup.cosDiscInner = std::cos(params.sunAngularRadius);
    setup.cosDiscOuter =
        std::cos(params.sunAngularRadius + std::max(params.sunEdgeSoftness, 1e-5f));
    return setup;
}

// d must be unit length.
glm::vec3 skyColorUnit(glm::vec3 d, const SkySetup& setup) {
    const SkyParams& p = *setup.params;
    const float y = d.y;

    // Base gradient; below the horizon fade into the ground colour.
    glm::vec3 color;
    float aboveHorizon = 1.0f;  // 1 in the sky, 0 on the ground
    if (y >= 0.0f) {
        // sqrt is much cheaper than pow for the default exponent.
        const float t = p.gradientExponent == 0.5f ? std::sqrt(y) : std::pow(y, p.gradientExponent);
        color = glm::mix(p.horizonColor, p.zenithColor, t);
    } else {
        const float g = p.groundBlend > 0.0f ? smoothstepf(0.0f, p.groundBlend, -y) : 1.0f;
        color = glm::mix(p.horizonColor, p.groundColor, g);
        aboveHorizon = 1.0f - g;
    }

    // Halo: a tight glow plus a faint broad one.
    const float cosSun = glm::dot(d, setup.sun);
    float glow = 0.0f;
    if (p.glowStrength > 0.0f) {
        const float x = p.glowSharpness * (cosSun - 1.0f);  // <= 0
        // exp(x) for the tight term is below 1e-7 once x < -16: skip it there.
        glow = p.glowStrength * ((x > -16.0f ? std::exp(x) : 0.0f) + 0.25f * std::exp(0.1f * x));
        color += p.sunColor * (glow * aboveHorizon);
    }

    // Clouds on a virtual plane at height 1 above the viewer, fading out
    // towards the horizon where the projection stretches them.
    float density = 0.0f;
    if (p.cloudCover > 0.0f && y > 0.02f) {
        const glm::vec2 planePos = glm::vec2(d.x, d.z) * (p.cloudScale / (y + 0.1f));
        const float n = fbm(planePos, p.seed);
        const float threshold = 0.95f - 0.75f * std::clamp(p.cloudCover, 0.0f, 1.0f);
        density = smoothstepf(threshold, threshold + 0.25f, n) * smoothstepf(0.02f, 0.25f, y);
        const glm::vec3 lit = p.cloudColor * (1.0f - 0.2f * density) + p.sunColor * (0.6f * glow);
        color = glm::mix(color, lit, density);
    }

    // Sun disc, hidden by the ground and dimmed (not hidden) by clouds.
    if (cosSun > setup.cosDiscOuter && y > -0.002f) {
        const float disc = smoothstepf(setup.cosDiscOuter, setup.cosDiscInner, cosSun) *
                           smoothstepf(-0.002f, 0.002f, y);
        color += p.sunColor * (p.sunIntensity * disc * (1.0f - 0.7f * density));
    }

    return glm::vec3(compressHighlight(color.r), compressHighlight(color.g),
                     compressHighlight(color.b));
}

void requireAtLeast(int value, int minimum, const char* what) {
    if (value < minimum) {
        throw std::invalid_argument(what);
    }
}

}  // namespace

glm::vec3 cubeMapDirection(int face, float s, float t) {
    switch (face) {
        case 0:
            return {1.0f, -t, -s};
        case 1:
            return {-1.0f, -t, s};
        case 2:
            return {s, 1.0f, t};
        case 3:
            return {s, -1.0f, -t};
        case 4:
            return {s, -t, 1.0f};
        case 5:
            return {-s, -t, -1.0f};
        default:
            throw std::invalid_argument("cubeMapDirection: face must be in 0..5");
    }
}

glm::vec3 cubeMapTexelDirection(int face, int x, int y, int faceSize) {
    const float size = static_cast<float>(faceSize);
    const float s = 2.0f * (static_cast<float>(x) + 0.5f) / size - 1.0f;
    const float t = 2.0f * (static_cast<float>(y) + 0.5f) / size - 1.0f;
    return cubeMapDirection(face, s, t);
}

glm::vec3 skyColor(glm::vec3 direction, const SkyParams& params) {
    const float length = glm::length(direction);
    if (!(length > 0.0f) || !std::isfinite(length)) {
        throw std::invalid_argument("skyColor: direction must be non-zero and finite");
    }
    return skyColorUnit(direction / length, prepareSky(params, params.sunDirection));
}

std::array<Image, 6> makeSkyCubeMap(int faceSize, glm::vec3 sunDirection, const SkyParams& params) {
    requireAtLeast(faceSize, 1, "makeSkyCubeMap: faceSize must be at least 1");
    const SkySetup setup = prepareSky(params, sunDirection);

    auto makeFace = [&setup, faceSize](int face) {
        Image image{faceSize, faceSize, 3, {}};
        image.pixels.resize(static_cast<std::size_t>(faceSize) *
                            static_cast<std::size_t>(faceSize) * 3);
        for (int y = 0; y < faceSize; ++y) {
            for (int x = 0; x < faceSize; ++x) {
                const glm::vec3 d = glm::normalize(cubeMapTexelDirection(face, x, y, faceSize));
                const glm::vec3 c = skyColorUnit(d, setup);
                const std::size_t o = pixelOffset(image, x, y);
                image.pixels[o] = toByte(c.r);
                image.pixels[o + 1] = toByte(c.g);
                image.pixels[o + 2] = toByte(c.b);
            }
        }
        return image;
    };
    // The faces share nothing but `setup`: half of them on a second thread halves the wait
    // at start-up (about 25 ms of work for 256 x 256 faces).
    std::future<std::array<Image, 3>> second = inBackground([&makeFace] {
        return std::array<Image, 3>{makeFace(3), makeFace(4), makeFace(5)};
    });
    std::array<Image, 6> faces{makeFace(0), makeFace(1), makeFace(2)};
    std::array<Image, 3> rest = second.get();
    std::move(rest.begin(), rest.end(), faces.begin() + 3);
    return faces;
}

namespace {

// Integral from 0 to u of the periodic grout indicator (1 where the distance
// of frac(u) to the nearest integer is below g / 2).
float groutIntegral(float u, float g) {
    const float cell = std::floor(u);
    const float f = u - cell;
    const float half = 0.5f * g;
    return cell * g + std::min(f, half) + std::max(0.0f, f - (1.0f - half));
}

// Fraction of the interval [u0, u1] covered by grout.
float groutCoverage(float u0, float u1, float g) {
    return (groutIntegral(u1, g) - groutIntegral(u0, g)) / (u1 - u0);
}

}  // namespace

Image makeTileTexture(int size, int tilesPerSide, glm::vec3 tileColor, glm::vec3 groutColor,
                      float groutWidth) {
    requireAtLeast(size, 1, "makeTileTexture: size must be at least 1");
    requireAtLeast(tilesPerSide, 1, "makeTileTexture: tilesPerSide must be at least 1");
    if (tilesPerSide > size) {
        throw std::invalid_argument("makeTileTexture: more tiles than pixels");
    }
    if (!(groutWidth >= 0.0f && groutWidth < 1.0f)) {
        throw std::invalid_argument("makeTileTexture: groutWidth must be in [0, 1)");
    }

    Image image;
    image.width = size;
    image.height = size;
    image.channels = 3;
    image.pixels.resize(static_cast<std::size_t>(size) * static_cast<std::size_t>(size) * 3);

    const float tilesPerPixel = static_cast<float>(tilesPerSide) / static_cast<float>(size);
    const float half = 0.5f * groutWidth;
    constexpr float bevelWidth = 0.08f;      // in tile units
    constexpr float bevelDarkening = 0.12f;  // at the very edge of a tile

    // Per-axis grout coverage and distance (tile units) from the pixel
    // centre to the nearest grout edge, negative inside the grout.
    std::vector<float> coverage(static_cast<std::size_t>(size));
    std::vector<float> edgeDistance(static_cast<std::size_t>(size));
    std::vector<int> tileIndex(static_cast<std::size_t>(size));
    for (int i = 0; i < size; ++i) {
        const auto k = static_cast<std::size_t>(i);
        const float u0 = static_cast<float>(i) * tilesPerPixel;
        const float u1 = static_cast<float>(i + 1) * tilesPerPixel;
        coverage[k] = groutCoverage(u0, u1, groutWidth);
        const float centre = 0.5f * (u0 + u1);
        const float f = centre - std::floor(centre);
        edgeDistance[k] = std::min(f - half, (1.0f - half) - f);
        tileIndex[k] = std::min(static_cast<int>(std::floor(centre)), tilesPerSide - 1);
    }

    for (int y = 0; y < size; ++y) {
        const auto ky = static_cast<std::size_t>(y);
        for (int x = 0; x < size; ++x) {
            const auto kx = static_cast<std::size_t>(x);
            const int tx = tileIndex[kx];
            const int ty = tileIndex[ky];
            // Slight per-tile variation: brightness +-6 %, per channel +-2 %.
            const float brightness = 1.0f + 0.12f * (hash2(tx, ty, 7u) - 0.5f);
            const glm::vec3 tint(0.04f * (hash2(tx, ty, 11u) - 0.5f),
                                 0.04f * (hash2(tx, ty, 13u) - 0.5f),
                                 0.04f * (hash2(tx, ty, 17u) - 0.5f));
            const float distance = std::min(edgeDistance[kx], edgeDistance[ky]);
            const float bevel =
                1.0f - bevelDarkening * (1.0f - smoothstepf(0.0f, bevelWidth, distance));
            const glm::vec3 tile = tileColor * (glm::vec3(brightness) + tint) * bevel;

            const float mask = 1.0f - (1.0f - coverage[kx]) * (1.0f - coverage[ky]);
            const glm::vec3 c = glm::mix(tile, groutColor, mask);
            const std::size_t o = pixelOffset(image, x, y);
            image.pixels[o] = toByte(c.r);
            image.pixels[o + 1] = toByte(c.g);
            image.pixels[o + 2] = toByte(c.b);
        }
    }
    return image;
}

}  // namespace water
