// A parsed SPIR-V module: the instruction stream split into what the decoder needs (types,
// constants and global variables in order, decorations, names, entry points, execution
// modes, functions with their blocks). Parsing does not interpret anything; the Program
// builder (program_builder.cpp) does. Input is a module SPIRV-Tools has already validated.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <unordered_map>
#include <vector>

#include "spirv_exec/grammar_tables.h"

namespace vksim::spirv_exec {

struct Inst {
  grammar::InstructionWords in;
  uint32_t word_offset = 0;  // position in the module, for reports
  uint32_t opcode() const { return in.opcode(); }
  uint32_t word(uint32_t i) const { return in.word(i); }
};

struct Decoration {
  uint32_t kind = 0;
  std::vector<uint32_t> args;
};

struct Block {
  uint32_t label = 0;
  std::vector<Inst> body;  // every instruction after OpLabel, terminator last
  uint32_t merge = 0;      // merge block of a header block (0: not a header)
  uint32_t continue_target = 0;  // loop headers only
  bool is_loop_header = false;
};

struct Function {
  uint32_t id = 0;
  uint32_t result_type = 0;
  std::vector<uint32_t> params;  // OpFunctionParameter result ids
  std::vector<uint32_t> param_types;
  std::vector<Block> blocks;
};

struct EntryPoint {
  uint32_t execution_model = 0;
  uint32_t function = 0;
  std::string name;
  std::vector<uint32_t> interface;
};

struct ExecutionMode {
  uint32_t mode = 0;
  std::vector<uint32_t> args;
  bool args_are_ids = false;  // OpExecutionModeId
};

struct Module {
  uint32_t bound = 0;
  uint32_t version = 0;
  std::vector<uint32_t> capabilities;
  std::vector<std::string> extensions;
  std::unordered_map<uint32_t, std::string> ext_inst_sets;  // id -> "GLSL.std.450"...
  std::vector<Inst> globals;  // types, constants, global variables, OpUndef, in module order
  std::vector<const Inst*> global_defs;  // by id (null: not a global)
  std::unordered_map<uint32_t, std::vector<Decoration>> decorations;
  std::unordered_map<uint32_t, std::map<uint32_t, std::vector<Decoration>>> member_decorations;
  std::unordered_map<uint32_t, std::string> names;
  std::vector<EntryPoint> entry_points;
  std::unordered_map<uint32_t, std::vector<ExecutionMode>> execution_modes;  // by function id
  std::vector<Function> functions;
  std::vector<uint32_t> words;  // owns the instruction words every Inst points into

  const Decoration* FindDecoration(uint32_t id, uint32_t kind) const;
  const Decoration* FindMemberDecoration(uint32_t struct_id, uint32_t member, uint32_t kind) const;
  const Function* FindFunction(uint32_t id) const;
  std::string NameOf(uint32_t id) const;  // "%name" or "%<id>"
};

// Parses `words` (which the Module keeps). Returns an error message, empty on success.
std::string ParseModule(std::vector<uint32_t> words, Module& module);

// One line of disassembly-like text for reports: "%12 = OpFAdd %float %10 %11".
std::string DescribeInst(const Module& module, const Inst& inst);

}  // namespace vksim::spirv_exec
