// What time a frame shows. Pure C++ (the run loop in common/app/app.cpp feeds it the wall
// clock), so the rules are unit-tested:
//
//   Fixed    --time T: every frame at T, so one picture can be rendered again exactly;
//   Stepped  headless or --benchmark without --time: frame i at i/60 s, so the same arguments
//            give the same frames on any machine, however fast;
//   Real     in a window: the wall clock since the first frame, which can be paused and
//            stepped one 1/60 s frame at a time (keys P and N).
//
// `delta` is how far the animation moved since the previous frame (0 when fixed or paused):
// what a simulation steps by. `wallDelta` is the real time between frames: what the camera
// moves by, so it can be flown while the animation is paused.
#pragma once

#include <optional>

namespace water {

struct FrameTimes {
    double time = 0.0;       // seconds on the animation clock
    double delta = 0.0;      // animation seconds since the previous frame
    double wallDelta = 0.0;  // real seconds since the previous frame
};

class FrameClock {
  public:
    enum class Mode { Fixed, Stepped, Real };
    static constexpr double kStep = 1.0 / 60.0;  // a stepped frame, and one press of N

    // --time gives Fixed; otherwise Stepped when nothing is shown in real time, else Real.
    static FrameClock fromOptions(std::optional<double> fixedTime, bool stepped);

    explicit FrameClock(Mode mode, double fixedTime = 0.0);

    // The times of the next frame. `wallSeconds` is the real clock (any origin; only its
    // differences count). The first frame is at time 0 (or the fixed time), deltas kStep.
    FrameTimes tick(double wallSeconds);

    // Real mode only: stops or restarts the animation clock; step() advances a paused clock by
    // one kStep at the next tick. Both do nothing in the other modes.
    void togglePause();
    void step();
    // Moves the animation clock to `seconds` (a page's time slider): the fixed time in Fixed
    // mode, the running clock in Real mode. Does nothing in Stepped mode.
    void setTime(double seconds);
    bool paused() const { return paused_; }
    Mode mode() const { return mode_; }

  private:
    Mode mode_;
    double fixedTime_;
    long frames_ = 0;
    double time_ = 0.0;
    double lastWall_ = 0.0;
    bool paused_ = false;
    int pendingSteps_ = 0;
};

// The clock at a speed that can change while it runs (chapter 07's animation.speed): it moves
// `speed` seconds per second of the clock it is given, and a change of speed takes effect from
// the clock's time of the change, so the value never jumps. Until the first change it is
// clock * speed, so --time T with --set animation.speed=S shows T * S.
class ScaledClock {
  public:
    double at(double clock, double speed);
    // The same, wrapped into [0, period), for what repeats with that period (the waves loop
    // every 2 pi s): computed from the clock modulo period / speed, so that no clock and no
    // speed, however large, overflows or loses the phase to rounding on the way. At the same
    // clock times and speeds it is at(clock, speed) modulo period. (A clock is read with one of
    // the two, always the same.)
    double atPeriodic(double clock, double speed, double period);

  private:
    bool started_ = false;
    double speed_ = 1.0;
    double base_ = 0.0;  // the value at clock from_
    double from_ = 0.0;
};

}  // namespace water
