// Graphics through the loader (issue 13): render passes (one and two subpasses, imageless
// framebuffers, secondary command buffers inside a pass), dynamic rendering and
// vkCmdClearAttachments, graphics pipelines with static and dynamic state, vertex and index
// buffers (16/32-bit indices, vertex offset, instancing, primitive restart), direct and indirect
// draws, the depth test, pipeline-statistics queries, and the refusal of what vksim cannot
// render. Scenes are axis-aligned rectangles on whole pixels (two triangles each) unless a test
// is about edges, so the expected image is exact and written here without a rasterizer; the
// fill rule gets its own test (every pixel of a quad split along its diagonal covered exactly
// once). Every test also runs under the validation layer (vulkan_graphics_validation.*) and can
// be pointed at another driver (VKSIM_TEST_DRIVER) to check the test itself.
#include "graphics_fixture.h"

namespace vksim::test {
namespace {

TEST_F(Graphics, RenderPassClearsAndDrawsRectangles) {
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  VkPipeline pipeline = MakePipeline(o);
  Buffer vertices = VertexBuffer<4>({Rect(4, 8, 20, 30, 0.5f, kRed), Rect(30, 2, 63, 5, 0.5f, kGreen)});
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdDraw(cb, 4, 1, 0, 0);
  vkCmdDraw(cb, 4, 1, 4, 0);  // firstVertex
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {{4, 8, 20, 30, Rgba8(kRed)}, {30, 2, 63, 5, Rgba8(kGreen)}});
}

TEST_F(Graphics, SharedDiagonalEdgeCoversEveryPixelExactlyOnce) {
  // A 48x48 square split along its diagonal, whose pixel centres (i + 0.5, i + 0.5) lie exactly
  // on the shared edge, drawn with additive blending: the top-left rule gives each pixel to one
  // triangle, so every pixel of the square is 0.25 exactly, never 0.5 or 0.
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  o.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  o.additive_blend = true;
  VkPipeline pipeline = MakePipeline(o);
  const std::array<float, 4> quarter{0.25f, 0.25f, 0.25f, 0.25f};
  const std::array<Vertex, 4> c = Rect(8, 8, 56, 56, 0, quarter);  // (x0,y0) (x1,y0) (x0,y1) (x1,y1)
  Buffer vertices = VertexBuffer<6>({{c[0], c[3], c[1], c[0], c[2], c[3]}});
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdDraw(cb, 6, 1, 0, 0);
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {{8, 8, 56, 56, Rgba8(quarter)}});
}

TEST_F(Graphics, IndexedDrawsWithVertexOffsetInstancesAndRestart) {
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  o.primitive_restart = true;
  VkPipeline pipeline = MakePipeline(o);
  // Vertices 0-7: two rectangles; 8-15: the same places in other colors.
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 8, 8, 0, kRed), Rect(0, 16, 8, 24, 0, kGreen),
                                     Rect(0, 32, 8, 40, 0, kBlue), Rect(0, 48, 8, 56, 0, kWhite)});
  Buffer index16 = MakeBuffer(64, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  Buffer index32 = MakeBuffer(64, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  const uint16_t strips16[9] = {0, 1, 2, 3, 0xFFFF, 4, 5, 6, 7};  // two strips, one draw
  const uint32_t strips32[9] = {0, 1, 2, 3, 0xFFFFFFFF, 4, 5, 6, 7};
  std::memcpy(index16.mapped, strips16, sizeof(strips16));
  std::memcpy(index32.mapped, strips32, sizeof(strips32));
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  // Three instances 16 pixels apart (0.5 in clip space) of red and green.
  Push(cb, 0.5f, 0);
  vkCmdBindIndexBuffer(cb, index16.buffer, 0, VK_INDEX_TYPE_UINT16);
  vkCmdDrawIndexed(cb, 9, 3, 0, 0, 0);
  // 32-bit indices, vertexOffset 8: blue and white, two instances from instance 1 (so at 16, 32).
  vkCmdBindIndexBuffer(cb, index32.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cb, 9, 2, 0, 8, 1);
  vkCmdEndRenderPass(cb);
  std::vector<ExpectedRect> rects;
  for (int i = 0; i < 3; ++i) {
    rects.push_back({16 * i, 0, 16 * i + 8, 8, Rgba8(kRed)});
    rects.push_back({16 * i, 16, 16 * i + 8, 24, Rgba8(kGreen)});
  }
  for (int i = 1; i < 3; ++i) {
    rects.push_back({16 * i, 32, 16 * i + 8, 40, Rgba8(kBlue)});
    rects.push_back({16 * i, 48, 16 * i + 8, 56, Rgba8(kWhite)});
  }
  ExpectImage(Finish(cb, color_), 0, rects);
}

TEST_F(Graphics, DepthTestKeepsTheNearerRectangleAndDynamicCompareOpFlipsIt) {
  VkRenderPass pass = MakeRenderPass(1, true);
  Image depth = MakeImage(VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view, depth.view});
  PipelineOptions o;
  o.render_pass = pass;
  o.depth = true;
  o.dynamic = {VK_DYNAMIC_STATE_DEPTH_COMPARE_OP};
  VkPipeline pipeline = MakePipeline(o);
  // Left half: near red drawn first, far green second (LESS keeps red). Right half: the same
  // with GREATER after a clear of depth to 0 by vkCmdClearAttachments: green, the farther, wins.
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 32, 64, 0.25f, kRed), Rect(0, 0, 32, 64, 0.75f, kGreen),
                                     Rect(32, 0, 64, 64, 0.25f, kRed), Rect(32, 0, 64, 64, 0.75f, kGreen)});
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 2, true);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdSetDepthCompareOp(cb, VK_COMPARE_OP_LESS);
  vkCmdDraw(cb, 4, 1, 0, 0);
  vkCmdDraw(cb, 4, 1, 4, 0);
  VkClearAttachment clear{VK_IMAGE_ASPECT_DEPTH_BIT, 0, {}};
  clear.clearValue.depthStencil = {0.0f, 0};
  VkClearRect rect{{{32, 0}, {32, 64}}, 0, 1};
  vkCmdClearAttachments(cb, 1, &clear, 1, &rect);
  vkCmdSetDepthCompareOp(cb, VK_COMPARE_OP_GREATER);
  vkCmdDraw(cb, 4, 1, 8, 0);
  vkCmdDraw(cb, 4, 1, 12, 0);
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {{0, 0, 32, 64, Rgba8(kRed)}, {32, 0, 64, 64, Rgba8(kGreen)}});
}

TEST_F(Graphics, DynamicRenderingWithClearAttachmentsScissorAndCulling) {
  PipelineOptions o;  // dynamic rendering
  o.dynamic = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE,
               VK_DYNAMIC_STATE_FRONT_FACE, VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY};
  VkPipeline pipeline = MakePipeline(o);
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 64, 64, 0, kRed), Rect(8, 8, 24, 24, 0, kGreen)});
  VkCommandBuffer cb = BeginCommands();
  ToColorAttachment(cb, color_);
  VkRenderingAttachmentInfo attachment{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  attachment.imageView = color_.view;
  attachment.imageLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachment.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachment.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachment.clearValue.color = {{0, 0, 1, 1}};
  VkRenderingInfo rendering{VK_STRUCTURE_TYPE_RENDERING_INFO};
  rendering.renderArea = {{0, 0}, {kWidth, kHeight}};
  rendering.layerCount = 1;
  rendering.colorAttachmentCount = 1;
  rendering.pColorAttachments = &attachment;
  vkCmdBeginRendering(cb, &rendering);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  VkViewport viewport{0, 0, kWidth, kHeight, 0, 1};
  vkCmdSetViewport(cb, 0, 1, &viewport);
  vkCmdSetPrimitiveTopology(cb, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_STRIP);
  // The strip's first triangle (x0,y0) (x1,y0) (x0,y1) turns clockwise on screen: with a
  // counter-clockwise front face, the strip is back-facing and BACK culling drops it.
  vkCmdSetFrontFace(cb, VK_FRONT_FACE_COUNTER_CLOCKWISE);
  vkCmdSetCullMode(cb, VK_CULL_MODE_BACK_BIT);
  VkRect2D full{{0, 0}, {kWidth, kHeight}};
  vkCmdSetScissor(cb, 0, 1, &full);
  vkCmdDraw(cb, 4, 1, 0, 0);  // culled
  vkCmdSetCullMode(cb, VK_CULL_MODE_FRONT_BIT);
  VkRect2D scissor{{40, 40}, {16, 8}};
  vkCmdSetScissor(cb, 0, 1, &scissor);
  vkCmdDraw(cb, 4, 1, 0, 0);  // red inside the scissor only
  vkCmdSetScissor(cb, 0, 1, &full);
  vkCmdSetFrontFace(cb, VK_FRONT_FACE_CLOCKWISE);
  vkCmdSetCullMode(cb, VK_CULL_MODE_BACK_BIT);
  vkCmdDraw(cb, 4, 1, 4, 0);  // front-facing now: green
  VkClearAttachment clear{VK_IMAGE_ASPECT_COLOR_BIT, 0, {}};
  clear.clearValue.color = {{1, 1, 1, 1}};
  VkClearRect rect{{{0, 60}, {64, 4}}, 0, 1};
  vkCmdClearAttachments(cb, 1, &clear, 1, &rect);
  vkCmdEndRendering(cb);
  ToTransferSource(cb, color_);
  ExpectImage(Finish(cb, color_), Rgba8(kBlue),
              {{40, 40, 56, 48, Rgba8(kRed)}, {8, 8, 24, 24, Rgba8(kGreen)}, {0, 60, 64, 64, Rgba8(kWhite)}});
}

// The indirect-draw tests' scene: a render pass on color_, the default pipeline, a red and a
// green rectangle as two strips of four vertices and an index buffer 0..3, recorded up to the
// draws (pass begun, pipeline, push constants and buffers bound).
class GraphicsIndirect : public Graphics {
 protected:
  VkCommandBuffer BeginIndirectScene() {
    VkRenderPass pass = MakeRenderPass(1, false);
    VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
    PipelineOptions o;
    o.render_pass = pass;
    VkPipeline pipeline = MakePipeline(o);
    vertices_ = VertexBuffer<4>({Rect(0, 0, 8, 8, 0, kRed), Rect(0, 16, 8, 24, 0, kGreen)});
    indices_ = MakeBuffer(64, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
    const uint16_t strip[4] = {0, 1, 2, 3};
    std::memcpy(indices_.mapped, strip, sizeof(strip));
    VkCommandBuffer cb = BeginCommands();
    BeginPass(cb, pass, framebuffer, 1);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    Push(cb, 0.5f, 0);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices_.buffer, &offset);
    vkCmdBindIndexBuffer(cb, indices_.buffer, 0, VK_INDEX_TYPE_UINT16);
    return cb;
  }
  Buffer vertices_, indices_;
};

TEST_F(GraphicsIndirect, IndirectDrawsReadTheirParametersWhenExecuted) {
  Buffer indirect = MakeBuffer(256, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  VkCommandBuffer cb = BeginIndirectScene();
  vkCmdDrawIndirect(cb, indirect.buffer, 0, 2, sizeof(VkDrawIndirectCommand));
  vkCmdDrawIndexedIndirect(cb, indirect.buffer, 64, 1, sizeof(VkDrawIndexedIndirectCommand));
  vkCmdEndRenderPass(cb);
  // Written after recording: the draws read them when they execute.
  const VkDrawIndirectCommand draws[2] = {{4, 1, 0, 0}, {4, 2, 4, 1}};  // red at 0; green at 16, 32
  std::memcpy(indirect.mapped, draws, sizeof(draws));
  const VkDrawIndexedIndirectCommand indexed{4, 1, 0, 4, 3};  // green (vertexOffset 4) at 48
  std::memcpy(static_cast<std::byte*>(indirect.mapped) + 64, &indexed, sizeof(indexed));
  ExpectImage(Finish(cb, color_), 0,
              {{0, 0, 8, 8, Rgba8(kRed)}, {16, 16, 24, 24, Rgba8(kGreen)}, {32, 16, 40, 24, Rgba8(kGreen)},
               {48, 16, 56, 24, Rgba8(kGreen)}});
}

// vkCmdDraw(Indexed)IndirectCount read their draw count from the count buffer when they execute
// and run min(count, maxDrawCount) draws: the third non-indexed command (count 2) and the second
// indexed one (maxDrawCount 1 of a count of 5) draw nothing.
class GraphicsIndirectCount : public GraphicsIndirect {
 protected:
  void RequestFeatures(VkPhysicalDeviceFeatures& f, VkPhysicalDeviceVulkan12Features& f12) override {
    GraphicsIndirect::RequestFeatures(f, f12);
    f12.drawIndirectCount = VK_TRUE;
  }
};

TEST_F(GraphicsIndirectCount, CountDrawsRunTheSmallerOfTheCountAndTheMaximum) {
  Buffer indirect = MakeBuffer(256, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  Buffer counts = MakeBuffer(16, VK_BUFFER_USAGE_INDIRECT_BUFFER_BIT);
  VkCommandBuffer cb = BeginIndirectScene();
  vkCmdDrawIndirectCount(cb, indirect.buffer, 0, counts.buffer, 0, 3, sizeof(VkDrawIndirectCommand));
  vkCmdDrawIndexedIndirectCount(cb, indirect.buffer, 64, counts.buffer, 4, 1, sizeof(VkDrawIndexedIndirectCommand));
  vkCmdEndRenderPass(cb);
  // Written after recording: the draws read commands and counts when they execute.
  const VkDrawIndirectCommand draws[3] = {{4, 1, 0, 0}, {4, 2, 4, 1}, {4, 1, 0, 3}};  // red 0; green 16, 32; red 48
  std::memcpy(indirect.mapped, draws, sizeof(draws));
  const VkDrawIndexedIndirectCommand indexed[2] = {{4, 1, 0, 4, 3}, {4, 1, 0, 0, 2}};  // green 48; red 32
  std::memcpy(static_cast<std::byte*>(indirect.mapped) + 64, indexed, sizeof(indexed));
  const uint32_t count_values[2] = {2, 5};
  std::memcpy(counts.mapped, count_values, sizeof(count_values));
  ExpectImage(Finish(cb, color_), 0,
              {{0, 0, 8, 8, Rgba8(kRed)}, {16, 16, 24, 24, Rgba8(kGreen)}, {32, 16, 40, 24, Rgba8(kGreen)},
               {48, 16, 56, 24, Rgba8(kGreen)}});
}

TEST_F(Graphics, TwoSubpassesImagelessFramebufferAndSecondaryCommandBuffers) {
  VkRenderPass pass = MakeRenderPass(2, false);
  Image second = MakeImage(VK_FORMAT_R8G8B8A8_UNORM,
                           VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                           VK_IMAGE_ASPECT_COLOR_BIT);
  // Imageless: the framebuffer knows formats and usages; the views come at vkCmdBeginRenderPass.
  const VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkFramebufferAttachmentImageInfo image_infos[2] = {{VK_STRUCTURE_TYPE_FRAMEBUFFER_ATTACHMENT_IMAGE_INFO},
                                                     {VK_STRUCTURE_TYPE_FRAMEBUFFER_ATTACHMENT_IMAGE_INFO}};
  for (auto& info : image_infos) {
    info.usage = VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
    info.width = kWidth;
    info.height = kHeight;
    info.layerCount = 1;
    info.viewFormatCount = 1;
    info.pViewFormats = &format;
  }
  VkFramebufferAttachmentsCreateInfo attachments_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_ATTACHMENTS_CREATE_INFO};
  attachments_info.attachmentImageInfoCount = 2;
  attachments_info.pAttachmentImageInfos = image_infos;
  VkFramebufferCreateInfo fb_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb_info.pNext = &attachments_info;
  fb_info.flags = VK_FRAMEBUFFER_CREATE_IMAGELESS_BIT;
  fb_info.renderPass = pass;
  fb_info.attachmentCount = 2;
  fb_info.width = kWidth;
  fb_info.height = kHeight;
  fb_info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  ASSERT_EQ(vkCreateFramebuffer(device_, &fb_info, nullptr, &framebuffer), VK_SUCCESS);
  framebuffers_.push_back(framebuffer);
  PipelineOptions o;
  o.render_pass = pass;
  VkPipeline first_pipeline = MakePipeline(o);
  o.subpass = 1;
  VkPipeline second_pipeline = MakePipeline(o);
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 32, 32, 0, kRed), Rect(32, 32, 64, 64, 0, kGreen)});
  // Subpass 1 is recorded in a secondary command buffer that continues the render pass.
  VkCommandBufferAllocateInfo allocate{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  allocate.commandPool = pool_;
  allocate.level = VK_COMMAND_BUFFER_LEVEL_SECONDARY;
  allocate.commandBufferCount = 1;
  VkCommandBuffer secondary;
  ASSERT_EQ(vkAllocateCommandBuffers(device_, &allocate, &secondary), VK_SUCCESS);
  VkCommandBufferInheritanceInfo inheritance{VK_STRUCTURE_TYPE_COMMAND_BUFFER_INHERITANCE_INFO};
  inheritance.renderPass = pass;
  inheritance.subpass = 1;
  VkCommandBufferBeginInfo secondary_begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  secondary_begin.flags = VK_COMMAND_BUFFER_USAGE_RENDER_PASS_CONTINUE_BIT;
  secondary_begin.pInheritanceInfo = &inheritance;
  ASSERT_EQ(vkBeginCommandBuffer(secondary, &secondary_begin), VK_SUCCESS);
  VkDeviceSize offset = 0;
  vkCmdBindPipeline(secondary, VK_PIPELINE_BIND_POINT_GRAPHICS, second_pipeline);
  Push(secondary, 0, 0);
  vkCmdBindVertexBuffers(secondary, 0, 1, &vertices.buffer, &offset);
  vkCmdDraw(secondary, 4, 1, 4, 0);
  ASSERT_EQ(vkEndCommandBuffer(secondary), VK_SUCCESS);

  VkCommandBuffer cb = BeginCommands();
  const VkImageView views[2] = {color_.view, second.view};
  VkRenderPassAttachmentBeginInfo attachment_begin{VK_STRUCTURE_TYPE_RENDER_PASS_ATTACHMENT_BEGIN_INFO};
  attachment_begin.attachmentCount = 2;
  attachment_begin.pAttachments = views;
  BeginPass(cb, pass, framebuffer, 2, false, &attachment_begin);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, first_pipeline);
  Push(cb, 0, 0);
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdDraw(cb, 4, 1, 0, 0);
  vkCmdNextSubpass(cb, VK_SUBPASS_CONTENTS_SECONDARY_COMMAND_BUFFERS);
  vkCmdExecuteCommands(cb, 1, &secondary);
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {{0, 0, 32, 32, Rgba8(kRed)}});
  VkCommandBuffer copy = BeginCommands();
  ExpectImage(Finish(copy, second), 0, {{32, 32, 64, 64, Rgba8(kGreen)}});
}

TEST_F(Graphics, PipelineStatisticsCountTheDraw) {
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  VkPipeline pipeline = MakePipeline(o);
  // A 16x8 rectangle drawn as an indexed strip whose indices repeat a vertex: 5 indices, 4
  // distinct vertices, 3 triangles (one of them degenerate).
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 16, 8, 0, kRed)});
  Buffer indices = MakeBuffer(64, VK_BUFFER_USAGE_INDEX_BUFFER_BIT);
  const uint16_t strip[5] = {0, 1, 2, 3, 3};
  std::memcpy(indices.mapped, strip, sizeof(strip));
  VkQueryPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
  pool_info.queryType = VK_QUERY_TYPE_PIPELINE_STATISTICS;
  pool_info.queryCount = 1;
  pool_info.pipelineStatistics = VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_VERTICES_BIT |
                                 VK_QUERY_PIPELINE_STATISTIC_INPUT_ASSEMBLY_PRIMITIVES_BIT |
                                 VK_QUERY_PIPELINE_STATISTIC_VERTEX_SHADER_INVOCATIONS_BIT |
                                 VK_QUERY_PIPELINE_STATISTIC_CLIPPING_INVOCATIONS_BIT |
                                 VK_QUERY_PIPELINE_STATISTIC_FRAGMENT_SHADER_INVOCATIONS_BIT;
  VkQueryPool queries;
  ASSERT_EQ(vkCreateQueryPool(device_, &pool_info, nullptr, &queries), VK_SUCCESS);
  VkCommandBuffer cb = BeginCommands();
  vkCmdResetQueryPool(cb, queries, 0, 1);
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBeginQuery(cb, queries, 0, 0);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdBindIndexBuffer(cb, indices.buffer, 0, VK_INDEX_TYPE_UINT16);
  vkCmdDrawIndexed(cb, 5, 1, 0, 0, 0);
  vkCmdEndQuery(cb, queries, 0);
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {{0, 0, 16, 8, Rgba8(kRed)}});
  uint64_t values[5] = {};
  ASSERT_EQ(vkGetQueryPoolResults(device_, queries, 0, 1, sizeof(values), values, sizeof(values),
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
            VK_SUCCESS);
  vkDestroyQueryPool(device_, queries, nullptr);
  EXPECT_EQ(values[0], 5u);  // input assembly vertices
  EXPECT_EQ(values[1], 3u);  // input assembly primitives
  // Vertex shader invocations: vksim shades each distinct index once (the spec allows fewer
  // invocations than indices when they repeat); clipping invocations: every primitive; fragment
  // invocations: the covered pixels (vksim counts no helpers). Other drivers may count otherwise.
  if (OnVksim()) {
    EXPECT_EQ(values[2], 4u);
    EXPECT_EQ(values[3], 3u);
    EXPECT_EQ(values[4], 16u * 8u);
  } else {
    EXPECT_GE(values[2], 4u);
    EXPECT_GE(values[4], 16u * 8u);
  }
}

TEST_F(Graphics, SkipsOffGivesBitIdenticalImages) {
  // Many overlapping, blended, partly clipped triangles with edges at odd angles: tiles rejected
  // or covered whole are decided from corners with skips on and pixel by pixel with them off.
  VkRenderPass pass = MakeRenderPass(1, false);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  PipelineOptions o;
  o.render_pass = pass;
  o.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  o.additive_blend = true;
  VkPipeline pipeline = MakePipeline(o);
  std::vector<std::array<Vertex, 3>> triangles;
  uint32_t seed = 12345;
  auto next = [&] {
    seed = seed * 1664525u + 1013904223u;
    return static_cast<float>(seed >> 8) / static_cast<float>(1u << 24);
  };
  for (int i = 0; i < 200; ++i) {
    std::array<Vertex, 3> t;
    for (Vertex& v : t) v = {next() * 3 - 1.5f, next() * 3 - 1.5f, 0, next() * 0.1f, next() * 0.1f, next() * 0.1f, 0.05f};
    triangles.push_back(t);
  }
  Buffer vertices = VertexBuffer<3>(triangles);
  auto render = [&](const char* skips) {
    setenv("VKSIM_GRAPHICS_SKIPS", skips, 1);
    VkCommandBuffer cb = BeginCommands();
    BeginPass(cb, pass, framebuffer, 1);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    Push(cb, 0, 0);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
    vkCmdDraw(cb, static_cast<uint32_t>(triangles.size() * 3), 1, 0, 0);
    vkCmdEndRenderPass(cb);
    std::vector<uint32_t> pixels = Finish(cb, color_);
    unsetenv("VKSIM_GRAPHICS_SKIPS");
    return pixels;
  };
  const std::vector<uint32_t> on = render("on");
  const std::vector<uint32_t> off = render("off");
  EXPECT_TRUE(on == off) << "the image changed when skips were turned off";
  uint32_t touched = 0;
  for (uint32_t p : on) touched += p != 0 ? 1 : 0;
  EXPECT_GT(touched, kWidth * kHeight / 2);  // the scene is not empty
}

TEST_F(Graphics, WhatCannotBeRenderedIsRefusedByName) {
  if (ValidationRequested() || !OnVksim()) GTEST_SKIP() << "asks for features vksim does not offer";
  VkRenderPass pass = MakeRenderPass(1, false);
  VkPipeline pipeline = VK_NULL_HANDLE;
  PipelineOptions o;
  o.render_pass = pass;
  o.polygon_mode = VK_POLYGON_MODE_FILL_RECTANGLE_NV;
  EXPECT_EQ(TryPipeline(o, &pipeline), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "polygon mode")) << Joined(DriverMessages());
  o = PipelineOptions{};
  o.render_pass = pass;
  o.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST_WITH_ADJACENCY;
  EXPECT_EQ(TryPipeline(o, &pipeline), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "line lists with adjacency are not rasterized"));
  // Sample counts past 4 are refused with the render pass.
  VkAttachmentDescription attachment{};
  attachment.format = VK_FORMAT_R8G8B8A8_UNORM;
  attachment.samples = VK_SAMPLE_COUNT_8_BIT;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkRenderPassCreateInfo info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  info.attachmentCount = 1;
  info.pAttachments = &attachment;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  VkRenderPass multisampled = reinterpret_cast<VkRenderPass>(uintptr_t{1});
  EXPECT_EQ(vkCreateRenderPass(device_, &info, nullptr, &multisampled), VK_ERROR_FEATURE_NOT_PRESENT);
  EXPECT_EQ(multisampled, VK_NULL_HANDLE);
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "vksim renders 1, 2 or 4"));
  // A topology only dynamic state chose is refused at the draw, which is skipped.
  o = PipelineOptions{};
  o.render_pass = pass;
  o.dynamic = {VK_DYNAMIC_STATE_PRIMITIVE_TOPOLOGY};
  VkPipeline dynamic_topology = MakePipeline(o);
  VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view});
  Buffer vertices = VertexBuffer<4>({Rect(0, 0, 64, 64, 0, kRed)});
  VkCommandBuffer cb = BeginCommands();
  BeginPass(cb, pass, framebuffer, 1);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, dynamic_topology);
  Push(cb, 0, 0);
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
  vkCmdSetPrimitiveTopology(cb, VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST_WITH_ADJACENCY);
  vkCmdDraw(cb, 4, 1, 0, 0);
  vkCmdEndRenderPass(cb);
  ExpectImage(Finish(cb, color_), 0, {});
  EXPECT_TRUE(DriverSaid("vksim-unsupported", "triangle lists with adjacency are not rasterized (no geometry or "
                                              "tessellation shaders); the draw is skipped"));
}

}  // namespace
}  // namespace vksim::test
