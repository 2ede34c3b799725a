// Subgroup (GroupNonUniform) instructions. The subgroup is the warp; every operation sees
// exactly the active lanes, which is what the scheduler in warp.h guarantees them to be:
// the lanes that reached this instruction together. Reductions and scans combine lanes in
// lane order, so results are deterministic.
#include <bit>
#include <cstring>
#include <limits>

#include <spirv/unified1/spirv.hpp11>

#include "simt/scalar_semantics.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

LaneMask BallotOf(const Warp& w, uint32_t reg) {
  return Ballot(reinterpret_cast<const uint8_t*>(w.regs + reg), w.width) & w.active;
}

void WriteBool(Warp& w, uint32_t reg, LaneMask lanes_true) {
  uint8_t* __restrict r = reinterpret_cast<uint8_t*>(w.regs + reg);
  const uint32_t width = w.width;
  const LaneMask active = w.active;
  for (uint32_t l = 0; l < width; ++l) {
    const auto v = static_cast<uint8_t>((lanes_true >> l) & 1u);
    r[l] = ((active >> l) & 1u) ? v : r[l];
  }
}

bool Elect(const Instr& in, Warp& w) {
  WriteBool(w, in.r, w.active & (~w.active + 1));
  return true;
}
bool All(const Instr& in, Warp& w) {
  WriteBool(w, in.r, BallotOf(w, in.a) == w.active ? w.active : 0);
  return true;
}
bool Any(const Instr& in, Warp& w) {
  WriteBool(w, in.r, BallotOf(w, in.a) != 0 ? w.active : 0);
  return true;
}
// a: value, aux: RegLayout.
bool AllEqual(const Instr& in, Warp& w) {
  const RegLayout& layout = w.program->reg_layouts[in.aux];
  const uint32_t first = static_cast<uint32_t>(std::countr_zero(w.active));
  bool equal = true;
  for (size_t k = 0; k < layout.leaf_sizes.size() && equal; ++k) {
    const uint32_t size = layout.leaf_sizes[k];
    const std::byte* base = w.regs + in.a + layout.prefix[k] * w.width;
    simt::ForEachLane(w.active, [&](uint32_t l) {
      if (std::memcmp(base + l * size, base + first * size, size) != 0) equal = false;
    });
  }
  WriteBool(w, in.r, equal ? w.active : 0);
  return true;
}

// r (uvec4) <- ballot of bool a.
bool Ballot(const Instr& in, Warp& w) {
  const LaneMask m = BallotOf(w, in.a);
  uint32_t* r = w.Reg<uint32_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    r[l] = static_cast<uint32_t>(m);
    r[w.width + l] = static_cast<uint32_t>(m >> 32);
    r[2 * w.width + l] = 0;
    r[3 * w.width + l] = 0;
  });
  return true;
}
LaneMask LaneBallot(const Warp& w, uint32_t reg, uint32_t l) {
  const uint32_t* v = reinterpret_cast<const uint32_t*>(w.regs + reg);
  return (LaneMask{v[l]} | (LaneMask{v[w.width + l]} << 32)) & simt::FullMask(w.width);
}
bool InverseBallot(const Instr& in, Warp& w) {
  LaneMask t = 0;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (simt::LaneIsSet(LaneBallot(w, in.a, l), l)) t |= LaneMask{1} << l;
  });
  WriteBool(w, in.r, t);
  return true;
}
bool BallotBitExtract(const Instr& in, Warp& w) {  // a: ballot, b: index (uint32)
  const uint32_t* index = w.Reg<uint32_t>(in.b);
  LaneMask t = 0;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (index[l] < 64 && simt::LaneIsSet(LaneBallot(w, in.a, l), index[l])) t |= LaneMask{1} << l;
  });
  WriteBool(w, in.r, t);
  return true;
}
// aux: 0 reduce, 1 inclusive scan, 2 exclusive scan.
bool BallotBitCount(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    LaneMask m = LaneBallot(w, in.a, l);
    if (in.aux == 1) m &= (LaneMask{2} << l) - 1;
    if (in.aux == 2) m &= (LaneMask{1} << l) - 1;
    r[l] = simt::LaneCount(m);
  });
  return true;
}
bool BallotFindLsb(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const LaneMask m = LaneBallot(w, in.a, l);
    r[l] = m == 0 ? 0xffffffffu : static_cast<uint32_t>(std::countr_zero(m));
  });
  return true;
}
bool BallotFindMsb(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const LaneMask m = LaneBallot(w, in.a, l);
    r[l] = m == 0 ? 0xffffffffu : static_cast<uint32_t>(63 - std::countl_zero(m));
  });
  return true;
}

// Data movement between lanes: each active lane l reads lane source(l) of value a.
// c: kind, b: operand register (lane id / mask / delta / quad index; uint32).
enum PermuteKind : uint32_t { kBroadcast, kBroadcastFirst, kShuffle, kShuffleXor, kShuffleUp, kShuffleDown, kQuadBroadcast, kQuadSwap };

bool Permute(const Instr& in, Warp& w) {
  const RegLayout& layout = w.program->reg_layouts[in.aux];
  const uint32_t* operand = w.Reg<uint32_t>(in.b);
  const uint32_t width = w.width;
  const uint32_t first = static_cast<uint32_t>(std::countr_zero(w.active | (LaneMask{1} << 63)));
  uint32_t source[simt::kMaxWarpWidth];
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint32_t s = l;
    switch (in.c) {
      case kBroadcast: s = operand[first]; break;  // the id is dynamically uniform
      case kBroadcastFirst: s = first; break;
      case kShuffle: s = operand[l]; break;
      case kShuffleXor: s = l ^ operand[l]; break;
      case kShuffleUp: s = l - operand[l]; break;    // wraps past 0: out of range below
      case kShuffleDown: s = l + operand[l]; break;
      case kQuadBroadcast: s = (l & ~3u) + (operand[first] & 3u); break;
      case kQuadSwap: s = l ^ (operand[first] == 0 ? 1u : operand[first] == 1 ? 2u : 3u); break;
      default: break;
    }
    // An inactive or out-of-range source is undefined by the spec: vksim gives the lane its own
    // value. (An inactive lane's register slot may hold another value by now: register slots
    // are shared by liveness, simt/register_allocation.h.)
    source[l] = s < width && simt::LaneIsSet(w.active, s) ? s : l;
  });
  // Read every source before writing (the result may be read by later lanes only via copies).
  std::byte tmp[simt::kMaxWarpWidth * 8];
  for (size_t k = 0; k < layout.leaf_sizes.size(); ++k) {
    const uint32_t size = layout.leaf_sizes[k];
    const std::byte* src = w.regs + in.a + layout.prefix[k] * width;
    std::byte* dst = w.regs + in.r + layout.prefix[k] * width;
    simt::ForEachLane(w.active, [&](uint32_t l) { std::memcpy(tmp + l * size, src + source[l] * size, size); });
    simt::ForEachLane(w.active, [&](uint32_t l) { std::memcpy(dst + l * size, tmp + l * size, size); });
  }
  return true;
}

// ---- Arithmetic: reduce, scans, clustered reduce ----
enum GroupOp : uint32_t { kReduce = 0, kInclusive = 1, kExclusive = 2, kClustered = 3 };

template <typename T, typename Op>
bool GroupArith(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width;
  const uint32_t cluster = in.aux == kClustered ? in.b : width;
  if (in.aux == kReduce && w.AllActive()) {
    // Every lane: one pass in lane order (integer sums vectorize), the result to every lane.
    const uint32_t lanes = w.lanes;
    for (uint32_t c = 0; c < in.n; ++c) {
      const T* __restrict src = a + c * width;
      T* __restrict dst = r + c * width;
      T acc = Op::template Identity<T>();
      for (uint32_t l = 0; l < lanes; ++l) acc = Op::Combine(acc, src[l]);
      for (uint32_t l = 0; l < width; ++l) dst[l] = acc;
    }
    return true;
  }
  for (uint32_t c = 0; c < in.n; ++c) {
    const T* src = a + c * width;
    T* dst = r + c * width;
    T values[simt::kMaxWarpWidth];
    if (in.aux == kReduce || in.aux == kClustered) {
      for (uint32_t base = 0; base < width; base += cluster) {
        const LaneMask cluster_mask = w.active & (simt::FullMask(cluster) << base);
        if (cluster_mask == 0) continue;
        T acc = Op::template Identity<T>();
        simt::ForEachLane(cluster_mask, [&](uint32_t l) { acc = Op::Combine(acc, src[l]); });
        simt::ForEachLane(cluster_mask, [&](uint32_t l) { values[l] = acc; });
      }
    } else {
      T acc = Op::template Identity<T>();
      simt::ForEachLane(w.active, [&](uint32_t l) {
        if (in.aux == kExclusive) {
          values[l] = acc;
          acc = Op::Combine(acc, src[l]);
        } else {
          acc = Op::Combine(acc, src[l]);
          values[l] = acc;
        }
      });
    }
    simt::ForEachLane(w.active, [&](uint32_t l) { dst[l] = values[l]; });
  }
  return true;
}

template <typename T>
constexpr T Lowest() {
  if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, _Float16>) return static_cast<T>(-std::numeric_limits<float>::infinity());
  else return std::numeric_limits<T>::lowest();
}
template <typename T>
constexpr T Highest() {
  if constexpr (std::is_floating_point_v<T> || std::is_same_v<T, _Float16>) return static_cast<T>(std::numeric_limits<float>::infinity());
  else return std::numeric_limits<T>::max();
}

// Integer sums and products wrap (simt::Wrapping: narrow types combine in unsigned int).
struct AddOp { template <typename T> static T Identity() { return T(0); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(simt::Wrap(a) + simt::Wrap(b)); } };
struct MulOp { template <typename T> static T Identity() { return T(1); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(simt::Wrap(a) * simt::Wrap(b)); } };
struct MinOp { template <typename T> static T Identity() { return Highest<T>(); } template <typename T> static T Combine(T a, T b) { return simt::IMin(a, b); } };
struct MaxOp { template <typename T> static T Identity() { return Lowest<T>(); } template <typename T> static T Combine(T a, T b) { return simt::IMax(a, b); } };
struct FMinOp { template <typename T> static T Identity() { return Highest<T>(); } template <typename T> static T Combine(T a, T b) { return simt::FMin(a, b); } };
struct FMaxOp { template <typename T> static T Identity() { return Lowest<T>(); } template <typename T> static T Combine(T a, T b) { return simt::FMax(a, b); } };
struct AndOp { template <typename T> static T Identity() { return static_cast<T>(~T(0)); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(a & b); } };
struct OrOp { template <typename T> static T Identity() { return T(0); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(a | b); } };
struct XorOp { template <typename T> static T Identity() { return T(0); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(a ^ b); } };
// Booleans are 0/1 bytes: And's identity is 1.
struct LogicalAndOp { template <typename T> static T Identity() { return T(1); } template <typename T> static T Combine(T a, T b) { return static_cast<T>(a & b); } };

template <typename Op>
Handler ForInt(uint32_t width, bool is_signed) {
  if (is_signed) {
    switch (width) {
      case 8: return GroupArith<int8_t, Op>;
      case 16: return GroupArith<int16_t, Op>;
      case 32: return GroupArith<int32_t, Op>;
      case 64: return GroupArith<int64_t, Op>;
      default: return nullptr;
    }
  }
  switch (width) {
    case 8: return GroupArith<uint8_t, Op>;
    case 16: return GroupArith<uint16_t, Op>;
    case 32: return GroupArith<uint32_t, Op>;
    case 64: return GroupArith<uint64_t, Op>;
    default: return nullptr;
  }
}
template <typename Op>
Handler ForFloat(uint32_t width) {
  switch (width) {
    case 16: return GroupArith<_Float16, Op>;
    case 32: return GroupArith<float, Op>;
    case 64: return GroupArith<double, Op>;
    default: return nullptr;
  }
}

}  // namespace

bool SelectSubgroup(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  const TypeTable& types = b.types();
  auto check_scope = [&]() -> bool {
    uint64_t scope = 0;
    if (!b.ConstantValue(inst.word(3), scope) || scope != static_cast<uint64_t>(spv::Scope::Subgroup)) {
      return b.Unsupported(inst, "with a scope other than Subgroup");
    }
    return true;
  };
  auto emit = [&](Handler h) -> Instr* {
    Instr& in = b.Emit(h, inst);
    in.r = b.Reg(inst.word(2));
    if (inst.in.count > 4) in.a = b.Reg(inst.word(4));
    return &in;
  };
  switch (op) {
    case spv::Op::OpGroupNonUniformElect:
      if (!check_scope()) return false;
      emit(Elect);
      return true;
    case spv::Op::OpGroupNonUniformAll:
      if (!check_scope()) return false;
      emit(All);
      return true;
    case spv::Op::OpGroupNonUniformAny:
      if (!check_scope()) return false;
      emit(Any);
      return true;
    case spv::Op::OpGroupNonUniformAllEqual:
      if (!check_scope()) return false;
      emit(AllEqual)->aux = b.RegLayoutIndex(b.ValueType(inst.word(4)));
      return true;
    case spv::Op::OpGroupNonUniformBallot:
      if (!check_scope()) return false;
      emit(Ballot);
      return true;
    case spv::Op::OpGroupNonUniformInverseBallot:
      if (!check_scope()) return false;
      emit(InverseBallot);
      return true;
    case spv::Op::OpGroupNonUniformBallotBitExtract:
      if (!check_scope()) return false;
      emit(BallotBitExtract)->b = b.Reg(inst.word(5));
      return true;
    case spv::Op::OpGroupNonUniformBallotBitCount: {
      if (!check_scope()) return false;
      const uint32_t group_op = inst.word(4);
      if (group_op > 2) return b.Unsupported(inst, "with a clustered operation");
      Instr& in = b.Emit(BallotBitCount, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(5));
      in.aux = group_op;
      return true;
    }
    case spv::Op::OpGroupNonUniformBallotFindLSB:
      if (!check_scope()) return false;
      emit(BallotFindLsb);
      return true;
    case spv::Op::OpGroupNonUniformBallotFindMSB:
      if (!check_scope()) return false;
      emit(BallotFindMsb);
      return true;
    case spv::Op::OpGroupNonUniformBroadcast: case spv::Op::OpGroupNonUniformBroadcastFirst:
    case spv::Op::OpGroupNonUniformShuffle: case spv::Op::OpGroupNonUniformShuffleXor:
    case spv::Op::OpGroupNonUniformShuffleUp: case spv::Op::OpGroupNonUniformShuffleDown:
    case spv::Op::OpGroupNonUniformQuadBroadcast: case spv::Op::OpGroupNonUniformQuadSwap: {
      if (!check_scope()) return false;
      Instr* in = emit(Permute);
      in->aux = b.RegLayoutIndex(inst.word(1));
      if (inst.in.count > 5) {
        const Type& t = types.Get(b.ValueType(inst.word(5)));
        if (t.width != 32) return b.Unsupported(inst, "with a non-32-bit lane operand");
        in->b = b.Reg(inst.word(5));
      }
      in->c = op == spv::Op::OpGroupNonUniformBroadcast        ? kBroadcast
              : op == spv::Op::OpGroupNonUniformBroadcastFirst ? kBroadcastFirst
              : op == spv::Op::OpGroupNonUniformShuffle        ? kShuffle
              : op == spv::Op::OpGroupNonUniformShuffleXor     ? kShuffleXor
              : op == spv::Op::OpGroupNonUniformShuffleUp      ? kShuffleUp
              : op == spv::Op::OpGroupNonUniformShuffleDown    ? kShuffleDown
              : op == spv::Op::OpGroupNonUniformQuadBroadcast  ? kQuadBroadcast
                                                               : kQuadSwap;
      return true;
    }
    case spv::Op::OpGroupNonUniformIAdd: case spv::Op::OpGroupNonUniformFAdd:
    case spv::Op::OpGroupNonUniformIMul: case spv::Op::OpGroupNonUniformFMul:
    case spv::Op::OpGroupNonUniformSMin: case spv::Op::OpGroupNonUniformUMin:
    case spv::Op::OpGroupNonUniformFMin: case spv::Op::OpGroupNonUniformSMax:
    case spv::Op::OpGroupNonUniformUMax: case spv::Op::OpGroupNonUniformFMax:
    case spv::Op::OpGroupNonUniformBitwiseAnd: case spv::Op::OpGroupNonUniformBitwiseOr:
    case spv::Op::OpGroupNonUniformBitwiseXor: case spv::Op::OpGroupNonUniformLogicalAnd:
    case spv::Op::OpGroupNonUniformLogicalOr: case spv::Op::OpGroupNonUniformLogicalXor: {
      if (!check_scope()) return false;
      const uint32_t group_op = inst.word(4);
      if (group_op > kClustered) return b.Unsupported(inst, "with group operation " + std::to_string(group_op));
      const Type& scalar = types.Scalar(inst.word(1));
      const uint32_t width = scalar.cls == TypeClass::kBool ? 8 : scalar.width;
      Handler h = nullptr;
      switch (op) {
        case spv::Op::OpGroupNonUniformIAdd: h = ForInt<AddOp>(width, false); break;
        case spv::Op::OpGroupNonUniformFAdd: h = ForFloat<AddOp>(width); break;
        case spv::Op::OpGroupNonUniformIMul: h = ForInt<MulOp>(width, false); break;
        case spv::Op::OpGroupNonUniformFMul: h = ForFloat<MulOp>(width); break;
        case spv::Op::OpGroupNonUniformSMin: h = ForInt<MinOp>(width, true); break;
        case spv::Op::OpGroupNonUniformUMin: h = ForInt<MinOp>(width, false); break;
        case spv::Op::OpGroupNonUniformFMin: h = ForFloat<FMinOp>(width); break;
        case spv::Op::OpGroupNonUniformSMax: h = ForInt<MaxOp>(width, true); break;
        case spv::Op::OpGroupNonUniformUMax: h = ForInt<MaxOp>(width, false); break;
        case spv::Op::OpGroupNonUniformFMax: h = ForFloat<FMaxOp>(width); break;
        case spv::Op::OpGroupNonUniformBitwiseAnd: h = ForInt<AndOp>(width, false); break;
        case spv::Op::OpGroupNonUniformBitwiseOr: h = ForInt<OrOp>(width, false); break;
        case spv::Op::OpGroupNonUniformBitwiseXor: h = ForInt<XorOp>(width, false); break;
        case spv::Op::OpGroupNonUniformLogicalAnd: h = ForInt<LogicalAndOp>(8, false); break;
        case spv::Op::OpGroupNonUniformLogicalOr: h = ForInt<OrOp>(8, false); break;
        case spv::Op::OpGroupNonUniformLogicalXor: h = ForInt<XorOp>(8, false); break;
        default: break;
      }
      if (h == nullptr) return b.Unsupported(inst, "for " + types.Describe(inst.word(1)));
      Instr& in = b.Emit(h, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(5));
      in.n = types.Components(inst.word(1));
      in.aux = group_op;
      if (group_op == kClustered) {
        uint64_t cluster = 0;
        if (inst.in.count <= 6 || !b.ConstantValue(inst.word(6), cluster) || cluster == 0 || (cluster & (cluster - 1)) != 0) {
          return b.Fail(inst, "cluster size must be a constant power of two");
        }
        in.b = static_cast<uint32_t>(std::min<uint64_t>(cluster, b.width()));
      }
      return true;
    }
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
