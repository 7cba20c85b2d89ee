// The fast path, one z slice at a time: the random stage drawn in blocks from saved generator
// states, and the turbulence with its work shared between texels (see fast_noise.hpp).
#include "chapters/03_noise/fast_noise.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace water {

// Stage 1: the Mersenne Twister in blocks
// ---------------------------------------
Mt19937Blocks::Mt19937Blocks(std::uint32_t seed) {
    state_[0] = seed;
    for (std::uint32_t i = 1; i < kN; ++i) {
        state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + i;
    }
}

void Mt19937Blocks::fillUnitFloats(float* out, std::size_t count) {
    while (count > 0) {
        if (next_ == kN) {
            twist();
            next_ = 0;
        }
        const std::size_t n = std::min<std::size_t>(count, kN - next_);
        const std::uint32_t* state = state_ + next_;
        for (std::size_t i = 0; i < n; ++i) {  // the tempering
            std::uint32_t y = state[i];
            y ^= y >> 11;
            y ^= (y << 7) & 0x9d2c5680u;
            y ^= (y << 15) & 0xefc60000u;
            y ^= y >> 18;
            out[i] = unitFromBits(y);
        }
        out += n;
        count -= n;
        next_ += static_cast<std::uint32_t>(n);
    }
}

void Mt19937Blocks::discard(std::size_t count) {
    const std::size_t restOfBlock = std::min<std::size_t>(count, kN - next_);
    next_ += static_cast<std::uint32_t>(restOfBlock);
    count -= restOfBlock;
    for (; count >= kN; count -= kN) {
        twist();  // a whole block skipped: next_ stays kN
    }
    if (count > 0) {
        twist();
        next_ = static_cast<std::uint32_t>(count);
    }
}

void Mt19937Blocks::twist() {
    auto mix = [](std::uint32_t upper, std::uint32_t lower, std::uint32_t far) {
        const std::uint32_t y = (upper & 0x80000000u) | (lower & 0x7fffffffu);
        return far ^ (y >> 1) ^ ((0u - (y & 1u)) & 0x9908b0dfu);
    };
    for (std::uint32_t i = 0; i < kN - kM; ++i) {
        state_[i] = mix(state_[i], state_[i + 1], state_[i + kM]);
    }
    for (std::uint32_t i = kN - kM; i < kN - 1; ++i) {
        state_[i] = mix(state_[i], state_[i + 1], state_[i + kM - kN]);
    }
    state_[kN - 1] = mix(state_[kN - 1], state_[0], state_[kM - 1]);
}

// Stage 1: the lattice as saved generator states
// ----------------------------------------------
RandomLattice::RandomLattice(NoiseSize size, std::uint32_t seed) : size_(size), seed_(seed) {
    checkNoiseSize(size);
    sliceStarts_.reserve(static_cast<std::size_t>(size.depth));
    Mt19937Blocks generator(seed);
    for (int z = 0; z < size.depth; ++z) {
        sliceStarts_.push_back(generator);
        generator.discard(sliceTexels(size));
    }
}

void RandomLattice::draw(int z, int columns, int rows, float* out) const {
    checkNoiseSlice(size_, z);
    if (columns < 0 || columns > size_.width || rows < 0 || rows > size_.height) {
        throw std::invalid_argument("noise: " + std::to_string(columns) + " x " +
                                    std::to_string(rows) + " values is outside " +
                                    std::to_string(size_.width) + " x " +
                                    std::to_string(size_.height));
    }
    Mt19937Blocks generator = sliceStarts_[static_cast<std::size_t>(z)];
    const auto skipped = static_cast<std::size_t>(size_.width - columns);
    for (int y = 0; y < rows; ++y) {
        generator.fillUnitFloats(out, static_cast<std::size_t>(columns));
        generator.discard(skipped);
        out += columns;
    }
}

std::vector<float> RandomLattice::slice(int z) const {
    std::vector<float> values(sliceTexels(size_));
    draw(z, size_.width, size_.height, values.data());
    return values;
}

// Stages 2 and 3 from the lattice: only rows y < H/s of the planes they read are drawn.
std::vector<float> blockSlice(const RandomLattice& random, int zoom, int z) {
    const NoiseSize size = random.size();
    checkNoiseZoom(size, zoom);
    checkNoiseSlice(size, z);
    std::vector<float> plane(sliceTexels(size));
    random.draw(z / zoom, size.width, size.height / zoom, plane.data());
    return blockSlice(size, zoom, plane.data());
}

std::vector<float> smoothSlice(const RandomLattice& random, int zoom, int z) {
    const NoiseSize size = random.size();
    checkNoiseZoom(size, zoom);
    checkNoiseSlice(size, z);
    const AxisTap tz = axisTap(z, zoom, size.depth);
    std::vector<float> plane(sliceTexels(size)), previousPlane(sliceTexels(size));
    random.draw(tz.i, size.width, size.height / zoom, plane.data());
    random.draw(tz.iPrev, size.width, size.height / zoom, previousPlane.data());
    return smoothSlice(size, zoom, z, plane.data(), previousPlane.data());
}

// Stage 4: the turbulence, one slice at a time
// --------------------------------------------
// The per-texel formula costs eight lattice reads per texel per level. Here the work is shared:
//
// * z, then y (per level): for output slice z, the level's lattice planes k and k-1 are blended
//   once into one plane of lx * ly values; for output row y, two rows of that plane are blended
//   once into one row c of lx values. Every texel of the row then needs only c.
//
// * x (all levels in one pass): along x, level s is piecewise linear with knots at x = i*s,
//   where it takes the value c[i-1] (i-1 wrapped). So the weighted sum of all levels coarser
//   than s is linear between multiples of 2s, and its values at multiples of s are its knots and
//   the midpoints between them. The row is built coarse to fine like a pyramid: start from the
//   knots of level Z (times Z), then again and again halve the spacing (keep the knots, insert
//   the midpoints, wrapping at the row's end) and add s times level s's own knots, until the
//   spacing is one texel. About two operations per texel for all levels together.
//
// * Where a weight frac is exactly 0 (always at s = 1, every s-th slice or row otherwise) the
//   formula gives exactly the neighbour's value, so that plane or row is read in place.
//
// * From a RandomLattice, each level's lattice planes are drawn when first read and kept in the
//   workspace for the next slices: a thread that makes consecutive slices draws each plane of a
//   level s >= 2 once.
//
// Everything is in float; the literal reference, in double, differs by about 2e-7.
namespace {

// Largest float below 1: the defensive upper clamp for turbulence.
constexpr float kBelowOne = 0x1.fffffep-1f;

// dst[i] = fa * a[i] + fb * b[i] for i in [0, n).
void lerpRow(float* dst, const float* a, const float* b, float fa, float fb, int n) {
    for (int i = 0; i < n; ++i) {
        dst[i] = fa * a[i] + fb * b[i];
    }
}

// dst[i] = s * c[i - 1 wrapped] for i in [0, n): the knots of the coarsest level.
void firstKnots(float* dst, const float* c, float s, int n) {
    dst[0] = s * c[n - 1];
    for (int i = 1; i < n; ++i) {
        dst[i] = s * c[i - 1];
    }
}

// dst[0, 2n) = (n knots at spacing 2s refined to spacing s) + s * c[i - 1 wrapped]: even
// outputs copy a knot, odd outputs take the midpoint of two neighbouring knots (wrapping at the
// end), and every output gains its level-s knot value.
void refineAndAdd(float* dst, const float* knots, int n, const float* c, float s) {
    const int last = 2 * n - 1;
    dst[0] = knots[0] + s * c[last];
    for (int m = 0; m + 1 < n; ++m) {
        dst[2 * m + 1] = 0.5f * (knots[m] + knots[m + 1]) + s * c[2 * m];
        dst[2 * m + 2] = knots[m + 1] + s * c[2 * m + 1];
    }
    dst[last] = 0.5f * (knots[n - 1] + knots[0]) + s * c[last - 1];
}

// row[i] = min(row[i] * k, largest float below 1). Every term is >= 0 and the weights sum to
// (2Z-1)/(2Z) of values below 1, so the sum stays below 1 by at least 2^-9, far more than float
// rounding: the clamp is only a safeguard.
void normaliseRow(float* row, float k, int n) {
    for (int i = 0; i < n; ++i) {
        row[i] = std::min(row[i] * k, kBelowOne);
    }
}

}  // namespace

TurbulenceSlices::TurbulenceSlices(const NoiseVolume& random, int zoom)
    : size_(random.size()), volume_(&random) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    initLevels(zoom);
}

TurbulenceSlices::TurbulenceSlices(const RandomLattice& random, int zoom)
    : size_(random.size()), lattice_(&random) {
    checkNoiseZoom(random.size(), zoom);
    initLevels(zoom);
}

void TurbulenceSlices::initLevels(int zoom) {
    normalise_ = 1.0f / (2.0f * static_cast<float>(zoom));
    std::size_t drawn = 0;
    for (int s = zoom; s >= 1; s /= 2) {
        Level level{s, size_.width / s, size_.height / s, planeFloats_, drawn, {}};
        for (int y = 0; y < size_.height; ++y) {
            level.rows.push_back(axisTap(y, s, size_.height));
        }
        // At s = 1 every frac is 0: one lattice plane a slice, read in place.
        if (s > 1) {
            planeFloats_ += static_cast<std::size_t>(level.lx) * static_cast<std::size_t>(level.ly);
        }
        drawn += s > 1 ? 2 : 1;
        levels_.push_back(std::move(level));
    }
}

TurbulenceSlices::Workspace TurbulenceSlices::workspace() const {
    Workspace w;
    const std::size_t width = static_cast<std::size_t>(size_.width);
    w.planes_.resize(planeFloats_);
    w.row_.resize(width);
    w.knots_.resize(2 * width);
    w.viewData_.resize(levels_.size());
    w.viewStride_.resize(levels_.size());
    if (lattice_ != nullptr) {
        for (const Level& level : levels_) {
            const std::size_t floats =
                static_cast<std::size_t>(level.lx) * static_cast<std::size_t>(level.ly);
            for (int slot = 0; slot < (level.s > 1 ? 2 : 1); ++slot) {
                w.drawn_.push_back({-1, std::vector<float>(floats)});
            }
        }
    }
    return w;
}

TurbulenceSlices::LatticePlane TurbulenceSlices::latticePlane(std::size_t li, int k,
                                                              Workspace& w) const {
    const Level& level = levels_[li];
    if (volume_ != nullptr) {
        const std::size_t width = static_cast<std::size_t>(size_.width);
        return {volume_->values.data() + sliceTexels(size_) * static_cast<std::size_t>(k), width};
    }
    // Plane k goes to slot k % 2, so the two planes a slice blends (k and k - 1, or 0 and the
    // last, an odd number) never take each other's place.
    const std::size_t slots = level.s > 1 ? 2 : 1;
    Workspace::DrawnPlane& slot = w.drawn_[level.firstDrawn + static_cast<std::size_t>(k) % slots];
    if (slot.k != k) {
        lattice_->draw(k, level.lx, level.ly, slot.values.data());
        slot.k = k;
    }
    return {slot.values.data(), static_cast<std::size_t>(level.lx)};
}

// Points the workspace's view of level `li` at its lattice plane for slice z: one plane read in
// place where frac is 0, otherwise planes k and k-1 blended into the workspace.
void TurbulenceSlices::interpolateAlongZ(std::size_t li, int z, Workspace& w) const {
    const Level& lv = levels_[li];
    const AxisTap tz = axisTap(z, lv.s, size_.depth);
    const LatticePlane prev = latticePlane(li, tz.iPrev, w);
    if (tz.frac == 0.0f) {
        w.viewData_[li] = prev.data;
        w.viewStride_[li] = prev.rowStride;
        return;
    }
    const LatticePlane here = latticePlane(li, tz.i, w);
    float* plane = w.planes_.data() + lv.planeOffset;
    for (int j = 0; j < lv.ly; ++j) {
        const auto row = static_cast<std::size_t>(j);
        lerpRow(plane + static_cast<std::size_t>(lv.lx) * row, here.data + here.rowStride * row,
                prev.data + prev.rowStride * row, tz.frac, 1.0f - tz.frac, lv.lx);
    }
    w.viewData_[li] = plane;
    w.viewStride_[li] = static_cast<std::size_t>(lv.lx);
}

void TurbulenceSlices::compute(int z, float* out, Workspace& w) const {
    for (std::size_t li = 0; li < levels_.size(); ++li) {
        interpolateAlongZ(li, z, w);
    }
    const std::size_t width = static_cast<std::size_t>(size_.width);
    float* knotsBuf = w.knots_.data();
    for (int y = 0; y < size_.height; ++y) {
        float* outRow = out + width * static_cast<std::size_t>(y);
        const float* knots = nullptr;
        for (std::size_t li = 0; li < levels_.size(); ++li) {
            const Level& lv = levels_[li];
            // y: one interpolated lattice row c of this level.
            const AxisTap ty = lv.rows[static_cast<std::size_t>(y)];
            const std::size_t stride = w.viewStride_[li];
            const float* c = w.viewData_[li] + stride * static_cast<std::size_t>(ty.iPrev);
            if (ty.frac != 0.0f) {
                const float* a = w.viewData_[li] + stride * static_cast<std::size_t>(ty.i);
                lerpRow(w.row_.data(), a, c, ty.frac, 1.0f - ty.frac, lv.lx);
                c = w.row_.data();
            }
            // x: refine the pyramid row and add this level's knots.
            const bool finest = li + 1 == levels_.size();
            float* dst = finest ? outRow : (knots == knotsBuf ? knotsBuf + width : knotsBuf);
            const float s = static_cast<float>(lv.s);
            if (knots == nullptr) {
                firstKnots(dst, c, s, lv.lx);
            } else {
                refineAndAdd(dst, knots, lv.lx / 2, c, s);
            }
            knots = dst;
        }
        normaliseRow(outRow, normalise_, size_.width);
    }
}

}  // namespace water
