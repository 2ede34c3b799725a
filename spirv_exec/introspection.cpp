// Program introspection (introspection.h): the decoder records, for every machine
// instruction, the SPIR-V instruction it came from and where the result lives (simt::SourceRef);
// this joins that with the module's source lines.
#include "spirv_exec/introspection.h"

#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {

uint32_t InstructionCount(const Program& program) { return static_cast<uint32_t>(program.code.size()); }

ProgramDescription DescribeProgram(const Program& p) {
  ProgramDescription d;
  d.name = p.name;
  d.entry_point = p.entry_point;
  d.words = p.words;
  d.source = SourceMap::FromSpirv(p.words);
  d.instructions.resize(p.code.size());
  for (uint32_t i = 0; i < p.code.size(); ++i) {
    InstructionDescription& out = d.instructions[i];
    out.index = i;
    const uint32_t source = p.code[i].source;
    if (source >= p.sources.size()) continue;
    const SourceRef& ref = p.sources[source];
    out.word_offset = ref.word_offset;
    out.opcode = ref.opcode;
    out.text = ref.text;
    if (const ModuleInstruction* mi = d.source.AtWordOffset(ref.word_offset)) {
      out.result_id = mi->result_id;
      out.words = std::span<const uint32_t>(p.words).subspan(mi->word_offset, mi->word_count);
      out.text = mi->disassembly;
      out.location = mi->location;
      out.result.is_float = mi->float_result;
    }
    if (ref.result_register != simt::kNoResultRegister && ref.result_layout < p.reg_layouts.size()) {
      out.result.present = true;
      out.result.offset = ref.result_register;
      out.result.leaf_sizes = p.reg_layouts[ref.result_layout].leaf_sizes;
    }
  }
  d.roots.resize(p.roots.size());
  for (size_t r = 0; r < p.roots.size(); ++r) {
    const simt::RootInfo& info = p.roots[r];
    RootDescription& out = d.roots[r];
    out.space = info.space;
    out.is_binding = info.kind == RootKind::kBinding || info.kind == RootKind::kBindingArray;
    out.is_array = info.kind == RootKind::kBindingArray;
    out.set = info.set;
    out.binding = info.binding;
    out.size = info.size;
    out.writable = info.writable;
  }
  return d;
}

}  // namespace vksim::spirv_exec
