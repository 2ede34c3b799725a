// Module -> Program: constants, variables and their memory roots, block
// order, control flow, and instruction selection through the per-family selectors.
//
// Block order (used by the warp scheduler, warp.h): a reverse post-order of each function's
// CFG with back edges removed and, for every loop, an extra edge from its continue target to
// its merge block, so that lanes leaving a loop wait at the merge until every other lane has
// left too. For a structured CFG this order puts every merge block after all the blocks of its
// construct, which is what makes lanes reconverge there.
#include "spirv_exec/program_builder.h"

#include "spirv_exec/optimizer_guards.h"

#include <algorithm>
#include <cstring>
#include <functional>
#include <optional>
#include <set>
#include <span>

#include <spirv/unified1/spirv.hpp11>

#include "simt/control_flow.h"
#include "spirv_exec/builtins.h"

namespace vksim::spirv_exec {
namespace {

constexpr uint32_t kRegAlign = 32;

uint32_t AlignUp(uint32_t v, uint32_t a) { return (v + a - 1) / a * a; }

simt::MemorySpace SpaceOf(uint32_t storage) {
  switch (static_cast<spv::StorageClass>(storage)) {
    case spv::StorageClass::StorageBuffer: return simt::MemorySpace::kGlobal;
    case spv::StorageClass::Uniform: return simt::MemorySpace::kConstant;
    case spv::StorageClass::PushConstant: return simt::MemorySpace::kParameter;
    case spv::StorageClass::Workgroup: return simt::MemorySpace::kWorkgroup;
    case spv::StorageClass::Input: return simt::MemorySpace::kInvocation;
    case spv::StorageClass::PhysicalStorageBuffer: return simt::MemorySpace::kGlobal;
    default: return simt::MemorySpace::kInvocation;
  }
}

}  // namespace

uint32_t ProgramBuilder::Reg(uint32_t id) {
  if (id < regs_.size() && regs_[id] != kNoReg) return regs_[id];
  if (error_.empty()) error_ = "internal: value " + module_.NameOf(id) + " has no register";
  return 0;
}

bool ProgramBuilder::ConstantValue(uint32_t id, uint64_t& value) const {
  const Inst* def = id < module_.bound ? module_.global_defs[id] : nullptr;
  if (def == nullptr) return false;
  switch (static_cast<spv::Op>(def->opcode())) {
    case spv::Op::OpConstant: {
      const Type& t = types_.Get(def->word(1));
      value = def->word(3);
      if (def->in.count > 4) value |= uint64_t{def->word(4)} << 32;
      if (t.cls == TypeClass::kInt && t.is_signed && t.width < 64) {  // sign-extend
        const uint32_t shift = 64 - t.width;
        value = static_cast<uint64_t>(static_cast<int64_t>(value << shift) >> shift);
      }
      return true;
    }
    case spv::Op::OpConstantTrue: value = 1; return true;
    case spv::Op::OpConstantFalse: case spv::Op::OpConstantNull: value = 0; return true;
    default: return false;
  }
}

PointerInfo ProgramBuilder::DynamicPointer(uint32_t pointer_type) const {
  const Type& t = types_.Get(pointer_type);
  PointerInfo info;
  info.pointee = t.element;
  info.storage = t.storage;
  info.space = SpaceOf(t.storage);
  return info;
}

bool ProgramBuilder::MergePointers(const Inst& inst, uint32_t result, std::span<const uint32_t> operands) {
  PointerInfo merged = DynamicPointer(inst.word(1));
  bool first = true;
  for (uint32_t id : operands) {
    const PointerInfo* p = Pointer(id);
    if (p == nullptr) continue;
    if (p->builtin != PointerInfo::kNotBuiltin || p->storage == static_cast<uint32_t>(spv::StorageClass::Input)) {
      program_.builtins_in_memory = true;  // the builtin is read through a per-lane pointer
    }
    if (first) {
      merged.ctx = p->ctx;
      merged.arrayed = p->arrayed;
      first = false;
    } else if (p->ctx.matrix_stride != merged.ctx.matrix_stride || p->ctx.row_major != merged.ctx.row_major ||
               p->ctx.component_stride != merged.ctx.component_stride || p->arrayed != merged.arrayed) {
      return Unsupported(inst, "choosing between pointers of different matrix layouts, or between a descriptor array and a single descriptor");
    }
  }
  pointers_[result] = merged;
  return true;
}

uint32_t ProgramBuilder::RegLayoutIndex(uint32_t type_id) {
  auto it = reg_layout_index_.find(type_id);
  if (it != reg_layout_index_.end()) return it->second;
  const auto index = static_cast<uint32_t>(program_.reg_layouts.size());
  program_.reg_layouts.push_back(types_.Get(type_id).regs);
  reg_layout_index_[type_id] = index;
  return index;
}

uint32_t ProgramBuilder::MemLayoutIndex(uint32_t type_id, const LayoutContext& ctx) {
  const auto key = std::make_tuple(type_id, ctx.matrix_stride, ctx.row_major, ctx.component_stride);
  auto it = mem_layout_index_.find(key);
  if (it != mem_layout_index_.end()) return it->second;
  MemLayout layout;
  // A memory layout maps leaves between memory and a register value, so a type without a
  // register form has none: no per-element table is ever built for a long array.
  if (!types_.Get(type_id).HasRegisterForm()) {
    if (error_.empty()) error_ = types_.RegisterLimitMessage(type_id);
    program_.mem_layouts.emplace_back();
    return static_cast<uint32_t>(program_.mem_layouts.size() - 1);
  }
  types_.AppendMemLeaves(type_id, ctx, 0, 0, layout.leaves);
  for (const MemLeaf& leaf : layout.leaves) layout.extent = std::max(layout.extent, leaf.mem_offset + leaf.size);
  layout.contiguous = layout.leaves.size() == 1;
  const auto index = static_cast<uint32_t>(program_.mem_layouts.size());
  program_.mem_layouts.push_back(std::move(layout));
  mem_layout_index_[key] = index;
  return index;
}

const PointerInfo* ProgramBuilder::Pointer(uint32_t id) const {
  auto it = pointers_.find(id);
  return it == pointers_.end() ? nullptr : &it->second;
}

Instr& ProgramBuilder::Emit(Handler handler, const Inst& src) {
  Instr in;
  in.run = handler;
  in.source = static_cast<uint32_t>(program_.sources.size());
  program_.sources.push_back(SourceRef{src.word_offset, src.opcode(), DescribeInst(module_, src)});
  const grammar::InstructionInfo* info = grammar::FindInstruction(src.opcode());
  const bool has_value = info != nullptr && info->has_result && info->has_result_type;
  source_results_.emplace_back(has_value ? src.word(2) : 0, has_value ? src.word(1) : 0);
  program_.code.push_back(in);
  return program_.code.back();
}

uint32_t ProgramBuilder::AllocateRegister(uint32_t type_id) {
  if (!types_.Get(type_id).HasRegisterForm()) {
    if (error_.empty()) error_ = types_.RegisterLimitMessage(type_id);
    return 0;
  }
  const uint32_t offset = next_reg_;
  next_reg_ = AlignUp(next_reg_ + std::max(1u, types_.Get(type_id).regs.lane_bytes()) * width(), kRegAlign);
  return offset;
}

uint32_t ProgramBuilder::AllocateScratch(uint32_t bytes) {
  scratch_bytes_ = std::max(scratch_bytes_, bytes);
  return 0;
}

bool ProgramBuilder::Fail(const Inst& src, const std::string& why) {
  if (error_.empty()) error_ = why + " (at " + DescribeInst(module_, src) + ")";
  return false;
}

bool ProgramBuilder::Unsupported(const Inst& src, const std::string& what) {
  std::string name = grammar::OpcodeName(src.opcode());
  return Fail(src, "vksim does not support " + name + (what.empty() ? "" : " " + what) + " yet");
}

uint32_t ProgramBuilder::AddRoot(const RootInfo& root) {
  program_.roots.push_back(root);
  return static_cast<uint32_t>(program_.roots.size() - 1);
}

bool ProgramBuilder::ResolveWorkgroupSize(const EntryPoint& entry) {
  if (program_.info.stage != ShaderStage::kCompute) {
    // Vertex and fragment invocations come in independent warps the launch fills.
    program_.info.workgroup_size = simt::Dim3{width(), 1, 1};
    program_.warps_per_workgroup = 1;
    return true;
  }
  simt::Dim3 size{1, 1, 1};
  bool found = false;
  auto modes = module_.execution_modes.find(entry.function);
  if (modes != module_.execution_modes.end()) {
    for (const ExecutionMode& mode : modes->second) {
      const auto m = static_cast<spv::ExecutionMode>(mode.mode);
      if ((m == spv::ExecutionMode::LocalSize || m == spv::ExecutionMode::LocalSizeId) && mode.args.size() == 3) {
        uint64_t v[3] = {mode.args[0], mode.args[1], mode.args[2]};
        if (mode.args_are_ids) {
          for (int i = 0; i < 3; ++i) {
            if (!ConstantValue(mode.args[i], v[i])) {
              error_ = "LocalSizeId operand is not a constant";
              return false;
            }
          }
        }
        size = {static_cast<uint32_t>(v[0]), static_cast<uint32_t>(v[1]), static_cast<uint32_t>(v[2])};
        found = true;
      }
    }
  }
  // A constant decorated BuiltIn WorkgroupSize overrides the execution mode.
  for (const Inst& g : module_.globals) {
    const auto op = static_cast<spv::Op>(g.opcode());
    if (op != spv::Op::OpConstantComposite) continue;
    const Decoration* d = module_.FindDecoration(g.word(2), static_cast<uint32_t>(spv::Decoration::BuiltIn));
    if (d == nullptr || d->args.empty() || d->args[0] != static_cast<uint32_t>(spv::BuiltIn::WorkgroupSize)) continue;
    uint64_t v[3];
    for (int i = 0; i < 3; ++i) {
      if (!ConstantValue(g.word(3 + i), v[i])) {
        error_ = "WorkgroupSize components are not constants";
        return false;
      }
    }
    size = {static_cast<uint32_t>(v[0]), static_cast<uint32_t>(v[1]), static_cast<uint32_t>(v[2])};
    found = true;
  }
  if (!found) {
    error_ = "the entry point declares no workgroup size (LocalSize)";
    return false;
  }
  if (size.Volume() == 0 || size.Volume() > 1024 || size.x > 1024 || size.y > 1024 || size.z > 64) {
    error_ = "workgroup size " + std::to_string(size.x) + "x" + std::to_string(size.y) + "x" +
             std::to_string(size.z) + " is outside vksim's limits (1024 invocations; 1024,1024,64)";
    return false;
  }
  program_.info.workgroup_size = size;
  program_.warps_per_workgroup = static_cast<uint32_t>((size.Volume() + width() - 1) / width());
  return true;
}

bool ProgramBuilder::AllocateConstants() {
  // Leaf values of every constant, so composites can be assembled from their parts.
  std::unordered_map<uint32_t, std::vector<uint64_t>> leaves;
  std::vector<std::pair<uint32_t, uint32_t>> placed;  // id, type
  for (const Inst& g : module_.globals) {
    const auto op = static_cast<spv::Op>(g.opcode());
    std::vector<uint64_t> values;
    uint32_t type = g.word(1), id = g.word(2);
    switch (op) {
      case spv::Op::OpConstant: {
        uint64_t v = g.word(3);
        if (g.in.count > 4) v |= uint64_t{g.word(4)} << 32;
        values.push_back(v);
        break;
      }
      case spv::Op::OpConstantTrue: values.push_back(1); break;
      case spv::Op::OpConstantFalse: values.push_back(0); break;
      case spv::Op::OpConstantNull: case spv::Op::OpUndef:
        values.assign(types_.Get(type).regs.leaf_sizes.size(), 0);
        break;
      case spv::Op::OpConstantComposite:
        for (uint32_t i = 3; i < g.in.count; ++i) {
          auto it = leaves.find(g.word(i));
          if (it == leaves.end()) {
            error_ = "constant composite " + module_.NameOf(id) + " uses a non-constant";
            return false;
          }
          values.insert(values.end(), it->second.begin(), it->second.end());
        }
        break;
      case spv::Op::OpSpecConstant: case spv::Op::OpSpecConstantTrue: case spv::Op::OpSpecConstantFalse:
      case spv::Op::OpSpecConstantComposite: case spv::Op::OpSpecConstantOp:
        error_ = "specialization constant " + module_.NameOf(id) + " was not folded (unsupported OpSpecConstantOp?)";
        return false;
      default:
        continue;
    }
    if (!types_.Get(type).HasRegisterForm()) {
      // A constant too long for a register (a null long array) is usable only as an initializer
      // of zeros (AllocateVariables); any other use reports the register limit.
      value_types_[id] = type;
      continue;
    }
    if (values.size() != types_.Get(type).regs.leaf_sizes.size()) {
      error_ = "internal: constant " + module_.NameOf(id) + " has the wrong number of leaves";
      return false;
    }
    value_types_[id] = type;
    leaves[id] = values;
    regs_[id] = AllocateRegister(type);
    placed.emplace_back(id, type);
    // A null (or undefined) pointer is 0: root 0, the null root, inside which nothing lies.
    if (types_.Get(type).cls == TypeClass::kPointer) pointers_[id] = DynamicPointer(type);
  }
  program_.constant_image.assign(next_reg_, std::byte{0});
  for (auto [id, type] : placed) {
    const RegLayout& layout = types_.Get(type).regs;
    const std::vector<uint64_t>& values = leaves[id];
    for (size_t k = 0; k < values.size(); ++k) {
      const uint32_t size = layout.leaf_sizes[k];
      std::byte* base = program_.constant_image.data() + regs_[id] + layout.prefix[k] * width();
      for (uint32_t l = 0; l < width(); ++l) std::memcpy(base + l * size, &values[k], size);
    }
  }
  return true;
}

bool ProgramBuilder::IsWorkgroupBlock(uint32_t pointee) const {
  const Type& t = types_.Get(pointee);
  return t.cls == TypeClass::kStruct && t.is_block;
}

bool ProgramBuilder::InitializerBytes(uint32_t pointee, uint32_t init, std::vector<std::byte>& bytes) {
  bytes.assign(types_.MemSize(pointee), std::byte{0});
  const Inst* def = init < module_.bound ? module_.global_defs[init] : nullptr;
  if (def != nullptr && static_cast<spv::Op>(def->opcode()) == spv::Op::OpConstantNull) return true;
  if (!types_.Get(pointee).HasRegisterForm()) {
    error_ = "the initializer of a variable: " + types_.RegisterLimitMessage(pointee);
    return false;
  }
  if (!HasReg(init)) {
    error_ = "the initializer of a variable of type " + types_.Describe(pointee) + " is not a constant vksim holds";
    return false;
  }
  std::vector<MemLeaf> leaves;
  types_.AppendMemLeaves(pointee, {}, 0, 0, leaves);
  const uint32_t src = Reg(init);
  for (const MemLeaf& leaf : leaves) {
    std::memcpy(bytes.data() + leaf.mem_offset, program_.constant_image.data() + src + leaf.reg_prefix * width(),
                leaf.size);
  }
  return true;
}

// Machine builtins (subgroup size, lane id) are computed in any stage; other Input variables
// of vertex and fragment entry points are interface values the launch supplies.
bool ProgramBuilder::IsMachineBuiltinVariable(uint32_t id) const {
  const Decoration* builtin = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::BuiltIn));
  return builtin != nullptr && !builtin->args.empty() && MachineBuiltin(builtin->args[0]).has_value();
}

namespace {

std::optional<InterfaceBuiltin> InterfaceBuiltinOf(uint32_t spirv_builtin, ShaderStage stage, bool output) {
  using B = InterfaceBuiltin;
  switch (static_cast<spv::BuiltIn>(spirv_builtin)) {
    case spv::BuiltIn::Position: return B::kPosition;
    case spv::BuiltIn::PointSize: return B::kPointSize;
    case spv::BuiltIn::ClipDistance: return B::kClipDistance;
    case spv::BuiltIn::CullDistance: return B::kCullDistance;
    case spv::BuiltIn::VertexIndex: return !output && stage == ShaderStage::kVertex ? std::optional(B::kVertexIndex) : std::nullopt;
    case spv::BuiltIn::InstanceIndex: return !output && stage == ShaderStage::kVertex ? std::optional(B::kInstanceIndex) : std::nullopt;
    case spv::BuiltIn::FragCoord: return !output && stage == ShaderStage::kFragment ? std::optional(B::kFragCoord) : std::nullopt;
    case spv::BuiltIn::FrontFacing: return !output && stage == ShaderStage::kFragment ? std::optional(B::kFrontFacing) : std::nullopt;
    case spv::BuiltIn::PointCoord: return !output && stage == ShaderStage::kFragment ? std::optional(B::kPointCoord) : std::nullopt;
    case spv::BuiltIn::FragDepth: return output && stage == ShaderStage::kFragment ? std::optional(B::kFragDepth) : std::nullopt;
    case spv::BuiltIn::SampleId: return !output && stage == ShaderStage::kFragment ? std::optional(B::kSampleId) : std::nullopt;
    case spv::BuiltIn::SamplePosition: return !output && stage == ShaderStage::kFragment ? std::optional(B::kSamplePosition) : std::nullopt;
    case spv::BuiltIn::SampleMask: return stage == ShaderStage::kFragment ? std::optional(B::kSampleMask) : std::nullopt;
    default: return std::nullopt;  // spv::BuiltIn is SPIR-V's enum: anything else is refused
  }
}

}  // namespace

// The interface slots of one Input or Output variable of a vertex or fragment entry point: a
// Location variable is one slot; a builtin one; a block of builtins (gl_PerVertex) one slot
// per member. Variables outside the entry point's interface get no slot.
bool ProgramBuilder::AddInterfaceSlots(const EntryPoint& entry, uint32_t id, uint32_t pointee, const RootInfo& root,
                                       std::vector<InterfaceSlot>& slots) {
  if (std::find(entry.interface.begin(), entry.interface.end(), id) == entry.interface.end()) return true;
  const bool output = &slots == &program_.info.outputs;
  const char* stage = program_.info.stage == ShaderStage::kVertex ? "vertex" : "fragment";
  auto builtin_slot = [&](uint32_t spirv_builtin, uint64_t offset, uint64_t bytes, const std::string& name) {
    const std::optional<InterfaceBuiltin> b = InterfaceBuiltinOf(spirv_builtin, program_.info.stage, output);
    if (!b) {
      error_ = std::string("vksim does not support the ") + stage + (output ? " output" : " input") + " builtin " +
               std::to_string(spirv_builtin) + " (" + name + ") yet";
      return false;
    }
    InterfaceSlot slot;
    slot.builtin = *b;
    slot.offset = static_cast<uint32_t>(offset);
    slot.bytes = static_cast<uint32_t>(bytes);
    slot.name = name;
    slots.push_back(slot);
    return true;
  };
  if (const Decoration* b = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::BuiltIn))) {
    return builtin_slot(b->args.empty() ? ~0u : b->args[0], root.offset, root.size, module_.NameOf(id));
  }
  const Type& t = types_.Get(pointee);
  if (t.cls == TypeClass::kStruct &&
      module_.FindMemberDecoration(pointee, 0, static_cast<uint32_t>(spv::Decoration::BuiltIn)) != nullptr) {
    for (uint32_t m = 0; m < t.members.size(); ++m) {
      const Decoration* b = module_.FindMemberDecoration(pointee, m, static_cast<uint32_t>(spv::Decoration::BuiltIn));
      if (b == nullptr || b->args.empty()) {
        error_ = "interface block " + module_.NameOf(id) + " mixes builtin and user members";
        return false;
      }
      const uint64_t offset = root.offset + types_.MemberOffset(pointee, m);
      if (!builtin_slot(b->args[0], offset, types_.MemSize(t.members[m]), module_.NameOf(id) + "." + std::to_string(m))) {
        return false;
      }
    }
    return true;
  }
  const Decoration* location = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Location));
  if (location == nullptr || location->args.empty()) {
    error_ = std::string(stage) + (output ? " output " : " input ") + module_.NameOf(id) +
             " has neither a Location nor a BuiltIn decoration (interface blocks are not supported yet)";
    return false;
  }
  InterfaceSlot slot;
  slot.location = location->args[0];
  if (const Decoration* c = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Component))) {
    slot.component = c->args.empty() ? 0 : c->args[0];
  }
  if (const Decoration* index = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Index))) {
    slot.index = index->args.empty() ? 0 : index->args[0];
  }
  slot.offset = static_cast<uint32_t>(root.offset);
  slot.bytes = static_cast<uint32_t>(root.size);
  slot.name = module_.NameOf(id);
  slot.flat = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Flat)) != nullptr;
  slot.no_perspective = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::NoPerspective)) != nullptr;
  slots.push_back(slot);
  return true;
}

bool ProgramBuilder::AllocateVariables(const EntryPoint& entry) {
  program_.roots.assign(1, RootInfo{});  // root 0: null
  // Block-decorated Workgroup variables (SPV_KHR_workgroup_memory_explicit_layout) all alias
  // one region at the start of the arena, as large as the largest of them; the Vulkan spec
  // counts their size against maxComputeSharedMemorySize that way too. Other workgroup
  // variables follow it, each in its own place.
  for (const Inst& g : module_.globals) {
    if (static_cast<spv::Op>(g.opcode()) != spv::Op::OpVariable ||
        static_cast<spv::StorageClass>(g.word(3)) != spv::StorageClass::Workgroup) {
      continue;
    }
    const uint32_t pointee = types_.Get(g.word(1)).element;
    if (IsWorkgroupBlock(pointee)) program_.workgroup_bytes = std::max(program_.workgroup_bytes, types_.MemSize(pointee));
  }
  std::vector<std::pair<uint64_t, std::vector<std::byte>>> workgroup_initializers;
  auto place_pointer = [&](uint32_t id, uint32_t type, uint32_t root) {
    value_types_[id] = type;
    regs_[id] = AllocateRegister(type);
    program_.constant_image.resize(next_reg_, std::byte{0});
    const uint64_t value = uint64_t{root} << kRootShift;
    for (uint32_t l = 0; l < width(); ++l) {
      std::memcpy(program_.constant_image.data() + regs_[id] + l * 8, &value, 8);
    }
  };
  for (const Inst& g : module_.globals) {
    if (static_cast<spv::Op>(g.opcode()) != spv::Op::OpVariable) continue;
    const uint32_t type = g.word(1), id = g.word(2), storage = g.word(3);
    const Type& ptr = types_.Get(type);
    PointerInfo info;
    info.pointee = ptr.element;
    info.storage = storage;
    info.space = SpaceOf(storage);
    const auto sc = static_cast<spv::StorageClass>(storage);
    RootInfo root;
    root.space = info.space;
    switch (sc) {
      case spv::StorageClass::StorageBuffer:
      case spv::StorageClass::Uniform: {
        const Decoration* set = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::DescriptorSet));
        const Decoration* binding = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Binding));
        uint32_t block_type = ptr.element;
        uint32_t count = 1;  // 0: runtime-sized
        bool arrayed = false;
        if (types_.Get(block_type).cls == TypeClass::kArray || types_.Get(block_type).cls == TypeClass::kRuntimeArray) {
          count = types_.Get(block_type).cls == TypeClass::kArray ? types_.Get(block_type).count : 0;
          block_type = types_.Get(block_type).element;
          arrayed = true;
          if (count > kMaxDescriptorArrayElements) {
            error_ = "descriptor array " + module_.NameOf(id) + " has " + std::to_string(count) +
                     " elements; vksim allows " + std::to_string(kMaxDescriptorArrayElements) +
                     " (maxPerStageDescriptorStorageBuffers)";
            return false;
          }
        }
        const Type& block = types_.Get(block_type);
        const bool storage_buffer = sc == spv::StorageClass::StorageBuffer || block.is_buffer_block;
        root.kind = RootKind::kBinding;
        root.space = storage_buffer ? simt::MemorySpace::kGlobal : simt::MemorySpace::kConstant;
        root.set = set ? set->args[0] : 0;
        root.binding = binding ? binding->args[0] : 0;
        root.writable = storage_buffer &&
                        module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::NonWritable)) == nullptr;
        // One root for the binding, arrayed or not (program_internal.h, "Pointers").
        if (arrayed) {
          root.kind = RootKind::kBindingArray;
          root.element = count;
        }
        const uint32_t r = AddRoot(root);
        info.space = root.space;
        info.root = arrayed ? 0 : r;
        info.arrayed = arrayed;
        place_pointer(id, type, r);
        ResourceUse use;
        use.set = root.set;
        use.binding = root.binding;
        use.array_size = count;
        use.kind = storage_buffer ? spirv_exec::DescriptorKind::kStorageBuffer : spirv_exec::DescriptorKind::kUniformBuffer;
        use.written = root.writable;
        program_.info.resources.push_back(use);
        break;
      }
      case spv::StorageClass::PushConstant:
        root.kind = RootKind::kParameter;
        root.writable = false;
        info.root = AddRoot(root);
        place_pointer(id, type, info.root);
        {
          // The bytes the block occupies: the end of its last member, without the padding a
          // struct's size rounds up to (the layout's ranges need not cover that).
          uint64_t extent = types_.MemSize(ptr.element);
          const Type& block = types_.Get(ptr.element);
          if (block.cls == TypeClass::kStruct) {
            extent = 0;
            for (uint32_t m = 0; m < block.members.size(); ++m) {
              extent = std::max(extent, types_.MemberOffset(ptr.element, m) +
                                            types_.MemSize(block.members[m], types_.MemberContext(ptr.element, m)));
            }
          }
          program_.info.push_constant_bytes =
              std::max<uint32_t>(program_.info.push_constant_bytes, static_cast<uint32_t>(extent));
        }
        break;
      case spv::StorageClass::Workgroup: {
        root.kind = RootKind::kWorkgroup;
        root.size = types_.MemSize(ptr.element);
        if (IsWorkgroupBlock(ptr.element)) {
          root.offset = 0;  // the aliased region at the arena's start (see above)
        } else {
          const uint64_t align = std::max<uint32_t>(types_.MemAlign(ptr.element), 16);
          program_.workgroup_bytes = (program_.workgroup_bytes + align - 1) / align * align;
          root.offset = program_.workgroup_bytes;
          program_.workgroup_bytes += root.size;
        }
        info.root = AddRoot(root);
        place_pointer(id, type, info.root);
        if (g.in.count > 4) {
          std::vector<std::byte> bytes;
          if (!InitializerBytes(ptr.element, g.word(4), bytes)) return false;
          workgroup_initializers.emplace_back(root.offset, std::move(bytes));
        }
        break;
      }
      case spv::StorageClass::Private:
      case spv::StorageClass::Input: {
        const uint64_t align = std::max<uint32_t>(types_.MemAlign(ptr.element), 8);
        program_.invocation_bytes = (program_.invocation_bytes + align - 1) / align * align;
        root.kind = RootKind::kInvocation;
        root.offset = program_.invocation_bytes;
        root.size = types_.MemSize(ptr.element);
        root.writable = sc == spv::StorageClass::Private;
        program_.invocation_bytes += root.size;
        info.root = AddRoot(root);
        place_pointer(id, type, info.root);
        if (sc == spv::StorageClass::Input && program_.info.stage != ShaderStage::kCompute &&
            !IsMachineBuiltinVariable(id)) {
          if (!AddInterfaceSlots(entry, id, ptr.element, root, program_.info.inputs)) return false;
        } else if (sc == spv::StorageClass::Input) {
          const Decoration* builtin = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::BuiltIn));
          if (builtin == nullptr || builtin->args.empty()) {
            error_ = "compute input " + module_.NameOf(id) + " is not a builtin";
            return false;
          }
          const std::optional<simt::Builtin> machine_builtin = MachineBuiltin(builtin->args[0]);
          if (!machine_builtin) {
            error_ = "vksim does not support the compute builtin " + std::to_string(builtin->args[0]) + " yet";
            return false;
          }
          program_.builtins.push_back(simt::BuiltinInput{*machine_builtin, root.offset});
          info.builtin = static_cast<uint32_t>(*machine_builtin);
        } else if (g.in.count > 4) {
          // Initializer: a constant, written into each lane's copy at warp start.
          std::vector<std::byte> bytes;
          if (!InitializerBytes(ptr.element, g.word(4), bytes)) return false;
          program_.invocation_initializers.emplace_back(static_cast<uint32_t>(root.offset), std::move(bytes));
        }
        break;
      }
      case spv::StorageClass::Output: {
        if (program_.info.stage == ShaderStage::kCompute) {
          error_ = "compute shaders have no outputs (" + module_.NameOf(id) + ")";
          return false;
        }
        // Per-invocation memory the launch reads back once the warp has run.
        const uint64_t align = std::max<uint32_t>(types_.MemAlign(ptr.element), 8);
        program_.invocation_bytes = (program_.invocation_bytes + align - 1) / align * align;
        root.kind = RootKind::kInvocation;
        root.offset = program_.invocation_bytes;
        root.size = types_.MemSize(ptr.element);
        root.writable = true;
        program_.invocation_bytes += root.size;
        info.root = AddRoot(root);
        place_pointer(id, type, info.root);
        if (!AddInterfaceSlots(entry, id, ptr.element, root, program_.info.outputs)) return false;
        break;
      }
      case spv::StorageClass::UniformConstant: {
        // Images, samplers and sampled images (or arrays of them): one root per binding whose
        // view is the descriptor itself; OpLoad reads the texture unit's objects from it
        // (select_image.cpp). Other opaque globals are refused where they are used.
        uint32_t element_type = ptr.element;
        uint32_t count = 1;  // 0: runtime-sized
        bool arrayed = false;
        if (types_.Get(element_type).cls == TypeClass::kArray ||
            types_.Get(element_type).cls == TypeClass::kRuntimeArray) {
          count = types_.Get(element_type).cls == TypeClass::kArray ? types_.Get(element_type).count : 0;
          element_type = types_.Get(element_type).element;
          arrayed = true;
          if (count > kMaxDescriptorArrayElements) {
            error_ = "descriptor array " + module_.NameOf(id) + " has " + std::to_string(count) +
                     " elements; vksim allows " + std::to_string(kMaxDescriptorArrayElements);
            return false;
          }
        }
        const std::optional<DescriptorKind> kind = ImageDescriptorKind(types_, element_type);
        if (!kind) {
          place_pointer(id, type, 0);
          break;
        }
        const Decoration* set = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::DescriptorSet));
        const Decoration* binding = module_.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Binding));
        root.kind = arrayed ? RootKind::kBindingArray : RootKind::kBinding;
        root.space = simt::MemorySpace::kConstant;
        root.set = set ? set->args[0] : 0;
        root.binding = binding ? binding->args[0] : 0;
        root.element = arrayed ? count : 0;
        root.writable = false;
        const uint32_t r = AddRoot(root);
        info.space = root.space;
        info.root = arrayed ? 0 : r;
        info.arrayed = arrayed;
        place_pointer(id, type, r);
        ResourceUse use;
        use.set = root.set;
        use.binding = root.binding;
        use.array_size = count;
        use.kind = *kind;
        use.written = *kind == DescriptorKind::kStorageImage || *kind == DescriptorKind::kStorageTexelBuffer;
        program_.info.resources.push_back(use);
        break;
      }
      default:
        error_ = "variable " + module_.NameOf(id) + " has an unsupported storage class " + std::to_string(storage);
        return false;
    }
    info.uniform = info.root != 0 && (info.space == simt::MemorySpace::kGlobal ||
                                      info.space == simt::MemorySpace::kConstant ||
                                      info.space == simt::MemorySpace::kParameter ||
                                      info.space == simt::MemorySpace::kWorkgroup);
    pointers_[id] = info;
  }
  AddSubpassFragCoord();
  program_.workgroup_image.assign(program_.workgroup_bytes, simt::kUninitializedWorkgroupByte);
  for (const auto& [offset, bytes] : workgroup_initializers) {
    std::memcpy(program_.workgroup_image.data() + offset, bytes.data(), bytes.size());
  }
  return true;
}

// subpassLoad reads the input attachment at the fragment's own pixel plus an offset (Vulkan
// spec, "Input Attachments"), so a fragment program with SubpassData images gets a FragCoord
// input of its own, which the launch fills like any FragCoord (the shader's gl_FragCoord, if it
// has one, may be a different variable or none).
void ProgramBuilder::AddSubpassFragCoord() {
  if (program_.info.stage != ShaderStage::kFragment) return;
  bool reads_subpass = false;
  for (const Inst& g : module_.globals) {
    if (static_cast<spv::Op>(g.opcode()) != spv::Op::OpVariable ||
        static_cast<spv::StorageClass>(g.word(3)) != spv::StorageClass::UniformConstant) {
      continue;
    }
    uint32_t element = types_.Get(g.word(1)).element;
    const TypeClass cls = types_.Get(element).cls;
    if (cls == TypeClass::kArray || cls == TypeClass::kRuntimeArray) element = types_.Get(element).element;
    const Type& t = types_.Get(element);
    reads_subpass = reads_subpass || (t.cls == TypeClass::kOpaque && t.opaque == OpaqueKind::kImage &&
                                      t.image.dim == static_cast<uint32_t>(spv::Dim::SubpassData));
  }
  if (!reads_subpass) return;
  constexpr uint64_t kBytes = 16;  // vec4 of float
  program_.invocation_bytes = (program_.invocation_bytes + 15) / 16 * 16;
  RootInfo root;
  root.kind = RootKind::kInvocation;
  root.space = simt::MemorySpace::kInvocation;
  root.offset = program_.invocation_bytes;
  root.size = kBytes;
  root.writable = false;
  program_.invocation_bytes += kBytes;
  program_.subpass_frag_coord = uint64_t{AddRoot(root)} << kRootShift;
  InterfaceSlot slot;
  slot.builtin = InterfaceBuiltin::kFragCoord;
  slot.offset = static_cast<uint32_t>(root.offset);
  slot.bytes = static_cast<uint32_t>(kBytes);
  slot.name = "FragCoord (of subpassLoad)";
  program_.info.inputs.push_back(slot);
}

bool ProgramBuilder::CollectFunctions(uint32_t entry_function) {
  std::set<uint32_t> on_stack, done;
  std::function<bool(uint32_t)> visit = [&](uint32_t id) -> bool {
    if (done.count(id)) return true;
    if (on_stack.count(id)) {
      error_ = "function " + module_.NameOf(id) + " is recursive, which SPIR-V for Vulkan forbids";
      return false;
    }
    const Function* fn = module_.FindFunction(id);
    if (fn == nullptr) {
      error_ = "call to undefined function " + module_.NameOf(id);
      return false;
    }
    on_stack.insert(id);
    for (const Block& block : fn->blocks) {
      for (const Inst& inst : block.body) {
        if (static_cast<spv::Op>(inst.opcode()) == spv::Op::OpFunctionCall && !visit(inst.word(3))) return false;
      }
    }
    on_stack.erase(id);
    done.insert(id);
    reachable_functions_.push_back(id);
    return true;
  };
  if (!visit(entry_function)) return false;
  // Entry first, so it starts at pc 0.
  std::reverse(reachable_functions_.begin(), reachable_functions_.end());
  for (uint32_t i = 0; i < reachable_functions_.size(); ++i) function_index_[reachable_functions_[i]] = i;
  program_.functions.resize(reachable_functions_.size());
  block_pcs_.resize(reachable_functions_.size());
  block_orders_.resize(reachable_functions_.size());
  return true;
}

uint32_t ProgramBuilder::MakeEdge(const Function& fn, uint32_t from, uint32_t to,
                                  const std::unordered_map<uint32_t, uint32_t>& block_index,
                                  const std::vector<uint32_t>& order) {
  Edge e;
  const uint32_t target = block_index.at(to);
  e.target_order = order[target];
  e.first_copy = static_cast<uint32_t>(program_.phi_copies.size());
  std::set<uint32_t> phi_results;
  for (const Inst& inst : fn.blocks[target].body) {
    if (static_cast<spv::Op>(inst.opcode()) != spv::Op::OpPhi) break;
    phi_results.insert(inst.word(2));
  }
  for (const Inst& inst : fn.blocks[target].body) {
    if (static_cast<spv::Op>(inst.opcode()) != spv::Op::OpPhi) break;
    for (uint32_t i = 3; i + 1 < inst.in.count; i += 2) {
      if (inst.word(i + 1) != from) continue;
      const uint32_t src = inst.word(i);
      if (Reg(inst.word(2)) == Reg(src)) continue;  // coalesced (program_builder_registers.cpp): nothing to copy
      if (phi_results.count(src)) e.copies_overlap = true;
      program_.phi_copies.push_back(PhiCopy{Reg(inst.word(2)), Reg(src), RegLayoutIndex(inst.word(1))});
      ++e.copy_count;
    }
  }
  // Coalescing may also give a copy's source the slot of another copy's destination on this
  // edge: such copies are parallel, read through scratch like phis that read each other.
  for (uint32_t i = 0; i < e.copy_count && !e.copies_overlap; ++i) {
    const PhiCopy& x = program_.phi_copies[e.first_copy + i];
    const uint32_t x_end = x.src + program_.reg_layouts[x.layout].lane_bytes() * width();
    for (uint32_t j = 0; j < e.copy_count; ++j) {
      const PhiCopy& y = program_.phi_copies[e.first_copy + j];
      const uint32_t y_end = y.dst + program_.reg_layouts[y.layout].lane_bytes() * width();
      if (i != j && x.src < y_end && y.dst < x_end) e.copies_overlap = true;
    }
  }
  if (e.copies_overlap) {
    uint32_t bytes = 0;
    for (uint32_t i = 0; i < e.copy_count; ++i) {
      bytes += program_.reg_layouts[program_.phi_copies[e.first_copy + i].layout].lane_bytes() * width();
    }
    AllocateScratch(bytes);
  }
  const auto index = static_cast<uint32_t>(program_.edges.size());
  program_.edges.push_back(e);
  edge_fixups_.push_back(PendingEdge{index, function_index_.at(fn.id), target});
  return index;
}

bool ProgramBuilder::EmitTerminator(const Function& fn, const Block& block, const Inst& t, uint32_t block_length,
                                    const std::unordered_map<uint32_t, uint32_t>& block_index,
                                    const std::vector<uint32_t>& order) {
  const auto op = static_cast<spv::Op>(t.opcode());
  switch (op) {
    case spv::Op::OpBranch: {
      const uint32_t edge = MakeEdge(fn, block.label, t.word(1), block_index, order);
      Instr& in = Emit(simt::handlers::Branch, t);
      in.a = edge;
      in.n = block_length;
      return true;
    }
    case spv::Op::OpBranchConditional: {
      const uint32_t cond = Reg(t.word(1));
      const uint32_t on_true = MakeEdge(fn, block.label, t.word(2), block_index, order);
      const uint32_t on_false = MakeEdge(fn, block.label, t.word(3), block_index, order);
      Instr& in = Emit(simt::handlers::BranchConditional, t);
      in.r = cond;
      in.a = on_true;
      in.b = on_false;
      in.n = block_length;
      return true;
    }
    case spv::Op::OpSwitch: {
      SwitchTable table;
      const uint32_t selector_type = ValueType(t.word(1));
      const uint32_t bytes = types_.Get(selector_type).width / 8;
      table.selector_bytes = bytes;
      const uint32_t literal_words = bytes > 4 ? 2 : 1;
      table.default_edge = MakeEdge(fn, block.label, t.word(2), block_index, order);
      for (uint32_t i = 3; i + literal_words < t.in.count; i += literal_words + 1) {
        uint64_t v = t.word(i);
        if (literal_words == 2) v |= uint64_t{t.word(i + 1)} << 32;
        if (bytes < 4) v &= (uint64_t{1} << (bytes * 8)) - 1;
        table.values.push_back(v);
        table.edges.push_back(MakeEdge(fn, block.label, t.word(i + literal_words), block_index, order));
      }
      program_.switches.push_back(std::move(table));
      Instr& in = Emit(simt::handlers::Switch, t);
      in.r = Reg(t.word(1));
      in.aux = static_cast<uint32_t>(program_.switches.size() - 1);
      in.n = block_length;
      return true;
    }
    case spv::Op::OpReturn: Emit(simt::handlers::Return, t).n = block_length; return true;
    case spv::Op::OpReturnValue: {
      Instr& in = Emit(simt::handlers::ReturnValue, t);
      in.a = Reg(t.word(1));
      in.n = block_length;
      return true;
    }
    case spv::Op::OpKill: case spv::Op::OpTerminateInvocation:
      Emit(simt::handlers::Terminate, t).n = block_length;
      return true;
    case spv::Op::OpUnreachable: Emit(simt::handlers::Unreachable, t).n = block_length; return true;
    default: return Unsupported(t, "as a terminator");
  }
}

bool ProgramBuilder::EmitFunction(const Function& fn, uint32_t function_index) {
  if (fn.blocks.empty()) {
    error_ = "function " + module_.NameOf(fn.id) + " has no body";
    return false;
  }
  // The order AllocateFunctionRegisters computed (and numbered positions by).
  const BlockOrder& bo = block_orders_[function_index];
  const auto& block_index = bo.block_index;
  const auto& order = bo.order;
  const auto n = static_cast<uint32_t>(fn.blocks.size());

  FunctionInfo& info = program_.functions[function_index];
  info.entry_pc = static_cast<uint32_t>(program_.code.size());
  block_pcs_[function_index].assign(n, 0);
  for (uint32_t bi : bo.emit_order) {
    const Block& block = fn.blocks[bi];
    block_pcs_[function_index][bi] = static_cast<uint32_t>(program_.code.size());
    const size_t start = program_.code.size();
    for (size_t k = 0; k + 1 < block.body.size(); ++k) {
      if (!EmitInstruction(block.body[k])) return false;
    }
    const auto length = static_cast<uint32_t>(program_.code.size() - start + 1);
    if (!EmitTerminator(fn, block, block.body.back(), length, block_index, order)) return false;
  }
  return error_.empty();
}

bool ProgramBuilder::EmitInstruction(const Inst& inst) {
  const auto op = static_cast<spv::Op>(inst.opcode());
  switch (op) {
    case spv::Op::OpPhi: {
      // Variable pointers: a phi of pointers keeps what its incoming values agree on (those
      // already emitted; a value from a back edge has the type's facts only).
      if (types_.Get(inst.word(1)).cls != TypeClass::kPointer) return true;
      std::vector<uint32_t> incoming;
      for (uint32_t i = 3; i + 1 < inst.in.count; i += 2) incoming.push_back(inst.word(i));
      return MergePointers(inst, inst.word(2), incoming);
    }
    case spv::Op::OpSelect:
      if (types_.Get(inst.word(1)).cls == TypeClass::kPointer) {
        const uint32_t choices[] = {inst.word(4), inst.word(5)};
        if (!MergePointers(inst, inst.word(2), choices)) return false;
      }
      break;  // the register copy: SelectArithmetic
    case spv::Op::OpSelectionMerge: case spv::Op::OpLoopMerge:
    case spv::Op::OpLine: case spv::Op::OpNoLine: case spv::Op::OpNop:
      return true;
    case spv::Op::OpExtInst: {
      const auto set = module_.ext_inst_sets.find(inst.word(3));
      if (IsFoldingGuard(inst)) break;  // a copy of its operand (SelectComposite)
      if (set != module_.ext_inst_sets.end() && set->second.rfind("NonSemantic.", 0) == 0) return true;
      break;
    }
    case spv::Op::OpFunctionCall: {
      const Function* callee = module_.FindFunction(inst.word(3));
      CallSite call;
      call.function = function_index_.at(inst.word(3));
      const Type& rt = types_.Get(inst.word(1));
      call.has_result = rt.cls != TypeClass::kVoid;
      if (call.has_result) {
        call.result_reg = Reg(inst.word(2));
        call.result_layout = RegLayoutIndex(inst.word(1));
        program_.functions[call.function].result_layout = call.result_layout;
      }
      for (uint32_t i = 4; i < inst.in.count; ++i) {
        const uint32_t param = callee->params[i - 4];
        call.args.push_back(PhiCopy{Reg(param), Reg(inst.word(i)), RegLayoutIndex(callee->param_types[i - 4])});
        // A pointer parameter takes its static facts from the argument when every call agrees
        // (the layout of what it points to is fixed at decode; calls that disagree are refused).
        if (const PointerInfo* p = Pointer(inst.word(i))) {
          auto it = pointers_.find(param);
          if (it != pointers_.end() &&
              (p->ctx.matrix_stride != it->second.ctx.matrix_stride || p->ctx.row_major != it->second.ctx.row_major ||
               p->ctx.component_stride != it->second.ctx.component_stride || p->arrayed != it->second.arrayed)) {
            return Unsupported(inst, "passing pointers of different matrix layouts, or a descriptor array and a single "
                                     "descriptor, to one parameter of " + module_.NameOf(inst.word(3)));
          }
          if (it == pointers_.end()) {
            PointerInfo info = *p;
            info.root = 0;  // roots differ per call site: read at run time from the value
            if (info.builtin != PointerInfo::kNotBuiltin) program_.builtins_in_memory = true;
            info.uniform = false;
            info.builtin = PointerInfo::kNotBuiltin;
            pointers_[param] = info;
          }
        }
      }
      program_.calls.push_back(std::move(call));
      Instr& in = Emit(simt::handlers::FunctionCall, inst);
      in.aux = static_cast<uint32_t>(program_.calls.size() - 1);
      in.n = 1;
      return true;
    }
    case spv::Op::OpControlBarrier: {
      uint64_t scope = 0;
      if (!ConstantValue(inst.word(1), scope)) return Fail(inst, "barrier scope is not a constant");
      // The memory half first (a fence when its scope reaches past the workgroup); the
      // workgroup's own invocations are ordered by running on one host thread.
      if (!EmitMemoryBarrier(*this, inst, 2, 3)) return false;
      const bool workgroup = scope == static_cast<uint64_t>(spv::Scope::Workgroup) ||
                             scope == static_cast<uint64_t>(spv::Scope::Device);
      if (workgroup && program_.warps_per_workgroup > 1) {
        program_.info.uses_barriers = true;
        Emit(simt::handlers::WorkgroupBarrier, inst);
      } else if (workgroup) {
        // One warp is the whole workgroup and runs in lockstep already; only check that every
        // invocation is there.
        Emit(simt::handlers::SingleWarpBarrier, inst);
      }
      return true;
    }
    case spv::Op::OpMemoryBarrier:
      return EmitMemoryBarrier(*this, inst, 1, 2);  // select_atomic.cpp: the memory model
    default: break;
  }
  bool handled = false;
  for (auto* select : {SelectArithmetic, SelectComposite, SelectMemory, SelectAtomic, SelectGlsl450, SelectSubgroup,
                        SelectIntegerDot, SelectFragment, SelectImage}) {
    if (!select(*this, inst, handled)) return false;
    if (handled) return error_.empty();
  }
  return Unsupported(inst);
}

bool ProgramBuilder::IsFoldingGuard(const Inst& inst) const {
  if (static_cast<spv::Op>(inst.opcode()) != spv::Op::OpExtInst || inst.in.count != 6) return false;
  const auto set = module_.ext_inst_sets.find(inst.word(3));
  return set != module_.ext_inst_sets.end() && set->second == kOpaqueSet;
}

bool ProgramBuilder::Build(const EntryPoint& entry) {
  program_.info.entry_point = entry.name;
  program_.info.warp_width = width();
  regs_.assign(module_.bound, kNoReg);
  value_types_.assign(module_.bound, 0);
  if (!ResolveWorkgroupSize(entry)) return false;
  if (!AllocateConstants()) return false;
  if (!AllocateVariables(entry)) return false;
  if (!CollectFunctions(entry.function)) return false;
  // The register file (program_builder_registers.cpp): constants first, then each function's
  // values by liveness, then the selectors' temporaries.
  if (!PlaceFunctionConstants()) return false;
  program_.constant_image.resize(next_reg_, std::byte{0});
  for (uint32_t i = 0; i < reachable_functions_.size(); ++i) {
    if (!AllocateFunctionRegisters(*module_.FindFunction(reachable_functions_[i]), i)) return false;
  }
  if (!error_.empty()) return false;  // e.g. a value past the register limit
  // Each lane's slice of the arena starts 16-byte aligned, so 8-byte and vector accesses into
  // function and private variables are aligned in every lane.
  program_.invocation_bytes = (program_.invocation_bytes + 15) / 16 * 16;
  if (program_.roots.size() >= kPhysicalRoot) {
    error_ = "too many memory roots";
    return false;
  }
  for (uint32_t i = 0; i < reachable_functions_.size(); ++i) {
    if (!EmitFunction(*module_.FindFunction(reachable_functions_[i]), i)) return false;
  }
  for (const PendingEdge& fix : edge_fixups_) {
    program_.edges[fix.edge].target_pc = block_pcs_[fix.function][fix.block];
  }
  program_.entry_pc = program_.functions[0].entry_pc;
  program_.register_bytes = AlignUp(next_reg_, 64);
  program_.scratch_bytes = AlignUp(scratch_bytes_, 64);
  program_.info.workgroup_memory_bytes = static_cast<uint32_t>(program_.workgroup_bytes);
  program_.info.instruction_count = static_cast<uint32_t>(program_.code.size());
  RecordResultRegisters();
  if (superinstructions_) FuseSuperinstructions();
  return error_.empty();
}

// Pairs of consecutive instructions become superinstructions (simt/superinstruction.h) where a
// table knows their two handlers, best-ranked pairs first, each instruction in one pair at most.
// The instructions, their indices and their block lengths stay as they are; only the first
// one's handler changes, and plain_handlers keeps every instruction's own handler for
// observed warps.
void ProgramBuilder::FuseSuperinstructions() {
  std::vector<Instr>& code = program_.code;
  if (code.size() < 2) return;
  std::vector<FusedPair> table = ArithmeticSuperinstructions();
  table.insert(table.end(), MemorySuperinstructions().begin(), MemorySuperinstructions().end());
  uint32_t worst_rank = 0;
  for (const FusedPair& pair : table) worst_rank = std::max(worst_rank, pair.rank);
  std::vector<Handler> plain(code.size());
  for (size_t i = 0; i < code.size(); ++i) plain[i] = code[i].run;
  std::vector<uint8_t> taken(code.size(), 0);
  bool any = false;
  for (uint32_t rank = 0; rank <= worst_rank; ++rank) {
    for (size_t i = 0; i + 1 < code.size(); ++i) {
      if (taken[i] || taken[i + 1]) continue;
      for (const FusedPair& pair : table) {
        if (pair.rank != rank || pair.first != plain[i] || pair.second != plain[i + 1]) continue;
        code[i].run = pair.fused;
        taken[i] = taken[i + 1] = 1;
        any = true;
        break;
      }
    }
  }
  if (any) program_.plain_handlers = std::move(plain);
}

// Introspection (introspection.h): the register each instruction's result is in, once all are
// allocated.
void ProgramBuilder::RecordResultRegisters() {
  for (size_t k = 0; k < program_.sources.size() && k < source_results_.size(); ++k) {
    const auto [id, type] = source_results_[k];
    if (id == 0 || !HasReg(id) || !types_.IsType(type) || !types_.Get(type).HasRegisterForm()) continue;
    program_.sources[k].result_register = regs_[id];
    program_.sources[k].result_layout = RegLayoutIndex(type);
  }
}

}  // namespace vksim::spirv_exec
