// The machine's table of elementwise operations: each arithmetic, bitwise, comparison and
// logical operation once (named as SPIR-V names them), with its domain (which C++ types it
// runs on), its properties and its scalar semantics, in the manner of Mesa NIR's opcode table.
// The SPIR-V executor instantiates its handlers from these rows (spirv_exec/select_arithmetic.cpp,
// which checks the properties its elementwise helpers rely on); the PTX path, the tracer and
// the cross-checker are meant to read the same rows rather than keep their own switch.
// Semantics the host leaves undefined come from simt/scalar_semantics.h.
//
// Properties (a bit set per row):
//   kCommutative          op(a, b) == op(b, a) for every a, b (bit-exact, NaNs aside)
//   kSideEffects          the operation changes state other than its result
//   kNeedsConvergedLanes  the result depends on other lanes (derivatives, subgroup operations)
// No elementwise row has side effects or needs converged lanes: the Apply* helpers compute
// every lane, inactive ones too, and keep only the active lanes' results.
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <type_traits>

#include "simt/scalar_semantics.h"

namespace vksim::simt::ops {

// Domains: which operand types an operation takes.
//   kUint: integers of any signedness, computed as unsigned (wrapping)
//   kSint: integers computed as signed
//   kFloat: floating point;  kBool: booleans (uint8 0/1)
enum class Domain : uint8_t { kUint, kSint, kFloat, kBool };

struct Properties {
  bool commutative = false;
  bool side_effects = false;
  bool needs_converged_lanes = false;
};
inline constexpr Properties kPlain{};
inline constexpr Properties kCommutative{true, false, false};

// X(opcode name without "Op", domain, arity, result is bool, properties, expression of a, b)
#define VKSIM_ELEMENTWISE_OPS(X)                                                          \
  X(IAdd, kUint, 2, false, kCommutative, Wrap(a) + Wrap(b))                               \
  X(ISub, kUint, 2, false, kPlain, Wrap(a) - Wrap(b))                                     \
  X(IMul, kUint, 2, false, kCommutative, Wrap(a) * Wrap(b))                               \
  X(UDiv, kUint, 2, false, kPlain, simt::UDiv(a, b))                                      \
  X(SDiv, kSint, 2, false, kPlain, simt::SDiv(a, b))                                      \
  X(UMod, kUint, 2, false, kPlain, simt::UMod(a, b))                                      \
  X(SRem, kSint, 2, false, kPlain, simt::SRem(a, b))                                      \
  X(SMod, kSint, 2, false, kPlain, simt::SMod(a, b))                                      \
  X(SNegate, kUint, 1, false, kPlain, Wrap(T{0}) - Wrap(a))                               \
  X(Not, kUint, 1, false, kPlain, ~a)                                                     \
  X(BitwiseOr, kUint, 2, false, kCommutative, a | b)                                      \
  X(BitwiseXor, kUint, 2, false, kCommutative, a ^ b)                                     \
  X(BitwiseAnd, kUint, 2, false, kCommutative, a & b)                                     \
  X(FAdd, kFloat, 2, false, kCommutative, a + b)                                          \
  X(FSub, kFloat, 2, false, kPlain, a - b)                                                \
  X(FMul, kFloat, 2, false, kCommutative, a * b)                                          \
  X(FDiv, kFloat, 2, false, kPlain, a / b)                                                \
  X(FRem, kFloat, 2, false, kPlain, simt::FRem(a, b))                                     \
  X(FMod, kFloat, 2, false, kPlain, simt::FMod(a, b))                                     \
  X(FNegate, kFloat, 1, false, kPlain, -a)                                                \
  X(IEqual, kUint, 2, true, kCommutative, a == b)                                         \
  X(INotEqual, kUint, 2, true, kCommutative, a != b)                                      \
  X(UGreaterThan, kUint, 2, true, kPlain, a > b)                                          \
  X(SGreaterThan, kSint, 2, true, kPlain, a > b)                                          \
  X(UGreaterThanEqual, kUint, 2, true, kPlain, a >= b)                                    \
  X(SGreaterThanEqual, kSint, 2, true, kPlain, a >= b)                                    \
  X(ULessThan, kUint, 2, true, kPlain, a < b)                                             \
  X(SLessThan, kSint, 2, true, kPlain, a < b)                                             \
  X(ULessThanEqual, kUint, 2, true, kPlain, a <= b)                                       \
  X(SLessThanEqual, kSint, 2, true, kPlain, a <= b)                                       \
  X(FOrdEqual, kFloat, 2, true, kCommutative, a == b)                                     \
  X(FUnordEqual, kFloat, 2, true, kCommutative, !(a < b || a > b))                        \
  X(FOrdNotEqual, kFloat, 2, true, kCommutative, a < b || a > b)                          \
  X(FUnordNotEqual, kFloat, 2, true, kCommutative, a != b)                                \
  X(FOrdLessThan, kFloat, 2, true, kPlain, a < b)                                         \
  X(FUnordLessThan, kFloat, 2, true, kPlain, !(a >= b))                                   \
  X(FOrdGreaterThan, kFloat, 2, true, kPlain, a > b)                                      \
  X(FUnordGreaterThan, kFloat, 2, true, kPlain, !(a <= b))                                \
  X(FOrdLessThanEqual, kFloat, 2, true, kPlain, a <= b)                                   \
  X(FUnordLessThanEqual, kFloat, 2, true, kPlain, !(a > b))                               \
  X(FOrdGreaterThanEqual, kFloat, 2, true, kPlain, a >= b)                                \
  X(FUnordGreaterThanEqual, kFloat, 2, true, kPlain, !(a < b))                            \
  X(IsNan, kFloat, 1, true, kPlain, a != a)                                               \
  X(IsInf, kFloat, 1, true, kPlain, std::isinf(static_cast<WideFloat<T>>(a)))             \
  X(LogicalEqual, kBool, 2, true, kCommutative, a == b)                                   \
  X(LogicalNotEqual, kBool, 2, true, kCommutative, a != b)                                \
  X(LogicalOr, kBool, 2, true, kCommutative, a | b)                                       \
  X(LogicalAnd, kBool, 2, true, kCommutative, a & b)                                      \
  X(LogicalNot, kBool, 1, true, kPlain, a ^ 1u)                                           \
  X(BitReverse, kUint, 1, false, kPlain, simt::BitReverse(a))                             \
  X(BitCount, kUint, 1, false, kPlain, static_cast<T>(std::popcount(a)))

// One functor per row.
#define VKSIM_DEFINE_OP(name, domain_, arity_, is_bool, properties_, expr)    \
  struct name {                                                                \
    static constexpr Domain kDomain = Domain::domain_;                         \
    static constexpr Properties kProperties = properties_;                     \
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

}  // namespace vksim::simt::ops
