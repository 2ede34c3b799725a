// The VkFormat <-> graphics::FormatId table (vulkan/format_map.h): every core VkFormat that has
// features maps to a graphics format and back; every graphics format has a VkFormat; and the
// traits graphics/ carries (generated from vk.xml) agree with the Vulkan headers' own
// vulkan_format_traits.hpp, so neither list can drift from the registry unnoticed.
#include <gtest/gtest.h>

#include <cctype>
#include <string>
#include <string_view>

#include <vulkan/vulkan_format_traits.hpp>

#include "vulkan/format_map.h"
#include "vulkan/format_properties.h"

namespace vksim::icd {
namespace {

using graphics::FormatInfo;

char ComponentLetter(graphics::Component c) {
  switch (c) {
    case graphics::Component::kR: return 'R';
    case graphics::Component::kG: return 'G';
    case graphics::Component::kB: return 'B';
    case graphics::Component::kA: return 'A';
    case graphics::Component::kDepth: return 'D';
    case graphics::Component::kStencil: return 'S';
  }
  return '?';
}

std::string_view NumericName(graphics::NumericFormat n) {
  switch (n) {
    case graphics::NumericFormat::kUnorm: return "UNORM";
    case graphics::NumericFormat::kSnorm: return "SNORM";
    case graphics::NumericFormat::kUscaled: return "USCALED";
    case graphics::NumericFormat::kSscaled: return "SSCALED";
    case graphics::NumericFormat::kUint: return "UINT";
    case graphics::NumericFormat::kSint: return "SINT";
    case graphics::NumericFormat::kUfloat: return "UFLOAT";
    case graphics::NumericFormat::kSfloat: return "SFLOAT";
    case graphics::NumericFormat::kSrgb: return "SRGB";
  }
  return "?";
}

// Vulkan-Hpp's spelling of a registry name ("R4G4_UNORM_PACK8" -> "R4G4UnormPack8"): words run
// together, and within a word a letter that follows a letter is lower case.
std::string HppName(std::string_view registry_name) {
  std::string out;
  bool after_letter = false;
  for (char c : registry_name) {
    if (c == '_') {
      after_letter = false;
      continue;
    }
    out += after_letter ? static_cast<char>(std::tolower(static_cast<unsigned char>(c))) : c;
    after_letter = std::isalpha(static_cast<unsigned char>(c)) != 0;
  }
  return out;
}

TEST(FormatMap, EveryVkFormatWithFeaturesMapsAndRoundTrips) {
  size_t mapped = 0;
  for (int value = VK_FORMAT_UNDEFINED; value <= VK_FORMAT_ASTC_12x12_SRGB_BLOCK; ++value) {
    const auto format = static_cast<VkFormat>(value);
    const FormatInfo* info = FormatOf(format);
    const bool has_features = info != nullptr && (ImageFormatFeatures(*info, VK_IMAGE_TILING_OPTIMAL) |
                                                  ImageFormatFeatures(*info, VK_IMAGE_TILING_LINEAR)) != 0;
    if (info == nullptr) continue;
    ++mapped;
    EXPECT_TRUE(has_features) << FormatName(*info) << " is mapped but has no features";
    EXPECT_EQ(VkFormatOf(info->id), format) << FormatName(*info);
    EXPECT_EQ(FormatName(*info), std::string("VK_FORMAT_") + info->name);
    EXPECT_EQ(HppName(info->name), vk::to_string(static_cast<vk::Format>(format))) << value;
  }
  EXPECT_EQ(mapped, graphics::kFormatCount);
  for (const FormatInfo& info : graphics::SupportedFormats()) {
    EXPECT_EQ(FormatOf(VkFormatOf(info.id)), &info) << info.name;
  }
  // Not supported: ETC2/EAC, multi-planar, D16_UNORM_S8_UINT, extensions.
  for (VkFormat f : {VK_FORMAT_UNDEFINED, VK_FORMAT_ETC2_R8G8B8_UNORM_BLOCK, VK_FORMAT_EAC_R11_UNORM_BLOCK, VK_FORMAT_G8_B8R8_2PLANE_420_UNORM,
                     VK_FORMAT_D16_UNORM_S8_UINT, VK_FORMAT_A4R4G4B4_UNORM_PACK16}) {
    EXPECT_EQ(FormatOf(f), nullptr) << f;
  }
  EXPECT_EQ(FormatName(VK_FORMAT_ETC2_R8G8B8_UNORM_BLOCK), "VkFormat 147");
  EXPECT_NE(FormatOf(VK_FORMAT_BC1_RGB_UNORM_BLOCK), nullptr);
  EXPECT_NE(FormatOf(VK_FORMAT_BC6H_SFLOAT_BLOCK), nullptr);
  EXPECT_NE(FormatOf(VK_FORMAT_BC7_SRGB_BLOCK), nullptr);
}

TEST(FormatMap, GraphicsTraitsAgreeWithTheVulkanHeaders) {
  for (const FormatInfo& info : graphics::SupportedFormats()) {
    const auto vf = static_cast<vk::Format>(VkFormatOf(info.id));
    SCOPED_TRACE(info.name);
    EXPECT_STREQ(info.compatibility, vk::compatibilityClass(vf));
    // D32_SFLOAT_S8_UINT is stored in 8 bytes (graphics/format.h), the registry says 5.
    if (info.id != graphics::FormatId::kD32_SFLOAT_S8_UINT) {
      EXPECT_EQ(info.texel_bytes, vk::blockSize(vf));
    }
    EXPECT_EQ(info.block_width, vk::blockExtent(vf)[0]);
    EXPECT_EQ(info.block_height, vk::blockExtent(vf)[1]);
    EXPECT_EQ(info.packed, vk::packed(vf) != 0);
    EXPECT_EQ(info.compressed(), vk::isCompressed(vf));
    EXPECT_EQ(info.channel_count, vk::componentCount(vf));
    // E5B9G9R9 lists its channels in storage order (R first); sRGB alpha is linear UNORM.
    if (info.encoding == graphics::Encoding::kSharedExponent) continue;
    for (uint8_t i = 0; i < info.channel_count; ++i) {
      const graphics::Channel& ch = info.channels[i];
      EXPECT_EQ(ComponentLetter(ch.component), vk::componentName(vf, i)[0]) << int{i};
      // The same registry gives B10G11R11's R 10 bits instead of 11 (generate_format_traits.py).
      const bool short_red = info.id == graphics::FormatId::kB10G11R11_UFLOAT_PACK32 && i == 2;
      EXPECT_EQ(ch.bit_width, short_red ? 11 : vk::componentBits(vf, i)) << int{i};
      std::string_view expected = vk::componentNumericFormat(vf, i);
      // Debian 12's registry calls BC4/BC5_SNORM's components SRGB (generate_format_traits.py).
      if (std::string_view(info.name).ends_with("_SNORM_BLOCK") && expected == "SRGB") expected = "SNORM";
      const bool srgb_alpha = expected == "SRGB" && ch.component == graphics::Component::kA;
      EXPECT_EQ(NumericName(ch.numeric), srgb_alpha ? "UNORM" : expected) << int{i};
    }
  }
}

}  // namespace
}  // namespace vksim::icd
