#include "common/gl/gpu_timer.hpp"

#include <stdexcept>

namespace water {

void finishGpu() {
#ifdef __EMSCRIPTEN__
    GLubyte pixel[4];
    glReadPixels(0, 0, 1, 1, GL_RGBA, GL_UNSIGNED_BYTE, pixel);
#else
    glFinish();
#endif
}

GpuTimer::Scope::Scope(GpuTimer& timer, const std::string& pass)
    : timer_(timer), pass_(timer.passIndex(pass)) {
    if (timer_.active_) {
        throw std::logic_error("GPU timer scopes must not nest (pass " + pass + ")");
    }
    if (timer_.finishEachPass_) {
        finishGpu();  // what came before is not this pass's cost
        start_ = std::chrono::steady_clock::now();
    }
#ifndef __EMSCRIPTEN__  // WebGL2 has no GL_TIME_ELAPSED (only an extension, often refused)
    Query query;
    if (timer_.spare_.empty()) {
        query = makeQuery();
    } else {
        query = std::move(timer_.spare_.back());
        timer_.spare_.pop_back();
    }
    glBeginQuery(GL_TIME_ELAPSED, query.id());
    timer_.pending_.push_back(Pending{pass_, std::move(query)});
#endif
    timer_.active_ = true;
}

GpuTimer::Scope::~Scope() {
#ifndef __EMSCRIPTEN__
    glEndQuery(GL_TIME_ELAPSED);
#endif
    timer_.active_ = false;
    if (timer_.finishEachPass_) {
        finishGpu();
        const std::chrono::duration<double, std::milli> elapsed =
            std::chrono::steady_clock::now() - start_;
        timer_.passes_[pass_].finishedMilliseconds.push_back(elapsed.count());
    }
}

std::size_t GpuTimer::passIndex(const std::string& name) {
    for (std::size_t i = 0; i < passes_.size(); ++i) {
        if (passes_[i].name == name) {
            return i;
        }
    }
    passes_.push_back(PassTimes{name, {}, {}});
    return passes_.size() - 1;
}

void GpuTimer::collect(bool wait) {
#ifndef __EMSCRIPTEN__  // (no queries there: nothing is pending)
    std::size_t done = 0;
    for (; done < pending_.size(); ++done) {
        const GLuint id = pending_[done].query.id();
        if (!wait) {
            GLint available = 0;
            glGetQueryObjectiv(id, GL_QUERY_RESULT_AVAILABLE, &available);
            if (available == 0) {
                break;  // queries finish in order
            }
        }
        GLuint64 nanoseconds = 0;
        glGetQueryObjectui64v(id, GL_QUERY_RESULT, &nanoseconds);
        passes_[pending_[done].pass].milliseconds.push_back(static_cast<double>(nanoseconds) *
                                                            1e-6);
        spare_.push_back(std::move(pending_[done].query));
    }
    pending_.erase(pending_.begin(), pending_.begin() + static_cast<std::ptrdiff_t>(done));
#endif
    // Keep the UI's history short when nobody benchmarks.
    for (PassTimes& pass : passes_) {
        if (!wait && pass.milliseconds.size() > 240) {
            pass.milliseconds.erase(pass.milliseconds.begin(), pass.milliseconds.end() - 120);
        }
    }
}

void GpuTimer::discardSamples() {
    for (PassTimes& pass : passes_) {
        pass.milliseconds.clear();
        pass.finishedMilliseconds.clear();
    }
}

double GpuTimer::latest(const std::string& name) const {
    for (const PassTimes& pass : passes_) {
        if (pass.name == name && !pass.milliseconds.empty()) {
            return pass.milliseconds.back();
        }
    }
    return -1.0;
}

}  // namespace water
