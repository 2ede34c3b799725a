// Images and image views: creation with the spec's valid-usage rules checked (each failure
// names its rule), memory requirements and binding, and the linear layout every image has
// (image.h). Views resolve their subresource range and check format compatibility
// (VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT: same compatibility class) and view-type rules.
#include "vulkan/image.h"

#include <algorithm>
#include <bit>

#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/format_properties.h"
#include "vulkan/memory.h"
#include "vulkan/physical_device.h"

namespace vksim::icd {
namespace {

constexpr VkDeviceSize kSubresourceAlignment = 16;

VkDeviceSize AlignUp(VkDeviceSize value, VkDeviceSize alignment) {
  return (value + alignment - 1) / alignment * alignment;
}

uint32_t Blocks(uint32_t texels, uint32_t block) { return (texels + block - 1) / block; }

}  // namespace

std::string Image::Validate(const VkImageCreateInfo& info) {
  const VkExtent3D e = info.extent;
  if (e.width == 0 || e.height == 0 || e.depth == 0) {
    return "VUID-VkImageCreateInfo-extent-00944/00945/00946: every extent must be greater than 0";
  }
  if (info.mipLevels == 0) return "VUID-VkImageCreateInfo-mipLevels-00947: mipLevels must be > 0";
  if (info.arrayLayers == 0) {
    return "VUID-VkImageCreateInfo-arrayLayers-00948: arrayLayers must be > 0";
  }
  if (info.imageType == VK_IMAGE_TYPE_1D && (e.height != 1 || e.depth != 1)) {
    return "VUID-VkImageCreateInfo-imageType-00956: a 1-D image has height and depth 1";
  }
  if (info.imageType == VK_IMAGE_TYPE_2D && e.depth != 1) {
    return "VUID-VkImageCreateInfo-imageType-00957: a 2-D image has depth 1";
  }
  if (info.imageType == VK_IMAGE_TYPE_3D && info.arrayLayers != 1) {
    return "VUID-VkImageCreateInfo-imageType-00961: a 3-D image has one array layer";
  }
  const uint32_t largest = std::max({e.width, e.height, e.depth});
  if (info.mipLevels > static_cast<uint32_t>(std::bit_width(largest))) {
    return "VUID-VkImageCreateInfo-mipLevels-00958: mipLevels must be at most "
           "floor(log2(max(width, height, depth))) + 1";
  }
  if (info.flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) {
    if (info.imageType != VK_IMAGE_TYPE_2D) {
      return "VUID-VkImageCreateInfo-flags-00949: CUBE_COMPATIBLE needs a 2-D image";
    }
    if (e.width != e.height || info.arrayLayers < 6) {
      return "VUID-VkImageCreateInfo-imageType-00954: a cube-compatible image is square with at "
             "least 6 layers";
    }
  }
  if (info.initialLayout != VK_IMAGE_LAYOUT_UNDEFINED &&
      info.initialLayout != VK_IMAGE_LAYOUT_PREINITIALIZED) {
    return "VUID-VkImageCreateInfo-initialLayout-00993: initialLayout must be UNDEFINED or "
           "PREINITIALIZED";
  }
  if (info.usage == 0) return "VUID-VkImageCreateInfo-usage-requiredbitmask: usage must not be 0";
  if (info.samples != VK_SAMPLE_COUNT_1_BIT &&
      (info.imageType != VK_IMAGE_TYPE_2D || (info.flags & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) ||
       info.mipLevels != 1 || info.tiling != VK_IMAGE_TILING_OPTIMAL)) {
    return "VUID-VkImageCreateInfo-samples-02257: a multisampled image is 2-D, not cube-compatible, "
           "optimally tiled, with one mip level";
  }
  return {};
}

Image::Image(const VkImageCreateInfo& info, const graphics::FormatInfo& format)
    : format_(&format), type_(info.imageType), extent_(info.extent), mip_levels_(info.mipLevels),
      array_layers_(info.arrayLayers), tiling_(info.tiling), usage_(info.usage),
      flags_(info.flags), samples_(static_cast<uint32_t>(info.samples)) {
  VkDeviceSize offset = 0;
  for (uint32_t level = 0; level < mip_levels_; ++level) {
    level_offsets_.push_back(offset);
    const VkSubresourceLayout layout = Layout(level, 0);
    offset = AlignUp(offset + layout.size, kSubresourceAlignment);
  }
  if (samples_ > 1) {  // one level (Validate): its plane once per sample
    sample_pitch_ = offset;
    offset *= samples_;
  }
  layer_size_ = offset;
  size_ = layer_size_ * array_layers_;
}

VkExtent3D Image::LevelExtent(uint32_t level) const {
  // Callers validate the level against mipLevels, but some ask before refusing a bad region: a
  // level past any chain (>= 32) must not shift out of range (undefined behaviour).
  auto at = [level](uint32_t size) { return level >= 32 ? 1u : std::max(1u, size >> level); };
  return {at(extent_.width), at(extent_.height), at(extent_.depth)};
}

VkSubresourceLayout Image::Layout(uint32_t level, uint32_t layer) const {
  const VkExtent3D e = LevelExtent(level);
  VkSubresourceLayout layout{};
  layout.rowPitch = VkDeviceSize{Blocks(e.width, format_->block_width)} * format_->texel_bytes;
  layout.depthPitch = layout.rowPitch * Blocks(e.height, format_->block_height);
  layout.size = layout.depthPitch * e.depth;
  layout.arrayPitch = layer_size_;
  layout.offset = level < level_offsets_.size()
                      ? VkDeviceSize{layer} * layer_size_ + level_offsets_[level]
                      : 0;
  return layout;
}

graphics::SubresourceView Image::View(uint32_t level, uint32_t layer) const {
  const VkSubresourceLayout layout = Layout(level, layer);
  const VkExtent3D e = LevelExtent(level);
  return {format_, data_ + layout.offset, e.width, e.height, e.depth,
          static_cast<size_t>(layout.rowPitch), static_cast<size_t>(layout.depthPitch),
          static_cast<size_t>(sample_pitch_)};
}

bool AspectsValid(const graphics::FormatInfo& format, VkImageAspectFlags mask) {
  return mask != 0 && (mask & ~format.aspects) == 0;
}

std::string ResolveRange(const Image& image, VkImageSubresourceRange* range) {
  if (!AspectsValid(image.format(), range->aspectMask)) {
    return "VUID-VkImageSubresourceRange-aspectMask: the aspect mask names aspects " +
           FormatName(image.format()) + " does not have";
  }
  if (range->baseMipLevel >= image.mip_levels()) {
    return "VUID-VkImageSubresourceRange-baseMipLevel-01486: baseMipLevel must be less than the "
           "image's mipLevels";
  }
  if (range->levelCount == VK_REMAINING_MIP_LEVELS) {
    range->levelCount = image.mip_levels() - range->baseMipLevel;
  }
  if (range->levelCount == 0 || uint64_t{range->baseMipLevel} + range->levelCount > image.mip_levels()) {
    return "VUID-VkImageSubresourceRange-levelCount-01720: the mip levels must lie inside the image";
  }
  if (range->baseArrayLayer >= image.array_layers()) {
    return "VUID-VkImageSubresourceRange-baseArrayLayer-01488: baseArrayLayer must be less than the "
           "image's arrayLayers";
  }
  if (range->layerCount == VK_REMAINING_ARRAY_LAYERS) {
    range->layerCount = image.array_layers() - range->baseArrayLayer;
  }
  if (range->layerCount == 0 ||
      uint64_t{range->baseArrayLayer} + range->layerCount > image.array_layers()) {
    return "VUID-VkImageSubresourceRange-layerCount-01724: the array layers must lie inside the image";
  }
  return {};
}

std::string ImageView::Validate(const VkImageViewCreateInfo& info) {
  const Image* image = FromHandle<Image>(info.image);
  if (image == nullptr) return "VUID-VkImageViewCreateInfo-image-parameter: image must be valid";
  if (image->data() == nullptr) {
    return "VUID-VkImageViewCreateInfo-image-01020: the image must be bound to memory before a "
           "view of it is created";
  }
  const graphics::FormatInfo* format = FormatOf(info.format);
  if (format == nullptr) {
    return "VUID-VkImageViewCreateInfo-format: " + FormatName(info.format) + " is not supported";
  }
  if (format != &image->format()) {
    if (!(image->flags() & VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT)) {
      return "VUID-VkImageViewCreateInfo-image-01762: a view's format must be the image's unless "
             "the image was created with VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT";
    }
    if (!graphics::FormatsCompatible(*format, image->format()) || format->has_depth() ||
        format->has_stencil()) {
      return "VUID-VkImageViewCreateInfo-image-01761: " + FormatName(*format) +
             " is not in the compatibility class of " + FormatName(image->format());
    }
  }
  bool type_fits = false;
  switch (info.viewType) {
    case VK_IMAGE_VIEW_TYPE_1D:
    case VK_IMAGE_VIEW_TYPE_1D_ARRAY:
      type_fits = image->type() == VK_IMAGE_TYPE_1D;
      break;
    case VK_IMAGE_VIEW_TYPE_2D:
    case VK_IMAGE_VIEW_TYPE_2D_ARRAY:
      type_fits = image->type() == VK_IMAGE_TYPE_2D;
      break;
    case VK_IMAGE_VIEW_TYPE_CUBE:
    case VK_IMAGE_VIEW_TYPE_CUBE_ARRAY:
      type_fits = image->type() == VK_IMAGE_TYPE_2D &&
                  (image->flags() & VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT) != 0;
      break;
    case VK_IMAGE_VIEW_TYPE_3D:
      type_fits = image->type() == VK_IMAGE_TYPE_3D;
      break;
    default:
      break;
  }
  if (!type_fits) {
    return "VUID-VkImageViewCreateInfo-subResourceRange-01021: the view type does not fit the "
           "image type (cube views need a CUBE_COMPATIBLE 2-D image; 2-D views of 3-D images are "
           "not supported)";
  }
  for (VkComponentSwizzle s : {info.components.r, info.components.g, info.components.b,
                               info.components.a}) {
    if (s < VK_COMPONENT_SWIZZLE_IDENTITY || s > VK_COMPONENT_SWIZZLE_A) {
      return "VUID-VkComponentMapping-r-parameter: invalid component swizzle";
    }
  }
  const VkImageUsageFlags usage = ViewUsage(info);
  constexpr VkImageUsageFlags kViewUsages =
      VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
      VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT |
      VK_IMAGE_USAGE_TRANSIENT_ATTACHMENT_BIT;
  if ((usage & kViewUsages) == 0) {
    return "VUID-VkImageViewCreateInfo-image-04441: the image (or VkImageViewUsageCreateInfo) must "
           "have a sampled, storage or attachment usage";
  }
  if ((usage & ~image->usage()) != 0) {
    return "VUID-VkImageViewUsageCreateInfo-usage: the view's usage must be a subset of the "
           "image's";
  }
  const VkFormatFeatureFlags2 features = ImageFormatFeatures(*format, image->tiling());
  if ((usage & VK_IMAGE_USAGE_SAMPLED_BIT) && !(features & VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_BIT)) {
    return "VUID-VkImageViewCreateInfo-usage-02274: " + FormatName(*format) +
           " has no SAMPLED_IMAGE feature, so a view with sampled usage cannot have it";
  }
  if ((usage & VK_IMAGE_USAGE_STORAGE_BIT) && !(features & VK_FORMAT_FEATURE_2_STORAGE_IMAGE_BIT)) {
    return "VUID-VkImageViewCreateInfo-usage-02275: " + FormatName(*format) +
           " has no STORAGE_IMAGE feature, so a view with storage usage cannot have it";
  }
  VkImageSubresourceRange range = info.subresourceRange;
  if (std::string why = ResolveRange(*image, &range); !why.empty()) return why;
  if ((range.aspectMask & graphics::kAspectColor) && (range.aspectMask & ~graphics::kAspectColor)) {
    return "VUID-VkImageViewCreateInfo-subresourceRange-09594: color and depth/stencil aspects "
           "cannot be mixed";
  }
  const bool single_layer = info.viewType == VK_IMAGE_VIEW_TYPE_1D ||
                            info.viewType == VK_IMAGE_VIEW_TYPE_2D ||
                            info.viewType == VK_IMAGE_VIEW_TYPE_3D;
  if (single_layer && range.layerCount != 1) {
    return "VUID-VkImageViewCreateInfo-viewType-02960: a 1D, 2D or 3D view has one array layer";
  }
  if (info.viewType == VK_IMAGE_VIEW_TYPE_CUBE && range.layerCount != 6) {
    return "VUID-VkImageViewCreateInfo-viewType-02960: a cube view has 6 array layers";
  }
  if (info.viewType == VK_IMAGE_VIEW_TYPE_CUBE_ARRAY && range.layerCount % 6 != 0) {
    return "VUID-VkImageViewCreateInfo-viewType-02961: a cube array view has a multiple of 6 layers";
  }
  return {};
}

VkImageUsageFlags ViewUsage(const VkImageViewCreateInfo& info) {
  const auto* usage = FindInChain<VkImageViewUsageCreateInfo>(
      info.pNext, VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO);
  return usage != nullptr ? usage->usage : FromHandle<Image>(info.image)->usage();
}

namespace {

graphics::Swizzle SwizzleOf(VkComponentSwizzle s, graphics::Swizzle identity) {
  switch (s) {
    case VK_COMPONENT_SWIZZLE_ZERO: return graphics::Swizzle::kZero;
    case VK_COMPONENT_SWIZZLE_ONE: return graphics::Swizzle::kOne;
    case VK_COMPONENT_SWIZZLE_R: return graphics::Swizzle::kR;
    case VK_COMPONENT_SWIZZLE_G: return graphics::Swizzle::kG;
    case VK_COMPONENT_SWIZZLE_B: return graphics::Swizzle::kB;
    case VK_COMPONENT_SWIZZLE_A: return graphics::Swizzle::kA;
    default: return identity;  // IDENTITY (Validate refused other values)
  }
}

uint32_t DimensionsOf(VkImageViewType type) {
  switch (type) {
    case VK_IMAGE_VIEW_TYPE_1D:
    case VK_IMAGE_VIEW_TYPE_1D_ARRAY:
      return 1;
    case VK_IMAGE_VIEW_TYPE_3D:
      return 3;
    default:
      return 2;  // 2D, 2D_ARRAY, CUBE, CUBE_ARRAY (cube faces are 2-D layers)
  }
}

// The view as sampling sees it (graphics/sampling.h): level 0 is the view's base level, layer 0
// its base layer, texels in the view's format.
graphics::SampledImage SampledImageOf(const Image& image, const graphics::FormatInfo& format,
                                      const VkImageViewCreateInfo& info,
                                      const VkImageSubresourceRange& range) {
  graphics::SampledImage s;
  s.format = &format;
  s.aspect = (range.aspectMask & VK_IMAGE_ASPECT_DEPTH_BIT)     ? graphics::kAspectDepth
             : (range.aspectMask & VK_IMAGE_ASPECT_STENCIL_BIT) ? graphics::kAspectStencil
                                                                : graphics::kAspectColor;
  s.dimensions = DimensionsOf(info.viewType);
  s.cube = info.viewType == VK_IMAGE_VIEW_TYPE_CUBE || info.viewType == VK_IMAGE_VIEW_TYPE_CUBE_ARRAY;
  s.level_count = std::min(range.levelCount, graphics::kMaxLevels);
  s.layer_count = range.layerCount;
  for (uint32_t l = 0; l < s.level_count; ++l) {
    s.levels[l] = image.View(range.baseMipLevel + l, range.baseArrayLayer);
    s.levels[l].format = &format;  // a MUTABLE_FORMAT view reads the same bits as its own format
  }
  s.layer_pitch = static_cast<size_t>(image.Layout(0, 0).arrayPitch);
  s.swizzle = {SwizzleOf(info.components.r, graphics::Swizzle::kR),
               SwizzleOf(info.components.g, graphics::Swizzle::kG),
               SwizzleOf(info.components.b, graphics::Swizzle::kB),
               SwizzleOf(info.components.a, graphics::Swizzle::kA)};
  return s;
}

VkImageSubresourceRange Resolved(const Image& image, VkImageSubresourceRange range) {
  ResolveRange(image, &range);
  return range;
}

}  // namespace

ImageView::ImageView(const VkImageViewCreateInfo& info, const graphics::FormatInfo& format)
    : image_(FromHandle<Image>(info.image)), format_(&format), view_type_(info.viewType),
      components_(info.components), range_(Resolved(*image_, info.subresourceRange)),
      usage_(ViewUsage(info)), texture_(SampledImageOf(*image_, format, info, range_)) {}

bool ImageView::identity_swizzle() const {
  auto identity = [](VkComponentSwizzle s, VkComponentSwizzle own) {
    return s == VK_COMPONENT_SWIZZLE_IDENTITY || s == own;
  };
  return identity(components_.r, VK_COMPONENT_SWIZZLE_R) && identity(components_.g, VK_COMPONENT_SWIZZLE_G) &&
         identity(components_.b, VK_COMPONENT_SWIZZLE_B) && identity(components_.a, VK_COMPONENT_SWIZZLE_A);
}

namespace {

VkMemoryRequirements Requirements(const Image& image) {
  VkMemoryRequirements r{};
  r.alignment = kImageAlignment;
  r.size = AlignUp(std::max<VkDeviceSize>(image.size(), 1), kImageAlignment);
  r.memoryTypeBits = (1u << kMemoryTypeCount) - 1;
  return r;
}

void FillRequirements2(const Image& image, VkMemoryRequirements2* out) {
  out->memoryRequirements = Requirements(image);
  for (auto* s = static_cast<VkBaseOutStructure*>(out->pNext); s; s = s->pNext) {
    if (s->sType == VK_STRUCTURE_TYPE_MEMORY_DEDICATED_REQUIREMENTS) {
      auto* d = reinterpret_cast<VkMemoryDedicatedRequirements*>(s);
      d->prefersDedicatedAllocation = VK_FALSE;
      d->requiresDedicatedAllocation = VK_FALSE;
    }
  }
}

constexpr VkImageCreateFlags kUnsupportedImageFlags =
    VK_IMAGE_CREATE_SPARSE_BINDING_BIT | VK_IMAGE_CREATE_SPARSE_RESIDENCY_BIT |
    VK_IMAGE_CREATE_SPARSE_ALIASED_BIT | VK_IMAGE_CREATE_PROTECTED_BIT |
    VK_IMAGE_CREATE_DISJOINT_BIT | VK_IMAGE_CREATE_ALIAS_BIT |
    VK_IMAGE_CREATE_SPLIT_INSTANCE_BIND_REGIONS_BIT | VK_IMAGE_CREATE_2D_ARRAY_COMPATIBLE_BIT |
    VK_IMAGE_CREATE_BLOCK_TEXEL_VIEW_COMPATIBLE_BIT;

// Creates the Image for `info` or explains why not. `device` receives the messages (may be null
// for vkGetDeviceImageMemoryRequirements, which has no object to create).
VkResult CheckImage(const Device* device, const VkImageCreateInfo& info,
                    const graphics::FormatInfo** format_out) {
  if (info.flags & kUnsupportedImageFlags) {
    Report(device, MessageKind::kUnsupported,
           "vkCreateImage: sparse, protected, disjoint, alias, split-instance, 2D-array-compatible "
           "and block-texel-view-compatible images are not supported");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if (std::string why = Image::Validate(info); !why.empty()) {
    Report(device, MessageKind::kInvalidUsage, "vkCreateImage: " + why);
    return VK_ERROR_VALIDATION_FAILED_EXT;
  }
  const graphics::FormatInfo* format = FormatOf(info.format);
  VkImageFormatProperties limits{};
  if (format == nullptr || ImageFormatLimits(info.format, info.imageType, info.tiling, info.usage,
                                             info.flags, &limits) != VK_SUCCESS) {
    Report(device, MessageKind::kUnsupported,
           "vkCreateImage: VUID-VkImageCreateInfo-imageCreateMaxMipLevels-02251: " +
               FormatName(info.format) +
               " with this type, tiling, usage and flags is not supported (see "
               "vkGetPhysicalDeviceImageFormatProperties; multisampled images are not supported "
               "yet)");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if ((limits.sampleCounts & info.samples) == 0) {
    Report(device, MessageKind::kUnsupported,
           "vkCreateImage: " + std::to_string(static_cast<uint32_t>(info.samples)) + " samples of " +
               FormatName(info.format) + " with this usage are not supported (sampleCounts " +
               std::to_string(limits.sampleCounts) + "; multisampled images are attachments, not "
               "read by shaders)");
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  if (info.extent.width > limits.maxExtent.width || info.extent.height > limits.maxExtent.height ||
      info.extent.depth > limits.maxExtent.depth || info.arrayLayers > limits.maxArrayLayers) {
    Report(device, MessageKind::kInvalidUsage,
           "vkCreateImage: VUID-VkImageCreateInfo-extent-02252/arrayLayers-02256: the extent or "
           "array layers exceed vkGetPhysicalDeviceImageFormatProperties' limits");
    return VK_ERROR_VALIDATION_FAILED_EXT;
  }
  *format_out = format;
  return VK_SUCCESS;
}

}  // namespace

VkResult vkCreateImage(VkDevice device, const VkImageCreateInfo* pCreateInfo,
                       const VkAllocationCallbacks* pAllocator, VkImage* pImage) {
  *pImage = VK_NULL_HANDLE;
  const graphics::FormatInfo* format = nullptr;
  if (VkResult r = CheckImage(FromHandle<Device>(device), *pCreateInfo, &format); r != VK_SUCCESS) {
    return r;
  }
  Image image(*pCreateInfo, *format);
  if (image.size() > kMaxImageResourceSize) {
    Report(FromHandle<Device>(device), MessageKind::kInvalidUsage,
           "vkCreateImage: VUID-VkImageCreateInfo-extent-02252: the image is larger than "
           "maxResourceSize");
    return VK_ERROR_OUT_OF_DEVICE_MEMORY;
  }
  return CreateObject<Image>(pAllocator, pImage, *pCreateInfo, *format);
}

void vkDestroyImage(VkDevice, VkImage image, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Image>(image));
}

void vkGetImageMemoryRequirements(VkDevice, VkImage image, VkMemoryRequirements* pRequirements) {
  *pRequirements = Requirements(*FromHandle<Image>(image));
}

void vkGetImageMemoryRequirements2(VkDevice, const VkImageMemoryRequirementsInfo2* pInfo,
                                   VkMemoryRequirements2* pRequirements) {
  FillRequirements2(*FromHandle<Image>(pInfo->image), pRequirements);
}

void vkGetDeviceImageMemoryRequirements(VkDevice device, const VkDeviceImageMemoryRequirements* pInfo,
                                        VkMemoryRequirements2* pRequirements) {
  const graphics::FormatInfo* format = nullptr;
  if (CheckImage(FromHandle<Device>(device), *pInfo->pCreateInfo, &format) != VK_SUCCESS) {
    pRequirements->memoryRequirements = {};
    return;
  }
  FillRequirements2(Image(*pInfo->pCreateInfo, *format), pRequirements);
}

void vkGetImageSparseMemoryRequirements(VkDevice, VkImage, uint32_t* pCount,
                                        VkSparseImageMemoryRequirements*) {
  *pCount = 0;  // no sparse images
}

void vkGetImageSparseMemoryRequirements2(VkDevice, const VkImageSparseMemoryRequirementsInfo2*,
                                         uint32_t* pCount, VkSparseImageMemoryRequirements2*) {
  *pCount = 0;
}

void vkGetDeviceImageSparseMemoryRequirements(VkDevice, const VkDeviceImageMemoryRequirements*,
                                              uint32_t* pCount, VkSparseImageMemoryRequirements2*) {
  *pCount = 0;
}

VkResult vkBindImageMemory(VkDevice, VkImage image, VkDeviceMemory memory,
                           VkDeviceSize memoryOffset) {
  FromHandle<Image>(image)->Bind(FromHandle<DeviceMemory>(memory)->data() + memoryOffset);
  return VK_SUCCESS;
}

VkResult vkBindImageMemory2(VkDevice, uint32_t bindInfoCount, const VkBindImageMemoryInfo* pInfos) {
  for (uint32_t i = 0; i < bindInfoCount; ++i) {
    FromHandle<Image>(pInfos[i].image)
        ->Bind(FromHandle<DeviceMemory>(pInfos[i].memory)->data() + pInfos[i].memoryOffset);
  }
  return VK_SUCCESS;
}

void vkGetImageSubresourceLayout(VkDevice, VkImage image, const VkImageSubresource* pSubresource,
                                 VkSubresourceLayout* pLayout) {
  *pLayout = FromHandle<Image>(image)->Layout(pSubresource->mipLevel, pSubresource->arrayLayer);
}

VkResult vkCreateImageView(VkDevice device, const VkImageViewCreateInfo* pCreateInfo,
                           const VkAllocationCallbacks* pAllocator, VkImageView* pView) {
  *pView = VK_NULL_HANDLE;
  if (std::string why = ImageView::Validate(*pCreateInfo); !why.empty()) {
    Report(FromHandle<Device>(device), MessageKind::kInvalidUsage, "vkCreateImageView: " + why);
    return VK_ERROR_VALIDATION_FAILED_EXT;
  }
  if (pCreateInfo->viewType == VK_IMAGE_VIEW_TYPE_CUBE_ARRAY &&
      !FromHandle<Device>(device)->enabled_features().imageCubeArray) {
    Report(FromHandle<Device>(device), MessageKind::kInvalidUsage,
           "vkCreateImageView: VUID-VkImageViewCreateInfo-viewType-01004: a CUBE_ARRAY view needs "
           "the imageCubeArray feature, which the device was not created with");
    return VK_ERROR_VALIDATION_FAILED_EXT;
  }
  return CreateObject<ImageView>(pAllocator, pView, *pCreateInfo,
                                 *FormatOf(pCreateInfo->format));
}

void vkDestroyImageView(VkDevice, VkImageView view, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<ImageView>(view));
}

}  // namespace vksim::icd
