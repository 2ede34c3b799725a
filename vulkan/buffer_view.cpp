// Buffer views (Vulkan spec, "Buffer Views"): the valid-usage rules of VkBufferViewCreateInfo that
// keep every texel inside the buffer, then a one-dimensional texture-unit image over the range.
#include "vulkan/buffer_view.h"

#include "vulkan/buffer.h"
#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/format_properties.h"

namespace vksim::icd {
namespace {

// The bytes the view covers: VK_WHOLE_SIZE is the rest of the buffer rounded down to texels.
VkDeviceSize RangeOf(const VkBufferViewCreateInfo& info, const Buffer& buffer,
                     const graphics::FormatInfo& format) {
  if (info.range != VK_WHOLE_SIZE) return info.range;
  const VkDeviceSize rest = info.offset < buffer.size() ? buffer.size() - info.offset : 0;
  return rest / format.texel_bytes * format.texel_bytes;
}

}  // namespace

std::string BufferView::Validate(const VkBufferViewCreateInfo& info) {
  const Buffer* buffer = FromHandle<Buffer>(info.buffer);
  if (buffer == nullptr) return "VUID-VkBufferViewCreateInfo-buffer-parameter: buffer must be valid";
  if (buffer->data() == nullptr) {
    return "VUID-VkBufferViewCreateInfo-buffer-00935: the buffer must be bound to memory";
  }
  const graphics::FormatInfo* format = FormatOf(info.format);
  const VkFormatFeatureFlags2 features = format != nullptr ? BufferFormatFeatures(*format) : 0;
  const VkBufferUsageFlags usage = buffer->usage();
  if (!(usage & (VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT | VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT))) {
    return "VUID-VkBufferViewCreateInfo-buffer-00932: the buffer needs a texel buffer usage";
  }
  if ((usage & VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT) &&
      !(features & VK_FORMAT_FEATURE_2_UNIFORM_TEXEL_BUFFER_BIT)) {
    return "VUID-VkBufferViewCreateInfo-buffer-00933: " + FormatName(info.format) +
           " has no UNIFORM_TEXEL_BUFFER feature";
  }
  if ((usage & VK_BUFFER_USAGE_STORAGE_TEXEL_BUFFER_BIT) &&
      !(features & VK_FORMAT_FEATURE_2_STORAGE_TEXEL_BUFFER_BIT)) {
    return "VUID-VkBufferViewCreateInfo-buffer-00934: " + FormatName(info.format) +
           " has no STORAGE_TEXEL_BUFFER feature";
  }
  if (info.offset >= buffer->size()) {
    return "VUID-VkBufferViewCreateInfo-offset-00925: offset must be less than the buffer's size";
  }
  if (info.offset % kTexelBufferOffsetAlignment != 0) {
    return "VUID-VkBufferViewCreateInfo-offset-02749: offset must be a multiple of "
           "minTexelBufferOffsetAlignment (16)";
  }
  if (info.range != VK_WHOLE_SIZE) {
    if (info.range == 0) return "VUID-VkBufferViewCreateInfo-range-00928: range must not be 0";
    if (info.range % format->texel_bytes != 0) {
      return "VUID-VkBufferViewCreateInfo-range-00929: range must be a multiple of the texel size";
    }
    if (info.range > buffer->size() - info.offset) {
      return "VUID-VkBufferViewCreateInfo-offset-00931: offset + range must not exceed the buffer";
    }
  }
  if (RangeOf(info, *buffer, *format) / format->texel_bytes > kMaxTexelBufferElements) {
    return "VUID-VkBufferViewCreateInfo-range-00930: the view has more than "
           "maxTexelBufferElements texels";
  }
  return {};
}

BufferView::BufferView(const VkBufferViewCreateInfo& info)
    : texture_([&] {
        const Buffer& buffer = *FromHandle<Buffer>(info.buffer);
        const graphics::FormatInfo& format = *FormatOf(info.format);
        const auto elements = static_cast<uint32_t>(RangeOf(info, buffer, format) / format.texel_bytes);
        return graphics::TextureImage::TexelBuffer(format, buffer.data() + info.offset, elements);
      }()) {}

VkResult vkCreateBufferView(VkDevice device, const VkBufferViewCreateInfo* pCreateInfo,
                            const VkAllocationCallbacks* pAllocator, VkBufferView* pView) {
  *pView = VK_NULL_HANDLE;
  if (std::string why = BufferView::Validate(*pCreateInfo); !why.empty()) {
    Report(FromHandle<Device>(device), MessageKind::kInvalidUsage, "vkCreateBufferView: " + why);
    return VK_ERROR_VALIDATION_FAILED_EXT;
  }
  return CreateObject<BufferView>(pAllocator, pView, *pCreateInfo);
}

void vkDestroyBufferView(VkDevice, VkBufferView bufferView, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<BufferView>(bufferView));
}

}  // namespace vksim::icd
