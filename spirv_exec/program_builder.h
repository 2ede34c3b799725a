// The decoder's working state while it turns a Module into a Program, shared with the
// per-family instruction selectors (select_*.cpp). Each selector looks at one SPIR-V
// instruction and appends the Instr(s) that run it, or reports it unsupported by name.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "spirv_exec/module.h"
#include "spirv_exec/program_internal.h"
#include "spirv_exec/types.h"

namespace vksim::spirv_exec {

// What the decoder knows statically about a pointer value.
struct PointerInfo {
  uint32_t pointee = 0;     // type id
  LayoutContext ctx;        // layout of the pointee (row-major columns, matrix strides)
  uint32_t storage = 0;     // spv::StorageClass
  simt::MemorySpace space = simt::MemorySpace::kInvocation;
  uint32_t root = 0;        // static root when known (0: dynamic)
  bool arrayed = false;     // a descriptor array: the first index picks the element
  // Every lane holds the same address: a variable shared by the workgroup or dispatch
  // (buffers, push constants, workgroup memory) reached through constant indices only.
  bool uniform = false;
  // Builtin inputs: loads of these (or of one constant component) compute the value in
  // registers instead of reading a per-lane copy in memory.
  uint32_t builtin = kNotBuiltin;
  uint32_t builtin_component = 0;
  static constexpr uint32_t kNotBuiltin = ~0u;
};

class ProgramBuilder {
 public:
  ProgramBuilder(const Module& module, const TypeTable& types, Program& program, bool reuse_registers = true)
      : module_(module), types_(types), program_(program), reuse_registers_(reuse_registers) {}

  const Module& module() const { return module_; }
  const TypeTable& types() const { return types_; }
  Program& program() { return program_; }
  uint32_t width() const { return program_.width; }

  // Register offset of a value (constant, variable address or SSA result).
  uint32_t Reg(uint32_t id);
  bool HasReg(uint32_t id) const { return id < regs_.size() && regs_[id] != kNoReg; }
  // The value shares its register with part of another value and needs no instruction.
  bool IsAlias(uint32_t id) const { return aliases_.count(id) != 0; }
  // An OpExtInst of kOpaqueSet (optimizer_guards.h): a copy of its operand.
  bool IsFoldingGuard(const Inst& inst) const;
  uint32_t ValueType(uint32_t id) const { return id < value_types_.size() ? value_types_[id] : 0; }
  // A plain scalar integer constant's value (false when `id` is not one).
  bool ConstantValue(uint32_t id, uint64_t& value) const;

  uint32_t RegLayoutIndex(uint32_t type_id);
  uint32_t MemLayoutIndex(uint32_t type_id, const LayoutContext& ctx);
  const PointerInfo* Pointer(uint32_t id) const;
  // What is known of a pointer of type `pointer_type` whose root is read per lane at run time
  // (variable pointers: phis, selects, calls, pointers loaded from memory, null pointers).
  PointerInfo DynamicPointer(uint32_t pointer_type) const;
  void SetPointer(uint32_t id, const PointerInfo& info) { pointers_[id] = info; }

  // Appends an instruction that came from `src`.
  Instr& Emit(Handler handler, const Inst& src);
  // Allocates a result register for `id` of type `type` (SSA results are preallocated; this
  // is for values a selector creates itself).
  uint32_t AllocateRegister(uint32_t type_id);
  uint32_t AllocateScratch(uint32_t bytes);

  bool Fail(const Inst& src, const std::string& why);
  bool Unsupported(const Inst& src, const std::string& what = {});
  const std::string& error() const { return error_; }

  // Builds everything; returns false with error() set.
  bool Build(const EntryPoint& entry);
  // Whether Build fuses measured instruction pairs into superinstructions (the default).
  void SetSuperinstructions(bool on) { superinstructions_ = on; }

  static constexpr uint32_t kNoReg = ~0u;

 private:
  bool AllocateConstants();
  bool AllocateVariables(const EntryPoint& entry);
  void AddSubpassFragCoord();
  // The facts the pointers `operands` share, for `result` chosen among them (OpPhi, OpSelect).
  bool MergePointers(const Inst& inst, uint32_t result, std::span<const uint32_t> operands);
  // A Block-decorated struct in Workgroup storage: explicitly laid out, aliasing the others.
  bool IsWorkgroupBlock(uint32_t pointee) const;
  // The memory image of constant `init` as a variable of type `pointee` holds it.
  bool InitializerBytes(uint32_t pointee, uint32_t init, std::vector<std::byte>& bytes);
  bool CollectFunctions(uint32_t entry_function);
  bool EmitFunction(const Function& fn, uint32_t function_index);
  // The order blocks are emitted in (program_builder.cpp, "Block order"), per function.
  struct BlockOrder {
    std::unordered_map<uint32_t, uint32_t> block_index;  // label -> index in Function::blocks
    std::vector<std::vector<uint32_t>> successors;       // per block index: CFG edges + continue->merge
    std::vector<uint32_t> emit_order;                    // block indices, first emitted first
    std::vector<uint32_t> order;                         // block index -> rank in emit_order
  };
  std::vector<uint32_t> Successors(const Block& block) const;
  bool ComputeBlockOrder(const Function& fn, BlockOrder& order);
  // program_builder_registers.cpp: the register file's constant part, and each function's values.
  bool PlaceFunctionConstants();
  bool AllocateFunctionRegisters(const Function& fn, uint32_t function_index);
  bool ExtractAliasPrefix(const Inst& inst, uint32_t& prefix) const;
  bool EmitInstruction(const Inst& inst);
  bool EmitTerminator(const Function& fn, const Block& block, const Inst& inst, uint32_t block_length,
                       const std::unordered_map<uint32_t, uint32_t>& block_index,
                       const std::vector<uint32_t>& order);
  uint32_t MakeEdge(const Function& fn, uint32_t from_label, uint32_t to_label,
                    const std::unordered_map<uint32_t, uint32_t>& block_index,
                    const std::vector<uint32_t>& order);
  bool ResolveWorkgroupSize(const EntryPoint& entry);
  bool IsMachineBuiltinVariable(uint32_t id) const;
  bool AddInterfaceSlots(const EntryPoint& entry, uint32_t id, uint32_t pointee, const RootInfo& root,
                         std::vector<InterfaceSlot>& slots);
  uint32_t AddRoot(const RootInfo& root);

  const Module& module_;
  const TypeTable& types_;
  Program& program_;
  std::string error_;
  std::vector<uint32_t> regs_;
  std::vector<uint32_t> value_types_;
  std::unordered_map<uint32_t, PointerInfo> pointers_;
  std::map<uint32_t, uint32_t> reg_layout_index_;
  std::map<std::tuple<uint32_t, uint32_t, bool, uint32_t>, uint32_t> mem_layout_index_;
  std::vector<uint32_t> reachable_functions_;  // in call order
  std::unordered_map<uint32_t, uint32_t> function_index_;
  std::unordered_map<uint32_t, const Inst*> phi_defs_;  // phi result -> instruction
  std::unordered_set<uint32_t> aliases_;
  void FindLocalValues(const Function& fn, std::unordered_set<uint32_t>& local) const;
  struct PendingEdge { uint32_t edge; uint32_t function; uint32_t block; };
  std::vector<PendingEdge> edge_fixups_;
  std::vector<std::vector<uint32_t>> block_pcs_;  // per function index, per block index
  std::vector<BlockOrder> block_orders_;          // per function index
  bool reuse_registers_ = true;
  bool superinstructions_ = true;
  void FuseSuperinstructions();
  uint32_t next_reg_ = 0;
  std::vector<std::pair<uint32_t, uint32_t>> source_results_;  // per SourceRef: result id, type (0: none)
  void RecordResultRegisters();
  uint32_t scratch_bytes_ = 0;
};

// Per-family selectors. Each returns false only on failure (error set); `handled` tells
// whether the family recognised the opcode.
bool SelectArithmetic(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectComposite(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectMemory(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectAtomic(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectGlsl450(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectSubgroup(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectIntegerDot(ProgramBuilder& b, const Inst& inst, bool& handled);
bool SelectFragment(ProgramBuilder& b, const Inst& inst, bool& handled);

// Whether the handler SelectArithmetic picks for opcode `opcode` is elementwise (simt's Apply* helpers):
// each lane's operands are read before that lane's result is written, component by component,
// so its result may share a slot with an operand of the same layout (register coalescing).
bool ReadsOperandsBeforeWritingResult(uint32_t opcode);

// Superinstructions (simt/superinstruction.h): `fused` runs an instruction whose handler is
// `first` and the next one, whose handler is `second`. Lower `rank` is fused first where pairs
// compete for an instruction.
struct FusedPair {
  Handler first = nullptr, second = nullptr, fused = nullptr;
  uint32_t rank = 0;
};
// The pairs of select_arithmetic.cpp (compare + branch, chains of elementwise operations).
const std::vector<FusedPair>& ArithmeticSuperinstructions();
// The pairs of select_memory.cpp (an element's address and its load or store).
const std::vector<FusedPair>& MemorySuperinstructions();

// Images (select_image.cpp): the descriptor kind a UniformConstant variable of type `type`
// binds (none when it is no image, sampler or sampled image), and OpLoad of such a variable.
std::optional<DescriptorKind> ImageDescriptorKind(const TypeTable& types, uint32_t type);
bool EmitImageLoad(ProgramBuilder& b, const Inst& inst);
bool SelectImage(ProgramBuilder& b, const Inst& inst, bool& handled);

// A store of register `src` through pointer `ptr_id` for the active lanes (select_memory.cpp),
// for instructions with a pointer output (GLSL.std.450 Modf, Frexp).
bool EmitStoreThrough(ProgramBuilder& b, const Inst& inst, uint32_t ptr_id, uint32_t src);
// OpBitcast between PhysicalStorageBuffer pointers and uint64 / uvec2 (select_memory.cpp).
bool EmitPointerBitcast(ProgramBuilder& b, const Inst& inst);
// The memory half of OpMemoryBarrier / OpControlBarrier, whose memory scope and semantics are
// the given words: a host fence when the scope reaches past the workgroup (select_atomic.cpp).
bool EmitMemoryBarrier(ProgramBuilder& b, const Inst& inst, uint32_t scope_word, uint32_t semantics_word);

}  // namespace vksim::spirv_exec
