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
// Everything here is constexpr-friendly and branch-light so handlers vectorize.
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
  using Wide = std::conditional_t<(sizeof(R) < sizeof(unsigned)), unsigned, R>;  // no int promotion
  const Wide product = static_cast<Wide>(ExtendComponent<R, kSignedA>(a)) * static_cast<Wide>(ExtendComponent<R, kSignedB>(b));
  return static_cast<R>(static_cast<Wide>(sum) + product);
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

}  // namespace vksim::simt
