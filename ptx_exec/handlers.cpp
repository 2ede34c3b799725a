// The PTX instruction handlers: each runs one instruction on a warp of simt/ over its active
// lanes, through the machine's elementwise helpers (simt/warp.h) where the operation is pure,
// with the scalar rules of ptx_exec/scalar_rules.h and simt/scalar_semantics.h (halves:
// handlers_f16.cpp). Memory
// handlers compute each lane's address in the space the instruction names, check it against
// its root (simt::LaneAddress: out of range, loads read 0 and stores are dropped) and tell an
// attached observer of the access (ReportAccess).
#include <atomic>
#include <bit>
#include <string>
#include <cmath>
#include <cstring>
#include <type_traits>

#include "ptx_exec/program_internal.h"
#include "ptx_exec/scalar_rules.h"
#include "simt/builtins.h"
#include "simt/scalar_semantics.h"

namespace vksim::ptx_exec {
namespace {

using simt::Instr;
using simt::Warp;

// ---- Typed elementwise operations ----------------------------------------------------------
template <typename T>
using Unsigned = std::make_unsigned_t<T>;

template <typename T, Operation kOp>
bool Binary(const Instr& in, Warp& w) {
  simt::ApplyBinary<T, T, T>(w, in, [](T a, T b) -> T {
    if constexpr (std::is_floating_point_v<T>) {
      if constexpr (kOp == Operation::kAdd) return a + b;
      if constexpr (kOp == Operation::kSub) return a - b;
      if constexpr (kOp == Operation::kMul) return a * b;
      if constexpr (kOp == Operation::kMin) return simt::FMin(a, b);
      if constexpr (kOp == Operation::kMax) return simt::FMax(a, b);
      if constexpr (kOp == Operation::kDiv) return a / b;
    } else {
      using U = Unsigned<T>;
      if constexpr (kOp == Operation::kAdd) return static_cast<T>(static_cast<U>(a) + static_cast<U>(b));
      if constexpr (kOp == Operation::kSub) return static_cast<T>(static_cast<U>(a) - static_cast<U>(b));
      if constexpr (kOp == Operation::kMul) return static_cast<T>(static_cast<U>(a) * static_cast<U>(b));
      if constexpr (kOp == Operation::kMin) return a < b ? a : b;
      if constexpr (kOp == Operation::kMax) return a > b ? a : b;
      if constexpr (kOp == Operation::kAnd) return static_cast<T>(a & b);
      if constexpr (kOp == Operation::kOr) return static_cast<T>(a | b);
      if constexpr (kOp == Operation::kXor) return static_cast<T>(a ^ b);
      if constexpr (kOp == Operation::kShl) return simt::ShiftLeft(a, static_cast<U>(b));
      if constexpr (kOp == Operation::kShr) {
        if constexpr (std::is_signed_v<T>) return simt::ShiftRightArithmetic(a, static_cast<U>(b));
        else return simt::ShiftRightLogical(a, b);
      }
      if constexpr (kOp == Operation::kDiv) {
        if constexpr (std::is_signed_v<T>) return simt::SDiv(a, b);
        else return simt::UDiv(a, b);
      }
      if constexpr (kOp == Operation::kRem) {
        if constexpr (std::is_signed_v<T>) return simt::SRem(a, b);
        else return simt::UMod(a, b);
      }
    }
    return T{};
  });
  return true;
}

// mul.hi
template <typename T>
bool MulHi(const Instr& in, Warp& w) {
  simt::ApplyBinary<T, T, T>(w, in, [](T a, T b) { return MulHigh<T>(a, b); });
  return true;
}
// mul.wide: r is the double-width type.
template <typename T>
bool MulWideHandler(const Instr& in, Warp& w) {
  using Wide = decltype(MulWide<T>(T{}, T{}));
  simt::ApplyBinary<Wide, T, T>(w, in, [](T a, T b) { return MulWide<T>(a, b); });
  return true;
}
// shl/shr take a .u32 shift amount whatever the operand width.
template <typename T, bool kLeft>
bool Shift(const Instr& in, Warp& w) {
  simt::ApplyBinary<T, T, uint32_t>(w, in, [](T a, uint32_t b) -> T {
    if constexpr (kLeft) return simt::ShiftLeft(a, b);
    else if constexpr (std::is_signed_v<T>) return simt::ShiftRightArithmetic(a, b);
    else return simt::ShiftRightLogical(a, b);
  });
  return true;
}
// mad.lo (integers), fma.rn / mad.rn (floats): one rounding for floats.
template <typename T>
bool MadLo(const Instr& in, Warp& w) {
  simt::ApplyTernary<T, T, T, T>(w, in, [](T a, T b, T c) -> T {
    if constexpr (std::is_floating_point_v<T>) {
      return std::fma(a, b, c);
    } else {
      using U = Unsigned<T>;
      return static_cast<T>(static_cast<U>(static_cast<U>(a) * static_cast<U>(b)) + static_cast<U>(c));
    }
  });
  return true;
}
template <typename T>
bool MadHi(const Instr& in, Warp& w) {
  simt::ApplyTernary<T, T, T, T>(w, in, [](T a, T b, T c) {
    using U = Unsigned<T>;
    return static_cast<T>(static_cast<U>(MulHigh<T>(a, b)) + static_cast<U>(c));
  });
  return true;
}
template <typename T>
bool MadWide(const Instr& in, Warp& w) {
  using Wide = decltype(MulWide<T>(T{}, T{}));
  simt::ApplyTernary<Wide, T, T, Wide>(w, in, [](T a, T b, Wide c) {
    using U = Unsigned<Wide>;
    return static_cast<Wide>(static_cast<U>(MulWide<T>(a, b)) + static_cast<U>(c));
  });
  return true;
}
template <typename T>
bool AddSat(const Instr& in, Warp& w) {
  simt::ApplyBinary<int32_t, int32_t, int32_t>(w, in, [](int32_t a, int32_t b) { return AddSaturate(a, b); });
  return true;
}
template <typename T, Operation kOp>
bool Unary(const Instr& in, Warp& w) {
  simt::ApplyUnary<T, T>(w, in, [](T a) -> T {
    if constexpr (kOp == Operation::kNeg) {
      if constexpr (std::is_floating_point_v<T>) return -a;
      else return static_cast<T>(Unsigned<T>{0} - static_cast<Unsigned<T>>(a));
    }
    if constexpr (kOp == Operation::kAbs) {
      if constexpr (std::is_floating_point_v<T>) return std::fabs(a);
      else return a < 0 ? static_cast<T>(Unsigned<T>{0} - static_cast<Unsigned<T>>(a)) : a;
    }
    if constexpr (kOp == Operation::kNot) return static_cast<T>(~a);
    return a;
  });
  return true;
}
template <typename T, Operation kOp>
bool BitCount(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint32_t, T>(w, in, [](T a) -> uint32_t {
    const auto bits = static_cast<Unsigned<T>>(a);
    if constexpr (kOp == Operation::kPopc) return static_cast<uint32_t>(std::popcount(bits));
    else return static_cast<uint32_t>(std::countl_zero(bits));
  });
  return true;
}
template <typename T>
bool Brev(const Instr& in, Warp& w) {
  simt::ApplyUnary<T, T>(w, in, [](T a) {
    T r = 0;
    for (uint32_t i = 0; i < sizeof(T) * 8; ++i) r = static_cast<T>(r | (((a >> i) & 1u) << (sizeof(T) * 8 - 1 - i)));
    return r;
  });
  return true;
}
template <typename T>
bool BfeHandler(const Instr& in, Warp& w) {
  simt::ApplyTernary<T, T, uint32_t, uint32_t>(w, in, [](T a, uint32_t b, uint32_t c) { return BitFieldExtract<T>(a, b, c); });
  return true;
}
// bfi d, a, b, c, len: the fourth source (len) is the register at in.aux.
template <typename T>
bool BfiHandler(const Instr& in, Warp& w) {
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t* c = w.Reg<uint32_t>(in.c);
  const uint32_t* len = w.Reg<uint32_t>(in.aux);
  T* d = w.Reg<T>(in.r);
  for (uint32_t l = 0; l < w.width; ++l) {
    if (simt::LaneIsSet(w.active, l)) d[l] = BitFieldInsert<T>(a[l], b[l], c[l], len[l]);
  }
  return true;
}
bool PrmtHandler(const Instr& in, Warp& w) {
  simt::ApplyTernary<uint32_t, uint32_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b, uint32_t c) { return Permute(a, b, c); });
  return true;
}
template <typename T, bool kHigh>
bool Mul24Handler(const Instr& in, Warp& w) {
  simt::ApplyBinary<T, T, T>(w, in, [](T a, T b) { return Mul24<T>(a, b, kHigh); });
  return true;
}
template <typename T>
bool SadHandler(const Instr& in, Warp& w) {
  simt::ApplyTernary<T, T, T, T>(w, in, [](T a, T b, T c) { return Sad<T>(a, b, c); });
  return true;
}
template <typename T, bool kShiftAmount>
bool BfindHandler(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint32_t, T>(w, in, [](T a) { return FindMostSignificantBit<T>(a, kShiftAmount); });
  return true;
}
// The .approx functions and rcp/sqrt: evaluated in double and rounded once, which is within
// every bound the PTX ISA documents for them (9.7.3: e.g. ex2.approx.f32 2 ulp, lg2.approx.f32
// and sin/cos.approx.f32 2^-22 absolute in their ranges, rsqrt.approx.f32 2^-22.9 relative).
enum class FloatFunction : uint8_t { kEx2, kLg2, kSin, kCos, kTanh, kRsqrt, kRcp, kSqrt };
template <typename T, FloatFunction kFunction>
bool FloatFunctionHandler(const Instr& in, Warp& w) {
  simt::ApplyUnary<T, T>(w, in, [](T a) -> T {
    const double x = static_cast<double>(a);
    if constexpr (kFunction == FloatFunction::kEx2) return static_cast<T>(std::exp2(x));
    if constexpr (kFunction == FloatFunction::kLg2) return static_cast<T>(std::log2(x));
    if constexpr (kFunction == FloatFunction::kSin) return static_cast<T>(std::sin(x));
    if constexpr (kFunction == FloatFunction::kCos) return static_cast<T>(std::cos(x));
    if constexpr (kFunction == FloatFunction::kTanh) return static_cast<T>(std::tanh(x));
    if constexpr (kFunction == FloatFunction::kRsqrt) return static_cast<T>(1.0 / std::sqrt(x));
    if constexpr (kFunction == FloatFunction::kRcp) return static_cast<T>(T{1} / a);
    if constexpr (kFunction == FloatFunction::kSqrt) return std::sqrt(a);
    return a;
  });
  return true;
}

// Predicates are bytes 0/1.
template <BoolOp kOp>
bool PredicateLogic(const Instr& in, Warp& w) {
  simt::ApplyBinary<uint8_t, uint8_t, uint8_t>(w, in, [](uint8_t a, uint8_t b) -> uint8_t {
    if constexpr (kOp == BoolOp::kAnd) return a & b;
    if constexpr (kOp == BoolOp::kOr) return a | b;
    if constexpr (kOp == BoolOp::kXor) return a ^ b;
    return a;
  });
  return true;
}
bool PredicateNot(const Instr& in, Warp& w) {
  simt::ApplyUnary<uint8_t, uint8_t>(w, in, [](uint8_t a) -> uint8_t { return a ^ 1u; });
  return true;
}

// The value a comparison sees: the register's, or for halves (stored as their bits) the float.
template <typename T, bool kHalf>
auto Compared(T v) {
  if constexpr (kHalf) return static_cast<float>(std::bit_cast<_Float16>(v));
  else return v;
}

template <typename T, bool kHalf = false>
bool SetpHandler(const Instr& in, Warp& w) {
  const CompareInfo& info = ProgramOf(w).compares[in.aux];
  const uint32_t width = w.width;
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint8_t* c = info.has_c ? w.Reg<uint8_t>(info.c) : nullptr;
  uint8_t* p = w.Reg<uint8_t>(in.r);
  uint8_t* q = info.has_second ? w.Reg<uint8_t>(info.second) : nullptr;
  for (uint32_t l = 0; l < width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const bool cmp = Compare(info.compare, Compared<T, kHalf>(a[l]), Compared<T, kHalf>(b[l]));
    const bool third = c != nullptr ? ((c[l] != 0) != info.c_negated) : false;
    p[l] = Combine(info.combine, cmp, third) ? 1 : 0;
    if (q != nullptr) q[l] = Combine(info.combine, !cmp, third) ? 1 : 0;
  }
  return true;
}

// selp: r = c ? a : b, c a predicate.
template <typename T>
bool SelpHandler(const Instr& in, Warp& w) {
  simt::ApplyTernary<T, T, T, uint8_t>(w, in, [](T a, T b, uint8_t c) { return c != 0 ? a : b; });
  return true;
}

template <typename To, typename From, bool kSaturate>
bool ConvertIntegerHandler(const Instr& in, Warp& w) {
  simt::ApplyUnary<To, From>(w, in, [](From a) { return ConvertInteger<To, From>(a, kSaturate); });
  return true;
}
template <typename To, typename From>
bool ConvertToFloat(const Instr& in, Warp& w) {
  simt::ApplyUnary<To, From>(w, in, [](From a) { return static_cast<To>(a); });
  return true;
}
// cvt.rni/.rzi/.rmi/.rpi.fN.fN: round to an integral value in the same format (PTX ISA 9.7.9.21;
// exact, so no result rounding is involved; NaN stays NaN, -0 stays -0).
template <typename T, Rounding kRound>
bool RoundToIntegralHandler(const Instr& in, Warp& w) {
  simt::ApplyUnary<T, T>(w, in, [](T a) {
    if constexpr (kRound == Rounding::kRni) return std::nearbyint(a);
    if constexpr (kRound == Rounding::kRmi) return std::floor(a);
    if constexpr (kRound == Rounding::kRpi) return std::ceil(a);
    return std::trunc(a);
  });
  return true;
}

// cvt.rzi/.rni/.rmi/.rpi to an integer: round, then saturate (NaN -> 0), simt's rule.
template <typename To, typename From, Rounding kRound>
bool ConvertToInteger(const Instr& in, Warp& w) {
  simt::ApplyUnary<To, From>(w, in, [](From a) {
    From rounded = a;
    if constexpr (kRound == Rounding::kRni) rounded = std::nearbyint(a);
    if constexpr (kRound == Rounding::kRmi) rounded = std::floor(a);
    if constexpr (kRound == Rounding::kRpi) rounded = std::ceil(a);
    return simt::FloatToInt<To>(rounded);
  });
  return true;
}

template <uint32_t kBytes>
bool Move(const Instr& in, Warp& w) {
  using T = std::conditional_t<kBytes == 1, uint8_t,
            std::conditional_t<kBytes == 2, uint16_t, std::conditional_t<kBytes == 4, uint32_t, uint64_t>>>;
  simt::ApplyUnary<T, T>(w, in, [](T a) { return a; });
  return true;
}

bool MoveSpecial(const Instr& in, Warp& w) {
  const Program& p = ProgramOf(w);
  const SpecialInfo& info = p.specials[in.aux];
  const simt::BuiltinContext ctx{p.workgroup_size, w.id.workgroup, w.dispatch_groups, w.id.warp,
                                 p.warps_per_workgroup, p.width};
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    uint64_t value = 0;
    switch (info.special) {
      case SpecialRegister::kTid: value = simt::BuiltinValue(simt::Builtin::kLocalInvocationId, info.component, ctx, l); break;
      case SpecialRegister::kNtid: value = simt::Component(p.workgroup_size, info.component); break;
      case SpecialRegister::kCtaid: value = simt::BuiltinValue(simt::Builtin::kWorkgroupId, info.component, ctx, l); break;
      case SpecialRegister::kNctaid: value = simt::BuiltinValue(simt::Builtin::kNumWorkgroups, info.component, ctx, l); break;
      case SpecialRegister::kLaneid: value = l; break;
      case SpecialRegister::kWarpid: value = w.id.warp; break;
      case SpecialRegister::kNwarpid: value = p.warps_per_workgroup; break;
      case SpecialRegister::kLanemaskEq: value = simt::BuiltinValue(simt::Builtin::kSubgroupEqMask, 0, ctx, l); break;
      case SpecialRegister::kLanemaskLe: value = simt::BuiltinValue(simt::Builtin::kSubgroupLeMask, 0, ctx, l); break;
      case SpecialRegister::kLanemaskLt: value = simt::BuiltinValue(simt::Builtin::kSubgroupLtMask, 0, ctx, l); break;
      case SpecialRegister::kLanemaskGe: value = simt::BuiltinValue(simt::Builtin::kSubgroupGeMask, 0, ctx, l); break;
      case SpecialRegister::kLanemaskGt: value = simt::BuiltinValue(simt::Builtin::kSubgroupGtMask, 0, ctx, l); break;
      case SpecialRegister::kWarpsize: value = p.width; break;
      case SpecialRegister::kSmid:
      case SpecialRegister::kNsmid:
      case SpecialRegister::kGridid:
      case SpecialRegister::kClock:
      case SpecialRegister::kClock64:
      case SpecialRegister::kGlobaltimer:
      case SpecialRegister::kDynamicSmemSize:
      case SpecialRegister::kTotalSmemSize: value = 0; break;  // refused by the builder
    }
    std::memcpy(w.regs + in.r + size_t{l} * info.bytes, &value, info.bytes);
  }
  return true;
}

// ---- Memory ---------------------------------------------------------------------------------
uint64_t LaneBase(const Warp& w, const MemoryOp& m, uint32_t lane) {
  uint64_t base = 0;
  if (m.has_base) {
    if (m.base_bytes == 4) {
      base = *reinterpret_cast<const uint32_t*>(w.regs + m.base_reg + size_t{lane} * 4);
    } else {
      base = *reinterpret_cast<const uint64_t*>(w.regs + m.base_reg + size_t{lane} * 8);
    }
  }
  const uint64_t address = base + m.offset;
  switch (m.space) {
    case AddressSpace::kPointer:
      // No buffer root in the top 16 bits: a device address (program.h), 0 (null) included.
      return (address >> simt::kRootShift) == 0 ? (simt::kPhysicalRoot << simt::kRootShift) | address : address;
    case AddressSpace::kParam:
    case AddressSpace::kShared:
    case AddressSpace::kLocal:
      // A window address: an offset inside the space's one root (past it: out of range).
      return address > simt::kOffsetMask ? simt::kOutOfRangeOffset
                                         : (uint64_t{m.root} << simt::kRootShift) | address;
  }
  return simt::kOutOfRangeOffset;
}

void WriteRegister(Warp& w, uint32_t reg, uint32_t register_bytes, uint32_t lane, uint64_t value) {
  std::memcpy(w.regs + reg + size_t{lane} * register_bytes, &value, register_bytes);
}
uint64_t ReadRegister(const Warp& w, uint32_t reg, uint32_t register_bytes, uint32_t lane) {
  uint64_t value = 0;
  std::memcpy(&value, w.regs + reg + size_t{lane} * register_bytes, register_bytes);
  return value;
}

// Memory events (simt/observer.h), only when an observer is attached: the pointers each lane
// used (window addresses carry their space's root), the lanes that accessed, and those whose
// access fell outside its root. The instruction is the one the machine is running (w.pc - 1),
// which for a guarded instruction is its guard's wrapper, the index observers know.
void ReportAccess(const Warp& w, simt::MemoryAccessKind kind, uint32_t bytes_per_lane, simt::LaneMask lanes,
                  simt::LaneMask out_of_bounds, const uint64_t* pointers) {
  simt::ReportMemoryAccess(w, w.program->code[w.pc - 1], kind, bytes_per_lane, lanes, out_of_bounds, pointers);
}

// MachineConfig::fault_on_out_of_bounds (VKSIM_ROBUSTNESS): the access completes for the lanes
// inside their range, then the lowest lane outside it faults the warp, as on the SPIR-V path.
bool OutOfBoundsFault(Warp& w, const MemoryOp& m, simt::LaneMask out_of_bounds) {
  const auto lane = static_cast<uint32_t>(std::countr_zero(out_of_bounds));
  const uint64_t p = LaneBase(w, m, lane);
  return simt::RaiseFault(w, w.program->code[w.pc - 1], simt::FaultKind::kOutOfBoundsAccess, lane,
                          "lane " + std::to_string(lane) + " accessed offset " + std::to_string(p & simt::kOffsetMask) +
                              " of memory root " + std::to_string(p >> simt::kRootShift) + ", outside its binding");
}

// Whether the warp goes on after an access with these out-of-bounds lanes.
bool AfterAccess(Warp& w, const MemoryOp& m, simt::LaneMask out_of_bounds) {
  return out_of_bounds == 0 || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, m, out_of_bounds);
}

bool Load(const Instr& in, Warp& w) {
  const MemoryOp& m = ProgramOf(w).memory_ops[in.aux];
  const bool observed = w.observer != nullptr;
  uint64_t pointers[simt::kMaxWarpWidth];
  simt::LaneMask out_of_bounds = 0;
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const uint64_t base = LaneBase(w, m, l);
    if (observed) pointers[l] = base;
    for (uint32_t e = 0; e < m.count; ++e) {
      uint64_t value = 0;
      const std::byte* host = simt::LaneAddress(w, base + uint64_t{e} * m.element_bytes, l, m.element_bytes, false);
      if (host != nullptr) {
        std::memcpy(&value, host, m.element_bytes);
      } else {
        out_of_bounds |= simt::LaneMask{1} << l;
      }
      if (m.sign_extend && m.element_bytes < 8) {
        const uint32_t shift = 64 - 8 * m.element_bytes;
        value = static_cast<uint64_t>(static_cast<int64_t>(value << shift) >> shift);
      }
      if (!m.sink[e]) WriteRegister(w, m.regs[e], m.register_bytes, l, value);
    }
  }
  if (observed) ReportAccess(w, simt::MemoryAccessKind::kLoad, m.element_bytes * m.count, w.active, out_of_bounds, pointers);
  return AfterAccess(w, m, out_of_bounds);
}

bool Store(const Instr& in, Warp& w) {
  const MemoryOp& m = ProgramOf(w).memory_ops[in.aux];
  const bool observed = w.observer != nullptr;
  uint64_t pointers[simt::kMaxWarpWidth];
  simt::LaneMask lanes = 0, out_of_bounds = 0;
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const uint64_t base = LaneBase(w, m, l);
    if (!simt::LaneMayStore(w, base, l)) continue;  // the may-store mask (simt/warp.h)
    lanes |= simt::LaneMask{1} << l;
    if (observed) pointers[l] = base;
    for (uint32_t e = 0; e < m.count; ++e) {
      std::byte* host = simt::LaneAddress(w, base + uint64_t{e} * m.element_bytes, l, m.element_bytes, true);
      if (host == nullptr) {  // robust access: dropped
        out_of_bounds |= simt::LaneMask{1} << l;
        continue;
      }
      const uint64_t value = ReadRegister(w, m.regs[e], m.register_bytes, l);
      std::memcpy(host, &value, m.element_bytes);
    }
  }
  if (observed && lanes != 0) {
    ReportAccess(w, simt::MemoryAccessKind::kStore, m.element_bytes * m.count, lanes, out_of_bounds, pointers);
  }
  return AfterAccess(w, m, out_of_bounds);
}

template <typename T>
T AtomicApply(std::atomic_ref<T> cell, AtomicOp op, T b, T c) {
  switch (op) {
    case AtomicOp::kAdd: return cell.fetch_add(b);
    case AtomicOp::kAnd: return cell.fetch_and(b);
    case AtomicOp::kOr: return cell.fetch_or(b);
    case AtomicOp::kXor: return cell.fetch_xor(b);
    case AtomicOp::kExch: return cell.exchange(b);
    case AtomicOp::kCas: {
      T expected = b;
      cell.compare_exchange_strong(expected, c);
      return expected;
    }
    case AtomicOp::kMin:
    case AtomicOp::kMax:
    case AtomicOp::kInc:
    case AtomicOp::kDec: {
      T old = cell.load();
      for (;;) {
        T fresh = old;
        if (op == AtomicOp::kMin) fresh = b < old ? b : old;
        if (op == AtomicOp::kMax) fresh = b > old ? b : old;
        if constexpr (std::is_unsigned_v<T>) {
          if (op == AtomicOp::kInc) fresh = old >= b ? T{0} : static_cast<T>(old + 1);
          if (op == AtomicOp::kDec) fresh = (old == 0 || old > b) ? b : static_cast<T>(old - 1);
        }
        if (cell.compare_exchange_weak(old, fresh)) return old;
      }
    }
    case AtomicOp::kNone: break;
  }
  return cell.load();
}

// The lanes of an atomic: those that may store make the access (simt/warp.h); the others'
// result is 0. `apply(lane, cell)` does one lane's operation and returns the old value.
// Returns whether the warp goes on (AfterAccess).
template <typename T, typename Apply>
bool AtomicLanes(const AtomicOpInfo& a, Warp& w, Apply apply) {
  const bool observed = w.observer != nullptr;
  uint64_t pointers[simt::kMaxWarpWidth];
  simt::LaneMask lanes = 0, out_of_bounds = 0;
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const uint64_t address = LaneBase(w, a.memory, l);
    const bool may_store = simt::LaneMayStore(w, address, l);
    std::byte* host = may_store ? simt::LaneAddress(w, address, l, sizeof(T), true) : nullptr;
    T old = 0;
    if (may_store) {
      lanes |= simt::LaneMask{1} << l;
      if (observed) pointers[l] = address;
    }
    if (host != nullptr && reinterpret_cast<uintptr_t>(host) % sizeof(T) == 0) {
      old = apply(l, std::atomic_ref<T>(*reinterpret_cast<T*>(host)));
    } else if (may_store) {
      out_of_bounds |= simt::LaneMask{1} << l;
    }
    if (a.has_result) *w.Reg<T>(a.dest + static_cast<uint32_t>(l * sizeof(T))) = old;
  }
  if (observed && lanes != 0) ReportAccess(w, simt::MemoryAccessKind::kAtomic, sizeof(T), lanes, out_of_bounds, pointers);
  return AfterAccess(w, a.memory, out_of_bounds);
}

template <typename T>
bool Atomic(const Instr& in, Warp& w) {
  const AtomicOpInfo& a = ProgramOf(w).atomics[in.aux];
  return AtomicLanes<T>(a, w, [&](uint32_t l, std::atomic_ref<T> cell) {
    const T b = *w.Reg<T>(a.b + static_cast<uint32_t>(l * sizeof(T)));
    const T c = a.op == AtomicOp::kCas ? *w.Reg<T>(a.c + static_cast<uint32_t>(l * sizeof(T))) : T{0};
    return AtomicApply<T>(cell, a.op, b, c);
  });
}

// atom/red.add.f32/.f64 (PTX ISA 9.7.13.5): a read-modify-write of the float, rounded to nearest
// even (as the hardware does; .ftz is not written by the translator and is refused).
template <typename F>
bool AtomicFloatAdd(const Instr& in, Warp& w) {
  const AtomicOpInfo& a = ProgramOf(w).atomics[in.aux];
  return AtomicLanes<F>(a, w, [&](uint32_t l, std::atomic_ref<F> cell) {
    return cell.fetch_add(*w.Reg<F>(a.b + static_cast<uint32_t>(l * sizeof(F))));
  });
}

// cvta.space: window address (in.a, in.n = its bytes) -> generic pointer (root << 48 | offset).
bool CvtaToGeneric(const Instr& in, Warp& w) {
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const uint64_t offset = ReadRegister(w, in.a, in.n, l);
    WriteRegister(w, in.r, in.n, l, (uint64_t{in.aux} << simt::kRootShift) | (offset & simt::kOffsetMask));
  }
  return true;
}
// cvta.to.space: generic pointer -> window address (out of range when it points elsewhere).
bool CvtaToWindow(const Instr& in, Warp& w) {
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const uint64_t pointer = ReadRegister(w, in.a, in.n, l);
    const uint64_t window = (pointer >> simt::kRootShift) == in.aux ? (pointer & simt::kOffsetMask) : simt::kOutOfRangeOffset;
    WriteRegister(w, in.r, in.n, l, window);
  }
  return true;
}

// shfl.sync.mode.b32 d[|p], a, b, c, membermask: every active lane reads lane j's a. Lanes
// outside the active set read their own value (the member mask must name the active lanes;
// nvcc's full mask with a partial warp is what CUDA calls undefined).
bool Shuffle(const Instr& in, Warp& w) {
  const ShuffleInfo& s = ProgramOf(w).shuffles[in.aux];
  uint32_t source[simt::kMaxWarpWidth];
  const uint32_t* a = w.Reg<uint32_t>(in.a);
  for (uint32_t l = 0; l < w.width; ++l) source[l] = a[l];
  const uint32_t* b = w.Reg<uint32_t>(s.b);
  const uint32_t* c = w.Reg<uint32_t>(s.c);
  uint32_t* d = w.Reg<uint32_t>(in.r);
  uint8_t* p = s.has_predicate ? w.Reg<uint8_t>(s.predicate) : nullptr;
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    const ShuffleSource from = ShuffleSourceLane(s.mode, l % 32, b[l], c[l]);
    const uint32_t j = (l / 32) * 32 + from.lane;
    d[l] = j < w.width && simt::LaneIsSet(w.active, j) ? source[j] : source[l];
    if (p != nullptr) p[l] = from.in_range ? 1 : 0;
  }
  return true;
}

template <VoteMode kMode>
bool Vote(const Instr& in, Warp& w) {
  const simt::LaneMask t = simt::Ballot(w.Reg<uint8_t>(in.a), w.width) & w.active;
  for (uint32_t l = 0; l < w.width; ++l) {
    if (!simt::LaneIsSet(w.active, l)) continue;
    if constexpr (kMode == VoteMode::kBallot) {
      w.Reg<uint32_t>(in.r)[l] = static_cast<uint32_t>(t >> ((l / 32) * 32));
    } else {
      bool value = false;
      if constexpr (kMode == VoteMode::kAll) value = t == w.active;
      if constexpr (kMode == VoteMode::kAny) value = t != 0;
      if constexpr (kMode == VoteMode::kUni) value = t == 0 || t == w.active;
      w.Reg<uint8_t>(in.r)[l] = value ? 1 : 0;
    }
  }
  return true;
}

bool ActiveMask(const Instr& in, Warp& w) {
  for (uint32_t l = 0; l < w.width; ++l) {
    if (simt::LaneIsSet(w.active, l)) w.Reg<uint32_t>(in.r)[l] = static_cast<uint32_t>(w.active >> ((l / 32) * 32));
  }
  return true;
}

// A predicated instruction: its lanes are the active ones whose guard holds.
bool Guarded(const Instr& in, Warp& w) {
  const GuardedInfo& g = ProgramOf(w).guarded[in.aux];
  const simt::LaneMask saved = w.active;
  simt::LaneMask holds = simt::Ballot(w.Reg<uint8_t>(g.guard), w.width);
  if (g.negated) holds = ~holds;
  w.active = saved & holds;
  bool keep_going = true;
  if (w.active != 0) keep_going = g.inner.run(g.inner, w);
  w.active = saved;
  return keep_going;
}

}  // namespace

#define VKSIM_PTX_TYPED(T_EXPR) \
  switch (type) {                                                        \
    case ScalarType::kS16: { using T = int16_t; return T_EXPR; }         \
    case ScalarType::kU16: case ScalarType::kB16: { using T = uint16_t; return T_EXPR; } \
    case ScalarType::kS32: { using T = int32_t; return T_EXPR; }         \
    case ScalarType::kU32: case ScalarType::kB32: { using T = uint32_t; return T_EXPR; } \
    case ScalarType::kS64: { using T = int64_t; return T_EXPR; }         \
    case ScalarType::kU64: case ScalarType::kB64: { using T = uint64_t; return T_EXPR; } \
    default: break;                                                      \
  }

simt::Handler PickBinary(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (type == ScalarType::kPred) {
    if (op == Operation::kAnd) return &PredicateLogic<BoolOp::kAnd>;
    if (op == Operation::kOr) return &PredicateLogic<BoolOp::kOr>;
    if (op == Operation::kXor) return &PredicateLogic<BoolOp::kXor>;
    return nullptr;
  }
  if (type == ScalarType::kF16 || type == ScalarType::kF16x2) return PickHalfArithmetic(op, type, inst);
  if (IsFloat(type)) {
    // Round to nearest even only (the host's mode); ftz/sat/other roundings are refused.
    if (inst.ftz || inst.sat) return nullptr;
    if (inst.rounding != Rounding::kNone && inst.rounding != Rounding::kRn) return nullptr;
    // div.approx.f32 (2 ulp) and div.full.f32 (2 ulp): the correctly rounded quotient is within.
    if (op == Operation::kDiv && (inst.approx || inst.full) && type != ScalarType::kF32) return nullptr;
    if (type == ScalarType::kF32) {
      switch (op) {
        case Operation::kAdd: return &Binary<float, Operation::kAdd>;
        case Operation::kSub: return &Binary<float, Operation::kSub>;
        case Operation::kMul: return &Binary<float, Operation::kMul>;
        case Operation::kMin: return &Binary<float, Operation::kMin>;
        case Operation::kMax: return &Binary<float, Operation::kMax>;
        case Operation::kDiv: return &Binary<float, Operation::kDiv>;
        default: return nullptr;
      }
    }
    if (type == ScalarType::kF64) {
      switch (op) {
        case Operation::kAdd: return &Binary<double, Operation::kAdd>;
        case Operation::kSub: return &Binary<double, Operation::kSub>;
        case Operation::kMul: return &Binary<double, Operation::kMul>;
        case Operation::kMin: return &Binary<double, Operation::kMin>;
        case Operation::kMax: return &Binary<double, Operation::kMax>;
        case Operation::kDiv: return &Binary<double, Operation::kDiv>;
        default: return nullptr;
      }
    }
    return nullptr;
  }
  if (inst.cc) return nullptr;
  if (op == Operation::kAdd && inst.sat) {
    return type == ScalarType::kS32 ? &AddSat<int32_t> : nullptr;
  }
  if (inst.sat) return nullptr;
  if (op == Operation::kMul) {
    if (inst.mul_mode == MulMode::kHi) { VKSIM_PTX_TYPED((&MulHi<T>)) return nullptr; }
    if (inst.mul_mode == MulMode::kWide) {
      switch (type) {
        case ScalarType::kS16: return &MulWideHandler<int16_t>;
        case ScalarType::kU16: return &MulWideHandler<uint16_t>;
        case ScalarType::kS32: return &MulWideHandler<int32_t>;
        case ScalarType::kU32: return &MulWideHandler<uint32_t>;
        default: return nullptr;
      }
    }
  }
  if (op == Operation::kShl) { VKSIM_PTX_TYPED((&Shift<T, true>)) return nullptr; }
  if (op == Operation::kShr) { VKSIM_PTX_TYPED((&Shift<T, false>)) return nullptr; }
  switch (op) {
    case Operation::kAdd: VKSIM_PTX_TYPED((&Binary<T, Operation::kAdd>)) break;
    case Operation::kSub: VKSIM_PTX_TYPED((&Binary<T, Operation::kSub>)) break;
    case Operation::kMul: VKSIM_PTX_TYPED((&Binary<T, Operation::kMul>)) break;
    case Operation::kMin: VKSIM_PTX_TYPED((&Binary<T, Operation::kMin>)) break;
    case Operation::kMax: VKSIM_PTX_TYPED((&Binary<T, Operation::kMax>)) break;
    case Operation::kAnd: VKSIM_PTX_TYPED((&Binary<T, Operation::kAnd>)) break;
    case Operation::kOr: VKSIM_PTX_TYPED((&Binary<T, Operation::kOr>)) break;
    case Operation::kXor: VKSIM_PTX_TYPED((&Binary<T, Operation::kXor>)) break;
    case Operation::kDiv: VKSIM_PTX_TYPED((&Binary<T, Operation::kDiv>)) break;
    case Operation::kRem: VKSIM_PTX_TYPED((&Binary<T, Operation::kRem>)) break;
    default: break;
  }
  return nullptr;
}

simt::Handler PickUnary(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (type == ScalarType::kPred) return op == Operation::kNot ? &PredicateNot : nullptr;
  if (type == ScalarType::kF16 || type == ScalarType::kF16x2) return PickHalfArithmetic(op, type, inst);
  if (IsFloat(type)) {
    if (inst.ftz || inst.approx) return nullptr;
    if (type == ScalarType::kF32) {
      if (op == Operation::kNeg) return &Unary<float, Operation::kNeg>;
      if (op == Operation::kAbs) return &Unary<float, Operation::kAbs>;
    }
    if (type == ScalarType::kF64) {
      if (op == Operation::kNeg) return &Unary<double, Operation::kNeg>;
      if (op == Operation::kAbs) return &Unary<double, Operation::kAbs>;
    }
    return nullptr;
  }
  switch (op) {
    case Operation::kNeg: VKSIM_PTX_TYPED((&Unary<T, Operation::kNeg>)) break;
    case Operation::kAbs: VKSIM_PTX_TYPED((&Unary<T, Operation::kAbs>)) break;
    case Operation::kNot: VKSIM_PTX_TYPED((&Unary<T, Operation::kNot>)) break;
    case Operation::kPopc: VKSIM_PTX_TYPED((&BitCount<T, Operation::kPopc>)) break;
    case Operation::kClz: VKSIM_PTX_TYPED((&BitCount<T, Operation::kClz>)) break;
    case Operation::kBrev: VKSIM_PTX_TYPED((&Brev<Unsigned<T>>)) break;
    default: break;
  }
  return nullptr;
}

simt::Handler PickTernary(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (type == ScalarType::kF16 || type == ScalarType::kF16x2) return PickHalfArithmetic(op, type, inst);
  if (IsFloat(type)) {
    // fma.rn / mad.rn: one rounding. Other roundings, ftz and sat are refused.
    if (inst.rounding != Rounding::kRn || inst.ftz || inst.sat) return nullptr;
    if (type == ScalarType::kF32) return &MadLo<float>;
    if (type == ScalarType::kF64) return &MadLo<double>;
    return nullptr;
  }
  if (op != Operation::kMad || inst.sat || inst.cc) return nullptr;
  if (inst.mul_mode == MulMode::kLo) { VKSIM_PTX_TYPED((&MadLo<T>)) }
  if (inst.mul_mode == MulMode::kHi) { VKSIM_PTX_TYPED((&MadHi<T>)) }
  if (inst.mul_mode == MulMode::kWide) {
    switch (type) {
      case ScalarType::kS16: return &MadWide<int16_t>;
      case ScalarType::kU16: return &MadWide<uint16_t>;
      case ScalarType::kS32: return &MadWide<int32_t>;
      case ScalarType::kU32: return &MadWide<uint32_t>;
      default: return nullptr;
    }
  }
  return nullptr;
}

simt::Handler PickCompare(ScalarType type) {
  if (type == ScalarType::kF16) return &SetpHandler<uint16_t, true>;  // setp.*.f16 (PTX ISA 9.7.4.8)
  if (type == ScalarType::kF32) return &SetpHandler<float>;
  if (type == ScalarType::kF64) return &SetpHandler<double>;
  VKSIM_PTX_TYPED((&SetpHandler<T>))
  return nullptr;
}

simt::Handler PickSelect(ScalarType type) {
  if (type == ScalarType::kF32) return &SelpHandler<float>;
  if (type == ScalarType::kF64) return &SelpHandler<double>;
  VKSIM_PTX_TYPED((&SelpHandler<T>))
  return nullptr;
}

namespace {
template <typename To>
simt::Handler ConvertFromInteger(ScalarType from, bool saturate) {
  switch (from) {
    case ScalarType::kS16: return saturate ? &ConvertIntegerHandler<To, int16_t, true> : &ConvertIntegerHandler<To, int16_t, false>;
    case ScalarType::kU16: return saturate ? &ConvertIntegerHandler<To, uint16_t, true> : &ConvertIntegerHandler<To, uint16_t, false>;
    case ScalarType::kS32: return saturate ? &ConvertIntegerHandler<To, int32_t, true> : &ConvertIntegerHandler<To, int32_t, false>;
    case ScalarType::kU32: return saturate ? &ConvertIntegerHandler<To, uint32_t, true> : &ConvertIntegerHandler<To, uint32_t, false>;
    case ScalarType::kS64: return saturate ? &ConvertIntegerHandler<To, int64_t, true> : &ConvertIntegerHandler<To, int64_t, false>;
    case ScalarType::kU64: return saturate ? &ConvertIntegerHandler<To, uint64_t, true> : &ConvertIntegerHandler<To, uint64_t, false>;
    default: return nullptr;
  }
}
template <typename To, typename From>
simt::Handler FloatToIntegerRounding(Rounding rounding) {
  switch (rounding) {
    case Rounding::kRzi: return &ConvertToInteger<To, From, Rounding::kRzi>;
    case Rounding::kRni: return &ConvertToInteger<To, From, Rounding::kRni>;
    case Rounding::kRmi: return &ConvertToInteger<To, From, Rounding::kRmi>;
    case Rounding::kRpi: return &ConvertToInteger<To, From, Rounding::kRpi>;
    default: return nullptr;
  }
}
template <typename To>
simt::Handler ConvertFromFloat(ScalarType from, Rounding rounding) {
  if (from == ScalarType::kF32) return FloatToIntegerRounding<To, float>(rounding);
  if (from == ScalarType::kF64) return FloatToIntegerRounding<To, double>(rounding);
  return nullptr;
}
}  // namespace

simt::Handler PickConvert(ScalarType to, ScalarType from, const DecodedInstruction& inst) {
  if (to == ScalarType::kF16 || from == ScalarType::kF16) return PickHalfConvert(to, from, inst);
  if (inst.ftz) return nullptr;
  const bool to_float = IsFloat(to), from_float = IsFloat(from);
  if (!to_float && !from_float) {
    if (inst.rounding != Rounding::kNone) return nullptr;
    switch (to) {
      case ScalarType::kS16: return ConvertFromInteger<int16_t>(from, inst.sat);
      case ScalarType::kU16: return ConvertFromInteger<uint16_t>(from, inst.sat);
      case ScalarType::kS32: return ConvertFromInteger<int32_t>(from, inst.sat);
      case ScalarType::kU32: return ConvertFromInteger<uint32_t>(from, inst.sat);
      case ScalarType::kS64: return ConvertFromInteger<int64_t>(from, inst.sat);
      case ScalarType::kU64: return ConvertFromInteger<uint64_t>(from, inst.sat);
      default: return nullptr;
    }
  }
  if (!to_float && from_float) {
    if (inst.sat) return nullptr;  // float to int already saturates
    switch (to) {
      case ScalarType::kS32: return ConvertFromFloat<int32_t>(from, inst.rounding);
      case ScalarType::kU32: return ConvertFromFloat<uint32_t>(from, inst.rounding);
      case ScalarType::kS64: return ConvertFromFloat<int64_t>(from, inst.rounding);
      case ScalarType::kU64: return ConvertFromFloat<uint64_t>(from, inst.rounding);
      default: return nullptr;
    }
  }
  if (to_float && !from_float) {
    // Integer to float rounds to nearest even in the host's mode; other roundings refused.
    if (inst.sat || (inst.rounding != Rounding::kRn && inst.rounding != Rounding::kNone)) return nullptr;
    if (to == ScalarType::kF32) {
      switch (from) {
        case ScalarType::kS32: return &ConvertToFloat<float, int32_t>;
        case ScalarType::kU32: return &ConvertToFloat<float, uint32_t>;
        case ScalarType::kS64: return &ConvertToFloat<float, int64_t>;
        case ScalarType::kU64: return &ConvertToFloat<float, uint64_t>;
        default: return nullptr;
      }
    }
    if (to == ScalarType::kF64) {
      switch (from) {
        case ScalarType::kS32: return &ConvertToFloat<double, int32_t>;
        case ScalarType::kU32: return &ConvertToFloat<double, uint32_t>;
        case ScalarType::kS64: return &ConvertToFloat<double, int64_t>;
        case ScalarType::kU64: return &ConvertToFloat<double, uint64_t>;
        default: return nullptr;
      }
    }
    return nullptr;
  }
  // Float to float: widening is exact; narrowing rounds to nearest even.
  if (inst.sat) return nullptr;
  if (to == from && (to == ScalarType::kF32 || to == ScalarType::kF64)) {
    const bool f32 = to == ScalarType::kF32;
    switch (inst.rounding) {
      case Rounding::kRni: return f32 ? &RoundToIntegralHandler<float, Rounding::kRni> : &RoundToIntegralHandler<double, Rounding::kRni>;
      case Rounding::kRzi: return f32 ? &RoundToIntegralHandler<float, Rounding::kRzi> : &RoundToIntegralHandler<double, Rounding::kRzi>;
      case Rounding::kRmi: return f32 ? &RoundToIntegralHandler<float, Rounding::kRmi> : &RoundToIntegralHandler<double, Rounding::kRmi>;
      case Rounding::kRpi: return f32 ? &RoundToIntegralHandler<float, Rounding::kRpi> : &RoundToIntegralHandler<double, Rounding::kRpi>;
      default: return nullptr;
    }
  }
  if (to == ScalarType::kF64 && from == ScalarType::kF32) return &ConvertToFloat<double, float>;
  if (to == ScalarType::kF32 && from == ScalarType::kF64 &&
      (inst.rounding == Rounding::kRn || inst.rounding == Rounding::kNone)) {
    return &ConvertToFloat<float, double>;
  }
  return nullptr;
}

simt::Handler PickMove(uint32_t bytes) {
  switch (bytes) {
    case 1: return &Move<1>;
    case 2: return &Move<2>;
    case 4: return &Move<4>;
    case 8: return &Move<8>;
    default: return nullptr;
  }
}

simt::Handler PickLoad() { return &Load; }
simt::Handler PickStore() { return &Store; }
simt::Handler PickAtomic(const AtomicOpInfo& atomic) {
  if (atomic.type == ScalarType::kF32 || atomic.type == ScalarType::kF64) {
    if (atomic.op != AtomicOp::kAdd) return nullptr;
    return atomic.type == ScalarType::kF32 ? &AtomicFloatAdd<float> : &AtomicFloatAdd<double>;
  }
  if (atomic.memory.element_bytes == 4) {
    if (atomic.type == ScalarType::kS32) return &Atomic<int32_t>;
    if (atomic.type == ScalarType::kU32 || atomic.type == ScalarType::kB32) return &Atomic<uint32_t>;
  }
  if (atomic.memory.element_bytes == 8) {
    if (atomic.type == ScalarType::kS64) return &Atomic<int64_t>;
    if (atomic.type == ScalarType::kU64 || atomic.type == ScalarType::kB64) return &Atomic<uint64_t>;
  }
  return nullptr;
}
simt::Handler PickCvtaToGeneric() { return &CvtaToGeneric; }
simt::Handler PickCvtaToWindow() { return &CvtaToWindow; }
simt::Handler PickShuffle() { return &Shuffle; }
simt::Handler PickVote(VoteMode mode) {
  switch (mode) {
    case VoteMode::kAll: return &Vote<VoteMode::kAll>;
    case VoteMode::kAny: return &Vote<VoteMode::kAny>;
    case VoteMode::kUni: return &Vote<VoteMode::kUni>;
    case VoteMode::kBallot: return &Vote<VoteMode::kBallot>;
    case VoteMode::kNone: return nullptr;
  }
  return nullptr;
}
simt::Handler PickActivemask() { return &ActiveMask; }
simt::Handler PickSpecial() { return &MoveSpecial; }
simt::Handler PickGuarded() { return &Guarded; }

simt::Handler PickBitField(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (op == Operation::kBfe) {
    switch (type) {
      case ScalarType::kU32: return &BfeHandler<uint32_t>;
      case ScalarType::kS32: return &BfeHandler<int32_t>;
      case ScalarType::kU64: return &BfeHandler<uint64_t>;
      case ScalarType::kS64: return &BfeHandler<int64_t>;
      default: return nullptr;
    }
  }
  if (op == Operation::kBfi) {
    if (type == ScalarType::kB32) return &BfiHandler<uint32_t>;
    if (type == ScalarType::kB64) return &BfiHandler<uint64_t>;
    return nullptr;
  }
  if (op == Operation::kPrmt) {
    return type == ScalarType::kB32 && inst.permute == PermuteMode::kGeneric ? &PrmtHandler : nullptr;
  }
  if (op == Operation::kMul24) {
    const bool high = inst.mul_mode == MulMode::kHi;
    if (type == ScalarType::kU32) return high ? &Mul24Handler<uint32_t, true> : &Mul24Handler<uint32_t, false>;
    if (type == ScalarType::kS32) return high ? &Mul24Handler<int32_t, true> : &Mul24Handler<int32_t, false>;
    return nullptr;
  }
  if (op == Operation::kSad) {
    switch (type) {
      case ScalarType::kU32: return &SadHandler<uint32_t>;
      case ScalarType::kS32: return &SadHandler<int32_t>;
      case ScalarType::kU64: return &SadHandler<uint64_t>;
      case ScalarType::kS64: return &SadHandler<int64_t>;
      default: return nullptr;
    }
  }
  if (op == Operation::kBfind) {
    const bool shift = inst.bfind_shiftamt;
    switch (type) {
      case ScalarType::kU32: return shift ? &BfindHandler<uint32_t, true> : &BfindHandler<uint32_t, false>;
      case ScalarType::kS32: return shift ? &BfindHandler<int32_t, true> : &BfindHandler<int32_t, false>;
      case ScalarType::kU64: return shift ? &BfindHandler<uint64_t, true> : &BfindHandler<uint64_t, false>;
      case ScalarType::kS64: return shift ? &BfindHandler<int64_t, true> : &BfindHandler<int64_t, false>;
      default: return nullptr;
    }
  }
  return nullptr;
}

simt::Handler PickFloatFunction(Operation op, ScalarType type, const DecodedInstruction& inst) {
  if (inst.ftz) return nullptr;  // flush-to-zero is not modelled yet
  const bool f32 = type == ScalarType::kF32;
  if (!f32 && type != ScalarType::kF64) return nullptr;
#define VKSIM_PTX_FLOAT_FUNCTION(F) \
  return f32 ? &FloatFunctionHandler<float, FloatFunction::F> : &FloatFunctionHandler<double, FloatFunction::F>
  switch (op) {
    case Operation::kEx2: if (!f32) return nullptr; VKSIM_PTX_FLOAT_FUNCTION(kEx2);
    case Operation::kLg2: if (!f32) return nullptr; VKSIM_PTX_FLOAT_FUNCTION(kLg2);
    case Operation::kSin: if (!f32) return nullptr; VKSIM_PTX_FLOAT_FUNCTION(kSin);
    case Operation::kCos: if (!f32) return nullptr; VKSIM_PTX_FLOAT_FUNCTION(kCos);
    case Operation::kTanh: if (!f32) return nullptr; VKSIM_PTX_FLOAT_FUNCTION(kTanh);
    case Operation::kRsqrt: VKSIM_PTX_FLOAT_FUNCTION(kRsqrt);
    case Operation::kRcp:
      if (!inst.approx && inst.rounding != Rounding::kRn) return nullptr;
      VKSIM_PTX_FLOAT_FUNCTION(kRcp);
    case Operation::kSqrt:
      if (!inst.approx && inst.rounding != Rounding::kRn) return nullptr;
      VKSIM_PTX_FLOAT_FUNCTION(kSqrt);
    default: return nullptr;
  }
#undef VKSIM_PTX_FLOAT_FUNCTION
}

}  // namespace vksim::ptx_exec
