// The noise volume's parameters as uniforms (NoisyWater::declare): each `--set` name
// (noise.slice, ...) is a member of this struct.

struct NoiseParams {
    float slice;    // which z slice is shown, 0..1 through the volume (the program turns it
                    // into sliceCoordinate, the centre of that slice's texels)
    float onWater;  // how strongly the volume's value brightens and darkens the water
    float tiles;    // how often the volume repeats across the pool
};
uniform NoiseParams noise;
