// VkFormat <-> graphics::FormatId (format_map.h): one array in FormatId order, whose VkFormat
// values ascend because the generated list is in the registry's order, so the reverse lookup is
// a binary search.
#include "vulkan/format_map.h"

#include <algorithm>
#include <array>

namespace vksim::icd {
namespace {

#define VKSIM_VK_FORMAT(name, ...) VK_FORMAT_##name,
constexpr std::array<VkFormat, graphics::kFormatCount> kVkFormats = {
    VKSIM_FORMAT_TRAITS(VKSIM_VK_FORMAT)};
#undef VKSIM_VK_FORMAT
static_assert(std::is_sorted(kVkFormats.begin(), kVkFormats.end()));

}  // namespace

const graphics::FormatInfo* FormatOf(VkFormat format) {
  const auto* it = std::lower_bound(kVkFormats.begin(), kVkFormats.end(), format);
  if (it == kVkFormats.end() || *it != format) return nullptr;
  return &graphics::LookUpFormat(static_cast<graphics::FormatId>(it - kVkFormats.begin()));
}

VkFormat VkFormatOf(graphics::FormatId format) { return kVkFormats[static_cast<size_t>(format)]; }

std::string FormatName(const graphics::FormatInfo& format) {
  return std::string("VK_FORMAT_") + format.name;
}

std::string FormatName(VkFormat format) {
  const graphics::FormatInfo* info = FormatOf(format);
  return info != nullptr ? FormatName(*info) : "VkFormat " + std::to_string(format);
}

}  // namespace vksim::icd
