// The high-precision side of the accuracy suite: MPFR values, the three float formats and the
// error of a computed result in units in the last place (ULP) of the exact one.
//
// ULP rule (the one Muller's "Handbook of Floating-Point Arithmetic" calls ulp of the exact
// value): the error of `got` against the exact real r is |got - r| / ulp(r), where ulp(r) is the
// spacing of the format's numbers in r's binade (the subnormal spacing below the smallest
// normal). A correctly rounded result has error <= 0.5. An infinite result counts as the value
// 2^(emax+1), one step past the largest finite number, unless r itself rounds to infinity.
// NaN against NaN and equal infinities are exact; any other mix of NaN/Inf is an infinite
// error. Composite operations (dot, determinant...) may pass a `scale` instead of r: the error
// is then measured in ULP of that magnitude (e.g. sum |a_i b_i| for a dot product), the usual
// way to state bounds of operations that cancel.
#pragma once

#include <mpfr.h>

#include <cstdint>
#include <limits>
#include <string>

namespace vksim::accuracy {

struct FloatFormat {
  int width;         // 16, 32 or 64
  int precision;     // significand bits, hidden bit included
  int min_exponent;  // exponent of the smallest normal number
  int max_exponent;  // exponent of the largest finite number
  const char* name;  // "fp16"...
};
inline constexpr FloatFormat kHalf{16, 11, -14, 15, "fp16"};
inline constexpr FloatFormat kSingle{32, 24, -126, 127, "fp32"};
inline constexpr FloatFormat kDouble{64, 53, -1022, 1023, "fp64"};
const FloatFormat& FormatOfWidth(int width);

inline constexpr double kInfinity = std::numeric_limits<double>::infinity();
inline constexpr mpfr_prec_t kReferencePrecision = 320;

// An MPFR number at the reference precision, for use as a local.
class Real {
 public:
  Real() { mpfr_init2(value_, kReferencePrecision); }
  explicit Real(double d) : Real() { mpfr_set_d(value_, d, MPFR_RNDN); }
  ~Real() { mpfr_clear(value_); }
  Real(const Real&) = delete;
  Real& operator=(const Real&) = delete;
  mpfr_ptr get() { return value_; }
  mpfr_srcptr get() const { return value_; }
  double ToDouble() const { return mpfr_get_d(value_, MPFR_RNDN); }

 private:
  mpfr_t value_;
};

// The spacing of `format`'s numbers at magnitude |x| (x finite).
double UlpAt(const FloatFormat& format, double x);

// Rounds a double to the nearest value of the format (ties to even), widened back to double.
double RoundToFormat(const FloatFormat& format, double x);

// Error of got against the exact value, in ULP of the exact value (scale == 0) or of `scale`.
double UlpError(double got, mpfr_srcptr exact, const FloatFormat& format, double scale = 0);

// Bit patterns: a double holding a value of `format` to its raw bits and back.
uint64_t BitsOf(const FloatFormat& format, double value);
double ValueOfBits(const FloatFormat& format, uint64_t bits);

// "0x1.8p+3" style text for reports (exact, unlike %g).
std::string HexFloat(double x);

}  // namespace vksim::accuracy
