#include "spirv_exec/module_validation.h"

#include <spirv-tools/libspirv.hpp>

namespace vksim::spirv_exec {

std::string ValidateModule(std::span<const uint32_t> words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
  std::string messages;
  tools.SetMessageConsumer([&messages](spv_message_level_t, const char*,
                                       const spv_position_t& position, const char* message) {
    if (!messages.empty()) messages += '\n';
    messages += "word " + std::to_string(position.index) + ": " + message;
  });
  spvtools::ValidatorOptions options;
  options.SetScalarBlockLayout(true);  // advertised via VK_EXT_scalar_block_layout / 1.2 core
  options.SetWorkgroupScalarBlockLayout(true);  // workgroupMemoryExplicitLayoutScalarBlockLayout
  if (words.empty()) return "the module is empty";
  if (!tools.Validate(words.data(), words.size(), options)) {
    return messages.empty() ? std::string("the module is not valid SPIR-V") : messages;
  }
  return {};
}

}  // namespace vksim::spirv_exec
