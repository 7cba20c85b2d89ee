// Writing the noise volume as NRRD (http://teem.sourceforge.net/nrrd/format.html), readable by
// e.g. ParaView, 3D Slicer and teem's unu. (The tests read it back: tests/nrrd_reader.hpp.)
//
// The file is exactly:
//
//   NRRD0004
//   type: float
//   dimension: 3
//   sizes: W H D
//   encoding: raw
//   endian: little
//   noise.seed:=S
//   noise.zoom:=Z
//   <blank line>
//   W*H*D raw little-endian IEEE-754 floats, x fastest, then y, then z
#pragma once

#include <cstdint>
#include <functional>
#include <string>

#include "chapters/03_noise/noise.hpp"

namespace water {

// Writes z slice z of the volume (width * height floats, x fastest) to `slice`.
using NrrdSliceSource = std::function<void(int z, float* slice)>;

// Writes the volume of `size`, one z slice at a time from `source`, to `path` through a
// temporary file beside it that is renamed into place, so a failure never leaves a half-written
// file at `path` (nor the temporary). Throws std::runtime_error naming the path and the reason,
// std::invalid_argument on a size that is not positive, and whatever `source` throws.
void writeNrrd(const std::string& path, NoiseSize size, std::uint32_t seed, int zoom,
               const NrrdSliceSource& source);
// The same for a stored volume; std::invalid_argument if its values do not match its size.
void writeNrrd(const std::string& path, const NoiseVolume& volume, std::uint32_t seed, int zoom);

}  // namespace water
