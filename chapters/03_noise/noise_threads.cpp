// The fast path on all cores: whole turbulence volumes, and volumes streamed slab by slab (see
// fast_noise.hpp).
#include "chapters/03_noise/fast_noise.hpp"
#include "chapters/03_noise/half_float.hpp"

#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <system_error>
#include <thread>

namespace water {

namespace {

int workerCount(int threads, int depth) {
    const int wanted =
        threads > 0 ? threads : static_cast<int>(std::thread::hardware_concurrency());
    return std::clamp(wanted, 1, depth);
}

// Runs work(worker) for worker = 0, 1, ..., workers - 1, worker 0 on the calling thread, and
// returns when all of them have finished. The work is meant to be shared out as it goes, so if
// the system refuses a thread the others simply do more of it. The first exception a worker
// throws is rethrown here, after every thread has stopped.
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

// Every slice of `slices` into `out`, the slices taken in turn by whichever thread is free.
void fillFromSlices(const TurbulenceSlices& slices, NoiseVolume& out, int threads) {
    const NoiseSize size = slices.size();
    if (out.values.size() != volumeTexels(size)) {
        out.values.assign(volumeTexels(size), 0.0f);
    }
    out.width = size.width;
    out.height = size.height;
    out.depth = size.depth;
    const int workers = workerCount(threads, size.depth);
    std::atomic<int> next{0};
    runWorkers(workers, [&](int) {
        TurbulenceSlices::Workspace workspace = slices.workspace();
        for (int z = next++; z < size.depth; z = next++) {
            slices.compute(z, out.values.data() + sliceTexels(size) * static_cast<std::size_t>(z),
                           workspace);
        }
    });
}

// The halves of one slab: about 256 KiB, a few slices.
constexpr std::size_t kSlabBytes = std::size_t{256} << 10;

// The schedule of streamHalfSlabs. Slab i is made into ring slot i % slots, so it may only be
// started once slab i - slots has been handed on; slabs are handed on in order.
class SlabSchedule {
  public:
    SlabSchedule(int slabs, int slots)
        : slabs_(slabs), slots_(slots), done_(static_cast<std::size_t>(slabs), false) {}

    // For a worker: the next slab to make, or -1 when there are none (or it failed).
    int claim() {
        std::unique_lock<std::mutex> lock(mutex_);
        changed_.wait(lock, [&] { return failed_ || next_ >= slabs_ || startable(); });
        return failed_ || next_ >= slabs_ ? -1 : next_++;
    }
    void finished(int slab) {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            done_[static_cast<std::size_t>(slab)] = true;
        }
        changed_.notify_all();
    }
    void fail() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            failed_ = true;
        }
        changed_.notify_all();
    }

    // For the calling thread: waits until the next slab in order is done (to hand it on) or one
    // can be started (to make it).
    struct Task {
        enum Kind { handOn, make, none } kind;
        int slab;
    };
    Task nextTask() {
        std::unique_lock<std::mutex> lock(mutex_);
        for (;;) {
            if (failed_ || handedOn_ >= slabs_) {
                return {Task::none, -1};
            }
            if (done_[static_cast<std::size_t>(handedOn_)]) {
                return {Task::handOn, handedOn_};
            }
            if (next_ < slabs_ && startable()) {
                return {Task::make, next_++};
            }
            changed_.wait(lock);
        }
    }
    void handedOn() {
        {
            const std::lock_guard<std::mutex> lock(mutex_);
            ++handedOn_;
        }
        changed_.notify_all();
    }

  private:
    bool startable() const { return next_ < handedOn_ + slots_; }

    std::mutex mutex_;
    std::condition_variable changed_;
    const int slabs_, slots_;
    std::vector<bool> done_;
    int next_ = 0;      // the next slab to start
    int handedOn_ = 0;  // slabs handed on so far
    bool failed_ = false;
};

}  // namespace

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
    const RandomLattice random(size, seed);
    NoiseVolume out;
    fillTurbulence(random, zoom, out);
    return out;
}

void streamHalfSlabs(NoiseSize size, const SliceMaker& make, const HalfSlabConsumer& consume,
                     int threads) {
    checkNoiseSize(size);
    const std::size_t sliceHalves = sliceTexels(size);
    const int slabDepth =
        static_cast<int>(std::clamp<std::size_t>(kSlabBytes / (sliceHalves * sizeof(std::uint16_t)),
                                                 1, static_cast<std::size_t>(size.depth)));
    const int slabs = (size.depth + slabDepth - 1) / slabDepth;
    const int workers = workerCount(threads, slabs);
    const int slots = workers + 1;  // one being handed on while every worker makes one
    const std::size_t slabHalves = sliceHalves * static_cast<std::size_t>(slabDepth);
    std::vector<std::uint16_t> ring(slabHalves * static_cast<std::size_t>(slots));
    auto slot = [&](int slab) {
        return ring.data() + slabHalves * static_cast<std::size_t>(slab % slots);
    };
    auto depthOf = [&](int slab) { return std::min(slabDepth, size.depth - slab * slabDepth); };

    SlabSchedule schedule(slabs, slots);
    auto makeSlab = [&](int slab, int worker, std::vector<float>& scratch) {
        std::uint16_t* halves = slot(slab);
        for (int dz = 0; dz < depthOf(slab); ++dz) {
            const float* values = make(slab * slabDepth + dz, worker, scratch.data());
            halvesFromFloats(values, halves + sliceHalves * static_cast<std::size_t>(dz),
                             sliceHalves);
        }
        schedule.finished(slab);
    };
    runWorkers(workers, [&](int worker) {
        try {
            std::vector<float> scratch(sliceHalves);
            if (worker != 0) {
                for (int slab = schedule.claim(); slab >= 0; slab = schedule.claim()) {
                    makeSlab(slab, worker, scratch);
                }
                return;
            }
            // The calling thread hands the slabs on in order, and makes one when it must wait.
            using Task = SlabSchedule::Task;
            for (Task task = schedule.nextTask(); task.kind != Task::none;
                 task = schedule.nextTask()) {
                if (task.kind == Task::make) {
                    makeSlab(task.slab, worker, scratch);
                } else {
                    consume(task.slab * slabDepth, depthOf(task.slab), slot(task.slab));
                    schedule.handedOn();
                }
            }
        } catch (...) {
            schedule.fail();  // stops the others
            throw;
        }
    });
}

void streamTurbulenceHalves(const TurbulenceSlices& slices, const HalfSlabConsumer& consume,
                            const SliceFinish& finish, int threads) {
    const NoiseSize size = slices.size();
    const int workers = workerCount(threads, size.depth);
    // Each made by its own thread when it starts, so that the threads share the first touch.
    std::vector<std::optional<TurbulenceSlices::Workspace>> workspaces(
        static_cast<std::size_t>(workers));
    streamHalfSlabs(
        size,
        [&](int z, int worker, float* scratch) {
            auto& workspace = workspaces[static_cast<std::size_t>(worker)];
            if (!workspace) {
                workspace = slices.workspace();
            }
            slices.compute(z, scratch, *workspace);
            if (finish) {
                finish(z, scratch);
            }
            return static_cast<const float*>(scratch);
        },
        consume, workers);
}

}  // namespace water
