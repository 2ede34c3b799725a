// Builds a PTX Program (program.h) from decoded PTX (decode.h) and launches it on the machine.
// The layout rules are program.h's; this file turns each decoded instruction into one machine
// instruction with its handler (handlers.cpp) chosen once, here, and refuses by name and line
// every instruction or modifier the handlers do not implement.
#include "ptx_exec/program.h"

#include <algorithm>
#include <functional>
#include <bit>
#include <cstring>
#include <map>
#include <unordered_map>

#include "ptx_exec/decode.h"
#include "ptx_exec/parser.h"
#include "ptx_exec/program_internal.h"
#include "simt/control_flow.h"
#include "simt/workgroup_runner.h"

namespace vksim::ptx_exec {
namespace {

using simt::Instr;

constexpr uint32_t kParamRoot = 1, kSharedRoot = 2, kLocalRoot = 3, kFirstBufferRoot = 4;

struct BuildFailure {
  std::string message;
};

uint64_t AlignUp(uint64_t value, uint64_t alignment) {
  return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

class ProgramBuilder {
 public:
  ProgramBuilder(const DecodedModule& module, const Module& syntax, const FunctionCode& function,
                 const PtxProgramOptions& options)
      : module_(module), syntax_(syntax), function_(function), options_(options) {}

  std::shared_ptr<Program> Build() {
    auto program = std::make_shared<Program>();
    p_ = program.get();
    p_->name = options_.name.empty() ? "ptx" : options_.name;
    p_->entry_point = function_.name;
    p_->width = options_.warp_width;
    p_->workgroup_size = options_.block_size;
    const uint64_t threads = options_.block_size.Volume();
    if (threads == 0 || threads > 1024) Fail("a CTA holds 1 to 1024 threads, not " + std::to_string(threads));
    p_->warps_per_workgroup = static_cast<uint32_t>((threads + p_->width - 1) / p_->width);
    p_->info.entry_point = function_.name;
    p_->info.block_size = options_.block_size;
    p_->info.warp_width = options_.warp_width;
    p_->param_root = kParamRoot;
    p_->shared_root = kSharedRoot;
    p_->local_root = kLocalRoot;
    LayOutVariables();
    LayOutRegisters();
    EmitCode();
    p_->constant_image.resize(constant_region_);
    p_->info.instruction_count = static_cast<uint32_t>(function_.instructions.size());
    // What each machine instruction came from (DescribePtxInstructions).
    for (const Instr& instr : p_->code) {
      PtxInstructionSource source;
      if (instr.source < function_.instructions.size()) {
        const DecodedInstruction& inst = function_.instructions[instr.source];
        source.line = inst.where.line;
        source.column = inst.where.column;
        source.text = inst.text;
      }
      p_->instruction_sources.push_back(std::move(source));
    }
    return program;
  }

 private:
  [[noreturn]] void Fail(std::string message) { throw BuildFailure{std::move(message)}; }
  [[noreturn]] void Fail(const DecodedInstruction& inst, const std::string& why) {
    Fail(std::to_string(inst.where.line) + ":" + std::to_string(inst.where.column) + ": " +
         inst.text + ": " + why);
  }

  // --- Memory layout -------------------------------------------------------------------------
  struct Placement {
    uint32_t root = 0;
    uint64_t offset = 0;
  };

  void LayOutVariables() {
    uint64_t params = 0, shared = 0, local = 0;
    for (const NamedVariable& variable : function_.variables) {
      const uint64_t alignment = std::max<uint64_t>(variable.alignment, std::min<uint64_t>(8, std::bit_ceil(std::max<uint64_t>(1, variable.bytes))));
      if (variable.is_parameter) {
        params = AlignUp(params, alignment);
        placements_[variable.name] = {kParamRoot, params};
        PtxParameterInfo info;
        info.name = variable.name;
        info.offset = static_cast<uint32_t>(params);
        info.bytes = static_cast<uint32_t>(variable.bytes);
        info.is_pointer_sized = variable.bytes == 8 && module_.address_size == 64;
        p_->info.parameters.push_back(info);
        params += variable.bytes;
      } else if (variable.space == StateSpace::kShared) {
        if (variable.bytes == 0) Fail("dynamic (extern, unsized) .shared memory is not supported yet: " + variable.name);
        shared = AlignUp(shared, alignment);
        placements_[variable.name] = {kSharedRoot, shared};
        shared += variable.bytes;
      } else if (variable.space == StateSpace::kLocal) {
        local = AlignUp(local, alignment);
        placements_[variable.name] = {kLocalRoot, local};
        local += variable.bytes;
      } else if (variable.space == StateSpace::kParam && !variable.is_result) {
        Fail(".param variables of call sequences are not supported yet (" + variable.name + ")");
      } else {
        Fail(std::string(StateSpaceName(variable.space)) + " variables in a kernel are not supported yet (" +
             variable.name + ")");
      }
    }
    for (const Variable& variable : syntax_.variables) {
      if (variable.space != StateSpace::kShared) continue;
      // Module-scope .shared variables: one copy per CTA, like function-scope ones.
      uint64_t bytes = ScalarTypeBytes(ScalarTypeFromName(variable.type.name).value_or(ScalarType::kB8)) * variable.vector_width;
      for (uint64_t d : variable.dimensions) bytes *= d;
      if (bytes == 0) Fail("dynamic (extern, unsized) .shared memory is not supported yet: " + variable.name);
      shared = AlignUp(shared, std::max<uint64_t>(variable.alignment, 4));
      placements_[variable.name] = {kSharedRoot, shared};
      shared += bytes;
    }
    p_->roots.assign(kFirstBufferRoot + function_.variables.size(), simt::RootInfo{});
    p_->roots[kParamRoot] = simt::RootInfo{simt::RootKind::kParameter, simt::MemorySpace::kParameter, 0, 0, 0, 0, params, false};
    p_->roots[kSharedRoot] = simt::RootInfo{simt::RootKind::kWorkgroup, simt::MemorySpace::kWorkgroup, 0, 0, 0, 0, shared, true};
    p_->roots[kLocalRoot] = simt::RootInfo{simt::RootKind::kInvocation, simt::MemorySpace::kInvocation, 0, 0, 0, 0, local, true};
    for (size_t i = 0; i < p_->info.parameters.size(); ++i) {
      p_->roots[kFirstBufferRoot + i] = simt::RootInfo{simt::RootKind::kBinding, simt::MemorySpace::kGlobal, 0, static_cast<uint32_t>(i), 0, 0, 0, true};
    }
    p_->info.parameter_bytes = static_cast<uint32_t>(params);
    p_->info.shared_bytes = static_cast<uint32_t>(shared);
    p_->workgroup_bytes = shared;
    p_->invocation_bytes = AlignUp(local, 8);
  }

  // --- Registers -----------------------------------------------------------------------------
  // The constant region comes first (the machine copies it into every warp); its size is
  // bounded by the operands that can be constants, so the PTX registers can be placed first.
  void LayOutRegisters() {
    uint64_t constant_operands = 0;
    for (const DecodedInstruction& inst : function_.instructions) constant_operands += inst.operands.size() + 1;
    const uint64_t slot = uint64_t{8} * p_->width;
    const uint64_t region = constant_operands * slot;
    if (region > (1u << 28)) Fail("too many constant operands");
    constant_region_ = 0;
    uint64_t offset = region;
    for (const RegisterInfo& reg : function_.registers) {
      if (reg.vector_width != 1) Fail("vector registers (.v2/.v4 .reg) are not supported yet: " + reg.name);
      const uint32_t bytes = std::max<uint32_t>(1, ScalarTypeBytes(reg.type));
      if (bytes > 8) Fail("registers wider than 64 bits are not supported yet: " + reg.name);
      register_offsets_.push_back(static_cast<uint32_t>(offset));
      register_bytes_.push_back(bytes);
      offset = AlignUp(offset + uint64_t{bytes} * p_->width, 64);
    }
    if (offset > (1u << 30)) Fail("the register file is too large");
    p_->register_bytes = static_cast<uint32_t>(offset);
    p_->constant_image.assign(region, std::byte{0});
  }

  uint32_t Constant(uint64_t bits, uint32_t bytes) {
    const uint32_t offset = constant_region_;
    for (uint32_t l = 0; l < p_->width; ++l) {
      std::memcpy(p_->constant_image.data() + offset + size_t{l} * bytes, &bits, bytes);
    }
    constant_region_ += 8 * p_->width;
    return offset;
  }

  // The register offset holding operand `operand` as a value of `type`.
  uint32_t Value(const DecodedInstruction& inst, const DecodedOperand& operand, ScalarType type) {
    const uint32_t bytes = std::max<uint32_t>(1, ScalarTypeBytes(type));
    switch (operand.kind) {
      case DecodedOperand::Kind::kRegister: {
        if (register_bytes_[operand.reg] != bytes) {
          Fail(inst, "register " + function_.registers[operand.reg].name + " is " +
                         std::to_string(register_bytes_[operand.reg] * 8) + " bits, the operand needs " +
                         std::to_string(bytes * 8));
        }
        if (operand.negated) Fail(inst, "a negated predicate operand is only supported in setp");
        return register_offsets_[operand.reg];
      }
      case DecodedOperand::Kind::kImmediate: {
        uint64_t bits = operand.bits;
        if (IsFloat(type)) {
          if (!operand.immediate_is_float) Fail(inst, "an integer constant for a float operand");
          if (type == ScalarType::kF32 && !operand.immediate_is_f32) {
            bits = std::bit_cast<uint32_t>(static_cast<float>(std::bit_cast<double>(bits)));
          } else if (type == ScalarType::kF64 && operand.immediate_is_f32) {
            bits = std::bit_cast<uint64_t>(static_cast<double>(std::bit_cast<float>(static_cast<uint32_t>(bits))));
          }
        } else if (operand.immediate_is_float) {
          if (!(operand.immediate_is_f32 ? bytes == 4 : bytes == 8)) Fail(inst, "a float constant for an integer operand");
        }
        return Constant(bits, bytes);
      }
      case DecodedOperand::Kind::kSymbolAddress: {
        auto it = placements_.find(operand.symbol);
        if (it == placements_.end()) Fail(inst, "the address of " + operand.symbol + " is not supported yet");
        return Constant(it->second.offset, bytes);  // an offset in its space's window (.param too)
      }
      case DecodedOperand::Kind::kSpecial:
        Fail(inst, "special registers are supported as the source of mov only");
      case DecodedOperand::Kind::kNone:
      case DecodedOperand::Kind::kAddress:
      case DecodedOperand::Kind::kImageAddress:
      case DecodedOperand::Kind::kLabel:
      case DecodedOperand::Kind::kFunction:
      case DecodedOperand::Kind::kVector:
      case DecodedOperand::Kind::kSink:
        break;
    }
    Fail(inst, "unsupported operand");
  }

  uint32_t Destination(const DecodedInstruction& inst, const DecodedOperand& operand, ScalarType type) {
    if (operand.kind != DecodedOperand::Kind::kRegister) Fail(inst, "the destination must be a register");
    return Value(inst, operand, type);
  }

  // --- Code ----------------------------------------------------------------------------------
  // The order in which the machine runs waiting lanes (lowest first). Lanes that diverge at a
  // branch must all reach its immediate post-dominator before any goes past it, so every block
  // between a branch and its post-dominator comes before the post-dominator, and every forward
  // edge (not a back edge of the entry's depth-first search) goes from an earlier block to a
  // later one. A reverse postorder alone gives the second rule but not the first: a loop whose
  // exit test is at the top may place its exit before its body, and lanes that leave early
  // would run on (past a barrier, or into a shuffle) without the others. Ties go by reverse
  // postorder; unreachable blocks come last.
  std::vector<uint32_t> BlockOrder() const {
    const uint32_t n = static_cast<uint32_t>(function_.blocks.size());
    std::vector<uint32_t> rpo_rank(n, 0);
    std::vector<std::vector<uint32_t>> forward(n);
    std::vector<uint8_t> state(n, 0);  // 0 unvisited, 1 on the search stack, 2 done
    std::vector<uint32_t> postorder;
    std::vector<std::pair<uint32_t, size_t>> stack;
    if (n > 0) {
      stack.push_back({0, 0});
      state[0] = 1;
    }
    while (!stack.empty()) {
      auto& [block, next] = stack.back();
      const auto& successors = function_.blocks[block].successors;
      if (next < successors.size()) {
        const uint32_t s = successors[next++];
        if (s == kExitBlock) continue;
        if (state[s] != 1) forward[block].push_back(s);  // an edge to a block on the stack is a back edge
        if (state[s] == 0) {
          state[s] = 1;
          stack.push_back({s, 0});
        }
        continue;
      }
      state[block] = 2;
      postorder.push_back(block);
      stack.pop_back();
    }
    uint32_t rank = 0;
    for (size_t i = postorder.size(); i-- > 0;) rpo_rank[postorder[i]] = rank++;
    for (uint32_t b = 0; b < n; ++b) {
      if (state[b] == 0) rpo_rank[b] = rank++;
    }
    // Constraints: forward edges, and region(b) -> ipdom(b) for each branch b.
    std::vector<std::vector<uint32_t>> before(n);  // before[x]: blocks that must follow x
    for (uint32_t b = 0; b < n; ++b) before[b] = forward[b];
    std::vector<uint32_t> seen(n, kExitBlock);
    for (uint32_t b = 0; b < n; ++b) {
      const BasicBlock& block = function_.blocks[b];
      const uint32_t d = block.immediate_post_dominator;
      if (state[b] == 0 || block.successors.size() < 2 || d == kExitBlock || d >= n) continue;
      std::vector<uint32_t> work{b};
      seen[b] = b;
      while (!work.empty()) {
        const uint32_t x = work.back();
        work.pop_back();
        if (x != d) before[x].push_back(d);
        for (uint32_t s : forward[x]) {
          if (s == d || seen[s] == b) continue;
          seen[s] = b;
          work.push_back(s);
        }
      }
    }
    std::vector<uint32_t> incoming(n, 0);
    for (uint32_t x = 0; x < n; ++x) {
      std::sort(before[x].begin(), before[x].end());
      before[x].erase(std::unique(before[x].begin(), before[x].end()), before[x].end());
      for (uint32_t y : before[x]) ++incoming[y];
    }
    // Kahn's algorithm, taking the ready block of lowest reverse-postorder rank first.
    std::vector<std::pair<uint32_t, uint32_t>> ready;  // (rank, block), a min-heap
    auto push = [&](uint32_t b) {
      ready.push_back({rpo_rank[b], b});
      std::push_heap(ready.begin(), ready.end(), std::greater<>());
    };
    for (uint32_t b = 0; b < n; ++b) {
      if (incoming[b] == 0) push(b);
    }
    std::vector<uint32_t> order(n, kExitBlock);
    uint32_t next_order = 0;
    while (!ready.empty()) {
      std::pop_heap(ready.begin(), ready.end(), std::greater<>());
      const uint32_t b = ready.back().second;
      ready.pop_back();
      order[b] = next_order++;
      for (uint32_t y : before[b]) {
        if (--incoming[y] == 0) push(y);
      }
    }
    // Irreducible flow could leave a cycle of constraints: those blocks keep their rank order.
    std::vector<uint32_t> left;
    for (uint32_t b = 0; b < n; ++b) {
      if (order[b] == kExitBlock) left.push_back(b);
    }
    std::sort(left.begin(), left.end(), [&](uint32_t a, uint32_t c) { return rpo_rank[a] < rpo_rank[c]; });
    for (uint32_t b : left) order[b] = next_order++;
    return order;
  }

  void EmitCode() {
    const size_t block_count = function_.blocks.size();
    const std::vector<uint32_t> order = BlockOrder();
    return_order_ = static_cast<uint32_t>(block_count);  // leaving the kernel comes after every block
    block_pc_.assign(block_count, 0);
    std::vector<std::pair<uint32_t, uint32_t>> pending_edges;  // edge index, target block
    for (size_t b = 0; b < block_count; ++b) {
      const BasicBlock& block = function_.blocks[b];
      block_pc_[b] = static_cast<uint32_t>(p_->code.size());
      const uint32_t count = block.end - block.first;
      const bool has_next = b + 1 < block_count;
      auto edge_to = [&](uint32_t target) {
        const uint32_t index = static_cast<uint32_t>(p_->edges.size());
        simt::Edge edge;
        edge.target_order = order[target];
        p_->edges.push_back(edge);
        pending_edges.push_back({index, target});
        return index;
      };
      for (uint32_t i = block.first; i < block.end; ++i) {
        const DecodedInstruction& inst = function_.instructions[i];
        const bool last = i + 1 == block.end;
        const Operation op = inst.operation;
        if (last && (op == Operation::kBra || op == Operation::kRet || op == Operation::kExit)) break;
        if (op == Operation::kBra || op == Operation::kRet || op == Operation::kExit) {
          Fail(inst, "internal: control flow inside a block");
        }
        EmitInstruction(inst, i);
      }
      Instr terminator;
      terminator.n = std::max<uint32_t>(1, count);
      terminator.source = block.end > block.first ? block.end - 1 : 0;
      const DecodedInstruction* last = block.end > block.first ? &function_.instructions[block.end - 1] : nullptr;
      const Operation last_op = last != nullptr ? last->operation : Operation::kRet;
      if (last != nullptr && last_op == Operation::kBra) {
        const uint32_t target = function_.block_of_instruction[last->operands[0].label];
        if (!last->guard) {
          terminator.run = &simt::handlers::Branch;
          terminator.a = edge_to(target);
        } else {
          const uint32_t taken = edge_to(target);
          const uint32_t fallthrough = has_next ? edge_to(static_cast<uint32_t>(b + 1)) : ReturnEdge();
          terminator.run = &simt::handlers::BranchConditional;
          terminator.r = register_offsets_[*last->guard];
          terminator.a = last->guard_negated ? fallthrough : taken;
          terminator.b = last->guard_negated ? taken : fallthrough;
        }
      } else if (last != nullptr && (last_op == Operation::kRet || last_op == Operation::kExit)) {
        if (!last->guard) {
          terminator.run = &simt::handlers::Return;
        } else {
          const uint32_t leave = ReturnEdge();
          const uint32_t stay = has_next ? edge_to(static_cast<uint32_t>(b + 1)) : ReturnEdge();
          terminator.run = &simt::handlers::BranchConditional;
          terminator.r = register_offsets_[*last->guard];
          terminator.a = last->guard_negated ? stay : leave;
          terminator.b = last->guard_negated ? leave : stay;
        }
      } else if (has_next) {
        terminator.run = &simt::handlers::Branch;  // fall through, meeting lanes waiting there
        terminator.a = edge_to(static_cast<uint32_t>(b + 1));
      } else {
        terminator.run = &simt::handlers::Return;
      }
      p_->code.push_back(terminator);
    }
    if (block_count == 0) {
      Instr ret;  // an empty body: every lane returns at once
      ret.run = &simt::handlers::Return;
      p_->code.push_back(ret);
    }
    for (const auto& [edge, target] : pending_edges) p_->edges[edge].target_pc = block_pc_[target];
    if (return_edge_ != kNoEdge) {
      Instr ret;
      ret.run = &simt::handlers::Return;
      p_->edges[return_edge_].target_pc = static_cast<uint32_t>(p_->code.size());
      p_->code.push_back(ret);
    }
    p_->entry_pc = 0;
    for (const DecodedInstruction& inst : function_.instructions) {
      simt::SourceRef ref;
      ref.word_offset = inst.where.line;
      ref.opcode = static_cast<uint32_t>(inst.operation);
      ref.text = std::to_string(inst.where.line) + ": " + inst.text;
      p_->sources.push_back(std::move(ref));
    }
  }

  static constexpr uint32_t kNoEdge = 0xffffffffu;
  uint32_t ReturnEdge() {
    if (return_edge_ == kNoEdge) {
      return_edge_ = static_cast<uint32_t>(p_->edges.size());
      simt::Edge edge;
      edge.target_order = return_order_;
      p_->edges.push_back(edge);
    }
    return return_edge_;
  }

  void Push(const DecodedInstruction& inst, Instr instr, uint32_t index) {
    if (instr.run == nullptr) Fail(inst, "not supported yet by the PTX executor");
    instr.source = index;
    if (inst.guard) {
      GuardedInfo guarded;
      guarded.inner = instr;
      guarded.guard = register_offsets_[*inst.guard];
      guarded.negated = inst.guard_negated;
      Instr wrapper;
      wrapper.run = PickGuarded();
      wrapper.aux = static_cast<uint32_t>(p_->guarded.size());
      wrapper.source = index;
      p_->guarded.push_back(guarded);
      p_->code.push_back(wrapper);
      return;
    }
    p_->code.push_back(instr);
  }

  MemoryOp Address(const DecodedInstruction& inst, const DecodedOperand& address) {
    MemoryOp m;
    m.offset = address.bits;
    if (!address.symbol.empty()) {
      auto it = placements_.find(address.symbol);
      if (it == placements_.end()) Fail(inst, "variable " + address.symbol + " is not supported yet");
      const Placement& placement = it->second;
      m.space = placement.root == kParamRoot ? AddressSpace::kParam
                : placement.root == kSharedRoot ? AddressSpace::kShared
                                                : AddressSpace::kLocal;
      m.root = placement.root;
      m.offset += placement.offset;
      const StateSpace expected = m.space == AddressSpace::kParam ? StateSpace::kParam
                                  : m.space == AddressSpace::kShared ? StateSpace::kShared
                                                                      : StateSpace::kLocal;
      if (inst.space != expected && inst.space != StateSpace::kGeneric) {
        Fail(inst, "the variable " + address.symbol + " is not in the " + StateSpaceName(inst.space) + " space");
      }
      if (inst.space == StateSpace::kGeneric && m.space != AddressSpace::kParam) {
        Fail(inst, "generic access to a variable by name is not supported yet");
      }
      return m;
    }
    if (address.has_base_register) {
      m.has_base = true;
      m.base_reg = register_offsets_[address.reg];
      m.base_bytes = register_bytes_[address.reg];
      if (m.base_bytes != 4 && m.base_bytes != 8) Fail(inst, "an address register must be 32 or 64 bits");
    }
    switch (inst.space) {
      case StateSpace::kShared: m.space = AddressSpace::kShared; m.root = kSharedRoot; break;
      case StateSpace::kLocal: m.space = AddressSpace::kLocal; m.root = kLocalRoot; break;
      case StateSpace::kParam: m.space = AddressSpace::kParam; m.root = kParamRoot; break;
      case StateSpace::kGlobal:
      case StateSpace::kGeneric:
        m.space = AddressSpace::kPointer;
        if (m.has_base && m.base_bytes != 8) Fail(inst, "a 32-bit global or generic address in a 64-bit module");
        break;
      case StateSpace::kConst:
      case StateSpace::kReg:
      case StateSpace::kSreg:
        Fail(inst, std::string("loads from ") + StateSpaceName(inst.space) + " are not supported yet");
    }
    return m;
  }

  void EmitMemory(const DecodedInstruction& inst, uint32_t index, bool is_load) {
    const DecodedOperand& address = inst.operands[is_load ? 1 : 0];
    const DecodedOperand& data = inst.operands[is_load ? 0 : 1];
    if (inst.operands.size() != 2) Fail(inst, "cache-policy operands are not supported yet");
    MemoryOp m = Address(inst, address);
    m.element_bytes = ScalarTypeBytes(inst.type);
    if (m.element_bytes == 0 || m.element_bytes > 8) Fail(inst, "unsupported access size");
    m.sign_extend = IsSigned(inst.type);
    m.count = inst.vector_width;
    std::vector<const DecodedOperand*> elements;
    if (data.kind == DecodedOperand::Kind::kVector) {
      for (const DecodedOperand& e : data.elements) elements.push_back(&e);
    } else {
      elements.push_back(&data);
    }
    if (elements.size() != m.count) Fail(inst, "the vector operand does not match ." + std::string("v") + std::to_string(m.count));
    m.register_bytes = 0;
    for (uint32_t e = 0; e < m.count; ++e) {
      const DecodedOperand& element = *elements[e];
      if (element.kind == DecodedOperand::Kind::kSink) {
        m.sink[e] = true;
        continue;
      }
      uint32_t bytes = m.element_bytes;
      if (element.kind == DecodedOperand::Kind::kRegister) bytes = register_bytes_[element.reg];
      if (bytes < m.element_bytes || (m.register_bytes != 0 && bytes != m.register_bytes)) {
        Fail(inst, "register sizes do not fit the access");
      }
      m.register_bytes = bytes;
      if (is_load) {
        if (element.kind != DecodedOperand::Kind::kRegister) Fail(inst, "loads write registers");
        m.regs[e] = register_offsets_[element.reg];
      } else {
        ScalarType as = bytes == 1 ? ScalarType::kB8 : bytes == 2 ? ScalarType::kB16 : bytes == 4 ? ScalarType::kB32 : ScalarType::kB64;
        if (IsFloat(inst.type) && bytes == m.element_bytes) as = inst.type;
        m.regs[e] = Value(inst, element, as);
      }
    }
    if (m.register_bytes == 0) m.register_bytes = m.element_bytes;
    Instr instr;
    instr.run = is_load ? PickLoad() : PickStore();
    instr.aux = static_cast<uint32_t>(p_->memory_ops.size());
    p_->memory_ops.push_back(m);
    Push(inst, instr, index);
  }

  // tex, tld4, txq, suld, sust, suq: the operands in a TextureOp (handlers_texture.cpp says
  // what each operation reads).
  void EmitTexture(const DecodedInstruction& inst, uint32_t index) {
    const Operation op = inst.operation;
    TextureOp t;
    t.operation = op;
    t.geometry = inst.geometry;
    t.lod = inst.lod;
    t.query = inst.query;
    t.clamp = inst.surface_clamp;
    t.component = inst.gather_component;
    auto elements_of = [&](const DecodedOperand& operand) {
      std::vector<const DecodedOperand*> list;
      if (operand.kind == DecodedOperand::Kind::kVector) {
        for (const DecodedOperand& e : operand.elements) list.push_back(&e);
      } else {
        list.push_back(&operand);
      }
      if (list.size() > 4) Fail(inst, "a vector of more than four elements");
      return list;
    };
    auto handle = [&](const DecodedOperand& operand) {
      if (register_bytes_[operand.reg] != 8) Fail(inst, "a texture, sampler or surface handle is a 64-bit register");
      return register_offsets_[operand.reg];
    };
    if (inst.geometry == TextureGeometry::k2dms || inst.geometry == TextureGeometry::kA2dms) {
      Fail(inst, "multisampled textures (.2dms, .a2dms) are not supported yet");
    }
    const bool is_query = op == Operation::kTxq || op == Operation::kSuq;
    const bool is_surface = op == Operation::kSuld || op == Operation::kSust;
    if (is_query) {
      const DecodedOperand& address = inst.operands[1];
      t.handle = register_offsets_[address.reg];
      if (register_bytes_[address.reg] != 8) Fail(inst, "a texture or surface handle is a 64-bit register");
      if (inst.type != ScalarType::kB32) Fail(inst, "queries need .b32");
      t.value_count = 1;
      t.values[0] = Destination(inst, inst.operands[0], ScalarType::kB32);
      if (inst.query_level) {
        if (inst.operands.size() != 3) Fail(inst, "txq.level takes d, [a], lod");
        t.has_lod = true;
        t.lod_reg = Value(inst, inst.operands[2], ScalarType::kS32);
      } else if (inst.operands.size() != 2) {
        Fail(inst, "takes d, [a]");
      }
    } else {
      const DecodedOperand& address = inst.operands[op == Operation::kSust ? 0 : 1];
      t.handle = handle(address);
      if (address.elements.empty()) Fail(inst, "the image address has no coordinates");
      if (address.elements.size() == 2) {
        if (is_surface) Fail(inst, "a surface access takes no sampler");
        if (address.elements[0].kind != DecodedOperand::Kind::kRegister) Fail(inst, "the sampler must be a register");
        t.has_sampler = true;
        t.sampler = handle(address.elements[0]);
      }
      const ScalarType element_type = is_surface ? ScalarType::kS32 : inst.source_type;
      if (!is_surface && element_type != ScalarType::kF32 && element_type != ScalarType::kS32) {
        Fail(inst, "coordinates must be .f32 or .s32");
      }
      t.integer_coordinates = element_type == ScalarType::kS32;
      if (op == Operation::kTld4 && t.integer_coordinates) Fail(inst, "tld4 takes .f32 coordinates");
      const bool arrayed = inst.geometry == TextureGeometry::kA1d || inst.geometry == TextureGeometry::kA2d ||
                           inst.geometry == TextureGeometry::kACube;
      const std::vector<const DecodedOperand*> coords = elements_of(address.elements.back());
      for (size_t i = 0; i < coords.size(); ++i) {
        // The array index of .a1d/.a2d/.acube is an unsigned 32-bit integer whatever the coordinates are.
        const ScalarType type = arrayed && i == 0 ? ScalarType::kU32 : element_type;
        t.coords[i] = Value(inst, *coords[i], type == ScalarType::kF32 ? ScalarType::kF32 : ScalarType::kB32);
      }
      t.coord_count = static_cast<uint32_t>(coords.size());
      const uint32_t needed = inst.geometry == TextureGeometry::k1d ? 1
                              : inst.geometry == TextureGeometry::k2d || inst.geometry == TextureGeometry::kA1d ? 2
                                                                                                               : 4;
      if (t.coord_count != needed) Fail(inst, "the geometry takes " + std::to_string(needed) + " coordinates");
      if (is_surface && (inst.geometry == TextureGeometry::kCube || inst.geometry == TextureGeometry::kACube)) {
        Fail(inst, "cube surfaces are not a suld/sust geometry");
      }
      // Data: tex/tld4 write four 32-bit words; suld/sust move vector_width elements of .bN.
      const DecodedOperand& data = inst.operands[op == Operation::kSust ? 1 : 0];
      const std::vector<const DecodedOperand*> values = elements_of(data);
      const uint32_t count = is_surface ? inst.vector_width : 4;
      if (values.size() != count) Fail(inst, "the data vector must have " + std::to_string(count) + " elements");
      if (is_surface && inst.type != ScalarType::kB8 && inst.type != ScalarType::kB16 &&
          inst.type != ScalarType::kB32 && inst.type != ScalarType::kB64) {
        Fail(inst, "surface accesses move .b8 .b16 .b32 or .b64 elements");
      }
      if (!is_surface && inst.type != ScalarType::kF32 && inst.type != ScalarType::kS32 && inst.type != ScalarType::kU32) {
        Fail(inst, "texture results are .f32, .s32 or .u32 (.f16 is not supported yet)");
      }
      t.value_bytes = is_surface ? ScalarTypeBytes(inst.type) : 4;
      const ScalarType as = t.value_bytes == 8 ? ScalarType::kB64 : t.value_bytes == 4 ? ScalarType::kB32
                            : t.value_bytes == 2 ? ScalarType::kB16 : ScalarType::kB8;
      for (uint32_t i = 0; i < count; ++i) {
        if (values[i]->kind == DecodedOperand::Kind::kSink) {
          if (op == Operation::kSust) Fail(inst, "sust needs values, not _");
          t.sink[i] = true;
          continue;
        }
        if (op == Operation::kSust) {
          t.values[i] = Value(inst, *values[i], as);
        } else {
          const ScalarType type = is_surface ? as : inst.type == ScalarType::kF32 ? ScalarType::kF32 : ScalarType::kB32;
          t.values[i] = Destination(inst, *values[i], type);
        }
      }
      t.value_count = count;
      // The optional operands after the address: lod | dPdx, dPdy, then offset e, then depth f.
      size_t next = 2;
      if (op == Operation::kTex && inst.lod == TextureLod::kLevel) {
        if (next >= inst.operands.size()) Fail(inst, "tex.level needs a lod operand");
        t.has_lod = true;
        t.lod_reg = Value(inst, inst.operands[next++], t.integer_coordinates ? ScalarType::kS32 : ScalarType::kF32);
      } else if (op == Operation::kTex && inst.lod == TextureLod::kGrad) {
        if (next + 1 >= inst.operands.size()) Fail(inst, "tex.grad needs dPdx and dPdy");
        if (t.integer_coordinates) Fail(inst, "tex.grad takes .f32 coordinates");
        const std::vector<const DecodedOperand*> dx = elements_of(inst.operands[next++]);
        const std::vector<const DecodedOperand*> dy = elements_of(inst.operands[next++]);
        if (dx.size() != dy.size()) Fail(inst, "dPdx and dPdy differ in size");
        t.has_gradients = true;
        t.grad_count = static_cast<uint32_t>(dx.size());
        for (size_t i = 0; i < dx.size(); ++i) {
          t.grad_x[i] = Value(inst, *dx[i], ScalarType::kF32);
          t.grad_y[i] = Value(inst, *dy[i], ScalarType::kF32);
        }
      }
      if (is_surface && inst.operands.size() > 2) Fail(inst, "takes two operands");
      if (next < inst.operands.size() && inst.operands[next].kind == DecodedOperand::Kind::kVector) {
        const std::vector<const DecodedOperand*> offsets = elements_of(inst.operands[next++]);
        t.has_offset = true;
        t.offset_count = static_cast<uint32_t>(offsets.size());
        for (size_t i = 0; i < offsets.size(); ++i) t.offset[i] = Value(inst, *offsets[i], ScalarType::kB32);
      }
      if (next < inst.operands.size()) {
        t.has_dref = true;
        t.dref = Value(inst, inst.operands[next++], ScalarType::kF32);
      }
      if (next != inst.operands.size()) Fail(inst, "too many operands");
    }
    Instr instr;
    instr.run = PickTexture(op);
    instr.aux = static_cast<uint32_t>(p_->textures.size());
    p_->textures.push_back(t);
    Push(inst, instr, index);
  }

  void EmitInstruction(const DecodedInstruction& inst, uint32_t index) {
    const Operation op = inst.operation;
    const ScalarType type = inst.type;
    Instr instr;
    switch (op) {
      case Operation::kAdd:
      case Operation::kSub:
      case Operation::kMul:
      case Operation::kMin:
      case Operation::kMax:
      case Operation::kAnd:
      case Operation::kOr:
      case Operation::kXor:
      case Operation::kDiv:
      case Operation::kRem:
      case Operation::kShl:
      case Operation::kShr: {
        instr.run = PickBinary(op, type, inst);
        ScalarType result = type;
        if (op == Operation::kMul && inst.mul_mode == MulMode::kWide) {
          result = type == ScalarType::kS32 ? ScalarType::kS64 : type == ScalarType::kU32 ? ScalarType::kU64
                   : type == ScalarType::kS16 ? ScalarType::kS32 : ScalarType::kU32;
        }
        if (instr.run == nullptr) break;
        instr.r = Destination(inst, inst.operands[0], result);
        instr.a = Value(inst, inst.operands[1], type);
        const bool shift = op == Operation::kShl || op == Operation::kShr;
        instr.b = Value(inst, inst.operands[2], shift ? ScalarType::kU32 : type);
        break;
      }
      case Operation::kMad:
      case Operation::kFma: {
        instr.run = PickTernary(op, type, inst);
        if (instr.run == nullptr) break;
        ScalarType wide = type;
        if (inst.mul_mode == MulMode::kWide) {
          wide = type == ScalarType::kS32 ? ScalarType::kS64 : type == ScalarType::kU32 ? ScalarType::kU64
                 : type == ScalarType::kS16 ? ScalarType::kS32 : ScalarType::kU32;
        }
        instr.r = Destination(inst, inst.operands[0], wide);
        instr.a = Value(inst, inst.operands[1], type);
        instr.b = Value(inst, inst.operands[2], type);
        instr.c = Value(inst, inst.operands[3], wide);
        break;
      }
      case Operation::kNeg:
      case Operation::kAbs:
      case Operation::kNot:
      case Operation::kPopc:
      case Operation::kClz:
      case Operation::kBrev: {
        instr.run = PickUnary(op, type, inst);
        if (instr.run == nullptr) break;
        const bool count = op == Operation::kPopc || op == Operation::kClz;
        instr.r = Destination(inst, inst.operands[0], count ? ScalarType::kU32 : type);
        instr.a = Value(inst, inst.operands[1], type);
        break;
      }
      case Operation::kSetp: {
        instr.run = PickCompare(type);
        if (instr.run == nullptr) break;
        CompareInfo info;
        info.compare = inst.compare;
        info.combine = inst.combine;
        const DecodedOperand& destination = inst.operands[0];
        if (destination.kind == DecodedOperand::Kind::kVector) {
          instr.r = Destination(inst, destination.elements[0], ScalarType::kPred);
          info.has_second = true;
          info.second = Destination(inst, destination.elements[1], ScalarType::kPred);
        } else {
          instr.r = Destination(inst, destination, ScalarType::kPred);
        }
        instr.a = Value(inst, inst.operands[1], type);
        instr.b = Value(inst, inst.operands[2], type);
        if (inst.operands.size() == 4) {
          if (inst.combine == BoolOp::kNone) Fail(inst, "a fourth operand needs .and, .or or .xor");
          const DecodedOperand& c = inst.operands[3];
          if (c.kind != DecodedOperand::Kind::kRegister) Fail(inst, "the combined predicate must be a register");
          info.has_c = true;
          info.c_negated = c.negated;
          DecodedOperand plain = c;
          plain.negated = false;
          info.c = Value(inst, plain, ScalarType::kPred);
        } else if (inst.combine != BoolOp::kNone) {
          Fail(inst, ".and/.or/.xor needs a fourth (predicate) operand");
        }
        instr.aux = static_cast<uint32_t>(p_->compares.size());
        p_->compares.push_back(info);
        break;
      }
      case Operation::kSelp: {
        instr.run = PickSelect(type);
        if (instr.run == nullptr) break;
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, inst.operands[1], type);
        instr.b = Value(inst, inst.operands[2], type);
        instr.c = Value(inst, inst.operands[3], ScalarType::kPred);
        break;
      }
      case Operation::kCvt: {
        instr.run = PickConvert(type, inst.source_type, inst);
        if (instr.run == nullptr) break;
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, inst.operands[1], inst.source_type);
        break;
      }
      case Operation::kMov: {
        const DecodedOperand& source = inst.operands[1];
        if (inst.operands[0].kind == DecodedOperand::Kind::kVector || source.kind == DecodedOperand::Kind::kVector) {
          Fail(inst, "packing and unpacking mov ({a, b}) is not supported yet");
        }
        const uint32_t bytes = std::max<uint32_t>(1, ScalarTypeBytes(type));
        if (source.kind == DecodedOperand::Kind::kSpecial) {
          if (source.special == SpecialRegister::kSmid || source.special == SpecialRegister::kNsmid ||
              source.special == SpecialRegister::kGridid || source.special == SpecialRegister::kClock ||
              source.special == SpecialRegister::kClock64 || source.special == SpecialRegister::kGlobaltimer ||
              source.special == SpecialRegister::kDynamicSmemSize || source.special == SpecialRegister::kTotalSmemSize) {
            Fail(inst, "this special register is not supported yet");
          }
          SpecialInfo info;
          info.special = source.special;
          info.component = source.component;
          info.bytes = bytes;
          instr.run = PickSpecial();
          instr.r = Destination(inst, inst.operands[0], type);
          instr.aux = static_cast<uint32_t>(p_->specials.size());
          p_->specials.push_back(info);
          break;
        }
        instr.run = PickMove(bytes);
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, source, type);
        break;
      }
      case Operation::kCvta: {
        if (type != ScalarType::kU64 && type != ScalarType::kU32) Fail(inst, "cvta needs .u32 or .u64");
        const uint32_t bytes = ScalarTypeBytes(type);
        if (inst.space == StateSpace::kGlobal) {
          instr.run = PickMove(bytes);  // global and generic addresses are the same pointers
        } else if (inst.space == StateSpace::kShared || inst.space == StateSpace::kLocal) {
          instr.run = inst.cvta_to ? PickCvtaToWindow() : PickCvtaToGeneric();
          instr.aux = inst.space == StateSpace::kShared ? kSharedRoot : kLocalRoot;
          instr.n = bytes;
        } else {
          Fail(inst, "cvta for this state space is not supported yet");
        }
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, inst.operands[1], type);
        break;
      }
      case Operation::kLd:
      case Operation::kLdu:
        EmitMemory(inst, index, true);
        return;
      case Operation::kSt:
        EmitMemory(inst, index, false);
        return;
      case Operation::kAtom:
      case Operation::kRed: {
        AtomicOpInfo info;
        const bool has_result = op == Operation::kAtom;
        info.has_result = has_result;
        info.op = inst.atomic;
        info.type = type;
        if (IsFloat(type) && (inst.atomic != AtomicOp::kAdd || (type != ScalarType::kF32 && type != ScalarType::kF64))) {
          Fail(inst, "float atomics other than add.f32/add.f64 are not supported yet");
        }
        info.memory = Address(inst, inst.operands[has_result ? 1 : 0]);
        info.memory.element_bytes = ScalarTypeBytes(type);
        if (has_result) info.dest = Destination(inst, inst.operands[0], type);
        info.b = Value(inst, inst.operands[has_result ? 2 : 1], type);
        if (inst.atomic == AtomicOp::kCas) info.c = Value(inst, inst.operands[3], type);
        instr.run = PickAtomic(info);
        instr.aux = static_cast<uint32_t>(p_->atomics.size());
        p_->atomics.push_back(info);
        break;
      }
      case Operation::kShfl: {
        if (type != ScalarType::kB32) Fail(inst, "shfl needs .b32");
        if (!inst.sync) Fail(inst, "shfl without .sync (pre-Volta) is not supported");
        if (inst.operands.size() != 5) Fail(inst, "shfl.sync takes d, a, b, c, membermask");
        ShuffleInfo info;
        info.mode = inst.shuffle;
        const DecodedOperand& destination = inst.operands[0];
        if (destination.kind == DecodedOperand::Kind::kVector) {
          instr.r = Destination(inst, destination.elements[0], ScalarType::kB32);
          info.has_predicate = true;
          info.predicate = Destination(inst, destination.elements[1], ScalarType::kPred);
        } else {
          instr.r = Destination(inst, destination, ScalarType::kB32);
        }
        instr.a = Value(inst, inst.operands[1], ScalarType::kB32);
        info.b = Value(inst, inst.operands[2], ScalarType::kB32);
        info.c = Value(inst, inst.operands[3], ScalarType::kB32);
        info.membermask = Value(inst, inst.operands[4], ScalarType::kB32);
        instr.run = PickShuffle();
        instr.aux = static_cast<uint32_t>(p_->shuffles.size());
        p_->shuffles.push_back(info);
        break;
      }
      case Operation::kVote: {
        if (!inst.sync) Fail(inst, "vote without .sync (pre-Volta) is not supported");
        instr.run = PickVote(inst.vote);
        instr.r = Destination(inst, inst.operands[0], inst.vote == VoteMode::kBallot ? ScalarType::kB32 : ScalarType::kPred);
        if (inst.operands[1].negated) Fail(inst, "a negated vote operand is not supported yet");
        instr.a = Value(inst, inst.operands[1], ScalarType::kPred);
        break;
      }
      case Operation::kActivemask:
        instr.run = PickActivemask();
        instr.r = Destination(inst, inst.operands[0], ScalarType::kB32);
        break;
      case Operation::kMembar:
      case Operation::kFence:
        // One host thread runs a CTA and its memory is coherent: ordering is already given.
        instr.run = &simt::handlers::Nop;
        break;
      case Operation::kBarSync: {
        if (inst.warp_barrier) Fail(inst, "bar.warp.sync is not supported yet");
        if (inst.guard) Fail(inst, "a predicated barrier is not supported");
        const DecodedOperand& id = inst.operands[0];
        if (id.kind != DecodedOperand::Kind::kImmediate || id.bits != 0 || inst.operands.size() > 1) {
          Fail(inst, "only barrier 0 over the whole CTA is supported yet");
        }
        p_->info.uses_barriers = true;
        instr.run = p_->warps_per_workgroup == 1 ? &simt::handlers::SingleWarpBarrier : &simt::handlers::WorkgroupBarrier;
        break;
      }
      case Operation::kPrefetch:
        instr.run = &simt::handlers::Nop;
        break;
      case Operation::kBfe:
      case Operation::kPrmt:
      case Operation::kSad:
      case Operation::kBfi: {
        instr.run = PickBitField(op, type, inst);
        if (instr.run == nullptr) break;
        const bool bfe = op == Operation::kBfe;
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, inst.operands[1], type);
        instr.b = Value(inst, inst.operands[2], bfe ? ScalarType::kU32 : type);
        instr.c = Value(inst, inst.operands[3], op == Operation::kBfi || bfe ? ScalarType::kU32 : type);
        if (op == Operation::kBfi) instr.aux = Value(inst, inst.operands[4], ScalarType::kU32);
        break;
      }
      case Operation::kMul24:
      case Operation::kBfind: {
        instr.run = PickBitField(op, type, inst);
        if (instr.run == nullptr) break;
        instr.r = Destination(inst, inst.operands[0], op == Operation::kBfind ? ScalarType::kU32 : type);
        instr.a = Value(inst, inst.operands[1], type);
        if (op == Operation::kMul24) instr.b = Value(inst, inst.operands[2], type);
        break;
      }
      case Operation::kSqrt: case Operation::kRcp: case Operation::kRsqrt: case Operation::kSin:
      case Operation::kCos: case Operation::kLg2: case Operation::kEx2: case Operation::kTanh: {
        instr.run = PickFloatFunction(op, type, inst);
        if (instr.run == nullptr) break;
        instr.r = Destination(inst, inst.operands[0], type);
        instr.a = Value(inst, inst.operands[1], type);
        break;
      }
      case Operation::kTex: case Operation::kTld4: case Operation::kTxq:
      case Operation::kSuld: case Operation::kSust: case Operation::kSuq:
        EmitTexture(inst, index);
        return;
      case Operation::kMad24: case Operation::kFns: case Operation::kDp4a:
      case Operation::kDp2a:
      case Operation::kTestp: case Operation::kCopysign: case Operation::kSet: case Operation::kSlct:
      case Operation::kCnot: case Operation::kLop3: case Operation::kShf:
      case Operation::kIsspacep: case Operation::kCall: case Operation::kBarArrive:
      case Operation::kBarRed: case Operation::kMatch: case Operation::kNanosleep:
      case Operation::kTrap: case Operation::kBrkpt: case Operation::kPmevent:
      case Operation::kBra: case Operation::kRet: case Operation::kExit:
        break;  // not supported yet: Push refuses it by name
    }
    Push(inst, instr, index);
  }

  const DecodedModule& module_;
  const Module& syntax_;
  const FunctionCode& function_;
  const PtxProgramOptions& options_;
  Program* p_ = nullptr;
  std::unordered_map<std::string, Placement> placements_;
  std::vector<uint32_t> register_offsets_, register_bytes_;
  uint32_t constant_region_ = 0;
  std::vector<uint32_t> block_pc_;
  uint32_t return_order_ = 0;
  uint32_t return_edge_ = kNoEdge;
};

}  // namespace

PtxArgument PtxArgument::Buffer(void* data, uint64_t size) {
  PtxArgument argument;
  argument.is_buffer = true;
  argument.buffer = simt::BufferView{static_cast<std::byte*>(data), size};
  return argument;
}
PtxArgument PtxArgument::Texture(const simt::ShaderImage* image, const simt::ShaderSampler* sampler) {
  PtxArgument argument;
  argument.is_texture = true;
  argument.texture = simt::TextureObject{image, sampler};
  return argument;
}

PtxArgument PtxArgument::U32(uint32_t value) {
  PtxArgument argument;
  argument.value.resize(4);
  std::memcpy(argument.value.data(), &value, 4);
  return argument;
}
PtxArgument PtxArgument::U64(uint64_t value) {
  PtxArgument argument;
  argument.value.resize(8);
  std::memcpy(argument.value.data(), &value, 8);
  return argument;
}

PtxBuildResult BuildPtxProgram(std::string_view ptx_text, std::string_view entry_point,
                               const PtxProgramOptions& options) {
  PtxBuildResult result;
  ParseResult parsed = ParsePtx(ptx_text);
  if (!parsed.module) {
    result.error = "PTX parse error at " + parsed.error.ToString();
    return result;
  }
  DecodeResult decoded = DecodeModule(*parsed.module);
  if (!decoded.module) {
    result.error = "PTX decode error at " + decoded.error.ToString();
    return result;
  }
  const FunctionCode* function = decoded.module->FindFunction(entry_point);
  if (function == nullptr || !function->is_entry) {
    result.error = "the PTX module has no .entry " + std::string(entry_point);
    return result;
  }
  if (decoded.module->address_size != 64) {
    result.error = ".address_size 32 is not supported";
    return result;
  }
  if (options.warp_width < 4 || options.warp_width > simt::kMaxWarpWidth ||
      (options.warp_width & (options.warp_width - 1)) != 0) {
    result.error = "the warp width must be a power of two from 4 to 64";
    return result;
  }
  PtxProgramOptions resolved = options;
  if (resolved.block_size.Volume() == 0) {
    // The kernel's .reqntid, else one thread per CTA.
    const std::vector<uint32_t>& required = function->directives.reqntid;
    resolved.block_size = simt::Dim3{required.size() > 0 ? required[0] : 1,
                                     required.size() > 1 ? required[1] : 1,
                                     required.size() > 2 ? required[2] : 1};
  }
  try {
    result.program = ProgramBuilder(*decoded.module, *parsed.module, *function, resolved).Build();
  } catch (const BuildFailure& failure) {
    result.error = "PTX kernel " + std::string(entry_point) + ": " + failure.message;
  }
  return result;
}

std::optional<uint32_t> BufferParameterOfRoot(const Program& program, uint32_t root) {
  if (root < kFirstBufferRoot || root - kFirstBufferRoot >= program.info.parameters.size()) return std::nullopt;
  return root - kFirstBufferRoot;
}

const PtxProgramInfo& GetPtxProgramInfo(const Program& program) { return program.info; }

const std::vector<PtxInstructionSource>& DescribePtxInstructions(const Program& program) { return program.instruction_sources; }

PtxLaunchResult RunPtxKernel(const PtxLaunch& launch) {
  PtxLaunchResult result;
  if (launch.program == nullptr) {
    result.error = "no program";
    return result;
  }
  const Program& p = *launch.program;
  const std::vector<PtxParameterInfo>& parameters = p.info.parameters;
  if (launch.arguments.size() != parameters.size()) {
    result.error = "kernel " + p.info.entry_point + " takes " + std::to_string(parameters.size()) +
                   " parameters, " + std::to_string(launch.arguments.size()) + " were given";
    return result;
  }
  std::vector<std::byte> parameter_bytes(std::max<size_t>(8, p.info.parameter_bytes));
  simt::GridLaunch grid;
  grid.kernel = &p;
  grid.bound_roots.assign(p.roots.size(), simt::RootView{});
  for (size_t i = 0; i < parameters.size(); ++i) {
    const PtxArgument& argument = launch.arguments[i];
    const PtxParameterInfo& parameter = parameters[i];
    if (argument.is_buffer || argument.is_texture) {
      if (!parameter.is_pointer_sized) {
        result.error = "parameter " + parameter.name + " is not 64 bits: it cannot take a " +
                       (argument.is_buffer ? "buffer" : "texture, sampler or surface handle");
        return result;
      }
      const uint64_t pointer = uint64_t{kFirstBufferRoot + static_cast<uint32_t>(i)} << simt::kRootShift;
      std::memcpy(parameter_bytes.data() + parameter.offset, &pointer, 8);
      if (argument.is_texture) {
        // A handle's root has no memory; the texture handlers find its object (handlers_texture.cpp).
        grid.bound_roots[kFirstBufferRoot + i].texture = &argument.texture;
      } else {
        grid.bound_roots[kFirstBufferRoot + i] = simt::RootView{argument.buffer.data, argument.buffer.size, 0, true};
      }
    } else {
      if (argument.value.size() != parameter.bytes) {
        result.error = "parameter " + parameter.name + " takes " + std::to_string(parameter.bytes) +
                       " bytes, " + std::to_string(argument.value.size()) + " were given";
        return result;
      }
      std::memcpy(parameter_bytes.data() + parameter.offset, argument.value.data(), parameter.bytes);
    }
  }
  grid.bound_roots[kParamRoot] = simt::RootView{parameter_bytes.data(), p.info.parameter_bytes, 0, false};
  grid.base_group = launch.base_block;
  grid.group_count = launch.grid;
  grid.observer = launch.observer;
  grid.machine = launch.machine;
  grid.addresses = launch.addresses;
  const simt::GridResult run = simt::RunGrid(grid);
  result.fault = run.fault;
  result.warp_instructions = run.warp_instructions;
  return result;
}

}  // namespace vksim::ptx_exec
