// Program introspection, for tools (the trace library, vksim-run, the ICD's capture mode): what
// each instruction of a decoded Program is, without the executor's private headers. The
// machine's observer events (simt/observer.h) name instructions by their index in the Program;
// this maps an index to the SPIR-V instruction it came from (opcode, words and word offset in
// the module as decoded, result id), its source line, its disassembly, and where its result
// lives in a warp's registers, and describes the memory roots that memory events name.
//
// The module as decoded is the module after specialization and vksim's optimizer passes
// (ProgramOptions::optimize); word offsets refer to it, not to the application's words. Build
// with optimize = false to see the application's module instruction for instruction.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "simt/observer.h"
#include "spirv_exec/program.h"
#include "spirv_exec/source_lines.h"

namespace vksim::spirv_exec {

// Where a value lives in a warp's register file (simt/kernel.h): leaf k of lane l is at
// offset + width * (sum of the leaf sizes before k) + l * leaf_sizes[k].
struct RegisterSlot {
  bool present = false;             // false: the instruction leaves no register value
  uint32_t offset = 0;
  std::vector<uint8_t> leaf_sizes;  // bytes of each scalar leaf, in order
  bool is_float = false;            // the leaves are floating point (for display)
};

struct InstructionDescription {
  uint32_t index = 0;        // the Program's instruction index (what observer events carry)
  uint32_t word_offset = 0;  // of the SPIR-V instruction in DecodedWords
  uint32_t opcode = 0;       // SPIR-V opcode
  uint32_t result_id = 0;    // 0 when it has none
  std::span<const uint32_t> words;  // the SPIR-V instruction's words (view into the Program)
  std::string text;          // SPIRV-Tools' disassembly, with friendly names
  SourceLocation location;   // its source line (source_lines.h), unknown without debug info
  RegisterSlot result;
};

// A memory root: what a memory event's `root` names (simt::MemoryAccess).
struct RootDescription {
  simt::MemorySpace space = simt::MemorySpace::kWorkgroup;
  bool is_binding = false;  // a descriptor binding (or descriptor array): `set` and `binding` apply
  bool is_array = false;    // a descriptor array; the element is in the offset's high bits
  uint32_t set = 0, binding = 0;
  uint64_t size = 0;        // workgroup and invocation variables: bytes
  bool writable = false;
};

// Everything above for one Program; keeps views into the Program, which must outlive it.
struct ProgramDescription {
  std::string name;
  std::string entry_point;
  std::span<const uint32_t> words;  // the module as decoded
  SourceMap source;                 // lines and files of that module
  std::vector<InstructionDescription> instructions;  // by instruction index
  std::vector<RootDescription> roots;                // by root index
};

ProgramDescription DescribeProgram(const Program& program);

// The number of instructions (indices run from 0 to this - 1).
uint32_t InstructionCount(const Program& program);

}  // namespace vksim::spirv_exec
