// The two-call idiom of Vulkan's vkEnumerate*/vkGet*Properties queries: a null array asks for
// the count; otherwise copy up to *count elements and return VK_INCOMPLETE when truncated.
#pragma once

#include <algorithm>
#include <span>
#include <type_traits>

#include "vulkan/object.h"

namespace vksim::icd {

template <typename T, size_t N>
VkResult Enumerate(std::span<T, N> items, uint32_t* count, std::remove_const_t<T>* out) {
  if (out == nullptr) {
    *count = static_cast<uint32_t>(items.size());
    return VK_SUCCESS;
  }
  uint32_t n = std::min(*count, static_cast<uint32_t>(items.size()));
  std::copy_n(items.begin(), n, out);
  *count = n;
  return n < items.size() ? VK_INCOMPLETE : VK_SUCCESS;
}

}  // namespace vksim::icd
