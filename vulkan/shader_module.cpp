// Shader modules (Vulkan spec, "Shader Modules"). The words are validated once here with
// SPIRV-Tools for Vulkan 1.3 (spirv_exec::ValidateModule); an invalid module fails with the
// validator's message (on stderr, prefixed "vksim: ", and to the application's debug messengers)
// and VK_ERROR_UNKNOWN (the only core error that fits; VK_ERROR_INVALID_SHADER_NV belongs to an
// NVIDIA extension). A module that passes only with its unknown debug or non-semantic content
// set aside (a newer compiler's) is accepted, with a warning that says so, and the module keeps
// the words with that content set aside.
#include "vulkan/shader_module.h"

#include <cinttypes>
#include <cstdio>

#include "spirv_exec/module_validation.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/ptx_pipeline.h"

namespace vksim::icd {

uint64_t HashBytes(const void* data, size_t size, uint64_t seed) {
  // FNV-1a: stable across runs and builds, which the pipeline cache relies on.
  uint64_t h = seed;
  const auto* bytes = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < size; ++i) h = (h ^ bytes[i]) * 0x100000001b3ull;
  return h;
}

ShaderModule::ShaderModule(std::vector<uint32_t> words)
    : words_(std::move(words)), hash_(HashBytes(words_.data(), words_.size() * 4)) {
  char name[40];
  std::snprintf(name, sizeof(name), "module 0x%016" PRIx64, hash_);
  name_ = name;
}

bool ShaderModule::is_ptx() const { return IsPtxText(words_.data(), words_.size() * 4); }

VkResult vkCreateShaderModule(VkDevice device, const VkShaderModuleCreateInfo* pCreateInfo,
                              const VkAllocationCallbacks* pAllocator,
                              VkShaderModule* pShaderModule) {
  std::vector<uint32_t> words(pCreateInfo->pCode, pCreateInfo->pCode + pCreateInfo->codeSize / 4);
  // PTX text (vulkan/ptx_pipeline.h) is parsed when a pipeline is built from it.
  if (IsPtxText(words.data(), words.size() * 4)) {
    return CreateObject<ShaderModule>(pAllocator, pShaderModule, std::move(words));
  }
  spirv_exec::ValidatedModule module = spirv_exec::ValidateForExecution(words);
  if (!module.error.empty()) {
    Report(FromHandle<Device>(device), MessageKind::kInvalidShader,
           "vkCreateShaderModule: invalid SPIR-V module:\n" + module.error);
    *pShaderModule = VK_NULL_HANDLE;
    return VK_ERROR_UNKNOWN;
  }
  if (!module.note.empty()) {
    Report(FromHandle<Device>(device), MessageKind::kUnsupportedNote,
           "vkCreateShaderModule: accepted: " + module.note);
  }
  return CreateObject<ShaderModule>(pAllocator, pShaderModule, std::move(module.words));
}

void vkDestroyShaderModule(VkDevice, VkShaderModule shaderModule,
                           const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<ShaderModule>(shaderModule));
}

}  // namespace vksim::icd
