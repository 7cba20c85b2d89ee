// The fast path of the noise volume: the same values as the four stages of noise.hpp, made
// fast enough for a chapter's start-up and without ever holding a whole volume of floats.
// tests/unit/test_fast_noise.cpp proves it equal to noise.cpp and to the literal reference.
//
// fast_noise.cpp, one z slice at a time on one thread:
//   - Mt19937Blocks: std::mt19937's sequence, 624 numbers at a time;
//   - RandomLattice: the random stage kept as the generator's state at the start of each z slice
//     (2.5 KiB a slice), drawn again where it is read;
//   - TurbulenceSlices: the turbulence of one slice, with the work shared between neighbouring
//     texels instead of the per-texel formula.
// noise_threads.cpp, on all cores:
//   - fillTurbulence: a whole float volume (for tests, tools and the benchmark);
//   - streamTurbulenceHalves: the volume made in slabs of a few slices, each slab handed on (to
//     the GPU) as soon as it is done; only a few slabs exist at any time.
#pragma once

#include "chapters/03_noise/noise.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

namespace water {

// std::mt19937, one block of 624 outputs at a time: the same sequence as std::mt19937 (a test
// compares them), several times faster, because the twist and the tempering run as plain loops
// over the state instead of one call per number. A copy is a saved position in the sequence.
class Mt19937Blocks {
  public:
    explicit Mt19937Blocks(std::uint32_t seed);
    // Writes the next `count` outputs, each as unitFromBits(output).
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

// Stage 1 without storing it: r is one long generator sequence, so the lattice keeps the
// generator where each z slice begins and draws a part of a slice again when it is read. Draws
// the same values as randomVolume, bit for bit. 640 KiB for 256^3 instead of 64 MiB.
class RandomLattice {
  public:
    RandomLattice() = default;  // empty (size 0 x 0 x 0)
    // Runs the generator once through the whole volume. Throws like randomVolume.
    explicit RandomLattice(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed);

    NoiseSize size() const { return size_; }
    std::uint32_t seed() const { return seed_; }
    // Writes r[x, y, z] for x < columns, y < rows at out[x + columns * y]. Throws
    // std::invalid_argument on a bad slice, column or row count.
    void draw(int z, int columns, int rows, float* out) const;
    // The whole z slice (width * height values).
    std::vector<float> slice(int z) const;

  private:
    NoiseSize size_{0, 0, 0};
    std::uint32_t seed_ = 0;
    std::vector<Mt19937Blocks> sliceStarts_;  // the generator at r[0, 0, z]
};

// Stages 2 and 3 in one z slice, from the lattice planes they read.
std::vector<float> blockSlice(const RandomLattice& random, int zoom, int z);
std::vector<float> smoothSlice(const RandomLattice& random, int zoom, int z);

// Stage 4 one z slice at a time, reading the random stage from a stored volume or from a
// RandomLattice. It keeps a pointer to that source, which must outlive it. compute() may run on
// several threads at once, each with its own Workspace. The values agree with the literal
// per-texel formula to about 2e-7.
class TurbulenceSlices {
  public:
    // Throw std::invalid_argument on a bad volume or zoom.
    TurbulenceSlices(const NoiseVolume& random, int zoom);
    TurbulenceSlices(const RandomLattice& random, int zoom);

    NoiseSize size() const { return size_; }
    int zoom() const { return levels_.front().s; }

    // One thread's working memory: the lattice planes it has drawn, for the next slices to reuse.
    class Workspace {
      private:
        friend class TurbulenceSlices;
        struct DrawnPlane {
            int k = -1;  // which lattice plane, -1: none yet
            std::vector<float> values;
        };
        std::vector<DrawnPlane> drawn_;        // per level: two planes (one at s = 1)
        std::vector<float> planes_;            // per level: its lattice plane interpolated along z
        std::vector<float> row_;               // W floats: a lattice row interpolated along y
        std::vector<float> knots_;             // 2 * W floats: two pyramid rows, ping-pong
        std::vector<const float*> viewData_;   // per level: the plane to read ...
        std::vector<std::size_t> viewStride_;  // ... and its row stride
    };
    Workspace workspace() const;

    // Writes z slice `z` (width * height values, x fastest) to `out`.
    void compute(int z, float* out, Workspace& workspace) const;

  private:
    struct Level {
        int s;                      // zoom of this level
        int lx, ly;                 // lattice size: W/s, H/s
        std::size_t planeOffset;    // where its interpolated plane lives in Workspace::planes_
        std::size_t firstDrawn;     // its planes in Workspace::drawn_
        std::vector<AxisTap> rows;  // axisTap(y, s, H) for every row y, worked out once
    };
    struct LatticePlane {
        const float* data;
        std::size_t rowStride;
    };
    void initLevels(int zoom);
    // Lattice plane k as level `li` reads it (rows [0, ly), columns [0, lx)): in place for a
    // stored volume, drawn into the workspace (unless it is there already) for a lattice.
    LatticePlane latticePlane(std::size_t li, int k, Workspace& workspace) const;
    void interpolateAlongZ(std::size_t li, int z, Workspace& workspace) const;

    NoiseSize size_;
    const NoiseVolume* volume_ = nullptr;
    const RandomLattice* lattice_ = nullptr;
    std::vector<Level> levels_;  // s = Z, Z/2, ..., 1
    float normalise_ = 0.0f;     // 1 / (2 * zoom), exact
    std::size_t planeFloats_ = 0;
};

// Whole float volumes of the turbulence, the z slices shared out over `threads` threads
// (0 = hardware_concurrency()). fillTurbulence reuses out.values' storage when it already holds
// the right number of values; `out` must not be `random`.
NoiseVolume turbulenceVolume(const NoiseVolume& random, int zoom = kDefaultNoiseZoom,
                             int threads = 0);
void fillTurbulence(const NoiseVolume& random, int zoom, NoiseVolume& out, int threads = 0);
void fillTurbulence(const RandomLattice& random, int zoom, NoiseVolume& out, int threads = 0);
// Convenience: the turbulence of randomVolume(size, seed).
NoiseVolume turbulenceVolume(NoiseSize size, std::uint32_t seed = kDefaultNoiseSeed,
                             int zoom = kDefaultNoiseZoom);

// Streams a volume as half floats (half_float.hpp), slab by slab: a slab is a few consecutive z
// slices (about 256 KiB of halves), made by one thread, and handed to consume(z0, depth, halves)
// (depth slices from z0, each width * height halves, x fastest) on the calling thread, in z
// order, as soon as it and the slabs before it are done. `threads` threads (0 =
// hardware_concurrency()) make the slabs; the calling thread makes them too when it has none to
// hand on. At most threads + 1 slabs exist at once, whatever the volume's size.
// make(z, worker, scratch) returns slice z as floats: written into scratch (width * height
// floats, the worker's own) or found elsewhere. Exceptions from make or consume reach the caller
// once every thread has stopped.
using SliceMaker = std::function<const float*(int z, int worker, float* scratch)>;
using HalfSlabConsumer = std::function<void(int z0, int depth, const std::uint16_t* halves)>;
void streamHalfSlabs(NoiseSize size, const SliceMaker& make, const HalfSlabConsumer& consume,
                     int threads = 0);

// Optionally changes each z slice of floats before it becomes halves (e.g. a later chapter
// mixing its waves into the turbulence); runs on the making threads.
using SliceFinish = std::function<void(int z, float* slice)>;

// The turbulence of `slices`, streamed as halves: what a chapter's 3D texture needs.
void streamTurbulenceHalves(const TurbulenceSlices& slices, const HalfSlabConsumer& consume,
                            const SliceFinish& finish = {}, int threads = 0);

}  // namespace water
