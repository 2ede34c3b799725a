// The translator's frame (translator.h): registers, constants, the kernel's interface (buffers,
// push constants, workgroup, private and function variables, builtins), memory access through
// the translator's own layout rules, function inlining and structured control flow as branches.
// The instruction families are in translate_alu.cpp, translate_glsl.cpp and translate_sync.cpp.
#include "spirv_to_ptx/translator.h"

#include <algorithm>
#include <bit>
#include <cstring>
#include <sstream>

namespace vksim::spirv_to_ptx {

namespace {

constexpr const char* kRegPrefix[] = {"%p", "%h", "%r", "%rd", "%f", "%fd"};

// A PTX identifier from a SPIR-V name (letters, digits, _ and $; not starting with a digit).
std::string Identifier(const std::string& name) {
  std::string out;
  for (char c : name) out.push_back(std::isalnum(static_cast<unsigned char>(c)) || c == '_' ? c : '_');
  if (out.empty() || std::isdigit(static_cast<unsigned char>(out[0]))) out = "_" + out;
  return out;
}

std::string Hex(uint64_t bits, int digits) {
  std::ostringstream s;
  s << std::hex << std::uppercase;
  s.width(digits);
  s.fill('0');
  s << bits;
  return s.str();
}

}  // namespace

Translator::Translator(const SpirvModule& module, std::string_view entry,
                       std::span<const SpecializationValue> specialization,
                       const TranslateOptions& options)
    : module_(module), entry_(entry), options_(options) {
  for (const SpecializationValue& v : specialization) specialization_[v.constant_id] = v.bytes;
  entry_point_ = &module_.entry_points.find(entry)->second;
}

// --- registers and text ----------------------------------------------------------------------

std::string Translator::NewReg(RegClass c) {
  const auto index = static_cast<size_t>(c);
  return kRegPrefix[index] + std::to_string(++reg_count_[index]);
}

void Translator::Emit(const std::string& line) {
  *out_ += '\t';
  *out_ += line;
  *out_ += ";\n";
}

void Translator::Comment(const std::string& text) { *out_ += "\t// " + text + "\n"; }

std::string Translator::NewLabel(const std::string& what) {
  return "$L_" + what + std::to_string(++label_count_);
}

void Translator::Refuse(const SpirvInstruction& inst, const std::string& why) const {
  std::string what = OpcodeName(inst.opcode);
  if (inst.result_id != 0) what += " %" + std::to_string(inst.result_id);
  throw Untranslatable(what + ": " + why);
}

void Translator::Refuse(const std::string& why) const {
  if (current_ != nullptr) Refuse(*current_, why);
  throw Untranslatable(why);
}

// --- types -------------------------------------------------------------------------------------

uint64_t Translator::ArrayLength(const SpirvType& array) const {
  std::optional<uint64_t> n = EvaluateConstantInteger(array.length_id);
  if (!n) Refuse("an array whose length is a specialization-constant expression");
  return *n;
}

void Translator::Flatten(uint32_t type, std::vector<uint32_t>* scalars) const {
  const SpirvType& t = Type(type);
  switch (t.kind) {
    case SpirvType::Kind::kBool:
    case SpirvType::Kind::kInt:
    case SpirvType::Kind::kFloat:
    case SpirvType::Kind::kPointer:
      scalars->push_back(type);
      return;
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix:
      for (uint32_t i = 0; i < t.count; ++i) Flatten(t.element, scalars);
      return;
    case SpirvType::Kind::kArray: {
      const uint64_t n = ArrayLength(t);
      if (n * ScalarTypes(t.element).size() > 1024) Refuse("a value of more than 1024 scalars in registers (the translator keeps values in registers)");
      for (uint64_t i = 0; i < n; ++i) Flatten(t.element, scalars);
      return;
    }
    case SpirvType::Kind::kStruct:
      for (uint32_t m : t.members) Flatten(m, scalars);
      return;
    case SpirvType::Kind::kVoid:
      return;
    case SpirvType::Kind::kRuntimeArray:
    case SpirvType::Kind::kFunction:
    case SpirvType::Kind::kOther:
      Refuse(std::string("a value of type ") + OpcodeName(t.opcode));
  }
}

std::vector<uint32_t> Translator::ScalarTypes(uint32_t type) const {
  std::vector<uint32_t> out;
  Flatten(type, &out);
  return out;
}

RegClass Translator::ClassOf(uint32_t scalar_type) const {
  const SpirvType& t = Type(scalar_type);
  switch (t.kind) {
    case SpirvType::Kind::kBool: return RegClass::kPred;
    case SpirvType::Kind::kPointer: return RegClass::kB64;
    case SpirvType::Kind::kInt:
      if (t.width == 8 || t.width == 16 || t.width == 32) return RegClass::kB32;
      if (t.width == 64) return RegClass::kB64;
      Refuse(std::to_string(t.width) + "-bit integers are not translated");
    case SpirvType::Kind::kFloat:
      if (t.width == 16) return RegClass::kB16;  // translate_f16.cpp
      if (t.width == 32) return RegClass::kF32;
      if (t.width == 64) return RegClass::kF64;
      Refuse(std::to_string(t.width) + "-bit floats are not translated");
    default:
      Refuse("not a scalar type");
  }
}

const char* Translator::RegType(RegClass c) {
  constexpr const char* kNames[] = {".pred", ".b16", ".b32", ".b64", ".f32", ".f64"};
  return kNames[static_cast<size_t>(c)];
}

const char* Translator::MovType(RegClass c) { return RegType(c); }

uint32_t Translator::ScalarWidth(uint32_t scalar_type) const {
  const SpirvType& t = Type(scalar_type);
  if (t.kind == SpirvType::Kind::kBool) return 32;
  if (t.kind == SpirvType::Kind::kPointer) return 64;
  return t.width;
}

bool Translator::IsNarrowInt(uint32_t scalar_type) const {
  const SpirvType& t = Type(scalar_type);
  return t.kind == SpirvType::Kind::kInt && t.width < 32;
}

uint32_t Translator::RegisterWidth(uint32_t scalar_type) const {
  return IsNarrowInt(scalar_type) ? 32 : ScalarWidth(scalar_type);
}

std::string Translator::Wrap(uint32_t scalar_type, const std::string& reg) {
  if (!IsNarrowInt(scalar_type)) return reg;
  const uint32_t mask = (1u << ScalarWidth(scalar_type)) - 1;
  const std::string out = NewReg(RegClass::kB32);
  Emit("and.b32 " + out + ", " + reg + ", " + std::to_string(mask));
  return out;
}

std::string Translator::SignExtend(uint32_t scalar_type, const std::string& reg) {
  if (!IsNarrowInt(scalar_type)) return reg;
  const std::string out = NewReg(RegClass::kB32);
  Emit("bfe.s32 " + out + ", " + reg + ", 0, " + std::to_string(ScalarWidth(scalar_type)));
  return out;
}

std::string Translator::MemoryType(uint32_t scalar_type) const {
  const SpirvType& t = Type(scalar_type);
  if (t.kind == SpirvType::Kind::kFloat) return t.width == 16 ? ".b16" : FloatType(scalar_type);  // ld/st have no .f16
  return ".u" + std::to_string(ScalarWidth(scalar_type));
}

std::string Translator::IntType(uint32_t scalar_type, bool is_signed) const {
  return (is_signed ? ".s" : ".u") + std::to_string(RegisterWidth(scalar_type));
}
std::string Translator::BitType(uint32_t scalar_type) const {
  return ".b" + std::to_string(RegisterWidth(scalar_type));
}
std::string Translator::FloatType(uint32_t scalar_type) const {
  return ".f" + std::to_string(ScalarWidth(scalar_type));
}

void Translator::CheckScalar(const SpirvInstruction& inst, uint32_t scalar_type) const {
  (void)inst;
  (void)ClassOf(scalar_type);
}

// --- values and constants ----------------------------------------------------------------------

std::string Translator::ImmediateBits(uint32_t scalar_type, uint64_t bits) const {
  const SpirvType& t = Type(scalar_type);
  if (t.kind == SpirvType::Kind::kFloat && t.width == 16) return "0x" + Hex(bits & 0xffffu, 4);  // b16 bits
  if (t.kind == SpirvType::Kind::kFloat) {
    return t.width == 32 ? "0f" + Hex(bits & 0xffffffffu, 8) : "0d" + Hex(bits, 16);
  }
  if (t.width == 64) return "0x" + Hex(bits, 16);
  return std::to_string(static_cast<uint32_t>(bits));
}

std::string Translator::ConstantReg(uint32_t scalar_type, uint64_t bits) {
  const RegClass c = ClassOf(scalar_type);
  if (IsNarrowInt(scalar_type)) bits &= (uint64_t{1} << ScalarWidth(scalar_type)) - 1;
  const std::string key = std::to_string(static_cast<int>(c)) + ":" + std::to_string(bits);
  auto it = constant_regs_.find(key);
  if (it != constant_regs_.end()) return it->second;
  std::string* saved = out_;
  out_ = &prologue_;
  const std::string reg = NewReg(c);
  switch (c) {
    case RegClass::kPred: {
      const std::string one = NewReg(RegClass::kB32);
      Emit("mov.u32 " + one + ", " + std::to_string(bits != 0 ? 1 : 0));
      Emit("setp.ne.u32 " + reg + ", " + one + ", 0");
      break;
    }
    case RegClass::kB32: Emit("mov.b32 " + reg + ", " + std::to_string(static_cast<uint32_t>(bits))); break;
    case RegClass::kB64: Emit("mov.b64 " + reg + ", 0x" + Hex(bits, 16)); break;
    case RegClass::kF32: Emit("mov.f32 " + reg + ", 0f" + Hex(bits & 0xffffffffu, 8)); break;
    case RegClass::kF64: Emit("mov.f64 " + reg + ", 0d" + Hex(bits, 16)); break;
    case RegClass::kB16: Emit("mov.b16 " + reg + ", " + std::to_string(bits & 0xffff)); break;
  }
  out_ = saved;
  constant_regs_[key] = reg;
  return reg;
}

std::string Translator::FloatConst(uint32_t scalar_type, double value) {
  if (ScalarWidth(scalar_type) == 64) return ConstantReg(scalar_type, std::bit_cast<uint64_t>(value));
  if (ScalarWidth(scalar_type) == 16) return ConstantReg(scalar_type, std::bit_cast<uint16_t>(static_cast<_Float16>(value)));
  return ConstantReg(scalar_type, std::bit_cast<uint32_t>(static_cast<float>(value)));
}

uint64_t Translator::SpecValue(const SpirvConstant& c, uint32_t) const {
  uint64_t bits = 0;
  for (size_t i = 0; i < c.value.size() && i < 2; ++i) bits |= uint64_t{c.value[i]} << (32 * i);
  if (c.spec_id) {
    auto it = specialization_.find(*c.spec_id);
    if (it != specialization_.end()) {
      bits = 0;
      std::memcpy(&bits, it->second.data(), std::min<size_t>(8, it->second.size()));
      const SpirvType& t = Type(c.type);
      if (t.kind == SpirvType::Kind::kBool) return bits != 0;
      const uint32_t width = t.width;
      if (width < 64) {
        bits &= (uint64_t{1} << width) - 1;
        // Narrow signed constants are sign-extended in their words (SPIR-V 2.2.1).
      }
    }
  }
  return bits;
}

std::optional<uint64_t> Translator::EvaluateConstantInteger(uint32_t id) const {
  auto it = module_.constants.find(id);
  if (it == module_.constants.end()) return std::nullopt;
  const SpirvConstant& c = it->second;
  switch (c.opcode) {
    case spv::OpConstant:
    case spv::OpSpecConstant:
      return SpecValue(c, id);
    case spv::OpConstantNull:
      return 0;
    default:
      return std::nullopt;
  }
}

Value Translator::MaterializeConstant(uint32_t id) {
  const SpirvConstant& c = module_.constants.at(id);
  Value v;
  switch (c.opcode) {
    case spv::OpConstant:
    case spv::OpSpecConstant:
      v.scalars.push_back(ConstantReg(c.type, SpecValue(c, id)));
      break;
    case spv::OpConstantTrue:
    case spv::OpConstantFalse:
    case spv::OpSpecConstantTrue:
    case spv::OpSpecConstantFalse: {
      bool value = c.opcode == spv::OpConstantTrue || c.opcode == spv::OpSpecConstantTrue;
      if (c.spec_id) {
        auto s = specialization_.find(*c.spec_id);
        if (s != specialization_.end()) {
          uint32_t bits = 0;
          std::memcpy(&bits, s->second.data(), std::min<size_t>(4, s->second.size()));
          value = bits != 0;
        }
      }
      v.scalars.push_back(ConstantReg(c.type, value ? 1 : 0));
      break;
    }
    case spv::OpConstantNull:
      if (Type(c.type).kind == SpirvType::Kind::kPointer) return NullPointer(c.type);
      for (uint32_t s : ScalarTypes(c.type)) v.scalars.push_back(ConstantReg(s, 0));
      break;
    case spv::OpConstantComposite:
    case spv::OpSpecConstantComposite:
      for (uint32_t part : c.constituents) {
        const Value& p = Get(part);
        v.scalars.insert(v.scalars.end(), p.scalars.begin(), p.scalars.end());
      }
      break;
    case spv::OpSpecConstantOp: {
      // Evaluated at run time, once, at the kernel's start: PTX's arithmetic is run-time
      // arithmetic, so specialization and execution cannot disagree.
      const SpirvInstruction& op = *c.spec_op;
      SpirvInstruction body;
      body.opcode = static_cast<spv::Op>(op.Operand(0));
      body.type_id = op.type_id;
      body.result_id = op.result_id;
      body.word_offset = op.word_offset;
      body.words = {0, op.type_id, op.result_id};
      for (size_t i = 1; i < op.OperandCount(); ++i) body.words.push_back(op.Operand(i));
      body.first_operand = 3;
      synthesized_.push_back(std::move(body));
      std::string* saved = out_;
      const SpirvInstruction* saved_current = current_;
      out_ = &prologue_;
      std::vector<Frame> saved_frames;
      saved_frames.swap(frames_);
      frames_.emplace_back();
      TranslateInstruction(synthesized_.back());
      v = frames_.back().values.at(id);
      frames_.swap(saved_frames);
      out_ = saved;
      current_ = saved_current;
      break;
    }
    default:
      Refuse(std::string("constant ") + OpcodeName(c.opcode));
  }
  return v;
}

const Value& Translator::Get(uint32_t id) {
  if (!frames_.empty()) {  // a function sees its own values and the module's, not its caller's
    auto it = frames_.back().values.find(id);
    if (it != frames_.back().values.end()) return it->second;
  }
  auto g = globals_.find(id);
  if (g != globals_.end()) return g->second;
  if (module_.constants.count(id) != 0) {
    Value v = MaterializeConstant(id);
    return globals_[id] = std::move(v);
  }
  if (auto u = module_.undefs.find(id); u != module_.undefs.end()) {
    Value v;
    for (uint32_t s : ScalarTypes(u->second->type_id)) v.scalars.push_back(ConstantReg(s, 0));
    return globals_[id] = std::move(v);
  }
  Refuse("uses %" + std::to_string(id) + ", which the translator has no value for");
}

void Translator::Set(uint32_t id, Value value) { frames_.back().values[id] = std::move(value); }

std::string Translator::Mov(RegClass c, const std::string& source) {
  const std::string reg = NewReg(c);
  Emit(std::string("mov") + MovType(c) + " " + reg + ", " + source);
  return reg;
}

std::string Translator::Copy(RegClass c, const std::string& reg) { return Mov(c, reg); }

std::string Translator::Special(const std::string& name) {
  auto it = constant_regs_.find(name);
  if (it != constant_regs_.end()) return it->second;
  std::string* saved = out_;
  out_ = &prologue_;
  const std::string reg = NewReg(RegClass::kB32);
  Emit("mov.u32 " + reg + ", " + name);
  out_ = saved;
  constant_regs_[name] = reg;
  return reg;
}

// --- layout --------------------------------------------------------------------------------

Translator::Layout Translator::NaturalLayout(uint32_t type) const {
  const SpirvType& t = Type(type);
  switch (t.kind) {
    case SpirvType::Kind::kBool: return {4, 4};
    case SpirvType::Kind::kInt:
    case SpirvType::Kind::kFloat: return {t.width / 8, t.width / 8};
    case SpirvType::Kind::kPointer: return {8, 8};
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix: {
      const Layout e = NaturalLayout(t.element);
      return {e.size * t.count, e.alignment};
    }
    case SpirvType::Kind::kArray: {
      const Layout e = NaturalLayout(t.element);
      const uint64_t stride = (e.size + e.alignment - 1) / e.alignment * e.alignment;
      return {stride * ArrayLength(t), e.alignment};
    }
    case SpirvType::Kind::kStruct: {
      Layout l{0, 1};
      for (uint32_t m : t.members) {
        const Layout e = NaturalLayout(m);
        l.size = (l.size + e.alignment - 1) / e.alignment * e.alignment + e.size;
        l.alignment = std::max(l.alignment, e.alignment);
      }
      l.size = (l.size + l.alignment - 1) / l.alignment * l.alignment;
      return l;
    }
    case SpirvType::Kind::kVoid:
    case SpirvType::Kind::kRuntimeArray:
    case SpirvType::Kind::kFunction:
    case SpirvType::Kind::kOther:
      Refuse("a variable of a type without a size");
  }
  return {};
}

uint64_t Translator::MemberOffset(uint32_t struct_type, uint32_t member, bool explicit_layout) const {
  if (explicit_layout) {
    const SpirvDecorations* d = module_.MemberDecorationsOf(struct_type, member);
    if (d == nullptr || !d->Has(spv::DecorationOffset)) Refuse("a block member without an Offset");
    return *d->Get(spv::DecorationOffset);
  }
  const SpirvType& t = Type(struct_type);
  uint64_t offset = 0;
  for (uint32_t i = 0; i <= member; ++i) {
    const Layout e = NaturalLayout(t.members[i]);
    offset = (offset + e.alignment - 1) / e.alignment * e.alignment;
    if (i == member) return offset;
    offset += e.size;
  }
  return offset;
}

uint64_t Translator::ArrayStride(uint32_t array_type, bool explicit_layout) const {
  if (explicit_layout) {
    const SpirvDecorations* d = module_.DecorationsOf(array_type);
    if (d != nullptr && d->Has(spv::DecorationArrayStride)) return *d->Get(spv::DecorationArrayStride);
    Refuse("an array in a block without an ArrayStride");
  }
  const Layout e = NaturalLayout(Type(array_type).element);
  return (e.size + e.alignment - 1) / e.alignment * e.alignment;
}

// The pointer to part `index` of what `base` points to.
Pointer Translator::Step(const Pointer& base, uint32_t, uint64_t index) const {
  const SpirvType& t = Type(base.pointee);
  Pointer p = base;
  p.component_stride = 0;
  switch (t.kind) {
    case SpirvType::Kind::kStruct: {
      if (index >= t.members.size()) Refuse("a member index past the struct");
      p.offset += MemberOffset(base.pointee, static_cast<uint32_t>(index), base.explicit_layout);
      p.pointee = t.members[index];
      p.matrix_stride = 0;
      p.row_major = false;
      if (const SpirvDecorations* d = module_.MemberDecorationsOf(base.pointee, static_cast<uint32_t>(index))) {
        if (auto stride = d->Get(spv::DecorationMatrixStride)) p.matrix_stride = *stride;
        p.row_major = d->Has(spv::DecorationRowMajor);
      }
      break;
    }
    case SpirvType::Kind::kArray:
    case SpirvType::Kind::kRuntimeArray:
      p.offset += index * ArrayStride(base.pointee, base.explicit_layout);
      p.pointee = t.element;
      break;
    case SpirvType::Kind::kMatrix: {
      const SpirvType& column = Type(t.element);
      const uint64_t scalar = NaturalLayout(column.element).size;
      const uint64_t stride = base.explicit_layout && base.matrix_stride != 0 ? base.matrix_stride
                                                                               : NaturalLayout(t.element).size;
      if (base.explicit_layout && base.row_major) {
        p.offset += index * scalar;
        p.component_stride = static_cast<uint32_t>(stride);
      } else {
        p.offset += index * stride;
      }
      p.pointee = t.element;
      break;
    }
    case SpirvType::Kind::kVector: {
      const uint64_t scalar = NaturalLayout(t.element).size;
      p.offset += index * (base.component_stride != 0 ? base.component_stride : scalar);
      p.pointee = t.element;
      break;
    }
    default:
      Refuse("an access chain into a scalar");
  }
  return p;
}

// --- memory ----------------------------------------------------------------------------------

const char* Translator::SpaceName(Space s) const {
  switch (s) {
    case Space::kGlobal: return ".global";
    case Space::kShared: return ".shared";
    case Space::kLocal: return ".local";
    case Space::kParam: return ".param";
  }
  return "";
}

std::string Translator::Address(const Pointer& p, uint64_t extra) const {
  const uint64_t offset = p.offset + extra;
  if (offset == 0) return "[" + p.base + "]";
  return "[" + p.base + "+" + std::to_string(offset) + "]";
}

std::string Translator::Materialize(const Pointer& p) {
  if (p.builtin >= 0 || p.descriptor_resource >= 0) Refuse("the address of a builtin or of a descriptor array");
  std::string base = p.base;  // push constants: the address of the kernel parameter (ld.param through it)
  if (base[0] != '%') base = Mov(RegClass::kB64, base);  // a variable's symbol
  if (p.offset == 0) return base;
  const std::string reg = NewReg(RegClass::kB64);
  Emit("add.s64 " + reg + ", " + base + ", " + std::to_string(p.offset));
  return reg;
}

void Translator::LoadInto(const Pointer& p, uint32_t type, uint64_t, std::vector<std::string>* out) {
  const SpirvType& t = Type(type);
  switch (t.kind) {
    case SpirvType::Kind::kBool: {
      const std::string word = NewReg(RegClass::kB32);
      Emit(std::string("ld") + SpaceName(p.space) + ".u32 " + word + ", " + Address(p, 0));
      const std::string pred = NewReg(RegClass::kPred);
      Emit("setp.ne.u32 " + pred + ", " + word + ", 0");
      out->push_back(pred);
      return;
    }
    case SpirvType::Kind::kInt:
    case SpirvType::Kind::kFloat: {
      const RegClass c = ClassOf(type);
      const std::string reg = NewReg(c);
      Emit(std::string("ld") + SpaceName(p.space) + MemoryType(type) + " " + reg + ", " + Address(p, 0));
      out->push_back(reg);
      return;
    }
    case SpirvType::Kind::kPointer: {  // the address alone (OpLoad makes it a pointer again)
      const std::string reg = NewReg(RegClass::kB64);
      Emit(std::string("ld") + SpaceName(p.space) + ".u64 " + reg + ", " + Address(p, 0));
      out->push_back(reg);
      return;
    }
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix:
    case SpirvType::Kind::kStruct:
    case SpirvType::Kind::kArray: {
      const uint64_t n = t.kind == SpirvType::Kind::kStruct ? t.members.size()
                         : t.kind == SpirvType::Kind::kArray ? ArrayLength(t)
                                                             : t.count;
      for (uint64_t i = 0; i < n; ++i) {
        const Pointer part = Step(p, 0, i);
        if (Type(part.pointee).kind == SpirvType::Kind::kPointer) Refuse("pointers inside composites in memory are not translated");
        LoadInto(part, part.pointee, 0, out);
      }
      return;
    }
    default:
      Refuse("a load of a value without a size");
  }
}

void Translator::StoreFrom(const Pointer& p, uint32_t type, uint64_t, const std::vector<std::string>& in,
                           size_t* next) {
  const SpirvType& t = Type(type);
  switch (t.kind) {
    case SpirvType::Kind::kBool: {
      const std::string word = NewReg(RegClass::kB32);
      Emit("selp.u32 " + word + ", 1, 0, " + in[(*next)++]);
      Emit(std::string("st") + SpaceName(p.space) + ".u32 " + Address(p, 0) + ", " + word);
      return;
    }
    case SpirvType::Kind::kInt:
    case SpirvType::Kind::kFloat: {
      (void)ClassOf(type);
      Emit(std::string("st") + SpaceName(p.space) + MemoryType(type) + " " + Address(p, 0) + ", " + in[(*next)++]);
      return;
    }
    case SpirvType::Kind::kPointer:  // its address (StoredScalars)
      Emit(std::string("st") + SpaceName(p.space) + ".u64 " + Address(p, 0) + ", " + in[(*next)++]);
      return;
    case SpirvType::Kind::kVector:
    case SpirvType::Kind::kMatrix:
    case SpirvType::Kind::kStruct:
    case SpirvType::Kind::kArray: {
      const uint64_t n = t.kind == SpirvType::Kind::kStruct ? t.members.size()
                         : t.kind == SpirvType::Kind::kArray ? ArrayLength(t)
                                                             : t.count;
      for (uint64_t i = 0; i < n; ++i) {
        const Pointer part = Step(p, 0, i);
        if (Type(part.pointee).kind == SpirvType::Kind::kPointer) Refuse("pointers inside composites in memory are not translated");
        StoreFrom(part, part.pointee, 0, in, next);
      }
      return;
    }
    default:
      Refuse("a store of a value without a size");
  }
}

Pointer Translator::ResolveDescriptor(const SpirvInstruction& inst, const Pointer& p, uint32_t index_id) {
  Resource& r = resources_[static_cast<size_t>(p.descriptor_resource)];
  Pointer out = p;
  out.descriptor_resource = -1;
  out.pointee = r.block_type;
  out.offset = 0;
  if (std::optional<uint64_t> index = EvaluateConstantInteger(index_id)) {
    if (*index >= r.array_count) Refuse(inst, "a descriptor index past the binding's array");
    out.base = r.pointer_regs[*index];
    out.resource = p.descriptor_resource;
    out.element = static_cast<uint32_t>(*index);
    return out;
  }
  // A descriptor chosen at run time: a chain of selections over the binding's elements.
  const std::string index = Get(index_id).scalars.at(0);
  std::string chosen = r.pointer_regs[0];
  for (uint32_t e = 1; e < r.array_count; ++e) {
    const std::string is = NewReg(RegClass::kPred);
    Emit("setp.eq.u32 " + is + ", " + index + ", " + std::to_string(e));
    chosen = Select(RegClass::kB64, is, r.pointer_regs[e], chosen);
  }
  out.base = chosen;
  out.resource = -1;
  return out;
}

Value Translator::AccessChain(const SpirvInstruction& inst, bool ptr_access_chain) {
  Pointer p = *Get(inst.Operand(0)).pointer;
  size_t first = 1;
  if (ptr_access_chain) {
    // OpPtrAccessChain's Element steps over whole pointees (the pointer type's ArrayStride).
    p = StepElements(inst, p, inst.Operand(1));
    first = 2;
  }
  Value v;
  for (size_t i = first; i < inst.OperandCount(); ++i) {
    const uint32_t index_id = inst.Operand(i);
    if (p.descriptor_resource >= 0) {
      p = ResolveDescriptor(inst, p, index_id);
      continue;
    }
    if (p.builtin >= 0) {
      std::optional<uint64_t> index = EvaluateConstantInteger(index_id);
      if (!index) Refuse(inst, "a builtin's component chosen at run time");
      p.component = static_cast<int>(*index);
      p.pointee = Type(p.pointee).element;
      continue;
    }
    const SpirvType& t = Type(p.pointee);
    if (std::optional<uint64_t> index = EvaluateConstantInteger(index_id)) {
      uint64_t value = *index;
      const SpirvType& index_type = Type(module_.constants.at(index_id).type);
      if (index_type.width == 32 && index_type.is_signed) value = static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(value)));
      p = Step(p, 0, value);
      continue;
    }
    if (t.kind == SpirvType::Kind::kStruct) Refuse(inst, "a struct member chosen at run time");
    // Index chosen at run time: offset = index * stride, the index read as signed (SPIR-V 3.32.8).
    Pointer zero = Step(p, 0, 0);
    Pointer one = Step(p, 0, 1);
    const uint64_t stride = one.offset - zero.offset;
    const std::string reg = Get(index_id).scalars.at(0);
    const std::string scaled = NewReg(RegClass::kB64);
    if (reg.rfind("%rd", 0) == 0) {
      Emit("mul.lo.s64 " + scaled + ", " + reg + ", " + std::to_string(stride));
    } else {
      Emit("mul.wide.s32 " + scaled + ", " + reg + ", " + std::to_string(stride));
    }
    const std::string base = Materialize(zero);
    const std::string sum = NewReg(RegClass::kB64);
    Emit("add.s64 " + sum + ", " + base + ", " + scaled);
    zero.base = sum;
    zero.offset = 0;
    p = zero;
  }
  v.pointer = p;
  return v;
}

std::string Translator::ArrayLengthOf(const SpirvInstruction& inst) {
  const Pointer& p = *Get(inst.Operand(0)).pointer;
  if (p.resource < 0) Refuse(inst, "the length of a runtime array not reached from a known binding");
  Resource& r = resources_[static_cast<size_t>(p.resource)];
  if (r.bytes_reg.empty()) {
    if (r.array_count != 1) Refuse(inst, "the length of a runtime array in a descriptor array");
    KernelParameter parameter;
    parameter.kind = KernelParameter::Kind::kBufferBytes;
    parameter.set = r.reflected.set;
    parameter.binding = r.reflected.binding;
    parameter.name = "set" + std::to_string(parameter.set) + "_binding" + std::to_string(parameter.binding) + "_bytes";
    parameter.bytes = 8;
    r.bytes_parameter = static_cast<int>(result_.parameters.size());
    result_.parameters.push_back(parameter);
    parameter_text_.push_back(".param .u64 " + parameter.name);
    std::string* saved = out_;
    out_ = &prologue_;
    r.bytes_reg = NewReg(RegClass::kB64);
    Emit("ld.param.u64 " + r.bytes_reg + ", [" + parameter.name + "]");
    out_ = saved;
  }
  const uint32_t member = inst.Operand(1);
  const uint32_t block = p.pointee;
  const uint64_t offset = MemberOffset(block, member, true);
  const uint32_t array = Type(block).members.at(member);
  const uint64_t stride = ArrayStride(array, true);
  // (bytes - offset) / stride, or 0 when the range ends before the array starts.
  const std::string past = NewReg(RegClass::kB64);
  Emit("max.u64 " + past + ", " + r.bytes_reg + ", " + std::to_string(offset));
  const std::string span = NewReg(RegClass::kB64);
  Emit("sub.s64 " + span + ", " + past + ", " + std::to_string(offset));
  const std::string count = NewReg(RegClass::kB64);
  Emit("div.u64 " + count + ", " + span + ", " + std::to_string(stride));
  const std::string out = NewReg(RegClass::kB32);
  Emit("cvt.u32.u64 " + out + ", " + count);
  return out;
}

// --- the kernel's interface --------------------------------------------------------------------

void Translator::DeclareInterface() {
  out_ = &prologue_;
  for (const ReflectedResource& reflected : module_.resources) {
    const SpirvVariable& variable = module_.variables.at(reflected.variable);
    if (reflected.kind != ReflectedResource::Kind::kBuffer) {
      DeclareImageResource(reflected, variable);
      continue;
    }
    const uint32_t pointee = Type(variable.pointer_type).element;
    Resource r;
    r.reflected = reflected;
    r.block_type = pointee;
    const SpirvType& t = Type(pointee);
    if (t.kind == SpirvType::Kind::kRuntimeArray) Refuse("runtime arrays of descriptors are not translated (" + module_.Name(variable.id) + ")");
    if (t.kind == SpirvType::Kind::kArray) {
      r.array_count = static_cast<uint32_t>(ArrayLength(t));
      r.block_type = t.element;
    }
    const int index = static_cast<int>(resources_.size());
    resource_of_variable_[variable.id] = index;
    Value v;
    Pointer p;
    p.explicit_layout = true;
    p.pointee = r.block_type;
    if (reflected.is_push_constant) {
      KernelParameter parameter;
      parameter.kind = KernelParameter::Kind::kPushConstants;
      parameter.name = "push_constants";
      parameter.bytes = static_cast<uint32_t>(std::max<uint64_t>(4, (reflected.declared_bytes + 3) / 4 * 4));
      result_.parameters.push_back(parameter);
      parameter_text_.push_back(".param .align 16 .b8 push_constants[" + std::to_string(parameter.bytes) + "]");
      p.space = Space::kParam;
      p.base = "push_constants";
    } else {
      for (uint32_t e = 0; e < r.array_count; ++e) {
        KernelParameter parameter;
        parameter.kind = KernelParameter::Kind::kBuffer;
        parameter.set = reflected.set;
        parameter.binding = reflected.binding;
        parameter.element = e;
        parameter.name = "set" + std::to_string(reflected.set) + "_binding" + std::to_string(reflected.binding) +
                         (r.array_count > 1 ? "_" + std::to_string(e) : "");
        r.parameter_index.push_back(result_.parameters.size());
        result_.parameters.push_back(parameter);
        parameter_text_.push_back(".param .u64 " + parameter.name + "  // " + module_.Name(variable.id));
        const std::string reg = NewReg(RegClass::kB64);
        Emit("ld.param.u64 " + reg + ", [" + parameter.name + "]");
        Emit("cvta.to.global.u64 " + reg + ", " + reg);
        r.pointer_regs.push_back(reg);
      }
      p.space = Space::kGlobal;
      if (r.array_count == 1) {
        p.base = r.pointer_regs[0];
        p.resource = index;
      } else {
        p.descriptor_resource = index;
        p.pointee = pointee;
      }
    }
    v.pointer = p;
    resources_.push_back(std::move(r));
    globals_[variable.id] = std::move(v);
  }
  bool aliased_blocks = false;
  uint64_t block_region = 0;
  for (const auto& [id, variable] : module_.variables) {
    if (globals_.count(id) != 0) continue;
    const uint32_t pointee = Type(variable.pointer_type).element;
    const SpirvDecorations* d = module_.DecorationsOf(id);
    Value v;
    Pointer p;
    p.pointee = pointee;
    switch (variable.storage) {
      case spv::StorageClassInput: {
        if (d == nullptr || !d->Has(spv::DecorationBuiltIn)) Refuse("an Input variable that is not a builtin");
        p.builtin = static_cast<int>(*d->Get(spv::DecorationBuiltIn));
        break;
      }
      case spv::StorageClassWorkgroup: {
        const SpirvDecorations* td = module_.DecorationsOf(pointee);
        const bool is_block = td != nullptr && td->Has(spv::DecorationBlock);
        p.space = Space::kShared;
        p.explicit_layout = is_block;
        if (is_block) {
          // Explicitly laid out workgroup blocks all alias one region.
          aliased_blocks = true;
          block_region = std::max(block_region, NaturalLayout(pointee).size);
          p.base = "workgroup_blocks";
          for (uint32_t m = 0; m < Type(pointee).members.size(); ++m) {
            const uint32_t member = Type(pointee).members[m];
            const Layout e = NaturalLayout(member);
            block_region = std::max(block_region, MemberOffset(pointee, m, true) + e.size);
          }
        } else {
          const Layout l = NaturalLayout(pointee);
          p.base = Identifier(module_.Name(id)) + "_" + std::to_string(id);
          declarations_ += "\t.shared .align 16 .b8 " + p.base + "[" + std::to_string(std::max<uint64_t>(l.size, 1)) + "];\n";
          shared_bytes_ += (l.size + 15) / 16 * 16;
        }
        if (variable.initializer != 0) {
          const auto init = module_.constants.find(variable.initializer);
          if (init == module_.constants.end() || init->second.opcode != spv::OpConstantNull) {
            Refuse("a workgroup variable initialized other than to null");
          }
          if (is_block) Refuse("an initialized explicitly laid out workgroup block");
          zeroed_shared_.push_back({p.base, NaturalLayout(pointee).size});
        }
        break;
      }
      case spv::StorageClassPrivate: {
        const Layout l = NaturalLayout(pointee);
        p.space = Space::kLocal;
        p.base = Identifier(module_.Name(id)) + "_" + std::to_string(id);
        declarations_ += "\t.local .align 16 .b8 " + p.base + "[" + std::to_string(std::max<uint64_t>(l.size, 1)) + "];\n";
        if (variable.initializer != 0) {
          const Value init = Get(variable.initializer);
          size_t next = 0;
          StoreFrom(p, pointee, 0, StoredScalars(init), &next);
        }
        break;
      }
      case spv::StorageClassUniformConstant:
      case spv::StorageClassStorageBuffer:
      case spv::StorageClassUniform:
      case spv::StorageClassPushConstant:
        continue;  // not used by this entry point (SPIRV-Cross lists the ones it uses)
      default:
        Refuse("variables of storage class " + std::to_string(variable.storage) + " are not translated (" +
               module_.Name(id) + ")");
    }
    v.pointer = p;
    globals_[id] = std::move(v);
  }
  if (aliased_blocks) {
    declarations_ += "\t.shared .align 16 .b8 workgroup_blocks[" + std::to_string(std::max<uint64_t>(block_region, 1)) + "];\n";
    shared_bytes_ += (block_region + 15) / 16 * 16;
  }
}

std::string Translator::LinearLocalId() {
  if (!linear_local_id_.empty()) return linear_local_id_;
  std::string* saved = out_;
  out_ = &prologue_;
  const std::string zy = NewReg(RegClass::kB32);
  Emit("mad.lo.u32 " + zy + ", " + Special("%tid.z") + ", " + Special("%ntid.y") + ", " + Special("%tid.y"));
  linear_local_id_ = NewReg(RegClass::kB32);
  Emit("mad.lo.u32 " + linear_local_id_ + ", " + zy + ", " + Special("%ntid.x") + ", " + Special("%tid.x"));
  out_ = saved;
  return linear_local_id_;
}

Value Translator::LoadBuiltin(const SpirvInstruction& inst, spv::BuiltIn builtin) {
  Value v;
  const char* kAxes[] = {"x", "y", "z"};
  auto per_axis = [&](const std::function<std::string(const char*)>& f) {
    for (const char* axis : kAxes) v.scalars.push_back(f(axis));
  };
  switch (builtin) {
    case spv::BuiltInLocalInvocationId:
      per_axis([&](const char* a) { return Special(std::string("%tid.") + a); });
      break;
    case spv::BuiltInWorkgroupId:
      per_axis([&](const char* a) { return Special(std::string("%ctaid.") + a); });
      break;
    case spv::BuiltInNumWorkgroups:
      per_axis([&](const char* a) { return Special(std::string("%nctaid.") + a); });
      break;
    case spv::BuiltInWorkgroupSize:
      per_axis([&](const char* a) { return Special(std::string("%ntid.") + a); });
      break;
    case spv::BuiltInGlobalInvocationId:
      per_axis([&](const char* a) {
        const std::string key = std::string("global.") + a;
        auto it = constant_regs_.find(key);
        if (it != constant_regs_.end()) return it->second;
        std::string* saved = out_;
        out_ = &prologue_;
        const std::string reg = NewReg(RegClass::kB32);
        Emit("mad.lo.u32 " + reg + ", " + Special(std::string("%ctaid.") + a) + ", " +
             Special(std::string("%ntid.") + a) + ", " + Special(std::string("%tid.") + a));
        out_ = saved;
        constant_regs_[key] = reg;
        return reg;
      });
      break;
    case spv::BuiltInLocalInvocationIndex:
      v.scalars.push_back(LinearLocalId());
      break;
    case spv::BuiltInSubgroupSize:
      v.scalars.push_back(ConstantReg(inst.type_id, options_.warp_width));
      break;
    case spv::BuiltInSubgroupLocalInvocationId:
      v.scalars.push_back(Special("%laneid"));
      break;
    case spv::BuiltInSubgroupId:
    case spv::BuiltInNumSubgroups: {
      std::string* saved = out_;
      out_ = &prologue_;
      const std::string reg = NewReg(RegClass::kB32);
      if (builtin == spv::BuiltInSubgroupId) {
        Emit("div.u32 " + reg + ", " + LinearLocalId() + ", " + std::to_string(options_.warp_width));
      } else {
        const std::string xy = NewReg(RegClass::kB32);
        Emit("mul.lo.u32 " + xy + ", " + Special("%ntid.x") + ", " + Special("%ntid.y"));
        const std::string all = NewReg(RegClass::kB32);
        Emit("mul.lo.u32 " + all + ", " + xy + ", " + Special("%ntid.z"));
        const std::string rounded = NewReg(RegClass::kB32);
        Emit("add.u32 " + rounded + ", " + all + ", " + std::to_string(options_.warp_width - 1));
        Emit("div.u32 " + reg + ", " + rounded + ", " + std::to_string(options_.warp_width));
      }
      out_ = saved;
      v.scalars.push_back(reg);
      break;
    }
    case spv::BuiltInSubgroupEqMask:
    case spv::BuiltInSubgroupGeMask:
    case spv::BuiltInSubgroupGtMask:
    case spv::BuiltInSubgroupLeMask:
    case spv::BuiltInSubgroupLtMask: {
      const char* name = builtin == spv::BuiltInSubgroupEqMask ? "%lanemask_eq"
                         : builtin == spv::BuiltInSubgroupGeMask ? "%lanemask_ge"
                         : builtin == spv::BuiltInSubgroupGtMask ? "%lanemask_gt"
                         : builtin == spv::BuiltInSubgroupLeMask ? "%lanemask_le"
                                                                 : "%lanemask_lt";
      if (options_.warp_width != 32) Refuse(inst, "subgroup masks need 32-lane warps");
      // A uvec4 whose words past the first are 0 (32 lanes); a component load picks one.
      v.scalars.push_back(Special(name));
      const uint32_t word = Type(inst.type_id).kind == SpirvType::Kind::kVector ? Type(inst.type_id).element : inst.type_id;
      for (int i = 1; i < 4; ++i) v.scalars.push_back(ConstantReg(word, 0));
      break;
    }
    default:
      Refuse(inst, "builtin " + std::to_string(builtin) + " is not translated");
  }
  return v;
}

// --- control flow and functions -----------------------------------------------------------------

std::string Translator::BlockLabel(uint32_t label) { return "$B" + frames_.back().prefix + std::to_string(label); }

void Translator::EdgeCopies(uint32_t from_label, uint32_t to_label) {
  Frame& frame = frames_.back();
  const SpirvBlock* target = frame.blocks.at(to_label);
  std::vector<std::pair<std::string, std::string>> copies;  // destination, source
  std::vector<RegClass> classes;
  for (const SpirvInstruction* inst : target->instructions) {
    if (inst->opcode != spv::OpPhi) break;
    uint32_t incoming = 0;
    for (size_t i = 0; i + 1 < inst->OperandCount(); i += 2) {
      if (inst->Operand(i + 1) == from_label) incoming = inst->Operand(i);
    }
    if (incoming == 0) Refuse(*inst, "no value for the edge from %" + std::to_string(from_label));
    std::vector<std::string>& phi = frame.phi_regs[inst->result_id];
    const Value& value = Get(incoming);
    std::vector<std::string> sources = value.scalars;
    std::vector<RegClass> value_classes;
    if (value.pointer) {
      sources = {Materialize(*value.pointer)};
      value_classes = {RegClass::kB64};
    } else {
      for (uint32_t s : ScalarTypes(inst->type_id)) value_classes.push_back(ClassOf(s));
    }
    if (phi.empty()) {
      for (RegClass c : value_classes) phi.push_back(NewReg(c));
    }
    for (size_t i = 0; i < phi.size(); ++i) {
      copies.push_back({phi[i], sources[i]});
      classes.push_back(value_classes[i]);
    }
  }
  // Parallel copies: read every source before writing any destination.
  if (copies.size() == 1) {
    Emit(std::string("mov") + MovType(classes[0]) + " " + copies[0].first + ", " + copies[0].second);
    return;
  }
  std::vector<std::string> temps;
  for (size_t i = 0; i < copies.size(); ++i) temps.push_back(Mov(classes[i], copies[i].second));
  for (size_t i = 0; i < copies.size(); ++i) {
    Emit(std::string("mov") + MovType(classes[i]) + " " + copies[i].first + ", " + temps[i]);
  }
}

void Translator::TranslateFunction(const SpirvFunction& function, const std::vector<Value>& arguments,
                                   std::vector<std::string>* result_regs, uint32_t result_type) {
  if (frames_.size() > 64) Refuse("calls nested more than 64 deep");
  Frame frame;
  frame.function = &function;
  if (!frames_.empty()) {
    frame.prefix = std::to_string(++inline_count_) + "_";
    frame.return_label = "$R" + std::to_string(inline_count_);
    frame.return_type = result_type;
  }
  for (size_t i = 0; i < function.parameters.size(); ++i) frame.values[function.parameters[i]] = arguments.at(i);
  for (const SpirvBlock& block : function.blocks) frame.blocks[block.label] = &block;
  frames_.push_back(std::move(frame));
  if (result_regs != nullptr && Type(result_type).kind != SpirvType::Kind::kVoid) {
    if (Type(result_type).kind == SpirvType::Kind::kPointer) {
      frames_.back().return_regs.push_back(NewReg(RegClass::kB64));  // the returned pointer's address
    } else {
      for (uint32_t s : ScalarTypes(result_type)) frames_.back().return_regs.push_back(NewReg(ClassOf(s)));
    }
    *result_regs = frames_.back().return_regs;
  }
  if (!frames_.back().return_label.empty()) Comment("inlined " + module_.Name(function.id));
  for (const SpirvBlock& block : function.blocks) {
    *out_ += BlockLabel(block.label) + ":\n";
    TranslateBlockBody(block);
  }
  if (!frames_.back().return_label.empty()) *out_ += frames_.back().return_label + ":\n";
  frames_.pop_back();
}

void Translator::TranslateBlockBody(const SpirvBlock& block) {
  Frame& frame = frames_.back();
  for (const SpirvInstruction* inst : block.instructions) {
    current_ = inst;
    if (inst->opcode == spv::OpPhi) {
      std::vector<std::string>& regs = frame.phi_regs[inst->result_id];
      const SpirvType& t = Type(inst->type_id);
      if (regs.empty()) {
        if (t.kind == SpirvType::Kind::kPointer) {
          regs.push_back(NewReg(RegClass::kB64));
        } else {
          for (uint32_t s : ScalarTypes(inst->type_id)) regs.push_back(NewReg(ClassOf(s)));
        }
      }
      Value v;
      if (t.kind == SpirvType::Kind::kPointer) {
        // The pointer's space and layout come from the first incoming value defined so far.
        Pointer p;
        bool found = false;
        for (size_t i = 0; i + 1 < inst->OperandCount() && !found; i += 2) {
          const uint32_t incoming = inst->Operand(i);
          auto it = frames_.back().values.find(incoming);
          if (it != frames_.back().values.end() && it->second.pointer) {
            p = *it->second.pointer;
            found = true;
          }
          if (!found) {
            auto g = globals_.find(incoming);
            if (g != globals_.end() && g->second.pointer) {
              p = *g->second.pointer;
              found = true;
            }
          }
        }
        if (!found) p = PointerOfType(inst->type_id, regs[0]);  // from its type alone
        if (p.space == Space::kParam || p.builtin >= 0 || p.descriptor_resource >= 0) {
          Refuse(*inst, "a phi of push-constant, builtin or descriptor-array pointers");
        }
        p.base = regs[0];
        p.offset = 0;
        p.resource = -1;
        v.pointer = p;
      } else {
        v.scalars = regs;
      }
      Set(inst->result_id, std::move(v));
      continue;
    }
    switch (inst->opcode) {
      case spv::OpBranch:
      case spv::OpBranchConditional:
      case spv::OpSwitch:
      case spv::OpReturn:
      case spv::OpReturnValue:
      case spv::OpUnreachable:
      case spv::OpKill:
      case spv::OpTerminateInvocation:
        TranslateTerminator(block, *inst);
        break;
      default:
        TranslateInstruction(*inst);
        break;
    }
  }
  current_ = nullptr;
}

void Translator::TranslateTerminator(const SpirvBlock& block, const SpirvInstruction& inst) {
  Frame& frame = frames_.back();
  auto has_phis = [&](uint32_t label) {
    const SpirvBlock* b = frame.blocks.at(label);
    return !b->instructions.empty() && b->instructions[0]->opcode == spv::OpPhi;
  };
  // Branches to targets with phis go through an edge block that copies the phi values.
  std::vector<std::pair<std::string, uint32_t>> edges;
  auto edge_to = [&](uint32_t target) -> std::string {
    if (!has_phis(target)) return BlockLabel(target);
    for (const auto& [label, t] : edges) {
      if (t == target) return label;
    }
    const std::string label = NewLabel("edge");
    edges.push_back({label, target});
    return label;
  };
  switch (inst.opcode) {
    case spv::OpBranch:
      EdgeCopies(block.label, inst.Operand(0));
      Emit("bra " + BlockLabel(inst.Operand(0)));
      return;
    case spv::OpBranchConditional: {
      const uint32_t if_true = inst.Operand(1), if_false = inst.Operand(2);
      if (if_true == if_false) {
        EdgeCopies(block.label, if_true);
        Emit("bra " + BlockLabel(if_true));
        return;
      }
      const std::string condition = Get(inst.Operand(0)).scalars.at(0);
      Emit("@" + condition + " bra " + edge_to(if_true));
      Emit("bra " + edge_to(if_false));
      break;
    }
    case spv::OpSwitch: {
      const Value& selector = Get(inst.Operand(0));
      const std::string& reg = selector.scalars.at(0);
      const bool wide = reg.rfind("%rd", 0) == 0;
      const size_t literal_words = wide ? 2 : 1;
      for (size_t i = 2; i + literal_words < inst.OperandCount() + 1; i += literal_words + 1) {
        uint64_t literal = inst.Operand(i);
        if (wide) literal |= uint64_t{inst.Operand(i + 1)} << 32;
        const uint32_t target = inst.Operand(i + literal_words);
        const std::string is = NewReg(RegClass::kPred);
        Emit(std::string("setp.eq") + (wide ? ".u64 " : ".u32 ") + is + ", " + reg + ", " +
             (wide ? "0x" + Hex(literal, 16) : std::to_string(literal)));
        Emit("@" + is + " bra " + edge_to(target));
      }
      Emit("bra " + edge_to(inst.Operand(1)));
      break;
    }
    case spv::OpReturn:
      if (frame.return_label.empty()) {
        Emit("ret");
      } else {
        Emit("bra " + frame.return_label);
      }
      return;
    case spv::OpReturnValue: {
      const Value value = Get(inst.Operand(0));
      const std::vector<std::string> scalars = StoredScalars(value);
      for (size_t i = 0; i < frame.return_regs.size(); ++i) {
        const RegClass c = value.pointer ? RegClass::kB64 : ClassOf(ScalarTypes(frame.return_type)[i]);
        Emit(std::string("mov") + MovType(c) + " " + frame.return_regs[i] + ", " + scalars[i]);
      }
      Emit("bra " + frame.return_label);
      return;
    }
    case spv::OpUnreachable:
      Emit("ret");  // never reached: leaving is as good as anything
      return;
    default:
      Refuse(inst, "not a compute shader's terminator");
  }
  for (const auto& [label, target] : edges) {
    *out_ += label + ":\n";
    EdgeCopies(block.label, target);
    Emit("bra " + BlockLabel(target));
  }
}

void Translator::TranslateInstruction(const SpirvInstruction& inst) {
  current_ = &inst;
  switch (inst.opcode) {
    case spv::OpNop:
    case spv::OpSelectionMerge:
    case spv::OpLoopMerge:
    case spv::OpLine:
    case spv::OpNoLine:
    case spv::OpName:
      return;
    case spv::OpVariable: {
      const uint32_t pointee = Type(inst.type_id).element;
      const Layout l = NaturalLayout(pointee);
      Pointer p;
      p.space = Space::kLocal;
      p.pointee = pointee;
      p.base = Identifier(module_.Name(inst.result_id)) + "_" + std::to_string(++local_count_);
      declarations_ += "\t.local .align 16 .b8 " + p.base + "[" + std::to_string(std::max<uint64_t>(l.size, 1)) + "];\n";
      if (inst.OperandCount() > 1) {
        const Value init = Get(inst.Operand(1));
        size_t next = 0;
        StoreFrom(p, pointee, 0, StoredScalars(init), &next);
      }
      Value v;
      v.pointer = p;
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpLoad: {
      const Value& ptr = Get(inst.Operand(0));
      if (!ptr.pointer) Refuse(inst, "a load through a value that is not a pointer");
      const Pointer p = *ptr.pointer;
      Value v;
      if (!p.handle.empty()) {
        v.scalars = {p.handle};  // an image, sampler or combined image sampler descriptor
      } else if (p.builtin >= 0) {
        v = LoadBuiltin(inst, static_cast<spv::BuiltIn>(p.builtin));
        if (p.component >= 0) v.scalars = {v.scalars.at(static_cast<size_t>(p.component))};
      } else if (Type(inst.type_id).kind == SpirvType::Kind::kPointer) {
        std::vector<std::string> address;
        LoadInto(p, inst.type_id, 0, &address);
        v.pointer = PointerOfType(inst.type_id, address.at(0));
      } else {
        (void)ScalarTypes(inst.type_id);  // refuses values too large for registers
        LoadInto(p, inst.type_id, 0, &v.scalars);
      }
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpStore: {
      const Pointer p = *Get(inst.Operand(0)).pointer;
      const Value value = Get(inst.Operand(1));
      size_t next = 0;
      StoreFrom(p, p.pointee, 0, StoredScalars(value), &next);
      return;
    }
    case spv::OpCopyMemory: {
      const Pointer to = *Get(inst.Operand(0)).pointer;
      const Pointer from = *Get(inst.Operand(1)).pointer;
      (void)ScalarTypes(from.pointee);  // copied through registers: refuses what does not fit
      std::vector<std::string> scalars;
      LoadInto(from, from.pointee, 0, &scalars);
      size_t next = 0;
      StoreFrom(to, to.pointee, 0, scalars, &next);
      return;
    }
    case spv::OpAccessChain:
    case spv::OpInBoundsAccessChain:
      Set(inst.result_id, AccessChain(inst, false));
      return;
    case spv::OpPtrAccessChain:
    case spv::OpInBoundsPtrAccessChain:
      Set(inst.result_id, AccessChain(inst, true));
      return;
    case spv::OpArrayLength: {
      Value v;
      v.scalars.push_back(ArrayLengthOf(inst));
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpFunctionCall: {
      auto it = module_.functions.find(inst.Operand(0));
      if (it == module_.functions.end()) Refuse(inst, "a call of an unknown function");
      std::vector<Value> arguments;
      for (size_t i = 1; i < inst.OperandCount(); ++i) arguments.push_back(Get(inst.Operand(i)));
      std::vector<std::string> result;
      TranslateFunction(it->second, arguments, &result, inst.type_id);
      current_ = &inst;
      Value v;
      if (Type(inst.type_id).kind == SpirvType::Kind::kPointer) {
        v.pointer = PointerOfType(inst.type_id, result.at(0));  // the returned address
      } else {
        v.scalars = result;
      }
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpConvertPtrToU: {  // a physical pointer's address (PhysicalStorageBuffer64)
      const Value& pointer = Get(inst.Operand(0));
      if (!pointer.pointer) Refuse(inst, "an operand that is not a pointer");
      std::string address = Materialize(*pointer.pointer);
      if (ScalarWidth(inst.type_id) != 64) address = Wrap(inst.type_id, Op1(RegClass::kB32, "cvt.u32.u64", address));
      Value v;
      v.scalars.push_back(address);
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpConvertUToPtr: {
      std::string address = Get(inst.Operand(0)).scalars.at(0);
      if (ScalarWidth(ResultType(inst.Operand(0))) != 64) address = Op1(RegClass::kB64, "cvt.u64.u32", address);
      Value v;
      v.pointer = PointerOfType(inst.type_id, address);
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpPtrDiff: {
      Value v;
      v.scalars.push_back(PointerDifference(inst));
      Set(inst.result_id, std::move(v));
      return;
    }
    case spv::OpExtInst: {
      const std::string& set = module_.ext_inst_sets.at(inst.Operand(0));
      if (set.rfind("NonSemantic.", 0) == 0) return;
      if (set != "GLSL.std.450") Refuse(inst, "extended instruction set " + set);
      if (GlslRunsWidened(inst)) {
        TranslateWidened(inst, 2, &Translator::TranslateGlsl);
      } else {
        TranslateGlsl(inst);
      }
      return;
    }
    default:
      break;
  }
  if (TranslateArithmetic(inst) || TranslateComposite(inst) || TranslateConversion(inst) ||
      TranslateAtomic(inst) || TranslateBarrier(inst) || TranslateSubgroup(inst) || TranslateImage(inst)) {
    return;
  }
  Refuse(inst, "not translated to PTX yet");
}

// --- the whole kernel ----------------------------------------------------------------------------

Translation Translator::Run() {
  try {
    if (!module_.capabilities_refused.empty()) Refuse(module_.capabilities_refused[0] + " are not translated");
    for (spv::ExecutionMode mode : entry_point_->other_modes) {
      if (mode == spv::ExecutionModeDenormFlushToZero || mode == spv::ExecutionModeRoundingModeRTZ ||
          mode == spv::ExecutionModeSignedZeroInfNanPreserve || mode == spv::ExecutionModeDenormPreserve ||
          mode == spv::ExecutionModeRoundingModeRTE) {
        Refuse("execution mode " + std::to_string(mode) + " is not translated");
      }
    }
    // The workgroup size: a WorkgroupSize-decorated constant, else LocalSizeId, else LocalSize.
    for (int i = 0; i < 3; ++i) {
      result_.block_size[i] = entry_point_->local_size[i];
      if (entry_point_->local_size_ids[i] != 0) {
        std::optional<uint64_t> v = EvaluateConstantInteger(entry_point_->local_size_ids[i]);
        if (!v) Refuse("a LocalSizeId that is a specialization-constant expression");
        result_.block_size[i] = static_cast<uint32_t>(*v);
      }
    }
    for (const auto& [id, decorations] : module_.decorations) {
      if (decorations.Get(spv::DecorationBuiltIn) != spv::BuiltInWorkgroupSize) continue;
      auto it = module_.constants.find(id);
      if (it == module_.constants.end()) continue;
      for (int i = 0; i < 3; ++i) {
        std::optional<uint64_t> v = EvaluateConstantInteger(it->second.constituents.at(static_cast<size_t>(i)));
        if (!v) Refuse("a WorkgroupSize that is a specialization-constant expression");
        result_.block_size[i] = static_cast<uint32_t>(*v);
      }
    }
    DeclareInterface();
    ZeroSharedVariables();
    out_ = &body_;
    frames_.clear();
    TranslateFunction(module_.functions.at(entry_point_->function), {}, nullptr, 0);
  } catch (const Untranslatable& e) {
    Translation failed;
    failed.error = e.what();
    return failed;
  } catch (const std::exception& e) {  // a malformed module the reader did not catch
    Translation failed;
    failed.error = std::string("internal error while translating") +
                   (current_ != nullptr ? std::string(" ") + OpcodeName(current_->opcode) : std::string()) + ": " + e.what();
    return failed;
  }
  result_.kernel_name = Identifier(entry_);
  result_.shared_bytes = static_cast<uint32_t>(shared_bytes_);
  std::string text;
  text += "// Translated from SPIR-V by vksim's spirv_to_ptx (entry point " + entry_ + ")\n";
  text += ".version 8.0\n.target sm_90\n.address_size 64\n\n";
  text += ".visible .entry " + result_.kernel_name + "(";
  for (size_t i = 0; i < parameter_text_.size(); ++i) {
    std::string line = parameter_text_[i];
    std::string comment;
    if (size_t c = line.find("  //"); c != std::string::npos) {
      comment = line.substr(c);
      line = line.substr(0, c);
    }
    text += "\n\t" + line + (i + 1 < parameter_text_.size() ? "," : "") + comment;
  }
  text += "\n)\n.reqntid " + std::to_string(result_.block_size[0]) + ", " + std::to_string(result_.block_size[1]) +
          ", " + std::to_string(result_.block_size[2]) + "\n{\n";
  for (size_t c = 0; c < 6; ++c) {
    if (reg_count_[c] == 0) continue;
    text += std::string("\t.reg ") + RegType(static_cast<RegClass>(c)) + " " + kRegPrefix[c] + "<" +
            std::to_string(reg_count_[c] + 1) + ">;\n";
  }
  text += declarations_;
  text += "\n";
  text += prologue_;
  text += body_;
  text += "}\n";
  result_.ptx = std::move(text);
  return result_;
}

Translation TranslateCompute(std::span<const uint32_t> words, std::string_view entry,
                             std::span<const SpecializationValue> specialization,
                             const TranslateOptions& options) {
  ReadResult read = ReadSpirvModule(words, entry);
  if (read.module == nullptr) {
    Translation failed;
    failed.error = read.error;
    return failed;
  }
  Translator translator(*read.module, entry, specialization, options);
  return translator.Run();
}

}  // namespace vksim::spirv_to_ptx
