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
#include "spirv_exec/resources.h"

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
  // Fuse measured instruction pairs into superinstructions (simt/superinstruction.h); results
  // and observed events are the same either way. VKSIM_SUPERINSTRUCTIONS=off turns it off for
  // every program built afterwards (to measure what it buys).
  bool superinstructions = true;
};

// A descriptor the shader declares, for checking against the pipeline layout.
struct ResourceUse {
  uint32_t set = 0;
  uint32_t binding = 0;
  uint32_t array_size = 1;  // 0: runtime-sized descriptor array
  spirv_exec::DescriptorKind kind = spirv_exec::DescriptorKind::kNone;
  bool written = false;  // the shader may store to it
};

// The pipeline stage an entry point runs in. Each has its own rules for interface variables
// (program_builder.cpp): compute reads builtins only; vertex and fragment read Input
// variables (by Location, or graphics builtins) and write Output variables, all of them
// per-invocation values a launch places and reads back (stage_runner.h).
enum class ShaderStage : uint8_t { kCompute, kVertex, kFragment };

// Graphics builtins a vertex or fragment interface may hold; the launch supplies the inputs
// and reads the outputs like any Location variable.
enum class InterfaceBuiltin : uint8_t {
  kNone,  // a Location variable
  kPosition,
  kPointSize,
  kClipDistance,
  kCullDistance,
  kVertexIndex,
  kInstanceIndex,
  kFragCoord,
  kFrontFacing,
  kPointCoord,
  kFragDepth,
  kSampleId,        // fragment input: the sample this invocation shades (sample shading)
  kSamplePosition,  // fragment input: that sample's position within the pixel
  kSampleMask,      // fragment input (SampleMaskIn: the covered samples) or output (coverage kept)
};

// One value of the stage interface: its place in each invocation's memory.
struct InterfaceSlot {
  InterfaceBuiltin builtin = InterfaceBuiltin::kNone;
  uint32_t location = 0;    // Location variables
  uint32_t component = 0;   // Component decoration
  uint32_t index = 0;       // Index decoration (fragment outputs: 1 is the second blend source)
  uint32_t offset = 0;      // in the per-invocation memory
  uint32_t bytes = 0;       // the value's size in memory (a vec4 of float: 16)
  std::string name;         // for reports
  // Fragment Location inputs: the Flat / NoPerspective decorations (how the rasterizer
  // interpolates them; neither: perspective-correct).
  bool flat = false;
  bool no_perspective = false;
};

// What a fragment entry point may do that decides when the fragment tests may run (graphics/
// draw.h, FragmentShaderInfo), read from the module (fragment_traits.cpp). Conservative: every
// function of the module counts, reachable or not.
struct FragmentTraits {
  bool early_fragment_tests = false;  // OpExecutionMode EarlyFragmentTests
  bool depth_replacing = false;       // OpExecutionMode DepthReplacing (or any depth layout mode)
  bool may_discard = false;           // OpKill, OpTerminateInvocation, OpDemoteToHelperInvocation
  // Stores, atomics or image writes to memory other invocations can see (storage buffers,
  // physical storage buffers, storage images and texel buffers, any non-private pointer).
  bool has_side_effects = false;
  bool writes_frag_depth = false;   // an Output decorated BuiltIn FragDepth
  bool writes_sample_mask = false;  // an Output decorated BuiltIn SampleMask
  // Reads SampleId or SamplePosition, or has a Sample-decorated input: shades once per sample.
  bool per_sample = false;
  bool centroid_inputs = false;  // has Centroid-decorated inputs
};

struct ProgramInfo {
  std::string entry_point;
  ShaderStage stage = ShaderStage::kCompute;
  std::vector<InterfaceSlot> inputs;   // vertex/fragment: what a launch writes per lane
  std::vector<InterfaceSlot> outputs;  // vertex/fragment: what a launch reads back per lane
  bool uses_derivatives = false;       // fragment: OpDPdx & co (lanes must come as 2x2 quads)
  simt::Dim3 workgroup_size;
  uint32_t warp_width = 32;
  std::vector<ResourceUse> resources;
  uint32_t push_constant_bytes = 0;  // highest byte the shader reads + 1
  uint32_t workgroup_memory_bytes = 0;
  bool uses_barriers = false;
  uint32_t instruction_count = 0;
  FragmentTraits fragment;  // fragment entry points only
};

struct BuildResult {
  std::shared_ptr<const Program> program;  // null on failure
  std::string error;                       // why it failed
};

// Decodes the entry point `entry_point` of `stage` (its execution model must match).
BuildResult BuildProgram(std::span<const uint32_t> words, std::string_view entry_point, ShaderStage stage,
                         std::span<const SpecializationConstant> specialization, const ProgramOptions& options);

BuildResult BuildComputeProgram(std::span<const uint32_t> words, std::string_view entry_point,
                                std::span<const SpecializationConstant> specialization,
                                const ProgramOptions& options);

const ProgramInfo& GetProgramInfo(const Program& program);

}  // namespace vksim::spirv_exec
