// Benchmark: the fast noise generator (chapters/03_noise/fast_noise.hpp) against the literal
// reference (one turbulenceAt call per texel, single thread), in the same run, on the same random
// lattice; the lesson's own code (noise.cpp) is timed beside them. Exits 1 if the fast values
// differ from the reference by more than 1e-5 anywhere, or the half-float texture values by more
// than 2^-12.
//
//   bench_noise [--size N] [--runs R]    (N a power of two in 16..256, default 256; R runs of
//                                         each fresh-process measurement, default 7)
//
// The headline is what a chapter pays: each fast measurement runs in a FRESH child process
// (this program again, with --child), so it includes allocating the memory and the kernel's
// page faults on first touching it, as at a chapter's start-up. The median over R children
// is reported. Two ways of making the volume are timed:
//   streamed  RandomLattice + streamTurbulenceHalves: the halves a 3D texture needs, made slab
//             by slab, with no volume of floats or halves in between (the driver's own copy of
//             the texture is not in it: scripts/benchmark.sh measures whole start-ups);
//   stored    randomVolume + turbulenceVolume: both stages as 64 MiB float volumes.
// Then the computation alone, with its storage reused, in this process.
//
// Build with -O2. The last line of output is always
//   speedup: <ratio>x (reference <t> s, fast <t> ms, N^3, zoom 32)
// with the streamed figure as "fast".
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <sys/resource.h>
#include <unistd.h>
#endif

#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"
#include "tests/noise_reference.hpp"

namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
    return std::chrono::duration<double>(Clock::now() - start).count();
}

struct Options {
    int size = 256;
    int runs = 7;
    std::string child;  // empty: the parent
};

int parseInt(const char* text, const std::string& flag, int lo, int hi) {
    char* end = nullptr;
    const long n = std::strtol(text, &end, 10);
    if (end == text || *end != '\0' || n < lo || n > hi) {
        throw std::invalid_argument(flag + ": bad value '" + text + "' (expected " +
                                    std::to_string(lo) + ".." + std::to_string(hi) + ")");
    }
    return static_cast<int>(n);
}

Options parseOptions(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string arg = argv[i];
        if (arg == "--size" && i + 1 < argc) {
            o.size = parseInt(argv[++i], arg, water::kMinNoiseSize, water::kMaxNoiseSize);
        } else if (arg == "--runs" && i + 1 < argc) {
            o.runs = parseInt(argv[++i], arg, 1, 1000);
        } else if (arg == "--child" && i + 1 < argc) {
            o.child = argv[++i];
        } else {
            throw std::invalid_argument(
                "usage: bench_noise [--size N] [--runs R]  (unknown argument '" + arg + "')");
        }
    }
    return o;
}

// Peak resident memory, minor page faults and CPU time of this process so far.
struct Usage {
    long peakKiB = 0;
    long minorFaults = 0;
    double cpuSeconds = 0.0;
};
Usage usage() {
    Usage u;
#if defined(__unix__) || defined(__APPLE__)
    rusage r{};
    getrusage(RUSAGE_SELF, &r);
    u.peakKiB = r.ru_maxrss;
#if defined(__APPLE__)
    u.peakKiB /= 1024;  // bytes there
#endif
    u.minorFaults = r.ru_minflt;
    u.cpuSeconds = static_cast<double>(r.ru_utime.tv_sec + r.ru_stime.tv_sec) +
                   1e-6 * static_cast<double>(r.ru_utime.tv_usec + r.ru_stime.tv_usec);
#endif
    return u;
}

// In a child: makes the volume one way, from nothing, as the halves a texture upload takes,
// and prints one line
//   seconds <t> cpu <t> faults <n> peak_kib <k> mean <m>
// where cpu (user + system, all threads), faults and peak count the whole (fresh) process
// and mean (of a sample of the halves' bit patterns) checks that both ways give the same
// halves (the parent compares all values of the two ways too).
int runChild(const Options& o) {
    const water::NoiseSize size{o.size, o.size, o.size};
    const int zoom = std::min(water::kDefaultNoiseZoom, o.size);
    const std::uint32_t seed = water::kDefaultNoiseSeed;
    const std::size_t sliceHalves =
        static_cast<std::size_t>(o.size) * static_cast<std::size_t>(o.size);
    std::uint64_t sum = 0;
    // Stands in for the upload: reads every cache line of halves (one half of each 64 bytes,
    // which costs well under a millisecond for 256^3).
    std::size_t summed = 0;
    auto checksum = [&](int, int depth, const std::uint16_t* halves) {
        const std::size_t n = static_cast<std::size_t>(depth) * sliceHalves;
        for (std::size_t i = 0; i < n; i += 32) {
            sum += halves[i];
            ++summed;
        }
    };
    const auto start = Clock::now();
    if (o.child == "streamed") {
        // What NoiseTexture::build does, without the GL calls.
        const water::RandomLattice lattice(size, seed);
        water::streamTurbulenceHalves(water::TurbulenceSlices(lattice, zoom), checksum);
    } else if (o.child == "stored") {
        // What randomVolume, fillTurbulence and makeNoiseTexture do, without the GL calls.
        const water::NoiseVolume random = water::randomVolume(size, seed);
        const water::NoiseVolume turbulence = water::turbulenceVolume(random, zoom);
        water::streamHalfSlabs(
            size,
            [&](int z, int, float*) {
                return turbulence.values.data() + sliceHalves * static_cast<std::size_t>(z);
            },
            checksum);
    } else {
        throw std::invalid_argument("--child: unknown measurement '" + o.child + "'");
    }
    const double seconds = secondsSince(start);
    const Usage u = usage();
    std::printf("seconds %.6f cpu %.6f faults %ld peak_kib %ld mean %.6f\n", seconds, u.cpuSeconds,
                u.minorFaults, u.peakKiB, static_cast<double>(sum) / static_cast<double>(summed));
    return 0;
}

// This program's own path, to start it again as a child.
std::string selfPath(const char* argv0) {
#if defined(__linux__)
    std::array<char, 4096> buffer{};
    const ssize_t n = readlink("/proc/self/exe", buffer.data(), buffer.size() - 1);
    if (n > 0) {
        return std::string(buffer.data(), static_cast<std::size_t>(n));
    }
#endif
    return argv0;
}

std::string shellQuoted(const std::string& s) {
    std::string q = "'";
    for (const char c : s) {
        q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    }
    return q + "'";
}

struct ChildResult {
    double seconds = 0.0;
    double cpu = 0.0;
    long faults = 0;
    long peakKiB = 0;
    double mean = 0.0;
};

ChildResult runInChild(const std::string& self, const std::string& what, int size) {
    const std::string command =
        shellQuoted(self) + " --child " + what + " --size " + std::to_string(size);
    std::FILE* pipe = popen(command.c_str(), "r");
    if (pipe == nullptr) {
        throw std::runtime_error("cannot start " + command);
    }
    ChildResult r;
    const int fields = std::fscanf(pipe, "seconds %lf cpu %lf faults %ld peak_kib %ld mean %lf",
                                   &r.seconds, &r.cpu, &r.faults, &r.peakKiB, &r.mean);
    if (pclose(pipe) != 0 || fields != 5) {
        throw std::runtime_error("the child measurement failed: " + command);
    }
    return r;
}

// Runs the child `runs` times; returns the run with the median time.
ChildResult medianOfChildren(const std::string& self, const std::string& what, const Options& o) {
    std::vector<ChildResult> results;
    for (int i = 0; i < o.runs; ++i) {
        results.push_back(runInChild(self, what, o.size));
    }
    std::sort(results.begin(), results.end(),
              [](const ChildResult& a, const ChildResult& b) { return a.seconds < b.seconds; });
    return results[results.size() / 2];
}

template <typename Work>
double bestOf(int runs, const Work& work) {
    double best = 1e30;
    for (int i = 0; i < runs; ++i) {
        const auto start = Clock::now();
        work();
        best = std::min(best, secondsSince(start));
    }
    return best;
}

struct Setting {
    water::NoiseSize size;
    int zoom;
    std::uint32_t seed;
    int runs;
};

// What a chapter pays, each way in a fresh process. False if the two ways differ.
bool measureFreshProcesses(const Options& o, const char* argv0, ChildResult& streamed,
                           ChildResult& stored) {
    const std::string self = selfPath(argv0);
    streamed = medianOfChildren(self, "streamed", o);
    stored = medianOfChildren(self, "stored", o);
    std::printf("fresh process, median of %d (allocation and first touch included):\n", o.runs);
    std::printf(
        "  streamed (lattice + halves): %6.1f ms (CPU %6.1f ms), %5ld page faults, "
        "peak %3ld MiB\n",
        streamed.seconds * 1e3, streamed.cpu * 1e3, streamed.faults, streamed.peakKiB / 1024);
    std::printf(
        "  stored (two float volumes):  %6.1f ms (CPU %6.1f ms), %5ld page faults, "
        "peak %3ld MiB\n",
        stored.seconds * 1e3, stored.cpu * 1e3, stored.faults, stored.peakKiB / 1024);
    if (std::abs(streamed.mean - stored.mean) > 1e-9 * stored.mean) {
        std::printf("FAIL: the streamed and stored halves differ (means %.6f, %.6f)\n",
                    streamed.mean, stored.mean);
        return false;
    }
    return true;
}

// The computation alone, storage reused; `fast` gets the turbulence. False if the ways differ.
bool measureInProcess(const Setting& t, const water::NoiseVolume& random,
                      water::NoiseVolume& fast) {
    water::fillTurbulence(random, t.zoom, fast);
    const double reusedStored =
        bestOf(t.runs, [&] { water::fillTurbulence(random, t.zoom, fast); });
    const water::RandomLattice lattice(t.size, t.seed);
    const water::TurbulenceSlices slices(lattice, t.zoom);
    const double reusedStreamed = bestOf(t.runs, [&] {
        water::streamTurbulenceHalves(slices, [](int, int, const std::uint16_t*) {});
    });
    const double latticeOnly = bestOf(t.runs, [&] { water::RandomLattice again(t.size, t.seed); });
    std::printf("this process, storage reused, best of %d:\n", t.runs);
    std::printf("  turbulence from a stored lattice: %6.2f ms (all threads)\n", reusedStored * 1e3);
    std::printf(
        "  streamed halves from a lattice:   %6.2f ms (all threads; the lattice itself "
        "%.2f ms more)\n",
        reusedStreamed * 1e3, latticeOnly * 1e3);
    water::NoiseVolume one;
    const double oneThread = bestOf(3, [&] { water::fillTurbulence(random, t.zoom, one, 1); });
    std::printf("  turbulence, 1 thread:             %6.2f ms\n", oneThread * 1e3);
    if (one.values != fast.values) {
        std::printf("FAIL: single-threaded result differs from multi-threaded\n");
        return false;
    }
    water::NoiseVolume fromLattice;
    water::fillTurbulence(lattice, t.zoom, fromLattice);
    if (fromLattice.values != fast.values) {
        std::printf("FAIL: the turbulence from a RandomLattice differs from a stored lattice\n");
        return false;
    }
    return true;
}

// The lesson's code as written (noise.cpp), slice by slice, single thread, one run.
void measureLesson(const Setting& t, const water::NoiseVolume& random,
                   const water::NoiseVolume& fast) {
    const auto start = Clock::now();
    float worst = 0.0f;
    for (int z = 0; z < t.size.depth; ++z) {
        const std::vector<float> slice = water::turbulenceSlice(random, t.zoom, z);
        for (std::size_t i = 0; i < slice.size(); ++i) {
            const float v = fast.values[slice.size() * static_cast<std::size_t>(z) + i];
            worst = std::max(worst, std::abs(slice[i] - v));
        }
    }
    std::printf(
        "lesson (noise.cpp): %.3f s (turbulence, 1 thread, one run), max |fast - lesson| %.3g\n",
        secondsSince(start), static_cast<double>(worst));
}

// The literal reference, stages 1 to 4: one call per texel, single thread, one run. Returns its
// time, or a negative number if the fast values are not within 1e-5 of it (or their halves not
// within 2^-12).
double measureReference(const Setting& t, const water::NoiseVolume& fast) {
    const auto start = Clock::now();
    const water::NoiseVolume refRandom = water::reference::randomVolume(t.size, t.seed);
    const water::NoiseVolume ref = water::reference::turbulenceVolume(refRandom, t.zoom);
    const double reference = secondsSince(start);
    std::printf("reference:        %.3f s (random and turbulence, 1 thread, one run)\n", reference);

    double maxDiff = 0.0, maxHalfError = 0.0, maxHalfRelative = 0.0, checksum = 0.0;
    for (std::size_t i = 0; i < ref.values.size(); ++i) {
        const double v = static_cast<double>(fast.values[i]);
        checksum += v;
        maxDiff = std::max(maxDiff, std::abs(static_cast<double>(ref.values[i]) - v));
        const double h =
            static_cast<double>(water::floatFromHalf(water::halfFromFloat(fast.values[i])));
        maxHalfError = std::max(maxHalfError, std::abs(h - v));
        if (v > 0.0) {
            maxHalfRelative = std::max(maxHalfRelative, std::abs(h - v) / v);
        }
    }
    std::printf("mean value:       %.6f\n", checksum / static_cast<double>(fast.values.size()));
    std::printf("max |fast - ref|: %.3g\n", maxDiff);
    std::printf(
        "half floats (the texture): max error %.3g, relative %.3g; one 8-bit pixel step "
        "is %.3g\n",
        maxHalfError, maxHalfRelative, 1.0 / 255.0);
    if (!(maxDiff <= 1e-5)) {
        std::printf("FAIL: max difference %.3g exceeds 1e-5\n", maxDiff);
        return -1.0;
    }
    if (!(maxHalfError <= 0x1p-12)) {
        std::printf("FAIL: half-float error %.3g exceeds 2^-12\n", maxHalfError);
        return -1.0;
    }
    return reference;
}

int runParent(const Options& o, const char* argv0) {
    const int n = o.size;
    const Setting t{
        {n, n, n}, std::min(water::kDefaultNoiseZoom, n), water::kDefaultNoiseSeed, o.runs};
#if (defined(__GNUC__) || defined(__clang__)) && !defined(__OPTIMIZE__)
    std::printf("warning: built without optimisation; build with -O2 for meaningful timings\n");
#endif
    std::printf("noise benchmark: %d^3, zoom %d, seed %u, %u hardware threads\n", n, t.zoom,
                static_cast<unsigned>(t.seed), std::thread::hardware_concurrency());

    ChildResult streamed, stored;
    if (!measureFreshProcesses(o, argv0, streamed, stored)) {
        return 1;
    }
    const water::NoiseVolume random = water::randomVolume(t.size, t.seed);
    water::NoiseVolume fast;
    if (!measureInProcess(t, random, fast)) {
        return 1;
    }
    measureLesson(t, random, fast);
    const double reference = measureReference(t, fast);
    if (reference < 0.0) {
        return 1;
    }
    std::printf("stored path in a fresh process: %.1fx the reference\n",
                reference / stored.seconds);
    const double speedup = reference / streamed.seconds;
    if (speedup < 50.0) {
        std::printf("note: below the 50x target (is the machine busy?)\n");
    }
    std::printf("speedup: %.1fx (reference %.3f s, fast %.2f ms, %d^3, zoom %d)\n", speedup,
                reference, streamed.seconds * 1e3, n, t.zoom);
    return 0;
}

}  // namespace

int main(int argc, char** argv) {
    try {
        const Options o = parseOptions(argc, argv);
        return o.child.empty() ? runParent(o, argv[0]) : runChild(o);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_noise: %s\n", e.what());
        return 2;
    }
}
