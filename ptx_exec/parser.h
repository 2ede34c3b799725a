// Reads PTX text into a syntax tree (ptx_module.h). It accepts what CUDA 12/13's nvcc and
// clang's NVPTX backend write for compute kernels: .version/.target/.address_size, module
// variables with initializers, .entry and .func with parameters and results, prototypes,
// register declarations with ranges (%r<8>), every state space, vector operands, predicated
// instructions (@p, @!p), labels, nested { } scopes around calls, and it skips what carries no
// meaning for execution (.pragma, .file, .loc, .section debug blocks, comments).
//
// The parser checks syntax only (which opcode, modifier or operand shape an instruction may
// have is the decoder's business). It never crashes or runs away on any input (the fuzz target
// fuzz/ptx_module_fuzzer.cpp holds it to that): the first error stops it, naming the line and
// column, e.g. "3:14: expected ';' after the instruction, found '}'".
#pragma once

#include <optional>
#include <string>
#include <string_view>

#include "ptx_exec/ptx_module.h"

namespace vksim::ptx_exec {

struct ParseError {
  SourceLocation where;
  std::string message;
  std::string ToString() const;  // "line:column: message"
};

struct ParseResult {
  std::optional<Module> module;  // empty on failure
  ParseError error;
};

// Nesting (scopes, initializer braces) deeper than this is refused rather than recursed into.
inline constexpr int kMaxPtxNesting = 64;

ParseResult ParsePtx(std::string_view text);

}  // namespace vksim::ptx_exec
