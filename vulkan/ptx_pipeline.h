// The thesis's mode: a compute shader module whose code is PTX text instead of SPIR-V runs on
// the PTX executor (ptx_exec/). This file holds everything the ICD adds for it, so the shared
// ICD files only route to it. The mapping from the Vulkan interface to the kernel's parameters
// (docs/ptx.md says the same for users):
//   - parameter i, when it is 64 bits wide and set 0 of the pipeline layout has binding i
//     (a storage or uniform buffer): a pointer to that buffer (bounds-checked: the kernel
//     cannot reach outside it)
//   - every other parameter, in order: a value read from the push constants, each at the next
//     offset aligned to its size (so `unsigned m, n, k` after three pointers read push-constant
//     bytes 0, 4 and 8, like GLSL's `uniform Params { uint m, n, k; }`)
//   - the CTA shape: specialization constants 0, 1, 2 (x, y, z; 32-bit; like glslang's
//     local_size_x_id) if given, else the kernel's .reqntid, else 1x1x1 (the thesis launches
//     one thread per block); vkCmdDispatch's group counts are the grid (%nctaid)
//   - the entry point name is the PTX .entry name (mangled, e.g. _Z7vec_addPiS_)
// A module counts as PTX when it is not SPIR-V (no magic number) and is printable text holding
// ".entry" (the codeSize rule pads it with NULs to a multiple of 4). The validation layer does
// not know this mode and reports such modules as invalid SPIR-V.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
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

struct PtxPipelineProgram {
  std::shared_ptr<const ptx_exec::Program> program;
  struct Parameter {
    bool is_buffer = false;
    uint32_t binding = 0;      // set 0, when is_buffer
    uint32_t push_offset = 0;  // in the push constants, otherwise
    uint32_t bytes = 0;
  };
  std::vector<Parameter> parameters;
};

// Whether `bytes` of shader code are PTX text (see above).
bool IsPtxText(const void* code, size_t bytes);

VkResult CreatePtxComputePipeline(Device* device, const ShaderModule& module,
                                  const VkComputePipelineCreateInfo& info,
                                  const VkAllocationCallbacks* allocator, VkPipeline* out);

// vkCmdDispatch of a PTX pipeline: binds its parameters and runs the grid; a fault loses the
// device with the fault's report.
void RunPtxDispatch(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                    simt::Dim3 count);

}  // namespace vksim::icd
