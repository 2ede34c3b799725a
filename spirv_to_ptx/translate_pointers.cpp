// Pointers as values (SPIR-V's VariablePointers, VariablePointersStorageBuffer and
// PhysicalStorageBuffer64): a pointer the translator cannot follow statically - loaded from a
// variable, returned by a function, null, stepped by OpPtrAccessChain - is a .u64 register in
// its storage class's PTX space, with the layout facts its type gives (translator.h's Pointer).
// Storage buffers, uniform buffers and physical storage buffers are .global (explicit layout),
// Workgroup .shared, Function and Private .local (the translator's natural layout). A null
// pointer is 0 in .global, where the PTX executor's address 0 belongs to no buffer, and all ones
// in the windows of .shared and .local, which are past every variable: either way a load
// through it reads 0 and a store is dropped, vksim's robustness rule for null pointers (a GPU
// would fault; the cases that do it are vksim_only).
#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

Pointer Translator::PointerOfType(uint32_t pointer_type, const std::string& base) const {
  const SpirvType& t = Type(pointer_type);
  if (t.kind != SpirvType::Kind::kPointer) Refuse("a pointer value of a type that is not a pointer");
  Pointer p;
  p.base = base;
  p.pointee = t.element;
  switch (t.storage) {
    case spv::StorageClassStorageBuffer:
    case spv::StorageClassUniform:
    case spv::StorageClassPhysicalStorageBuffer:
      p.space = Space::kGlobal;
      p.explicit_layout = true;
      break;
    case spv::StorageClassWorkgroup: {
      const SpirvDecorations* d = module_.DecorationsOf(t.element);
      p.space = Space::kShared;
      p.explicit_layout = d != nullptr && d->Has(spv::DecorationBlock);
      break;
    }
    case spv::StorageClassFunction:
    case spv::StorageClassPrivate:
      p.space = Space::kLocal;
      break;
    default:
      Refuse("a pointer value in storage class " + std::to_string(t.storage));
  }
  return p;
}

Value Translator::NullPointer(uint32_t pointer_type) {
  Pointer p = PointerOfType(pointer_type, "");
  p.base = ConstantRegOf64(p.space == Space::kGlobal ? 0 : ~uint64_t{0});
  Value v;
  v.pointer = p;
  return v;
}

std::string Translator::ConstantRegOf64(uint64_t bits) {
  const std::string key = "u64:" + std::to_string(bits);
  auto it = constant_regs_.find(key);
  if (it != constant_regs_.end()) return it->second;
  std::string* saved = out_;
  out_ = &prologue_;
  const std::string reg = Mov(RegClass::kB64, std::to_string(bits));
  out_ = saved;
  constant_regs_[key] = reg;
  return reg;
}

std::vector<std::string> Translator::StoredScalars(const Value& value) {
  if (value.pointer) return {Materialize(*value.pointer)};
  return value.scalars;
}

// Bytes between consecutive pointees for OpPtrAccessChain's Element and OpPtrDiff: the pointer
// type's ArrayStride where it has one (explicitly laid out memory), else the pointee's size in
// the translator's natural layout.
uint64_t Translator::ElementStride(uint32_t pointer_type, const Pointer& p) const {
  if (const SpirvDecorations* d = module_.DecorationsOf(pointer_type)) {
    if (auto stride = d->Get(spv::DecorationArrayStride)) return *stride;
  }
  if (p.explicit_layout) Refuse("OpPtrAccessChain on a pointer type without an ArrayStride");
  const Layout l = NaturalLayout(p.pointee);
  return (l.size + l.alignment - 1) / l.alignment * l.alignment;
}

Pointer Translator::StepElements(const SpirvInstruction& inst, const Pointer& p, uint32_t element_id) {
  const uint64_t stride = ElementStride(ResultType(inst.Operand(0)), p);
  if (std::optional<uint64_t> element = EvaluateConstantInteger(element_id)) {
    const SpirvType& index_type = Type(module_.constants.at(element_id).type);
    int64_t value = static_cast<int64_t>(*element);
    if (index_type.width == 32) value = static_cast<int32_t>(*element);  // read as signed
    if (value == 0) return p;
    Pointer out = p;
    out.offset += static_cast<uint64_t>(value) * stride;
    if (p.space == Space::kParam) Refuse(inst, "OpPtrAccessChain on a push-constant pointer");
    return out;
  }
  if (p.descriptor_resource >= 0 || p.builtin >= 0) Refuse(inst, "OpPtrAccessChain on a descriptor array or builtin");
  const std::string index = Get(element_id).scalars.at(0);
  const std::string scaled = NewReg(RegClass::kB64);
  Emit((index.rfind("%rd", 0) == 0 ? "mul.lo.s64 " : "mul.wide.s32 ") + scaled + ", " + index + ", " + std::to_string(stride));
  Pointer out = p;
  out.base = Op2(RegClass::kB64, "add.s64", Materialize(p), scaled);
  out.offset = 0;
  out.resource = -1;  // past its first element a pointer may leave the binding it came from
  return out;
}

// OpPtrDiff: (a - b) / stride as a signed integer of the result's width.
std::string Translator::PointerDifference(const SpirvInstruction& inst) {
  const Value& a = Get(inst.Operand(0));
  const Value& b = Get(inst.Operand(1));
  if (!a.pointer || !b.pointer) Refuse(inst, "operands that are not pointers");
  const uint64_t stride = ElementStride(ResultType(inst.Operand(0)), *a.pointer);
  const std::string bytes = Op2(RegClass::kB64, "sub.s64", Materialize(*a.pointer), Materialize(*b.pointer));
  const std::string elements = Op2(RegClass::kB64, "div.s64", bytes, std::to_string(stride));
  if (ScalarWidth(inst.type_id) == 64) return elements;
  return Wrap(inst.type_id, Op1(RegClass::kB32, "cvt.u32.u64", elements));
}

// Workgroup variables with a (null) initializer (VK_KHR_zero_initialize_workgroup_memory): the
// CTA's threads clear the variable's bytes, strided by their linear id, before anything else
// runs, and meet at a barrier.
void Translator::ZeroSharedVariables() {
  if (zeroed_shared_.empty()) return;
  std::string* saved = out_;
  out_ = &prologue_;
  const uint32_t threads = result_.block_size[0] * result_.block_size[1] * result_.block_size[2];
  const std::string zero = Mov(RegClass::kB32, "0");
  for (const auto& [symbol, bytes] : zeroed_shared_) {
    Comment("zero-initialized " + symbol);
    const std::string offset = Op1(RegClass::kB32, "mov.u32", LinearLocalId());
    const std::string base = Mov(RegClass::kB64, symbol);
    const std::string loop = NewLabel("zero"), done = NewLabel("zeroed");
    *out_ += loop + ":\n";
    const std::string past = Op2(RegClass::kPred, "setp.ge.u32", offset, std::to_string(bytes));
    Emit("@" + past + " bra " + done);
    const std::string address = Op2(RegClass::kB64, "add.s64", base, Op1(RegClass::kB64, "cvt.u64.u32", offset));
    Emit("st.shared.u8 [" + address + "], " + zero);
    Emit("add.u32 " + offset + ", " + offset + ", " + std::to_string(threads));
    Emit("bra " + loop);
    *out_ += done + ":\n";
  }
  Emit("bar.sync 0");
  out_ = saved;
}

}  // namespace vksim::spirv_to_ptx
