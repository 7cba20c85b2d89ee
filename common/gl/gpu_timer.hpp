// GPU time per named render pass, measured with timer queries (GL_TIME_ELAPSED, core in
// OpenGL 3.3), read back without stalling the pipeline.
//
// A software renderer such as Mesa's llvmpipe draws a framebuffer's commands in one go when
// they are flushed, so its timer queries only separate passes that draw into different
// framebuffers. Benchmarks therefore also finish each pass (glFinish before and after it)
// and time it on the clock: slower overall, but an honest cost per pass on any driver.
// In the browser only that clock time exists: WebGL2 has no timer queries of its own.
#pragma once

#include "common/gl/gl_objects.hpp"

#include <chrono>
#include <string>
#include <utility>
#include <vector>

namespace water {

// Waits until the GPU has carried out every command given so far: glFinish on the desktop. In
// the browser finish() returns at once (WebGL runs the commands in another process), so there
// a one-pixel read of the bound framebuffer stands in: it cannot return before that picture is
// drawn.
void finishGpu();

class GpuTimer {
  public:
    // Measures the GPU time between construction and destruction of the scope. Passes are
    // timed one after another; they must not nest.
    class Scope {
      public:
        Scope(GpuTimer& timer, const std::string& pass);
        ~Scope();
        Scope(const Scope&) = delete;
        Scope& operator=(const Scope&) = delete;

      private:
        GpuTimer& timer_;
        std::size_t pass_;
        std::chrono::steady_clock::time_point start_;
    };

    // Benchmarks: finish every pass and time it on the clock as well.
    void setFinishEachPass(bool finish) { finishEachPass_ = finish; }

    Scope pass(const std::string& name) { return Scope(*this, prefix_ + name); }

    // Put before every pass name from now on: compare mode times the chapter's second render
    // (its lesson switched off) as passes of their own, "off:reflection", ...
    void setPassPrefix(std::string prefix) { prefix_ = std::move(prefix); }

    // Reads every finished query. With wait = true it blocks until all are finished
    // (benchmarks call it after glFinish).
    void collect(bool wait);

    struct PassTimes {
        std::string name;
        std::vector<double> milliseconds;          // timer query, one sample per frame
        std::vector<double> finishedMilliseconds;  // clock, with finishEachPass
    };
    const std::vector<PassTimes>& passes() const { return passes_; }

    // Forgets every sample taken so far, keeping the passes in their order: a benchmark's warm-up
    // frame (shader compilation, uploads) is not counted. Call it after collect(true).
    void discardSamples();

    // For the UI: the latest sample of a pass, or a negative value if none yet.
    double latest(const std::string& name) const;

  private:
    struct Pending {
        std::size_t pass;
        Query query;
    };
    std::size_t passIndex(const std::string& name);
    std::vector<PassTimes> passes_;
    std::vector<Pending> pending_;
    std::vector<Query> spare_;
    bool active_ = false;
    bool finishEachPass_ = false;
    std::string prefix_;
};

}  // namespace water
