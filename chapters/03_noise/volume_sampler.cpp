#include "chapters/03_noise/volume_sampler.hpp"

#include <cassert>
#include <cmath>

namespace water {

LinearTap linearTap(float s, int n) {
    const double u = static_cast<double>(s) * n - 0.5;
    const double cell = std::floor(u);
    // Wrap in double so large coordinates do not overflow int.
    const double wrapped = cell - std::floor(cell / n) * n;
    int lower = static_cast<int>(wrapped);
    if (lower >= n) {  // rounding of the wrap at the top edge
        lower = 0;
    }
    const int upper = lower + 1 == n ? 0 : lower + 1;
    return LinearTap{lower, upper, static_cast<float>(u - cell)};
}

float sampleVolumeLinear(const NoiseVolume& volume, glm::vec3 str) {
    assert(volume.width >= 1 && volume.height >= 1 && volume.depth >= 1);
    assert(volume.values.size() == static_cast<std::size_t>(volume.width) *
                                       static_cast<std::size_t>(volume.height) *
                                       static_cast<std::size_t>(volume.depth));
    return sampleLinear(volume.size(), str,
                        [&](int i, int j, int k) { return volume.at(i, j, k); });
}

}  // namespace water
