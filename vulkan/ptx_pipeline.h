// The thesis's mode: a compute shader module whose code is PTX text instead of SPIR-V runs on
// the PTX executor (ptx_exec/). This file holds everything the ICD adds for it, so the shared
// ICD files only route to it. The mapping from the Vulkan interface to the kernel's parameters
// (docs/ptx.md says the same for users):
//   - parameter i, when it is 64 bits wide and set 0 of the pipeline layout has binding i
//     (a storage or uniform buffer): a pointer to that buffer (bounds-checked: the kernel
//     cannot reach outside it); when binding i is an image, sampler, combined image sampler,
//     texel buffer or storage image: its texture/surface object handle (tex, suld, sust ...)
//   - every other parameter, in order: a value read from the push constants, each at the next
//     offset aligned to its size (so `unsigned m, n, k` after three pointers read push-constant
//     bytes 0, 4 and 8, like GLSL's `uniform Params { uint m, n, k; }`)
//   - the CTA shape: specialization constants 0, 1, 2 (x, y, z; 32-bit; like glslang's
//     local_size_x_id) if given, else the kernel's .reqntid, else 1x1x1 (the thesis launches
//     one thread per block); vkCmdDispatch's group counts are the grid (%nctaid)
//   - the entry point name is the PTX .entry name (mangled, e.g. _Z7vec_addPiS_)
// VKSIM_EXECUTOR=ptx runs every SPIR-V compute pipeline on the PTX path too: vksim's translator
// (spirv_to_ptx/) writes the entry point as a PTX kernel (parameters: every buffer binding the
// shader uses, by set, binding and element; the push-constant block) and the PTX executor runs
// it; VKSIM_EXECUTOR=both runs each dispatch both ways and compares (vulkan/dual_path.cpp).
// A module counts as PTX when it is not SPIR-V (no magic number) and is printable text holding
// ".entry" (the codeSize rule pads it with NULs to a multiple of 4). The validation layer does
// not know this mode and reports such modules as invalid SPIR-V.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "ptx_exec/program.h"
#include "simt/dim3.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Device;
class PipelineCache;
class ShaderModule;
struct ComputeBinding;
struct ExecutionContext;

// Which path runs SPIR-V compute pipelines (VKSIM_EXECUTOR; read once per process).
enum class ExecutorMode : uint8_t {
  kSpirv,  // "spirv" (default): the SPIR-V executor
  kPtx,    // "ptx": SPIR-V -> PTX (spirv_to_ptx/) -> the PTX executor
  kBoth,   // "both": both, each on its own copy of the memory; the first difference loses the device
};
ExecutorMode ExecutorModeFromEnvironment();

struct PtxPipelineProgram {
  std::shared_ptr<const ptx_exec::Program> program;
  struct Parameter {
    enum class Kind : uint8_t {
      kBuffer,         // the descriptor (set, binding, element)'s range
      kBufferBytes,    // the size of that range, as a u64 value
      kPushConstants,  // `bytes` push-constant bytes from push_offset
      kTexture,        // the descriptor's image and sampler as a texture handle (combined image sampler)
      kImage,          // the descriptor's image alone (sampled image, texel buffer, storage image)
      kSampler,        // the descriptor's sampler alone
    };
    Kind kind = Kind::kBuffer;
    uint32_t set = 0, binding = 0, element = 0;
    uint32_t push_offset = 0;
    uint32_t bytes = 0;
  };
  std::vector<Parameter> parameters;
  ExecutorMode mode = ExecutorMode::kPtx;  // a translated SPIR-V pipeline: ptx or both
  std::string ptx_text;                    // the kernel's PTX: the module's or the translator's
  // The module may reach memory through buffer device addresses (capability
  // PhysicalStorageBufferAddresses): under VKSIM_EXECUTOR=both every allocation is then
  // snapshotted, not only the bound buffers.
  bool reaches_device_addresses = false;
  // The kernel writes storage images (memory no buffer argument covers): under
  // VKSIM_EXECUTOR=both every allocation is snapshotted too.
  bool writes_images = false;
};

// Whether `bytes` of shader code are PTX text (see above).
bool IsPtxText(const void* code, size_t bytes);

VkResult CreatePtxComputePipeline(Device* device, const ShaderModule& module,
                                  const VkComputePipelineCreateInfo& info,
                                  const VkAllocationCallbacks* allocator, VkPipeline* out);

// The PTX path of a SPIR-V compute pipeline under VKSIM_EXECUTOR=ptx or both: translates the
// entry point and builds its PTX program. Null, with the reason reported, when it cannot.
std::shared_ptr<const PtxPipelineProgram> CreateTranslatedPtxProgram(
    Device* device, const ShaderModule& module, const VkComputePipelineCreateInfo& info,
    uint32_t warp_width, ExecutorMode mode);

// vkCmdDispatch of a PTX pipeline: binds its parameters and runs the grid; a fault loses the
// device with the fault's report.
void RunPtxDispatch(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                    simt::Dim3 count);

// The kernel's arguments for one dispatch: each parameter from the bound sets and push constants.
std::vector<ptx_exec::PtxArgument> PtxArguments(const PtxPipelineProgram& ptx, const ComputeBinding& binding);

// VKSIM_EXECUTOR=both (vulkan/dual_path.cpp): runs `run_spirv` and the PTX kernel on the same
// starting memory and compares every buffer the kernel can reach; the first difference (buffer,
// byte offset, both values, shader) goes to the debug messenger and stderr and loses the device.
// The application sees the SPIR-V path's results.
void RunDispatchBothWays(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                         simt::Dim3 count, const std::function<void()>& run_spirv);

}  // namespace vksim::icd
