// Handlers for PTX's half-precision instructions (PTX ISA 9.0, 9.7.4 "Half Precision
// Floating-Point Instructions", and the .f16 forms of cvt in 9.7.9.21; setp.f16 is
// handlers.cpp's SetpHandler on the halves' float values). A .f16
// value is 16 bits in a .b16 register; a .f16x2 value is two of them in a .b32 register, element
// 0 in the low half, and every .f16x2 operation is the .f16 one on each half. Arithmetic is done
// in float and rounded to half once: for add, sub and mul the float result is exact or a
// correctly rounded 24-bit value, which rounds to the correctly rounded 11-bit one
// (24 >= 2 * 11 + 2), so the result is what .rn asks for. fma goes through double, as the SPIR-V
// path's Fma for halves does. min/max follow simt::FMin/FMax (a NaN operand yields the other),
// the rule PTX gives them without .NaN. Conversions round once, through _Float16.
#include <bit>
#include <cmath>
#include <cstdint>

#include "ptx_exec/program_internal.h"
#include "simt/scalar_semantics.h"

namespace vksim::ptx_exec {
namespace {

using simt::Instr;
using simt::Warp;

float HalfToFloat(uint16_t h) { return static_cast<float>(std::bit_cast<_Float16>(h)); }
template <typename F>
uint16_t ToHalf(F value) {
  return std::bit_cast<uint16_t>(static_cast<_Float16>(value));
}

enum class HalfOp : uint8_t { kAdd, kSub, kMul, kMin, kMax, kNeg, kAbs, kFma };

template <HalfOp kOp>
uint16_t HalfApply(uint16_t a, uint16_t b, uint16_t c) {
  if constexpr (kOp == HalfOp::kNeg) return static_cast<uint16_t>(a ^ 0x8000u);
  if constexpr (kOp == HalfOp::kAbs) return static_cast<uint16_t>(a & 0x7fffu);
  const float x = HalfToFloat(a), y = HalfToFloat(b);
  if constexpr (kOp == HalfOp::kAdd) return ToHalf(x + y);
  if constexpr (kOp == HalfOp::kSub) return ToHalf(x - y);
  if constexpr (kOp == HalfOp::kMul) return ToHalf(x * y);
  if constexpr (kOp == HalfOp::kMin) return ToHalf(simt::FMin(x, y));
  if constexpr (kOp == HalfOp::kMax) return ToHalf(simt::FMax(x, y));
  if constexpr (kOp == HalfOp::kFma) {
    return ToHalf(std::fma(static_cast<double>(x), static_cast<double>(y), static_cast<double>(HalfToFloat(c))));
  }
  return a;
}

// .f16 on 16-bit registers, .f16x2 on 32-bit registers (both halves).
template <HalfOp kOp>
uint32_t PairApply(uint32_t a, uint32_t b, uint32_t c) {
  const uint16_t low = HalfApply<kOp>(static_cast<uint16_t>(a), static_cast<uint16_t>(b), static_cast<uint16_t>(c));
  const uint16_t high = HalfApply<kOp>(static_cast<uint16_t>(a >> 16), static_cast<uint16_t>(b >> 16), static_cast<uint16_t>(c >> 16));
  return uint32_t{low} | (uint32_t{high} << 16);
}

template <HalfOp kOp, bool kPair>
bool HalfUnary(const Instr& in, Warp& w) {
  if constexpr (kPair) {
    simt::ApplyUnary<uint32_t, uint32_t>(w, in, [](uint32_t a) { return PairApply<kOp>(a, 0, 0); });
  } else {
    simt::ApplyUnary<uint16_t, uint16_t>(w, in, [](uint16_t a) { return HalfApply<kOp>(a, 0, 0); });
  }
  return true;
}
template <HalfOp kOp, bool kPair>
bool HalfBinary(const Instr& in, Warp& w) {
  if constexpr (kPair) {
    simt::ApplyBinary<uint32_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b) { return PairApply<kOp>(a, b, 0); });
  } else {
    simt::ApplyBinary<uint16_t, uint16_t, uint16_t>(w, in, [](uint16_t a, uint16_t b) { return HalfApply<kOp>(a, b, 0); });
  }
  return true;
}
template <bool kPair>
bool HalfFma(const Instr& in, Warp& w) {
  if constexpr (kPair) {
    simt::ApplyTernary<uint32_t, uint32_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b, uint32_t c) {
      return PairApply<HalfOp::kFma>(a, b, c);
    });
  } else {
    simt::ApplyTernary<uint16_t, uint16_t, uint16_t, uint16_t>(w, in, [](uint16_t a, uint16_t b, uint16_t c) {
      return HalfApply<HalfOp::kFma>(a, b, c);
    });
  }
  return true;
}

// cvt.fN.f16 (exact), cvt.rn.f16.fN (one rounding), cvt.rXi.f16.f16 (to an integral half).
template <typename F>
bool HalfToWider(const Instr& in, Warp& w) {
  simt::ApplyUnary<F, uint16_t>(w, in, [](uint16_t a) { return static_cast<F>(HalfToFloat(a)); });
  return true;
}
template <typename F>
bool WiderToHalf(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint16_t, F>(w, in, [](F a) { return ToHalf(a); });
  return true;
}
template <Rounding kRound>
float RoundIntegral(float x) {
  if constexpr (kRound == Rounding::kRni) return static_cast<float>(simt::RoundEven(x));
  if constexpr (kRound == Rounding::kRmi) return std::floor(x);
  if constexpr (kRound == Rounding::kRpi) return std::ceil(x);
  return std::trunc(x);
}
template <Rounding kRound>
bool HalfRoundIntegral(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint16_t, uint16_t>(w, in, [](uint16_t a) { return ToHalf(RoundIntegral<kRound>(HalfToFloat(a))); });
  return true;
}
// cvt.rXi.{s,u}N.f16: round, then saturate (NaN -> 0), simt's rule as for wider floats.
template <typename To, Rounding kRound>
bool HalfToInteger(const Instr& in, Warp& w) {
  simt::ApplyUnary<To, uint16_t>(w, in, [](uint16_t a) { return simt::FloatToInt<To>(RoundIntegral<kRound>(HalfToFloat(a))); });
  return true;
}
// cvt.rn.f16.{s,u}N: every integer a half can hold (|x| <= 65520) is exact in float; larger
// ones become infinity either way.
template <typename From>
bool IntegerToHalf(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint16_t, From>(w, in, [](From a) { return ToHalf(static_cast<float>(a)); });
  return true;
}

template <typename To>
simt::Handler HalfToIntegerRounding(Rounding rounding) {
  switch (rounding) {
    case Rounding::kRni: return &HalfToInteger<To, Rounding::kRni>;
    case Rounding::kRzi: return &HalfToInteger<To, Rounding::kRzi>;
    case Rounding::kRmi: return &HalfToInteger<To, Rounding::kRmi>;
    case Rounding::kRpi: return &HalfToInteger<To, Rounding::kRpi>;
    default: return nullptr;
  }
}

}  // namespace

simt::Handler PickHalfArithmetic(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (inst.ftz || inst.sat || inst.approx) return nullptr;  // not modelled: refused by name
  if (inst.rounding != Rounding::kNone && inst.rounding != Rounding::kRn) return nullptr;
  const bool pair = type == ScalarType::kF16x2;
  if (!pair && type != ScalarType::kF16) return nullptr;
#define VKSIM_PTX_HALF(HANDLER, ...) return pair ? &HANDLER<__VA_ARGS__, true> : &HANDLER<__VA_ARGS__, false>
  switch (op) {
    case Operation::kAdd: VKSIM_PTX_HALF(HalfBinary, HalfOp::kAdd);
    case Operation::kSub: VKSIM_PTX_HALF(HalfBinary, HalfOp::kSub);
    case Operation::kMul: VKSIM_PTX_HALF(HalfBinary, HalfOp::kMul);
    case Operation::kMin: VKSIM_PTX_HALF(HalfBinary, HalfOp::kMin);
    case Operation::kMax: VKSIM_PTX_HALF(HalfBinary, HalfOp::kMax);
    case Operation::kNeg: VKSIM_PTX_HALF(HalfUnary, HalfOp::kNeg);
    case Operation::kAbs: VKSIM_PTX_HALF(HalfUnary, HalfOp::kAbs);
    case Operation::kFma:
    case Operation::kMad:
      if (inst.rounding != Rounding::kRn) return nullptr;
      return pair ? &HalfFma<true> : &HalfFma<false>;
    default: return nullptr;
  }
#undef VKSIM_PTX_HALF
}

simt::Handler PickHalfConvert(ScalarType to, ScalarType from, const DecodedInstruction& inst) {
  if (inst.ftz || inst.sat) return nullptr;
  if (from == ScalarType::kF16) {
    switch (to) {
      case ScalarType::kF32: return inst.rounding == Rounding::kNone ? &HalfToWider<float> : nullptr;
      case ScalarType::kF64: return inst.rounding == Rounding::kNone ? &HalfToWider<double> : nullptr;
      case ScalarType::kF16:
        switch (inst.rounding) {
          case Rounding::kRni: return &HalfRoundIntegral<Rounding::kRni>;
          case Rounding::kRzi: return &HalfRoundIntegral<Rounding::kRzi>;
          case Rounding::kRmi: return &HalfRoundIntegral<Rounding::kRmi>;
          case Rounding::kRpi: return &HalfRoundIntegral<Rounding::kRpi>;
          default: return nullptr;
        }
      case ScalarType::kS16: return HalfToIntegerRounding<int16_t>(inst.rounding);
      case ScalarType::kU16: return HalfToIntegerRounding<uint16_t>(inst.rounding);
      case ScalarType::kS32: return HalfToIntegerRounding<int32_t>(inst.rounding);
      case ScalarType::kU32: return HalfToIntegerRounding<uint32_t>(inst.rounding);
      case ScalarType::kS64: return HalfToIntegerRounding<int64_t>(inst.rounding);
      case ScalarType::kU64: return HalfToIntegerRounding<uint64_t>(inst.rounding);
      default: return nullptr;
    }
  }
  if (to != ScalarType::kF16 || inst.rounding != Rounding::kRn) return nullptr;  // other modes: not modelled
  switch (from) {
    case ScalarType::kF32: return &WiderToHalf<float>;
    case ScalarType::kF64: return &WiderToHalf<double>;
    case ScalarType::kS16: return &IntegerToHalf<int16_t>;
    case ScalarType::kU16: return &IntegerToHalf<uint16_t>;
    case ScalarType::kS32: return &IntegerToHalf<int32_t>;
    case ScalarType::kU32: return &IntegerToHalf<uint32_t>;
    case ScalarType::kS64: return &IntegerToHalf<int64_t>;
    case ScalarType::kU64: return &IntegerToHalf<uint64_t>;
    default: return nullptr;
  }
}

}  // namespace vksim::ptx_exec
