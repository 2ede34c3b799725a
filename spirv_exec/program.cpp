// TEMPORARY stub while the decoder lands (issue 2).
#include "spirv_exec/program.h"

namespace vksim::spirv_exec {
class Program {
 public:
  ProgramInfo info;
};
BuildResult BuildComputeProgram(std::span<const uint32_t>, std::string_view,
                                std::span<const SpecializationConstant>, const ProgramOptions&) {
  return {nullptr, "the SPIR-V decoder is not built yet"};
}
const ProgramInfo& GetProgramInfo(const Program& program) { return program.info; }
}  // namespace vksim::spirv_exec
