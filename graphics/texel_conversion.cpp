// The spec's texel conversions (see texel_conversion.h for the rules and their sections).
#include "graphics/texel_conversion.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

namespace vksim::graphics {

uint64_t UintMax(unsigned width) { return width >= 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1; }
int64_t SintMax(unsigned width) { return static_cast<int64_t>(UintMax(width - 1)); }
int64_t SintMin(unsigned width) { return -SintMax(width) - 1; }

int64_t SignExtend(uint64_t bits, unsigned width) {
  if (width >= 64) return static_cast<int64_t>(bits);
  const uint64_t sign = uint64_t{1} << (width - 1);
  bits &= UintMax(width);
  return static_cast<int64_t>((bits ^ sign) - sign);
}

double UnormToFloat(uint64_t bits, unsigned width) {
  return static_cast<double>(bits & UintMax(width)) / static_cast<double>(UintMax(width));
}

uint64_t FloatToUnorm(double value, unsigned width) {
  if (std::isnan(value)) return 0;
  const double clamped = std::clamp(value, 0.0, 1.0);
  return static_cast<uint64_t>(std::floor(clamped * static_cast<double>(UintMax(width)) + 0.5));
}

double SnormToFloat(uint64_t bits, unsigned width) {
  const double c = static_cast<double>(SignExtend(bits, width));
  return std::max(c / static_cast<double>(SintMax(width)), -1.0);
}

uint64_t FloatToSnorm(double value, unsigned width) {
  if (std::isnan(value)) return 0;
  const double scaled = std::clamp(value, -1.0, 1.0) * static_cast<double>(SintMax(width));
  const double rounded = scaled < 0 ? -std::floor(-scaled + 0.5) : std::floor(scaled + 0.5);
  return static_cast<uint64_t>(static_cast<int64_t>(rounded)) & UintMax(width);
}

double SrgbToLinear(double encoded) {
  return encoded <= 0.04045 ? encoded / 12.92 : std::pow((encoded + 0.055) / 1.055, 2.4);
}

double LinearToSrgb(double linear) {
  if (std::isnan(linear)) return 0.0;
  const double l = std::clamp(linear, 0.0, 1.0);
  return l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
}

double HalfBitsToFloat(uint16_t bits) {
  return static_cast<double>(std::bit_cast<_Float16>(bits));
}

uint16_t FloatToHalfBits(double value) {
  return std::bit_cast<uint16_t>(static_cast<_Float16>(value));
}

double UnsignedSmallFloatToFloat(uint32_t bits, unsigned mantissa_bits) {
  const uint32_t mantissa = bits & ((1u << mantissa_bits) - 1);
  const uint32_t exponent = (bits >> mantissa_bits) & 31u;
  const double fraction = static_cast<double>(mantissa) / static_cast<double>(1u << mantissa_bits);
  if (exponent == 0) return std::ldexp(fraction, -14);
  if (exponent == 31) {
    return mantissa == 0 ? std::numeric_limits<double>::infinity()
                         : std::numeric_limits<double>::quiet_NaN();
  }
  return std::ldexp(1.0 + fraction, static_cast<int>(exponent) - 15);
}

uint32_t FloatToUnsignedSmallFloat(double value, unsigned mantissa_bits) {
  const uint32_t kExponentAllOnes = 31u << mantissa_bits;
  const uint32_t kMaxFinite = kExponentAllOnes - 1;
  if (std::isnan(value)) return kExponentAllOnes | (1u << (mantissa_bits - 1));
  if (!(value > 0)) return 0;  // negative values, -inf and both zeros
  if (std::isinf(value)) return kExponentAllOnes;
  int e2 = 0;
  std::frexp(value, &e2);  // value = m * 2^e2, m in [0.5, 1): the leading bit is 2^(e2 - 1)
  const int exponent = std::max(e2 - 1, -14);  // below 2^-14 the value is denormal
  // The mantissa including the leading bit, in units of the last place, rounded to nearest even.
  const double units = std::nearbyint(std::ldexp(value, mantissa_bits - exponent));
  // Denormals have biased exponent 0 and no leading bit; a carry out of the mantissa moves into
  // the exponent field by plain addition in both cases.
  const uint64_t biased = exponent == -14 && units < std::ldexp(1.0, mantissa_bits)
                              ? static_cast<uint64_t>(units)
                              : (static_cast<uint64_t>(exponent + 14) << mantissa_bits) +
                                    static_cast<uint64_t>(units);
  return biased >= kExponentAllOnes ? kMaxFinite : static_cast<uint32_t>(biased);
}

namespace {
constexpr int kSharedMantissaBits = 9;  // N
constexpr int kSharedBias = 15;         // B
constexpr int kSharedMaxExponent = 31;  // Emax
}  // namespace

std::array<double, 3> SharedExponentToFloat(uint32_t packed) {
  const int exponent = static_cast<int>(packed >> 27);
  const double scale = std::ldexp(1.0, exponent - kSharedBias - kSharedMantissaBits);
  return {static_cast<double>(packed & 511u) * scale,
          static_cast<double>((packed >> 9) & 511u) * scale,
          static_cast<double>((packed >> 18) & 511u) * scale};
}

uint32_t FloatToSharedExponent(double red, double green, double blue) {
  const double max_value = static_cast<double>((1 << kSharedMantissaBits) - 1) /
                           static_cast<double>(1 << kSharedMantissaBits) *
                           std::ldexp(1.0, kSharedMaxExponent - kSharedBias);
  auto clamp = [&](double c) { return std::isnan(c) ? 0.0 : std::clamp(c, 0.0, max_value); };
  const double r = clamp(red), g = clamp(green), b = clamp(blue);
  const double max_c = std::max({r, g, b});
  int floor_log2 = -kSharedBias - 1;  // for max_c == 0, log2 is -inf and the max picks -B - 1
  if (max_c > 0) {
    int e2 = 0;
    std::frexp(max_c, &e2);
    floor_log2 = std::max(-kSharedBias - 1, e2 - 1);
  }
  const int exp_p = floor_log2 + 1 + kSharedBias;
  const double max_s = std::floor(max_c / std::ldexp(1.0, exp_p - kSharedBias - kSharedMantissaBits) + 0.5);
  const int exp_s = max_s < static_cast<double>(1 << kSharedMantissaBits) ? exp_p : exp_p + 1;
  const double unit = std::ldexp(1.0, exp_s - kSharedBias - kSharedMantissaBits);
  auto mantissa = [&](double c) { return static_cast<uint32_t>(std::floor(c / unit + 0.5)); };
  return mantissa(r) | (mantissa(g) << 9) | (mantissa(b) << 18) |
         (static_cast<uint32_t>(exp_s) << 27);
}

}  // namespace vksim::graphics
