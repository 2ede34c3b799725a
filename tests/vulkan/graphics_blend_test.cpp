// Blending through the loader beyond the fixture's additive blend (issue 14, item 4):
// dual-source blending (dualSrcBlend), whose second source is the fragment output of Location
// 0 Index 1, against the blend equation computed here. Runs under the validation layer and on
// another driver (VKSIM_TEST_DRIVER) too.
#include <cmath>

#include "graphics_fixture.h"

namespace vksim::test {
namespace {

using DualSourceBlend = GraphicsState;

// The second source, as graphics_dual_source.frag writes it.
constexpr std::array<double, 4> kSecond{0.2, 0.6, 0.4, 1.0};

// Two overlapping rectangles blended with color = src * src1 + dst * (1 - src1) and alpha =
// src alpha: the first lands on the cleared (zero) image, the second on the first.
TEST_F(DualSourceBlend, TheSecondOutputWeighsSourceAndDestination) {
  if (!offered_.dualSrcBlend) {
    ASSERT_FALSE(OnVksim()) << "vksim offers dualSrcBlend";
    GTEST_SKIP() << "the driver lacks dualSrcBlend";
  }
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  o.fragment = Module("graphics_dual_source.frag");
  o.edit = [](VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo&,
              VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo& blend) {
    auto& a = const_cast<VkPipelineColorBlendAttachmentState&>(blend.pAttachments[0]);
    a.blendEnable = VK_TRUE;
    a.srcColorBlendFactor = VK_BLEND_FACTOR_SRC1_COLOR;
    a.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC1_COLOR;
    a.colorBlendOp = VK_BLEND_OP_ADD;
    a.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC1_ALPHA;
    a.dstAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
    a.alphaBlendOp = VK_BLEND_OP_ADD;
  };
  VkPipeline pipeline = MakePipeline(o);
  const std::array<float, 4> first{1.0f, 0.0f, 1.0f, 1.0f}, second{0.0f, 1.0f, 1.0f, 1.0f};
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 40, 40, 0, first), Rect(24, 24, 64, 64, 0, second)});
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdDraw(cb, 4, 1, 0, 0);
  vkCmdDraw(cb, 4, 1, 4, 0);
  vkCmdEndRenderPass(cb);
  const std::vector<uint32_t> pixels = Finish(cb, color_);

  // The blend equation on UNORM8: the stored value read back as k / 255, the result rounded.
  auto blend = [](uint32_t dst, const std::array<float, 4>& src) {
    uint32_t out = 0;
    for (int c = 0; c < 4; ++c) {
      const double d = ((dst >> (8 * c)) & 0xFF) / 255.0;
      const double v = c < 3 ? src[c] * kSecond[c] + d * (1.0 - kSecond[c]) : src[c] * kSecond[c];
      out |= static_cast<uint32_t>(std::lround(std::clamp(v, 0.0, 1.0) * 255.0)) << (8 * c);
    }
    return out;
  };
  const uint32_t over_clear = blend(0, first);
  const uint32_t second_over_clear = blend(0, second);
  const uint32_t second_over_first = blend(over_clear, second);
  ExpectImage(pixels, 0, {{0, 0, 40, 40, over_clear}, {24, 24, 64, 64, second_over_clear},
                          {24, 24, 40, 40, second_over_first}});
}

// Dual-source factors on an attachment past the first are invalid (maxFragmentDualSrcAttachments
// is 1 on vksim); the pipeline is refused naming the rule.
TEST_F(DualSourceBlend, OnlyTheFirstAttachmentTakesDualSourceFactors) {
  if (ValidationRequested() || !OnVksim()) GTEST_SKIP() << "invalid usage by design";
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical_, &properties);
  EXPECT_EQ(properties.limits.maxFragmentDualSrcAttachments, 1u);
  // One subpass with two color attachments.
  VkAttachmentDescription attachments[2] = {};
  for (VkAttachmentDescription& a : attachments) {
    a.format = VK_FORMAT_R8G8B8A8_UNORM;
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  }
  VkAttachmentReference refs[2] = {{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL},
                                   {1, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL}};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 2;
  subpass.pColorAttachments = refs;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass pass = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateRenderPass(device_, &info, nullptr, &pass), VK_SUCCESS);
  render_passes_.push_back(pass);
  PipelineOptions o;
  o.render_pass = pass;
  o.color_attachments = 2;
  o.fragment = Module("graphics_dual_source.frag");
  o.edit = [](VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo&,
              VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo& blend) {
    auto& a = const_cast<VkPipelineColorBlendAttachmentState&>(blend.pAttachments[1]);
    a.blendEnable = VK_TRUE;
    a.srcColorBlendFactor = VK_BLEND_FACTOR_SRC1_COLOR;
  };
  VkPipeline pipeline = VK_NULL_HANDLE;
  EXPECT_NE(TryPipeline(o, &pipeline), VK_SUCCESS);
  EXPECT_TRUE(DriverSaid("vksim-pipeline-build", "srcColorBlendFactor-00608")) << Joined(DriverMessages());
}

}  // namespace
}  // namespace vksim::test
