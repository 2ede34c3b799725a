// Validation of SPIR-V modules with SPIRV-Tools for the Vulkan 1.3 target environment, done
// once at vkCreateShaderModule (docs/architecture.md, "Data flow of a dispatch", step 1).
#pragma once

#include <cstdint>
#include <span>
#include <string>

namespace vksim::spirv_exec {

// Empty when `words` is a valid module for Vulkan 1.3; otherwise the validator's message(s).
std::string ValidateModule(std::span<const uint32_t> words);

}  // namespace vksim::spirv_exec
