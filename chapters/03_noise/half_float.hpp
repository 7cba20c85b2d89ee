// Half floats (IEEE 754 binary16, GL_HALF_FLOAT): what the noise textures hold. 10 mantissa
// bits, so a value in [0, 1) moves by at most 2^-12 (half of one step at the top octave), about
// 16 times less than one step of an 8-bit pixel (1/255), in half the memory of floats.
#pragma once

#include <cstddef>
#include <cstdint>

namespace water {

// Rounds to nearest, ties to even; too large gives infinity; NaN stays NaN.
std::uint16_t halfFromFloat(float value);
float floatFromHalf(std::uint16_t half);

// halves[i] = halfFromFloat(values[i]) for i < count, in a form the compiler vectorises.
void halvesFromFloats(const float* values, std::uint16_t* halves, std::size_t count);

}  // namespace water
