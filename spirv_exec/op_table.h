// The table of elementwise operations: each SPIR-V arithmetic, bitwise, comparison and
// logical opcode once, with its domain (which C++ types it runs on) and its scalar semantics.
// The interpreter instantiates its handlers from this table (select_arithmetic.cpp); the PTX
// path and the tracer are meant to read the same rows rather than keep their own switch.
// Semantics the host leaves undefined come from simt/scalar_semantics.h.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "simt/scalar_semantics.h"

namespace vksim::spirv_exec::ops {

// Domains: which operand types an operation takes.
//   kUint: integers of any signedness, computed as unsigned (wrapping)
//   kSint: integers computed as signed
//   kFloat: floating point;  kBool: booleans (uint8 0/1)
enum class Domain : uint8_t { kUint, kSint, kFloat, kBool };

// Float math runs at least in float: _Float16 has no library functions of its own, and
// float's 24 bits make +,-,*,/ and sqrt of halves correctly rounded after the final rounding.
template <typename T>
using Wide = std::conditional_t<std::is_same_v<T, _Float16>, float, T>;

template <typename T>
inline T FRemOf(T a, T b) {
  return static_cast<T>(std::fmod(static_cast<Wide<T>>(a), static_cast<Wide<T>>(b)));
}
template <typename T>
inline T FModOf(T a, T b) {
  const Wide<T> wa = a, wb = b;
  Wide<T> r = std::fmod(wa, wb);
  if (r != 0 && (std::signbit(r) != std::signbit(wb))) r += wb;
  return static_cast<T>(r);
}

// OpQuantizeToF16: round to half precision; values too small for a normal half become a zero
// of the same sign, values too large become infinity, NaN stays NaN.
inline float QuantizeToF16Of(float a) {
  const float q = static_cast<float>(static_cast<_Float16>(a));
  if (std::fabs(q) < 6.103515625e-05f) return std::copysign(0.0f, a);
  return q;
}

// Narrow unsigned operands promote to (signed) int in C++, where a 16-bit product can overflow:
// wrapping arithmetic is done in unsigned int at least.
template <typename T>
using Unsigned = std::conditional_t<(sizeof(T) < sizeof(unsigned)), unsigned, T>;
template <typename T>
constexpr Unsigned<T> U(T v) {
  return static_cast<Unsigned<T>>(v);
}

// X(opcode name without "Op", domain, arity, result is bool, expression of a, b)
#define VKSIM_ELEMENTWISE_OPS(X)                                                   \
  X(IAdd, kUint, 2, false, U(a) + U(b))                                            \
  X(ISub, kUint, 2, false, U(a) - U(b))                                            \
  X(IMul, kUint, 2, false, U(a) * U(b))                                            \
  X(UDiv, kUint, 2, false, simt::UDiv(a, b))                                       \
  X(SDiv, kSint, 2, false, simt::SDiv(a, b))                                       \
  X(UMod, kUint, 2, false, simt::UMod(a, b))                                       \
  X(SRem, kSint, 2, false, simt::SRem(a, b))                                       \
  X(SMod, kSint, 2, false, simt::SMod(a, b))                                       \
  X(SNegate, kUint, 1, false, U(T{0}) - U(a))                                      \
  X(Not, kUint, 1, false, ~a)                                                      \
  X(BitwiseOr, kUint, 2, false, a | b)                                             \
  X(BitwiseXor, kUint, 2, false, a ^ b)                                            \
  X(BitwiseAnd, kUint, 2, false, a & b)                                            \
  X(FAdd, kFloat, 2, false, a + b)                                                 \
  X(FSub, kFloat, 2, false, a - b)                                                 \
  X(FMul, kFloat, 2, false, a * b)                                                 \
  X(FDiv, kFloat, 2, false, a / b)                                                 \
  X(FRem, kFloat, 2, false, FRemOf(a, b))                                          \
  X(FMod, kFloat, 2, false, FModOf(a, b))                                          \
  X(FNegate, kFloat, 1, false, -a)                                                 \
  X(IEqual, kUint, 2, true, a == b)                                                \
  X(INotEqual, kUint, 2, true, a != b)                                             \
  X(UGreaterThan, kUint, 2, true, a > b)                                           \
  X(SGreaterThan, kSint, 2, true, a > b)                                           \
  X(UGreaterThanEqual, kUint, 2, true, a >= b)                                     \
  X(SGreaterThanEqual, kSint, 2, true, a >= b)                                     \
  X(ULessThan, kUint, 2, true, a < b)                                              \
  X(SLessThan, kSint, 2, true, a < b)                                              \
  X(ULessThanEqual, kUint, 2, true, a <= b)                                        \
  X(SLessThanEqual, kSint, 2, true, a <= b)                                        \
  X(FOrdEqual, kFloat, 2, true, a == b)                                            \
  X(FUnordEqual, kFloat, 2, true, !(a < b || a > b))                               \
  X(FOrdNotEqual, kFloat, 2, true, a < b || a > b)                                 \
  X(FUnordNotEqual, kFloat, 2, true, a != b)                                       \
  X(FOrdLessThan, kFloat, 2, true, a < b)                                          \
  X(FUnordLessThan, kFloat, 2, true, !(a >= b))                                    \
  X(FOrdGreaterThan, kFloat, 2, true, a > b)                                       \
  X(FUnordGreaterThan, kFloat, 2, true, !(a <= b))                                 \
  X(FOrdLessThanEqual, kFloat, 2, true, a <= b)                                    \
  X(FUnordLessThanEqual, kFloat, 2, true, !(a > b))                                \
  X(FOrdGreaterThanEqual, kFloat, 2, true, a >= b)                                 \
  X(FUnordGreaterThanEqual, kFloat, 2, true, !(a < b))                             \
  X(IsNan, kFloat, 1, true, a != a)                                                \
  X(IsInf, kFloat, 1, true, std::isinf(static_cast<Wide<T>>(a)))                   \
  X(LogicalEqual, kBool, 2, true, a == b)                                          \
  X(LogicalNotEqual, kBool, 2, true, a != b)                                       \
  X(LogicalOr, kBool, 2, true, a | b)                                              \
  X(LogicalAnd, kBool, 2, true, a & b)                                             \
  X(LogicalNot, kBool, 1, true, a ^ 1u)                                            \
  X(BitReverse, kUint, 1, false, BitReverseOf(a))                                  \
  X(BitCount, kUint, 1, false, static_cast<T>(std::popcount(a)))

template <typename T>
constexpr T BitReverseOf(T a) {
  T r = 0;
  for (unsigned i = 0; i < sizeof(T) * 8; ++i) r = static_cast<T>(r | (((a >> i) & 1u) << (sizeof(T) * 8 - 1 - i)));
  return r;
}

// One functor per row.
#define VKSIM_DEFINE_OP(name, domain_, arity_, is_bool, expr)                 \
  struct name {                                                                \
    static constexpr Domain kDomain = Domain::domain_;                         \
    static constexpr int kArity = arity_;                                      \
    static constexpr bool kBoolResult = is_bool;                               \
    template <typename T>                                                      \
    static auto Eval(T a, [[maybe_unused]] T b) {                              \
      if constexpr (kBoolResult) {                                             \
        return static_cast<uint8_t>(expr);                                     \
      } else {                                                                 \
        return static_cast<T>(expr);                                           \
      }                                                                        \
    }                                                                          \
  };
VKSIM_ELEMENTWISE_OPS(VKSIM_DEFINE_OP)
#undef VKSIM_DEFINE_OP

}  // namespace vksim::spirv_exec::ops
