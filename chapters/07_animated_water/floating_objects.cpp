#include "chapters/07_animated_water/floating_objects.hpp"

namespace water {

std::vector<FloatingObject> floatingObjects() {
    using Shape = PoolScene::Shape;
    return {{Shape::Sphere,
             "emerald",
             glm::vec3(0.3f),
             {-2.5f, 2.4f},
             0.0f,
             Hull{discHullSamples(0.3f, 6), 0.6f, 500.0f}},
            {Shape::Cube,
             "bronze",
             {0.8f, 0.3f, 0.6f},
             {2.4f, -2.6f},
             0.35f,
             Hull{boxHullSamples({0.4f, 0.3f}, 4), 0.3f, 600.0f}},
            {Shape::Torus,
             "ruby",
             glm::vec3(0.8f),
             {-2.6f, -0.2f},
             0.0f,
             Hull{discHullSamples(0.6f, 8), 0.32f, 300.0f}}};
}

}  // namespace water
