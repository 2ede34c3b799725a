// Samplers (Vulkan spec, "Samplers"): every create parameter checked against the valid-usage
// rules of VkSamplerCreateInfo and the features vksim advertises.
#include "vulkan/sampler.h"

#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "vulkan/format_properties.h"

namespace vksim::icd {
namespace {

bool FilterValid(VkFilter f) { return f == VK_FILTER_NEAREST || f == VK_FILTER_LINEAR; }

bool AddressModeValid(VkSamplerAddressMode m) {
  return m >= VK_SAMPLER_ADDRESS_MODE_REPEAT && m <= VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE;
}

}  // namespace

std::string Sampler::Validate(const VkSamplerCreateInfo& info, bool* unsupported) {
  *unsupported = true;
  if (info.flags != 0) return "sampler create flags (subsampled, descriptor-buffer) are not supported";
  if (info.magFilter == VK_FILTER_CUBIC_EXT || info.minFilter == VK_FILTER_CUBIC_EXT) {
    return "cubic filtering (VK_EXT_filter_cubic) is not supported";
  }
  if (info.anisotropyEnable) {
    return "VUID-VkSamplerCreateInfo-anisotropyEnable-01070: anisotropic filtering needs the "
           "samplerAnisotropy feature, which vksim does not have";
  }
  if (info.addressModeU == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE ||
      info.addressModeV == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE ||
      info.addressModeW == VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE) {
    return "VUID-VkSamplerCreateInfo-addressModeU-01079: MIRROR_CLAMP_TO_EDGE needs "
           "samplerMirrorClampToEdge, which vksim does not advertise yet";
  }
  if (info.borderColor == VK_BORDER_COLOR_FLOAT_CUSTOM_EXT ||
      info.borderColor == VK_BORDER_COLOR_INT_CUSTOM_EXT ||
      FindInChain<VkSamplerCustomBorderColorCreateInfoEXT>(
          info.pNext, VK_STRUCTURE_TYPE_SAMPLER_CUSTOM_BORDER_COLOR_CREATE_INFO_EXT) != nullptr) {
    return "custom border colors (VK_EXT_custom_border_color) are not supported";
  }
  if (auto* reduction = FindInChain<VkSamplerReductionModeCreateInfo>(
          info.pNext, VK_STRUCTURE_TYPE_SAMPLER_REDUCTION_MODE_CREATE_INFO);
      reduction != nullptr && reduction->reductionMode != VK_SAMPLER_REDUCTION_MODE_WEIGHTED_AVERAGE) {
    return "VUID-VkSamplerCreateInfo-pNext: min/max reduction needs samplerFilterMinmax, which "
           "vksim does not have";
  }
  if (FindInChain<VkSamplerYcbcrConversionInfo>(
          info.pNext, VK_STRUCTURE_TYPE_SAMPLER_YCBCR_CONVERSION_INFO) != nullptr) {
    return "Y'CbCr conversion is not supported";
  }
  *unsupported = false;
  if (!FilterValid(info.magFilter) || !FilterValid(info.minFilter)) {
    return "VUID-VkSamplerCreateInfo-magFilter-parameter: invalid filter";
  }
  if (info.mipmapMode != VK_SAMPLER_MIPMAP_MODE_NEAREST &&
      info.mipmapMode != VK_SAMPLER_MIPMAP_MODE_LINEAR) {
    return "VUID-VkSamplerCreateInfo-mipmapMode-parameter: invalid mipmap mode";
  }
  if (!AddressModeValid(info.addressModeU) || !AddressModeValid(info.addressModeV) ||
      !AddressModeValid(info.addressModeW)) {
    return "VUID-VkSamplerCreateInfo-addressModeU-parameter: invalid address mode";
  }
  if (info.mipLodBias > kMaxSamplerLodBias || info.mipLodBias < -kMaxSamplerLodBias) {
    return "VUID-VkSamplerCreateInfo-mipLodBias-01069: |mipLodBias| must be at most "
           "maxSamplerLodBias (15)";
  }
  if (info.maxLod < info.minLod) {
    return "VUID-VkSamplerCreateInfo-maxLod-01973: maxLod must be at least minLod";
  }
  if (info.compareEnable &&
      (info.compareOp < VK_COMPARE_OP_NEVER || info.compareOp > VK_COMPARE_OP_ALWAYS)) {
    return "VUID-VkSamplerCreateInfo-compareEnable-01080: invalid compareOp";
  }
  if (info.borderColor < VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK ||
      info.borderColor > VK_BORDER_COLOR_INT_OPAQUE_WHITE) {
    return "VUID-VkSamplerCreateInfo-addressModeU-01078: invalid border color";
  }
  if (info.unnormalizedCoordinates) {
    if (info.minFilter != info.magFilter) {
      return "VUID-VkSamplerCreateInfo-unnormalizedCoordinates-01072: unnormalized coordinates "
             "need minFilter == magFilter";
    }
    if (info.mipmapMode != VK_SAMPLER_MIPMAP_MODE_NEAREST) {
      return "VUID-VkSamplerCreateInfo-unnormalizedCoordinates-01073: unnormalized coordinates "
             "need mipmapMode NEAREST";
    }
    if (info.minLod != 0.0f || info.maxLod != 0.0f) {
      return "VUID-VkSamplerCreateInfo-unnormalizedCoordinates-01074: unnormalized coordinates "
             "need minLod == maxLod == 0";
    }
    for (VkSamplerAddressMode m : {info.addressModeU, info.addressModeV}) {
      if (m != VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE && m != VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER) {
        return "VUID-VkSamplerCreateInfo-unnormalizedCoordinates-01075: unnormalized coordinates "
               "need CLAMP_TO_EDGE or CLAMP_TO_BORDER in U and V";
      }
    }
    if (info.compareEnable) {
      return "VUID-VkSamplerCreateInfo-unnormalizedCoordinates-01077: unnormalized coordinates "
             "cannot compare";
    }
  }
  return {};
}

graphics::SamplerState SamplerStateOf(const VkSamplerCreateInfo& info) {
  auto filter = [](VkFilter f) {
    return f == VK_FILTER_LINEAR ? graphics::Filter::kLinear : graphics::Filter::kNearest;
  };
  auto address = [](VkSamplerAddressMode m) {
    switch (m) {
      case VK_SAMPLER_ADDRESS_MODE_REPEAT: return graphics::AddressMode::kRepeat;
      case VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT: return graphics::AddressMode::kMirroredRepeat;
      case VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE: return graphics::AddressMode::kClampToEdge;
      case VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER: return graphics::AddressMode::kClampToBorder;
      case VK_SAMPLER_ADDRESS_MODE_MIRROR_CLAMP_TO_EDGE: return graphics::AddressMode::kMirrorClampToEdge;
      default: return graphics::AddressMode::kRepeat;  // a Vulkan enum; Validate refused others
    }
  };
  graphics::SamplerState s;
  s.mag_filter = filter(info.magFilter);
  s.min_filter = filter(info.minFilter);
  s.mipmap_mode = info.mipmapMode == VK_SAMPLER_MIPMAP_MODE_LINEAR ? graphics::MipmapMode::kLinear
                                                                    : graphics::MipmapMode::kNearest;
  s.address = {address(info.addressModeU), address(info.addressModeV), address(info.addressModeW)};
  s.mip_lod_bias = info.mipLodBias;
  s.min_lod = info.minLod;
  s.max_lod = info.maxLod;
  s.compare_enable = info.compareEnable == VK_TRUE;
  // VkCompareOp's values are graphics::CompareOp's order.
  s.compare_op = static_cast<graphics::CompareOp>(info.compareOp);
  switch (info.borderColor) {
    case VK_BORDER_COLOR_FLOAT_OPAQUE_BLACK:
    case VK_BORDER_COLOR_INT_OPAQUE_BLACK:
      s.border = graphics::BorderColor::kOpaqueBlack;
      break;
    case VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE:
    case VK_BORDER_COLOR_INT_OPAQUE_WHITE:
      s.border = graphics::BorderColor::kOpaqueWhite;
      break;
    default:
      s.border = graphics::BorderColor::kTransparentBlack;
      break;
  }
  s.unnormalized = info.unnormalizedCoordinates == VK_TRUE;
  return s;
}

static_assert(static_cast<int>(graphics::CompareOp::kAlways) == VK_COMPARE_OP_ALWAYS);
static_assert(static_cast<int>(graphics::CompareOp::kLessOrEqual) == VK_COMPARE_OP_LESS_OR_EQUAL);

Sampler::Sampler(const VkSamplerCreateInfo& info) : state_(info), texture_(SamplerStateOf(info)) {
  state_.pNext = nullptr;
}

VkResult vkCreateSampler(VkDevice device, const VkSamplerCreateInfo* pCreateInfo,
                         const VkAllocationCallbacks* pAllocator, VkSampler* pSampler) {
  *pSampler = VK_NULL_HANDLE;
  bool unsupported = false;
  if (std::string why = Sampler::Validate(*pCreateInfo, &unsupported); !why.empty()) {
    Report(FromHandle<Device>(device),
           unsupported ? MessageKind::kUnsupported : MessageKind::kInvalidUsage,
           "vkCreateSampler: " + why);
    return unsupported ? VK_ERROR_FEATURE_NOT_PRESENT : VK_ERROR_VALIDATION_FAILED_EXT;
  }
  return CreateObject<Sampler>(pAllocator, pSampler, *pCreateInfo);
}

void vkDestroySampler(VkDevice, VkSampler sampler, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Sampler>(sampler));
}

}  // namespace vksim::icd
