// Chapter 07's lesson on the GPU, the course paper's section 6 on chapter 06's water:
//   animation:  the volume's third axis is time, so the slice follows the clock times
//               animation.speed, and the volume loops seamlessly (every phi a whole number);
//   light:      under water the sun comes through the moving surface, bent by its normal where
//               the light entered, dimmed by (1 - F) there and by the water on the way down
//               (shaders/07_animated_water/scene.frag);
//   floating:   a ball, a crate and a swim ring ride the same waves the GPU draws: the CPU
//               keeps the height texture's texels under each hull as it is built
//               (height_windows.hpp) and samples them exactly as the shader does; the hulls
//               follow the surface or float by Archimedes' force (floating.hpp).
//
// Chapter 08 builds on this class: its shadows and caustics see the floating objects as parts of
// the pool.
#pragma once

#include "chapters/06_fresnel_fog/optical_water.hpp"
#include "chapters/07_animated_water/floating.hpp"
#include "chapters/07_animated_water/floating_objects.hpp"
#include "chapters/07_animated_water/height_windows.hpp"

#include <glm/vec4.hpp>

#include <optional>
#include <vector>

namespace water {

// How the objects move (float.model): resting on the surface, or by buoyancy.
enum class FloatModel { Follow, Buoyancy };

class AnimatedWater : public OpticalWater {
  public:
    // Chapter 06's views, and "surface": just above the crests, inside the pool, where the
    // floating objects cross the surface.
    static std::vector<CameraView> views();

    // Chapter 06's (its Fresnel plot off by default), then animation.speed, sunlight.refracted,
    // float.objects, float.model, float.damping.
    void declare(Params& params) override;
    // Adds the ball, the crate and the ring to the pool (their poses follow in update).
    void setup(SetupContext& context) override;
    // Chapter 06's, then each object's pose from the heights at the animation's time.
    void update(const Frame& frame) override;

  protected:
    float animationSpeed() const override { return speed_; }
    // The CPU keeps the height volume's texels under the objects, as the volume is built.
    void heightsBuilding(NoiseSize size) override;
    void heightSliceBuilt(int z, const float* slice) override;
    // The kept texels lie elsewhere in the volume when noise.tiles changes.
    bool heightsMoved() const override { return tiles() != windowsTiles_; }
    std::string sceneFragment() const override { return "07_animated_water/scene.frag"; }
    // SUNLIGHT_REFRACTED (sunlight.refracted) is compiled in.
    ShaderDefines shaderDefines() const override;

    // The height of the drawn surface at pool (x, z) at the animation time t, from the CPU's
    // windows, exactly as water.vert computes it at a vertex: water.height + waves.height *
    // (texture value - mean). Throws std::out_of_range outside every object's footprint.
    float surfaceHeight(float x, float z, double t) const;

  private:
    struct Floater : FloatingObject {
        std::optional<BuoyantBody> body;
        std::size_t part = 0;
        FloatPose pose;
    };
    void moveObjects();

    // Values come from declare(); the members only hold them.
    float speed_ = 0.0f, damping_ = 0.0f;
    bool refracted_ = false, floating_ = false;
    FloatModel model_ = FloatModel::Follow;

    std::vector<Floater> floaters_;
    std::vector<PoolDisc> footprints_;  // where each object reads the water, however it rocks
    HeightWindows windows_;
    float windowsTiles_ = 1.0f;  // noise.tiles, which places the windows in the volume
    bool bodiesReady_ = false;
    float builtDamping_ = -1.0f;
};

}  // namespace water
