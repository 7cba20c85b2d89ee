// Reading back the NRRD files that chapters/03_noise/nrrd.hpp writes, for the tests: the same
// subset (any positive sizes; '#' comment lines and any key:=value lines are allowed).
#pragma once

#include <map>
#include <string>

#include "chapters/03_noise/noise.hpp"

namespace water::test {

// The key/value pairs go to *keyValues when given. Throws std::runtime_error with the path and
// what is wrong otherwise.
NoiseVolume readNrrd(const std::string& path,
                     std::map<std::string, std::string>* keyValues = nullptr);

}  // namespace water::test
