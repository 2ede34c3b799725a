// The public face of a decoded shader. BuildComputeProgram turns a validated SPIR-V module,
// an entry point and specialization constants into an immutable Program, decoded once and
// shared read-only by every warp on every thread. Anything the interpreter cannot run fails
// here, with a message naming it, never at run time.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "simt/dim3.h"
#include "simt/machine_config.h"
#include "simt/resources.h"

namespace vksim::spirv_exec {

class Program;

struct SpecializationConstant {
  uint32_t constant_id = 0;
  std::vector<std::byte> bytes;  // as in VkSpecializationInfo (bool: a 4-byte VkBool32)
};

struct ProgramOptions {
  uint32_t warp_width = 32;  // lanes per warp = subgroup size
  bool optimize = true;      // run SPIRV-Tools optimizer passes before decoding
  // simt/machine_config.h: precise keeps every operation as written and rounded once; fast
  // lets the optimizer fuse multiply-adds and evaluates fp32 functions in single precision.
  simt::Precision precision = simt::DefaultMachineConfig().precision;
  std::string name;          // for reports: e.g. the shader module's debug name or hash
};

// A descriptor the shader declares, for checking against the pipeline layout.
struct ResourceUse {
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t array_size = 1;  // 0: runtime-sized descriptor array
  simt::DescriptorKind kind = simt::DescriptorKind::kNone;
  bool written = false;  // the shader may store to it
};

struct ProgramInfo {
  std::string entry_point;
  simt::Dim3 workgroup_size;
  uint32_t warp_width = 32;
  std::vector<ResourceUse> resources;
  uint32_t push_constant_bytes = 0;  // highest byte the shader reads + 1
  uint32_t workgroup_memory_bytes = 0;
  bool uses_barriers = false;
  uint32_t instruction_count = 0;
};

struct BuildResult {
  std::shared_ptr<const Program> program;  // null on failure
  std::string error;                       // why it failed
};

BuildResult BuildComputeProgram(std::span<const uint32_t> words, std::string_view entry_point,
                                std::span<const SpecializationConstant> specialization,
                                const ProgramOptions& options);

const ProgramInfo& GetProgramInfo(const Program& program);

}  // namespace vksim::spirv_exec
