// The frame clock: what time each frame shows with --time, headless, and in a window.
#include "common/core/frame_clock.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

using namespace water;
using Approx = Catch::Detail::Approx;

TEST_CASE("frame clock: --time fixes every frame at that time, nothing moves", "[clock]") {
    FrameClock clock = FrameClock::fromOptions(2.5, true);
    CHECK(clock.mode() == FrameClock::Mode::Fixed);
    for (double wall : {100.0, 100.5, 103.0}) {
        const FrameTimes t = clock.tick(wall);
        CHECK(t.time == 2.5);
        CHECK(t.delta == 0.0);
    }
    clock.togglePause();  // no effect on a fixed clock
    CHECK_FALSE(clock.paused());
}

TEST_CASE("frame clock: headless frames step 1/60 s whatever the wall clock does", "[clock]") {
    FrameClock clock = FrameClock::fromOptions(std::nullopt, true);
    CHECK(clock.mode() == FrameClock::Mode::Stepped);
    const FrameTimes first = clock.tick(7.0);
    CHECK(first.time == 0.0);
    CHECK(first.delta == 0.0);
    clock.tick(7.0);  // a machine that is infinitely fast...
    clock.tick(9.0);  // ...or very slow
    const FrameTimes fourth = clock.tick(9.001);
    CHECK(fourth.time == Approx(3.0 / 60.0));
    CHECK(fourth.delta == Approx(1.0 / 60.0));
    CHECK(fourth.wallDelta == Approx(0.001));
}

TEST_CASE("frame clock: a window follows the wall clock, pauses and steps", "[clock]") {
    FrameClock clock = FrameClock::fromOptions(std::nullopt, false);
    CHECK(clock.mode() == FrameClock::Mode::Real);
    CHECK(clock.tick(10.0).time == 0.0);  // the first frame is at 0, whatever the origin
    FrameTimes t = clock.tick(10.25);
    CHECK(t.time == Approx(0.25));
    CHECK(t.delta == Approx(0.25));

    clock.togglePause();
    CHECK(clock.paused());
    t = clock.tick(11.0);
    CHECK(t.time == Approx(0.25));  // the animation holds...
    CHECK(t.delta == 0.0);
    CHECK(t.wallDelta == Approx(0.75));  // ...while real time goes on (the camera still moves)

    clock.step();
    clock.step();
    t = clock.tick(11.5);
    CHECK(t.time == Approx(0.25 + 2.0 / 60.0));  // two steps of 1/60 s, not the 0.5 s that passed
    CHECK(t.delta == Approx(2.0 / 60.0));
    CHECK(clock.tick(12.0).time == Approx(0.25 + 2.0 / 60.0));  // a step is used once

    clock.togglePause();
    t = clock.tick(12.1);
    CHECK(t.time == Approx(0.25 + 2.0 / 60.0 + 0.1));  // running again from where it stood
}

TEST_CASE("frame clock: step() only works while paused", "[clock]") {
    FrameClock clock(FrameClock::Mode::Real);
    clock.tick(0.0);
    clock.step();  // running: ignored
    CHECK(clock.tick(0.5).time == Approx(0.5));
}

TEST_CASE("frame clock: a wall clock that goes back never moves the animation back", "[clock]") {
    FrameClock clock(FrameClock::Mode::Real);
    clock.tick(5.0);
    clock.tick(6.0);
    const FrameTimes t = clock.tick(5.5);
    CHECK(t.time == Approx(1.0));
    CHECK(t.delta == 0.0);
}

TEST_CASE("scaled clock: clock times speed, and a change of speed does not jump", "[clock]") {
    ScaledClock clock;
    CHECK(clock.at(3.0, 2.0) == Approx(6.0));  // --time 3 --set animation.speed=2
    CHECK(clock.at(4.0, 2.0) == Approx(8.0));
    // Slowed to 0.5 at clock 4: still 8 there, then half a second a second.
    CHECK(clock.at(4.0, 0.5) == Approx(8.0));
    CHECK(clock.at(6.0, 0.5) == Approx(9.0));
    // Stopped, then back to 1: no jump either way.
    CHECK(clock.at(7.0, 0.0) == Approx(9.5));
    CHECK(clock.at(9.0, 0.0) == Approx(9.5));
    CHECK(clock.at(10.0, 1.0) == Approx(9.5));
    CHECK(clock.at(11.5, 1.0) == Approx(11.0));
    // The clock may go back (a fixed --time after a stepped run): the same line backwards.
    CHECK(clock.at(10.5, 1.0) == Approx(10.0));
}

TEST_CASE("a periodic clock is the scaled clock within its period, for any finite clock",
          "[frame_clock]") {
    const double period = 6.283185307179586;  // the waves' loop
    ScaledClock plain;
    ScaledClock periodic;
    // The same line as at(), wrapped: speed 2, slowed to 0.5 at clock 4, stopped at 7.
    for (const auto& [clock, speed] : std::vector<std::pair<double, double>>{
             {3.0, 2.0}, {4.0, 2.0}, {4.0, 0.5}, {6.0, 0.5}, {7.0, 0.0}, {9.0, 0.0}, {11.5, 1.0}}) {
        const double expected = std::fmod(plain.at(clock, speed), period);
        CHECK(periodic.atPeriodic(clock, speed, period) == Approx(expected).margin(1e-12));
    }
    // A clock or a speed whose product overflows, or a clock so large that seconds have no
    // fraction left: still a finite time within the period, the clock modulo period / speed.
    for (const auto& [clock, speed] : std::vector<std::pair<double, double>>{
             {1e300, 1.0}, {1.7e308, 4.0}, {1e38, 4.0}, {1e39, 1.0}}) {
        ScaledClock fresh;
        const double t = fresh.atPeriodic(clock, speed, period);
        CHECK(std::isfinite(t));
        CHECK(t >= 0.0);
        CHECK(t < period);
        CHECK(t == Approx(std::fmod(std::fmod(clock, period / speed) * speed, period)));
    }
    // What the chapters' tests compare with (the value as printed for --time).
    ScaledClock fresh;
    CHECK(fresh.atPeriodic(1e300, 1.0, period) == 5.559758606652565);
}
