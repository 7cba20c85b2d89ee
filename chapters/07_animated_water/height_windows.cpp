#include "chapters/07_animated_water/height_windows.hpp"

#include "chapters/03_noise/volume_sampler.hpp"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace water {
namespace {

int wrap(int i, int n) {
    const int r = i % n;
    return r < 0 ? r + n : r;
}

}  // namespace

TexelRect windowAround(NoiseSize size, float poolWidth, float tiles, PoolDisc disc) {
    // Pool x lies at u = s*W - 0.5 = (x/poolWidth + 0.5) * tiles * W - 0.5 in texel units, and a
    // sample there reads floor(u) and floor(u) + 1.
    auto range = [&](float c, int n) {
        const float scale = tiles * static_cast<float>(n);
        const float low = ((c - disc.radius) / poolWidth + 0.5f) * scale - 0.5f;
        const float high = ((c + disc.radius) / poolWidth + 0.5f) * scale - 0.5f;
        const int first = static_cast<int>(std::floor(low)) - 1;
        const int last = static_cast<int>(std::floor(high)) + 2;
        return last - first + 1 <= n ? std::pair<int, int>(first, last - first + 1)
                                     : std::pair<int, int>(0, n);
    };
    const auto [x, width] = range(disc.centre.x, size.width);
    const auto [y, height] = range(disc.centre.y, size.height);
    return {x, y, width, height};
}

float hullReadRadius(const Hull& hull) {
    float farthest = 0.0f;
    for (const HullSample& s : hull.footprint) {
        farthest = std::max(farthest, glm::dot(s.offset, s.offset));
    }
    return std::sqrt(farthest + 0.25f * hull.height * hull.height);
}

HeightWindows::HeightWindows(NoiseSize size, std::vector<TexelRect> windows) : size_(size) {
    for (const TexelRect& rect : windows) {
        if (rect.width <= 0 || rect.height <= 0 || rect.width > size.width ||
            rect.height > size.height) {
            throw std::invalid_argument("height window " + std::to_string(rect.width) + "x" +
                                        std::to_string(rect.height) + " does not fit a volume of " +
                                        std::to_string(size.width) + "x" +
                                        std::to_string(size.height));
        }
        Window w;
        w.rect = rect;
        w.halves.resize(static_cast<std::size_t>(rect.width) *
                        static_cast<std::size_t>(rect.height) *
                        static_cast<std::size_t>(size.depth));
        windows_.push_back(std::move(w));
    }
}

void HeightWindows::take(int z, const float* slice) {
    for (Window& w : windows_) {
        std::uint16_t* out = w.halves.data() + static_cast<std::size_t>(w.rect.width) *
                                                   static_cast<std::size_t>(w.rect.height) *
                                                   static_cast<std::size_t>(z);
        for (int dy = 0; dy < w.rect.height; ++dy) {
            const int j = wrap(w.rect.y + dy, size_.height);
            for (int dx = 0; dx < w.rect.width; ++dx) {
                const int i = wrap(w.rect.x + dx, size_.width);
                const float value =
                    slice[static_cast<std::size_t>(i) +
                          static_cast<std::size_t>(size_.width) * static_cast<std::size_t>(j)];
                *out++ = halfFromFloat(value);  // what the texture holds
            }
        }
    }
}

float HeightWindows::texel(int i, int j, int k) const {
    for (const Window& w : windows_) {
        const int dx = wrap(i - w.rect.x, size_.width);
        const int dy = wrap(j - w.rect.y, size_.height);
        if (dx < w.rect.width && dy < w.rect.height) {
            return floatFromHalf(w.halves[static_cast<std::size_t>(dx) +
                                          static_cast<std::size_t>(w.rect.width) *
                                              (static_cast<std::size_t>(dy) +
                                               static_cast<std::size_t>(w.rect.height) *
                                                   static_cast<std::size_t>(k))]);
        }
    }
    throw std::out_of_range("height texel (" + std::to_string(i) + ", " + std::to_string(j) +
                            ") lies in no window");
}

std::size_t HeightWindows::bytes() const {
    std::size_t total = 0;
    for (const Window& w : windows_) {
        total += w.halves.size() * sizeof(std::uint16_t);
    }
    return total;
}

float HeightWindows::sample(glm::vec3 str) const {
    return sampleLinear(size_, str, [&](int i, int j, int k) { return texel(i, j, k); });
}

}  // namespace water
