// Scalar conversions between a texel channel's stored bits and the value a shader or a transfer
// sees, as the Vulkan specification defines them:
//   - "Fixed-Point Data Conversions": UNORM c / (2^b - 1); SNORM max(c / (2^(b-1) - 1), -1);
//     float to UNORM/SNORM clamps to [0, 1] / [-1, 1] and rounds to the nearest integer
//     (the spec's convertFloatToUint/Int; vksim always takes the nearer of the two candidates,
//     ties away from zero).
//   - "sRGB transfer functions" (Khronos Data Format Specification, section 13.3): the EOTF
//     used on reads and its inverse on writes.
//   - "16-bit / Unsigned 11-bit / Unsigned 10-bit Floating-Point Numbers": float16 by the host
//     conversion (round to nearest even); the unsigned 11/10-bit floats (5-bit exponent, 6/5-bit
//     mantissa, no sign) round to nearest even, negative values and -inf give 0, finite values
//     above the largest finite one give the largest finite one, +inf and NaN are kept.
//   - "Shared Exponent" (E5B9G9R9): the spec's encoding algorithm step by step.
// Values are carried as double so that every conversion into float32 or float64 rounds once.
#pragma once

#include <array>
#include <cstdint>

namespace vksim::graphics {

double UnormToFloat(uint64_t bits, unsigned width);
uint64_t FloatToUnorm(double value, unsigned width);
// `bits` holds the two's-complement channel in its low `width` bits.
double SnormToFloat(uint64_t bits, unsigned width);
uint64_t FloatToSnorm(double value, unsigned width);  // low `width` bits, two's complement

double SrgbToLinear(double encoded);  // encoded in [0, 1]
double LinearToSrgb(double linear);   // clamps to [0, 1] first

double HalfBitsToFloat(uint16_t bits);
uint16_t FloatToHalfBits(double value);

// Unsigned floats with a 5-bit exponent (bias 15) and `mantissa_bits` (6 or 5) of mantissa.
double UnsignedSmallFloatToFloat(uint32_t bits, unsigned mantissa_bits);
uint32_t FloatToUnsignedSmallFloat(double value, unsigned mantissa_bits);

// E5B9G9R9_UFLOAT_PACK32: R in bits 0-8, G 9-17, B 18-26, shared exponent 27-31.
std::array<double, 3> SharedExponentToFloat(uint32_t packed);
uint32_t FloatToSharedExponent(double red, double green, double blue);

// Sign-extends the low `width` bits of `bits` to 64 bits.
int64_t SignExtend(uint64_t bits, unsigned width);
// The largest / smallest integer of a `width`-bit unsigned or signed channel.
uint64_t UintMax(unsigned width);
int64_t SintMax(unsigned width);
int64_t SintMin(unsigned width);

}  // namespace vksim::graphics
