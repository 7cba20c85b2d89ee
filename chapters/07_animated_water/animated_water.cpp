#include "chapters/07_animated_water/animated_water.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace water {

std::vector<CameraView> AnimatedWater::views() {
    std::vector<CameraView> views = OpticalWater::views();
    views.insert(views.begin() + 2, {"surface", {-3.5f, 0.22f, 3.7f}, {-1.2f, 0.0f, 0.6f}});
    return views;
}

void AnimatedWater::declare(Params& params) {
    OpticalWater::declare(params);
    params.setDefault("fresnel.plot", "off");
    // A swimming pool's water (waves.cpp, poolWaves): the course paper's swell and ripples from
    // several directions, whose light gathers in a network on the floor.
    params.setDefault("waves.preset", "pool");
    params
        .addFloat("animation.speed", &speed_, 1.0f, 0.0f, 4.0f,
                  "the waves' time per second of the clock (1: their own speed)")
        .uniform = false;
    params
        .addBool("sunlight.refracted", &refracted_, true,
                 "under water, the sun comes through the waves (off: unbent, as in chapter 06)")
        .uniform = false;  // compiled in: shaderDefines()
    params.addBool("float.objects", &floating_, true, "the ball, the crate and the ring").uniform =
        false;
    params
        .addChoice("float.model", &model_, {"follow", "buoyancy"}, FloatModel::Buoyancy,
                   "rest on the surface, or float by Archimedes' force (fixed time step)")
        .uniform = false;
    params
        .addFloat("float.damping", &damping_, 0.3f, 0.0f, 1.0f,
                  "buoyancy: damping ratio of the bobbing and rocking (1 = none overshoots)")
        .uniform = false;
}

void AnimatedWater::setup(SetupContext& context) {
    OpticalWater::setup(context);
    for (const FloatingObject& object : floatingObjects()) {
        floaters_.push_back({object, {}, 0, {}});
    }
    for (Floater& f : floaters_) {
        f.part = pool().addPart(f.shape, materialPreset(f.material), glm::mat4(1.0f));
        // The CPU keeps the heights where the hull reads them, however it rocks.
        footprints_.push_back({f.centre, hullReadRadius(f.hull)});
    }
}

void AnimatedWater::heightsBuilding(NoiseSize size) {
    OpticalWater::heightsBuilding(size);
    std::vector<TexelRect> rects;
    for (const PoolDisc& disc : footprints_) {
        rects.push_back(windowAround(size, poolWidth(), tiles(), disc));
    }
    windows_ = HeightWindows(size, rects);
    windowsTiles_ = tiles();
}

void AnimatedWater::heightSliceBuilt(int z, const float* slice) {
    OpticalWater::heightSliceBuilt(z, slice);
    windows_.take(z, slice);
}

ShaderDefines AnimatedWater::shaderDefines() const {
    return OpticalWater::shaderDefines().set("SUNLIGHT_REFRACTED", refracted_);
}

void AnimatedWater::update(const Frame& frame) {
    OpticalWater::update(frame);
    moveObjects();
}

float AnimatedWater::surfaceHeight(float x, float z, double t) const {
    // The water repeats every 2 pi s: wrapped in double precision before it becomes a float.
    const double inLoop = std::fmod(t, kWavePeriodSeconds);
    const float value = windows_.sample(textureCoordinate(
        x, z, static_cast<float>(inLoop < 0.0 ? inLoop + kWavePeriodSeconds : inLoop)));
    return waterHeight() + (displaced() ? heightScale() * (value - heightStats().mean) : 0.0f);
}

// Each frame: the pose from the water the GPU draws, at the animation's time.
void AnimatedWater::moveObjects() {
    // The buoyancy runs on across the waves' loop: the clock, not wrapped (where that
    // overflows, the time in the loop, at which the bodies start at rest).
    const double t = std::isfinite(clockTime()) ? clockTime() : time();
    const MovingHeightField moving = [this](float x, float z, double at) {
        return surfaceHeight(x, z, at);
    };
    const HeightField now = [&](float x, float z) { return moving(x, z, t); };
    // Buoyancy: bodies at rest in their follow pose at t = 0, stepped up to t (a fixed step,
    // so the same --time gives the same poses); made again when the damping changes.
    const bool buoyancy = model_ == FloatModel::Buoyancy;
    if (buoyancy && (!bodiesReady_ || damping_ != builtDamping_)) {
        BuoyancySettings settings;
        settings.heaveDamping = settings.tiltDamping = damping_;
        for (Floater& f : floaters_) {
            f.body.emplace(f.hull, f.centre, f.yaw, settings);
        }
        builtDamping_ = damping_;
    }
    bodiesReady_ = buoyancy;
    for (Floater& f : floaters_) {
        pool().setPartVisible(f.part, floating_);
        if (buoyancy) {
            f.body->advanceTo(t, moving);
            f.pose = f.body->pose();
        } else {
            f.pose = followSurface(f.hull, f.centre, f.yaw, now);
        }
        pool().setPartModel(f.part, glm::scale(f.pose.model(), f.meshScale));
    }
}

}  // namespace water
