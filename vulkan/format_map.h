// The one table between Vulkan's VkFormat and graphics/'s FormatId (graphics/ knows no Vulkan):
// both are spelled from the same list of supported formats, graphics/format_traits.inc, so a
// format added there is mapped here without another edit. tests/vulkan/format_map_test.cpp checks
// that every VkFormat with features maps and round-trips, and that the traits graphics/ carries
// agree with the Vulkan headers' own (vulkan_format_traits.hpp).
#pragma once

#include <vulkan/vulkan_core.h>

#include <string>

#include "graphics/format.h"

namespace vksim::icd {

static_assert(graphics::kAspectColor == VK_IMAGE_ASPECT_COLOR_BIT);
static_assert(graphics::kAspectDepth == VK_IMAGE_ASPECT_DEPTH_BIT);
static_assert(graphics::kAspectStencil == VK_IMAGE_ASPECT_STENCIL_BIT);

// The format table's entry of `format`, or null when vksim does not support it.
const graphics::FormatInfo* FormatOf(VkFormat format);
// The VkFormat of a supported format.
VkFormat VkFormatOf(graphics::FormatId format);
// "VK_FORMAT_R8G8B8A8_UNORM": the Vulkan name, for messages.
std::string FormatName(const graphics::FormatInfo& format);
// The Vulkan name of `format`, or "VkFormat <n>" when vksim does not support it.
std::string FormatName(VkFormat format);

}  // namespace vksim::icd
