// Writing the noise volume as NRRD (http://teem.sourceforge.net/nrrd/format.html),
// readable by e.g. ParaView, 3D Slicer and teem's unu, and reading that same
// subset back (for the tests).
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
#include <map>
#include <string>

#include "chapters/03_noise/noise.hpp"

namespace water {

// Writes `volume` to `path` through a temporary file beside it that is renamed
// into place, so a failure never leaves a half-written file at `path` (nor the
// temporary). Throws std::runtime_error naming the path and the reason, and
// std::invalid_argument if volume.values does not match its size.
void writeNrrd(const std::string& path, const NoiseVolume& volume, std::uint32_t seed, int zoom);

// Reads a file in the subset above (any positive sizes; '#' comment lines and
// any key:=value lines are allowed). The key/value pairs go to *keyValues when
// given. Throws std::runtime_error with the path and what is wrong otherwise.
NoiseVolume readNrrd(const std::string& path,
                     std::map<std::string, std::string>* keyValues = nullptr);

}  // namespace water
