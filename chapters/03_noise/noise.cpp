// The four stages of the noise volume, straight from their definitions (noise.hpp).
#include "chapters/03_noise/noise.hpp"

#include <algorithm>
#include <random>
#include <stdexcept>
#include <string>

namespace water {

namespace {

bool isPowerOfTwo(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

void checkAxis(const char* name, int n) {
    if (n < kMinNoiseSize || n > kMaxNoiseSize || !isPowerOfTwo(n)) {
        throw std::invalid_argument(std::string("noise: ") + name + " " + std::to_string(n) +
                                    " is not a power of two in " + std::to_string(kMinNoiseSize) +
                                    ".." + std::to_string(kMaxNoiseSize));
    }
}

NoiseVolume emptyVolume(NoiseSize size) {
    NoiseVolume v;
    v.width = size.width;
    v.height = size.height;
    v.depth = size.depth;
    v.values.resize(volumeTexels(size));
    return v;
}

const float* volumePlane(const NoiseVolume& volume, int z) {
    return volume.values.data() + sliceTexels(volume.size()) * static_cast<std::size_t>(z);
}

// A whole stage, one slice after the other.
template <typename SliceOf>
NoiseVolume stageVolume(const NoiseVolume& random, int zoom, SliceOf sliceOf) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    NoiseVolume out = emptyVolume(random.size());
    for (int z = 0; z < random.depth; ++z) {
        const std::vector<float> slice = sliceOf(random, zoom, z);
        std::copy(slice.begin(), slice.end(),
                  out.values.begin() + static_cast<std::ptrdiff_t>(slice.size()) * z);
    }
    return out;
}

}  // namespace

// Validation
// ----------
void checkNoiseSize(NoiseSize size) {
    checkAxis("width", size.width);
    checkAxis("height", size.height);
    checkAxis("depth", size.depth);
}

void checkNoiseZoom(NoiseSize size, int zoom) {
    checkNoiseSize(size);
    const int limit = std::min({size.width, size.height, size.depth});
    if (zoom < 1 || zoom > limit || !isPowerOfTwo(zoom)) {
        throw std::invalid_argument(
            "noise: zoom " + std::to_string(zoom) +
            " is not a power of two in 1..min(width, height, depth) = " + std::to_string(limit));
    }
}

void checkNoiseSlice(NoiseSize size, int z) {
    if (z < 0 || z >= size.depth) {
        throw std::invalid_argument("noise: slice " + std::to_string(z) + " is outside 0.." +
                                    std::to_string(size.depth - 1));
    }
}

void checkNoiseVolume(const NoiseVolume& volume) {
    const NoiseSize size = volume.size();
    checkNoiseSize(size);
    if (volume.values.size() != volumeTexels(size)) {
        throw std::invalid_argument("noise: volume " + std::to_string(size.width) + "x" +
                                    std::to_string(size.height) + "x" + std::to_string(size.depth) +
                                    " holds " + std::to_string(volume.values.size()) +
                                    " values, expected " + std::to_string(volumeTexels(size)));
    }
}

std::size_t sliceTexels(NoiseSize size) {
    return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
}

std::size_t volumeTexels(NoiseSize size) {
    return sliceTexels(size) * static_cast<std::size_t>(size.depth);
}

// Stage 1: random
// ---------------
NoiseVolume randomVolume(NoiseSize size, std::uint32_t seed) {
    checkNoiseSize(size);
    NoiseVolume r = emptyVolume(size);
    // The storage order, x fastest, then y, then z, is the drawing order.
    std::mt19937 generator(seed);
    for (float& value : r.values) {
        value = unitFromBits(static_cast<std::uint32_t>(generator()));
    }
    return r;
}

// Stage 2: block
// --------------
std::vector<float> blockSlice(NoiseSize size, int zoom, const float* plane) {
    std::vector<float> slice(sliceTexels(size));
    const int w = size.width;
    for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < w; ++x) {
            slice[static_cast<std::size_t>(x + w * y)] =
                plane[static_cast<std::size_t>(x / zoom + w * (y / zoom))];
        }
    }
    return slice;
}

std::vector<float> blockSlice(const NoiseVolume& random, int zoom, int z) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    checkNoiseSlice(random.size(), z);
    return blockSlice(random.size(), zoom, volumePlane(random, z / zoom));
}

// Stage 3: smooth
// ---------------
AxisTap axisTap(int p, int s, int n) {
    const int cells = n / s;
    const int i = p / s;
    return AxisTap{i, i == 0 ? cells - 1 : i - 1,
                   static_cast<float>(p % s) / static_cast<float>(s)};
}

std::vector<float> smoothSlice(NoiseSize size, int zoom, int z, const float* plane,
                               const float* previousPlane) {
    std::vector<float> slice(sliceTexels(size));
    const int w = size.width;
    auto at = [w](const float* p, int x, int y) { return p[static_cast<std::size_t>(x + w * y)]; };
    const AxisTap tz = axisTap(z, zoom, size.depth);
    for (int y = 0; y < size.height; ++y) {
        const AxisTap ty = axisTap(y, zoom, size.height);
        for (int x = 0; x < w; ++x) {
            const AxisTap tx = axisTap(x, zoom, w);
            const float gx = 1.0f - tx.frac, gy = 1.0f - ty.frac, gz = 1.0f - tz.frac;
            float v = 0.0f;
            v += tx.frac * ty.frac * tz.frac * at(plane, tx.i, ty.i);
            v += gx * ty.frac * tz.frac * at(plane, tx.iPrev, ty.i);
            v += tx.frac * gy * tz.frac * at(plane, tx.i, ty.iPrev);
            v += gx * gy * tz.frac * at(plane, tx.iPrev, ty.iPrev);
            v += tx.frac * ty.frac * gz * at(previousPlane, tx.i, ty.i);
            v += gx * ty.frac * gz * at(previousPlane, tx.iPrev, ty.i);
            v += tx.frac * gy * gz * at(previousPlane, tx.i, ty.iPrev);
            v += gx * gy * gz * at(previousPlane, tx.iPrev, ty.iPrev);
            slice[static_cast<std::size_t>(x + w * y)] = v;
        }
    }
    return slice;
}

std::vector<float> smoothSlice(const NoiseVolume& random, int zoom, int z) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    checkNoiseSlice(random.size(), z);
    const AxisTap tz = axisTap(z, zoom, random.depth);
    return smoothSlice(random.size(), zoom, z, volumePlane(random, tz.i),
                       volumePlane(random, tz.iPrev));
}

// Stage 4: turbulence
// -------------------
std::vector<float> turbulenceSlice(const NoiseVolume& random, int zoom, int z) {
    checkNoiseZoom(random.size(), zoom);
    std::vector<float> sum(sliceTexels(random.size()), 0.0f);
    for (int s = zoom; s >= 1; s /= 2) {
        const std::vector<float> level = smoothSlice(random, s, z);
        for (std::size_t i = 0; i < sum.size(); ++i) {
            sum[i] += level[i] * static_cast<float>(s);
        }
    }
    // The weights add up to 2Z - 1, so every value stays below 1.
    for (float& value : sum) {
        value /= 2.0f * static_cast<float>(zoom);
    }
    return sum;
}

NoiseVolume blockVolume(const NoiseVolume& random, int zoom) {
    return stageVolume(random, zoom,
                       [](const NoiseVolume& r, int s, int z) { return blockSlice(r, s, z); });
}

NoiseVolume smoothVolume(const NoiseVolume& random, int zoom) {
    return stageVolume(random, zoom,
                       [](const NoiseVolume& r, int s, int z) { return smoothSlice(r, s, z); });
}

}  // namespace water
