#include "chapters/04_sine_waves/wave_texture.hpp"

#include <algorithm>

namespace water {

WaveTextureStats buildWaveTexture(NoiseTexture& texture, const RandomLattice& lattice, int zoom,
                                  const std::vector<Wave>& waves, const WaveVolumeParams& params,
                                  const SliceFinish& then) {
    const NoiseSize size = lattice.size();
    const WaveSliceMixer mixer(size, waves, params);
    const std::size_t sliceSize =
        static_cast<std::size_t>(size.width) * static_cast<std::size_t>(size.height);
    std::vector<double> sums(static_cast<std::size_t>(size.depth), 0.0);
    std::vector<float> lows(static_cast<std::size_t>(size.depth), 1e30f);
    std::vector<float> highs(static_cast<std::size_t>(size.depth), -1e30f);
    texture.build(lattice, zoom, [&](int z, float* slice) {
        mixer.mix(z, slice);
        double sum = 0.0;
        float low = slice[0];
        float high = slice[0];
        for (std::size_t i = 0; i < sliceSize; ++i) {
            sum += slice[i];
            low = std::min(low, slice[i]);
            high = std::max(high, slice[i]);
        }
        const auto k = static_cast<std::size_t>(z);  // each slice is finished by one thread
        sums[k] = sum;
        lows[k] = low;
        highs[k] = high;
        if (then) {
            then(z, slice);
        }
    });
    double total = 0.0;
    for (double sum : sums) {
        total += sum;
    }
    WaveTextureStats stats;
    stats.mean = static_cast<float>(total / (static_cast<double>(sliceSize) * size.depth));
    stats.min = *std::min_element(lows.begin(), lows.end());
    stats.max = *std::max_element(highs.begin(), highs.end());
    return stats;
}

}  // namespace water
