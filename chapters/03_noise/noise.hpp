// 3D noise volume for the water shaders: random lattice, block and smooth
// zoom levels, and the turbulence sum of all smooth levels.
//
// The definition (the contract every function here follows):
//
//   random      r[x,y,z] in [0,1): std::mt19937 gen(seed), values drawn with
//               x fastest, then y, then z; each value is (gen() >> 8) / 2^24.
//               Stored at index x + W*(y + H*z).
//   block       b_s(x,y,z) = r[x/s, y/s, z/s]                  (integer division)
//   smooth      trilinear interpolation of the level lattice r restricted to
//               [0,W/s) x [0,H/s) x [0,D/s). Per axis, with i = x/s and
//               frac = x/s - floor(x/s):
//                   value = frac * r[i] + (1 - frac) * r[i-1],
//               where i-1 wraps to N/s - 1 when i = 0, so every level tiles
//               seamlessly across the volume boundary.
//   turbulence  T(p) = sum over s = Z, Z/2, ..., 1 of smooth_s(p) * s, divided
//               by 2Z. The result lies in [0,1).
//
// Sizes are powers of two in 16..256 (each axis independently); the zoom is a
// power of two with 1 <= zoom <= min(W, H, D).
//
// Two ways to hold the stages, the obvious one first:
//   - NoiseVolume: every value stored as a float (64 MiB for 256^3). randomVolume,
//     fillTurbulence and the stage functions read and write these.
//   - RandomLattice + TurbulenceSlices: the random stage kept as the generator's
//     state at the start of each z slice plus the corner the coarse levels read
//     (8.6 MiB for 256^3), and the turbulence computed one z slice at a time, e.g.
//     straight into a texture (streamTurbulenceHalves). The same values, bit for
//     bit, without the two 64 MiB volumes.
#pragma once

#include <cassert>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

namespace water {

namespace detail {
// The storage of LargeArray (noise.cpp). allocateLarge throws std::bad_alloc.
void* allocateLarge(std::size_t bytes);
void freeLarge(void* p, std::size_t bytes) noexcept;
}  // namespace detail

constexpr std::uint32_t kDefaultNoiseSeed = 42;
constexpr int kDefaultNoiseZoom = 32;
constexpr int kMinNoiseSize = 16;
constexpr int kMaxNoiseSize = 256;

struct NoiseSize {
    int width = 256, height = 256, depth = 256;
};

// One channel of floats, x fastest, then y, then z.
struct NoiseVolume {
    int width = 0, height = 0, depth = 0;
    std::vector<float> values;

    std::size_t index(int x, int y, int z) const {
        assert(x >= 0 && x < width && y >= 0 && y < height && z >= 0 && z < depth);
        return static_cast<std::size_t>(x) +
               static_cast<std::size_t>(width) *
                   (static_cast<std::size_t>(y) +
                    static_cast<std::size_t>(height) * static_cast<std::size_t>(z));
    }
    // Unchecked in release builds (asserts in debug builds).
    float at(int x, int y, int z) const { return values[index(x, y, z)]; }
    float& at(int x, int y, int z) { return values[index(x, y, z)]; }
    NoiseSize size() const { return NoiseSize{width, height, depth}; }
};

// Validation. All throw std::invalid_argument with a message naming the bad value.
void checkNoiseSize(NoiseSize size);
void checkNoiseZoom(NoiseSize size, int zoom);
// Checks the volume's size and that values.size() == width * height * depth.
void checkNoiseVolume(const NoiseVolume& volume);

// Working storage for large arrays of plain values (float, std::uint16_t): left
// uninitialised (the caller writes every element before reading it), and from 2 MiB up
// placed on a 2 MiB boundary with the kernel asked for transparent huge pages, so that
// first touching it costs one page fault per 2 MiB instead of one per 4 KiB (see
// noise.cpp for what that saves). Move-only.
template <typename T>
class LargeArray {
  public:
    LargeArray() = default;
    explicit LargeArray(std::size_t count)
        : data_(static_cast<T*>(detail::allocateLarge(count * sizeof(T))), Free{count * sizeof(T)}),
          size_(count) {}
    T* data() { return data_.get(); }
    const T* data() const { return data_.get(); }
    std::size_t size() const { return size_; }
    T& operator[](std::size_t i) { return data_.get()[i]; }
    const T& operator[](std::size_t i) const { return data_.get()[i]; }

  private:
    struct Free {
        std::size_t bytes;
        void operator()(T* p) const { detail::freeLarge(p, bytes); }
    };
    std::unique_ptr<T, Free> data_{nullptr, Free{0}};
    std::size_t size_ = 0;
};

// std::mt19937, one block of 624 outputs at a time: the same sequence as std::mt19937 (the
// tests compare them), several times faster, because the twist and the tempering run as
// plain loops over the state that the compiler vectorises instead of one call per number.
// A copy is a saved position in the sequence (2.5 KiB).
class Mt19937Blocks {
  public:
    explicit Mt19937Blocks(std::uint32_t seed);
    // Writes the next `count` outputs, each as (output >> 8) / 2^24.
    void fillUnitFloats(float* out, std::size_t count);
    // Skips the next `count` outputs (for whole blocks, only the twist runs).
    void discard(std::size_t count);

  private:
    static constexpr std::uint32_t kN = 624;
    static constexpr std::uint32_t kM = 397;
    void twist();
    std::uint32_t state_[kN];
    std::uint32_t next_ = kN;  // next output's index in the current block; kN: twist first
};

// Stage 1: the random lattice.
NoiseVolume randomVolume(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed);

// Stage 1 without storing all of it. r is one long generator sequence, so the lattice
// keeps the generator where each z slice begins and draws a slice again when it is needed
// (about 0.1 ms for 256 x 256 values). It also keeps the corner x < W/2, y < H/2, z < D/2,
// the only part that the coarser levels s >= 2 read: 1/8 of the values (8 MiB for 256^3),
// read over and over by the turbulence. Draws the same values as randomVolume, bit for bit.
// Move-only.
class RandomLattice {
  public:
    RandomLattice() = default;  // empty (size 0 x 0 x 0)
    // Runs the generator once through the whole volume. Throws like randomVolume.
    explicit RandomLattice(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed);

    NoiseSize size() const { return size_; }
    std::uint32_t seed() const { return seed_; }
    // Writes rows [0, rows) of z slice `z`, i.e. r[x, y, z] for y < rows, x fastest
    // (rows * width values). Throws std::invalid_argument on a bad z or row count.
    void drawRows(int z, int rows, float* out) const;
    // The whole z slice (width * height values).
    std::vector<float> slice(int z) const;
    // The stored corner of slice z < depth/2: r[x, y, z] for x < W/2, y < H/2 at
    // corner(z)[x + (W/2) * y]. Unchecked (asserts in debug builds).
    const float* corner(int z) const {
        assert(z >= 0 && z < size_.depth / 2);
        return corner_.data() + static_cast<std::size_t>(size_.width / 2) *
                                    static_cast<std::size_t>(size_.height / 2) *
                                    static_cast<std::size_t>(z);
    }

  private:
    NoiseSize size_{0, 0, 0};
    std::uint32_t seed_ = 0;
    std::vector<Mt19937Blocks> sliceStarts_;  // the generator at r[0, 0, z]
    LargeArray<float> corner_;
};

// Stage 2: nearest-lattice ("blocky") zoom by `zoom`.
NoiseVolume blockVolume(const NoiseVolume& random, int zoom);

// Stage 3: trilinear zoom by `zoom`. Straightforward per-texel evaluation.
NoiseVolume smoothVolume(const NoiseVolume& random, int zoom);

// One z slice of stage 2 or 3 (width x height values, x fastest), for showing a stage
// without computing its whole volume. Throws std::invalid_argument on a bad zoom or slice.
std::vector<float> blockSlice(const NoiseVolume& random, int zoom, int z);
std::vector<float> smoothSlice(const NoiseVolume& random, int zoom, int z);
// The same from a RandomLattice (which draws the one or two lattice slices they read).
std::vector<float> blockSlice(const RandomLattice& random, int zoom, int z);
std::vector<float> smoothSlice(const RandomLattice& random, int zoom, int z);

// Stage 4: the turbulence sum, fast generator: per level the lattice is blended
// once per slice along z and once per row along y, and the x interpolation of
// all levels is merged into one coarse-to-fine pass (see noise.cpp). The z
// slices are shared out over `threads` threads (0 = hardware_concurrency()).
// Agrees with the literal per-texel formula to about 1e-7.
NoiseVolume turbulenceVolume(const NoiseVolume& random, int zoom = kDefaultNoiseZoom,
                             int threads = 0);

// The same into an existing volume, reusing out.values' storage when it already
// holds the right number of values (a new one asks the kernel for huge pages,
// see noise.cpp). `out` must not be `random`.
void fillTurbulence(const NoiseVolume& random, int zoom, NoiseVolume& out, int threads = 0);
// The same values from a RandomLattice, for a caller that wants the whole float volume
// only now and then (e.g. to export it).
void fillTurbulence(const RandomLattice& random, int zoom, NoiseVolume& out, int threads = 0);

// Convenience: randomVolume(size, seed) followed by turbulenceVolume(random, zoom).
NoiseVolume turbulenceVolume(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed,
                             int zoom = kDefaultNoiseZoom);

// The fast generator one z slice at a time, reading the random stage from a stored volume
// or from a RandomLattice. It keeps a pointer to that source, which must outlive it.
// compute() may run on several threads at once, each with its own Workspace.
class TurbulenceSlices {
  public:
    // Throw std::invalid_argument on a bad volume or zoom.
    TurbulenceSlices(const NoiseVolume& random, int zoom);
    TurbulenceSlices(const RandomLattice& random, int zoom);

    NoiseSize size() const { return size_; }
    int zoom() const { return levels_.front().s; }

    // One thread's working memory, allocated up front so that compute() never allocates
    // (and never throws).
    class Workspace {
      private:
        friend class TurbulenceSlices;
        std::vector<float> planes_;            // per level: lattice plane interpolated along z
        std::vector<float> row_;               // W floats: lattice row interpolated along y
        std::vector<float> knots_;             // 2 * W floats: two pyramid rows, ping-pong
        std::vector<const float*> viewData_;   // per level: the plane to read ...
        std::vector<std::size_t> viewStride_;  // ... and its row stride
        LargeArray<float> drawn_;  // for a RandomLattice: the lattice slice level 1 reads
    };
    Workspace workspace() const;

    // Writes z slice `z` (width * height values, x fastest) to `out`.
    void compute(int z, float* out, Workspace& workspace) const;

  private:
    struct Level {
        int s;                    // zoom of this level
        int lx, ly;               // lattice size: W/s, H/s
        std::size_t planeOffset;  // where its interpolated plane lives in Workspace::planes_
    };
    void initLevels(int zoom);
    // Lattice slice k as level `li` reads it (rows [0, ly)): where it is and its row stride.
    // In place for a stored volume or a RandomLattice's corner; level 1 of a RandomLattice is
    // drawn into the workspace.
    struct LatticePlane {
        const float* data;
        std::size_t rowStride;
    };
    LatticePlane latticeSlice(std::size_t li, int k, Workspace& workspace) const;

    NoiseSize size_;
    const NoiseVolume* volume_ = nullptr;
    const RandomLattice* lattice_ = nullptr;
    std::vector<Level> levels_;  // s = Z, Z/2, ..., 1
    float normalise_ = 0.0f;     // 1 / (2 * zoom), exact
    std::size_t planeFloats_ = 0;
};

// Half floats (IEEE 754 binary16, GL_HALF_FLOAT) for a texture that takes half the memory:
// 10 mantissa bits, so a value in [0, 1) moves by at most 2^-12 (half of one step at the
// top octave), about 16 times less than one step of an 8-bit pixel (1/255).
// Rounds to nearest, ties to even; too large gives infinity; NaN stays NaN.
std::uint16_t halfFromFloat(float value);
float floatFromHalf(std::uint16_t half);

// Streams a volume's z slices as halves: `threads` threads (0 = hardware_concurrency())
// produce the slices of one chunk of consecutive slices (about 1 MiB of halves); then the
// calling thread hands the chunk to consume(z0, depth, halves) (depth slices from z0, each
// width * height halves, x fastest) while the other threads already produce the next chunk,
// and joins them when it is done. Memory: two chunks, whatever the volume's size.
// produce(z, worker, scratch) returns slice z as floats: written into scratch (width * height
// floats, the worker's own) or found elsewhere. Exceptions from produce or consume reach the
// caller once every thread has stopped.
using SliceProducer = std::function<const float*(int z, int worker, float* scratch)>;
using HalfChunkConsumer = std::function<void(int z0, int depth, const std::uint16_t* halves)>;
void streamHalfSlices(NoiseSize size, const SliceProducer& produce,
                      const HalfChunkConsumer& consume, int threads = 0);

// Optionally changes each z slice of floats before it becomes halves (e.g. a later chapter
// mixing its waves into the turbulence); runs on the producing threads.
using SliceFinish = std::function<void(int z, float* slice)>;

// The turbulence of `slices`, streamed as halves (see streamHalfSlices): what a chapter's
// 3D texture needs, without a float volume in between.
void streamTurbulenceHalves(const TurbulenceSlices& slices, const HalfChunkConsumer& consume,
                            const SliceFinish& finish = {}, int threads = 0);

}  // namespace water
