// FoldSpecConstants (see spec_constants.h). One pass over the types-and-constants section in
// module order: every constant's value is kept as its scalar leaves (bit patterns, in the
// order the decoder's register layout uses: vector components, matrix columns, array
// elements, struct members), each OpSpecConstantOp is evaluated from its operands' leaves,
// and each folded instruction is replaced where it stands by plain constants (fresh ids for
// the parts of a composite), so later definitions can use it. OpUndef operands and members
// fold as zero, one of the values an undefined value may take.
#include "spirv_exec/spec_constants.h"

#include <bit>
#include <cstring>
#include <type_traits>
#include <unordered_map>

#include <spirv/unified1/spirv.hpp11>

#include "simt/op_table.h"
#include "spirv_exec/grammar_tables.h"

namespace vksim::spirv_exec {
namespace {

namespace ops = simt::ops;

struct TypeInfo {
  spv::Op op = spv::Op::OpNop;
  uint32_t width = 0;  // int, float
  bool is_signed = false;
  std::vector<uint32_t> parts;  // vector/matrix/array: one element type id; struct: members
  uint32_t count = 0;           // vector components, matrix columns, array length
  uint64_t leaves = 0;          // scalars in a value
};

struct Value {
  uint32_t type = 0;
  std::vector<uint64_t> leaves;
};

uint64_t Mask(uint32_t width) { return width >= 64 ? ~uint64_t{0} : (uint64_t{1} << width) - 1; }

int64_t SignExtend(uint64_t bits, uint32_t width) {
  if (width >= 64) return static_cast<int64_t>(bits);
  const uint32_t shift = 64 - width;
  return static_cast<int64_t>(bits << shift) >> shift;
}

// The C++ type a row of the operation table runs on, for a domain and width.
template <ops::Domain kDomain, uint32_t kWidth>
auto DomainType() {
  if constexpr (kDomain == ops::Domain::kFloat) {
    if constexpr (kWidth == 16) return _Float16{};
    else if constexpr (kWidth == 32) return float{};
    else return double{};
  } else if constexpr (kDomain == ops::Domain::kSint) {
    if constexpr (kWidth == 8) return int8_t{};
    else if constexpr (kWidth == 16) return int16_t{};
    else if constexpr (kWidth == 32) return int32_t{};
    else return int64_t{};
  } else if constexpr (kDomain == ops::Domain::kBool) {
    return uint8_t{};
  } else {
    if constexpr (kWidth == 8) return uint8_t{};
    else if constexpr (kWidth == 16) return uint16_t{};
    else if constexpr (kWidth == 32) return uint32_t{};
    else return uint64_t{};
  }
}

template <typename T>
T FromBits(uint64_t bits) {
  T v;
  std::memcpy(&v, &bits, sizeof(T));  // little-endian: the low bytes
  return v;
}
template <typename T>
uint64_t ToBits(T v) {
  uint64_t bits = 0;
  std::memcpy(&bits, &v, sizeof(T));
  return bits;
}

// One row of simt/op_table.h on scalar bit patterns; false for a width the domain has no type for.
template <typename Op, uint32_t kWidth>
uint64_t EvalAt(uint64_t a, uint64_t b) {
  using T = decltype(DomainType<Op::kDomain, kWidth>());
  return ToBits(Op::template Eval<T>(FromBits<T>(a), FromBits<T>(b)));
}
template <typename Op>
bool EvalRow(uint32_t width, uint64_t a, uint64_t b, uint64_t& out) {
  if constexpr (Op::kDomain == ops::Domain::kBool) {
    out = EvalAt<Op, 8>(a, b) & 1u;
    return true;
  } else {
    switch (width) {
      case 8: if constexpr (Op::kDomain == ops::Domain::kFloat) return false; else { out = EvalAt<Op, 8>(a, b); return true; }
      case 16: out = EvalAt<Op, 16>(a, b); return true;
      case 32: out = EvalAt<Op, 32>(a, b); return true;
      case 64: out = EvalAt<Op, 64>(a, b); return true;
      default: return false;
    }
  }
}

template <typename T>
uint64_t Shift(spv::Op op, uint64_t a, uint64_t s) {
  const T base = FromBits<T>(a);
  switch (op) {
    case spv::Op::OpShiftLeftLogical: return ToBits(simt::ShiftLeft(base, s));
    case spv::Op::OpShiftRightLogical: return ToBits(simt::ShiftRightLogical(base, s));
    default: return ToBits(simt::ShiftRightArithmetic(base, s));
  }
}

double FloatFromBits(uint64_t bits, uint32_t width) {
  switch (width) {
    case 16: return static_cast<double>(FromBits<_Float16>(bits));
    case 32: return static_cast<double>(FromBits<float>(bits));
    default: return FromBits<double>(bits);
  }
}
// A float converted to another width rounds once, to nearest even (the interpreter's FConvert
// casts the same way; a narrowing from double to half goes through no intermediate float).
uint64_t FConvertBits(uint64_t bits, uint32_t from, uint32_t to) {
  if (from == 64 && to == 16) return ToBits(static_cast<_Float16>(FromBits<double>(bits)));
  const double v = FloatFromBits(bits, from);
  switch (to) {
    case 16: return from == 32 ? ToBits(static_cast<_Float16>(FromBits<float>(bits))) : ToBits(static_cast<_Float16>(v));
    case 32: return ToBits(static_cast<float>(v));
    default: return ToBits(v);
  }
}

class Folder {
 public:
  explicit Folder(std::vector<uint32_t>& words) : words_(words) {}

  std::string Run() {
    if (words_.size() < 5) return {};
    bound_ = words_[3];
    std::vector<uint32_t> out(words_.begin(), words_.begin() + 5);
    out.reserve(words_.size());
    for (size_t pos = 5; pos < words_.size();) {
      const uint32_t count = words_[pos] >> 16;
      if (count == 0 || pos + count > words_.size()) return {};  // the parser reports it
      const std::vector<uint32_t> inst(words_.begin() + static_cast<std::ptrdiff_t>(pos),
                                       words_.begin() + static_cast<std::ptrdiff_t>(pos + count));
      pos += count;
      const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
      if (op == spv::Op::OpFunction) {  // types and constants come before any function
        out.insert(out.end(), inst.begin(), inst.end());
        out.insert(out.end(), words_.begin() + static_cast<std::ptrdiff_t>(pos), words_.end());
        break;
      }
      if (std::string error = Visit(inst, out); !error.empty()) return error;
    }
    out[3] = bound_;
    words_ = std::move(out);
    return {};
  }

 private:
  std::string Visit(const std::vector<uint32_t>& inst, std::vector<uint32_t>& out) {
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    switch (op) {
      case spv::Op::OpTypeBool: case spv::Op::OpTypeInt: case spv::Op::OpTypeFloat:
      case spv::Op::OpTypeVector: case spv::Op::OpTypeMatrix: case spv::Op::OpTypeArray:
      case spv::Op::OpTypeStruct:
        RecordType(inst);
        break;
      case spv::Op::OpConstant: case spv::Op::OpConstantTrue: case spv::Op::OpConstantFalse:
      case spv::Op::OpConstantNull: case spv::Op::OpUndef: case spv::Op::OpConstantComposite:
        RecordConstant(inst);
        break;
      case spv::Op::OpSpecConstantComposite: {
        // Members are plain constants by now (or OpUndef, which folds as zero).
        Value v{inst[1], {}};
        for (size_t i = 3; i < inst.size(); ++i) {
          auto it = values_.find(inst[i]);
          if (it == values_.end()) return Describe(inst) + " has a member that is not a constant";
          v.leaves.insert(v.leaves.end(), it->second.leaves.begin(), it->second.leaves.end());
        }
        Emit(inst[2], v, out);
        return {};
      }
      case spv::Op::OpSpecConstantOp: {
        Value v{inst[1], {}};
        if (std::string error = Evaluate(inst, v); !error.empty()) return error;
        Emit(inst[2], v, out);
        return {};
      }
      default:
        break;
    }
    out.insert(out.end(), inst.begin(), inst.end());
    return {};
  }

  void RecordType(const std::vector<uint32_t>& inst) {
    TypeInfo t;
    t.op = static_cast<spv::Op>(inst[0] & 0xffffu);
    switch (t.op) {
      case spv::Op::OpTypeBool: t.leaves = 1; t.width = 1; break;
      case spv::Op::OpTypeInt: t.width = inst[2]; t.is_signed = inst[3] != 0; t.leaves = 1; break;
      case spv::Op::OpTypeFloat: t.width = inst[2]; t.leaves = 1; break;
      case spv::Op::OpTypeVector: case spv::Op::OpTypeMatrix:
        t.parts = {inst[2]};
        t.count = inst[3];
        t.leaves = types_[inst[2]].leaves * t.count;
        break;
      case spv::Op::OpTypeArray: {
        t.parts = {inst[2]};
        auto length = values_.find(inst[3]);
        t.count = length != values_.end() && !length->second.leaves.empty()
                      ? static_cast<uint32_t>(length->second.leaves[0]) : 0;
        t.leaves = types_[inst[2]].leaves * t.count;
        break;
      }
      default:  // struct
        for (size_t i = 2; i < inst.size(); ++i) {
          t.parts.push_back(inst[i]);
          t.leaves += types_[inst[i]].leaves;
        }
        break;
    }
    types_[inst[1]] = std::move(t);
  }

  void RecordConstant(const std::vector<uint32_t>& inst) {
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    auto type = types_.find(inst[1]);
    // Constants of types the folder does not model (pointers, samplers) are never operands.
    if (type == types_.end()) return;
    // Long arrays: no per-element value is kept; they cannot be spec-constant operands usefully.
    if (type->second.leaves > (uint64_t{1} << 16)) return;
    Value v{inst[1], {}};
    switch (op) {
      case spv::Op::OpConstant: {
        uint64_t bits = inst.size() > 3 ? inst[3] : 0;
        if (inst.size() > 4) bits |= uint64_t{inst[4]} << 32;
        v.leaves = {bits & Mask(type->second.width)};
        break;
      }
      case spv::Op::OpConstantTrue: v.leaves = {1}; break;
      case spv::Op::OpConstantFalse: v.leaves = {0}; break;
      case spv::Op::OpConstantComposite:
        for (size_t i = 3; i < inst.size(); ++i) {
          auto it = values_.find(inst[i]);
          if (it == values_.end()) return;
          v.leaves.insert(v.leaves.end(), it->second.leaves.begin(), it->second.leaves.end());
        }
        break;
      default:  // OpConstantNull, OpUndef
        v.leaves.assign(type->second.leaves, 0);
        break;
    }
    values_[inst[2]] = std::move(v);
  }

  std::string Describe(const std::vector<uint32_t>& inst) const {
    std::string s = "%" + std::to_string(inst.size() > 2 ? inst[2] : 0) + " = " +
                    grammar::OpcodeName(inst[0] & 0xffffu);
    if (static_cast<spv::Op>(inst[0] & 0xffffu) == spv::Op::OpSpecConstantOp && inst.size() > 3) {
      std::string name = grammar::OpcodeName(inst[3]);
      s += " " + (name.rfind("Op", 0) == 0 ? name.substr(2) : name);
    }
    return "specialization constant " + s;
  }

  const Value* Operand(uint32_t id) const {
    auto it = values_.find(id);
    return it == values_.end() ? nullptr : &it->second;
  }

  // The scalar type at the bottom of a scalar or vector type.
  const TypeInfo& ScalarOf(uint32_t type) const {
    const TypeInfo& t = types_.at(type);
    return t.op == spv::Op::OpTypeVector ? types_.at(t.parts[0]) : t;
  }

  // Leaf offset and type of member `index` of a composite of type `type`.
  bool Member(uint32_t type, uint32_t index, uint64_t& offset, uint32_t& member_type) const {
    const TypeInfo& t = types_.at(type);
    if (t.op == spv::Op::OpTypeStruct) {
      if (index >= t.parts.size()) return false;
      for (uint32_t m = 0; m < index; ++m) offset += types_.at(t.parts[m]).leaves;
      member_type = t.parts[index];
      return true;
    }
    if (t.op != spv::Op::OpTypeVector && t.op != spv::Op::OpTypeMatrix && t.op != spv::Op::OpTypeArray) return false;
    if (index >= t.count) return false;
    member_type = t.parts[0];
    offset += uint64_t{index} * types_.at(member_type).leaves;
    return true;
  }

  std::string Evaluate(const std::vector<uint32_t>& inst, Value& result) {
    if (inst.size() < 4) return Describe(inst) + " is malformed";
    const auto inner = static_cast<spv::Op>(inst[3]);
    auto result_type = types_.find(inst[1]);
    if (result_type == types_.end()) return Describe(inst) + " has a result type vksim cannot fold";
    std::vector<const Value*> args;
    auto need = [&](size_t first, size_t n) -> bool {
      if (inst.size() < first + n) return false;
      for (size_t i = first; i < first + n; ++i) {
        const Value* v = Operand(inst[i]);
        if (v == nullptr) return false;
        args.push_back(v);
      }
      return true;
    };
    const std::string not_constant = Describe(inst) + " has an operand that is not a constant";
    switch (inner) {
      case spv::Op::OpCompositeExtract: {
        if (!need(4, 1)) return not_constant;
        uint64_t offset = 0;
        uint32_t type = args[0]->type;
        for (size_t i = 5; i < inst.size(); ++i) {
          if (!Member(type, inst[i], offset, type)) {
            return Describe(inst) + " indexes past the end of its composite (index " + std::to_string(inst[i]) + ")";
          }
        }
        const uint64_t n = types_.at(type).leaves;
        result.leaves.assign(args[0]->leaves.begin() + static_cast<std::ptrdiff_t>(offset),
                             args[0]->leaves.begin() + static_cast<std::ptrdiff_t>(offset + n));
        return {};
      }
      case spv::Op::OpCompositeInsert: {
        if (!need(4, 2)) return not_constant;
        result.leaves = args[1]->leaves;
        uint64_t offset = 0;
        uint32_t type = args[1]->type;
        for (size_t i = 6; i < inst.size(); ++i) {
          if (!Member(type, inst[i], offset, type)) {
            return Describe(inst) + " indexes past the end of its composite (index " + std::to_string(inst[i]) + ")";
          }
        }
        std::copy(args[0]->leaves.begin(), args[0]->leaves.end(),
                  result.leaves.begin() + static_cast<std::ptrdiff_t>(offset));
        return {};
      }
      case spv::Op::OpVectorShuffle: {
        if (!need(4, 2)) return not_constant;
        const uint64_t first = args[0]->leaves.size();
        for (size_t i = 6; i < inst.size(); ++i) {
          const uint64_t c = inst[i];
          // 0xFFFFFFFF selects no component: an undefined value, folded as zero.
          if (c == 0xFFFFFFFFu) result.leaves.push_back(0);
          else if (c < first) result.leaves.push_back(args[0]->leaves[c]);
          else if (c - first < args[1]->leaves.size()) result.leaves.push_back(args[1]->leaves[c - first]);
          else return Describe(inst) + " selects component " + std::to_string(c) + " past both vectors";
        }
        return {};
      }
      case spv::Op::OpSelect: {
        if (!need(4, 3)) return not_constant;
        const std::vector<uint64_t>& cond = args[0]->leaves;
        const size_t n = args[1]->leaves.size();
        for (size_t i = 0; i < n; ++i) {
          const uint64_t c = cond.size() == 1 ? cond[0] : cond[i];
          result.leaves.push_back(c != 0 ? args[1]->leaves[i] : args[2]->leaves[i]);
        }
        return {};
      }
      case spv::Op::OpSConvert: case spv::Op::OpUConvert: case spv::Op::OpFConvert:
      case spv::Op::OpQuantizeToF16: {
        if (!need(4, 1)) return not_constant;
        const uint32_t from = ScalarOf(args[0]->type).width, to = ScalarOf(inst[1]).width;
        for (uint64_t a : args[0]->leaves) {
          uint64_t r = 0;
          if (inner == spv::Op::OpSConvert) r = static_cast<uint64_t>(SignExtend(a, from)) & Mask(to);
          else if (inner == spv::Op::OpUConvert) r = a & Mask(to);
          else if (inner == spv::Op::OpFConvert) r = FConvertBits(a, from, to);
          else r = ToBits(simt::QuantizeToF16(FromBits<float>(a)));
          result.leaves.push_back(r);
        }
        return {};
      }
      case spv::Op::OpShiftLeftLogical: case spv::Op::OpShiftRightLogical:
      case spv::Op::OpShiftRightArithmetic: {
        if (!need(4, 2)) return not_constant;
        const uint32_t width = ScalarOf(inst[1]).width;
        for (size_t i = 0; i < args[0]->leaves.size(); ++i) {
          const uint64_t a = args[0]->leaves[i], s = args[1]->leaves[i];
          uint64_t r = 0;
          switch (width) {
            case 8: r = Shift<uint8_t>(inner, a, s); break;
            case 16: r = Shift<uint16_t>(inner, a, s); break;
            case 32: r = Shift<uint32_t>(inner, a, s); break;
            default: r = Shift<uint64_t>(inner, a, s); break;
          }
          result.leaves.push_back(r);
        }
        return {};
      }
      default:
        break;
    }
    return EvaluateElementwise(inst, inner, result);
  }

  // The rows of the operation table that the specification allows in OpSpecConstantOp (for
  // shaders; the Kernel-only float arithmetic folds too, from the same rows).
  std::string EvaluateElementwise(const std::vector<uint32_t>& inst, spv::Op inner, Value& result) {
    int arity = 0;
    bool (*eval)(uint32_t, uint64_t, uint64_t, uint64_t&) = nullptr;
    switch (inner) {
#define VKSIM_SPEC_ROW(name, domain, arity_, is_bool, properties, expr) \
  case spv::Op::Op##name: arity = arity_; eval = EvalRow<ops::name>; break;
      VKSIM_ELEMENTWISE_OPS(VKSIM_SPEC_ROW)
#undef VKSIM_SPEC_ROW
      default:
        return Describe(inst) + ": vksim does not fold this OpSpecConstantOp opcode (the SPIR-V "
                                "specification does not allow it in shaders)";
    }
    if (inst.size() < 4 + static_cast<size_t>(arity)) return Describe(inst) + " is malformed";
    const Value* a = Operand(inst[4]);
    const Value* b = arity == 2 ? Operand(inst[5]) : a;
    if (a == nullptr || b == nullptr) return Describe(inst) + " has an operand that is not a constant";
    const uint32_t width = ScalarOf(a->type).width;
    for (size_t i = 0; i < a->leaves.size() && i < b->leaves.size(); ++i) {
      uint64_t r = 0;
      if (!eval(width, a->leaves[i], b->leaves[i], r)) {
        return Describe(inst) + " has " + std::to_string(width) + "-bit operands, which it cannot take";
      }
      result.leaves.push_back(r);
    }
    return {};
  }

  // Replaces the instruction defining `id` by constants with value `v`: a scalar becomes one
  // OpConstant (OpConstantTrue/False for bool); a composite an OpConstantComposite of fresh
  // constants for its parts.
  void Emit(uint32_t id, const Value& v, std::vector<uint32_t>& out) {
    size_t next = 0;
    EmitPart(id, v.type, v.leaves, next, out);
    values_[id] = v;
  }
  void EmitPart(uint32_t id, uint32_t type, const std::vector<uint64_t>& leaves, size_t& next,
                std::vector<uint32_t>& out) {
    const TypeInfo& t = types_.at(type);
    switch (t.op) {
      case spv::Op::OpTypeBool: {
        const bool value = leaves[next++] != 0;
        out.insert(out.end(), {(3u << 16) | static_cast<uint32_t>(value ? spv::Op::OpConstantTrue : spv::Op::OpConstantFalse),
                               type, id});
        return;
      }
      case spv::Op::OpTypeInt: case spv::Op::OpTypeFloat: {
        uint64_t bits = leaves[next++] & Mask(t.width);
        // Literals narrower than a word are sign-extended for signed integers (SPIR-V 2.2.1).
        if (t.op == spv::Op::OpTypeInt && t.is_signed && t.width < 32) {
          bits = static_cast<uint32_t>(SignExtend(bits, t.width));
        }
        if (t.width > 32) {
          out.insert(out.end(), {(5u << 16) | static_cast<uint32_t>(spv::Op::OpConstant), type, id,
                                 static_cast<uint32_t>(bits), static_cast<uint32_t>(bits >> 32)});
        } else {
          out.insert(out.end(), {(4u << 16) | static_cast<uint32_t>(spv::Op::OpConstant), type, id,
                                 static_cast<uint32_t>(bits)});
        }
        return;
      }
      default: {
        std::vector<uint32_t> members;
        const size_t n = t.op == spv::Op::OpTypeStruct ? t.parts.size() : t.count;
        for (size_t m = 0; m < n; ++m) {
          const uint32_t member_type = t.op == spv::Op::OpTypeStruct ? t.parts[m] : t.parts[0];
          const uint32_t member = bound_++;
          std::vector<uint64_t> part(leaves.begin() + static_cast<std::ptrdiff_t>(next),
                                     leaves.begin() + static_cast<std::ptrdiff_t>(next + types_.at(member_type).leaves));
          values_[member] = Value{member_type, part};
          EmitPart(member, member_type, leaves, next, out);
          members.push_back(member);
        }
        out.push_back(static_cast<uint32_t>((3 + members.size()) << 16) |
                      static_cast<uint32_t>(spv::Op::OpConstantComposite));
        out.push_back(type);
        out.push_back(id);
        out.insert(out.end(), members.begin(), members.end());
        return;
      }
    }
  }

  std::vector<uint32_t>& words_;
  uint32_t bound_ = 0;
  std::unordered_map<uint32_t, TypeInfo> types_;
  std::unordered_map<uint32_t, Value> values_;
};

}  // namespace

std::string FoldSpecConstants(std::vector<uint32_t>& words) { return Folder(words).Run(); }

}  // namespace vksim::spirv_exec
