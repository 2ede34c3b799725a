// Elementwise instructions: the rows of simt/op_table.h, plus conversions, OpSelect, the
// vector/matrix products, bit-field operations and extended arithmetic. Handlers are
// instantiated per C++ element type; which one runs is chosen here, once, at decode.
#include <cstring>
#include <type_traits>

#include <spirv/unified1/spirv.hpp11>

#include "simt/control_flow.h"
#include "simt/op_table.h"
#include "simt/superinstruction.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/type_dispatch.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

namespace ops = simt::ops;

template <typename T, typename Op, uint32_t kWidth>
bool UnaryOp(const Instr& in, Warp& w) {
  using R = decltype(Op::template Eval<T>(T{}, T{}));
  ApplyUnary<R, T, kWidth>(w, in, [](T a) { return Op::template Eval<T>(a, a); });
  return true;
}

template <typename T, typename Op, uint32_t kWidth>
bool BinaryOp(const Instr& in, Warp& w) {
  using R = decltype(Op::template Eval<T>(T{}, T{}));
  ApplyBinary<R, T, T, kWidth>(w, in, [](T a, T b) { return Op::template Eval<T>(a, b); });
  return true;
}

// Handlers for the default warp width of 32 lanes get fixed-trip-count loops.
template <typename Op>
Handler PickHandler(uint32_t width, uint32_t warp_width) {
  // The elementwise helpers compute inactive lanes too and keep only the active ones' results.
  static_assert(!Op::kProperties.side_effects && !Op::kProperties.needs_converged_lanes,
                "an operation with side effects or cross-lane inputs cannot run through Apply*");
  constexpr ops::Domain d = Op::kDomain;
  auto pick = [&]<typename T>() -> Handler {
    if constexpr (Op::kArity == 1) return warp_width == 32 ? UnaryOp<T, Op, 32> : UnaryOp<T, Op, 0>;
    else return warp_width == 32 ? BinaryOp<T, Op, 32> : BinaryOp<T, Op, 0>;
  };
  if constexpr (d == ops::Domain::kUint) {
    switch (width) {
      case 8: return pick.template operator()<uint8_t>();
      case 16: return pick.template operator()<uint16_t>();
      case 32: return pick.template operator()<uint32_t>();
      case 64: return pick.template operator()<uint64_t>();
      default: return nullptr;
    }
  } else if constexpr (d == ops::Domain::kSint) {
    switch (width) {
      case 8: return pick.template operator()<int8_t>();
      case 16: return pick.template operator()<int16_t>();
      case 32: return pick.template operator()<int32_t>();
      case 64: return pick.template operator()<int64_t>();
      default: return nullptr;
    }
  } else if constexpr (d == ops::Domain::kFloat) {
    switch (width) {
      case 16: return pick.template operator()<_Float16>();
      case 32: return pick.template operator()<float>();
      case 64: return pick.template operator()<double>();
      default: return nullptr;
    }
  } else {
    return pick.template operator()<uint8_t>();
  }
}

// ---- Shifts: base and shift may have different widths. ----
template <typename T, typename S, int kKind>
bool ShiftOp(const Instr& in, Warp& w) {
  ApplyBinary<T, T, S>(w, in, [](T a, S s) -> T {
    if constexpr (kKind == 0) return simt::ShiftLeft(a, s);
    else if constexpr (kKind == 1) return simt::ShiftRightLogical(a, s);
    else return simt::ShiftRightArithmetic(a, s);
  });
  return true;
}

template <int kKind, typename T>
Handler PickShift2(uint32_t shift_width) {
  switch (shift_width) {
    case 8: return ShiftOp<T, uint8_t, kKind>;
    case 16: return ShiftOp<T, uint16_t, kKind>;
    case 32: return ShiftOp<T, uint32_t, kKind>;
    case 64: return ShiftOp<T, uint64_t, kKind>;
    default: return nullptr;
  }
}

template <int kKind>
Handler PickShift(uint32_t width, uint32_t shift_width) {
  switch (width) {
    case 8: return PickShift2<kKind, uint8_t>(shift_width);
    case 16: return PickShift2<kKind, uint16_t>(shift_width);
    case 32: return PickShift2<kKind, uint32_t>(shift_width);
    case 64: return PickShift2<kKind, uint64_t>(shift_width);
    default: return nullptr;
  }
}

// ---- Conversions ----
template <typename To, typename From>
bool ConvertOp(const Instr& in, Warp& w) {
  ApplyUnary<To, From>(w, in, [](From a) -> To {
    if constexpr (std::is_floating_point_v<From> || std::is_same_v<From, _Float16>) {
      if constexpr (std::is_integral_v<To>) {
        return simt::FloatToInt<To>(a);
      } else {
        return static_cast<To>(a);
      }
    } else {
      return static_cast<To>(a);
    }
  });
  return true;
}

template <typename From>
Handler PickConvertTo(TypeClass cls, bool is_signed, uint32_t width) {
  if (cls == TypeClass::kFloat) {
    switch (width) {
      case 16: return ConvertOp<_Float16, From>;
      case 32: return ConvertOp<float, From>;
      case 64: return ConvertOp<double, From>;
      default: return nullptr;
    }
  }
  if (is_signed) {
    switch (width) {
      case 8: return ConvertOp<int8_t, From>;
      case 16: return ConvertOp<int16_t, From>;
      case 32: return ConvertOp<int32_t, From>;
      case 64: return ConvertOp<int64_t, From>;
      default: return nullptr;
    }
  }
  switch (width) {
    case 8: return ConvertOp<uint8_t, From>;
    case 16: return ConvertOp<uint16_t, From>;
    case 32: return ConvertOp<uint32_t, From>;
    case 64: return ConvertOp<uint64_t, From>;
    default: return nullptr;
  }
}

Handler PickConvert(TypeClass from_cls, bool from_signed, uint32_t from_width, TypeClass to_cls, bool to_signed,
                    uint32_t to_width) {
  if (from_cls == TypeClass::kFloat) {
    switch (from_width) {
      case 16: return PickConvertTo<_Float16>(to_cls, to_signed, to_width);
      case 32: return PickConvertTo<float>(to_cls, to_signed, to_width);
      case 64: return PickConvertTo<double>(to_cls, to_signed, to_width);
      default: return nullptr;
    }
  }
  if (from_signed) {
    switch (from_width) {
      case 8: return PickConvertTo<int8_t>(to_cls, to_signed, to_width);
      case 16: return PickConvertTo<int16_t>(to_cls, to_signed, to_width);
      case 32: return PickConvertTo<int32_t>(to_cls, to_signed, to_width);
      case 64: return PickConvertTo<int64_t>(to_cls, to_signed, to_width);
      default: return nullptr;
    }
  }
  switch (from_width) {
    case 8: return PickConvertTo<uint8_t>(to_cls, to_signed, to_width);
    case 16: return PickConvertTo<uint16_t>(to_cls, to_signed, to_width);
    case 32: return PickConvertTo<uint32_t>(to_cls, to_signed, to_width);
    case 64: return PickConvertTo<uint64_t>(to_cls, to_signed, to_width);
    default: return nullptr;
  }
}

bool QuantizeToF16(const Instr& in, Warp& w) {
  ApplyUnary<float, float>(w, in, [](float a) { return simt::QuantizeToF16(a); });
  return true;
}

// OpBitcast between layouts of the same size per lane: leaf-wise byte reassembly.
// a: source, r: result, b: source leaf size, c: result leaf size, n: bytes per lane.
bool BitcastOp(const Instr& in, Warp& w) {
  const uint32_t width = w.width, src_leaf = in.b, dst_leaf = in.c, bytes = in.n;
  if (src_leaf == dst_leaf) {
    if (w.AllActive()) {
      std::memcpy(w.regs + in.r, w.regs + in.a, size_t{bytes} * width);
      return true;
    }
    for (uint32_t k = 0; k < bytes / src_leaf; ++k) {
      simt::ForEachLane(w.active, [&](uint32_t l) {
        std::memcpy(w.regs + in.r + (k * width + l) * dst_leaf, w.regs + in.a + (k * width + l) * src_leaf, src_leaf);
      });
    }
    return true;
  }
  simt::ForEachLane(w.active, [&](uint32_t l) {
    std::byte lane_bytes[32];
    for (uint32_t k = 0; k < bytes / src_leaf; ++k) {
      std::memcpy(lane_bytes + k * src_leaf, w.regs + in.a + (k * width + l) * src_leaf, src_leaf);
    }
    for (uint32_t k = 0; k < bytes / dst_leaf; ++k) {
      std::memcpy(w.regs + in.r + (k * width + l) * dst_leaf, lane_bytes + k * dst_leaf, dst_leaf);
    }
  });
  return true;
}

// OpAny / OpAll: r (bool) <- reduction of a bool vector of n components.
template <bool kAll>
bool BoolReduce(const Instr& in, Warp& w) {
  uint8_t* r = w.Reg<uint8_t>(in.r);
  const uint8_t* a = w.Reg<uint8_t>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint8_t v = kAll ? 1 : 0;
    for (uint32_t c = 0; c < in.n; ++c) v = kAll ? (v & a[c * width + l]) : (v | a[c * width + l]);
    r[l] = v;
  });
  return true;
}

// ---- OpSelect ----
// Per-component condition (vector bool) over elements of sizeof(T).
template <typename T>
bool SelectComponentwise(const Instr& in, Warp& w) {
  ApplyTernary<T, uint8_t, T, T>(w, in, [](uint8_t c, T x, T y) { return c ? x : y; });
  return true;
}
// Scalar condition picking a whole value: r, a=cond, b, c, aux = RegLayout.
bool SelectWhole(const Instr& in, Warp& w) {
  const RegLayout& layout = w.program->reg_layouts[in.aux];
  const uint8_t* cond = w.Reg<uint8_t>(in.a);
  LaneMask take_b = 0;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    if (cond[l]) take_b |= LaneMask{1} << l;
  });
  CopyValue(w, in.r, in.b, layout, take_b);
  CopyValue(w, in.r, in.c, layout, w.active & ~take_b);
  return true;
}

// ---- Vector and matrix products (float element T) ----
// r = a * scalar b.  n: components of a.
template <typename T>
bool VectorTimesScalar(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const T* s = w.Reg<T>(in.b);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t c = 0; c < in.n; ++c) r[c * width + l] = static_cast<T>(a[c * width + l] * s[l]);
  });
  return true;
}
// Dot product: r scalar, a, b vectors of n components. Multiply-adds are not fused.
template <typename T>
bool Dot(const Instr& in, Warp& w) {
  T* __restrict r = w.Reg<T>(in.r);
  const T* __restrict a = w.Reg<T>(in.a);
  const T* __restrict b = w.Reg<T>(in.b);
  const uint32_t width = w.width, n = in.n;
  if (w.AllActive()) {  // components outer, lanes inner: the same sums, vectorized over lanes
    for (uint32_t l = 0; l < width; ++l) r[l] = static_cast<T>(a[l] * b[l]);
    for (uint32_t c = 1; c < n; ++c) {
      for (uint32_t l = 0; l < width; ++l) r[l] = static_cast<T>(r[l] + static_cast<T>(a[c * width + l] * b[c * width + l]));
    }
    return true;
  }
  simt::ForEachLane(w.active, [&](uint32_t l) {
    T sum = static_cast<T>(a[l] * b[l]);
    for (uint32_t c = 1; c < in.n; ++c) sum = static_cast<T>(sum + static_cast<T>(a[c * width + l] * b[c * width + l]));
    r[l] = sum;
  });
  return true;
}
// Matrix (cols x rows, column-major registers) times vector: r[rows], a matrix, b vector[cols].
// n = columns, c = rows.
template <typename T>
bool MatrixTimesVector(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* m = w.Reg<T>(in.a);
  const T* v = w.Reg<T>(in.b);
  const uint32_t width = w.width, cols = in.n, rows = in.c;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t i = 0; i < rows; ++i) {
      T sum = static_cast<T>(m[i * width + l] * v[l]);
      for (uint32_t j = 1; j < cols; ++j) sum = static_cast<T>(sum + static_cast<T>(m[(j * rows + i) * width + l] * v[j * width + l]));
      r[i * width + l] = sum;
    }
  });
  return true;
}
// Vector[rows] times matrix (cols x rows): r[cols]. n = columns, c = rows.
template <typename T>
bool VectorTimesMatrix(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* v = w.Reg<T>(in.a);
  const T* m = w.Reg<T>(in.b);
  const uint32_t width = w.width, cols = in.n, rows = in.c;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t j = 0; j < cols; ++j) {
      T sum = static_cast<T>(v[l] * m[(j * rows) * width + l]);
      for (uint32_t i = 1; i < rows; ++i) sum = static_cast<T>(sum + static_cast<T>(v[i * width + l] * m[(j * rows + i) * width + l]));
      r[j * width + l] = sum;
    }
  });
  return true;
}
// A (k cols x rows) times B (cols x k rows): r (cols x rows). aux packs rows | k << 8 | cols << 16.
template <typename T>
bool MatrixTimesMatrix(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t width = w.width, rows = in.aux & 0xff, k = (in.aux >> 8) & 0xff, cols = in.aux >> 16;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t j = 0; j < cols; ++j) {
      for (uint32_t i = 0; i < rows; ++i) {
        T sum = static_cast<T>(a[i * width + l] * b[(j * k) * width + l]);
        for (uint32_t p = 1; p < k; ++p) sum = static_cast<T>(sum + static_cast<T>(a[(p * rows + i) * width + l] * b[(j * k + p) * width + l]));
        r[(j * rows + i) * width + l] = sum;
      }
    }
  });
  return true;
}
// Outer product: column vector a[rows] times row vector b[cols]: r (cols x rows).
template <typename T>
bool OuterProduct(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t width = w.width, cols = in.n, rows = in.c;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t j = 0; j < cols; ++j)
      for (uint32_t i = 0; i < rows; ++i) r[(j * rows + i) * width + l] = static_cast<T>(a[i * width + l] * b[j * width + l]);
  });
  return true;
}
// Transpose: a (cols x rows) -> r (rows x cols). n = cols, c = rows; T any leaf type.
template <typename T>
bool Transpose(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width, cols = in.n, rows = in.c;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t j = 0; j < cols; ++j)
      for (uint32_t i = 0; i < rows; ++i) r[(i * cols + j) * width + l] = a[(j * rows + i) * width + l];
  });
  return true;
}

// ---- Bit fields and extended arithmetic ----
template <typename T>
bool BitFieldInsert(const Instr& in, Warp& w) {
  // r, a = base, b = insert, c = offset register, aux = count register (scalars, 32-bit).
  T* r = w.Reg<T>(in.r);
  const T* base = w.Reg<T>(in.a);
  const T* ins = w.Reg<T>(in.b);
  const uint32_t* off = w.Reg<uint32_t>(in.c);
  const uint32_t* cnt = w.Reg<uint32_t>(in.aux);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t k = 0; k < in.n; ++k) {
      const uint32_t i = k * width + l;
      r[i] = simt::BitFieldInsert<T>(base[i], ins[i], off[l], cnt[l]);
    }
  });
  return true;
}
template <typename T, bool kSigned>
bool BitFieldExtract(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* base = w.Reg<T>(in.a);
  const uint32_t* off = w.Reg<uint32_t>(in.b);
  const uint32_t* cnt = w.Reg<uint32_t>(in.c);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t k = 0; k < in.n; ++k) {
      const uint32_t i = k * width + l;
      r[i] = simt::BitFieldExtract<T, kSigned>(base[i], off[l], cnt[l]);
    }
  });
  return true;
}
// Two-member struct results: {low/sum, high/carry}, each n components.
template <typename T, int kKind>
bool ExtendedOp(const Instr& in, Warp& w) {
  T* r0 = w.Reg<T>(in.r);
  T* r1 = w.Reg<T>(in.r + in.n * w.width * sizeof(T));
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t k = 0; k < in.n; ++k) {
      const uint32_t i = k * width + l;
      const simt::WidePair<T> v = kKind == 0   ? simt::AddCarry(a[i], b[i])
                                  : kKind == 1 ? simt::SubBorrow(a[i], b[i])
                                               : simt::MulExtended(a[i], b[i]);  // T's signedness
      r0[i] = v.low;
      r1[i] = v.high;
    }
  });
  return true;
}

template <typename T> struct SelectComponentwiseOf { static constexpr Handler value = SelectComponentwise<T>; };
template <typename T> struct TransposeOf { static constexpr Handler value = Transpose<T>; };

template <typename T> struct VectorTimesScalarOf { static constexpr Handler value = VectorTimesScalar<T>; };
template <typename T> struct DotOf { static constexpr Handler value = Dot<T>; };
template <typename T> struct MatrixTimesVectorOf { static constexpr Handler value = MatrixTimesVector<T>; };
template <typename T> struct VectorTimesMatrixOf { static constexpr Handler value = VectorTimesMatrix<T>; };
template <typename T> struct MatrixTimesMatrixOf { static constexpr Handler value = MatrixTimesMatrix<T>; };
template <typename T> struct OuterProductOf { static constexpr Handler value = OuterProduct<T>; };

template <typename T> struct BitFieldInsertOf { static constexpr Handler value = BitFieldInsert<T>; };
template <typename T> struct UExtractOf { static constexpr Handler value = BitFieldExtract<T, false>; };
template <typename T> struct SExtractOf { static constexpr Handler value = BitFieldExtract<T, true>; };
template <typename T> struct AddCarryOf { static constexpr Handler value = ExtendedOp<T, 0>; };
template <typename T> struct SubBorrowOf { static constexpr Handler value = ExtendedOp<T, 1>; };
template <typename T> struct UMulExtOf { static constexpr Handler value = ExtendedOp<T, 2>; };
template <typename T> struct SMulExtOf { static constexpr Handler value = ExtendedOp<std::make_signed_t<T>, 2>; };

// ---- Superinstructions (simt/superinstruction.h), at the default warp width ----
template <typename Op>
using OperandOf = std::conditional_t<Op::kDomain == ops::Domain::kUint, uint32_t,
                  std::conditional_t<Op::kDomain == ops::Domain::kSint, int32_t,
                  std::conditional_t<Op::kDomain == ops::Domain::kFloat, float, uint8_t>>>;

// A comparison (or logical operation) on 32-bit operands or bools whose result a conditional
// branch reads next: the common end of a block (loop tests, if conditions).
template <typename Op>
void AddCompareBranch(std::vector<FusedPair>& pairs) {
  if constexpr (Op::kBoolResult && Op::kArity == 2) {
    constexpr Handler compare = BinaryOp<OperandOf<Op>, Op, 32>;
    pairs.push_back({compare, simt::handlers::BranchConditional, simt::Fused<compare, simt::handlers::BranchConditional>, 0});
  }
}

// Two elementwise operations of one 32-bit type in a row (address and loop arithmetic,
// multiply-add chains of precise code, where each stays rounded on its own).
template <typename Op1, typename Op2>
void AddChain(std::vector<FusedPair>& pairs) {
  static_assert(std::is_same_v<OperandOf<Op1>, OperandOf<Op2>>);
  constexpr Handler first = BinaryOp<OperandOf<Op1>, Op1, 32>, second = BinaryOp<OperandOf<Op2>, Op2, 32>;
  pairs.push_back({first, second, simt::Fused<first, second>, 1});
}

template <typename... Ops>
void AddChains(std::vector<FusedPair>& pairs) {
  (AddChain<Ops, ops::FAdd>(pairs), ...);
  (AddChain<Ops, ops::FSub>(pairs), ...);
  (AddChain<Ops, ops::FMul>(pairs), ...);
}

template <typename... Ops>
void AddIntegerChains(std::vector<FusedPair>& pairs) {
  (AddChain<Ops, ops::IAdd>(pairs), ...);
  (AddChain<Ops, ops::IMul>(pairs), ...);
}

}  // namespace

const std::vector<FusedPair>& ArithmeticSuperinstructions() {
  static const std::vector<FusedPair> pairs = [] {
    std::vector<FusedPair> v;
#define VKSIM_ADD(name, domain, arity, is_bool, properties, expr) AddCompareBranch<ops::name>(v);
    VKSIM_ELEMENTWISE_OPS(VKSIM_ADD)
#undef VKSIM_ADD
    AddChains<ops::FAdd, ops::FSub, ops::FMul>(v);
    AddIntegerChains<ops::IAdd, ops::IMul>(v);
    return v;
  }();
  return pairs;
}

bool ReadsOperandsBeforeWritingResult(uint32_t opcode) {
  switch (static_cast<spv::Op>(opcode)) {
#define VKSIM_CASE(name, domain, arity, is_bool, properties, expr) case spv::Op::Op##name:
    VKSIM_ELEMENTWISE_OPS(VKSIM_CASE)
#undef VKSIM_CASE
    // ShiftOp and ConvertOp: ApplyBinary and ApplyUnary too.
    case spv::Op::OpShiftLeftLogical: case spv::Op::OpShiftRightLogical: case spv::Op::OpShiftRightArithmetic:
    case spv::Op::OpConvertFToU: case spv::Op::OpConvertFToS: case spv::Op::OpConvertSToF:
    case spv::Op::OpConvertUToF: case spv::Op::OpUConvert: case spv::Op::OpSConvert: case spv::Op::OpFConvert:
      return true;
    default:
      return false;
  }
}

bool SelectArithmetic(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const TypeTable& types = b.types();
  const auto op = static_cast<spv::Op>(inst.opcode());
  auto emit = [&](Handler h, uint32_t n) -> Instr* {
    if (h == nullptr) {
      b.Unsupported(inst, "for " + types.Describe(inst.word(1)));
      return nullptr;
    }
    Instr& in = b.Emit(h, inst);
    in.r = b.Reg(inst.word(2));
    in.a = b.Reg(inst.word(3));
    if (inst.in.count > 4) in.b = b.Reg(inst.word(4));
    if (inst.in.count > 5) in.c = b.Reg(inst.word(5));
    in.n = n;
    return &in;
  };
  // Rows of the operation table.
  switch (op) {
#define VKSIM_CASE(name, domain, arity, is_bool, properties, expr)                                  \
  case spv::Op::Op##name: {                                                                         \
    const uint32_t operand_type = b.ValueType(inst.word(3));                                        \
    const Type& scalar = types.Scalar(operand_type);                                                \
    const uint32_t width = scalar.cls == TypeClass::kBool ? 8 : scalar.width;                       \
    return emit(PickHandler<ops::name>(width, b.width()), types.Components(operand_type)) != nullptr;          \
  }
    VKSIM_ELEMENTWISE_OPS(VKSIM_CASE)
#undef VKSIM_CASE
    default: break;
  }
  const uint32_t result_type = inst.word(1);
  switch (op) {
    case spv::Op::OpShiftLeftLogical:
    case spv::Op::OpShiftRightLogical:
    case spv::Op::OpShiftRightArithmetic: {
      const uint32_t width = types.Scalar(b.ValueType(inst.word(3))).width;
      const uint32_t shift_width = types.Scalar(b.ValueType(inst.word(4))).width;
      const uint32_t n = types.Components(result_type);
      if (op == spv::Op::OpShiftLeftLogical) return emit(PickShift<0>(width, shift_width), n) != nullptr;
      if (op == spv::Op::OpShiftRightLogical) return emit(PickShift<1>(width, shift_width), n) != nullptr;
      return emit(PickShift<2>(width, shift_width), n) != nullptr;
    }
    case spv::Op::OpConvertFToU: case spv::Op::OpConvertFToS: case spv::Op::OpConvertSToF:
    case spv::Op::OpConvertUToF: case spv::Op::OpUConvert: case spv::Op::OpSConvert:
    case spv::Op::OpFConvert: case spv::Op::OpSatConvertSToU: case spv::Op::OpSatConvertUToS: {
      const Type& from = types.Scalar(b.ValueType(inst.word(3)));
      const Type& to = types.Scalar(result_type);
      // The opcode, not the declared signedness, says how integers are read and written.
      bool from_signed = op == spv::Op::OpConvertSToF || op == spv::Op::OpSConvert || op == spv::Op::OpSatConvertSToU;
      bool to_signed = op == spv::Op::OpConvertFToS || op == spv::Op::OpSConvert || op == spv::Op::OpSatConvertUToS;
      if (op == spv::Op::OpSatConvertSToU || op == spv::Op::OpSatConvertUToS) {
        return b.Unsupported(inst);  // kernel-only saturating conversions
      }
      return emit(PickConvert(from.cls, from_signed, from.width, to.cls, to_signed, to.width),
                  types.Components(result_type)) != nullptr;
    }
    case spv::Op::OpAny:
      return emit(BoolReduce<false>, types.Components(b.ValueType(inst.word(3)))) != nullptr;
    case spv::Op::OpAll:
      return emit(BoolReduce<true>, types.Components(b.ValueType(inst.word(3)))) != nullptr;
    case spv::Op::OpQuantizeToF16:
      return emit(QuantizeToF16, types.Components(result_type)) != nullptr;
    case spv::Op::OpBitcast: {
      const Type& from = types.Get(b.ValueType(inst.word(3)));
      const Type& to = types.Get(result_type);
      if (from.cls == TypeClass::kPointer || to.cls == TypeClass::kPointer) {
        return EmitPointerBitcast(b, inst);
      }
      Instr* in = emit(BitcastOp, from.regs.lane_bytes());
      if (in == nullptr) return false;
      in->b = from.regs.leaf_sizes[0];
      in->c = to.regs.leaf_sizes[0];
      in->n = from.regs.lane_bytes();
      return true;
    }
    case spv::Op::OpSelect: {
      const Type& cond = types.Get(b.ValueType(inst.word(3)));
      const Type& rt = types.Get(result_type);
      if (cond.cls == TypeClass::kVector || (cond.cls == TypeClass::kBool && (rt.cls != TypeClass::kVector && rt.cls != TypeClass::kStruct && rt.cls != TypeClass::kArray && rt.cls != TypeClass::kMatrix))) {
        return emit(ByLeafSize<SelectComponentwiseOf>(rt.regs.leaf_sizes[0]), types.Components(result_type)) != nullptr;
      }
      Instr* in = emit(SelectWhole, 1);
      if (in == nullptr) return false;
      in->aux = b.RegLayoutIndex(result_type);
      return true;
    }
    case spv::Op::OpVectorTimesScalar:
      return emit(ByFloatWidth<VectorTimesScalarOf>(types.Scalar(result_type).width), types.Components(result_type)) != nullptr;
    case spv::Op::OpMatrixTimesScalar: {
      const Type& m = types.Get(result_type);
      return emit(ByFloatWidth<VectorTimesScalarOf>(types.Scalar(result_type).width), m.count * types.Get(m.element).count) != nullptr;
    }
    case spv::Op::OpDot:
      return emit(ByFloatWidth<DotOf>(types.Scalar(result_type).width), types.Components(b.ValueType(inst.word(3)))) != nullptr;
    case spv::Op::OpMatrixTimesVector: {
      const Type& m = types.Get(b.ValueType(inst.word(3)));
      Instr* in = emit(ByFloatWidth<MatrixTimesVectorOf>(types.Scalar(result_type).width), m.count);
      if (in) in->c = types.Get(m.element).count;
      return in != nullptr;
    }
    case spv::Op::OpVectorTimesMatrix: {
      const Type& m = types.Get(b.ValueType(inst.word(4)));
      Instr* in = emit(ByFloatWidth<VectorTimesMatrixOf>(types.Scalar(result_type).width), m.count);
      if (in) in->c = types.Get(m.element).count;
      return in != nullptr;
    }
    case spv::Op::OpMatrixTimesMatrix: {
      const Type& lhs = types.Get(b.ValueType(inst.word(3)));
      const Type& rhs = types.Get(b.ValueType(inst.word(4)));
      Instr* in = emit(ByFloatWidth<MatrixTimesMatrixOf>(types.Scalar(result_type).width), 1);
      if (in) in->aux = types.Get(lhs.element).count | (lhs.count << 8) | (rhs.count << 16);
      return in != nullptr;
    }
    case spv::Op::OpOuterProduct: {
      const Type& m = types.Get(result_type);
      Instr* in = emit(ByFloatWidth<OuterProductOf>(types.Scalar(result_type).width), m.count);
      if (in) in->c = types.Get(m.element).count;
      return in != nullptr;
    }
    case spv::Op::OpTranspose: {
      const Type& m = types.Get(b.ValueType(inst.word(3)));
      Instr* in = emit(ByLeafSize<TransposeOf>(types.Scalar(result_type).width / 8), m.count);
      if (in) in->c = types.Get(m.element).count;
      return in != nullptr;
    }
    case spv::Op::OpBitFieldInsert: {
      if (types.Scalar(b.ValueType(inst.word(5))).width != 32 || types.Scalar(b.ValueType(inst.word(6))).width != 32) {
        return b.Unsupported(inst, "with non-32-bit offset/count");
      }
      Instr* in = emit(ByUintWidth<BitFieldInsertOf>(types.Scalar(result_type).width), types.Components(result_type));
      if (in) in->aux = b.Reg(inst.word(6));
      return in != nullptr;
    }
    case spv::Op::OpBitFieldSExtract:
    case spv::Op::OpBitFieldUExtract: {
      if (types.Scalar(b.ValueType(inst.word(4))).width != 32 || types.Scalar(b.ValueType(inst.word(5))).width != 32) {
        return b.Unsupported(inst, "with non-32-bit offset/count");
      }
      const uint32_t width = types.Scalar(result_type).width;
      return emit(op == spv::Op::OpBitFieldSExtract ? ByUintWidth<SExtractOf>(width) : ByUintWidth<UExtractOf>(width),
                  types.Components(result_type)) != nullptr;
    }
    case spv::Op::OpIAddCarry: case spv::Op::OpISubBorrow: case spv::Op::OpUMulExtended:
    case spv::Op::OpSMulExtended: {
      const uint32_t member = types.Get(result_type).members[0];
      const uint32_t width = types.Scalar(member).width;
      Handler h = op == spv::Op::OpIAddCarry    ? ByUintWidth<AddCarryOf>(width)
                  : op == spv::Op::OpISubBorrow ? ByUintWidth<SubBorrowOf>(width)
                  : op == spv::Op::OpUMulExtended ? ByUintWidth<UMulExtOf>(width)
                                                  : ByUintWidth<SMulExtOf>(width);
      return emit(h, types.Components(member)) != nullptr;
    }
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
