// 16-bit floats on the PTX path (translator.h says where a half lives). PTX ISA 9.7.4 gives
// halves add, sub, mul, fma, neg, abs, min, max (all .rn, correctly rounded) and setp/cvt
// (9.7.5, 9.7.9.21) but no div, sqrt or transcendental function: as nvcc does for CUDA's
// __half, those run in 32-bit float and the result is rounded to half once (cvt.rn.f16.f32).
// For div that is still correctly rounded (a 24-bit quotient rounded again to 11 bits is the
// correctly rounded 11-bit quotient, since 24 >= 2 * 11 + 2); the GLSL.std.450 functions keep
// their 32-bit error, far inside the Vulkan spec's bounds for half. Widening uses types the
// translator makes itself (ids from kFirstSyntheticId), so the f32 code paths run unchanged.
#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

uint32_t Translator::ResultType(uint32_t id) const {
  if (auto it = synthetic_result_types_.find(id); it != synthetic_result_types_.end()) return it->second;
  return module_.result_types.at(id);
}

bool Translator::IsHalf(uint32_t scalar_type) const {
  const SpirvType& t = Type(scalar_type);
  return t.kind == SpirvType::Kind::kFloat && t.width == 16;
}

bool Translator::ContainsHalf(uint32_t type) const {
  const SpirvType& t = Type(type);
  switch (t.kind) {
    case SpirvType::Kind::kFloat: return t.width == 16;
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix:
    case SpirvType::Kind::kArray: return ContainsHalf(t.element);
    case SpirvType::Kind::kStruct:
      for (uint32_t m : t.members) {
        if (ContainsHalf(m)) return true;
      }
      return false;
    default: return false;
  }
}

uint32_t Translator::WideType(uint32_t type) {
  if (!ContainsHalf(type)) return type;
  if (auto it = wide_types_.find(type); it != wide_types_.end()) return it->second;
  SpirvType wide = Type(type);
  switch (wide.kind) {
    case SpirvType::Kind::kFloat: wide.width = 32; break;
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix:
    case SpirvType::Kind::kArray: wide.element = WideType(wide.element); break;
    case SpirvType::Kind::kStruct:
      for (uint32_t& m : wide.members) m = WideType(m);
      break;
    default: break;
  }
  const uint32_t id = next_synthetic_id_++;
  synthetic_types_[id] = wide;
  wide_types_[type] = id;
  return id;
}

std::vector<std::string> Translator::ConvertFloats(const std::vector<std::string>& regs, uint32_t from_type,
                                                   uint32_t to_type) {
  const std::vector<uint32_t> from = ScalarTypes(from_type), to = ScalarTypes(to_type);
  std::vector<std::string> out;
  for (size_t i = 0; i < regs.size(); ++i) {
    const SpirvType& f = Type(from.at(i));
    const SpirvType& t = Type(to.at(i));
    if (f.kind != SpirvType::Kind::kFloat || t.kind != SpirvType::Kind::kFloat || f.width == t.width) {
      out.push_back(regs[i]);
      continue;
    }
    const std::string types = FloatType(to[i]) + FloatType(from[i]);
    out.push_back(Op1(ClassOf(to[i]), std::string("cvt") + (t.width < f.width ? ".rn" : "") + types, regs[i]));
  }
  return out;
}

void Translator::TranslateWidened(const SpirvInstruction& inst, size_t first_operand,
                                  void (Translator::*translate)(const SpirvInstruction&)) {
  SpirvInstruction wide = inst;
  wide.type_id = WideType(inst.type_id);
  wide.result_id = next_synthetic_id_++;
  synthetic_result_types_[wide.result_id] = wide.type_id;
  for (size_t i = first_operand; i < inst.OperandCount(); ++i) {
    const uint32_t id = inst.Operand(i);
    const uint32_t type = ResultType(id);
    if (!ContainsHalf(type)) continue;  // pointers, integers, 32/64-bit floats stay as they are
    const uint32_t wide_type = WideType(type);
    Value v;
    v.scalars = ConvertFloats(Get(id).scalars, type, wide_type);
    const uint32_t wide_id = next_synthetic_id_++;
    synthetic_result_types_[wide_id] = wide_type;
    Set(wide_id, std::move(v));
    wide.words[wide.first_operand + i] = wide_id;
  }
  synthesized_.push_back(std::move(wide));
  const SpirvInstruction& widened = synthesized_.back();
  (this->*translate)(widened);
  current_ = &inst;
  Value result;
  result.scalars = ConvertFloats(Get(widened.result_id).scalars, widened.type_id, inst.type_id);
  Set(inst.result_id, std::move(result));
}

std::string Translator::ThroughFloat(uint32_t half_type, const std::vector<std::string>& operands,
                                     const std::function<std::string(uint32_t, const std::vector<std::string>&)>& fn) {
  const uint32_t f32 = WideType(half_type);
  std::vector<std::string> wide;
  for (const std::string& reg : operands) wide.push_back(Op1(RegClass::kF32, "cvt.f32.f16", reg));
  return Op1(RegClass::kB16, "cvt.rn.f16.f32", fn(f32, wide));
}

// OpQuantizeToF16 (SPIR-V 3.42.11): round to half; results too small for a normal half become a
// zero of the input's sign (the rule simt/scalar_semantics.h gives the SPIR-V path), infinities
// and NaN stay.
std::string Translator::QuantizeToF16(const std::string& f32_reg) {
  const std::string rounded = Op1(RegClass::kF32, "cvt.f32.f16", Op1(RegClass::kB16, "cvt.rn.f16.f32", f32_reg));
  const std::string magnitude = Op1(RegClass::kF32, "abs.f32", rounded);
  const std::string tiny = Op2(RegClass::kPred, "setp.lt.f32", magnitude, "0f38800000");  // 2^-14
  const std::string sign = Op2(RegClass::kB32, "and.b32", Op1(RegClass::kB32, "mov.b32", f32_reg), "0x80000000");
  return Select(RegClass::kF32, tiny, Op1(RegClass::kF32, "mov.b32", sign), rounded);
}

std::string Translator::HalfBits(const std::string& half_reg) { return Op1(RegClass::kB32, "cvt.u32.u16", half_reg); }

std::string Translator::HalfFromBits(const std::string& b32_reg) { return Op1(RegClass::kB16, "cvt.u16.u32", b32_reg); }

}  // namespace vksim::spirv_to_ptx
