#include "common/core/frame_clock.hpp"

#include <cmath>

#include <algorithm>

namespace water {

FrameClock FrameClock::fromOptions(std::optional<double> fixedTime, bool stepped) {
    if (fixedTime) {
        return FrameClock(Mode::Fixed, *fixedTime);
    }
    return FrameClock(stepped ? Mode::Stepped : Mode::Real);
}

FrameClock::FrameClock(Mode mode, double fixedTime) : mode_(mode), fixedTime_(fixedTime) {}

FrameTimes FrameClock::tick(double wallSeconds) {
    const bool first = frames_ == 0;
    // The first frame has no previous one: it counts as one step, as a stepped frame would.
    const double wallDelta = first ? kStep : std::max(wallSeconds - lastWall_, 0.0);
    lastWall_ = wallSeconds;
    ++frames_;

    FrameTimes times;
    times.wallDelta = wallDelta;
    switch (mode_) {
        case Mode::Fixed:
            times.time = fixedTime_;
            times.delta = 0.0;
            break;
        case Mode::Stepped:
            times.time = static_cast<double>(frames_ - 1) * kStep;
            times.delta = first ? 0.0 : kStep;
            break;
        case Mode::Real: {
            double advance = first || paused_ ? 0.0 : wallDelta;
            if (paused_ && pendingSteps_ > 0) {
                advance = kStep * pendingSteps_;
            }
            pendingSteps_ = 0;
            time_ += advance;
            times.time = time_;
            times.delta = advance;
            break;
        }
    }
    return times;
}

void FrameClock::togglePause() {
    if (mode_ == Mode::Real) {
        paused_ = !paused_;
        pendingSteps_ = 0;
    }
}

void FrameClock::step() {
    if (mode_ == Mode::Real && paused_) {
        ++pendingSteps_;
    }
}

void FrameClock::setTime(double seconds) {
    if (mode_ == Mode::Fixed) {
        fixedTime_ = seconds;
    } else if (mode_ == Mode::Real) {
        time_ = seconds;
    }
}

double ScaledClock::at(double clock, double speed) {
    if (!started_) {
        started_ = true;
        speed_ = speed;
    } else if (speed != speed_) {
        base_ += (clock - from_) * speed_;  // where the old speed had got to
        from_ = clock;
        speed_ = speed;
    }
    return base_ + (clock - from_) * speed_;
}

namespace {

// x modulo period, in [0, period).
double wrapped(double x, double period) {
    const double r = std::fmod(x, period);
    return r < 0.0 ? r + period : r;
}

// elapsed * speed modulo period, without forming elapsed * speed.
double scaledPhase(double elapsed, double speed, double period) {
    if (speed == 0.0) {
        return 0.0;
    }
    return wrapped(wrapped(elapsed, period / std::abs(speed)) * speed, period);
}

}  // namespace

double ScaledClock::atPeriodic(double clock, double speed, double period) {
    if (!started_) {
        started_ = true;
        speed_ = speed;
    } else if (speed != speed_) {
        base_ = wrapped(base_ + scaledPhase(clock - from_, speed_, period), period);
        from_ = clock;
        speed_ = speed;
    }
    return wrapped(base_ + scaledPhase(clock - from_, speed_, period), period);
}

}  // namespace water
