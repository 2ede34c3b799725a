// The SPIR-V -> PTX translator (issue 15, item 4): a Vulkan compute entry point becomes one PTX
// `.entry` kernel, as readable text that ptxas accepts and the PTX executor (ptx_exec/) runs.
// The translator reads SPIR-V with code of its own (SPIRV-Tools' instruction parser for the
// instruction stream, SPIRV-Cross' reflection for the resource interface), never with the
// SPIR-V executor's decoder or layout rules, so that running both paths checks each of them.
//
// How the Vulkan interface becomes kernel parameters (docs/ptx.md says the same for users):
//   - every storage or uniform buffer binding (set s, binding b, array element e) that the entry
//     point uses is a `.param .u64` pointer to the descriptor's range; the executor checks every
//     access against that range, so robust access behaves as on the SPIR-V path
//   - where the shader asks for a runtime array's length, a `.param .u64` holds the range's size
//   - the push-constant block is one `.param .align 16 .b8 push_constants[N]`
//   - every image, sampler, combined image sampler, texel buffer or storage image is a
//     `.param .u64` handle (CUDA's texture/surface objects); tex/tld4/txq sample, fetch and
//     query, suld.b/sust.b move raw texels of storage images (translate_image.cpp)
//   - the workgroup size is the kernel's `.reqntid`; builtins are special registers
// What it cannot translate fails, naming the instruction (its opcode and result id).
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vksim::spirv_to_ptx {

struct SpecializationValue {
  uint32_t constant_id = 0;
  std::vector<std::byte> bytes;  // little-endian, the constant's size
};

struct TranslateOptions {
  uint32_t warp_width = 32;  // what SubgroupSize reads and shuffles span (32 on NVIDIA GPUs)
};

// One kernel parameter, in the kernel's order.
struct KernelParameter {
  enum class Kind : uint8_t {
    kBuffer,         // u64 pointer to the descriptor (set, binding, element)'s range
    kBufferBytes,    // u64: the size in bytes of that range (for OpArrayLength)
    kPushConstants,  // `bytes` of push constants, from offset 0
    // u64 handles (ptx_exec's texture objects) of the descriptor (set, binding, element):
    kSampledImage,   // a combined image sampler: the image with its sampler (tex, tld4, txq)
    kImage,          // a sampled image or uniform texel buffer without a sampler (tex .s32, txq)
    kSampler,        // a sampler alone (the b of tex [a, b, c])
    kStorageImage,   // a storage image or storage texel buffer (suld.b, sust.b, suq)
  };
  Kind kind = Kind::kBuffer;
  std::string name;
  uint32_t set = 0, binding = 0, element = 0;
  uint32_t bytes = 8;  // the parameter's size
};

struct Translation {
  std::string ptx;          // empty on failure
  std::string kernel_name;  // the .entry name (the SPIR-V entry point's name, made a PTX identifier)
  std::vector<KernelParameter> parameters;
  uint32_t block_size[3] = {1, 1, 1};
  uint32_t shared_bytes = 0;
  std::string error;  // why it could not be translated, naming the instruction
};

// Translates the GLCompute entry point `entry` of `words` with the given specialization
// constant values (others keep their defaults).
Translation TranslateCompute(std::span<const uint32_t> words, std::string_view entry,
                             std::span<const SpecializationValue> specialization,
                             const TranslateOptions& options = {});

}  // namespace vksim::spirv_to_ptx
