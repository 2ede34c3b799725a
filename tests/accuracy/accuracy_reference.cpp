// MPFR-side helpers of the accuracy suite; see accuracy_reference.h for the ULP rule.
#include "tests/accuracy/accuracy_reference.h"

#include <cmath>
#include <cstdio>
#include <cstring>

namespace vksim::accuracy {

const FloatFormat& FormatOfWidth(int width) {
  return width == 16 ? kHalf : width == 32 ? kSingle : kDouble;
}

double UlpAt(const FloatFormat& format, double x) {
  const double magnitude = std::fabs(x);
  int exponent = format.min_exponent;
  if (magnitude >= std::ldexp(1.0, format.min_exponent)) exponent = std::ilogb(magnitude);
  return std::ldexp(1.0, exponent - (format.precision - 1));
}

double RoundToFormat(const FloatFormat& format, double x) {
  switch (format.width) {
    case 16: return static_cast<double>(static_cast<_Float16>(x));
    case 32: return static_cast<double>(static_cast<float>(x));
    default: return x;
  }
}

double UlpError(double got, mpfr_srcptr exact, const FloatFormat& format, double scale) {
  if (mpfr_nan_p(exact)) return std::isnan(got) ? 0 : kInfinity;
  if (std::isnan(got)) return kInfinity;
  if (mpfr_inf_p(exact)) return (std::isinf(got) && (got > 0) == (mpfr_sgn(exact) > 0)) ? 0 : kInfinity;
  Real got_value;
  if (std::isinf(got)) {
    // Correct if the exact value is at least max + ulp(max)/2, the point where rounding to
    // nearest gives infinity; otherwise it counts as 2^(emax+1).
    Real threshold;
    mpfr_set_ui_2exp(threshold.get(), 1, format.max_exponent + 1, MPFR_RNDN);
    Real half_ulp;
    mpfr_set_ui_2exp(half_ulp.get(), 1, format.max_exponent - format.precision, MPFR_RNDN);
    mpfr_sub(threshold.get(), threshold.get(), half_ulp.get(), MPFR_RNDN);
    Real magnitude;
    mpfr_abs(magnitude.get(), exact, MPFR_RNDN);
    if ((got > 0) == (mpfr_sgn(exact) > 0) && mpfr_cmp(magnitude.get(), threshold.get()) >= 0) return 0;
    mpfr_set_ui_2exp(got_value.get(), 1, format.max_exponent + 1, MPFR_RNDN);
    if (got < 0) mpfr_neg(got_value.get(), got_value.get(), MPFR_RNDN);
  } else {
    mpfr_set_d(got_value.get(), got, MPFR_RNDN);
  }
  Real difference;
  mpfr_sub(difference.get(), got_value.get(), exact, MPFR_RNDN);
  mpfr_abs(difference.get(), difference.get(), MPFR_RNDN);
  long ulp_exponent = format.min_exponent;
  if (scale > 0) {
    if (scale >= std::ldexp(1.0, format.min_exponent)) ulp_exponent = std::ilogb(scale);
  } else if (!mpfr_zero_p(exact)) {
    ulp_exponent = std::max<long>(mpfr_get_exp(exact) - 1, format.min_exponent);
  }
  mpfr_mul_2si(difference.get(), difference.get(), -(ulp_exponent - (format.precision - 1)), MPFR_RNDN);
  return mpfr_get_d(difference.get(), MPFR_RNDU);
}

uint64_t BitsOf(const FloatFormat& format, double value) {
  switch (format.width) {
    case 16: {
      const _Float16 h = static_cast<_Float16>(value);
      uint16_t bits;
      std::memcpy(&bits, &h, 2);
      return bits;
    }
    case 32: {
      const float f = static_cast<float>(value);
      uint32_t bits;
      std::memcpy(&bits, &f, 4);
      return bits;
    }
    default: {
      uint64_t bits;
      std::memcpy(&bits, &value, 8);
      return bits;
    }
  }
}

double ValueOfBits(const FloatFormat& format, uint64_t bits) {
  switch (format.width) {
    case 16: {
      const auto narrow = static_cast<uint16_t>(bits);
      _Float16 h;
      std::memcpy(&h, &narrow, 2);
      return static_cast<double>(h);
    }
    case 32: {
      const auto narrow = static_cast<uint32_t>(bits);
      float f;
      std::memcpy(&f, &narrow, 4);
      return static_cast<double>(f);
    }
    default: {
      double d;
      std::memcpy(&d, &bits, 8);
      return d;
    }
  }
}

std::string HexFloat(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%a", x);
  return text;
}

}  // namespace vksim::accuracy
