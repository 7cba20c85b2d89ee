// Floating objects: the follow model against planes worked out by hand, and the buoyancy model
// against Archimedes (rest draft), the damped oscillator it should be (periods and energy
// decay), and its fixed time step (the same motion at any frame rate).
#include "chapters/07_animated_water/floating.hpp"

#include <catch2/catch.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/trigonometric.hpp>

#include <cmath>
#include <stdexcept>
#include <vector>

using namespace water;

namespace {

// A 1 m x 1 m raft 0.3 m high, sampled 4 x 4: mass 500 * 1 * 0.3 = 150 kg.
Hull raft(float density = 500.0f) {
    return Hull{boxHullSamples({0.5f, 0.5f}, 4), 0.3f, density};
}

MovingHeightField still(float height) {
    return [height](float, float, double) { return height; };
}

// Moving waves (the test of frame-rate independence needs the water to change between steps).
float movingWaves(float x, float z, double time) {
    const auto t = static_cast<float>(time);
    return 0.05f * std::sin(1.3f * x - 1.1f * t) + 0.03f * std::sin(0.7f * z + 0.9f * t + 0.4f);
}

// Advances a body to `end` in frames of `frame` seconds (the last one cut short), adding the
// frame times up as an application's clock does.
void runFrames(BuoyantBody& body, double frame, double end, const MovingHeightField& water) {
    double time = 0.0;
    while (time < end) {
        time = std::min(time + frame, end);
        body.advanceTo(time, water);
    }
}

float tiltDegrees(const FloatPose& pose) {
    return glm::degrees(std::acos(std::min(pose.up().y, 1.0f)));
}

}  // namespace

TEST_CASE("hull samples cover the footprint with equal shares", "[floating]") {
    const std::vector<HullSample> box = boxHullSamples({0.5f, 0.25f}, 4);
    REQUIRE(box.size() == 16);
    float area = 0.0f;
    glm::vec2 centroid(0.0f);
    for (const HullSample& s : box) {
        CHECK(s.area == Approx(0.5f / 16.0f));  // 1 x 0.5 in 16 cells
        area += s.area;
        centroid += s.area * s.offset;
    }
    CHECK(area == Approx(0.5f));
    CHECK(glm::length(centroid) < 1e-7f);
    CHECK(box.front().offset.x == Approx(-0.375f));  // the first cell's midpoint
    CHECK(box.front().offset.y == Approx(-0.1875f));
    // A disc of radius 0.5 on an 8 x 8 grid: 52 of the 64 cells of 0.125^2 have their midpoint
    // inside, 0.8125 against pi / 4 = 0.7854 (3.5% more).
    const Hull disc{discHullSamples(0.5f, 8), 0.2f, 400.0f};
    CHECK(disc.footprint.size() == 52);
    CHECK(disc.area() == Approx(0.8125f));
    CHECK(disc.mass() == Approx(400.0f * 0.8125f * 0.2f));
    CHECK_THROWS_AS(boxHullSamples({1.0f, 1.0f}, 1), std::invalid_argument);
}

TEST_CASE("the rest draft follows Archimedes", "[floating]") {
    CHECK(restDraft(raft(500.0f)) == Approx(0.15f));  // half under water
    CHECK(restDraft(raft(250.0f)) == Approx(0.075f));
    CHECK(restDraft(raft(1200.0f)) == Approx(0.3f));  // sinks: all of it
}

TEST_CASE("a least-squares plane through points on a plane is that plane", "[floating]") {
    // y = 0.3 x - 0.2 z + 0.5: at (1, 2) the height is 0.3 - 0.4 + 0.5 = 0.4, and the normal
    // is normalize(-0.3, 1, 0.2).
    std::vector<glm::vec3> points;
    for (const glm::vec3& p : hullSamplePositions(raft(), {1.0f, 2.0f}, 0.7f)) {
        points.emplace_back(p.x, 0.3f * p.x - 0.2f * p.z + 0.5f, p.z);
    }
    const SurfacePlane plane = fitSurfacePlane(points, {1.0f, 2.0f});
    CHECK(plane.height == Approx(0.4f).epsilon(1e-6));
    const glm::vec3 expected = glm::normalize(glm::vec3(-0.3f, 1.0f, 0.2f));
    CHECK(glm::length(plane.normal - expected) < 1e-6f);
    // Points on one line do not make a plane.
    const std::vector<glm::vec3> line = {{0, 0, 0}, {1, 0, 1}, {2, 0, 2}, {3, 1, 3}};
    CHECK_THROWS_AS(fitSurfacePlane(line, {0.0f, 0.0f}), std::invalid_argument);
    CHECK_THROWS_AS(fitSurfacePlane({{0, 0, 0}, {1, 0, 0}}, {0.0f, 0.0f}), std::invalid_argument);
}

TEST_CASE("follow: on flat water the object is level, turned by its yaw", "[floating]") {
    const float yaw = glm::radians(30.0f);
    const FloatPose pose =
        followSurface(raft(300.0f), {2.0f, -1.0f}, yaw, [](float, float) { return 0.2f; });
    CHECK(glm::length(pose.up() - glm::vec3(0, 1, 0)) < 1e-6f);
    // A turn by +30 degrees about +y takes +x to (cos 30, 0, -sin 30).
    const glm::vec3 right = pose.orientation * glm::vec3(1, 0, 0);
    CHECK(right.x == Approx(std::cos(yaw)));
    CHECK(right.z == Approx(-std::sin(yaw)));
    // Draft 0.3 * 0.3 = 0.09: centre at 0.2 - 0.09 + 0.15 = 0.26.
    CHECK(pose.position.x == 2.0f);
    CHECK(pose.position.y == Approx(0.26f));
    CHECK(pose.position.z == -1.0f);
}

TEST_CASE("follow: on a tilted plane the object's up axis is the plane's normal", "[floating]") {
    const Hull hull = raft(300.0f);
    auto plane = [](float x, float z) { return 0.3f * x - 0.2f * z + 0.5f; };
    const FloatPose pose = followSurface(hull, {1.0f, 2.0f}, 0.7f, plane);
    CHECK(glm::length(pose.up() - glm::normalize(glm::vec3(-0.3f, 1.0f, 0.2f))) < 1e-6f);
    // n.y = 1 / sqrt(1.13) = 0.9407209; centre at 0.4 - 0.09 + 0.15 / 0.9407209 = 0.4694522.
    CHECK(pose.position.y == Approx(0.4694522f).epsilon(1e-6));
    // Every point of the hull's bottom is the rest draft under the water.
    const glm::mat3 r = glm::mat3_cast(pose.orientation);
    for (const HullSample& s : hull.footprint) {
        const glm::vec3 bottom = pose.position + r * glm::vec3(s.offset.x, -0.15f, s.offset.y);
        CHECK(plane(bottom.x, bottom.z) - bottom.y == Approx(0.09f).epsilon(1e-4));
    }
    // The yaw survives the tilt: the object's forward axis stays in the vertical plane of the
    // level forward axis turned by 0.7 (it only tips up or down).
    const glm::vec3 forward = pose.orientation * glm::vec3(0, 0, 1);
    const glm::vec3 levelRight = glm::angleAxis(0.7f, glm::vec3(0, 1, 0)) * glm::vec3(1, 0, 0);
    CHECK(std::abs(glm::dot(forward, levelRight)) < 0.05f);
}

TEST_CASE("buoyancy: a body at its rest pose on still water stays there", "[floating]") {
    BuoyantBody body(raft(), {0.0f, 0.0f}, 0.4f);
    runFrames(body, 1.0 / 60.0, 5.0, still(0.1f));
    // Draft 0.15 under 0.1: centre at 0.1 - 0.15 + 0.15 = 0.1.
    CHECK(body.state().position.y == Approx(0.1f).margin(1e-5));
    CHECK(std::abs(body.state().velocity.y) < 1e-4f);
    CHECK(tiltDegrees(body.pose()) < 1e-3f);
    CHECK(body.stepTime() == Approx(5.0));
}

TEST_CASE("buoyancy: a dropped body settles at density / water density of its height",
          "[floating]") {
    for (float density : {250.0f, 500.0f, 750.0f}) {
        BuoyantBody body(raft(density), {0.0f, 0.0f}, 0.0f, BuoyancySettings{});
        body.advanceTo(0.0, still(0.0f));
        BodyState dropped = body.state();
        dropped.position.y = 0.15f + 0.05f;  // its bottom 5 cm above the water
        body.setState(dropped);
        runFrames(body, 1.0 / 60.0, 20.0, still(0.0f));
        const float draft = 0.0f - (body.state().position.y - 0.15f);
        INFO("density " << density);
        CHECK(draft == Approx(density / 1000.0f * 0.3f).margin(1e-4));
    }
}

TEST_CASE("buoyancy: the heave is a damped oscillator whose energy decays", "[floating]") {
    const Hull hull = raft();  // rest draft 0.15: the centre rests at 0 under water at 0
    for (float zeta : {0.0f, 0.1f}) {
        BuoyancySettings settings;
        settings.heaveDamping = zeta;
        BuoyantBody body(hull, {0.0f, 0.0f}, 0.0f, settings);
        body.advanceTo(0.0, still(0.0f));
        BodyState pushed = body.state();
        pushed.position.y = -0.03f;  // 3 cm down: every column stays between dry and full
        body.setState(pushed);
        // omega0 = sqrt(rho_w g A / m) = sqrt(9810 / 150) = 8.0870 rad/s;
        // damped period 2 pi / (omega0 sqrt(1 - zeta^2)): 0.77695 s, 0.78086 s at zeta 0.1.
        const float omega0 = body.heaveFrequency();
        CHECK(omega0 == Approx(8.0870f).epsilon(1e-4));
        const double period =
            2.0 * glm::pi<double>() / (omega0 * std::sqrt(1.0 - static_cast<double>(zeta * zeta)));
        auto energy = [&] {
            const BodyState& s = body.state();
            return 0.5f * hull.mass() * s.velocity.y * s.velocity.y +
                   0.5f * body.heaveStiffness() * s.position.y * s.position.y;
        };
        const float initial = energy();  // 0.5 * 9810 * 0.03^2 = 4.4145 J
        CHECK(initial == Approx(4.4145f).epsilon(1e-4));
        // Upward crossings of the rest height give the period; the largest |y| within each
        // period its amplitude; the energy is read at whole periods.
        std::vector<double> crossings;
        std::vector<float> amplitudes;
        std::vector<float> energyAtPeriods = {initial};
        float previousY = body.state().position.y;
        float amplitude = 0.0f;
        double nextPeriod = period;
        for (int frame = 1; frame <= 120 * 10; ++frame) {
            const double time = frame / 120.0;
            body.advanceTo(time, still(0.0f));
            const float y = body.state().position.y;
            if (previousY < 0.0f && y >= 0.0f) {
                crossings.push_back(time - (1.0 / 120.0) * y / (y - previousY));
            }
            previousY = y;
            amplitude = std::max(amplitude, std::abs(y));
            if (time + 1e-9 >= nextPeriod) {
                energyAtPeriods.push_back(energy());
                amplitudes.push_back(amplitude);
                amplitude = 0.0f;
                nextPeriod += period;
            }
        }
        REQUIRE(crossings.size() >= 5);
        REQUIRE(amplitudes.size() >= 5);
        const double measuredPeriod =
            (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
        INFO("damping ratio " << zeta << ": period " << measuredPeriod << " s, expected "
                              << period);
        // The fixed step itself shifts the period a little: its own damped oscillator has
        // 0.77680 s and 0.77810 s (0.02% and 0.35% off; the damping force uses the velocity at
        // the start of each step). Measured: exactly those.
        CHECK(measuredPeriod == Approx(period).epsilon(5e-3));
        if (zeta == 0.0f) {
            // Without damping the fixed-step integrator keeps the amplitude (and so the
            // energy) over twelve periods.
            for (float a : amplitudes) {
                CHECK(a == Approx(0.03f).epsilon(5e-3));
            }
        } else {
            // With damping the energy falls at every period, and the amplitude by
            // exp(-2 pi zeta / sqrt(1 - zeta^2)) = 0.5318 per period.
            for (std::size_t k = 1; k < energyAtPeriods.size(); ++k) {
                CHECK(energyAtPeriods[k] < energyAtPeriods[k - 1]);
            }
            for (std::size_t k = 2; k < 6; ++k) {
                CHECK(amplitudes[k] / amplitudes[k - 1] == Approx(0.5318f).epsilon(0.02));
            }
        }
    }
}

TEST_CASE("buoyancy: a tilted body rocks back, at the waterline's stiffness, and is damped",
          "[floating]") {
    const Hull hull = raft();
    for (float zeta : {0.0f, 0.3f}) {
        BuoyancySettings settings;
        settings.tiltDamping = zeta;
        BuoyantBody body(hull, {0.0f, 0.0f}, 0.0f, settings);
        body.advanceTo(0.0, still(0.0f));
        BodyState tipped = body.state();
        tipped.orientation = glm::angleAxis(glm::radians(3.0f), glm::vec3(1, 0, 0));
        body.setState(tipped);
        // Pitch about x: stiffness rho_w g sum(a z^2) = 9810 * 0.078125 = 766.41 N m,
        // inertia sum(m_i (z^2 + h^2 / 12)) = 150 * (0.078125 + 0.0075) = 12.844 kg m^2:
        // omega = 7.7247 rad/s, period 0.81339 s.
        std::vector<double> crossings;
        float previous = body.state().orientation.x;
        for (int frame = 1; frame <= 120 * 10; ++frame) {
            const double time = frame / 120.0;
            body.advanceTo(time, still(0.0f));
            const float lean = body.state().orientation.x;  // sin(angle / 2) about x
            if (previous < 0.0f && lean >= 0.0f) {
                crossings.push_back(time);
            }
            previous = lean;
        }
        INFO("damping ratio " << zeta);
        if (zeta == 0.0f) {
            REQUIRE(crossings.size() >= 5);
            const double period =
                (crossings.back() - crossings.front()) / static_cast<double>(crossings.size() - 1);
            CHECK(period == Approx(0.81339).epsilon(0.01));
            CHECK(tiltDegrees(body.pose()) < 3.05f);  // no growth
        } else {
            CHECK(tiltDegrees(body.pose()) < 0.01f);  // level again after 10 s
        }
    }
}

TEST_CASE("buoyancy settles on a sloping surface in the follow model's pose", "[floating]") {
    const Hull hull = raft(400.0f);
    auto slope = [](float x, float z, double) { return 0.1f * x - 0.05f * z + 0.2f; };
    BuoyantBody body(hull, {0.5f, -0.3f}, 0.3f);
    body.advanceTo(0.0, still(0.2f));  // level, at rest on flat water at 0.2
    const BodyState level = body.state();
    body.setState(level);
    runFrames(body, 1.0 / 60.0, 20.0, slope);
    const FloatPose follow = followSurface(hull, {0.5f, -0.3f}, 0.3f,
                                           [&](float x, float z) { return slope(x, z, 0.0); });
    const FloatPose settled = body.pose();
    CHECK(tiltDegrees(settled) == Approx(tiltDegrees(follow)).margin(1e-3));
    CHECK(glm::length(settled.up() - follow.up()) < 1e-4f);
    CHECK(settled.position.y == Approx(follow.position.y).margin(1e-4));
    CHECK(tiltDegrees(follow) == Approx(6.3794f).epsilon(1e-3));  // atan(sqrt(0.01 + 0.0025))
}

TEST_CASE("buoyancy: the same motion at any frame rate", "[floating]") {
    const Hull hull = raft(450.0f);
    auto make = [&] { return BuoyantBody(hull, {0.3f, -0.8f}, 0.5f); };
    // 30 and 144 frames per second, four frames per second, and an irregular clock, all to
    // 3 s of moving waves.
    BuoyantBody at30 = make(), at144 = make(), at4 = make(), irregular = make();
    runFrames(at30, 1.0 / 30.0, 3.0, movingWaves);
    runFrames(at144, 1.0 / 144.0, 3.0, movingWaves);
    runFrames(at4, 0.25, 3.0, movingWaves);
    const double frames[] = {0.013, 0.021, 0.007, 0.033, 0.0165};
    double time = 0.0;
    for (int i = 0; time < 3.0; ++i) {
        time = std::min(time + frames[i % 5], 3.0);
        irregular.advanceTo(time, movingWaves);
    }
    // A clock that adds up 180 frames of 1/60 s without correction ends at
    // 2.9999999999999942: it still counts as 3 s (360 steps), not 359.
    BuoyantBody summed = make();
    double clock = 0.0;
    for (int frame = 0; frame < 180; ++frame) {
        clock += 1.0 / 60.0;
        summed.advanceTo(clock, movingWaves);
    }
    REQUIRE(clock < 3.0);
    // The waves really move the body (else this would prove nothing).
    BuoyantBody probe = make();
    float lowest = 1.0f, highest = -1.0f;
    for (int frame = 0; frame <= 360; ++frame) {
        probe.advanceTo(frame / 120.0, movingWaves);
        lowest = std::min(lowest, probe.pose().position.y);
        highest = std::max(highest, probe.pose().position.y);
    }
    CHECK(highest - lowest > 0.03f);
    // Every run has taken the same 360 steps, so the states are the same bit for bit.
    for (const BuoyantBody* other : {&at144, &at4, &irregular, &summed}) {
        CHECK(other->stepTime() == at30.stepTime());
        CHECK(other->state().position == at30.state().position);
        CHECK(other->state().velocity == at30.state().velocity);
        CHECK(other->state().orientation == at30.state().orientation);
        CHECK(glm::length(other->pose().position - at30.pose().position) < 1e-6f);
    }
    CHECK(at30.stepTime() == Approx(3.0));
}

TEST_CASE("buoyancy: between steps the pose is interpolated, the same from any clock",
          "[floating]") {
    const Hull hull = raft(450.0f);
    BuoyantBody fine(hull, {0.0f, 0.0f}, 0.0f), coarse(hull, {0.0f, 0.0f}, 0.0f);
    const double end = 1.23456;  // between two steps (148.1472 steps)
    runFrames(fine, 1.0 / 144.0, end, movingWaves);
    runFrames(coarse, 0.1, end, movingWaves);
    CHECK(fine.stepTime() == Approx(148.0 / 120.0));
    CHECK(glm::length(fine.pose().position - coarse.pose().position) < 1e-6f);
    CHECK(glm::length(fine.pose().up() - coarse.pose().up()) < 1e-6f);
    // The interpolated pose lies between the step before and the step after.
    BuoyantBody before(hull, {0.0f, 0.0f}, 0.0f), after(hull, {0.0f, 0.0f}, 0.0f);
    runFrames(before, 1.0 / 120.0, 148.0 / 120.0, movingWaves);
    runFrames(after, 1.0 / 120.0, 149.0 / 120.0, movingWaves);
    const float y0 = before.pose().position.y;
    const float y1 = after.pose().position.y;
    CHECK(fine.pose().position.y == Approx(y0 + 0.1472f * (y1 - y0)).margin(1e-6));
}

TEST_CASE("buoyancy is deterministic and restarts when the clock jumps", "[floating]") {
    const Hull hull = raft(450.0f);
    BuoyantBody a(hull, {0.3f, 0.2f}, 1.0f), b(hull, {0.3f, 0.2f}, 1.0f);
    runFrames(a, 0.017, 2.0, movingWaves);
    runFrames(b, 0.017, 2.0, movingWaves);
    CHECK(a.pose().position == b.pose().position);
    CHECK(a.pose().orientation == b.pose().orientation);
    // Back in time: the follow pose at the new time, at rest.
    auto followAt = [&](double t) {
        return followSurface(hull, {0.3f, 0.2f}, 1.0f,
                             [t](float x, float z) { return movingWaves(x, z, t); });
    };
    a.advanceTo(0.5, movingWaves);
    CHECK(glm::length(a.pose().position - followAt(0.5).position) < 1e-6f);
    CHECK(a.state().velocity.y == 0.0f);
    // Far ahead (more than a minute): the same.
    a.advanceTo(500.0, movingWaves);
    CHECK(glm::length(a.pose().position - followAt(500.0).position) < 1e-6f);
    // A first call far from the start time starts there rather than simulating up to it.
    BuoyantBody late(hull, {0.3f, 0.2f}, 1.0f);
    late.advanceTo(1000.0, movingWaves);
    CHECK(late.stepTime() == 1000.0);
}

TEST_CASE("buoyancy refuses a hull it cannot simulate", "[floating]") {
    CHECK_THROWS_AS(BuoyantBody(Hull{{}, 0.3f, 500.0f}, {0, 0}, 0.0f), std::invalid_argument);
    CHECK_THROWS_AS(BuoyantBody(raft(0.0f), {0, 0}, 0.0f), std::invalid_argument);
    BuoyancySettings noSteps;
    noSteps.stepsPerSecond = 0;
    CHECK_THROWS_AS(BuoyantBody(raft(), {0, 0}, 0.0f, noSteps), std::invalid_argument);
}
