// Image, view and sampler objects through the loader: format queries answer from the format
// table, valid objects are created, and invalid or unsupported create parameters fail with a
// message naming the rule or the feature (the validation-layer run skips those: the layer
// reports them too). Transfers are tested on any driver by tests/e2e/image_transfers.cpp.
#include "loader_fixture.h"

namespace vksim::test {
namespace {

class ImageTest : public LoaderTest {
 protected:
  VkImageCreateInfo Info2D(VkFormat format, uint32_t size, uint32_t mips) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {size, size, 1};
    info.mipLevels = mips;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
    return info;
  }
  // Binds `image` to new memory (views need bound images); the memory lives until TearDown.
  void BindMemory(VkImage image) {
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = MemoryType(0);
    VkDeviceMemory memory;
    ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &memory), VK_SUCCESS);
    ASSERT_EQ(vkBindImageMemory(device_, image, memory, 0), VK_SUCCESS);
    memories_.push_back(memory);
  }
  void TearDown() override {
    for (VkDeviceMemory m : memories_) vkFreeMemory(device_, m, nullptr);
    LoaderTest::TearDown();
  }
  std::vector<VkDeviceMemory> memories_;
};

TEST_F(ImageTest, FormatPropertiesFollowTheTable) {
  VkFormatProperties props;
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_R8G8B8A8_SRGB, &props);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_DST_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT);  // no SPIR-V format
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
  EXPECT_EQ(props.bufferFeatures, VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT | VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT);
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_ASTC_8x5_SRGB_BLOCK, &props);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_TRANSFER_SRC_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_BLIT_DST_BIT);
  EXPECT_EQ(props.linearTilingFeatures, 0u);
  EXPECT_EQ(props.bufferFeatures, 0u);
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_R8G8B8A8_UINT, &props);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT);  // integer
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_D32_SFLOAT, &props);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);
  EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT);
  vkGetPhysicalDeviceFormatProperties(physical_, VK_FORMAT_R64_UINT, &props);
  EXPECT_FALSE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT);  // no Int64ImageEXT
  EXPECT_EQ(props.bufferFeatures, 0u);
  // Every BC1-BC7 format is decoded (graphics/bc_decoder.h, graphics/bptc_decoder.h), so
  // textureCompressionBC, which needs all of them, is advertised; every ASTC LDR format too.
  const VkFormatFeatureFlags compressed = VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_BLIT_SRC_BIT |
                                          VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT |
                                          VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;
  for (int f = VK_FORMAT_BC1_RGB_UNORM_BLOCK; f <= VK_FORMAT_BC7_SRGB_BLOCK; ++f) {
    vkGetPhysicalDeviceFormatProperties(physical_, static_cast<VkFormat>(f), &props);
    EXPECT_EQ(props.optimalTilingFeatures, compressed) << f;
    EXPECT_EQ(props.linearTilingFeatures, 0u) << f;
    EXPECT_EQ(props.bufferFeatures, 0u) << f;
  }
  VkPhysicalDeviceFeatures features;
  vkGetPhysicalDeviceFeatures(physical_, &features);
  EXPECT_TRUE(features.textureCompressionBC);
  EXPECT_TRUE(features.textureCompressionASTC_LDR);
  EXPECT_FALSE(features.textureCompressionETC2);
  VkImageFormatProperties limits;
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_R16G16_SFLOAT, VK_IMAGE_TYPE_3D,
                                                     VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                                     0, &limits),
            VK_SUCCESS);
  EXPECT_EQ(limits.maxArrayLayers, 1u);
  EXPECT_EQ(limits.sampleCounts, VK_SAMPLE_COUNT_1_BIT);
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_R8_UNORM, VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_SAMPLED_BIT, 0,
                                                     &limits),
            VK_SUCCESS);
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_R8G8B8_UNORM, VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL, VK_IMAGE_USAGE_STORAGE_BIT, 0,
                                                     &limits),
            VK_ERROR_FORMAT_NOT_SUPPORTED);
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_R8_UNORM, VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL,
                                                     VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT, 0, &limits),
            VK_SUCCESS);
  // Input attachments are read by fragment shaders (subpassLoad): any attachment format; one sample.
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_R8_UNORM, VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL,
                                                     VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT, 0, &limits),
            VK_SUCCESS);
  EXPECT_EQ(limits.sampleCounts, VK_SAMPLE_COUNT_1_BIT);
  EXPECT_EQ(vkGetPhysicalDeviceImageFormatProperties(physical_, VK_FORMAT_BC1_RGB_UNORM_BLOCK, VK_IMAGE_TYPE_2D,
                                                     VK_IMAGE_TILING_OPTIMAL,
                                                     VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT, 0, &limits),
            VK_ERROR_FORMAT_NOT_SUPPORTED);  // not an attachment format
}

// The spec's "Required Format Support" tables for what vksim advertises (sampling, storage,
// texel buffers, attachments, vertex input).
TEST_F(ImageTest, RequiredFormatFeaturesAreAdvertised) {
  for (VkFormat f : {VK_FORMAT_R8G8B8A8_UNORM, VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_SRGB,
                     VK_FORMAT_B8G8R8A8_SRGB, VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_A2B10G10R10_UNORM_PACK32,
                     VK_FORMAT_R5G6B5_UNORM_PACK16, VK_FORMAT_R32_SFLOAT, VK_FORMAT_R8_UNORM}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT) << f;
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BLEND_BIT) << f;
  }
  for (VkFormat f : {VK_FORMAT_D16_UNORM, VK_FORMAT_D32_SFLOAT}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) << f;
  }
  for (VkFormat f : {VK_FORMAT_R32G32B32A32_SFLOAT, VK_FORMAT_R32G32B32_SFLOAT, VK_FORMAT_R8G8B8A8_UNORM,
                     VK_FORMAT_R16G16_SNORM, VK_FORMAT_R32_UINT, VK_FORMAT_A2B10G10R10_UNORM_PACK32}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.bufferFeatures & VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT) << f;
  }
  const VkFormat storage_required[] = {
      VK_FORMAT_R8G8B8A8_UNORM,      VK_FORMAT_R8G8B8A8_SNORM,       VK_FORMAT_R8G8B8A8_UINT,
      VK_FORMAT_R8G8B8A8_SINT,       VK_FORMAT_R16G16B16A16_UINT,    VK_FORMAT_R16G16B16A16_SINT,
      VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_R32_UINT,             VK_FORMAT_R32_SINT,
      VK_FORMAT_R32_SFLOAT,          VK_FORMAT_R32G32_UINT,          VK_FORMAT_R32G32_SINT,
      VK_FORMAT_R32G32_SFLOAT,       VK_FORMAT_R32G32B32A32_UINT,    VK_FORMAT_R32G32B32A32_SINT,
      VK_FORMAT_R32G32B32A32_SFLOAT};
  for (VkFormat f : storage_required) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_BIT) << f;
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT) << f;
    EXPECT_TRUE(props.bufferFeatures & VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_BIT) << f;
    EXPECT_TRUE(props.bufferFeatures & VK_FORMAT_FEATURE_UNIFORM_TEXEL_BUFFER_BIT) << f;
  }
  for (VkFormat f : {VK_FORMAT_R32_UINT, VK_FORMAT_R32_SINT}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_STORAGE_IMAGE_ATOMIC_BIT) << f;
    EXPECT_TRUE(props.bufferFeatures & VK_FORMAT_FEATURE_STORAGE_TEXEL_BUFFER_ATOMIC_BIT) << f;
  }
  // Sampled with linear filtering: float color formats the spec lists.
  for (VkFormat f : {VK_FORMAT_R8_UNORM, VK_FORMAT_R8G8B8A8_SRGB, VK_FORMAT_B8G8R8A8_UNORM,
                     VK_FORMAT_R16G16B16A16_SFLOAT, VK_FORMAT_B10G11R11_UFLOAT_PACK32,
                     VK_FORMAT_E5B9G9R9_UFLOAT_PACK32, VK_FORMAT_R5G6B5_UNORM_PACK16}) {
    VkFormatProperties props;
    vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
    EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) << f;
  }
  VkPhysicalDeviceProperties device;
  vkGetPhysicalDeviceProperties(physical_, &device);
  if (std::string(device.deviceName).find("vksim") != std::string::npos) {
    // vksim also filters ASTC (decoded by astcenc) and depth linearly (not required).
    for (VkFormat f : {VK_FORMAT_ASTC_4x4_UNORM_BLOCK, VK_FORMAT_D16_UNORM}) {
      VkFormatProperties props;
      vkGetPhysicalDeviceFormatProperties(physical_, f, &props);
      EXPECT_TRUE(props.optimalTilingFeatures & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) << f;
    }
  }
  VkFormatProperties3 props3{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_3};
  VkFormatProperties2 props2{VK_STRUCTURE_TYPE_FORMAT_PROPERTIES_2, &props3};
  vkGetPhysicalDeviceFormatProperties2(physical_, VK_FORMAT_D32_SFLOAT, &props2);
  EXPECT_TRUE(props3.optimalTilingFeatures & VK_FORMAT_FEATURE_2_SAMPLED_IMAGE_DEPTH_COMPARISON_BIT);
}

TEST_F(ImageTest, LayoutsAndRequirementsCoverEverySubresource) {
  VkImageCreateInfo info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 4);
  info.tiling = VK_IMAGE_TILING_LINEAR;
  info.arrayLayers = 3;
  info.mipLevels = 1;
  info.extent = {7, 3, 1};
  VkImage image;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_SUCCESS);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image, &req);
  VkImageSubresource sub{VK_IMAGE_ASPECT_COLOR_BIT, 0, 2};
  VkSubresourceLayout layout;
  vkGetImageSubresourceLayout(device_, image, &sub, &layout);
  EXPECT_EQ(layout.rowPitch, 28u);
  EXPECT_EQ(layout.size, 84u);
  EXPECT_EQ(layout.offset, 2 * layout.arrayPitch);
  EXPECT_GE(req.size, layout.offset + layout.size);
  vkDestroyImage(device_, image, nullptr);
}

TEST_F(ImageTest, MutableFormatViewsNeedACompatibleClass) {
  VkImageCreateInfo info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 5);
  info.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT;
  info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImage image;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_SUCCESS);
  BindMemory(image);
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = VK_FORMAT_R32_UINT;  // same 32-bit class
  view_info.components = {VK_COMPONENT_SWIZZLE_B, VK_COMPONENT_SWIZZLE_G, VK_COMPONENT_SWIZZLE_R,
                          VK_COMPONENT_SWIZZLE_ONE};
  view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 1, VK_REMAINING_MIP_LEVELS, 0, 1};
  VkImageView view;
  ASSERT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_SUCCESS);
  vkDestroyImageView(device_, view, nullptr);
  if (ValidationRequested()) {
    vkDestroyImage(device_, image, nullptr);
    return;  // the layer reports the invalid views below itself
  }
  view_info.format = VK_FORMAT_R16_UINT;  // 16-bit class
  EXPECT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "VUID-VkImageViewCreateInfo-image-01761"));
  view_info.format = VK_FORMAT_R8G8B8A8_UNORM;
  view_info.subresourceRange.baseMipLevel = 5;
  EXPECT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "baseMipLevel-01486"));
  vkDestroyImage(device_, image, nullptr);
}

// Views for shaders: a sampled view needs a format that can be sampled, a storage view one that
// can be stored (checked against the view's format, which MUTABLE_FORMAT may change).
TEST_F(ImageTest, ShaderViewsNeedTheirFormatFeatures) {
  VkImageCreateInfo info = Info2D(VK_FORMAT_R32_UINT, 8, 1);
  info.flags = VK_IMAGE_CREATE_MUTABLE_FORMAT_BIT | VK_IMAGE_CREATE_EXTENDED_USAGE_BIT;
  info.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_STORAGE_BIT;
  VkImage image;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_SUCCESS);
  BindMemory(image);
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = VK_FORMAT_R32_UINT;
  view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkImageView view;
  ASSERT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_SUCCESS);
  vkDestroyImageView(device_, view, nullptr);
  // B8G8R8A8_SRGB can be sampled, not stored: a sampled-only view of it is fine.
  VkImageViewUsageCreateInfo usage{VK_STRUCTURE_TYPE_IMAGE_VIEW_USAGE_CREATE_INFO};
  usage.usage = VK_IMAGE_USAGE_SAMPLED_BIT;
  view_info.pNext = &usage;
  view_info.format = VK_FORMAT_B8G8R8A8_SRGB;
  ASSERT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_SUCCESS);
  vkDestroyImageView(device_, view, nullptr);
  if (!ValidationRequested()) {  // the layer reports these itself
    view_info.pNext = nullptr;
    EXPECT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_ERROR_VALIDATION_FAILED_EXT);
    EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "VUID-VkImageViewCreateInfo-usage-02275"));
  }
  vkDestroyImage(device_, image, nullptr);
}

// A CUBE_ARRAY view needs imageCubeArray enabled (VUID-VkImageViewCreateInfo-viewType-01004);
// this fixture's device does not enable it. CUBE views of the same image are fine.
TEST_F(ImageTest, CubeArrayViewsNeedTheImageCubeArrayFeature) {
  if (ValidationRequested()) GTEST_SKIP() << "the validation layer reports this itself";
  VkImageCreateInfo info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 8, 1);
  info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;
  info.arrayLayers = 12;
  info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;
  VkImage image;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_SUCCESS);
  BindMemory(image);
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_CUBE;
  view_info.format = VK_FORMAT_R8G8B8A8_UNORM;
  view_info.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 6};
  VkImageView view;
  ASSERT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_SUCCESS);
  vkDestroyImageView(device_, view, nullptr);
  view_info.viewType = VK_IMAGE_VIEW_TYPE_CUBE_ARRAY;
  view_info.subresourceRange.layerCount = 12;
  EXPECT_EQ(vkCreateImageView(device_, &view_info, nullptr, &view), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "VUID-VkImageViewCreateInfo-viewType-01004"));
  vkDestroyImage(device_, image, nullptr);
}

TEST_F(ImageTest, InvalidImagesAreRefusedByRule) {
  if (ValidationRequested()) GTEST_SKIP() << "the validation layer reports these itself";
  VkImage image;
  VkImageCreateInfo info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 6);  // at most 5 levels
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "VUID-VkImageCreateInfo-mipLevels-00958"));
  info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 1);
  info.flags = VK_IMAGE_CREATE_CUBE_COMPATIBLE_BIT;  // needs 6 layers
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "imageType-00954"));
  info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 1);
  info.usage = VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  info.samples = VK_SAMPLE_COUNT_4_BIT;  // input attachments have one sample (no subpassInputMS)
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "samples of VK_FORMAT_R8G8B8A8_UNORM with this usage"));
  info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 16, 1);
  info.samples = VK_SAMPLE_COUNT_4_BIT;
  info.usage |= VK_IMAGE_USAGE_SAMPLED_BIT;  // shaders do not read multisampled images
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "multisampled images are attachments"));
  info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT;
  info.samples = VK_SAMPLE_COUNT_8_BIT;
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_FEATURE_NOT_PRESENT);
  info.samples = VK_SAMPLE_COUNT_4_BIT;
  info.mipLevels = 2;
  EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "VUID-VkImageCreateInfo-samples-02257"));
}

TEST_F(ImageTest, SamplersValidateEveryParameter) {
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = VK_FILTER_LINEAR;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_LINEAR;
  info.addressModeU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  info.addressModeV = VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_BORDER;
  info.mipLodBias = 1.5f;
  info.maxLod = VK_LOD_CLAMP_NONE;
  info.compareEnable = VK_TRUE;
  info.compareOp = VK_COMPARE_OP_LESS_OR_EQUAL;
  info.borderColor = VK_BORDER_COLOR_FLOAT_OPAQUE_WHITE;
  VkSampler sampler;
  ASSERT_EQ(vkCreateSampler(device_, &info, nullptr, &sampler), VK_SUCCESS);
  vkDestroySampler(device_, sampler, nullptr);
  if (ValidationRequested()) return;
  VkSamplerCreateInfo bad = info;
  bad.anisotropyEnable = VK_TRUE;
  bad.maxAnisotropy = 4;
  EXPECT_EQ(vkCreateSampler(device_, &bad, nullptr, &sampler), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "samplerAnisotropy"));
  bad = info;
  bad.minLod = 3;
  bad.maxLod = 2;
  EXPECT_EQ(vkCreateSampler(device_, &bad, nullptr, &sampler), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "maxLod-01973"));
  bad = info;
  bad.unnormalizedCoordinates = VK_TRUE;  // with LINEAR mipmaps, REPEAT and compare: invalid
  EXPECT_EQ(vkCreateSampler(device_, &bad, nullptr, &sampler), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "unnormalizedCoordinates-01073"));
  bad = info;
  bad.mipLodBias = 100;
  EXPECT_EQ(vkCreateSampler(device_, &bad, nullptr, &sampler), VK_ERROR_VALIDATION_FAILED_EXT);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "mipLodBias-01069"));
}

TEST_F(ImageTest, BadCopyRegionsAreDroppedNotExecuted) {
  if (ValidationRequested()) GTEST_SKIP() << "the validation layer reports these itself";
  VkImageCreateInfo info = Info2D(VK_FORMAT_R8G8B8A8_UNORM, 4, 1);
  VkImage image;
  ASSERT_EQ(vkCreateImage(device_, &info, nullptr, &image), VK_SUCCESS);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = MemoryType(0);
  VkDeviceMemory memory;
  ASSERT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &memory), VK_SUCCESS);
  ASSERT_EQ(vkBindImageMemory(device_, image, memory, 0), VK_SUCCESS);
  Buffer buffer = MakeBuffer(32);
  VkCommandBuffer cb = BeginCommands();
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageOffset = {2, 0, 0};
  region.imageExtent = {4, 4, 1};  // reaches past the 4x4 image
  vkCmdCopyBufferToImage(cb, buffer.buffer, image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
  region.imageOffset = {0, 0, 0};  // fits the image, but 32 bytes hold only 8 of its 16 texels
  vkCmdCopyImageToBuffer(cb, image, VK_IMAGE_LAYOUT_GENERAL, buffer.buffer, 1, &region);
  ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
  SubmitAndWait(cb);
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "region 0 dropped: VUID-VkBufferImageCopy-imageOffset"));
  EXPECT_TRUE(DriverSaid("vksim-invalid-usage", "pRegions-00171"));
  vkDestroyImage(device_, image, nullptr);
  vkFreeMemory(device_, memory, nullptr);
}

// VK_EXT_image_robustness is core in 1.3 (robustImageAccess); vksim lists the extension too,
// with its feature structure, and a device can be created with both enabled.
TEST_F(ImageTest, ImageRobustnessExtensionIsListedWithItsFeature) {
  uint32_t count = 0;
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, nullptr);
  std::vector<VkExtensionProperties> extensions(count);
  vkEnumerateDeviceExtensionProperties(physical_, nullptr, &count, extensions.data());
  EXPECT_TRUE(std::any_of(extensions.begin(), extensions.end(), [](const VkExtensionProperties& e) {
    return std::strcmp(e.extensionName, VK_EXT_IMAGE_ROBUSTNESS_EXTENSION_NAME) == 0;
  }));
  VkPhysicalDeviceImageRobustnessFeatures robustness{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_IMAGE_ROBUSTNESS_FEATURES};
  VkPhysicalDeviceFeatures2 features{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
  features.pNext = &robustness;
  vkGetPhysicalDeviceFeatures2(physical_, &features);
  EXPECT_TRUE(robustness.robustImageAccess);
  const float priority = 1;
  VkDeviceQueueCreateInfo queue{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue.queueCount = 1;
  queue.pQueuePriorities = &priority;
  const char* name = VK_EXT_IMAGE_ROBUSTNESS_EXTENSION_NAME;
  VkDeviceCreateInfo info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  info.pNext = &robustness;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queue;
  info.enabledExtensionCount = 1;
  info.ppEnabledExtensionNames = &name;
  VkDevice device = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateDevice(physical_, &info, nullptr, &device), VK_SUCCESS);
  vkDestroyDevice(device, nullptr);
}

}  // namespace
}  // namespace vksim::test
