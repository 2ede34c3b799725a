// Turns a parsed PTX module (parser.h) into decoded functions (instruction.h): each function's
// register table, named variables, instructions with their meaning resolved, basic blocks,
// and the immediate post-dominator of every block, where lanes that diverged at its branch
// reconverge (PTX control flow is unstructured; the post-dominator tree is computed once per
// function with Cooper, Harvey and Kennedy's iterative algorithm on the reversed CFG).
// Anything the decoder does not know - an opcode, a modifier, an operand shape, an unknown
// register or label - fails with its line and column, e.g.
// "12:3: unsupported modifier .foo on add.foo.s32".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "ptx_exec/instruction.h"
#include "ptx_exec/ptx_module.h"

namespace vksim::ptx_exec {

struct DecodeError {
  SourceLocation where;
  std::string message;
  std::string ToString() const;  // "line:column: message"
};

struct DecodedModule {
  uint32_t address_size = 64;
  std::vector<FunctionCode> functions;  // those with a body, in module order
  const FunctionCode* FindFunction(std::string_view name) const;
};

struct DecodeResult {
  std::optional<DecodedModule> module;
  DecodeError error;
};

// Limits that keep hostile input bounded (the fuzz target runs the decoder too).
inline constexpr uint32_t kMaxPtxRegisters = 1u << 16;      // per function
inline constexpr uint64_t kMaxPtxVariableBytes = 1ull << 30;

DecodeResult DecodeModule(const Module& module);

// Immediate post-dominators of a CFG given as successor lists (empty: an exit block), by block
// index; kExitBlock where only the virtual exit post-dominates. Exposed for tests.
std::vector<uint32_t> ImmediatePostDominators(const std::vector<std::vector<uint32_t>>& successors);

}  // namespace vksim::ptx_exec
