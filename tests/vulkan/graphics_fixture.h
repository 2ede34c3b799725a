// The fixture of the graphics tests through the loader (graphics_test.cpp,
// graphics_state_test.cpp): a 64x64 RGBA8 color image, the graphics_color shaders, pipelines
// built from PipelineOptions, render passes, framebuffers, vertex buffers of axis-aligned
// rectangles on whole pixels, readback, and an exact expected image built from rectangles.
#pragma once

#include <algorithm>
#include <bit>
#include <cmath>
#include <array>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <string>
#include <vector>

#include "loader_fixture.h"

namespace vksim::test {

inline constexpr uint32_t kWidth = 64, kHeight = 64;

struct Vertex {
  float x, y, z;
  float r, g, b, a;
};

// Clip-space coordinate of pixel boundary p of an extent of n pixels.
inline float Ndc(float p, uint32_t n) { return 2.0f * p / static_cast<float>(n) - 1.0f; }

// The four corners of the pixel rectangle [x0, x1) x [y0, y1) as a triangle strip.
inline std::array<Vertex, 4> Rect(float x0, float y0, float x1, float y1, float z, std::array<float, 4> c) {
  auto v = [&](float x, float y) { return Vertex{Ndc(x, kWidth), Ndc(y, kHeight), z, c[0], c[1], c[2], c[3]}; };
  return {v(x0, y0), v(x1, y0), v(x0, y1), v(x1, y1)};
}

// RGBA8 of a color with components in {0, 0.25, 0.5, 0.75, 1}... as the attachment stores it.
inline uint32_t Rgba8(std::array<float, 4> c) {
  uint32_t out = 0;
  for (int i = 0; i < 4; ++i) out |= static_cast<uint32_t>(c[i] * 255.0f + 0.5f) << (8 * i);
  return out;
}

struct Image {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
};

struct PipelineOptions {
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP;
  bool primitive_restart = false;
  bool depth = false;
  VkCompareOp depth_compare = VK_COMPARE_OP_LESS;
  VkCullModeFlags cull = VK_CULL_MODE_NONE;
  bool additive_blend = false;
  std::vector<VkDynamicState> dynamic;
  VkPolygonMode polygon_mode = VK_POLYGON_MODE_FILL;
  bool stencil = false;
  uint32_t color_attachments = 1;
  VkRenderPass render_pass = VK_NULL_HANDLE;  // VK_NULL_HANDLE: dynamic rendering
  uint32_t subpass = 0;
  VkShaderModule vertex = VK_NULL_HANDLE;     // VK_NULL_HANDLE: graphics_color.vert
  VkShaderModule fragment = VK_NULL_HANDLE;   // VK_NULL_HANDLE: graphics_color.frag
  VkPipelineLayout layout = VK_NULL_HANDLE;   // VK_NULL_HANDLE: push constants only
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;  // dynamic rendering's depth/stencil format
  VkFormat color_format = VK_FORMAT_R8G8B8A8_UNORM;  // dynamic rendering's color format
  // Last changes to the fixed-function states before the pipeline is created.
  std::function<void(VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo&,
                     VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo&)>
      edit;
};

class Graphics : public LoaderTest {
 protected:
  void RequestExtensions(std::vector<const char*>&, VkPhysicalDeviceVulkan13Features& f13, void**) override {
    f13.dynamicRendering = VK_TRUE;
  }
  void RequestFeatures(VkPhysicalDeviceFeatures& f, VkPhysicalDeviceVulkan12Features& f12) override {
    f.multiDrawIndirect = VK_TRUE;
    f.drawIndirectFirstInstance = VK_TRUE;
    f12.imagelessFramebuffer = VK_TRUE;
    // Optional features the graphics state tests use, where the driver has them (on vksim each
    // test asserts the features it needs are offered).
    vkGetPhysicalDeviceFeatures(physical_, &offered_);
    for (VkBool32 VkPhysicalDeviceFeatures::*feature :
         {&VkPhysicalDeviceFeatures::fragmentStoresAndAtomics, &VkPhysicalDeviceFeatures::depthBounds,
          &VkPhysicalDeviceFeatures::depthBiasClamp, &VkPhysicalDeviceFeatures::depthClamp,
          &VkPhysicalDeviceFeatures::fillModeNonSolid, &VkPhysicalDeviceFeatures::wideLines,
          &VkPhysicalDeviceFeatures::largePoints, &VkPhysicalDeviceFeatures::logicOp, &VkPhysicalDeviceFeatures::dualSrcBlend,
          &VkPhysicalDeviceFeatures::sampleRateShading, &VkPhysicalDeviceFeatures::alphaToOne}) {
      f.*feature = offered_.*feature;
    }
  }

  VkPhysicalDeviceFeatures offered_{};

  void SetUp() override {
    LoaderTest::SetUp();
    if (HasFatalFailure()) return;
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 8};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    ASSERT_EQ(vkCreatePipelineLayout(device_, &layout, nullptr, &layout_), VK_SUCCESS);
    for (auto [name, module] : {std::pair{"graphics_color.vert", &vs_}, std::pair{"graphics_color.frag", &fs_}}) {
      const std::vector<uint32_t> words = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/" + name + ".spv");
      VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
      info.codeSize = words.size() * 4;
      info.pCode = words.data();
      ASSERT_EQ(vkCreateShaderModule(device_, &info, nullptr, module), VK_SUCCESS);
    }
    color_ = MakeImage(VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                       VK_IMAGE_ASPECT_COLOR_BIT);
    readback_ = MakeBuffer(kWidth * kHeight * 4);
  }

  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device_);
      for (VkPipeline p : pipelines_) vkDestroyPipeline(device_, p, nullptr);
      for (VkFramebuffer f : framebuffers_) vkDestroyFramebuffer(device_, f, nullptr);
      for (VkRenderPass r : render_passes_) vkDestroyRenderPass(device_, r, nullptr);
      for (const Image& i : images_) {
        vkDestroyImageView(device_, i.view, nullptr);
        vkDestroyImage(device_, i.image, nullptr);
        vkFreeMemory(device_, i.memory, nullptr);
      }
      vkDestroyShaderModule(device_, vs_, nullptr);
      vkDestroyShaderModule(device_, fs_, nullptr);
      vkDestroyPipelineLayout(device_, layout_, nullptr);
    }
    LoaderTest::TearDown();
  }

  bool OnVksim() const {
    const char* other = std::getenv("VKSIM_TEST_DRIVER");
    return other == nullptr || *other == '\0';
  }

  Image MakeImage(VkFormat format, VkImageUsageFlags usage, VkImageAspectFlags aspect,
                  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT) {
    Image image;
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = format;
    info.extent = {kWidth, kHeight, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = samples;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usage;
    EXPECT_EQ(vkCreateImage(device_, &info, nullptr, &image.image), VK_SUCCESS);
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device_, image.image, &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    for (uint32_t i = 0; i < memory_properties_.memoryTypeCount; ++i) {
      if (req.memoryTypeBits & (1u << i)) {
        alloc.memoryTypeIndex = i;
        break;
      }
    }
    EXPECT_EQ(vkAllocateMemory(device_, &alloc, nullptr, &image.memory), VK_SUCCESS);
    EXPECT_EQ(vkBindImageMemory(device_, image.image, image.memory, 0), VK_SUCCESS);
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = image.image;
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = format;
    view.subresourceRange = {aspect, 0, 1, 0, 1};
    EXPECT_EQ(vkCreateImageView(device_, &view, nullptr, &image.view), VK_SUCCESS);
    images_.push_back(image);
    return image;
  }

  // A render pass whose subpass i writes color attachment i (all cleared, kept for a copy), with
  // a depth attachment (cleared) used by every subpass when `depth`.
  VkRenderPass MakeRenderPass(uint32_t subpasses, bool depth) {
    std::vector<VkAttachmentDescription> attachments;
    for (uint32_t i = 0; i < subpasses; ++i) {
      VkAttachmentDescription a{};
      a.format = VK_FORMAT_R8G8B8A8_UNORM;
      a.samples = VK_SAMPLE_COUNT_1_BIT;
      a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
      a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
      a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      a.finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
      attachments.push_back(a);
    }
    if (depth) {
      VkAttachmentDescription d = attachments[0];
      d.format = VK_FORMAT_D32_SFLOAT;
      d.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      d.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
      attachments.push_back(d);
    }
    std::vector<VkAttachmentReference> color_refs;
    for (uint32_t i = 0; i < subpasses; ++i) color_refs.push_back({i, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL});
    VkAttachmentReference depth_ref{subpasses, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    std::vector<VkSubpassDescription> descriptions(subpasses);
    for (uint32_t i = 0; i < subpasses; ++i) {
      descriptions[i].pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
      descriptions[i].colorAttachmentCount = 1;
      descriptions[i].pColorAttachments = &color_refs[i];
      if (depth) descriptions[i].pDepthStencilAttachment = &depth_ref;
    }
    std::vector<VkSubpassDependency> dependencies;
    for (uint32_t i = 0; i < subpasses; ++i) {
      VkSubpassDependency d{};
      d.srcSubpass = i;
      d.dstSubpass = i + 1 < subpasses ? i + 1 : VK_SUBPASS_EXTERNAL;
      d.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
      d.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
      d.dstStageMask = i + 1 < subpasses ? VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT : VK_PIPELINE_STAGE_TRANSFER_BIT;
      d.dstAccessMask = i + 1 < subpasses ? VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT : VK_ACCESS_TRANSFER_READ_BIT;
      dependencies.push_back(d);
    }
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = static_cast<uint32_t>(attachments.size());
    info.pAttachments = attachments.data();
    info.subpassCount = subpasses;
    info.pSubpasses = descriptions.data();
    info.dependencyCount = static_cast<uint32_t>(dependencies.size());
    info.pDependencies = dependencies.data();
    VkRenderPass pass = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateRenderPass(device_, &info, nullptr, &pass), VK_SUCCESS);
    render_passes_.push_back(pass);
    return pass;
  }

  VkFramebuffer MakeFramebuffer(VkRenderPass pass, const std::vector<VkImageView>& views) {
    VkFramebufferCreateInfo info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    info.renderPass = pass;
    info.attachmentCount = static_cast<uint32_t>(views.size());
    info.pAttachments = views.data();
    info.width = kWidth;
    info.height = kHeight;
    info.layers = 1;
    VkFramebuffer framebuffer = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateFramebuffer(device_, &info, nullptr, &framebuffer), VK_SUCCESS);
    framebuffers_.push_back(framebuffer);
    return framebuffer;
  }

  VkResult TryPipeline(const PipelineOptions& o, VkPipeline* out) {
    VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                                 {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
    stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
    stages[0].module = o.vertex != VK_NULL_HANDLE ? o.vertex : vs_;
    stages[0].pName = "main";
    stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
    stages[1].module = o.fragment != VK_NULL_HANDLE ? o.fragment : fs_;
    stages[1].pName = "main";
    VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
    VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                       {1, 0, VK_FORMAT_R32G32B32A32_SFLOAT, 12}};
    VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
    vertex_input.vertexBindingDescriptionCount = 1;
    vertex_input.pVertexBindingDescriptions = &binding;
    vertex_input.vertexAttributeDescriptionCount = 2;
    vertex_input.pVertexAttributeDescriptions = attributes;
    VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
    assembly.topology = o.topology;
    assembly.primitiveRestartEnable = o.primitive_restart ? VK_TRUE : VK_FALSE;
    VkViewport viewport{0, 0, kWidth, kHeight, 0, 1};
    VkRect2D scissor{{0, 0}, {kWidth, kHeight}};
    VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
    viewport_state.viewportCount = 1;
    viewport_state.pViewports = &viewport;
    viewport_state.scissorCount = 1;
    viewport_state.pScissors = &scissor;
    VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
    raster.polygonMode = o.polygon_mode;
    raster.cullMode = o.cull;
    raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
    raster.lineWidth = 1;
    VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
    multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
    VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
    depth.depthTestEnable = o.depth ? VK_TRUE : VK_FALSE;
    depth.depthWriteEnable = o.depth ? VK_TRUE : VK_FALSE;
    depth.depthCompareOp = o.depth_compare;
    depth.stencilTestEnable = o.stencil ? VK_TRUE : VK_FALSE;
    depth.maxDepthBounds = 1;
    std::vector<VkPipelineColorBlendAttachmentState> blend_attachments(o.color_attachments);
    for (auto& b : blend_attachments) {
      b = {};
      b.colorWriteMask = 0xf;
      if (o.additive_blend) {
        b.blendEnable = VK_TRUE;
        b.srcColorBlendFactor = b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        b.srcAlphaBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
      }
    }
    VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
    blend.attachmentCount = o.color_attachments;
    blend.pAttachments = blend_attachments.data();
    VkPipelineDynamicStateCreateInfo dynamic{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
    dynamic.dynamicStateCount = static_cast<uint32_t>(o.dynamic.size());
    dynamic.pDynamicStates = o.dynamic.data();
    const VkFormat color_format = o.color_format;
    VkPipelineRenderingCreateInfo rendering{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
    rendering.colorAttachmentCount = 1;
    rendering.pColorAttachmentFormats = &color_format;
    rendering.depthAttachmentFormat = o.depth ? o.depth_format : VK_FORMAT_UNDEFINED;
    if (o.stencil) rendering.stencilAttachmentFormat = o.depth_format;
    if (o.edit) o.edit(raster, depth, multisample, blend);
    VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
    info.pNext = o.render_pass == VK_NULL_HANDLE ? &rendering : nullptr;
    info.stageCount = 2;
    info.pStages = stages;
    info.pVertexInputState = &vertex_input;
    info.pInputAssemblyState = &assembly;
    info.pViewportState = &viewport_state;
    info.pRasterizationState = &raster;
    info.pMultisampleState = &multisample;
    info.pDepthStencilState = &depth;
    info.pColorBlendState = &blend;
    info.pDynamicState = &dynamic;
    info.layout = o.layout != VK_NULL_HANDLE ? o.layout : layout_;
    info.renderPass = o.render_pass;
    info.subpass = o.subpass;
    const VkResult result = vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &info, nullptr, out);
    if (result == VK_SUCCESS) pipelines_.push_back(*out);
    return result;
  }

  VkPipeline MakePipeline(const PipelineOptions& o) {
    VkPipeline pipeline = VK_NULL_HANDLE;
    EXPECT_EQ(TryPipeline(o, &pipeline), VK_SUCCESS);
    return pipeline;
  }

  template <size_t N>
  Buffer VertexBuffer(const std::vector<std::array<Vertex, N>>& groups) {
    Buffer b = MakeBuffer(sizeof(Vertex) * N * groups.size(), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT);
    std::memcpy(b.mapped, groups.data(), b.size);
    return b;
  }

  // Clears every color attachment to 0 and, with `depth`, the last attachment to depth 1.
  void BeginPass(VkCommandBuffer cb, VkRenderPass pass, VkFramebuffer framebuffer, uint32_t clears,
                 bool depth = false, const void* next = nullptr,
                 VkSubpassContents contents = VK_SUBPASS_CONTENTS_INLINE) {
    std::vector<VkClearValue> values(clears);
    for (auto& v : values) v.color = {{0, 0, 0, 0}};
    if (depth) values.back().depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.pNext = next;
    begin.renderPass = pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {kWidth, kHeight}};
    begin.clearValueCount = clears;
    begin.pClearValues = values.data();
    vkCmdBeginRenderPass(cb, &begin, contents);
  }

  void Push(VkCommandBuffer cb, float step_x, float step_y) {
    const float step[2] = {step_x, step_y};
    vkCmdPushConstants(cb, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(step), step);
  }

  // Copies `image` (in TRANSFER_SRC_OPTIMAL) into the readback buffer, submits `cb` and returns
  // the pixels.
  std::vector<uint32_t> Finish(VkCommandBuffer cb, const Image& image) {
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {kWidth, kHeight, 1};
    vkCmdCopyImageToBuffer(cb, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, readback_.buffer, 1, &region);
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0,
                         nullptr, 0, nullptr);
    EXPECT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
    SubmitAndWait(cb);
    std::vector<uint32_t> pixels(kWidth * kHeight);
    std::memcpy(pixels.data(), readback_.mapped, pixels.size() * 4);
    return pixels;
  }

  // Moves the color image from COLOR_ATTACHMENT_OPTIMAL (after dynamic rendering) to
  // TRANSFER_SRC_OPTIMAL.
  void ToTransferSource(VkCommandBuffer cb, const Image& image) {
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image.image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0,
                         nullptr, 0, nullptr, 1, &barrier);
  }

  void ToColorAttachment(VkCommandBuffer cb, const Image& image) {
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    barrier.newLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image.image;
    barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, 0,
                         0, nullptr, 0, nullptr, 1, &barrier);
  }

  // The expected image: `background` everywhere, then each rectangle's color, in order.
  struct ExpectedRect {
    int x0, y0, x1, y1;
    uint32_t rgba;
  };
  static void ExpectImage(const std::vector<uint32_t>& pixels, uint32_t background,
                          const std::vector<ExpectedRect>& rects) {
    std::vector<uint32_t> expected(kWidth * kHeight, background);
    for (const ExpectedRect& r : rects) {
      for (int y = std::max(r.y0, 0); y < std::min(r.y1, int(kHeight)); ++y) {
        for (int x = std::max(r.x0, 0); x < std::min(r.x1, int(kWidth)); ++x) expected[y * kWidth + x] = r.rgba;
      }
    }
    int wrong = 0;
    for (uint32_t i = 0; i < expected.size() && wrong < 5; ++i) {
      if (pixels[i] != expected[i]) {
        ADD_FAILURE() << "pixel (" << i % kWidth << ", " << i / kWidth << ") is " << std::hex << pixels[i]
                      << ", expected " << expected[i];
        ++wrong;
      }
    }
  }

  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkShaderModule vs_ = VK_NULL_HANDLE, fs_ = VK_NULL_HANDLE;
  Image color_;
  Buffer readback_;
  std::vector<VkPipeline> pipelines_;
  std::vector<VkFramebuffer> framebuffers_;
  std::vector<VkRenderPass> render_passes_;
  std::vector<Image> images_;
};

inline constexpr std::array<float, 4> kRed{1, 0, 0, 1}, kGreen{0, 1, 0, 1}, kBlue{0, 0, 1, 1}, kWhite{1, 1, 1, 1};

// The graphics state tests' fixture: extra shader modules, a storage-buffer counter set, a
// fragment-invocation query, depth/stencil passes with readback of both aspects, layout
// transitions.
class GraphicsState : public Graphics {
 protected:
  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device_);
      for (VkShaderModule m : modules_) vkDestroyShaderModule(device_, m, nullptr);
      if (counter_pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, counter_pool_, nullptr);
      if (counter_layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(device_, counter_layout_, nullptr);
      if (counter_set_layout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device_, counter_set_layout_, nullptr);
      if (queries_ != VK_NULL_HANDLE) vkDestroyQueryPool(device_, queries_, nullptr);
    }
    Graphics::TearDown();
  }

  VkShaderModule Module(const std::string& name) {
    const std::vector<uint32_t> words = ReadSpirv(std::string(VKSIM_TEST_SHADER_DIR) + "/" + name + ".spv");
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * 4;
    info.pCode = words.data();
    VkShaderModule module = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateShaderModule(device_, &info, nullptr, &module), VK_SUCCESS);
    modules_.push_back(module);
    return module;
  }

  // A pipeline layout with the fixture's push constants and set 0 = one storage buffer (the
  // fragment shaders' invocation counter), and that set written with `counter`.
  void MakeCounterLayout(const Buffer& counter) {
    VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                         nullptr};
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = 1;
    set_info.pBindings = &binding;
    ASSERT_EQ(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &counter_set_layout_), VK_SUCCESS);
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 8};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &counter_set_layout_;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    ASSERT_EQ(vkCreatePipelineLayout(device_, &layout, nullptr, &counter_layout_), VK_SUCCESS);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    ASSERT_EQ(vkCreateDescriptorPool(device_, &pool, nullptr, &counter_pool_), VK_SUCCESS);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = counter_pool_;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &counter_set_layout_;
    ASSERT_EQ(vkAllocateDescriptorSets(device_, &allocate, &counter_set_), VK_SUCCESS);
    VkDescriptorBufferInfo buffer{counter.buffer, 0, VK_WHOLE_SIZE};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = counter_set_;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
    write.pBufferInfo = &buffer;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  }

  VkQueryPool FragmentInvocationQueries() {
    if (queries_ != VK_NULL_HANDLE) return queries_;
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
    info.queryCount = 1;
    info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
    EXPECT_EQ(vkCreateQueryPool(device_, &info, nullptr, &queries_), VK_SUCCESS);
    return queries_;
  }

  uint64_t FragmentInvocations() {
    uint64_t value = 0;
    EXPECT_EQ(vkGetQueryPoolResults(device_, queries_, 0, 1, sizeof(value), &value, sizeof(value),
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
              VK_SUCCESS);
    return value;
  }


  // The first combined depth/stencil format the driver renders to (D32_SFLOAT_S8_UINT or
  // D24_UNORM_S8_UINT; the spec requires one of them).
  VkFormat DepthStencilFormat() {
    for (VkFormat format : {VK_FORMAT_D32_SFLOAT_S8_UINT, VK_FORMAT_D24_UNORM_S8_UINT}) {
      VkFormatProperties properties;
      vkGetPhysicalDeviceFormatProperties(physical_, format, &properties);
      if (properties.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return format;
    }
    ADD_FAILURE() << "no combined depth/stencil attachment format";
    return VK_FORMAT_D32_SFLOAT_S8_UINT;
  }

  // A render pass of one color attachment and one depth/stencil attachment of `format`, both
  // cleared and left in TRANSFER_SRC_OPTIMAL for readback; its framebuffer over color_ and a new
  // depth/stencil image (ds_).
  VkRenderPass MakeDepthStencilPass(VkFormat format, VkFramebuffer* framebuffer) {
    ds_format_ = format;
    ds_ = MakeImage(format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                    AspectsOf(format));
    VkAttachmentDescription attachments[2] = {};
    attachments[0].format = VK_FORMAT_R8G8B8A8_UNORM;
    attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    attachments[1] = attachments[0];
    attachments[1].format = format;
    attachments[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
    VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference ds_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpass{};
    subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpass.colorAttachmentCount = 1;
    subpass.pColorAttachments = &color_ref;
    subpass.pDepthStencilAttachment = &ds_ref;
    VkSubpassDependency dependency{};
    dependency.srcSubpass = 0;
    dependency.dstSubpass = VK_SUBPASS_EXTERNAL;
    dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependency.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependency.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 2;
    info.pAttachments = attachments;
    info.subpassCount = 1;
    info.pSubpasses = &subpass;
    info.dependencyCount = 1;
    info.pDependencies = &dependency;
    VkRenderPass pass = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateRenderPass(device_, &info, nullptr, &pass), VK_SUCCESS);
    render_passes_.push_back(pass);
    *framebuffer = MakeFramebuffer(pass, {color_.view, ds_.view});
    return pass;
  }

  static VkImageAspectFlags AspectsOf(VkFormat format) {
    switch (format) {
      case VK_FORMAT_D16_UNORM: case VK_FORMAT_D32_SFLOAT: case VK_FORMAT_X8_D24_UNORM_PACK32:
        return VK_IMAGE_ASPECT_DEPTH_BIT;
      case VK_FORMAT_S8_UINT: return VK_IMAGE_ASPECT_STENCIL_BIT;
      default: return VK_IMAGE_ASPECT_DEPTH_BIT | VK_IMAGE_ASPECT_STENCIL_BIT;
    }
  }

  // Clears color to 0, depth to `depth` and stencil to `stencil`.
  void BeginDepthStencilPass(VkCommandBuffer cb, VkRenderPass pass, VkFramebuffer framebuffer, float depth,
                             uint32_t stencil) {
    VkClearValue values[2] = {};
    values[1].depthStencil = {depth, stencil};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = pass;
    begin.framebuffer = framebuffer;
    begin.renderArea = {{0, 0}, {kWidth, kHeight}};
    begin.clearValueCount = 2;
    begin.pClearValues = values;
    vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
  }

  // Inside the pass: sets `aspect` of the depth/stencil attachment in `rect` to `depth` /
  // `stencil`.
  void ClearDepthStencil(VkCommandBuffer cb, VkImageAspectFlags aspect, VkRect2D rect, float depth, uint32_t stencil) {
    VkClearAttachment clear{aspect, 0, {}};
    clear.clearValue.depthStencil = {depth, stencil};
    VkClearRect r{rect, 0, 1};
    vkCmdClearAttachments(cb, 1, &clear, 1, &r);
  }

  // After the pass: copies the color image, the stencil aspect (1 byte a texel) and the depth
  // aspect (D32: float; D24: 24-bit unorm in 32 bits) of ds_ into buffers, submits and waits.
  struct Readback {
    std::vector<uint32_t> color;
    std::vector<uint8_t> stencil;
    std::vector<float> depth;  // as a float in [0, 1] whatever the format
  };
  Readback FinishWithDepthStencil(VkCommandBuffer cb) {
    if (stencil_buffer_.buffer == VK_NULL_HANDLE) {
      stencil_buffer_ = MakeBuffer(kWidth * kHeight);
      depth_buffer_ = MakeBuffer(kWidth * kHeight * 4);
    }
    const VkImageAspectFlags aspects = AspectsOf(ds_format_);
    for (VkImageAspectFlagBits aspect : {VK_IMAGE_ASPECT_STENCIL_BIT, VK_IMAGE_ASPECT_DEPTH_BIT}) {
      if ((aspects & aspect) == 0) continue;
      VkBufferImageCopy region{};
      region.imageSubresource = {static_cast<VkImageAspectFlags>(aspect), 0, 0, 1};
      region.imageExtent = {kWidth, kHeight, 1};
      vkCmdCopyImageToBuffer(cb, ds_.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                             aspect == VK_IMAGE_ASPECT_STENCIL_BIT ? stencil_buffer_.buffer : depth_buffer_.buffer, 1,
                             &region);
    }
    Readback out;
    out.color = Finish(cb, color_);
    if (aspects & VK_IMAGE_ASPECT_STENCIL_BIT) {
      out.stencil.resize(kWidth * kHeight);
      std::memcpy(out.stencil.data(), stencil_buffer_.mapped, out.stencil.size());
    }
    if (aspects & VK_IMAGE_ASPECT_DEPTH_BIT) {
      out.depth.resize(kWidth * kHeight);
      std::memcpy(out.depth.data(), depth_buffer_.mapped, out.depth.size() * 4);
      if (ds_format_ == VK_FORMAT_D24_UNORM_S8_UINT || ds_format_ == VK_FORMAT_X8_D24_UNORM_PACK32) {
        for (float& d : out.depth) {
          uint32_t bits;
          std::memcpy(&bits, &d, 4);
          d = static_cast<float>(bits & 0xFFFFFFu) / 16777215.0f;
        }
      }
    }
    return out;
  }

  Image ds_;
  VkFormat ds_format_ = VK_FORMAT_UNDEFINED;
  Buffer stencil_buffer_, depth_buffer_;


  // An image layout transition of all of `image` (one level and layer).
  static void Transition(VkCommandBuffer cb, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                         VkImageLayout to) {
    VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                            VK_ACCESS_TRANSFER_READ_BIT | VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.oldLayout = from;
    barrier.newLayout = to;
    barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
    barrier.image = image;
    barrier.subresourceRange = {aspect, 0, 1, 0, 1};
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT,
                         VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr,
                         0, nullptr, 1, &barrier);
  }

  std::vector<VkShaderModule> modules_;
  VkDescriptorSetLayout counter_set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout counter_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool counter_pool_ = VK_NULL_HANDLE;
  VkDescriptorSet counter_set_ = VK_NULL_HANDLE;
  VkQueryPool queries_ = VK_NULL_HANDLE;
};

}  // namespace vksim::test
