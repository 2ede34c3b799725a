// VkShaderModule: validated SPIR-V words, kept until a pipeline decodes them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "vulkan/object.h"

namespace vksim::icd {

class ShaderModule {
 public:
  using VkHandle = VkShaderModule;
  explicit ShaderModule(std::vector<uint32_t> words);

  const std::vector<uint32_t>& words() const { return words_; }
  uint64_t hash() const { return hash_; }
  // For reports: "module 0x<hash>".
  const std::string& name() const { return name_; }
  // PTX text rather than SPIR-V: the thesis's mode (vulkan/ptx_pipeline.h).
  bool is_ptx() const;

 private:
  std::vector<uint32_t> words_;
  uint64_t hash_;
  std::string name_;
};

uint64_t HashBytes(const void* data, size_t size, uint64_t seed = 0xcbf29ce484222325ull);

}  // namespace vksim::icd
