// Validation of SPIR-V modules with SPIRV-Tools for the Vulkan 1.3 target environment, done
// once at vkCreateShaderModule (docs/architecture.md, "Data flow of a dispatch", step 1).
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace vksim::spirv_exec {

// A module checked for execution. A module that fails only because of debug or non-semantic
// content the packaged validator does not know (a newer compiler's) is valid: `note` then says
// so, and `words` is the module with that content set aside (module_validation.cpp).
struct ValidatedModule {
  std::string error;            // empty when the module is valid
  std::string note;             // non-empty when debug or non-semantic content was set aside
  std::vector<uint32_t> words;  // what programs are built from (empty when invalid)
};
ValidatedModule ValidateForExecution(std::span<const uint32_t> words);

// Empty when `words` is a valid module for Vulkan 1.3; otherwise the validator's message(s).
std::string ValidateModule(std::span<const uint32_t> words);

}  // namespace vksim::spirv_exec
