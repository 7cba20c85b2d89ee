#include "chapters/07_animated_water/floating.hpp"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <utility>

namespace water {

namespace {

const glm::vec3 kUp(0.0f, 1.0f, 0.0f);

void requireGrid(int perSide) {
    if (perSide < 2) {
        throw std::invalid_argument("hull samples: perSide must be at least 2");
    }
}

// The midpoints of a perSide x perSide grid over [-half.x, half.x] x [-half.y, half.y].
template <typename Keep>
std::vector<HullSample> gridSamples(glm::vec2 half, int perSide, Keep keep) {
    requireGrid(perSide);
    const glm::vec2 cell = 2.0f * half / static_cast<float>(perSide);
    std::vector<HullSample> samples;
    for (int j = 0; j < perSide; ++j) {
        for (int i = 0; i < perSide; ++i) {
            const glm::vec2 offset = -half + cell * glm::vec2(static_cast<float>(i) + 0.5f,
                                                              static_cast<float>(j) + 0.5f);
            if (keep(offset)) {
                samples.push_back({offset, cell.x * cell.y});
            }
        }
    }
    return samples;
}

glm::quat yawRotation(float yaw) {
    return glm::angleAxis(yaw, kUp);
}

// The hull's own moments, from its columns: second moments of the footprint area and the
// inertia tensor of the columns (each of mass density * area * height, spread over the height).
struct HullMoments {
    float areaXX = 0.0f;  // sum of area * x^2 (x = offset.x)
    float areaZZ = 0.0f;  // sum of area * z^2 (z = offset.y)
    glm::mat3 inertia{0.0f};
};

HullMoments hullMoments(const Hull& hull) {
    HullMoments m;
    const float h2 = hull.height * hull.height / 12.0f;  // a column's own spread in y
    for (const HullSample& s : hull.footprint) {
        const float x = s.offset.x;
        const float z = s.offset.y;
        const float mass = hull.density * s.area * hull.height;
        m.areaXX += s.area * x * x;
        m.areaZZ += s.area * z * z;
        m.inertia[0][0] += mass * (z * z + h2);
        m.inertia[1][1] += mass * (x * x + z * z);
        m.inertia[2][2] += mass * (x * x + h2);
        m.inertia[0][2] -= mass * x * z;
        m.inertia[2][0] -= mass * x * z;
    }
    return m;
}

}  // namespace

std::vector<HullSample> boxHullSamples(glm::vec2 halfExtent, int perSide) {
    return gridSamples(halfExtent, perSide, [](glm::vec2) { return true; });
}

std::vector<HullSample> discHullSamples(float radius, int perSide) {
    return gridSamples(glm::vec2(radius), perSide,
                       [radius](glm::vec2 p) { return glm::dot(p, p) <= radius * radius; });
}

float Hull::area() const {
    float sum = 0.0f;
    for (const HullSample& s : footprint) {
        sum += s.area;
    }
    return sum;
}

float Hull::mass() const {
    return density * area() * height;
}

float restDraft(const Hull& hull, float waterDensity) {
    return std::min(hull.density / waterDensity, 1.0f) * hull.height;
}

glm::mat4 FloatPose::model() const {
    return glm::translate(glm::mat4(1.0f), position) * glm::mat4_cast(orientation);
}

glm::vec3 FloatPose::up() const {
    return orientation * kUp;
}

SurfacePlane fitSurfacePlane(const std::vector<glm::vec3>& points, glm::vec2 centreXZ) {
    // Normal equations of y = a dx + b dz + c, with offsets from the centre for conditioning.
    double sxx = 0, sxz = 0, szz = 0, sx = 0, sz = 0, sy = 0, sxy = 0, szy = 0;
    for (const glm::vec3& p : points) {
        const double dx = static_cast<double>(p.x - centreXZ.x);
        const double dz = static_cast<double>(p.z - centreXZ.y);
        const auto y = static_cast<double>(p.y);
        sxx += dx * dx;
        sxz += dx * dz;
        szz += dz * dz;
        sx += dx;
        sz += dz;
        sy += y;
        sxy += dx * y;
        szy += dz * y;
    }
    const auto n = static_cast<double>(points.size());
    const glm::dmat3 normal(sxx, sxz, sx, sxz, szz, sz, sx, sz, n);  // symmetric
    const double det = glm::determinant(normal);
    const double scale = std::max(sxx + szz, 1e-30);
    if (points.size() < 3 || std::abs(det) <= 1e-12 * scale * scale * n) {
        throw std::invalid_argument("fitSurfacePlane needs three points not on one line");
    }
    const glm::dvec3 abc = glm::inverse(normal) * glm::dvec3(sxy, szy, sy);
    return {static_cast<float>(abc.z), glm::normalize(glm::vec3(static_cast<float>(-abc.x), 1.0f,
                                                                static_cast<float>(-abc.y)))};
}

std::vector<glm::vec3> hullSamplePositions(const Hull& hull, glm::vec2 centreXZ, float yaw) {
    const glm::quat turn = yawRotation(yaw);
    std::vector<glm::vec3> positions;
    positions.reserve(hull.footprint.size());
    for (const HullSample& s : hull.footprint) {
        const glm::vec3 world = turn * glm::vec3(s.offset.x, 0.0f, s.offset.y);
        positions.emplace_back(centreXZ.x + world.x, 0.0f, centreXZ.y + world.z);
    }
    return positions;
}

glm::quat tiltTowards(glm::vec3 normal) {
    const glm::vec3 n = glm::normalize(normal);
    const glm::vec3 axis(n.z, 0.0f, -n.x);  // cross(up, n)
    const float sinAngle = glm::length(axis);
    if (sinAngle < 1e-7f) {
        return n.y > 0.0f ? glm::quat(1.0f, 0.0f, 0.0f, 0.0f)
                          : glm::angleAxis(glm::pi<float>(), glm::vec3(1.0f, 0.0f, 0.0f));
    }
    return glm::angleAxis(std::atan2(sinAngle, n.y), axis / sinAngle);
}

FloatPose followSurface(const Hull& hull, glm::vec2 centreXZ, float yaw, const HeightField& water,
                        float waterDensity) {
    std::vector<glm::vec3> points = hullSamplePositions(hull, centreXZ, yaw);
    for (glm::vec3& p : points) {
        p.y = water(p.x, p.z);
    }
    const SurfacePlane plane = fitSurfacePlane(points, centreXZ);
    // The bottom lies `draft` below the surface (vertically) and parallel to it; the centre is
    // height / 2 above the bottom along the normal, which is (height / 2) / n.y vertically.
    const float centreY =
        plane.height - restDraft(hull, waterDensity) + 0.5f * hull.height / plane.normal.y;
    return {{centreXZ.x, centreY, centreXZ.y}, tiltTowards(plane.normal) * yawRotation(yaw)};
}

BuoyantBody::BuoyantBody(Hull hull, glm::vec2 centreXZ, float yaw, BuoyancySettings settings,
                         double startTime)
    : hull_(std::move(hull)),
      centreXZ_(centreXZ),
      yaw_(yaw),
      settings_(settings),
      startTime_(startTime) {
    if (hull_.footprint.empty() || !(hull_.height > 0.0f) || !(hull_.density > 0.0f) ||
        settings_.stepsPerSecond < 1) {
        throw std::invalid_argument(
            "BuoyantBody needs a footprint, a positive height and density, and at least one "
            "step per second");
    }
    const HullMoments moments = hullMoments(hull_);
    bodyInertia_ = moments.inertia;
    // Damping coefficients from the damping ratios: c = 2 zeta sqrt(k m) for each motion on
    // still water (pitch about the own x axis feels the footprint's z spread, roll x).
    const float rhoG = settings_.waterDensity * settings_.gravity;
    heaveDampingCoefficient_ =
        2.0f * settings_.heaveDamping * std::sqrt(heaveStiffness() * hull_.mass());
    const float cx =
        2.0f * settings_.tiltDamping * std::sqrt(rhoG * moments.areaZZ * bodyInertia_[0][0]);
    const float cz =
        2.0f * settings_.tiltDamping * std::sqrt(rhoG * moments.areaXX * bodyInertia_[2][2]);
    tiltDampingCoefficients_ = {cx, 0.5f * (cx + cz), cz};
    current_.position = {centreXZ_.x, 0.0f, centreXZ_.y};
    current_.orientation = yawRotation(yaw_);
    next_ = current_;
}

double BuoyantBody::timeStep() const {
    return 1.0 / static_cast<double>(settings_.stepsPerSecond);
}

double BuoyantBody::stepTime() const {
    return startTime_ + static_cast<double>(stepIndex_) * timeStep();
}

float BuoyantBody::heaveStiffness() const {
    return settings_.waterDensity * settings_.gravity * hull_.area();
}

float BuoyantBody::heaveFrequency() const {
    return std::sqrt(heaveStiffness() / hull_.mass());
}

void BuoyantBody::setState(const BodyState& state) {
    current_ = state;
    next_ = state;
    alpha_ = 0.0f;
    started_ = true;
    mustStepNext_ = true;
}

void BuoyantBody::restart(double time, const MovingHeightField& water) {
    const FloatPose rest = followSurface(
        hull_, centreXZ_, yaw_, [&](float x, float z) { return water(x, z, time); },
        settings_.waterDensity);
    startTime_ = time;
    stepIndex_ = 0;
    current_ = BodyState{};
    current_.position = rest.position;
    current_.orientation = rest.orientation;
    next_ = step(current_, time, water);
    started_ = true;
    mustStepNext_ = false;
}

void BuoyantBody::advanceTo(double time, const MovingHeightField& water) {
    const double rate = static_cast<double>(settings_.stepsPerSecond);
    // Clock times within a millionth of a step of a step time count as on it, so clocks that
    // add up frame times with rounding errors take the same steps.
    const double slack = 1e-6;
    if (!started_) {
        const bool inReach = time >= startTime_ && time - startTime_ <= settings_.maxCatchUpSeconds;
        restart(inReach ? startTime_ : time, water);
    } else if (time < stepTime() - slack / rate ||
               time - stepTime() > settings_.maxCatchUpSeconds) {
        restart(time, water);
    }
    if (mustStepNext_) {
        next_ = step(current_, stepTime(), water);
        mustStepNext_ = false;
    }
    const auto target = static_cast<std::int64_t>(std::floor((time - startTime_) * rate + slack));
    while (stepIndex_ < target) {
        current_ = next_;
        ++stepIndex_;
        next_ = step(current_, stepTime(), water);
    }
    alpha_ = static_cast<float>(std::clamp((time - stepTime()) * rate, 0.0, 1.0));
}

FloatPose BuoyantBody::pose() const {
    return {glm::mix(current_.position, next_.position, alpha_),
            glm::slerp(current_.orientation, next_.orientation, alpha_)};
}

BodyState BuoyantBody::step(const BodyState& from, double time,
                            const MovingHeightField& water) const {
    const glm::mat3 rotation = glm::mat3_cast(from.orientation);
    const float height = hull_.height;
    const float mass = hull_.mass();
    const float rhoG = settings_.waterDensity * settings_.gravity;

    float force = -mass * settings_.gravity - heaveDampingCoefficient_ * from.velocity.y;
    glm::vec3 torque(0.0f);
    for (const HullSample& s : hull_.footprint) {
        const glm::vec3 arm = rotation * glm::vec3(s.offset.x, 0.0f, s.offset.y);
        const glm::vec3 bottom = from.position + arm - 0.5f * height * rotation[1];
        // Archimedes for this column: the weight of the water it displaces.
        const float depth = std::clamp(water(bottom.x, bottom.z, time) - bottom.y, 0.0f, height);
        const float lift = rhoG * depth * s.area;
        force += lift;
        torque += glm::cross(arm, glm::vec3(0.0f, lift, 0.0f));
    }
    // Damping of the turn, about the object's own axes.
    const glm::vec3 ownSpin = glm::transpose(rotation) * from.angularVelocity;
    torque -= rotation * (tiltDampingCoefficients_ * ownSpin);
    // Euler's equations without the gyroscopic term omega x (I omega): the turns are slow.
    const glm::mat3 inertia = rotation * bodyInertia_ * glm::transpose(rotation);
    const glm::vec3 angularAcceleration = glm::inverse(inertia) * torque;

    // Semi-implicit Euler: velocities first, then positions with the new velocities (stable
    // for oscillations while frequency * dt < 2; here it is below 0.2 for sensible hulls).
    const auto dt = static_cast<float>(timeStep());
    BodyState to = from;
    to.velocity.y += force / mass * dt;
    to.position.y += to.velocity.y * dt;
    to.angularVelocity += angularAcceleration * dt;
    const float spin = glm::length(to.angularVelocity);
    if (spin > 0.0f) {
        to.orientation =
            glm::normalize(glm::angleAxis(spin * dt, to.angularVelocity / spin) * from.orientation);
    }
    return to;
}

}  // namespace water
