// Render passes whose subpasses hand attachments to each other (issue 13, item 1) and what a
// subpass leaves at its end (issue 14): input attachments read by subpassLoad in a later
// subpass, as deferred shading does, and depth/stencil resolve by each mode, in render passes 2
// and dynamic rendering, each against an expected image computed here from the rectangles
// drawn. Every test also runs under the
// validation layer and can be pointed at another driver (VKSIM_TEST_DRIVER) to check the test
// itself; refusals are checked on vksim only.
#include <algorithm>
#include <array>
#include <cmath>

#include "graphics_fixture.h"

namespace vksim::test {
namespace {

// A rectangle of the first subpass: pixels [x0, x1) x [y0, y1) at depth z in color c.
struct GbufferRect {
  int x0, y0, x1, y1;
  float z;
  std::array<float, 4> c;
};

// Odd edges, so a read one pixel off shows at every border; the blue and white rectangles are
// partly behind earlier ones (depth test LESS).
const std::vector<GbufferRect> kGbufferRects = {
    {0, 0, 40, 64, 0.25f, kRed},
    {24, 0, 64, 48, 0.5f, kBlue},
    {8, 50, 13, 61, 0.0f, kGreen},
    {45, 3, 47, 60, 0.75f, kWhite},
};

class InputAttachments : public GraphicsState {
 protected:
  void TearDown() override {
    if (device_ != VK_NULL_HANDLE) {
      vkDeviceWaitIdle(device_);
      if (pool_ != VK_NULL_HANDLE) vkDestroyDescriptorPool(device_, pool_, nullptr);
      if (input_layout_ != VK_NULL_HANDLE) vkDestroyPipelineLayout(device_, input_layout_, nullptr);
      if (set_layout_ != VK_NULL_HANDLE) vkDestroyDescriptorSetLayout(device_, set_layout_, nullptr);
    }
    GraphicsState::TearDown();
  }

  // Set 0: `count` input attachments for the fragment stage; with the fixture's push constants.
  void MakeInputLayout(uint32_t count) {
    std::vector<VkDescriptorSetLayoutBinding> bindings;
    for (uint32_t i = 0; i < count; ++i) {
      bindings.push_back({i, VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr});
    }
    VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set_info.bindingCount = count;
    set_info.pBindings = bindings.data();
    ASSERT_EQ(vkCreateDescriptorSetLayout(device_, &set_info, nullptr, &set_layout_), VK_SUCCESS);
    VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, 8};
    VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
    layout.setLayoutCount = 1;
    layout.pSetLayouts = &set_layout_;
    layout.pushConstantRangeCount = 1;
    layout.pPushConstantRanges = &push;
    ASSERT_EQ(vkCreatePipelineLayout(device_, &layout, nullptr, &input_layout_), VK_SUCCESS);
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT, count};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    ASSERT_EQ(vkCreateDescriptorPool(device_, &pool, nullptr, &pool_), VK_SUCCESS);
    VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    allocate.descriptorPool = pool_;
    allocate.descriptorSetCount = 1;
    allocate.pSetLayouts = &set_layout_;
    ASSERT_EQ(vkAllocateDescriptorSets(device_, &allocate, &set_), VK_SUCCESS);
  }

  void WriteInput(uint32_t binding, VkImageView view, VkImageLayout layout) {
    VkDescriptorImageInfo image{VK_NULL_HANDLE, view, layout};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = set_;
    write.dstBinding = binding;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_INPUT_ATTACHMENT;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(device_, 1, &write, 0, nullptr);
  }

  // Attachments: 0 the G-buffer color, 1 its depth (both cleared; color to 0, depth to 1), 2 the
  // output (color_). Subpass 0 draws into 0 and 1; subpass 1 reads 0 and 1 as input attachments
  // and writes 2. A dependency orders subpass 1's input reads after subpass 0's writes.
  VkRenderPass MakeDeferredPass(VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT) {
    VkAttachmentDescription attachments[3] = {};
    for (VkAttachmentDescription& a : attachments) {
      a.format = VK_FORMAT_R8G8B8A8_UNORM;
      a.samples = samples;
      a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
      a.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
      a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
      a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      a.finalLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
    }
    attachments[1].format = VK_FORMAT_D32_SFLOAT;
    attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL;
    attachments[2].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    attachments[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
    VkAttachmentReference gbuffer_color{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkAttachmentReference gbuffer_depth{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
    VkAttachmentReference inputs[2] = {{0, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL},
                                       {1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL}};
    VkAttachmentReference output{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
    VkSubpassDescription subpasses[2] = {};
    subpasses[0].pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpasses[0].colorAttachmentCount = 1;
    subpasses[0].pColorAttachments = &gbuffer_color;
    subpasses[0].pDepthStencilAttachment = &gbuffer_depth;
    subpasses[1].pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
    subpasses[1].inputAttachmentCount = 2;
    subpasses[1].pInputAttachments = inputs;
    subpasses[1].colorAttachmentCount = 1;
    subpasses[1].pColorAttachments = &output;
    VkSubpassDependency dependencies[2] = {};
    dependencies[0].srcSubpass = 0;
    dependencies[0].dstSubpass = 1;
    dependencies[0].srcStageMask =
        VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
    dependencies[0].srcAccessMask =
        VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
    dependencies[0].dstStageMask = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT;
    dependencies[0].dstAccessMask = VK_ACCESS_INPUT_ATTACHMENT_READ_BIT;
    dependencies[0].dependencyFlags = VK_DEPENDENCY_BY_REGION_BIT;
    dependencies[1].srcSubpass = 1;
    dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
    dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
    dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
    VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
    info.attachmentCount = 3;
    info.pAttachments = attachments;
    info.subpassCount = 2;
    info.pSubpasses = subpasses;
    info.dependencyCount = 2;
    info.pDependencies = dependencies;
    VkRenderPass pass = VK_NULL_HANDLE;
    EXPECT_EQ(vkCreateRenderPass(device_, &info, nullptr, &pass), VK_SUCCESS);
    render_passes_.push_back(pass);
    return pass;
  }

  VkDescriptorSetLayout set_layout_ = VK_NULL_HANDLE;
  VkPipelineLayout input_layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

// Deferred shading in one render pass: subpass 0 draws depth-tested rectangles into a color and
// a depth attachment; subpass 1 draws one rectangle over the whole image whose fragment shader
// reads both at its own pixel (subpassLoad) and writes (b, g, r, depth). The expected image is
// the CPU's: the rectangles depth-tested in order, then the same swizzle.
TEST_F(InputAttachments, ALaterSubpassReadsColorAndDepthAtItsOwnPixel) {
  const Image gbuffer_color = MakeImage(VK_FORMAT_R8G8B8A8_UNORM,
                                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT,
                                        VK_IMAGE_ASPECT_COLOR_BIT);
  const Image gbuffer_depth = MakeImage(VK_FORMAT_D32_SFLOAT,
                                        VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_INPUT_ATTACHMENT_BIT,
                                        VK_IMAGE_ASPECT_DEPTH_BIT);
  MakeInputLayout(2);
  WriteInput(0, gbuffer_color.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL);
  WriteInput(1, gbuffer_depth.view, VK_IMAGE_LAYOUT_DEPTH_STENCIL_READ_ONLY_OPTIMAL);
  VkRenderPass pass = MakeDeferredPass();
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {gbuffer_color.view, gbuffer_depth.view, color_.view});
  PipelineOptions geometry;
  geometry.render_pass = pass;
  geometry.subpass = 0;
  geometry.depth = true;
  VkPipeline geometry_pipeline = MakePipeline(geometry);
  PipelineOptions lighting;
  lighting.render_pass = pass;
  lighting.subpass = 1;
  lighting.fragment = Module("graphics_subpass_read.frag");
  lighting.layout = input_layout_;
  VkPipeline lighting_pipeline = MakePipeline(lighting);
  std::vector<std::array<Vertex, 4>> rects;
  for (const GbufferRect& r : kGbufferRects) {
    rects.push_back(Rect(float(r.x0), float(r.y0), float(r.x1), float(r.y1), r.z, r.c));
  }
  rects.push_back(Rect(0, 0, kWidth, kHeight, 0.5f, kWhite));  // the lighting pass's rectangle
  Buffer vertices = VertexBuffer<4>(rects);

  VkCommandBuffer cb = BeginCommands();
  VkClearValue clears[3] = {};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass;
  begin.framebuffer = framebuffer;
  begin.renderArea = {{0, 0}, {kWidth, kHeight}};
  begin.clearValueCount = 3;
  begin.pClearValues = clears;
  vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, geometry_pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  for (uint32_t i = 0; i < kGbufferRects.size(); ++i) vkCmdDraw(cb, 4, 1, 4 * i, 0);
  vkCmdNextSubpass(cb, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, lighting_pipeline);
  vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, input_layout_, 0, 1, &set_, 0, nullptr);
  vkCmdPushConstants(cb, input_layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, 8, std::array<float, 2>{0, 0}.data());
  vkCmdDraw(cb, 4, 1, 4 * static_cast<uint32_t>(kGbufferRects.size()), 0);
  vkCmdEndRenderPass(cb);
  const std::vector<uint32_t> pixels = Finish(cb, color_);

  // The CPU's G-buffer: each rectangle in order where it is nearer (LESS) than what is there.
  std::vector<std::array<float, 4>> color(kWidth * kHeight, std::array<float, 4>{0, 0, 0, 0});
  std::vector<float> depth(kWidth * kHeight, 1.0f);
  for (const GbufferRect& r : kGbufferRects) {
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        if (r.z < depth[y * kWidth + x]) {
          depth[y * kWidth + x] = r.z;
          color[y * kWidth + x] = r.c;
        }
      }
    }
  }
  int wrong = 0;
  for (uint32_t i = 0; i < kWidth * kHeight && wrong < 5; ++i) {
    const std::array<float, 4>& c = color[i];
    const uint32_t expected = Rgba8({c[2], c[1], c[0], depth[i]});
    if (pixels[i] != expected) {
      ADD_FAILURE() << "pixel (" << i % kWidth << ", " << i / kWidth << ") is " << std::hex << pixels[i]
                    << ", expected " << expected;
      ++wrong;
    }
  }
}

// subpassInputMS (a multisampled input attachment read per sample) is refused by name when the
// pipeline is built: vksim's input attachments have one sample.
TEST_F(InputAttachments, MultisampledInputAttachmentsAreRefusedByName) {
  if (!OnVksim()) GTEST_SKIP() << "checks vksim's refusal";
  MakeInputLayout(1);
  VkRenderPass pass = MakeDeferredPass(VK_SAMPLE_COUNT_4_BIT);
  PipelineOptions o;
  o.render_pass = pass;
  o.subpass = 1;
  o.fragment = Module("graphics_subpass_read_ms.frag");
  o.layout = input_layout_;
  o.edit = [](VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo&,
              VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo&) {};
  VkPipeline pipeline = VK_NULL_HANDLE;
  EXPECT_NE(TryPipeline(o, &pipeline), VK_SUCCESS);
  EXPECT_TRUE(DriverSaid("vksim-pipeline-build", "multisampled input attachments (subpassInputMS")) << Joined(DriverMessages());
}


// --- Depth/stencil resolve ---------------------------------------------------------------------

// Three draws at 4 samples, each covering its rectangle in one sample only (the pipeline's sample
// mask): sample 0 gets depth 0.25 and stencil 1, sample 1 depth 0.5 and stencil 2, sample 2 depth
// 0.75 and stencil 3; sample 3 keeps the clear (depth 1, stencil 0). The rectangles overlap, so
// pixels hold every mix of drawn and cleared samples.
struct SampleDraw {
  int x0, y0, x1, y1;
  float depth;
  uint32_t stencil;
};
const std::array<SampleDraw, 3> kSampleDraws = {{
    {0, 0, 40, 64, 0.25f, 1},
    {20, 0, 64, 64, 0.5f, 2},
    {0, 10, 64, 51, 0.75f, 3},
}};

struct ResolveCase {
  VkResolveModeFlagBits depth, stencil;
};

class DepthStencilResolve : public GraphicsState, public testing::WithParamInterface<ResolveCase> {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures& f, VkPhysicalDeviceVulkan12Features& f12) override {
    GraphicsState::RequestFeatures(f, f12);
    VkPhysicalDeviceDepthStencilResolveProperties resolve{
        VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DEPTH_STENCIL_RESOLVE_PROPERTIES};
    VkPhysicalDeviceProperties2 properties{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2};
    properties.pNext = &resolve;
    vkGetPhysicalDeviceProperties2(physical_, &properties);
    resolve_ = resolve;
  }

  // Whether the driver resolves with the case's modes (vksim must: it advertises all of them).
  bool Supported(const ResolveCase& c) const {
    const bool depth = c.depth == VK_RESOLVE_MODE_NONE || (resolve_.supportedDepthResolveModes & c.depth) != 0;
    const bool stencil =
        c.stencil == VK_RESOLVE_MODE_NONE || (resolve_.supportedStencilResolveModes & c.stencil) != 0;
    const bool independent = c.depth == c.stencil ||
                             ((c.depth == VK_RESOLVE_MODE_NONE || c.stencil == VK_RESOLVE_MODE_NONE)
                                  ? resolve_.independentResolveNone
                                  : resolve_.independentResolve);
    return depth && stencil && independent;
  }

  // The three pipelines (sample masks 1, 2, 4), for `pass` (VK_NULL_HANDLE: dynamic rendering).
  std::array<VkPipeline, 3> SamplePipelines(VkRenderPass pass, VkFormat format) {
    std::array<VkPipeline, 3> pipelines{};
    for (uint32_t s = 0; s < 3; ++s) {
      PipelineOptions o;
      o.render_pass = pass;
      o.depth = true;
      o.depth_compare = VK_COMPARE_OP_ALWAYS;
      o.stencil = true;
      o.depth_format = format;
      o.dynamic = {VK_DYNAMIC_STATE_STENCIL_REFERENCE};
      sample_masks_[s] = 1u << s;
      const VkSampleMask* mask = &sample_masks_[s];
      o.edit = [mask](VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo& depth,
                      VkPipelineMultisampleStateCreateInfo& multisample, VkPipelineColorBlendStateCreateInfo&) {
        multisample.rasterizationSamples = VK_SAMPLE_COUNT_4_BIT;
        multisample.pSampleMask = mask;
        depth.front = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS,
                       0xFF, 0xFF, 0};
        depth.back = depth.front;
      };
      pipelines[s] = MakePipeline(o);
    }
    return pipelines;
  }

  void DrawSamples(VkCommandBuffer cb, const std::array<VkPipeline, 3>& pipelines, const Buffer& vertices) {
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
    for (uint32_t s = 0; s < 3; ++s) {
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipelines[s]);
      Push(cb, 0, 0);
      vkCmdSetStencilReference(cb, VK_STENCIL_FACE_FRONT_AND_BACK, kSampleDraws[s].stencil);
      vkCmdDraw(cb, 4, 1, 4 * s, 0);
    }
  }

  Buffer SampleVertices() {
    std::vector<std::array<Vertex, 4>> rects;
    for (const SampleDraw& d : kSampleDraws) {
      rects.push_back(Rect(float(d.x0), float(d.y0), float(d.x1), float(d.y1), d.depth, kWhite));
    }
    return VertexBuffer<4>(rects);
  }

  // Copies both aspects of the resolve image (in TRANSFER_SRC_OPTIMAL) out, submits `cb` and
  // compares with the CPU's resolve of kSampleDraws: untouched aspects (mode NONE) keep the
  // resolve image's clear (depth 0, stencil 7).
  void FinishAndCheck(VkCommandBuffer cb, const Image& resolved, VkFormat format, const ResolveCase& c) {
    ds_ = resolved;
    ds_format_ = format;
    std::vector<VkBufferImageCopy> regions;
    Buffer stencil = MakeBuffer(kWidth * kHeight), depth = MakeBuffer(kWidth * kHeight * 4);
    for (auto [aspect, buffer] : {std::pair{VK_IMAGE_ASPECT_STENCIL_BIT, &stencil}, std::pair{VK_IMAGE_ASPECT_DEPTH_BIT, &depth}}) {
      VkBufferImageCopy region{};
      region.imageSubresource = {static_cast<VkImageAspectFlags>(aspect), 0, 0, 1};
      region.imageExtent = {kWidth, kHeight, 1};
      vkCmdCopyImageToBuffer(cb, resolved.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer->buffer, 1, &region);
    }
    VkMemoryBarrier barrier{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    barrier.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &barrier, 0, nullptr, 0,
                         nullptr);
    ASSERT_EQ(vkEndCommandBuffer(cb), VK_SUCCESS);
    SubmitAndWait(cb);
    int wrong = 0;
    for (int y = 0; y < int(kHeight) && wrong < 5; ++y) {
      for (int x = 0; x < int(kWidth) && wrong < 5; ++x) {
        std::array<float, 4> depths{1, 1, 1, 1};
        std::array<uint32_t, 4> stencils{0, 0, 0, 0};
        for (uint32_t s = 0; s < 3; ++s) {
          const SampleDraw& d = kSampleDraws[s];
          if (x >= d.x0 && x < d.x1 && y >= d.y0 && y < d.y1) {
            depths[s] = d.depth;
            stencils[s] = d.stencil;
          }
        }
        float want_depth = 0.0f;
        switch (c.depth) {
          case VK_RESOLVE_MODE_SAMPLE_ZERO_BIT: want_depth = depths[0]; break;
          case VK_RESOLVE_MODE_AVERAGE_BIT: want_depth = (depths[0] + depths[1] + depths[2] + depths[3]) / 4; break;
          case VK_RESOLVE_MODE_MIN_BIT: want_depth = *std::min_element(depths.begin(), depths.end()); break;
          case VK_RESOLVE_MODE_MAX_BIT: want_depth = *std::max_element(depths.begin(), depths.end()); break;
          default: break;  // NONE: the clear
        }
        uint32_t want_stencil = 7;
        switch (c.stencil) {
          case VK_RESOLVE_MODE_SAMPLE_ZERO_BIT: want_stencil = stencils[0]; break;
          case VK_RESOLVE_MODE_MIN_BIT: want_stencil = *std::min_element(stencils.begin(), stencils.end()); break;
          case VK_RESOLVE_MODE_MAX_BIT: want_stencil = *std::max_element(stencils.begin(), stencils.end()); break;
          default: break;
        }
        float got_depth;
        std::memcpy(&got_depth, static_cast<const std::byte*>(depth.mapped) + (y * kWidth + x) * 4, 4);
        if (format == VK_FORMAT_D24_UNORM_S8_UINT) {
          uint32_t bits;
          std::memcpy(&bits, &got_depth, 4);
          got_depth = static_cast<float>(bits & 0xFFFFFFu) / 16777215.0f;
        }
        const uint32_t got_stencil = static_cast<const uint8_t*>(stencil.mapped)[y * kWidth + x];
        if (std::fabs(got_depth - want_depth) > 1.5f / 16777215.0f || got_stencil != want_stencil) {
          ADD_FAILURE() << "pixel (" << x << ", " << y << "): depth " << got_depth << " stencil " << got_stencil
                        << ", expected " << want_depth << " and " << want_stencil;
          ++wrong;
        }
      }
    }
  }

  VkPhysicalDeviceDepthStencilResolveProperties resolve_{};
  std::array<VkSampleMask, 3> sample_masks_{};
};

TEST_F(DepthStencilResolve, EveryModeIsAdvertised) {
  if (!OnVksim()) GTEST_SKIP() << "checks what vksim advertises";
  EXPECT_EQ(resolve_.supportedDepthResolveModes, VK_RESOLVE_MODE_SAMPLE_ZERO_BIT | VK_RESOLVE_MODE_AVERAGE_BIT |
                                                     VK_RESOLVE_MODE_MIN_BIT | VK_RESOLVE_MODE_MAX_BIT);
  EXPECT_EQ(resolve_.supportedStencilResolveModes,
            VK_RESOLVE_MODE_SAMPLE_ZERO_BIT | VK_RESOLVE_MODE_MIN_BIT | VK_RESOLVE_MODE_MAX_BIT);
  EXPECT_TRUE(resolve_.independentResolveNone);
  EXPECT_TRUE(resolve_.independentResolve);
}

// A render pass 2 whose subpass resolves its 4-sample depth/stencil attachment into a
// single-sampled one (VkSubpassDescriptionDepthStencilResolve).
TEST_P(DepthStencilResolve, RenderPass2ResolvesEachAspectByItsMode) {
  const ResolveCase c = GetParam();
  if (!Supported(c)) {
    ASSERT_FALSE(OnVksim()) << "vksim advertises every mode";
    GTEST_SKIP() << "the driver lacks these resolve modes";
  }
  const VkFormat format = DepthStencilFormat();
  const Image color = MakeImage(VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_4_BIT);
  const Image multisampled = MakeImage(format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, AspectsOf(format),
                                       VK_SAMPLE_COUNT_4_BIT);
  const Image resolved = MakeImage(format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                   AspectsOf(format));
  VkAttachmentDescription2 attachments[3] = {{VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2},
                                             {VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2},
                                             {VK_STRUCTURE_TYPE_ATTACHMENT_DESCRIPTION_2}};
  for (VkAttachmentDescription2& a : attachments) {
    a.format = format;
    a.samples = VK_SAMPLE_COUNT_4_BIT;
    a.loadOp = a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
    a.finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  }
  attachments[0].format = VK_FORMAT_R8G8B8A8_UNORM;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachments[2].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[2].storeOp = attachments[2].stencilStoreOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentReference2 color_ref{VK_STRUCTURE_TYPE_ATTACHMENT_REFERENCE_2, nullptr, 0,
                                   VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL, VK_IMAGE_ASPECT_COLOR_BIT};
  VkAttachmentReference2 ds_ref{VK_STRUCTURE_TYPE_ATTACHMENT_REFERENCE_2, nullptr, 1,
                                VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, 0};
  VkAttachmentReference2 resolve_ref{VK_STRUCTURE_TYPE_ATTACHMENT_REFERENCE_2, nullptr, 2,
                                     VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL, 0};
  VkSubpassDescriptionDepthStencilResolve resolve{VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_DEPTH_STENCIL_RESOLVE};
  resolve.depthResolveMode = c.depth;
  resolve.stencilResolveMode = c.stencil;
  resolve.pDepthStencilResolveAttachment = &resolve_ref;
  VkSubpassDescription2 subpass{VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_2};
  subpass.pNext = &resolve;
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  subpass.pDepthStencilAttachment = &ds_ref;
  VkSubpassDependency2 dependency{VK_STRUCTURE_TYPE_SUBPASS_DEPENDENCY_2};
  dependency.srcSubpass = 0;
  dependency.dstSubpass = VK_SUBPASS_EXTERNAL;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependency.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo2 info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO_2};
  info.attachmentCount = 3;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 1;
  info.pDependencies = &dependency;
  VkRenderPass pass = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateRenderPass2(device_, &info, nullptr, &pass), VK_SUCCESS);
  render_passes_.push_back(pass);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color.view, multisampled.view, resolved.view});
  const std::array<VkPipeline, 3> pipelines = SamplePipelines(pass, format);
  Buffer vertices = SampleVertices();
  VkCommandBuffer cb = BeginCommands();
  VkClearValue clears[3] = {};
  clears[1].depthStencil = {1.0f, 0};
  clears[2].depthStencil = {0.0f, 7};
  VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  begin.renderPass = pass;
  begin.framebuffer = framebuffer;
  begin.renderArea = {{0, 0}, {kWidth, kHeight}};
  begin.clearValueCount = 3;
  begin.pClearValues = clears;
  vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
  DrawSamples(cb, pipelines, vertices);
  vkCmdEndRenderPass(cb);
  FinishAndCheck(cb, resolved, format, c);
}

// The same through dynamic rendering: the depth attachment's resolveMode resolves depth, the
// stencil attachment's stencil, into one resolve view.
TEST_P(DepthStencilResolve, DynamicRenderingResolvesEachAspectByItsMode) {
  const ResolveCase c = GetParam();
  if (!Supported(c)) {
    ASSERT_FALSE(OnVksim()) << "vksim advertises every mode";
    GTEST_SKIP() << "the driver lacks these resolve modes";
  }
  const VkFormat format = DepthStencilFormat();
  const VkImageAspectFlags aspects = AspectsOf(format);
  const Image color = MakeImage(VK_FORMAT_R8G8B8A8_UNORM, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                                VK_IMAGE_ASPECT_COLOR_BIT, VK_SAMPLE_COUNT_4_BIT);
  const Image multisampled =
      MakeImage(format, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, aspects, VK_SAMPLE_COUNT_4_BIT);
  const Image resolved = MakeImage(format,
                                   VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT |
                                       VK_IMAGE_USAGE_TRANSFER_DST_BIT,
                                   aspects);
  const std::array<VkPipeline, 3> pipelines = SamplePipelines(VK_NULL_HANDLE, format);
  Buffer vertices = SampleVertices();
  VkCommandBuffer cb = BeginCommands();
  // The resolve image starts as depth 0, stencil 7 (what an aspect resolved with NONE keeps).
  Transition(cb, resolved.image, aspects, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL);
  const VkClearDepthStencilValue start{0.0f, 7};
  const VkImageSubresourceRange range{aspects, 0, 1, 0, 1};
  vkCmdClearDepthStencilImage(cb, resolved.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &start, 1, &range);
  Transition(cb, resolved.image, aspects, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
             VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  Transition(cb, multisampled.image, aspects, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL);
  ToColorAttachment(cb, color);
  VkRenderingAttachmentInfo color_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  color_info.imageView = color.view;
  color_info.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  color_info.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  VkRenderingAttachmentInfo depth_info{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth_info.imageView = multisampled.view;
  depth_info.imageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  depth_info.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  depth_info.storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  depth_info.clearValue.depthStencil = {1.0f, 0};
  VkRenderingAttachmentInfo stencil_info = depth_info;
  depth_info.resolveMode = c.depth;
  stencil_info.resolveMode = c.stencil;
  for (VkRenderingAttachmentInfo* a : {&depth_info, &stencil_info}) {
    if (a->resolveMode == VK_RESOLVE_MODE_NONE) continue;
    a->resolveImageView = resolved.view;
    a->resolveImageLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  }
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {kWidth, kHeight}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &color_info;
  rendering.pDepthAttachment = &depth_info;
  rendering.pStencilAttachment = &stencil_info;
  vkCmdBeginRendering(cb, &rendering);
  DrawSamples(cb, pipelines, vertices);
  vkCmdEndRendering(cb);
  Transition(cb, resolved.image, aspects, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL,
             VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL);
  FinishAndCheck(cb, resolved, format, c);
}

INSTANTIATE_TEST_SUITE_P(
    Modes, DepthStencilResolve,
    testing::Values(ResolveCase{VK_RESOLVE_MODE_SAMPLE_ZERO_BIT, VK_RESOLVE_MODE_SAMPLE_ZERO_BIT},
                    ResolveCase{VK_RESOLVE_MODE_AVERAGE_BIT, VK_RESOLVE_MODE_MIN_BIT},
                    ResolveCase{VK_RESOLVE_MODE_MIN_BIT, VK_RESOLVE_MODE_MAX_BIT},
                    ResolveCase{VK_RESOLVE_MODE_MAX_BIT, VK_RESOLVE_MODE_NONE},
                    ResolveCase{VK_RESOLVE_MODE_NONE, VK_RESOLVE_MODE_MAX_BIT}),
    [](const testing::TestParamInfo<ResolveCase>& param_info) {
      auto name = [](VkResolveModeFlagBits m) -> std::string {
        switch (m) {
          case VK_RESOLVE_MODE_SAMPLE_ZERO_BIT: return "SampleZero";
          case VK_RESOLVE_MODE_AVERAGE_BIT: return "Average";
          case VK_RESOLVE_MODE_MIN_BIT: return "Min";
          case VK_RESOLVE_MODE_MAX_BIT: return "Max";
          default: return "None";
        }
      };
      return "Depth" + name(param_info.param.depth) + "Stencil" + name(param_info.param.stencil);
    });

}  // namespace
}  // namespace vksim::test
