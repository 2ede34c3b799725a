// One definition of the scalar results that the host leaves undefined (or that C++ forbids),
// shared by the SPIR-V and PTX executors so both paths agree and each rule is tested once:
//   - integer division by zero: quotient is all ones; remainder/modulo is the dividend
//     (what NVIDIA hardware returns for div.u32 / rem.u32)
//   - INT_MIN / -1 wraps to INT_MIN, INT_MIN % -1 is 0
//   - shifts by the width or more: left/logical right give 0, arithmetic right gives the sign
//     fill (PTX's clamping rule)
//   - float to int: NaN gives 0, out-of-range values saturate to the type's limits
//   - min/max with one NaN operand return the other operand; -0 orders below +0
//   - integer dot products (OpSDot ... OpSUDotAccSat): products and the sum that overflow the
//     result width (undefined in SPIR-V) wrap; only the final accumulation saturates
// and the scalar operations both executors need once: wrapping narrow arithmetic, integer
// min/max, bit reverse, bit-field insert/extract, extended add/sub/multiply, find LSB/MSB,
// FRem/FMod, round-half-even, and the IEEE rounding modes PTX names (rn, rz, rm, rp) for
// +, -, *, /, sqrt and double-to-float conversion.
// Everything here is constexpr-friendly or branch-light so handlers vectorize.
#pragma once

#include <bit>
#include <cmath>
#include <concepts>
#include <cstdint>
#include <limits>
#include <type_traits>

namespace vksim::simt {

template <std::unsigned_integral T>
constexpr T UDiv(T a, T b) {
  return b == 0 ? std::numeric_limits<T>::max() : static_cast<T>(a / b);
}
template <std::unsigned_integral T>
constexpr T UMod(T a, T b) {
  return b == 0 ? a : static_cast<T>(a % b);
}

template <std::signed_integral T>
constexpr T SDiv(T a, T b) {
  if (b == 0) return static_cast<T>(-1);
  if (b == -1) return static_cast<T>(static_cast<std::make_unsigned_t<T>>(0) -
                                     static_cast<std::make_unsigned_t<T>>(a));  // wraps INT_MIN
  return static_cast<T>(a / b);
}
// OpSRem: the sign of the result follows the dividend.
template <std::signed_integral T>
constexpr T SRem(T a, T b) {
  if (b == 0) return a;
  if (b == -1) return 0;
  return static_cast<T>(a % b);
}
// OpSMod: the sign of the result follows the divisor.
template <std::signed_integral T>
constexpr T SMod(T a, T b) {
  const T r = SRem(a, b);
  if (b == 0) return r;
  return (r != 0 && ((r < 0) != (b < 0))) ? static_cast<T>(r + b) : r;
}

template <std::integral T, std::integral S>
constexpr T ShiftLeft(T a, S amount) {
  using U = std::make_unsigned_t<T>;
  const uint64_t n = static_cast<uint64_t>(static_cast<std::make_unsigned_t<S>>(amount));
  return n >= sizeof(T) * 8 ? T{0} : static_cast<T>(static_cast<U>(static_cast<U>(a) << n));
}
template <std::integral T, std::integral S>
constexpr T ShiftRightLogical(T a, S amount) {
  using U = std::make_unsigned_t<T>;
  const uint64_t n = static_cast<uint64_t>(static_cast<std::make_unsigned_t<S>>(amount));
  return n >= sizeof(T) * 8 ? T{0} : static_cast<T>(static_cast<U>(a) >> n);
}
template <std::integral T, std::integral S>
constexpr T ShiftRightArithmetic(T a, S amount) {
  using I = std::make_signed_t<T>;
  const uint64_t n = static_cast<uint64_t>(static_cast<std::make_unsigned_t<S>>(amount));
  const I v = static_cast<I>(a);
  return static_cast<T>(n >= sizeof(T) * 8 ? (v < 0 ? I{-1} : I{0}) : static_cast<I>(v >> n));
}

// Float to integer with round toward zero, NaN -> 0, saturation at the limits.
template <std::integral I, typename F>
constexpr I FloatToInt(F f) {
  const double d = static_cast<double>(f);
  if (d != d) return 0;
  if (d <= static_cast<double>(std::numeric_limits<I>::min())) return std::numeric_limits<I>::min();
  // max() of 64-bit types is not representable; compare against 2^bits (exact in double).
  constexpr double kTwoPowBits = static_cast<double>(uint64_t{1} << (sizeof(I) * 8 - 1)) *
                                 (std::is_signed_v<I> ? 1.0 : 2.0);
  if (d >= kTwoPowBits) return std::numeric_limits<I>::max();
  return static_cast<I>(d);
}

// IEEE-754 minNum/maxNum with -0 < +0: one NaN operand yields the other.
template <typename F>
constexpr F FMin(F a, F b) {
  if (a != a) return b;
  if (b != b) return a;
  if (a == b) return std::signbit(static_cast<double>(a)) ? a : b;
  return a < b ? a : b;
}
template <typename F>
constexpr F FMax(F a, F b) {
  if (a != a) return b;
  if (b != b) return a;
  if (a == b) return std::signbit(static_cast<double>(a)) ? b : a;
  return a > b ? a : b;
}
template <typename F>
constexpr F FClamp(F x, F lo, F hi) {
  return FMin(FMax(x, lo), hi);
}

// ---- Integer helpers every executor shares ----

// Wrapping integer arithmetic: narrow unsigned operands promote to (signed) int in C++, where a
// 16-bit product can overflow, so sums and products are formed in unsigned int at least.
// Floats are their own wrapping type, so sums and products of any domain can share one form.
template <typename T, bool = std::is_integral_v<T>>
struct WrappingOf {
  using type = T;
};
template <typename T>
struct WrappingOf<T, true> {
  using type = std::conditional_t<(sizeof(T) < sizeof(unsigned)), unsigned, std::make_unsigned_t<T>>;
};
template <typename T>
using Wrapping = typename WrappingOf<T>::type;
template <typename T>
constexpr Wrapping<T> Wrap(T v) {
  return static_cast<Wrapping<T>>(v);
}

// Integer min/max (signedness is the type's); float min/max are FMin/FMax below.
template <std::integral T>
constexpr T IMin(T a, T b) {
  return b < a ? b : a;
}
template <std::integral T>
constexpr T IMax(T a, T b) {
  return a < b ? b : a;
}
template <std::integral T>
constexpr T IClamp(T x, T lo, T hi) {
  return IMin(IMax(x, lo), hi);
}

template <std::integral T>
constexpr T BitReverse(T a) {
  using U = std::make_unsigned_t<T>;
  U r = 0;
  const U u = static_cast<U>(a);
  for (unsigned i = 0; i < sizeof(T) * 8; ++i) r = static_cast<U>(r | (((u >> i) & 1u) << (sizeof(T) * 8 - 1 - i)));
  return static_cast<T>(r);
}

// Bit-field insert/extract with offset and count clamped to the width (SPIR-V leaves
// out-of-range values undefined; PTX's bfi/bfe clamp the same way).
template <std::integral T>
constexpr T BitFieldInsert(T base, T insert, uint32_t offset, uint32_t count) {
  using U = std::make_unsigned_t<T>;
  constexpr uint32_t kBits = sizeof(T) * 8;
  const uint32_t o = offset < kBits ? offset : kBits;
  const uint32_t c = count < kBits - o ? count : kBits - o;
  if (c == 0) return base;
  const U field = c >= kBits ? static_cast<U>(~U{0}) : static_cast<U>((U{1} << c) - 1);
  const U mask = static_cast<U>(field << o);
  return static_cast<T>((static_cast<U>(base) & static_cast<U>(~mask)) | (static_cast<U>(static_cast<U>(insert) << o) & mask));
}
template <std::integral T, bool kSigned>
constexpr T BitFieldExtract(T base, uint32_t offset, uint32_t count) {
  using U = std::make_unsigned_t<T>;
  constexpr uint32_t kBits = sizeof(T) * 8;
  const uint32_t o = offset < kBits ? offset : kBits;
  const uint32_t c = count < kBits - o ? count : kBits - o;
  if (c == 0) return 0;
  const U shifted = o >= kBits ? U{0} : static_cast<U>(static_cast<U>(base) >> o);
  U v = c >= kBits ? shifted : static_cast<U>(shifted & static_cast<U>((U{1} << c) - 1));
  if (kSigned && c < kBits && ((v >> (c - 1)) & 1u)) v = static_cast<U>(v | static_cast<U>(~U{0} << c));
  return static_cast<T>(v);
}

// Extended arithmetic: {low or sum, high or carry/borrow}.
template <std::integral T>
struct WidePair {
  T low, high;
};
template <std::integral T>
constexpr WidePair<T> AddCarry(T a, T b) {
  using U = std::make_unsigned_t<T>;
  const U s = static_cast<U>(static_cast<U>(a) + static_cast<U>(b));
  return {static_cast<T>(s), s < static_cast<U>(a) ? T{1} : T{0}};
}
template <std::integral T>
constexpr WidePair<T> SubBorrow(T a, T b) {
  using U = std::make_unsigned_t<T>;
  return {static_cast<T>(static_cast<U>(a) - static_cast<U>(b)), static_cast<U>(a) < static_cast<U>(b) ? T{1} : T{0}};
}
// The full product; signed when T is signed (SMulExtended, mul.wide.s), unsigned otherwise.
template <std::integral T>
constexpr WidePair<T> MulExtended(T a, T b) {
  if constexpr (sizeof(T) == 8) {
    using W = std::conditional_t<std::is_signed_v<T>, __int128, unsigned __int128>;
    const W p = static_cast<W>(a) * static_cast<W>(b);
    return {static_cast<T>(p), static_cast<T>(p >> 64)};
  } else {
    using W = std::conditional_t<std::is_signed_v<T>, int64_t, uint64_t>;
    const W p = static_cast<W>(a) * static_cast<W>(b);
    return {static_cast<T>(p), static_cast<T>(static_cast<uint64_t>(p) >> (sizeof(T) * 8))};
  }
}

// Bit positions, -1 when there is none: the lowest set bit; the highest set bit; for signed
// values the highest bit that differs from the sign.
template <std::integral T>
constexpr T FindLsb(T a) {
  using U = std::make_unsigned_t<T>;
  return a == 0 ? static_cast<T>(-1) : static_cast<T>(std::countr_zero(static_cast<U>(a)));
}
template <std::integral T>
constexpr T FindUMsb(T a) {
  using U = std::make_unsigned_t<T>;
  const U u = static_cast<U>(a);
  return u == 0 ? static_cast<T>(-1) : static_cast<T>(sizeof(T) * 8 - 1 - std::countl_zero(u));
}
template <std::integral T>
constexpr T FindSMsb(T a) {
  using U = std::make_unsigned_t<T>;
  const U u = a < 0 ? static_cast<U>(~static_cast<U>(a)) : static_cast<U>(a);
  return u == 0 ? static_cast<T>(-1) : static_cast<T>(sizeof(T) * 8 - 1 - std::countl_zero(u));
}

// ---- Float helpers ----

// Float math runs at least in float: _Float16 has no library functions of its own, and
// float's 24 bits make +,-,*,/ and sqrt of halves correctly rounded after the final rounding.
template <typename T>
using WideFloat = std::conditional_t<std::is_same_v<T, _Float16>, float, T>;

// OpFRem: the sign follows the dividend (C's fmod). OpFMod: the sign follows the divisor.
template <typename T>
inline T FRem(T a, T b) {
  return static_cast<T>(std::fmod(static_cast<WideFloat<T>>(a), static_cast<WideFloat<T>>(b)));
}
template <typename T>
inline T FMod(T a, T b) {
  const WideFloat<T> wa = a, wb = b;
  WideFloat<T> r = std::fmod(wa, wb);
  if (r != 0 && (std::signbit(r) != std::signbit(wb))) r += wb;
  return static_cast<T>(r);
}

// Round half to even, exactly, for any double (std::nearbyint would depend on the thread's
// rounding mode).
inline double RoundEven(double x) {
  if (!std::isfinite(x) || std::fabs(x) >= 4503599627370496.0) return x;
  const double r = x - std::remainder(x, 1.0);  // remainder is exact; ties pick the even quotient
  return r == 0 ? std::copysign(0.0, x) : r;
}

// ---- IEEE rounding modes (PTX .rn .rz .rm .rp) ----
// The host computes in round-to-nearest-even; a directed result is the nearest one adjusted
// by one ULP when the exact error of the rounded result (recovered exactly: TwoSum for sums,
// fma for products, quotients and roots) points the other way. No change of the host's
// floating-point environment, so this is safe on any thread and vectorizes.
enum class RoundingMode : uint8_t { kNearestEven, kTowardZero, kDown, kUp };

// r is the round-to-nearest result of an exact value whose error `exact - r` has the sign of
// `error` (0: exact). Overflowed results are brought back to the largest finite value where
// the mode rounds toward it.
template <std::floating_point F>
inline F Directed(F r, F error, RoundingMode mode, bool overflowed) {
  const F inf = std::numeric_limits<F>::infinity();
  if (overflowed) {
    const F max = std::numeric_limits<F>::max();
    switch (mode) {
      case RoundingMode::kNearestEven: return r;
      case RoundingMode::kTowardZero: return r > 0 ? max : -max;
      case RoundingMode::kDown: return r > 0 ? max : r;
      case RoundingMode::kUp: return r < 0 ? -max : r;
    }
    return r;
  }
  if (error == 0 || error != error) return r;
  switch (mode) {
    case RoundingMode::kNearestEven: return r;
    case RoundingMode::kTowardZero:
      return (r > 0 && error < 0) || (r < 0 && error > 0) ? std::nextafter(r, F{0}) : r;
    case RoundingMode::kDown: return error < 0 ? std::nextafter(r, -inf) : r;
    case RoundingMode::kUp: return error > 0 ? std::nextafter(r, inf) : r;
  }
  return r;
}

template <std::floating_point F>
inline F AddRounded(F a, F b, RoundingMode mode) {
  const F r = a + b;
  if (!std::isfinite(r)) return Directed(r, F{0}, mode, std::isinf(r) && std::isfinite(a) && std::isfinite(b));
  const F bv = r - a, av = r - bv;  // TwoSum: the exact error of r
  const F error = (a - av) + (b - bv);
  return Directed(r, error, mode, false);
}
template <std::floating_point F>
inline F SubRounded(F a, F b, RoundingMode mode) {
  return AddRounded(a, static_cast<F>(-b), mode);
}
template <std::floating_point F>
inline F MulRounded(F a, F b, RoundingMode mode) {
  const F r = a * b;
  if (!std::isfinite(r)) return Directed(r, F{0}, mode, std::isinf(r) && std::isfinite(a) && std::isfinite(b));
  return Directed(r, std::fma(a, b, -r), mode, false);  // a*b - r, exact
}
template <std::floating_point F>
inline F DivRounded(F a, F b, RoundingMode mode) {
  const F r = a / b;
  if (!std::isfinite(r)) return Directed(r, F{0}, mode, std::isinf(r) && std::isfinite(a) && b != 0);
  const F remainder = std::fma(-r, b, a);  // a - r*b, exact; a/b - r has its sign times b's
  return Directed(r, b < 0 ? -remainder : remainder, mode, false);
}
template <std::floating_point F>
inline F SqrtRounded(F a, RoundingMode mode) {
  const F r = std::sqrt(a);
  if (!std::isfinite(r) || r == 0) return r;
  return Directed(r, std::fma(-r, r, a), mode, false);  // a - r*r, exact; sqrt(a) - r has its sign
}
// double -> float in a rounding mode (PTX cvt.rz.f32.f64 & co).
inline float ToFloatRounded(double d, RoundingMode mode) {
  const float r = static_cast<float>(d);
  if (std::isnan(d)) return r;
  if (std::isinf(r)) return Directed(r, 0.0f, mode, !std::isinf(d));
  const double error = d - static_cast<double>(r);  // exact: both are doubles near each other
  return Directed(r, static_cast<float>(error > 0 ? 1 : (error < 0 ? -1 : 0)), mode, false);
}

// ---- Integer dot products (SPV_KHR_integer_dot_product) ----
// The SPIR-V rule: every component is sign-extended (signed operand) or zero-extended to the
// result's width, the extended vectors are multiplied componentwise and summed, and the
// AccSat forms add the accumulator with saturation (signed for SDot/SUDot, unsigned for UDot).
// Overflow before the accumulation is undefined; here it wraps. Values are carried as the
// unsigned type of the result width (the registers hold bits; signedness is the opcode's).

// Component k (0..3) of a 32-bit integer read as PackedVectorFormat4x8Bit: bits 8k..8k+7.
constexpr uint8_t PackedComponent(uint32_t packed, unsigned k) {
  return static_cast<uint8_t>(packed >> (8 * k));
}

// A component of width sizeof(A) extended to the unsigned result type R.
template <std::unsigned_integral R, bool kSigned, std::unsigned_integral A>
constexpr R ExtendComponent(A a) {
  static_assert(sizeof(R) >= sizeof(A));
  if constexpr (kSigned) {
    return static_cast<R>(static_cast<std::make_signed_t<R>>(static_cast<std::make_signed_t<A>>(a)));
  } else {
    return static_cast<R>(a);
  }
}

// sum + extend(a) * extend(b), wrapping in R's width.
template <std::unsigned_integral R, bool kSignedA, bool kSignedB, std::unsigned_integral A>
constexpr R DotProductStep(R sum, A a, A b) {
  const Wrapping<R> product = Wrap(ExtendComponent<R, kSignedA>(a)) * Wrap(ExtendComponent<R, kSignedB>(b));
  return static_cast<R>(Wrap(sum) + product);
}

// a + b saturated to the range of R read as unsigned.
template <std::unsigned_integral R>
constexpr R SaturatingAddUnsigned(R a, R b) {
  const R sum = static_cast<R>(a + b);
  return sum < a ? std::numeric_limits<R>::max() : sum;
}

// a + b with both read as two's-complement signed values of R's width, saturated to that range.
template <std::unsigned_integral R>
constexpr R SaturatingAddSigned(R a, R b) {
  using S = std::make_signed_t<R>;
  const R sum = static_cast<R>(a + b);
  const bool a_negative = static_cast<S>(a) < 0, b_negative = static_cast<S>(b) < 0;
  if (a_negative == b_negative && (static_cast<S>(sum) < 0) != a_negative) {
    return a_negative ? static_cast<R>(std::numeric_limits<S>::min()) : static_cast<R>(std::numeric_limits<S>::max());
  }
  return sum;
}

// OpQuantizeToF16 (and its folding): round to half precision; values too small for a normal
// half become a zero of the same sign, values too large become infinity, NaN stays NaN.
inline float QuantizeToF16(float a) {
  const float q = static_cast<float>(static_cast<_Float16>(a));
  if (std::fabs(q) < 6.103515625e-05f) return std::copysign(0.0f, a);
  return q;
}

}  // namespace vksim::simt
