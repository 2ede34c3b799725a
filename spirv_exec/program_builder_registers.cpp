// The register file of a SPIR-V Program, laid out in three parts (kernel.h, "Registers"):
//   1. constants, variable addresses and function-scope OpUndef values (zero): the constant
//      image, copied once into each pooled warp and never written;
//   2. the SSA values and parameters of each function, placed by simt/register_allocation.h
//      so that values whose live ranges do not overlap share a slot (one region per function:
//      a callee's values never share with the values its callers keep across the call);
//   3. temporaries the selectors allocate while emitting one instruction (AllocateRegister).
// Positions for liveness are the function's SPIR-V instructions in the order EmitFunction
// emits its blocks. A phi result is written, and its incoming value read, at the terminator of
// the predecessor (where simt's CopyPhis runs); every other result is written at its own
// instruction, and every operand word naming a value is a read there (literals that happen to
// equal an id only lengthen a range). A value that shares its register with part of another
// (an extract read in place, a folding guard) counts as a read of that other value. Each phi
// and its incoming values are offered to the allocator's coalescing (register_allocation.h): an
// edge whose copy reads and writes one slot emits no copy (MakeEdge), and elementwise
// instructions are declared in place, so a loop counter `i + 1` can take the slot of `i`.
#include <algorithm>
#include <cstring>

#include <spirv/unified1/spirv.hpp11>

#include "simt/register_allocation.h"
#include "spirv_exec/program_builder.h"

namespace vksim::spirv_exec {
namespace {

constexpr uint32_t kRegAlign = 32;

uint32_t AlignUp(uint32_t v, uint32_t a) { return (v + a - 1) / a * a; }

bool IsTerminator(spv::Op op) {
  switch (op) {
    case spv::Op::OpBranch: case spv::Op::OpBranchConditional: case spv::Op::OpSwitch:
    case spv::Op::OpReturn: case spv::Op::OpReturnValue: case spv::Op::OpKill:
    case spv::Op::OpTerminateInvocation: case spv::Op::OpUnreachable:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::vector<uint32_t> ProgramBuilder::Successors(const Block& block) const {
  const Inst& t = block.body.back();
  switch (static_cast<spv::Op>(t.opcode())) {
    case spv::Op::OpBranch: return {t.word(1)};
    case spv::Op::OpBranchConditional: return {t.word(2), t.word(3)};
    case spv::Op::OpSwitch: {
      // (literal, label) pairs; a selector wider than 32 bits has 2-word literals.
      const uint32_t literal_words = types_.Get(ValueType(t.word(1))).width > 32 ? 2 : 1;
      std::vector<uint32_t> s{t.word(2)};
      for (uint32_t i = 3; i + literal_words < t.in.count; i += literal_words + 1) s.push_back(t.word(i + literal_words));
      return s;
    }
    default: return {};
  }
}

bool ProgramBuilder::ComputeBlockOrder(const Function& fn, BlockOrder& bo) {
  for (uint32_t i = 0; i < fn.blocks.size(); ++i) bo.block_index[fn.blocks[i].label] = i;
  // Successors, plus continue -> merge for loops (program_builder.cpp, "Block order").
  const auto n = static_cast<uint32_t>(fn.blocks.size());
  std::vector<std::vector<uint32_t>>& succ = bo.successors;
  succ.assign(n, {});
  for (uint32_t i = 0; i < n; ++i) {
    const Block& b = fn.blocks[i];
    if (b.body.empty() || !IsTerminator(static_cast<spv::Op>(b.body.back().opcode()))) {
      error_ = "block " + module_.NameOf(b.label) + " has no terminator";
      return false;
    }
    for (uint32_t s : Successors(b)) {
      auto it = bo.block_index.find(s);
      if (it != bo.block_index.end()) succ[i].push_back(it->second);
    }
    if (b.is_loop_header) {
      auto c = bo.block_index.find(b.continue_target);
      auto m = bo.block_index.find(b.merge);
      if (c != bo.block_index.end() && m != bo.block_index.end() && c->second != i) succ[c->second].push_back(m->second);
      if (m != bo.block_index.end()) succ[i].push_back(m->second);
    } else if (b.merge != 0) {
      auto m = bo.block_index.find(b.merge);
      if (m != bo.block_index.end()) succ[i].push_back(m->second);
    }
  }
  // Iterative DFS post-order from the entry block.
  std::vector<uint32_t> post;
  std::vector<uint8_t> state(n, 0);  // 0 new, 1 on stack, 2 done
  std::vector<std::pair<uint32_t, uint32_t>> stack{{0, 0}};
  state[0] = 1;
  while (!stack.empty()) {
    auto& [node, next] = stack.back();
    if (next < succ[node].size()) {
      const uint32_t s = succ[node][next++];
      if (state[s] == 0) {
        state[s] = 1;
        stack.emplace_back(s, 0);
      }
      continue;
    }
    state[node] = 2;
    post.push_back(node);
    stack.pop_back();
  }
  bo.emit_order.assign(post.rbegin(), post.rend());
  for (uint32_t i = 0; i < n; ++i) {
    if (state[i] == 0) bo.emit_order.push_back(i);  // unreachable: last
  }
  bo.order.assign(n, 0);
  for (uint32_t i = 0; i < n; ++i) bo.order[bo.emit_order[i]] = i;
  return true;
}

// An extracted part used only in its own block can be read in place: the source is not
// written again before the block ends (SSA values change only when their own instruction
// runs, and phi copies happen at the block's end), so the result aliases the source's leaves.
bool ProgramBuilder::ExtractAliasPrefix(const Inst& inst, uint32_t& prefix) const {
  uint32_t type = ValueType(inst.word(3));
  prefix = 0;
  for (uint32_t i = 4; i < inst.in.count; ++i) {
    const Type& t = types_.Get(type);
    const uint32_t index = inst.word(i);
    if (t.cls == TypeClass::kStruct) {
      if (index >= t.members.size()) return false;
      for (uint32_t m = 0; m < index; ++m) prefix += types_.Get(t.members[m]).regs.lane_bytes();
      type = t.members[index];
    } else if (t.cls == TypeClass::kVector || t.cls == TypeClass::kMatrix || t.cls == TypeClass::kArray) {
      if (index >= t.count) return false;
      prefix += index * types_.Get(t.element).regs.lane_bytes();
      type = t.element;
    } else {
      return false;
    }
  }
  return true;
}

// Function variables (any function: no recursion, so one static copy each) are roots in the
// per-lane arena; their addresses are constants. A function-scope OpUndef is a constant too:
// zero, so an undefined value reads the same however registers are shared.
bool ProgramBuilder::PlaceFunctionConstants() {
  for (uint32_t fid : reachable_functions_) {
    const Function& fn = *module_.FindFunction(fid);
    for (const Block& block : fn.blocks) {
      for (const Inst& inst : block.body) {
        const auto op = static_cast<spv::Op>(inst.opcode());
        if (op == spv::Op::OpUndef) {
          const uint32_t type = inst.word(1), id = inst.word(2);
          if (id >= module_.bound || !types_.IsType(type)) continue;
          if (!types_.Get(type).HasRegisterForm()) return Fail(inst, types_.RegisterLimitMessage(type));
          value_types_[id] = type;
          regs_[id] = AllocateRegister(type);
          program_.constant_image.resize(next_reg_, std::byte{0});
          if (types_.Get(type).cls == TypeClass::kPointer) pointers_[id] = DynamicPointer(type);
          continue;
        }
        if (op != spv::Op::OpVariable) continue;
        const uint32_t type = inst.word(1), id = inst.word(2);
        const uint32_t pointee = types_.Get(type).element;
        RootInfo root;
        root.kind = RootKind::kInvocation;
        root.space = simt::MemorySpace::kInvocation;
        const uint64_t align = std::max<uint32_t>(types_.MemAlign(pointee), 8);
        program_.invocation_bytes = (program_.invocation_bytes + align - 1) / align * align;
        root.offset = program_.invocation_bytes;
        root.size = types_.MemSize(pointee);
        program_.invocation_bytes += root.size;
        const uint32_t r = AddRoot(root);
        regs_[id] = AllocateRegister(type);
        program_.constant_image.resize(next_reg_, std::byte{0});
        const uint64_t value = uint64_t{r} << kRootShift;
        for (uint32_t l = 0; l < width(); ++l) std::memcpy(program_.constant_image.data() + regs_[id] + l * 8, &value, 8);
        PointerInfo info;
        info.pointee = pointee;
        info.storage = static_cast<uint32_t>(spv::StorageClass::Function);
        info.space = simt::MemorySpace::kInvocation;
        info.root = r;
        pointers_[id] = info;
      }
    }
  }
  return error_.empty();
}

bool ProgramBuilder::AllocateFunctionRegisters(const Function& fn, uint32_t function_index) {
  if (fn.blocks.empty()) {
    error_ = "function " + module_.NameOf(fn.id) + " has no body";
    return false;
  }
  std::unordered_set<uint32_t> local;
  FindLocalValues(fn, local);
  // The values of the function (index into problem.values), and the values that read another
  // one's register in place (id -> (source id, leaf prefix)), in definition order.
  std::unordered_map<uint32_t, uint32_t> value_index;
  std::vector<uint32_t> value_ids;
  std::vector<std::pair<uint32_t, std::pair<uint32_t, uint32_t>>> aliases;
  std::unordered_map<uint32_t, uint32_t> alias_root;  // alias id -> value index it reads
  simt::RegisterAllocationProblem problem;
  problem.reuse = reuse_registers_;
  constexpr uint32_t kPlaced = 0;  // regs_ marker: the value will have a register
  auto add_value = [&](uint32_t id, uint32_t type) {
    value_index[id] = static_cast<uint32_t>(value_ids.size());
    value_ids.push_back(id);
    simt::AllocationValue v;
    v.bytes = std::max(1u, types_.Get(type).regs.lane_bytes()) * width();
    v.alignment = kRegAlign;
    problem.values.push_back(std::move(v));
    regs_[id] = kPlaced;
  };
  for (size_t i = 0; i < fn.params.size(); ++i) {
    value_types_[fn.params[i]] = fn.param_types[i];
    if (!types_.Get(fn.param_types[i]).HasRegisterForm()) {
      error_ = "a parameter of " + module_.NameOf(fn.id) + ": " + types_.RegisterLimitMessage(fn.param_types[i]);
      return false;
    }
    add_value(fn.params[i], fn.param_types[i]);
  }
  for (const Block& block : fn.blocks) {
    for (const Inst& inst : block.body) {
      const grammar::InstructionInfo* info = grammar::FindInstruction(inst.opcode());
      if (info == nullptr || !info->has_result || !info->has_result_type) continue;
      const uint32_t id = inst.word(2), type = inst.word(1);
      if (id >= module_.bound || !types_.IsType(type)) continue;
      value_types_[id] = type;
      const auto op = static_cast<spv::Op>(inst.opcode());
      if (op == spv::Op::OpVariable || op == spv::Op::OpUndef) continue;  // constants (PlaceFunctionConstants)
      uint32_t prefix = 0;
      if (op == spv::Op::OpCompositeExtract && local.count(id) && HasReg(inst.word(3)) &&
          ExtractAliasPrefix(inst, prefix)) {
        aliases.push_back({id, {inst.word(3), prefix}});  // shares the source's register: nothing to copy
        aliases_.insert(id);
        regs_[id] = kPlaced;
        continue;
      }
      if (IsFoldingGuard(inst) && local.count(id) && HasReg(inst.word(5))) {
        aliases.push_back({id, {inst.word(5), 0}});  // the guard is its operand (optimizer_guards.h)
        aliases_.insert(id);
        regs_[id] = kPlaced;
        continue;
      }
      if (!types_.Get(type).HasRegisterForm()) return Fail(inst, types_.RegisterLimitMessage(type));
      add_value(id, type);
      // A pointer, wherever it came from (phi, select, call, load: variable pointers), has
      // its root read per lane; instructions that know more (access chains) refine this.
      if (types_.Get(type).cls == TypeClass::kPointer) pointers_[id] = DynamicPointer(type);
    }
  }
  for (const auto& [id, source] : aliases) {
    auto root = alias_root.find(source.first);
    if (root != alias_root.end()) {
      alias_root[id] = root->second;
    } else if (auto v = value_index.find(source.first); v != value_index.end()) {
      alias_root[id] = v->second;
    }  // else the source is a constant: nothing to keep alive
  }
  auto value_of = [&](uint32_t id) -> uint32_t {
    if (auto v = value_index.find(id); v != value_index.end()) return v->second;
    if (auto a = alias_root.find(id); a != alias_root.end()) return a->second;
    return ~0u;
  };

  // Positions: the function's instructions in emission order.
  BlockOrder& bo = block_orders_[function_index];
  if (!ComputeBlockOrder(fn, bo)) return false;
  const auto n = static_cast<uint32_t>(fn.blocks.size());
  std::vector<uint32_t> begin(n, 0), terminator(n, 0);
  uint32_t position = 0;
  for (uint32_t bi : bo.emit_order) {
    begin[bi] = position;
    position += static_cast<uint32_t>(fn.blocks[bi].body.size());
    terminator[bi] = position - 1;
  }
  problem.blocks.resize(n);
  for (uint32_t k = 0; k < n; ++k) {
    const uint32_t bi = bo.emit_order[k];
    simt::AllocationBlock& block = problem.blocks[k];
    block.begin = begin[bi];
    block.end = terminator[bi] + 1;
    for (uint32_t s : bo.successors[bi]) block.successors.push_back(bo.order[s]);
  }
  for (uint32_t id : fn.params) problem.values[value_index.at(id)].defs.push_back(0);
  std::vector<simt::AllocationCopy> back_copies, forward_copies;
  for (uint32_t bi = 0; bi < n; ++bi) {
    uint32_t p = begin[bi];
    for (const Inst& inst : fn.blocks[bi].body) {
      const grammar::InstructionInfo* info = grammar::FindInstruction(inst.opcode());
      const bool has_result = info != nullptr && info->has_result && info->has_result_type;
      if (static_cast<spv::Op>(inst.opcode()) == spv::Op::OpPhi) {
        // Written and read at each predecessor's terminator (the edge's phi copies, which write
        // after every read there). A phi and an incoming value of its own may share a slot
        // (coalescing), which makes that edge's copy a no-op: back edges are offered first.
        const uint32_t result = value_of(inst.word(2));
        for (uint32_t i = 3; i + 1 < inst.in.count; i += 2) {
          auto pred = bo.block_index.find(inst.word(i + 1));
          if (pred == bo.block_index.end()) continue;
          const uint32_t at = terminator[pred->second];
          if (result != ~0u) problem.values[result].late_defs.push_back(at);
          const uint32_t v = value_of(inst.word(i));
          if (v != ~0u) problem.values[v].uses.push_back(at);
          if (result != ~0u && v != ~0u && value_index.count(inst.word(i)) != 0 && value_index.count(inst.word(2)) != 0) {
            const bool back_edge = bo.order[pred->second] >= bo.order[bi];
            (back_edge ? back_copies : forward_copies).push_back(simt::AllocationCopy{result, v});
          }
        }
      } else {
        if (ReadsOperandsBeforeWritingResult(inst.opcode())) problem.in_place.push_back(p);
        const uint32_t first = has_result ? 3 : 1;
        for (uint32_t i = first; i < inst.in.count; ++i) {
          if (const uint32_t v = value_of(inst.word(i)); v != ~0u) problem.values[v].uses.push_back(p);
        }
        if (has_result) {
          if (auto v = value_index.find(inst.word(2)); v != value_index.end()) problem.values[v->second].defs.push_back(p);
        }
      }
      ++p;
    }
  }
  problem.copies = std::move(back_copies);
  problem.copies.insert(problem.copies.end(), forward_copies.begin(), forward_copies.end());
  problem.base = AlignUp(next_reg_, kRegAlign);
  const simt::RegisterAllocation allocation = simt::AllocateRegisters(problem);
  for (size_t v = 0; v < value_ids.size(); ++v) regs_[value_ids[v]] = allocation.offsets[v];
  for (const auto& [id, source] : aliases) regs_[id] = regs_[source.first] + source.second * width();
  next_reg_ = AlignUp(allocation.end, kRegAlign);
  return true;
}

// Values every use of which is in the block that defines them, and never in a phi. Any word of
// an instruction that equals an id counts as a use, so literals can only make the answer more
// cautious.
void ProgramBuilder::FindLocalValues(const Function& fn, std::unordered_set<uint32_t>& local) const {
  std::unordered_map<uint32_t, uint32_t> def_block;
  std::unordered_set<uint32_t> escapes;
  for (uint32_t bi = 0; bi < fn.blocks.size(); ++bi) {
    for (const Inst& inst : fn.blocks[bi].body) {
      const grammar::InstructionInfo* info = grammar::FindInstruction(inst.opcode());
      if (info != nullptr && info->has_result && info->has_result_type) def_block[inst.word(2)] = bi;
    }
  }
  for (uint32_t bi = 0; bi < fn.blocks.size(); ++bi) {
    for (const Inst& inst : fn.blocks[bi].body) {
      const bool phi = static_cast<spv::Op>(inst.opcode()) == spv::Op::OpPhi;
      const grammar::InstructionInfo* info = grammar::FindInstruction(inst.opcode());
      const uint32_t first = (info != nullptr && info->has_result && info->has_result_type) ? 3 : 1;
      for (uint32_t i = first; i < inst.in.count; ++i) {
        const uint32_t id = inst.word(i);
        auto def = def_block.find(id);
        if (def != def_block.end() && (phi || def->second != bi)) escapes.insert(id);
      }
    }
  }
  for (const auto& [id, block] : def_block) {
    if (!escapes.count(id)) local.insert(id);
  }
}

}  // namespace vksim::spirv_exec
