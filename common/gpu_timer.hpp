// GPU time per named render pass, measured with timer queries (GL_TIME_ELAPSED, core in
// OpenGL 3.3), read back without stalling the pipeline.
#pragma once

#include "common/gl_objects.hpp"

#include <string>
#include <vector>

namespace water {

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
    };

    Scope pass(const std::string& name) { return Scope(*this, name); }

    // Reads every finished query. With wait = true it blocks until all are finished
    // (benchmarks call it after glFinish).
    void collect(bool wait);

    struct PassTimes {
        std::string name;
        std::vector<double> milliseconds;  // one sample per frame measured
    };
    const std::vector<PassTimes>& passes() const { return passes_; }
    void clear();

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
};

}  // namespace water
