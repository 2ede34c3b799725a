// Format and image-format queries (Vulkan spec, "Formats" and "Image Creation Limits"), answered
// from the format table and from what vksim implements (format_properties.h).
#include "vulkan/format_properties.h"

#include <algorithm>
#include <bit>

#include "spirv_exec/resources.h"
#include "vulkan/buffer_view.h"
#include "vulkan/entry_points.h"

namespace vksim::icd {

namespace {

bool IsR32Integer(const graphics::FormatInfo& format) {
  return format.id == graphics::FormatId::kR32_UINT || format.id == graphics::FormatId::kR32_SINT;
}

// Shaders read 8/16/32-bit channels; 64-bit ones need Int64ImageEXT, which vksim does not offer.
bool ShaderAccessible(const graphics::FormatInfo& format) { return format.widest_channel() < 64; }

// Storage images and storage texel buffers: the color formats with a SPIR-V Image Format (the
// spec's required storage formats and the shaderStorageImageExtendedFormats ones); reads and
// writes go through the same decode and encode as transfers.
bool StorageCapable(const graphics::FormatInfo& format) {
  return ShaderAccessible(format) && *format.storage_format != '\0' && !format.has_depth() &&
         !format.has_stencil();
}

}  // namespace

bool ColorAttachmentCapable(const graphics::FormatInfo& format) {
  return format.encoding == graphics::Encoding::kChannels && !format.compressed() &&
         !format.has_depth() && !format.has_stencil() && format.widest_channel() <= 32;
}

bool VertexInputCapable(const graphics::FormatInfo& format) {
  return format.encoding == graphics::Encoding::kChannels && !format.compressed() &&
         !format.has_depth() && !format.has_stencil() && format.widest_channel() <= 32;
}

VkFormatFeatureFlags2 ImageFormatFeatures(const graphics::FormatInfo& format, VkImageTiling tiling) {
  const bool depth_stencil = format.has_depth() || format.has_stencil();
  // Linear tiling: uncompressed color only (the layouts reported for it are the only ones an
  // application can address directly).
  if (tiling == VK_IMAGE_TILING_LINEAR && (depth_stencil || format.compressed())) return 0;
  if (tiling != VK_IMAGE_TILING_LINEAR && tiling != VK_IMAGE_TILING_OPTIMAL) return 0;
  VkFormatFeatureFlags2 features = VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT |
                                   VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT |
                                   VK_FORMAT_FEATURE_2_BLIT_SRC_BIT;
  if (!format.compressed()) features |= VK_FORMAT_FEATURE_2_BLIT_DST_BIT;
  if (ShaderAccessible(format)) {
    // graphics/sampling.h reads every format through the format table (ASTC through astcenc).
    features |= VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT;
    if (format.has_depth()) features |= VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT;
  }
  // Linear filtering of float-class color (sampling and vkCmdBlitImage with VK_FILTER_LINEAR)
  // and of depth (filtered depth values and compare results).
  const bool float_color =
      !depth_stencil && format.texel_class(graphics::kAspectColor) == graphics::TexelClass::kFloat;
  if (float_color || (format.has_depth() && ShaderAccessible(format))) {
    features |= VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_FILTER_LINEAR_BIT;
  }
  // Attachments (graphics/attachments.h writes them through the format table): color formats of
  // independent channels of at most 32 bits, blended when float class; depth formats, and the
  // stencil aspect of the combined ones (graphics/stencil.h tests and writes it).
  if (ColorAttachmentCapable(format)) {
    features |= VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT;
    if (float_color) features |= VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BLEND_BIT;
  }
  if (format.has_depth() && tiling == VK_IMAGE_TILING_OPTIMAL) {
    features |= VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT;
  }
  if (StorageCapable(format)) {
    features |= VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT | VK_FORMAT_FEATURE_2_STORAGE_READ_WITHOUT_FORMAT_BIT |
                VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT;
    if (IsR32Integer(format)) features |= VK_FORMAT_FEATURE_2_STORAGE_IMAGE_ATOMIC_BIT;
  }
  return features;
}

VkFormatFeatureFlags2 BufferFormatFeatures(const graphics::FormatInfo& format) {
  // Texel buffers: one texel per element, linearly; uncompressed color formats only.
  if (format.compressed() || format.has_depth() || format.has_stencil() || !ShaderAccessible(format)) {
    return 0;
  }
  VkFormatFeatureFlags2 features = VK_FORMAT_FEATURE_2_UNIFORM_TEXEL_BUFFER_BIT;
  // Vertex attributes decode through the same table (graphics/vertex_input.h).
  if (VertexInputCapable(format)) features |= VK_FORMAT_FEATURE_2_VERTEX_BUFFER_BIT;
  if (StorageCapable(format)) {
    features |= VK_FORMAT_FEATURE_2_STORAGE_TEXEL_BUFFER_BIT | VK_FORMAT_FEATURE_2_STORAGE_READ_WITHOUT_FORMAT_BIT |
                VK_FORMAT_FEATURE_2_STORAGE_WRITE_WITHOUT_FORMAT_BIT;
    if (IsR32Integer(format)) features |= VK_FORMAT_FEATURE_2_STORAGE_TEXEL_BUFFER_ATOMIC_BIT;
  }
  return features;
}

VkImageUsageFlags UsagesAllowedBy(VkFormatFeatureFlags2 features) {
  VkImageUsageFlags usages = 0;
  if (features & VK_FORMAT_FEATURE_2_TRANSFER_SRC_BIT) usages |= VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  if (features & VK_FORMAT_FEATURE_2_TRANSFER_DST_BIT) usages |= VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  if (features & VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT) usages |= VK_IMAGE_USAGE_SAMPLED_BIT;
  if (features & VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT) usages |= VK_IMAGE_USAGE_STORAGE_BIT;
  // Input attachments are attachments the fragment shader reads (subpassLoad): any format that
  // can be rendered to can be one.
  if (features & VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT) {
    usages |= VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT |
              VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  }
  if (features & VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT) {
    usages |= VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT |
              VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  }
  return usages;
}

void FillImageLimits(VkPhysicalDeviceLimits& l) {
  l.maxImageDimension1D = kMaxImageDimension1D;
  l.maxImageDimension2D = kMaxImageDimension2D;
  l.maxImageDimension3D = kMaxImageDimension3D;
  l.maxImageDimensionCube = kMaxImageDimensionCube;
  l.maxImageArrayLayers = kMaxImageArrayLayers;
  l.maxSamplerAllocationCount = 1u << 20;
  l.maxSamplerLodBias = kMaxSamplerLodBias;
  l.maxSamplerAnisotropy = 1.0f;  // samplerAnisotropy is not supported
  l.subTexelPrecisionBits = 8;
  l.mipmapPrecisionBits = 8;
  // One sample per texel: images are single-sampled (no multisampling, so no resolves).
  l.sampledImageColorSampleCounts = VK_SAMPLE_COUNT_1_BIT;
  l.sampledImageIntegerSampleCounts = VK_SAMPLE_COUNT_1_BIT;
  l.sampledImageDepthSampleCounts = VK_SAMPLE_COUNT_1_BIT;
  l.sampledImageStencilSampleCounts = VK_SAMPLE_COUNT_1_BIT;
  l.storageImageSampleCounts = VK_SAMPLE_COUNT_1_BIT;
  l.optimalBufferCopyOffsetAlignment = 1;
  l.optimalBufferCopyRowPitchAlignment = 1;
  // Image descriptors: one set's bindings are vectors of the texture unit's pointers, so the
  // limits are only there to be limits (each array is at most kMaxDescriptorArrayElements).
  l.maxPerStageDescriptorSamplers = spirv_exec::kMaxDescriptorArrayElements;
  l.maxPerStageDescriptorSampledImages = spirv_exec::kMaxDescriptorArrayElements;
  l.maxPerStageDescriptorStorageImages = spirv_exec::kMaxDescriptorArrayElements;
  l.maxDescriptorSetSamplers = 1u << 16;
  l.maxDescriptorSetSampledImages = 1u << 16;
  l.maxDescriptorSetStorageImages = 1u << 16;
  l.maxPerStageDescriptorInputAttachments = spirv_exec::kMaxDescriptorArrayElements;
  l.maxDescriptorSetInputAttachments = 1u << 16;
  l.maxTexelBufferElements = kMaxTexelBufferElements;
  // Offset operands of sampling and gathers (graphics/sampling.h adds them in texel space).
  l.minTexelOffset = -8;
  l.maxTexelOffset = 7;
  l.minTexelGatherOffset = -8;
  l.maxTexelGatherOffset = 7;
}

namespace {

VkFormatFeatureFlags Narrow(VkFormatFeatureFlags2 features) {
  return static_cast<VkFormatFeatureFlags>(features & 0x7FFFFFFFull);
}

void FillFormatProperties(VkFormat vk_format, VkFormatProperties* out,
                          VkFormatProperties3* out3) {
  const graphics::FormatInfo* format = FormatOf(vk_format);
  VkFormatFeatureFlags2 linear = 0, optimal = 0, buffer = 0;
  if (format != nullptr) {
    linear = ImageFormatFeatures(*format, VK_IMAGE_TILING_LINEAR);
    optimal = ImageFormatFeatures(*format, VK_IMAGE_TILING_OPTIMAL);
    buffer = BufferFormatFeatures(*format);  // vertex input comes with graphics
  }
  *out = {Narrow(linear), Narrow(optimal), Narrow(buffer)};
  if (out3 != nullptr) {
    out3->linearTilingFeatures = linear;
    out3->optimalTilingFeatures = optimal;
    out3->bufferFeatures = buffer;
  }
}

uint32_t MipLevelsFor(uint32_t largest) { return static_cast<uint32_t>(std::bit_width(largest)); }

}  // namespace

VkResult ImageFormatLimits(VkFormat vk_format, VkImageType type, VkImageTiling tiling,
                           VkImageUsageFlags usage, VkImageCreateFlags flags,
                           VkImageFormatProperties* out) {
  *out = {};
  const graphics::FormatInfo* format = FormatOf(vk_format);
  if (format == nullptr) return VK_ERROR_FORMAT_NOT_SUPPORTED;
  const VkFormatFeatureFlags2 features = ImageFormatFeatures(*format, tiling);
  if (features == 0 || (usage & ~UsagesAllowedBy(features)) != 0) return VK_ERROR_FORMAT_NOT_SUPPORTED;
  if ((flags & ~kSupportedImageCreateFlags) != 0) return VK_ERROR_FORMAT_NOT_SUPPORTED;
  const bool depth_stencil = format->has_depth() || format->has_stencil();
  if ((depth_stencil || format->compressed()) && type != VK_IMAGE_TYPE_2D) {
    return VK_ERROR_FORMAT_NOT_SUPPORTED;
  }
  if ((flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) && type != VK_IMAGE_TYPE_2D) {
    return VK_ERROR_FORMAT_NOT_SUPPORTED;
  }
  switch (type) {
    case VK_IMAGE_TYPE_1D:
      out->maxExtent = {kMaxImageDimension1D, 1, 1};
      out->maxArrayLayers = kMaxImageArrayLayers;
      break;
    case VK_IMAGE_TYPE_2D: {
      const uint32_t side = (flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) ? kMaxImageDimensionCube
                                                                          : kMaxImageDimension2D;
      out->maxExtent = {side, side, 1};
      out->maxArrayLayers = kMaxImageArrayLayers;
      break;
    }
    case VK_IMAGE_TYPE_3D:
      out->maxExtent = {kMaxImageDimension3D, kMaxImageDimension3D, kMaxImageDimension3D};
      out->maxArrayLayers = 1;
      break;
    default:
      return VK_ERROR_FORMAT_NOT_SUPPORTED;
  }
  out->maxMipLevels = MipLevelsFor(std::max({out->maxExtent.width, out->maxExtent.height,
                                             out->maxExtent.depth}));
  // Multisampled images (graphics/multisample.h: 2 and 4 samples, one plane a sample) serve as
  // attachments and transfer sources and destinations (resolves, copies, clears); shaders do
  // not read them (no Sample image operand), so a sampled, storage or input-attachment usage
  // keeps one sample.
  out->sampleCounts = VK_SAMPLE_COUNT_1_BIT;
  const bool attachment = (features & (VK_FORMAT_FEATURE_2_COLOR_ATTACHMENT_BIT |
                                       VK_FORMAT_FEATURE_2_DEPTH_STENCIL_ATTACHMENT_BIT)) != 0;
  constexpr VkImageUsageFlags kShaderUsages =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT;
  if (attachment && type == VK_IMAGE_TYPE_2D && tiling == VK_IMAGE_TILING_OPTIMAL &&
      (flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) == 0 && (usage & kShaderUsages) == 0) {
    out->sampleCounts |= kAttachmentSampleCounts;
  }
  out->maxResourceSize = kMaxImageResourceSize;
  return VK_SUCCESS;
}

void vkGetPhysicalDeviceFormatProperties(VkPhysicalDevice, VkFormat format,
                                         VkFormatProperties* pFormatProperties) {
  FillFormatProperties(format, pFormatProperties, nullptr);
}

void vkGetPhysicalDeviceFormatProperties2(VkPhysicalDevice, VkFormat format,
                                          VkFormatProperties2* pFormatProperties) {
  auto* props3 = const_cast<VkFormatProperties3*>(FindInChain<VkFormatProperties3>(
      pFormatProperties->pNext, VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3));
  FillFormatProperties(format, &pFormatProperties->formatProperties, props3);
}

VkResult vkGetPhysicalDeviceImageFormatProperties(VkPhysicalDevice, VkFormat format,
                                                  VkImageType type, VkImageTiling tiling,
                                                  VkImageUsageFlags usage, VkImageCreateFlags flags,
                                                  VkImageFormatProperties* pProperties) {
  return ImageFormatLimits(format, type, tiling, usage, flags, pProperties);
}

VkResult vkGetPhysicalDeviceImageFormatProperties2(VkPhysicalDevice,
                                                   const VkPhysicalDeviceImageFormatInfo2* pInfo,
                                                   VkImageFormatProperties2* pProperties) {
  pProperties->imageFormatProperties = {};
  auto* external = FindInChain<VkPhysicalDeviceExternalImageFormatInfo>(
      pInfo->pNext, VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_EXTERNAL_IMAGE_FORMAT_INFO);
  if (external != nullptr && external->handleType != 0) return VK_ERROR_FORMAT_NOT_SUPPORTED;
  if (pInfo->tiling == VK_IMAGE_TILING_DRM_FORMAT_MODIFIER_EXT) return VK_ERROR_FORMAT_NOT_SUPPORTED;
  return ImageFormatLimits(pInfo->format, pInfo->type, pInfo->tiling, pInfo->usage,
                                   pInfo->flags, &pProperties->imageFormatProperties);
}

void vkGetPhysicalDeviceSparseImageFormatProperties(VkPhysicalDevice, VkFormat, VkImageType,
                                                    VkSampleCountFlagBits, VkImageUsageFlags,
                                                    VkImageTiling, uint32_t* pPropertyCount,
                                                    VkSparseImageFormatProperties*) {
  *pPropertyCount = 0;  // no sparse images
}

void vkGetPhysicalDeviceSparseImageFormatProperties2(VkPhysicalDevice,
                                                     const VkPhysicalDeviceSparseImageFormatInfo2*,
                                                     uint32_t* pPropertyCount,
                                                     VkSparseImageFormatProperties2*) {
  *pPropertyCount = 0;
}

}  // namespace vksim::icd
