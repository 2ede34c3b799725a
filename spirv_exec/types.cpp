#include "spirv_exec/types.h"

#include <algorithm>
#include <limits>

#include <spirv/unified1/spirv.hpp11>

namespace vksim::spirv_exec {
namespace {

uint32_t Arg(const Decoration* d, uint32_t fallback = 0) {
  return (d != nullptr && !d->args.empty()) ? d->args[0] : fallback;
}

// Leaf counts saturate just past the register limit, so no count can wrap.
uint64_t SaturatingProduct(uint64_t a, uint64_t b) {
  return (b != 0 && a > (kMaxRegisterLeaves + 1) / b) ? kMaxRegisterLeaves + 1 : std::min(a * b, kMaxRegisterLeaves + 1);
}
uint64_t SaturatingSum(uint64_t a, uint64_t b) { return std::min(a + b, kMaxRegisterLeaves + 1); }

}  // namespace

std::string TypeTable::Build(const Module& m) {
  module_ = &m;
  types_.assign(m.bound, Type{});
  is_type_.assign(m.bound, false);
  auto constant_value = [&](uint32_t id, uint64_t& out) -> bool {
    const Inst* def = id < m.bound ? m.global_defs[id] : nullptr;
    if (def == nullptr || static_cast<spv::Op>(def->opcode()) != spv::Op::OpConstant) return false;
    out = def->word(3);
    if (def->in.count > 4) out |= uint64_t{def->word(4)} << 32;
    return true;
  };
  // Appends the register leaves of `part` to `t` (only for types with a register form).
  auto append_leaves = [this](Type& t, uint32_t part) {
    const auto& e = types_[part].regs.leaf_sizes;
    t.regs.leaf_sizes.insert(t.regs.leaf_sizes.end(), e.begin(), e.end());
  };
  for (const Inst& inst : m.globals) {
    const auto op = static_cast<spv::Op>(inst.opcode());
    const uint32_t id = inst.word(1);
    if (id >= m.bound) continue;
    Type t;
    switch (op) {
      case spv::Op::OpTypeVoid: t.cls = TypeClass::kVoid; break;
      case spv::Op::OpTypeBool:
        t.cls = TypeClass::kBool;
        t.regs.leaf_sizes = {1};
        t.register_leaves = 1;
        break;
      case spv::Op::OpTypeInt:
        t.cls = TypeClass::kInt;
        t.width = inst.word(2);
        t.is_signed = inst.word(3) != 0;
        t.regs.leaf_sizes = {static_cast<uint8_t>(t.width / 8)};
        t.register_leaves = 1;
        break;
      case spv::Op::OpTypeFloat:
        t.cls = TypeClass::kFloat;
        t.width = inst.word(2);
        t.regs.leaf_sizes = {static_cast<uint8_t>(t.width / 8)};
        t.register_leaves = 1;
        break;
      case spv::Op::OpTypeVector:
      case spv::Op::OpTypeMatrix: {
        t.cls = op == spv::Op::OpTypeVector ? TypeClass::kVector : TypeClass::kMatrix;
        t.element = inst.word(2);
        t.count = inst.word(3);
        t.register_leaves = types_[t.element].register_leaves * t.count;
        for (uint32_t i = 0; i < t.count; ++i) append_leaves(t, t.element);
        break;
      }
      case spv::Op::OpTypeArray: {
        t.cls = TypeClass::kArray;
        t.element = inst.word(2);
        uint64_t length = 0;
        if (!constant_value(inst.word(3), length)) {
          return "array length of " + m.NameOf(id) + " is not a plain constant (unspecialized spec constant)";
        }
        if (length > std::numeric_limits<uint32_t>::max()) {
          return "array " + m.NameOf(id) + " has " + std::to_string(length) +
                 " elements; vksim supports at most 2^32 - 1 (more than any buffer range)";
        }
        t.count = static_cast<uint32_t>(length);
        t.array_stride = Arg(m.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::ArrayStride)));
        // Long arrays only ever live in memory: no per-element register table is built for them.
        t.register_leaves = SaturatingProduct(types_[t.element].register_leaves, t.count);
        if (t.HasRegisterForm()) {
          for (uint32_t i = 0; i < t.count; ++i) append_leaves(t, t.element);
        }
        break;
      }
      case spv::Op::OpTypeRuntimeArray:
        t.cls = TypeClass::kRuntimeArray;
        t.element = inst.word(2);
        t.array_stride = Arg(m.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::ArrayStride)));
        break;
      case spv::Op::OpTypeStruct:
        t.cls = TypeClass::kStruct;
        for (uint32_t i = 2; i < inst.in.count; ++i) {
          const uint32_t member = inst.word(i);
          t.members.push_back(member);
          t.register_leaves = SaturatingSum(t.register_leaves, types_[member].register_leaves);
        }
        if (t.HasRegisterForm()) {
          for (uint32_t member : t.members) append_leaves(t, member);
        }
        t.is_block = m.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Block)) != nullptr;
        t.is_buffer_block = m.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::BufferBlock)) != nullptr;
        t.is_block = t.is_block || t.is_buffer_block;
        break;
      case spv::Op::OpTypePointer:
        t.cls = TypeClass::kPointer;
        t.storage = inst.word(2);
        t.element = inst.word(3);
        t.regs.leaf_sizes = {8};
        t.register_leaves = 1;
        t.array_stride = Arg(m.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::ArrayStride)));
        break;
      case spv::Op::OpTypeForwardPointer:
        continue;
      case spv::Op::OpTypeFunction: t.cls = TypeClass::kFunction; break;
      case spv::Op::OpTypeImage:
        // A register holds the lane's simt::ShaderImage pointer (select_image.cpp).
        t.cls = TypeClass::kOpaque;
        t.opaque = OpaqueKind::kImage;
        t.image = {inst.word(3), inst.word(4), inst.word(5) != 0, inst.word(6) != 0, inst.word(7),
                   inst.word(8), inst.word(2)};
        t.regs.leaf_sizes = {8};
        t.register_leaves = 1;
        break;
      case spv::Op::OpTypeSampler:
        t.cls = TypeClass::kOpaque;
        t.opaque = OpaqueKind::kSampler;
        t.regs.leaf_sizes = {8};  // the lane's simt::ShaderSampler pointer
        t.register_leaves = 1;
        break;
      case spv::Op::OpTypeSampledImage:
        t.cls = TypeClass::kOpaque;
        t.opaque = OpaqueKind::kSampledImage;
        t.element = inst.word(2);
        t.regs.leaf_sizes = {8, 8};  // image pointer, then sampler pointer
        t.register_leaves = 2;
        break;
      case spv::Op::OpTypeOpaque: case spv::Op::OpTypeAccelerationStructureKHR:
        t.cls = TypeClass::kOpaque;
        break;
      default:
        continue;  // not a type
    }
    t.regs.prefix.resize(t.regs.leaf_sizes.size() + 1);
    t.regs.prefix[0] = 0;
    for (size_t k = 0; k < t.regs.leaf_sizes.size(); ++k) t.regs.prefix[k + 1] = t.regs.prefix[k] + t.regs.leaf_sizes[k];
    types_[id] = std::move(t);
    is_type_[id] = true;
  }
  return {};
}

const Type& TypeTable::Scalar(uint32_t id) const { return types_[ScalarId(id)]; }

uint32_t TypeTable::ScalarId(uint32_t id) const {
  while (types_[id].cls == TypeClass::kVector || types_[id].cls == TypeClass::kMatrix) id = types_[id].element;
  return id;
}

uint32_t TypeTable::Components(uint32_t id) const {
  return types_[id].cls == TypeClass::kVector ? types_[id].count : 1;
}

uint32_t TypeTable::MemAlign(uint32_t id) const {
  const Type& t = types_[id];
  switch (t.cls) {
    case TypeClass::kBool: return 1;
    case TypeClass::kInt: case TypeClass::kFloat: return t.width / 8;
    case TypeClass::kPointer: return 8;
    case TypeClass::kVector: case TypeClass::kMatrix: case TypeClass::kArray: case TypeClass::kRuntimeArray:
      return MemAlign(t.element);
    case TypeClass::kStruct: {
      uint32_t a = 1;
      for (uint32_t mbr : t.members) a = std::max(a, MemAlign(mbr));
      return a;
    }
    case TypeClass::kVoid: case TypeClass::kFunction: case TypeClass::kOpaque: return 1;
  }
  return 1;
}

uint64_t TypeTable::ElementStride(uint32_t id) const {
  const Type& t = types_[id];
  if (t.array_stride != 0) return t.array_stride;
  const uint64_t size = MemSize(t.element);
  const uint64_t align = MemAlign(t.element);
  return (size + align - 1) / align * align;
}

uint64_t TypeTable::MemberOffset(uint32_t struct_id, uint32_t member) const {
  const Decoration* d = module_->FindMemberDecoration(struct_id, member, static_cast<uint32_t>(spv::Decoration::Offset));
  if (d != nullptr) return Arg(d);
  // Natural packing: each member aligned to its own alignment.
  const Type& t = types_[struct_id];
  uint64_t offset = 0;
  for (uint32_t i = 0; i <= member && i < t.members.size(); ++i) {
    const uint64_t align = MemAlign(t.members[i]);
    offset = (offset + align - 1) / align * align;
    if (i == member) return offset;
    offset += MemSize(t.members[i], MemberContext(struct_id, i));
  }
  return offset;
}

LayoutContext TypeTable::MemberContext(uint32_t struct_id, uint32_t member) const {
  LayoutContext ctx;
  ctx.matrix_stride = Arg(module_->FindMemberDecoration(struct_id, member, static_cast<uint32_t>(spv::Decoration::MatrixStride)));
  ctx.row_major = module_->FindMemberDecoration(struct_id, member, static_cast<uint32_t>(spv::Decoration::RowMajor)) != nullptr;
  return ctx;
}

uint64_t TypeTable::MemSize(uint32_t id, const LayoutContext& ctx) const {
  const Type& t = types_[id];
  switch (t.cls) {
    case TypeClass::kBool: return 1;
    case TypeClass::kInt: case TypeClass::kFloat: return t.width / 8;
    case TypeClass::kPointer: return 8;
    case TypeClass::kVector: {
      const uint64_t comp = MemSize(t.element);
      if (ctx.component_stride != 0) return ctx.component_stride * (t.count - 1) + comp;
      return comp * t.count;
    }
    case TypeClass::kMatrix: {
      const Type& column = types_[t.element];
      const uint64_t comp = MemSize(column.element);
      if (ctx.matrix_stride == 0) return MemSize(t.element) * t.count;
      if (ctx.row_major) return uint64_t{ctx.matrix_stride} * (column.count - 1) + comp * t.count;
      return uint64_t{ctx.matrix_stride} * (t.count - 1) + MemSize(t.element);
    }
    case TypeClass::kArray: return ElementStride(id) * t.count;
    case TypeClass::kRuntimeArray: return 0;
    case TypeClass::kStruct: {
      uint64_t end = 0;
      for (uint32_t i = 0; i < t.members.size(); ++i) {
        end = std::max(end, MemberOffset(id, i) + MemSize(t.members[i], MemberContext(id, i)));
      }
      const uint64_t align = MemAlign(id);
      return (end + align - 1) / align * align;
    }
    case TypeClass::kVoid: case TypeClass::kFunction: case TypeClass::kOpaque: return 0;
  }
  return 0;
}

void TypeTable::AppendMemLeaves(uint32_t id, const LayoutContext& ctx, uint64_t base, uint32_t reg_base,
                                std::vector<MemLeaf>& out) const {
  const Type& t = types_[id];
  switch (t.cls) {
    case TypeClass::kBool: case TypeClass::kInt: case TypeClass::kFloat: case TypeClass::kPointer:
      out.push_back(MemLeaf{static_cast<uint32_t>(base), reg_base, t.regs.leaf_sizes[0]});
      return;
    case TypeClass::kVector: {
      const uint32_t comp = types_[t.element].regs.leaf_sizes[0];
      const uint64_t stride = ctx.component_stride != 0 ? ctx.component_stride : comp;
      for (uint32_t i = 0; i < t.count; ++i) {
        out.push_back(MemLeaf{static_cast<uint32_t>(base + i * stride), reg_base + i * comp, comp});
      }
      return;
    }
    case TypeClass::kMatrix: {
      const Type& column = types_[t.element];
      const uint32_t comp = types_[column.element].regs.leaf_sizes[0];
      const uint64_t stride = ctx.matrix_stride != 0 ? ctx.matrix_stride : uint64_t{comp} * column.count;
      for (uint32_t c = 0; c < t.count; ++c) {
        LayoutContext col;
        uint64_t col_base = base + c * stride;
        if (ctx.row_major && ctx.matrix_stride != 0) {
          col_base = base + uint64_t{c} * comp;
          col.component_stride = ctx.matrix_stride;
        }
        AppendMemLeaves(t.element, col, col_base, reg_base + c * column.regs.lane_bytes(), out);
      }
      return;
    }
    case TypeClass::kArray: {
      const uint64_t stride = ElementStride(id);
      const uint32_t elem_bytes = types_[t.element].regs.lane_bytes();
      for (uint32_t i = 0; i < t.count; ++i) AppendMemLeaves(t.element, ctx, base + i * stride, reg_base + i * elem_bytes, out);
      return;
    }
    case TypeClass::kStruct: {
      uint32_t reg = reg_base;
      for (uint32_t i = 0; i < t.members.size(); ++i) {
        AppendMemLeaves(t.members[i], MemberContext(id, i), base + MemberOffset(id, i), reg, out);
        reg += types_[t.members[i]].regs.lane_bytes();
      }
      return;
    }
    case TypeClass::kRuntimeArray: case TypeClass::kVoid: case TypeClass::kFunction: case TypeClass::kOpaque:
      return;
  }
}

std::string TypeTable::RegisterLimitMessage(uint32_t id) const {
  const std::string leaves = types_[id].register_leaves > kMaxRegisterLeaves
                                 ? "more than " + std::to_string(kMaxRegisterLeaves)
                                 : std::to_string(types_[id].register_leaves);
  return "a value of type " + Describe(id) + " would hold " + leaves +
         " scalars in registers, past vksim's limit of " + std::to_string(kMaxRegisterLeaves) +
         " scalars per register value (kMaxRegisterLeaves); such a type can live only in memory, "
         "reached element by element through access chains";
}

std::string TypeTable::Describe(uint32_t id) const {
  const Type& t = types_[id];
  switch (t.cls) {
    case TypeClass::kVoid: return "void";
    case TypeClass::kBool: return "bool";
    case TypeClass::kInt: return (t.is_signed ? "int" : "uint") + std::to_string(t.width);
    case TypeClass::kFloat: return "float" + std::to_string(t.width);
    case TypeClass::kVector: return Describe(t.element) + "x" + std::to_string(t.count);
    case TypeClass::kMatrix: return "mat" + std::to_string(t.count) + "<" + Describe(t.element) + ">";
    case TypeClass::kArray: return Describe(t.element) + "[" + std::to_string(t.count) + "]";
    case TypeClass::kRuntimeArray: return Describe(t.element) + "[]";
    case TypeClass::kStruct: return "struct " + module_->NameOf(id);
    case TypeClass::kPointer: return "pointer to " + Describe(t.element);
    case TypeClass::kFunction: return "function";
    case TypeClass::kOpaque: return "opaque";
  }
  return "?";
}

}  // namespace vksim::spirv_exec
