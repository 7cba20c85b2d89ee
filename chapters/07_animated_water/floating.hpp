// Objects that float on the waves, from the same height field the GPU shows (chapter 07).
// Two models, both sampling the water's height at points under the object's hull:
//
//  - follow (float.model=follow): the object rests on the surface. A least-squares plane through
//    the water's heights at the hull's sample points gives its height and its tilt (the plane's
//    normal becomes the object's up axis). No state, no time.
//
//  - buoyancy (float.model=buoyancy): the object is a rigid body pushed up by Archimedes' force
//    at each sample point, rho_water g (submerged depth there)(the sample's share of the
//    footprint area), pulled down by its weight, slowed by damping, and turned by the moments
//    of the point forces (pitch and roll). It is stepped with a fixed time step (1/120 s by
//    default) and an accumulator, so its motion does not depend on the frame rate; the pose
//    shown is interpolated between the two steps around the frame's time.
//
// The hull is a column model: each sample stands for a vertical column of the footprint with
// the hull's full height. The tilt is restored by the moments of the point forces about the
// centre, i.e. by the stiffness of the waterline area (rho_water g I_waterline). A real righting
// moment also depends on how far the centre of mass sits above the centre of buoyancy (tall,
// top-heavy objects capsize); that part is left out: every hull is stable upright, and on a
// (still) sloping surface a settled body takes exactly the follow model's pose. Only heave, pitch
// and roll are simulated: the forces are vertical, so nothing drifts sideways.
//
// Frames: the object's own frame has x to its right, y up, z forward, its origin at the hull's
// centre (the centre of mass of a uniform hull). yaw turns it about the world's y axis.
#pragma once

#include <glm/gtc/quaternion.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <cstdint>
#include <functional>
#include <vector>

namespace water {

// The water's surface height at (x, z), and the same over time (seconds of the animation).
using HeightField = std::function<float(float x, float z)>;
using MovingHeightField = std::function<float(float x, float z, double time)>;

constexpr float kWaterDensity = 1000.0f;  // kg/m^3
constexpr float kGravity = 9.81f;         // m/s^2

// A point under the hull in the object's own (x, z) frame, and the footprint area it stands for.
struct HullSample {
    glm::vec2 offset;
    float area;
};

// The midpoints of a perSide x perSide grid of equal cells over a rectangle with these half
// sizes: each sample's area is the cell's, their sum the rectangle's. perSide >= 2.
std::vector<HullSample> boxHullSamples(glm::vec2 halfExtent, int perSide);

// The cells of the same grid over the disc's bounding square whose midpoints lie inside the
// disc (their areas sum to about pi r^2: within 4% for perSide = 8). perSide >= 2.
std::vector<HullSample> discHullSamples(float radius, int perSide);

// A floating object: its footprint, its height (the depth of its columns) and its density.
struct Hull {
    std::vector<HullSample> footprint;
    float height = 0.3f;     // m
    float density = 500.0f;  // kg/m^3, below the water's for it to float
    float area() const;      // the sum of the footprint's areas
    float mass() const;      // density * area * height
};

// How deep a hull of this density floats on still water: density / waterDensity of its height
// (Archimedes), capped at its height (a hull denser than water sinks).
float restDraft(const Hull& hull, float waterDensity = kWaterDensity);

// Where an object is and how it is turned; model() = translate(position) * rotation.
struct FloatPose {
    glm::vec3 position{0.0f};
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::mat4 model() const;
    glm::vec3 up() const;  // the object's y axis in the world
};

// The least-squares plane y = a x + b z + c through `points` (at least three, not all on one
// line; throws std::invalid_argument otherwise): its height at centreXZ and its unit normal
// normalize(-a, 1, -b). Exact for points on a plane.
struct SurfacePlane {
    float height;
    glm::vec3 normal;
};
SurfacePlane fitSurfacePlane(const std::vector<glm::vec3>& points, glm::vec2 centreXZ);

// The hull's sample points in the world (their x and z; y = 0) for an object at centreXZ
// turned by yaw (radians, about +y) and level.
std::vector<glm::vec3> hullSamplePositions(const Hull& hull, glm::vec2 centreXZ, float yaw);

// The turn that takes the world's up axis to `normal` along the shortest arc.
glm::quat tiltTowards(glm::vec3 normal);

// float.model=follow: the object at centreXZ, turned by yaw, resting on the surface: tilted by
// the plane fitted to the water's height at its sample points (its up axis = the plane's
// normal n), with its bottom parallel to the plane and its rest draft below it, measured
// vertically: its centre at plane height - draft + (height / 2) / n.y.
FloatPose followSurface(const Hull& hull, glm::vec2 centreXZ, float yaw, const HeightField& water,
                        float waterDensity = kWaterDensity);

// Settings of the buoyancy model. The damping ratios are those of the heave and of the tilt on
// still water (0 = none, 1 = critical: no overshoot).
struct BuoyancySettings {
    float waterDensity = kWaterDensity;
    float gravity = kGravity;
    float heaveDamping = 0.3f;
    float tiltDamping = 0.3f;
    int stepsPerSecond = 120;       // the fixed time step is its inverse
    double maxCatchUpSeconds = 60;  // a longer jump of the clock restarts at the new time
};

// The rigid-body state at one step.
struct BodyState {
    glm::vec3 position{0.0f};
    glm::vec3 velocity{0.0f};  // only y changes
    glm::quat orientation{1.0f, 0.0f, 0.0f, 0.0f};
    glm::vec3 angularVelocity{0.0f};  // world frame, radians per second
};

// float.model=buoyancy. Deterministic: the same hull, settings and sequence of advanceTo()
// times give the same poses, bit for bit.
class BuoyantBody {
  public:
    // The object starts at rest in its follow pose at startTime (at the first advanceTo();
    // before it, pose() is level at the height 0). Throws std::invalid_argument for an empty
    // footprint, a height or density <= 0, or stepsPerSecond < 1.
    BuoyantBody(Hull hull, glm::vec2 centreXZ, float yaw, BuoyancySettings settings = {},
                double startTime = 0.0);

    // Steps the body until its clock reaches `time`. A clock that went backwards, or jumped
    // further ahead than settings.maxCatchUpSeconds, restarts the body in its follow pose at
    // `time` (so a paused, scrubbed or looping clock never runs the simulation backwards).
    void advanceTo(double time, const MovingHeightField& water);

    // The pose at the last advanceTo() time: interpolated between the steps around it.
    FloatPose pose() const;

    // The state at the latest step at or before the last advanceTo() time.
    const BodyState& state() const { return current_; }
    // Replaces the state (both the current step and the next): for tests and "drop" buttons.
    // The next advanceTo() continues from it.
    void setState(const BodyState& state);

    double stepTime() const;  // the time of state()
    double timeStep() const;  // 1 / settings.stepsPerSecond
    const Hull& hull() const { return hull_; }
    const BuoyancySettings& settings() const { return settings_; }

    // Heave on still water: the stiffness rho_water g A (N/m) and the undamped angular
    // frequency sqrt(stiffness / mass) (rad/s).
    float heaveStiffness() const;
    float heaveFrequency() const;

  private:
    BodyState step(const BodyState& from, double time, const MovingHeightField& water) const;
    void restart(double time, const MovingHeightField& water);

    Hull hull_;
    glm::vec2 centreXZ_;
    float yaw_;
    BuoyancySettings settings_;
    glm::mat3 bodyInertia_{1.0f};              // about the centre, in the object's own frame
    glm::vec3 tiltDampingCoefficients_{0.0f};  // N m s per radian, about the own x, y, z axes
    float heaveDampingCoefficient_ = 0.0f;     // N s / m

    bool started_ = false;
    double startTime_ = 0.0;
    std::int64_t stepIndex_ = 0;  // current_ is the state at startTime_ + stepIndex_ * dt
    BodyState current_;
    BodyState next_;             // one step ahead, for the interpolation
    float alpha_ = 0.0f;         // where the last advanceTo() time lies between current_ and next_
    bool mustStepNext_ = false;  // after setState(): next_ is computed at the next advanceTo()
};

}  // namespace water
