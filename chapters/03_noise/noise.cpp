// The noise stages and the fast turbulence generator (the definition is in noise.hpp).
#include "chapters/03_noise/noise.hpp"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <random>
#include <stdexcept>
#include <string>
#include <system_error>
#include <thread>

#if defined(__linux__)
#include <sys/mman.h>
#endif

// The Mersenne Twister's loops (a quarter of a fresh volume's time) are compiled twice, for
// AVX2 (eight numbers at a time) and for any x86-64 (four), and the program takes the one its
// processor runs when it starts (GCC's target_clones): the lattice in 3 ms instead of 5. Integer
// arithmetic, so the same numbers. (The turbulence's loops, cloned too, were slower with AVX2.)
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__)
#define WATER_AVX2_CLONES __attribute__((target_clones("avx2", "default")))
#else
#define WATER_AVX2_CLONES
#endif

namespace water {

namespace {

bool isPowerOfTwo(int n) {
    return n > 0 && (n & (n - 1)) == 0;
}

std::size_t texelCount(NoiseSize size) {
    return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height) *
           static_cast<std::size_t>(size.depth);
}

std::size_t sliceCount(NoiseSize size) {
    return static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
}

void checkAxis(const char* name, int n) {
    if (n < kMinNoiseSize || n > kMaxNoiseSize || !isPowerOfTwo(n)) {
        throw std::invalid_argument(std::string("noise: ") + name + " " + std::to_string(n) +
                                    " is not a power of two in " + std::to_string(kMinNoiseSize) +
                                    ".." + std::to_string(kMaxNoiseSize));
    }
}

void checkSliceIndex(NoiseSize size, int z) {
    if (z < 0 || z >= size.depth) {
        throw std::invalid_argument("noise: slice " + std::to_string(z) + " is outside 0.." +
                                    std::to_string(size.depth - 1));
    }
}

// Large storage and the kernel's page faults
// ------------------------------------------
// Memory the process has never touched costs a page fault when it is first written: on the
// machine this was measured on (a virtual machine) about 15 us per 4 KiB page, so first
// writing a 64 MiB volume cost 240 ms, several times the computation. Linux can back memory
// with 2 MiB "transparent huge pages" instead, where the system allows it (the setting
// /sys/kernel/mm/transparent_hugepage/enabled is "always" or "madvise"): then the same 64 MiB
// takes 32 faults, about 6 ms. madvise(MADV_HUGEPAGE) asks for them; it covers whole 2 MiB
// pages, so only the 2 MiB-aligned part of a buffer can have them. Elsewhere (other systems,
// THP "never") the advice does nothing and the memory is simply used as it is.
constexpr std::size_t kHugePage = std::size_t{2} << 20;

void adviseHugePages(const void* begin, std::size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
    const auto start = reinterpret_cast<std::uintptr_t>(begin);
    const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t last = (start + bytes) & ~(kHugePage - 1);
    if (last > first) {
        // Advice only: if the kernel refuses, the memory works the same with small pages.
        madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE);
    }
#else
    (void)begin;
    (void)bytes;
#endif
}

// Gives an empty vector room for `count` floats, advised for huge pages before anything
// touches it. (The vector's own allocator does not align its storage, so up to 2 MiB at
// each end stays in small pages: 1024 faults instead of 16384 for 64 MiB.)
void reserveWithHugePages(std::vector<float>& values, std::size_t count) {
    values.reserve(count);
    adviseHugePages(values.data(), values.capacity() * sizeof(float));
}

}  // namespace

namespace detail {
void* allocateLarge(std::size_t bytes) {
    if (bytes < kHugePage) {
        return ::operator new(bytes);
    }
    // Whole huge pages, so that no small page at either end is left over.
    const std::size_t rounded = (bytes + kHugePage - 1) & ~(kHugePage - 1);
    void* block = ::operator new (rounded, std::align_val_t{kHugePage});
    adviseHugePages(block, rounded);
    return block;
}

void freeLarge(void* p, std::size_t bytes) noexcept {
    if (bytes < kHugePage) {
        ::operator delete(p);
    } else {
        ::operator delete (p, std::align_val_t{kHugePage});
    }
}
}  // namespace detail

namespace {

// Threads
// -------
int workerCount(int threads, int depth) {
    const int wanted =
        threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    return std::clamp(wanted, 1, depth);
}

// Runs work(worker) for worker = 0, 1, ..., workers - 1, worker 0 on the calling thread, and
// returns when all of them have finished. The work is meant to be taken from a shared
// counter, so if the system refuses a thread the others simply take more of it. The first
// exception a worker throws is rethrown here, after every thread has stopped.
template <typename Work>
void runWorkers(int workers, const Work& work) {
    std::vector<std::exception_ptr> errors(static_cast<std::size_t>(workers));
    auto guarded = [&](int worker) {
        try {
            work(worker);
        } catch (...) {
            errors[static_cast<std::size_t>(worker)] = std::current_exception();
        }
    };
    std::vector<std::thread> pool;
    pool.reserve(static_cast<std::size_t>(workers));  // no reallocation once threads run
    for (int worker = 1; worker < workers; ++worker) {
        try {
            pool.emplace_back(guarded, worker);
        } catch (const std::system_error&) {
            break;  // fewer threads: the ones running take up the slack
        }
    }
    guarded(0);
    for (std::thread& t : pool) {
        t.join();
    }
    for (const std::exception_ptr& error : errors) {
        if (error) {
            std::rethrow_exception(error);
        }
    }
}

// Largest float below 1: the defensive upper clamp for turbulence.
constexpr float kBelowOne = 0x1.fffffep-1f;

NoiseVolume emptyLike(const NoiseVolume& v) {
    NoiseVolume out;
    out.width = v.width;
    out.height = v.height;
    out.depth = v.depth;
    out.values.resize(v.values.size());
    return out;
}

// Per-axis lookup for one zoom level: lattice index i = p / s, its wrapped
// neighbour i - 1, and the weight frac = (p mod s) / s (exact in float since s
// is a power of two).
struct AxisTap {
    int i, iPrev;
    float frac;
};

AxisTap axisTap(int p, int s, int n) {
    const int cells = n / s;
    const int i = p / s;
    return AxisTap{i, i == 0 ? cells - 1 : i - 1,
                   static_cast<float>(p % s) / static_cast<float>(s)};
}

// The fast generator
// ------------------
// The literal formula costs eight lattice lookups per texel per level. Here
// the work is shared instead:
//
// * z, then y (separable, per level): for output slice z, the level's lattice
//   planes k and k-1 are blended once into one plane of lx * ly values; for
//   output row y, that plane's rows j and j-1 are blended once into one row c
//   of lx values. Every texel of the row then needs only c.
//
// * x (merged across levels): along x, level s is piecewise linear with knots
//   at x = i*s, where it takes the value c[i-1] (i-1 wrapped); between knots
//   i*s and (i+1)*s it runs linearly from c[i-1] to c[i]. The weighted sum of
//   all levels >= 2s is therefore piecewise linear with knots at multiples of
//   2s, so its samples at multiples of s are exactly its knot values and the
//   midpoints between neighbouring knots. The output row is built coarse to
//   fine like a pyramid: start from the knots of level Z (times Z), then
//   repeatedly refine the spacing from 2s to s (keep the knots, insert the
//   midpoints, wrapping at the row end) and add s times level s's own knots,
//   until the spacing is 1 and the knots are the texels. Same sum as the
//   formula, with the x interpolation of all levels done in one pass of
//   about two operations per texel.
//
// * Wherever a weight frac is exactly 0 (always at s = 1, every s-th slice or
//   row otherwise) the formula gives exactly the neighbour's value, so that
//   plane or row is read in place instead of being blended.
//
// * The z slices are shared out over the threads (see fillFromSlices and
//   streamHalfSlices).
//
// * Levels s >= 2 read only the corner [0, W/2) x [0, H/2) x [0, D/2) of the
//   lattice, which a RandomLattice keeps; level 1 reads lattice slice z - 1 whole,
//   which a RandomLattice draws again for each output slice (W * H values, about
//   2 ns each).
//
// Everything is in float; the result differs from the double-precision
// literal reference by about 1e-7.

// The hot loops below are written as fixed-size blocks of kBlock iterations
// over __restrict pointers plus a scalar tail: that shape is what GCC's -O2
// (very cheap cost model) and Clang turn into SIMD code.
constexpr int kBlock = 8;

// dst[i] = fa * a[i] + fb * b[i] for i in [0, n).
void lerpRow(float* __restrict dst, const float* __restrict a, const float* __restrict b, float fa,
             float fb, int n) {
    int i = 0;
    for (; i + kBlock <= n; i += kBlock) {
        for (int t = 0; t < kBlock; ++t) {
            dst[i + t] = fa * a[i + t] + fb * b[i + t];
        }
    }
    for (; i < n; ++i) {
        dst[i] = fa * a[i] + fb * b[i];
    }
}

// dst[i] = s * c[i - 1 wrapped] for i in [0, n): the knots of the coarsest level.
void firstKnots(float* __restrict dst, const float* __restrict c, float s, int n) {
    dst[0] = s * c[n - 1];
    for (int i = 1; i < n; ++i) {
        dst[i] = s * c[i - 1];
    }
}

// dst[0, 2n) = (n knots at spacing 2s refined to spacing s) + s * c[i - 1 wrapped]:
// even outputs copy a knot, odd outputs take the midpoint of two neighbouring
// knots (wrapping at the end), and every output gains its level-s knot value.
void refineAndAdd(float* __restrict dst, const float* __restrict knots, int n,
                  const float* __restrict c, float s) {
    const int last = 2 * n - 1;
    dst[0] = knots[0] + s * c[last];
    int m = 0;
    for (; m + kBlock < n; m += kBlock) {
        for (int t = 0; t < kBlock; ++t) {
            dst[2 * (m + t) + 1] = 0.5f * (knots[m + t] + knots[m + t + 1]) + s * c[2 * (m + t)];
            dst[2 * (m + t) + 2] = knots[m + t + 1] + s * c[2 * (m + t) + 1];
        }
    }
    for (; m + 1 < n; ++m) {
        dst[2 * m + 1] = 0.5f * (knots[m] + knots[m + 1]) + s * c[2 * m];
        dst[2 * m + 2] = knots[m + 1] + s * c[2 * m + 1];
    }
    dst[last] = 0.5f * (knots[n - 1] + knots[0]) + s * c[last - 1];
}

// row[i] = min(row[i] * k, largest float below 1).
void normaliseRow(float* __restrict row, float k, int n) {
    int i = 0;
    for (; i + kBlock <= n; i += kBlock) {
        for (int t = 0; t < kBlock; ++t) {
            const float v = row[i + t] * k;
            row[i + t] = v < kBelowOne ? v : kBelowOne;
        }
    }
    for (; i < n; ++i) {
        const float v = row[i] * k;
        row[i] = v < kBelowOne ? v : kBelowOne;
    }
}

// Turns count floats into halves: the same as halfFromFloat on each, in two passes. The
// first assumes every value is a normal half (true of noise, whose values lie in [2^-14, 1)
// in practice) and is written in the block shape of the loops above, so it compiles to SIMD
// code; it also notes whether any value was outside that range, and only then does the
// second pass convert everything again one by one.
void halvesFromFloats(const float* __restrict values, std::uint16_t* __restrict halves,
                      std::size_t count) {
    constexpr std::uint32_t kSmallestNormal = 0x38800000u;    // 2^-14
    constexpr std::uint32_t kRoundsToInfinity = 0x477ff000u;  // 65520
    std::uint32_t outside = 0;
    auto convert = [&](std::size_t i) {
        std::uint32_t bits = 0;
        std::memcpy(&bits, &values[i], sizeof bits);
        const std::uint32_t magnitude = bits & 0x7fffffffu;
        const std::uint32_t half =
            (magnitude - (112u << 23) + 0xfffu + ((magnitude >> 13) & 1u)) >> 13;
        halves[i] = static_cast<std::uint16_t>(((bits >> 16) & 0x8000u) | (half & 0x7fffu));
        // Unsigned wrap-around: true below the smallest normal and from 65520 up.
        outside |= static_cast<std::uint32_t>(magnitude - kSmallestNormal >=
                                              kRoundsToInfinity - kSmallestNormal);
    };
    std::size_t i = 0;
    for (; i + kBlock <= count; i += kBlock) {
        for (std::size_t t = 0; t < kBlock; ++t) {
            convert(i + t);
        }
    }
    for (; i < count; ++i) {
        convert(i);
    }
    if (outside != 0) {
        for (std::size_t k = 0; k < count; ++k) {
            halves[k] = halfFromFloat(values[k]);
        }
    }
}

// Stage 2 in slice z: b(x, y) = r[x/s, y/s, z/s], where `plane` holds lattice slice z/s
// (rows with stride W).
std::vector<float> blockSliceFrom(NoiseSize size, int zoom, const float* plane) {
    std::vector<float> slice(sliceCount(size));
    const std::size_t w = static_cast<std::size_t>(size.width);
    for (int y = 0; y < size.height; ++y) {
        for (int x = 0; x < size.width; ++x) {
            slice[static_cast<std::size_t>(x) + w * static_cast<std::size_t>(y)] =
                plane[static_cast<std::size_t>(x / zoom) + w * static_cast<std::size_t>(y / zoom)];
        }
    }
    return slice;
}

// Stage 3 in slice z, texel by texel: the trilinear blend between lattice slice k = z/s
// (`planeK`) and its wrapped neighbour k - 1 (`planePrev`), rows with stride W.
std::vector<float> smoothSliceFrom(NoiseSize size, int zoom, int z, const float* planeK,
                                   const float* planePrev) {
    std::vector<float> slice(sliceCount(size));
    const std::size_t w = static_cast<std::size_t>(size.width);
    auto at = [w](const float* plane, int x, int y) {
        return plane[static_cast<std::size_t>(x) + w * static_cast<std::size_t>(y)];
    };
    const AxisTap tz = axisTap(z, zoom, size.depth);
    for (int y = 0; y < size.height; ++y) {
        const AxisTap ty = axisTap(y, zoom, size.height);
        for (int x = 0; x < size.width; ++x) {
            const AxisTap tx = axisTap(x, zoom, size.width);
            const float gx = 1.0f - tx.frac, gy = 1.0f - ty.frac, gz = 1.0f - tz.frac;
            float v = 0.0f;
            v += tx.frac * ty.frac * tz.frac * at(planeK, tx.i, ty.i);
            v += gx * ty.frac * tz.frac * at(planeK, tx.iPrev, ty.i);
            v += tx.frac * gy * tz.frac * at(planeK, tx.i, ty.iPrev);
            v += gx * gy * tz.frac * at(planeK, tx.iPrev, ty.iPrev);
            v += tx.frac * ty.frac * gz * at(planePrev, tx.i, ty.i);
            v += gx * ty.frac * gz * at(planePrev, tx.iPrev, ty.i);
            v += tx.frac * gy * gz * at(planePrev, tx.i, ty.iPrev);
            v += gx * gy * gz * at(planePrev, tx.iPrev, ty.iPrev);
            slice[static_cast<std::size_t>(x) + w * static_cast<std::size_t>(y)] = v;
        }
    }
    return slice;
}

const float* volumeSlice(const NoiseVolume& volume, int z) {
    return volume.values.data() + sliceCount(volume.size()) * static_cast<std::size_t>(z);
}

// A whole stage, slice by slice.
template <typename SliceFunction>
NoiseVolume stageVolume(const NoiseVolume& random, int zoom, SliceFunction sliceOf) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    NoiseVolume out = emptyLike(random);
    const std::size_t sliceSize = sliceCount(random.size());
    for (int z = 0; z < random.depth; ++z) {
        const std::vector<float> slice = sliceOf(random, zoom, z);
        std::copy(slice.begin(), slice.end(),
                  out.values.begin() +
                      static_cast<std::ptrdiff_t>(sliceSize * static_cast<std::size_t>(z)));
    }
    return out;
}

// Every slice of `slices` into `out`, on `threads` threads.
void fillFromSlices(const TurbulenceSlices& slices, NoiseVolume& out, int threads) {
    const NoiseSize size = slices.size();
    const std::size_t count = texelCount(size);
    if (out.values.size() != count) {
        out.width = out.height = out.depth = 0;  // consistent (empty) if reserve throws
        out.values.clear();
        reserveWithHugePages(out.values, count);
        // std::vector zero-fills here. With huge pages that costs about 2 ms for 64 MiB (the
        // expensive part of first use was the faults), so the plain vector stays.
        out.values.resize(count);
    }
    out.width = size.width;
    out.height = size.height;
    out.depth = size.depth;

    const int workers = workerCount(threads, size.depth);
    std::vector<TurbulenceSlices::Workspace> workspaces;
    for (int w = 0; w < workers; ++w) {
        workspaces.push_back(slices.workspace());
    }
    const std::size_t sliceFloats = sliceCount(size);
    float* values = out.values.data();
    std::atomic<int> next{0};
    runWorkers(workers, [&](int worker) {
        for (int z = next++; z < size.depth; z = next++) {
            slices.compute(z, values + sliceFloats * static_cast<std::size_t>(z),
                           workspaces[static_cast<std::size_t>(worker)]);
        }
    });
}

// The halves of one chunk of slices: about 1 MiB, two chunks in one huge page.
constexpr std::size_t kChunkBytes = std::size_t{1} << 20;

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

void checkNoiseVolume(const NoiseVolume& volume) {
    const NoiseSize size = volume.size();
    checkNoiseSize(size);
    if (volume.values.size() != texelCount(size)) {
        throw std::invalid_argument("noise: volume " + std::to_string(size.width) + "x" +
                                    std::to_string(size.height) + "x" + std::to_string(size.depth) +
                                    " holds " + std::to_string(volume.values.size()) +
                                    " values, expected " + std::to_string(texelCount(size)));
    }
}

// Stage 1
// -------
Mt19937Blocks::Mt19937Blocks(std::uint32_t seed) {
    state_[0] = seed;
    for (std::uint32_t i = 1; i < kN; ++i) {
        state_[i] = 1812433253u * (state_[i - 1] ^ (state_[i - 1] >> 30)) + i;
    }
}

WATER_AVX2_CLONES
void Mt19937Blocks::fillUnitFloats(float* out, std::size_t count) {
    while (count > 0) {
        if (next_ == kN) {
            twist();
            next_ = 0;
        }
        const std::size_t n = std::min<std::size_t>(count, kN - next_);
        const std::uint32_t* state = state_ + next_;
        for (std::size_t i = 0; i < n; ++i) {
            std::uint32_t y = state[i];
            y ^= y >> 11;
            y ^= (y << 7) & 0x9d2c5680u;
            y ^= (y << 15) & 0xefc60000u;
            y ^= y >> 18;
            out[i] = static_cast<float>(y >> 8) * (1.0f / 16777216.0f);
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

WATER_AVX2_CLONES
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

NoiseVolume randomVolume(NoiseSize size, std::uint32_t seed) {
    checkNoiseSize(size);
    NoiseVolume v;
    v.width = size.width;
    v.height = size.height;
    v.depth = size.depth;
    reserveWithHugePages(v.values, texelCount(size));
    v.values.resize(texelCount(size));
    // Storage order is x fastest, then y, then z: exactly the draw order. Each value is a
    // 24-bit integer divided by 2^24: exact in float, in [0, 1).
    Mt19937Blocks(seed).fillUnitFloats(v.values.data(), v.values.size());
    return v;
}

RandomLattice::RandomLattice(NoiseSize size, std::uint32_t seed) : size_(size), seed_(seed) {
    checkNoiseSize(size);
    const std::size_t w = static_cast<std::size_t>(size.width);
    const std::size_t cornerWidth = w / 2;
    const std::size_t cornerRows = static_cast<std::size_t>(size.height / 2);
    sliceStarts_.reserve(static_cast<std::size_t>(size.depth));
    corner_ =
        LargeArray<float>(cornerWidth * cornerRows * static_cast<std::size_t>(size.depth / 2));
    Mt19937Blocks generator(seed);
    float* corner = corner_.data();
    for (int z = 0; z < size.depth; ++z) {
        sliceStarts_.push_back(generator);
        if (z < size.depth / 2) {
            // The first half of each of the first H/2 rows, then skip the rest.
            for (std::size_t y = 0; y < cornerRows; ++y) {
                generator.fillUnitFloats(corner, cornerWidth);
                generator.discard(w - cornerWidth);
                corner += cornerWidth;
            }
            generator.discard(w * (static_cast<std::size_t>(size.height) - cornerRows));
        } else {
            generator.discard(sliceCount(size));
        }
    }
}

void RandomLattice::drawRows(int z, int rows, float* out) const {
    checkSliceIndex(size_, z);
    if (rows < 0 || rows > size_.height) {
        throw std::invalid_argument("noise: " + std::to_string(rows) + " rows is outside 0.." +
                                    std::to_string(size_.height));
    }
    Mt19937Blocks generator = sliceStarts_[static_cast<std::size_t>(z)];
    generator.fillUnitFloats(
        out, static_cast<std::size_t>(rows) * static_cast<std::size_t>(size_.width));
}

std::vector<float> RandomLattice::slice(int z) const {
    std::vector<float> values(sliceCount(size_));
    drawRows(z, size_.height, values.data());
    return values;
}

// Stages 2 and 3
// --------------
std::vector<float> blockSlice(const NoiseVolume& random, int zoom, int z) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    checkSliceIndex(random.size(), z);
    return blockSliceFrom(random.size(), zoom, volumeSlice(random, z / zoom));
}

std::vector<float> smoothSlice(const NoiseVolume& random, int zoom, int z) {
    checkNoiseVolume(random);
    checkNoiseZoom(random.size(), zoom);
    checkSliceIndex(random.size(), z);
    const AxisTap tz = axisTap(z, zoom, random.depth);
    return smoothSliceFrom(random.size(), zoom, z, volumeSlice(random, tz.i),
                           volumeSlice(random, tz.iPrev));
}

std::vector<float> blockSlice(const RandomLattice& random, int zoom, int z) {
    checkNoiseZoom(random.size(), zoom);
    checkSliceIndex(random.size(), z);
    // Only rows y < H/s of lattice slice z/s are read.
    const NoiseSize size = random.size();
    std::vector<float> plane(sliceCount(size));
    random.drawRows(z / zoom, size.height / zoom, plane.data());
    return blockSliceFrom(size, zoom, plane.data());
}

std::vector<float> smoothSlice(const RandomLattice& random, int zoom, int z) {
    checkNoiseZoom(random.size(), zoom);
    checkSliceIndex(random.size(), z);
    const NoiseSize size = random.size();
    const AxisTap tz = axisTap(z, zoom, size.depth);
    std::vector<float> planeK(sliceCount(size)), planePrev(sliceCount(size));
    random.drawRows(tz.i, size.height / zoom, planeK.data());
    random.drawRows(tz.iPrev, size.height / zoom, planePrev.data());
    return smoothSliceFrom(size, zoom, z, planeK.data(), planePrev.data());
}

NoiseVolume blockVolume(const NoiseVolume& random, int zoom) {
    return stageVolume(random, zoom,
                       [](const NoiseVolume& r, int s, int z) { return blockSlice(r, s, z); });
}

NoiseVolume smoothVolume(const NoiseVolume& random, int zoom) {
    return stageVolume(random, zoom,
                       [](const NoiseVolume& r, int s, int z) { return smoothSlice(r, s, z); });
}

// Stage 4
// -------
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
    planeFloats_ = 0;
    for (int s = zoom; s >= 1; s /= 2) {
        const Level level{s, size_.width / s, size_.height / s, planeFloats_};
        // At s = 1 every frac is 0, so that level's plane is always read in place.
        if (s > 1) {
            planeFloats_ += static_cast<std::size_t>(level.lx) * static_cast<std::size_t>(level.ly);
        }
        levels_.push_back(level);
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
        w.drawn_ = LargeArray<float>(sliceCount(size_));
    }
    return w;
}

TurbulenceSlices::LatticePlane TurbulenceSlices::latticeSlice(std::size_t li, int k,
                                                              Workspace& w) const {
    const std::size_t width = static_cast<std::size_t>(size_.width);
    if (volume_ != nullptr) {
        return {volumeSlice(*volume_, k), width};
    }
    if (levels_[li].s > 1) {
        return {lattice_->corner(k), width / 2};
    }
    lattice_->drawRows(k, size_.height, w.drawn_.data());
    return {w.drawn_.data(), width};
}

void TurbulenceSlices::compute(int z, float* out, Workspace& w) const {
    const std::size_t width = static_cast<std::size_t>(size_.width);
    float* knotsBuf = w.knots_.data();
    float* rowBuf = w.row_.data();

    // z: one interpolated lattice plane per level.
    for (std::size_t li = 0; li < levels_.size(); ++li) {
        const Level& lv = levels_[li];
        const AxisTap tz = axisTap(z, lv.s, size_.depth);
        const LatticePlane prev = latticeSlice(li, tz.iPrev, w);
        if (tz.frac == 0.0f) {
            w.viewData_[li] = prev.data;
            w.viewStride_[li] = prev.rowStride;
            continue;
        }
        const LatticePlane here = latticeSlice(li, tz.i, w);
        const float fz = tz.frac, gz = 1.0f - tz.frac;
        float* plane = w.planes_.data() + lv.planeOffset;
        for (int j = 0; j < lv.ly; ++j) {
            const std::size_t row = static_cast<std::size_t>(j);
            lerpRow(plane + static_cast<std::ptrdiff_t>(j) * lv.lx,
                    here.data + here.rowStride * row, prev.data + prev.rowStride * row, fz, gz,
                    lv.lx);
        }
        w.viewData_[li] = plane;
        w.viewStride_[li] = static_cast<std::size_t>(lv.lx);
    }

    for (int y = 0; y < size_.height; ++y) {
        float* outRow = out + width * static_cast<std::size_t>(y);
        const float* knots = nullptr;
        for (std::size_t li = 0; li < levels_.size(); ++li) {
            const Level& lv = levels_[li];
            // y: one interpolated lattice row c of this level.
            const AxisTap ty = axisTap(y, lv.s, size_.height);
            const float* data = w.viewData_[li];
            const std::size_t stride = w.viewStride_[li];
            const float* b = data + stride * static_cast<std::size_t>(ty.iPrev);
            const float* c = b;
            if (ty.frac != 0.0f) {
                const float* a = data + stride * static_cast<std::size_t>(ty.i);
                lerpRow(rowBuf, a, b, ty.frac, 1.0f - ty.frac, lv.lx);
                c = rowBuf;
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
        // Every term is >= 0 and the weights sum to (2Z-1)/(2Z) of values below
        // 1, so the sum stays below 1 by a margin of at least 1/(2Z) >= 2^-9,
        // far more than float rounding. Clamp below 1 anyway, defensively.
        normaliseRow(outRow, normalise_, size_.width);
    }
}

NoiseVolume turbulenceVolume(const NoiseVolume& random, int zoom, int threads) {
    NoiseVolume out;
    fillTurbulence(random, zoom, out, threads);
    return out;
}

void fillTurbulence(const NoiseVolume& random, int zoom, NoiseVolume& out, int threads) {
    if (&out == &random) {
        throw std::invalid_argument("noise: fillTurbulence output must not be its input");
    }
    fillFromSlices(TurbulenceSlices(random, zoom), out, threads);
}

void fillTurbulence(const RandomLattice& random, int zoom, NoiseVolume& out, int threads) {
    fillFromSlices(TurbulenceSlices(random, zoom), out, threads);
}

NoiseVolume turbulenceVolume(NoiseSize size, std::uint32_t seed, int zoom) {
    checkNoiseZoom(size, zoom);
    return turbulenceVolume(randomVolume(size, seed), zoom);
}

// Half floats and streaming
// -------------------------
namespace {
std::uint32_t bitsOf(float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}
float floatOfBits(std::uint32_t bits) {
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}
}  // namespace

std::uint16_t halfFromFloat(float value) {
    // binary32: sign, 8 exponent bits (bias 127), 23 mantissa bits;
    // binary16: sign, 5 exponent bits (bias 15), 10 mantissa bits.
    const std::uint32_t bits = bitsOf(value);
    const auto sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
    const std::uint32_t magnitude = bits & 0x7fffffffu;
    if (magnitude > 0x7f800000u) {
        return static_cast<std::uint16_t>(sign | 0x7e00u);  // NaN
    }
    if (magnitude >= 0x477ff000u) {
        // From 65520 up (halfway between the largest half, 65504, and 65536) the nearest
        // half is infinity; infinity itself too.
        return static_cast<std::uint16_t>(sign | 0x7c00u);
    }
    if (magnitude < 0x38800000u) {
        // Below 2^-14 a half is subnormal: its bits count units of 2^-24. In 0.5 + |value|
        // the last mantissa bit is worth 2^-24, so the float addition itself rounds |value|
        // to a whole number of those units (to nearest, ties to even), and that number is
        // what the low mantissa bits of the sum hold above 0.5's.
        const float sum = floatOfBits(magnitude) + 0.5f;
        return static_cast<std::uint16_t>(sign | (bitsOf(sum) - bitsOf(0.5f)));
    }
    // Normal: rebias the exponent from 127 to 15 (subtract 112 << 23) and keep the top 10
    // of the 23 mantissa bits. The 13 dropped bits round to nearest, ties to even, by adding
    // just under half a unit (0xfff) plus the last kept bit before truncating: a tie then
    // carries only into an odd mantissa. (No branch: on noise the rounding direction is a
    // coin toss, which a branch predictor loses.) A carry out of the mantissa correctly
    // moves the value to the next power of two.
    const std::uint32_t lastKept = (magnitude >> 13) & 1u;
    const std::uint32_t half = (magnitude - (112u << 23) + 0xfffu + lastKept) >> 13;
    return static_cast<std::uint16_t>(sign | half);
}

float floatFromHalf(std::uint16_t half) {
    const std::uint32_t sign = (static_cast<std::uint32_t>(half) & 0x8000u) << 16;
    const std::uint32_t exponent = (half >> 10) & 0x1fu;
    const std::uint32_t mantissa = half & 0x3ffu;
    if (exponent == 0) {  // zero or subnormal: mantissa * 2^-24
        const float magnitude = std::ldexp(static_cast<float>(mantissa), -24);
        return sign != 0 ? -magnitude : magnitude;
    }
    if (exponent == 31) {  // infinity or NaN
        return floatOfBits(sign | 0x7f800000u | (mantissa << 13));
    }
    return floatOfBits(sign | ((exponent + 112u) << 23) | (mantissa << 13));
}

void streamHalfSlices(NoiseSize size, const SliceProducer& produce,
                      const HalfChunkConsumer& consume, int threads) {
    checkNoiseSize(size);
    const std::size_t sliceFloats = sliceCount(size);
    const int chunkDepth = static_cast<int>(
        std::clamp<std::size_t>(kChunkBytes / (sliceFloats * sizeof(std::uint16_t)), 1,
                                static_cast<std::size_t>(size.depth)));
    const int chunks = (size.depth + chunkDepth - 1) / chunkDepth;
    const std::size_t chunkHalves = sliceFloats * static_cast<std::size_t>(chunkDepth);
    LargeArray<std::uint16_t> halves(2 * chunkHalves);  // chunk c in half c % 2

    const int workers = workerCount(threads, size.depth);
    std::vector<LargeArray<float>> scratch;
    for (int w = 0; w < workers; ++w) {
        scratch.emplace_back(sliceFloats);
    }

    // Takes the slices of chunk c from `next` until none are left.
    auto produceChunk = [&](int c, std::atomic<int>& next, int worker) {
        const int z0 = c * chunkDepth;
        const int z1 = std::min(size.depth, z0 + chunkDepth);
        std::uint16_t* chunk = halves.data() + chunkHalves * static_cast<std::size_t>(c % 2);
        for (int z = z0 + next++; z < z1; z = z0 + next++) {
            const float* values =
                produce(z, worker, scratch[static_cast<std::size_t>(worker)].data());
            halvesFromFloats(values, chunk + sliceFloats * static_cast<std::size_t>(z - z0),
                             sliceFloats);
        }
    };

    std::atomic<int> first{0};
    runWorkers(workers, [&](int worker) { produceChunk(0, first, worker); });
    for (int c = 0; c < chunks; ++c) {
        // The calling thread (worker 0) hands chunk c over while the others start on chunk
        // c + 1; then it helps them finish. For a texture's first upload the handing over
        // is the slow part (the driver's page faults), so the computing hides behind it.
        std::atomic<int> next{0};
        runWorkers(workers, [&](int worker) {
            if (worker == 0) {
                const int z0 = c * chunkDepth;
                consume(z0, std::min(chunkDepth, size.depth - z0),
                        halves.data() + chunkHalves * static_cast<std::size_t>(c % 2));
            }
            if (c + 1 < chunks) {
                produceChunk(c + 1, next, worker);
            }
        });
    }
}

void streamTurbulenceHalves(const TurbulenceSlices& slices, const HalfChunkConsumer& consume,
                            const SliceFinish& finish, int threads) {
    const NoiseSize size = slices.size();
    const int workers = workerCount(threads, size.depth);
    std::vector<TurbulenceSlices::Workspace> workspaces;
    for (int w = 0; w < workers; ++w) {
        workspaces.push_back(slices.workspace());
    }
    streamHalfSlices(
        size,
        [&](int z, int worker, float* scratch) {
            slices.compute(z, scratch, workspaces[static_cast<std::size_t>(worker)]);
            if (finish) {
                finish(z, scratch);
            }
            return static_cast<const float*>(scratch);
        },
        consume, workers);
}

}  // namespace water
