// TEMPORARY: families not written yet report "not handled", so their opcodes fail pipeline
// creation with a message naming them.
#include "spirv_exec/program_builder.h"

namespace vksim::spirv_exec {
bool SelectAtomic(ProgramBuilder&, const Inst&, bool& handled) { handled = false; return true; }
bool SelectGlsl450(ProgramBuilder&, const Inst&, bool& handled) { handled = false; return true; }
bool SelectSubgroup(ProgramBuilder&, const Inst&, bool& handled) { handled = false; return true; }
}  // namespace vksim::spirv_exec
