#include "chapters/03_noise/half_float.hpp"

#include <cmath>
#include <cstring>

namespace water {

namespace {

std::uint32_t bitsOf(float value) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &value, sizeof bits);
    return bits;
}

float floatOfBits(std::uint32_t bits) {
    float value = 0.0f;
    std::memcpy(&value, &bits, sizeof value);
    return value;
}

constexpr std::uint32_t kSmallestNormal = 0x38800000u;    // 2^-14, the smallest normal half
constexpr std::uint32_t kRoundsToInfinity = 0x477ff000u;  // 65520, halfway to 65536

// A magnitude in [2^-14, 65520) as a normal half: rebias the exponent from 127 to 15 (subtract
// 112 << 23) and keep the top 10 of the 23 mantissa bits. The 13 dropped bits round to nearest,
// ties to even, by adding just under half a unit (0xfff) plus the last kept bit before
// truncating: a tie then carries only into an odd mantissa. A carry out of the mantissa
// correctly moves the value to the next power of two. No branch, so loops of it vectorise.
std::uint32_t normalHalf(std::uint32_t magnitude) {
    const std::uint32_t lastKept = (magnitude >> 13) & 1u;
    return (magnitude - (112u << 23) + 0xfffu + lastKept) >> 13;
}

}  // namespace

std::uint16_t halfFromFloat(float value) {
    // binary32: sign, 8 exponent bits (bias 127), 23 mantissa bits;
    // binary16: sign, 5 exponent bits (bias 15), 10 mantissa bits.
    const std::uint32_t bits = bitsOf(value);
    const auto sign = static_cast<std::uint16_t>((bits >> 16) & 0x8000u);
    const std::uint32_t magnitude = bits & 0x7fffffffu;
    if (magnitude > 0x7f800000u) {
        return static_cast<std::uint16_t>(sign | 0x7e00u);  // NaN
    }
    if (magnitude >= kRoundsToInfinity) {
        return static_cast<std::uint16_t>(sign | 0x7c00u);  // infinity, and what rounds to it
    }
    if (magnitude < kSmallestNormal) {
        // Below 2^-14 a half is subnormal: its bits count units of 2^-24. In 0.5 + |value| the
        // last mantissa bit is worth 2^-24, so the float addition itself rounds |value| to a
        // whole number of those units (to nearest, ties to even), and that number is what the
        // low mantissa bits of the sum hold above 0.5's.
        const float sum = floatOfBits(magnitude) + 0.5f;
        return static_cast<std::uint16_t>(sign | (bitsOf(sum) - bitsOf(0.5f)));
    }
    return static_cast<std::uint16_t>(sign | normalHalf(magnitude));
}

float floatFromHalf(std::uint16_t half) {
    const std::uint32_t sign = (static_cast<std::uint32_t>(half) & 0x8000u) << 16;
    const std::uint32_t exponent = (half >> 10) & 0x1fu;
    const std::uint32_t mantissa = half & 0x3ffu;
    if (exponent == 0) {  // zero or subnormal: mantissa * 2^-24
        const float magnitude = std::ldexp(static_cast<float>(mantissa), -24);
        return sign != 0 ? -magnitude : magnitude;
    }
    if (exponent == 31) {  // infinity or NaN
        return floatOfBits(sign | 0x7f800000u | (mantissa << 13));
    }
    return floatOfBits(sign | ((exponent + 112u) << 23) | (mantissa << 13));
}

// Noise lies in [2^-14, 1) in practice, where every value is a normal half. So the first pass
// converts every value as if it were one, and notes whether any was not; only then does a second
// pass convert them all again, one by one.
void halvesFromFloats(const float* values, std::uint16_t* halves, std::size_t count) {
    std::uint32_t outside = 0;
    for (std::size_t i = 0; i < count; ++i) {
        const std::uint32_t bits = bitsOf(values[i]);
        const std::uint32_t magnitude = bits & 0x7fffffffu;
        halves[i] = static_cast<std::uint16_t>(((bits >> 16) & 0x8000u) |
                                               (normalHalf(magnitude) & 0x7fffu));
        // Unsigned wrap-around: true below the smallest normal and from 65520 up.
        outside |= static_cast<std::uint32_t>(magnitude - kSmallestNormal >=
                                              kRoundsToInfinity - kSmallestNormal);
    }
    if (outside != 0) {
        for (std::size_t i = 0; i < count; ++i) {
            halves[i] = halfFromFloat(values[i]);
        }
    }
}

}  // namespace water
