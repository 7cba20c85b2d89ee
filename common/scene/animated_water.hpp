// Chapter 07's lesson, frozen: the animation's speed, the sun under the water (its switch; the
// shader is shaders/common/light/underwater_sun.glsl), and the three floating objects riding
// the waves the GPU draws. Chapter 07 writes all of this out; chapter 08 calls it from here.
// The golden test "08 with its lesson off renders chapter 07" keeps the copies the same.
#pragma once

#include "common/app/app.hpp"
#include "common/core/floating.hpp"
#include "common/scene/floating_objects.hpp"
#include "common/scene/water_world.hpp"
#include "common/scene/wave_field.hpp"

#include <glm/vec3.hpp>

#include <optional>
#include <vector>

namespace water {

class AnimatedWater {
  public:
    // Chapter 07's views: the pool's, "surface" just above the crests where the floating
    // objects cross the surface, and the surface's own.
    static std::vector<CameraView> views();
    // animation.speed, sunlight.refracted, float.objects, float.model, float.damping.
    void declare(Params& params);
    // Adds the ball, the crate and the ring to the pool, and asks the waves to keep the
    // heights under them on the CPU (before the waves' first update; the poses follow in
    // moveObjects).
    void setup(WaterWorld& world, WaveField& waves);
    // The define its shader needs (the scene's variants): SUNLIGHT_REFRACTED, sunlight.refracted.
    std::string defines() const;
    // Before WaveField::update: the animation's speed.
    void beforeWaves(WaveField& waves) const;
    // After it (every frame, the first one too): each object's pose from the heights at the
    // animation's time.
    void moveObjects(WaterWorld& world, const WaveField& waves);

    // A sphere around each floating object (centre, radius), for shadows: one far away for each
    // while float.objects is off.
    std::vector<glm::vec4> boundingSpheres() const;

  private:
    struct Floater : FloatingObject {
        std::optional<BuoyantBody> body;
        std::size_t part = 0;
        FloatPose pose;
    };

    // Values come from declare(); the members only hold them.
    float speed_ = 0.0f, damping_ = 0.0f;
    bool refracted_ = false, floating_ = false;
    int model_ = 0;

    std::vector<Floater> floaters_;
    bool bodiesReady_ = false;
    float builtDamping_ = -1.0f;
};

}  // namespace water
