// FragmentTraits of a fragment entry point (see fragment_traits.h).
//
// Side effects are judged by the storage class of the pointer a store, copy or atomic writes
// through, which every pointer value carries in its OpTypePointer result type: Function,
// Private and Output memory belong to the invocation (writing them is not a side effect), any
// other class may be seen by other invocations or the host. Image writes are always side
// effects, and so is every atomic (atomics on private memory are not valid SPIR-V for Vulkan).
#define SPV_ENABLE_UTILITY_CODE
#include "spirv_exec/fragment_traits.h"

#include <vector>
#include <unordered_map>

#include <spirv/unified1/spirv.hpp11>

namespace vksim::spirv_exec {

namespace {

bool IsAtomic(spv::Op op) {
  switch (op) {
    case spv::Op::OpAtomicLoad: return false;  // reads only
    case spv::Op::OpAtomicStore: case spv::Op::OpAtomicExchange:
    case spv::Op::OpAtomicCompareExchange: case spv::Op::OpAtomicCompareExchangeWeak:
    case spv::Op::OpAtomicIIncrement: case spv::Op::OpAtomicIDecrement: case spv::Op::OpAtomicIAdd:
    case spv::Op::OpAtomicISub: case spv::Op::OpAtomicSMin: case spv::Op::OpAtomicUMin:
    case spv::Op::OpAtomicSMax: case spv::Op::OpAtomicUMax: case spv::Op::OpAtomicAnd:
    case spv::Op::OpAtomicOr: case spv::Op::OpAtomicXor: case spv::Op::OpAtomicFlagTestAndSet:
    case spv::Op::OpAtomicFlagClear: case spv::Op::OpAtomicFMinEXT: case spv::Op::OpAtomicFMaxEXT:
    case spv::Op::OpAtomicFAddEXT:
      return true;
    default: return false;  // spv::Op is SPIR-V's enum: every other instruction is no atomic
  }
}

bool IsInvocationPrivate(spv::StorageClass storage) {
  return storage == spv::StorageClass::Function || storage == spv::StorageClass::Private ||
         storage == spv::StorageClass::Output;
}

}  // namespace

FragmentTraits ReadFragmentTraits(const Module& module, const EntryPoint& entry) {
  FragmentTraits traits;
  if (auto modes = module.execution_modes.find(entry.function); modes != module.execution_modes.end()) {
    for (const ExecutionMode& mode : modes->second) {
      switch (static_cast<spv::ExecutionMode>(mode.mode)) {
        case spv::ExecutionMode::EarlyFragmentTests: traits.early_fragment_tests = true; break;
        case spv::ExecutionMode::DepthReplacing: case spv::ExecutionMode::DepthGreater:
        case spv::ExecutionMode::DepthLess: case spv::ExecutionMode::DepthUnchanged:
          traits.depth_replacing = true;
          break;
        default: break;  // other modes do not change when the tests may run
      }
    }
  }

  // Result types of every value (globals, parameters, function bodies) and the storage class
  // of every pointer type.
  std::unordered_map<uint32_t, uint32_t> type_of;
  std::unordered_map<uint32_t, spv::StorageClass> pointer_storage;
  auto note = [&](const Inst& inst) {
    const auto op = static_cast<spv::Op>(inst.opcode());
    if (op == spv::Op::OpTypePointer) {
      pointer_storage[inst.word(1)] = static_cast<spv::StorageClass>(inst.word(2));
      return;
    }
    bool has_result = false, has_type = false;
    spv::HasResultAndType(op, &has_result, &has_type);
    if (has_result && has_type) type_of[inst.word(2)] = inst.word(1);
  };
  for (const Inst& inst : module.globals) note(inst);
  for (const Function& function : module.functions) {
    for (size_t p = 0; p < function.params.size() && p < function.param_types.size(); ++p) {
      type_of[function.params[p]] = function.param_types[p];
    }
    for (const Block& block : function.blocks) {
      for (const Inst& inst : block.body) note(inst);
    }
  }
  // Whether writing through pointer `id` may be seen outside the invocation (unknown: yes).
  auto shared = [&](uint32_t id) {
    const auto type = type_of.find(id);
    if (type == type_of.end()) return true;
    const auto storage = pointer_storage.find(type->second);
    return storage == pointer_storage.end() || !IsInvocationPrivate(storage->second);
  };

  for (const Function& function : module.functions) {
    for (const Block& block : function.blocks) {
      for (const Inst& inst : block.body) {
        const auto op = static_cast<spv::Op>(inst.opcode());
        switch (op) {
          case spv::Op::OpKill: case spv::Op::OpTerminateInvocation:
          case spv::Op::OpDemoteToHelperInvocation:
            traits.may_discard = true;
            break;
          case spv::Op::OpStore: case spv::Op::OpCopyMemory: case spv::Op::OpCopyMemorySized:
            if (shared(inst.word(1))) traits.has_side_effects = true;
            break;
          case spv::Op::OpImageWrite:
            traits.has_side_effects = true;
            break;
          default:
            if (IsAtomic(op)) traits.has_side_effects = true;
            break;
        }
      }
    }
  }

  // Builtins and Sample decorations of the entry point's interface.
  const auto builtin = static_cast<uint32_t>(spv::Decoration::BuiltIn);
  for (uint32_t id : entry.interface) {
    const Inst* variable = id < module.global_defs.size() ? module.global_defs[id] : nullptr;
    if (variable == nullptr || static_cast<spv::Op>(variable->opcode()) != spv::Op::OpVariable) continue;
    const auto storage = static_cast<spv::StorageClass>(variable->word(3));
    if (storage != spv::StorageClass::Input && storage != spv::StorageClass::Output) continue;
    const bool output = storage == spv::StorageClass::Output;
    std::vector<uint32_t> builtins;
    if (const Decoration* b = module.FindDecoration(id, builtin); b != nullptr && !b->args.empty()) {
      builtins.push_back(b->args[0]);
    }
    // Builtins of a block are member decorations of its struct type (the pointee).
    const uint32_t pointer_type = variable->word(1);
    const Inst* pointer = pointer_type < module.global_defs.size() ? module.global_defs[pointer_type] : nullptr;
    if (pointer != nullptr && static_cast<spv::Op>(pointer->opcode()) == spv::Op::OpTypePointer) {
      if (auto block = module.member_decorations.find(pointer->word(3)); block != module.member_decorations.end()) {
        for (const auto& [member, decorations] : block->second) {
          for (const Decoration& d : decorations) {
            if (d.kind == builtin && !d.args.empty()) builtins.push_back(d.args[0]);
          }
        }
      }
    }
    for (uint32_t b : builtins) {
      switch (static_cast<spv::BuiltIn>(b)) {
        case spv::BuiltIn::FragDepth: traits.writes_frag_depth |= output; break;
        case spv::BuiltIn::SampleMask: traits.writes_sample_mask |= output; break;
        case spv::BuiltIn::SampleId: case spv::BuiltIn::SamplePosition: traits.per_sample |= !output; break;
        default: break;  // other builtins do not change when the tests run
      }
    }
    if (!output && module.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Sample)) != nullptr) {
      traits.per_sample = true;
    }
    if (!output && module.FindDecoration(id, static_cast<uint32_t>(spv::Decoration::Centroid)) != nullptr) {
      traits.centroid_inputs = true;
    }
  }
  return traits;
}

}  // namespace vksim::spirv_exec
