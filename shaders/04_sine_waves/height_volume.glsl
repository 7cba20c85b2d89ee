// The height volume: the noise volume with the sine waves built in, its third axis time, read
// where chapter 03 reads the noise (volumeCoordinate: the slice coordinate is the time now).
#include "03_noise/noise_volume.glsl"

uniform sampler3D heightVolume;
uniform float heightMean;  // the volume's mean value: the surface centres on the plane
