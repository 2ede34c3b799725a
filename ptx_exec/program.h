// The public face of the PTX executor: BuildPtxProgram parses and decodes PTX text (parser.h,
// decode.h) and builds, for one .entry kernel and one CTA shape, an immutable Program that runs
// on the SIMT machine of simt/ (simt/kernel.h, simt/workgroup_runner.h); RunPtxKernel launches
// it over a grid with its parameters bound.
//
// How a kernel meets the machine:
//   - every PTX register has a lane-contiguous slot; immediates are constant registers;
//     predicates are one byte per lane, so branches reuse the machine's BranchConditional
//   - blocks are scheduled in reverse postorder of the kernel's CFG (back edges ignored), which
//     makes lanes that diverge at a branch wait for each other at its immediate post-dominator
//     (decode.h computes those; a test checks the two agree on the kernels of shaders/cuda)
//   - parameters live in one read-only root (the .param space), filled by the launch; a pointer
//     parameter i holds (root_i << 48): root i is the i-th buffer argument, so address arithmetic
//     in the kernel stays inside its buffer and every access is bounds-checked (robust access:
//     loads out of range read 0, stores are dropped)
//   - .shared variables sit in the workgroup arena; their addresses (mov %r, var) are offsets in
//     the shared window; .local variables sit in the per-lane arena; cvta maps the windows to
//     generic addresses (root << 48 | offset) and back
//   - special registers are computed from the machine's builtin context (simt/builtins.h)
// What the executor does not run yet is refused when the program is built, naming the
// instruction and its line: no silent wrong answer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simt/dim3.h"
#include "simt/fault.h"
#include "simt/machine_config.h"
#include "simt/observer.h"
#include "simt/resources.h"
#include "simt/texture_unit.h"

namespace vksim::ptx_exec {

class Program;

struct PtxProgramOptions {
  uint32_t warp_width = 32;       // lanes per warp (PTX's warp size is 32)
  simt::Dim3 block_size{1, 1, 1};  // the CTA shape (%ntid); 0x0x0: .reqntid, else 1x1x1
  std::string name;                // for reports
};

struct PtxParameterInfo {
  std::string name;
  uint32_t offset = 0;  // in the parameter space
  uint32_t bytes = 0;
  bool is_pointer_sized = false;  // .u64/.b64/.s64 in a 64-bit module: may carry a buffer
};

struct PtxProgramInfo {
  std::string entry_point;
  simt::Dim3 block_size;
  std::vector<PtxParameterInfo> parameters;
  uint32_t parameter_bytes = 0;
  uint32_t shared_bytes = 0;
  bool uses_barriers = false;
  uint32_t instruction_count = 0;
  uint32_t warp_width = 32;  // lanes per warp it was built for
};

struct PtxBuildResult {
  std::shared_ptr<const Program> program;  // null on failure
  std::string error;                       // "line:column: why" or why
};

PtxBuildResult BuildPtxProgram(std::string_view ptx_text, std::string_view entry_point,
                               const PtxProgramOptions& options);

const PtxProgramInfo& GetPtxProgramInfo(const Program& program);
// The kernel parameter (an index into PtxProgramInfo::parameters) whose buffer a memory root of
// observer events is (simt/observer.h MemoryAccess::root), or nullopt for the other roots.
std::optional<uint32_t> BufferParameterOfRoot(const Program& program, uint32_t root);

// Introspection for tools (the trace library, vksim-run): what the machine instruction that
// observer events name by index (simt/observer.h) came from in the PTX text. A block's end (its
// branch, or the step to the next block) is a machine instruction of its own, with the line of
// the block's last instruction; a guarded instruction is one, with its own line.
struct PtxInstructionSource {
  uint32_t line = 0, column = 0;  // 1-based in the PTX text; 0: none
  std::string text;               // the opcode and modifiers as written ("ld.global.u32")
};
const std::vector<PtxInstructionSource>& DescribePtxInstructions(const Program& program);

// One kernel argument, in parameter order: a buffer (for a pointer parameter), a texture,
// sampler or surface handle (a .u64 parameter that tex/tld4/txq/suld/sust/suq use; CUDA's
// texture and surface objects), or the bytes of a value parameter.
struct PtxArgument {
  simt::BufferView buffer;         // used when is_buffer
  simt::TextureObject texture;     // used when is_texture (an image and/or a sampler; null: a null descriptor)
  std::vector<std::byte> value;    // used otherwise (little-endian, the parameter's size)
  bool is_buffer = false;
  bool is_texture = false;

  static PtxArgument Buffer(void* data, uint64_t size);
  static PtxArgument Texture(const simt::ShaderImage* image, const simt::ShaderSampler* sampler);
  static PtxArgument U32(uint32_t value);
  static PtxArgument U64(uint64_t value);
};

struct PtxLaunch {
  const Program* program = nullptr;
  simt::Dim3 grid{1, 1, 1};
  simt::Dim3 base_block{0, 0, 0};
  std::vector<PtxArgument> arguments;
  simt::Observer* observer = nullptr;
  const simt::MachineConfig* machine = nullptr;  // null: simt::DefaultMachineConfig()
  // Buffer device addresses: a global address whose top 16 bits are 0 (no buffer root) is one,
  // found through this map (null: such addresses reach no memory).
  const simt::DeviceAddressMap* addresses = nullptr;
};

struct PtxLaunchResult {
  simt::Fault fault;   // kind == kNone on success
  std::string error;   // arguments that do not fit the kernel's parameters
  uint64_t warp_instructions = 0;
};

PtxLaunchResult RunPtxKernel(const PtxLaunch& launch);

}  // namespace vksim::ptx_exec
