// The wave field's parameters as uniforms (SineWaveWater::declare): each `--set` name
// (waves.height) is a member of this struct. The waves themselves (wave1.amplitude, ...) are
// built into the height volume on the CPU and are not uniforms.

struct WavesParams {
    float height;  // metres per unit of the volume: the surface is height * (value - mean)
};
uniform WavesParams waves;
