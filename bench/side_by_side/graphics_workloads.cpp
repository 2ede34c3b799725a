// The rendering workloads of vksim-bench (issue 13): each renders into an RGBA8 image in a render
// pass, copies it to a host buffer and is checked against a CPU result that needs no rasterizer:
//   triangle        the thesis's triangle, 256x256: exactly 32768 red pixels (no pixel centre on
//                   an edge, so the fill rule does not matter)
//   scene_depth     N triangles (N/2 axis-aligned rectangles on whole pixels, random sizes, depths
//                   and colors, drawn in random depth order) with depth test LESS into a D32
//                   attachment: the nearest rectangle's color at every pixel
//   scene_textured  a grid of quads (N triangles, shared edges) covering the image, textured
//                   with NEAREST from a texture a quarter the image's side: every pixel is the
//                   texel under it (pixel centres map to texel coordinates k + 1/8 ... k + 7/8,
//                   far from texel edges)
// Geometry lives in one vertex buffer and one 32-bit index buffer; one indexed draw per
// workload. The timed part is the submission: render pass, draw, copy.
#include "side_by_side/graphics_workloads.h"

#include <algorithm>
#include <cstring>

namespace bench {
namespace {

struct Vertex {
  float x, y, z;
  float r, g, b;
  float u, v;
};

uint32_t Hash(uint32_t x) {
  x ^= x >> 16;
  x *= 0x85ebca6bu;
  x ^= x >> 13;
  x *= 0xc2b2ae35u;
  x ^= x >> 16;
  return x;
}

uint32_t Pack(float r, float g, float b) {
  auto c = [](float v) { return static_cast<uint32_t>(v * 255.0f + 0.5f); };
  return c(r) | c(g) << 8 | c(b) << 16 | 0xffu << 24;
}

// Objects of one rendering workload; destroyed by the harness (Harness::Defer).
struct Target {
  VkImage color = VK_NULL_HANDLE, depth = VK_NULL_HANDLE, texture = VK_NULL_HANDLE;
  VkImageView color_view = VK_NULL_HANDLE, depth_view = VK_NULL_HANDLE, texture_view = VK_NULL_HANDLE;
  VkRenderPass pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkDescriptorPool pool = VK_NULL_HANDLE;
  VkDescriptorSet set = VK_NULL_HANDLE;
  VkSampler sampler = VK_NULL_HANDLE;
};

void CreateImage(Harness& h, VkFormat format, uint32_t w, uint32_t hgt, VkImageUsageFlags usage,
                 VkImageAspectFlags aspect, VkImage* image, VkImageView* view) {
  VkDevice device = h.device();
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {w, hgt, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  BENCH_CHECK(vkCreateImage(device, &info, nullptr, image));
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, *image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = h.MemoryTypeFor(req.memoryTypeBits);
  VkDeviceMemory memory;
  BENCH_CHECK(vkAllocateMemory(device, &alloc, nullptr, &memory));
  BENCH_CHECK(vkBindImageMemory(device, *image, memory, 0));
  VkImageViewCreateInfo view_info{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view_info.image = *image;
  view_info.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view_info.format = format;
  view_info.subresourceRange = {aspect, 0, 1, 0, 1};
  BENCH_CHECK(vkCreateImageView(device, &view_info, nullptr, view));
  h.Defer([device, image = *image, memory, view = *view] {
    vkDestroyImageView(device, view, nullptr);
    vkDestroyImage(device, image, nullptr);
    vkFreeMemory(device, memory, nullptr);
  });
}

struct SceneDesc {
  uint32_t size = 0;
  bool depth = false;
  uint32_t texture_size = 0;  // 0: no texture
  const char* vertex_shader = nullptr;
  const char* fragment_shader = nullptr;
  uint32_t vertex_floats = 0;  // 3 (position) or 8 (Vertex)
};

Target CreateTarget(Harness& h, const SceneDesc& d) {
  VkDevice device = h.device();
  Target t;
  CreateImage(h, VK_FORMAT_R8G8B8A8_UNORM, d.size, d.size,
              VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
              &t.color, &t.color_view);
  if (d.depth) {
    CreateImage(h, VK_FORMAT_D32_SFLOAT, d.size, d.size, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                VK_IMAGE_ASPECT_DEPTH_BIT, &t.depth, &t.depth_view);
  }
  VkAttachmentDescription attachments[2] = {};
  for (auto& a : attachments) {
    a.samples = VK_SAMPLE_COUNT_1_BIT;
    a.loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    a.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    a.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    a.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    a.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  }
  attachments[0].format = VK_FORMAT_R8G8B8A8_UNORM;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  attachments[1].format = VK_FORMAT_D32_SFLOAT;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  if (d.depth) subpass.pDepthStencilAttachment = &depth_ref;
  VkSubpassDependency dependency{0, VK_SUBPASS_EXTERNAL, VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT,
                                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT,
                                 VK_ACCESS_TRANSFER_READ_BIT, 0};
  VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass.attachmentCount = d.depth ? 2 : 1;
  pass.pAttachments = attachments;
  pass.subpassCount = 1;
  pass.pSubpasses = &subpass;
  pass.dependencyCount = 1;
  pass.pDependencies = &dependency;
  BENCH_CHECK(vkCreateRenderPass(device, &pass, nullptr, &t.pass));
  const VkImageView views[2] = {t.color_view, t.depth_view};
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = t.pass;
  fb.attachmentCount = d.depth ? 2 : 1;
  fb.pAttachments = views;
  fb.width = fb.height = d.size;
  fb.layers = 1;
  BENCH_CHECK(vkCreateFramebuffer(device, &fb, nullptr, &t.framebuffer));

  VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT,
                                       nullptr};
  VkDescriptorSetLayoutCreateInfo set_info{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  set_info.bindingCount = d.texture_size > 0 ? 1 : 0;
  set_info.pBindings = &binding;
  BENCH_CHECK(vkCreateDescriptorSetLayout(device, &set_info, nullptr, &t.set_layout));
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = 1;
  layout.pSetLayouts = &t.set_layout;
  BENCH_CHECK(vkCreatePipelineLayout(device, &layout, nullptr, &t.layout));

  VkShaderModule modules[2];
  const char* names[2] = {d.vertex_shader, d.fragment_shader};
  for (int i = 0; i < 2; ++i) {
    const std::vector<uint32_t> words = h.LoadSpirv(names[i]);
    VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    info.codeSize = words.size() * 4;
    info.pCode = words.data();
    BENCH_CHECK(vkCreateShaderModule(device, &info, nullptr, &modules[i]));
  }
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  for (int i = 0; i < 2; ++i) {
    stages[i].module = modules[i];
    stages[i].pName = "main";
  }
  VkVertexInputBindingDescription vertex_binding{0, d.vertex_floats * 4, VK_VERTEX_INPUT_RATE_VERTEX};
  const VkVertexInputAttributeDescription attributes[3] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                           {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12},
                                                           {2, 0, VK_FORMAT_R32G32_SFLOAT, 24}};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &vertex_binding;
  vertex_input.vertexAttributeDescriptionCount = d.vertex_floats == 3 ? 1 : 3;
  vertex_input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  const VkViewport viewport{0, 0, float(d.size), float(d.size), 0, 1};
  const VkRect2D scissor{{0, 0}, {d.size, d.size}};
  VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.lineWidth = 1;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = depth.depthWriteEnable = d.depth ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  depth.maxDepthBounds = 1;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blend_attachment;
  VkGraphicsPipelineCreateInfo info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  info.stageCount = 2;
  info.pStages = stages;
  info.pVertexInputState = &vertex_input;
  info.pInputAssemblyState = &assembly;
  info.pViewportState = &viewport_state;
  info.pRasterizationState = &raster;
  info.pMultisampleState = &multisample;
  info.pDepthStencilState = &depth;
  info.pColorBlendState = &blend;
  info.layout = t.layout;
  info.renderPass = t.pass;
  const VkResult created = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &t.pipeline);
  for (VkShaderModule m : modules) vkDestroyShaderModule(device, m, nullptr);
  BENCH_CHECK(created);

  if (d.texture_size > 0) {
    CreateImage(h, VK_FORMAT_R8G8B8A8_UNORM, d.texture_size, d.texture_size,
                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT, &t.texture,
                &t.texture_view);
    VkSamplerCreateInfo sampler{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
    sampler.magFilter = sampler.minFilter = VK_FILTER_NEAREST;
    sampler.addressModeU = sampler.addressModeV = sampler.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    BENCH_CHECK(vkCreateSampler(device, &sampler, nullptr, &t.sampler));
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
    VkDescriptorPoolCreateInfo pool{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    pool.maxSets = 1;
    pool.poolSizeCount = 1;
    pool.pPoolSizes = &size;
    BENCH_CHECK(vkCreateDescriptorPool(device, &pool, nullptr, &t.pool));
    VkDescriptorSetAllocateInfo alloc{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
    alloc.descriptorPool = t.pool;
    alloc.descriptorSetCount = 1;
    alloc.pSetLayouts = &t.set_layout;
    BENCH_CHECK(vkAllocateDescriptorSets(device, &alloc, &t.set));
    VkDescriptorImageInfo image{t.sampler, t.texture_view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
    write.dstSet = t.set;
    write.descriptorCount = 1;
    write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    write.pImageInfo = &image;
    vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
  }
  h.Defer([device, t] {
    vkDestroySampler(device, t.sampler, nullptr);
    vkDestroyDescriptorPool(device, t.pool, nullptr);
    vkDestroyPipeline(device, t.pipeline, nullptr);
    vkDestroyPipelineLayout(device, t.layout, nullptr);
    vkDestroyDescriptorSetLayout(device, t.set_layout, nullptr);
    vkDestroyFramebuffer(device, t.framebuffer, nullptr);
    vkDestroyRenderPass(device, t.pass, nullptr);
  });
  return t;
}

// Records: (texture upload,) render pass with one indexed draw, copy of the color image.
VkCommandBuffer RecordScene(Harness& h, const Target& t, const SceneDesc& d, const HostBuffer& vertices,
                            const HostBuffer& indices, uint32_t index_count, const HostBuffer* texels,
                            const HostBuffer& pixels) {
  return h.Record([&](VkCommandBuffer cb) {
    if (texels != nullptr) {
      VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
      barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
      barrier.image = t.texture;
      barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
      barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
      barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      barrier.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                           nullptr, 1, &barrier);
      VkBufferImageCopy region{};
      region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
      region.imageExtent = {d.texture_size, d.texture_size, 1};
      vkCmdCopyBufferToImage(cb, texels->buffer, t.texture, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
      barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
      barrier.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
      barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
      barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
      vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr,
                           0, nullptr, 1, &barrier);
    }
    VkClearValue clears[2];
    clears[0].color = {{0, 0, 0, 1}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
    begin.renderPass = t.pass;
    begin.framebuffer = t.framebuffer;
    begin.renderArea = {{0, 0}, {d.size, d.size}};
    begin.clearValueCount = d.depth ? 2 : 1;
    begin.pClearValues = clears;
    vkCmdBeginRenderPass(cb, &begin, VK_SUBPASS_CONTENTS_INLINE);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, t.pipeline);
    if (t.set != VK_NULL_HANDLE) {
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, t.layout, 0, 1, &t.set, 0, nullptr);
    }
    const VkDeviceSize zero = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &zero);
    vkCmdBindIndexBuffer(cb, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
    vkCmdDrawIndexed(cb, index_count, 1, 0, 0, 0);
    vkCmdEndRenderPass(cb);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {d.size, d.size, 1};
    vkCmdCopyImageToBuffer(cb, t.color, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, pixels.buffer, 1, &region);
    VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
    to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
    to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
    vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr,
                         0, nullptr);
  });
}

std::string ComparePixels(const HostBuffer& pixels, const std::vector<uint32_t>& expected) {
  uint64_t wrong = 0, first = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (pixels.As<uint32_t>()[i] != expected[i] && wrong++ == 0) first = i;
  }
  if (wrong == 0) return "";
  return std::to_string(wrong) + " of " + std::to_string(expected.size()) + " pixels differ, first " +
         std::to_string(first);
}

HostBuffer Upload(Harness& h, const void* data, size_t bytes) {
  HostBuffer b = h.CreateBuffer(bytes);
  std::memcpy(b.mapped, data, bytes);
  return b;
}

}  // namespace

bool IsGraphicsWorkload(const std::string& name) {
  return name == "triangle" || name == "scene_depth" || name == "scene_textured";
}

PreparedWorkload PrepareGraphics(Harness& h, const std::string& name, const GraphicsSizes& sizes) {
  PreparedWorkload prepared;
  std::vector<float> vertex_data;
  std::vector<uint32_t> indices;
  std::vector<uint32_t> expected;
  std::vector<uint32_t> texels;
  SceneDesc d;
  if (name == "triangle") {
    d = {256, false, 0, "thesis_triangle.vert", "thesis_triangle.frag", 3};
    vertex_data = {0, -1, 0, 1, 1, 0, -1, 1, 0};
    indices = {0, 1, 2};
    expected.resize(256 * 256);
    for (uint32_t y = 0; y < 256; ++y) {
      for (uint32_t x = 0; x < 256; ++x) {
        const bool inside = 2 * x + 1 < 4 * y + 2 && 4 * y + 2 < 1023 - 2 * x;
        expected[y * 256 + x] = inside ? 0xff0000ffu : 0xff000000u;
      }
    }
  } else if (name == "scene_depth") {
    d = {sizes.scene, true, 0, "bench_scene.vert", "bench_scene.frag", 8};
    const uint32_t rects = sizes.triangles / 2, n = sizes.scene;
    expected.assign(size_t{n} * n, Pack(0, 0, 0));
    std::vector<float> nearest(expected.size(), 1.0f);
    for (uint32_t r = 0; r < rects; ++r) {
      const uint32_t w = 2 + Hash(r * 7) % (n / 16), hh = 2 + Hash(r * 7 + 1) % (n / 16);
      const uint32_t x0 = Hash(r * 7 + 2) % (n - w), y0 = Hash(r * 7 + 3) % (n - hh);
      // Every rectangle its own depth, at least 1 / (rects + 2) from any other, so that rounding
      // in the interpolation of a constant depth can never reorder two of them.
      const float z = static_cast<float>(1 + (uint64_t{r} * 7919u) % rects) / static_cast<float>(rects + 2);
      const float cr = static_cast<float>(Hash(r * 7 + 5) % 256) / 255.0f, cg = static_cast<float>(Hash(r * 7 + 6) % 256) / 255.0f;
      const uint32_t base = static_cast<uint32_t>(vertex_data.size() / 8);
      auto ndc = [n](uint32_t p) { return 2.0f * static_cast<float>(p) / static_cast<float>(n) - 1.0f; };
      for (auto [px, py] : {std::pair{x0, y0}, std::pair{x0 + w, y0}, std::pair{x0, y0 + hh}, std::pair{x0 + w, y0 + hh}}) {
        vertex_data.insert(vertex_data.end(), {ndc(px), ndc(py), z, cr, cg, 0.5f, 0, 0});
      }
      indices.insert(indices.end(), {base, base + 1, base + 2, base + 1, base + 3, base + 2});
      const uint32_t color = Pack(cr, cg, 0.5f);
      for (uint32_t y = y0; y < y0 + hh; ++y) {
        for (uint32_t x = x0; x < x0 + w; ++x) {
          // LESS: an equal depth drawn later does not replace the earlier one.
          if (z < nearest[size_t{y} * n + x]) {
            nearest[size_t{y} * n + x] = z;
            expected[size_t{y} * n + x] = color;
          }
        }
      }
    }
  } else if (name == "scene_textured") {
    const uint32_t n = sizes.textured;
    d = {n, false, n / 4, "bench_scene.vert", "bench_textured.frag", 8};
    const uint32_t t = n / 4;
    texels.resize(size_t{t} * t);
    for (uint32_t i = 0; i < texels.size(); ++i) texels[i] = Hash(i) | 0xff000000u;
    // A grid of g x g cells over the image, 2 g^2 triangles.
    uint32_t g = 1;
    while (2 * (g + 1) * (g + 1) <= sizes.triangles) ++g;
    for (uint32_t j = 0; j <= g; ++j) {
      for (uint32_t i = 0; i <= g; ++i) {
        const float u = static_cast<float>(i) / static_cast<float>(g), v = static_cast<float>(j) / static_cast<float>(g);
        vertex_data.insert(vertex_data.end(), {2 * u - 1, 2 * v - 1, 0.5f, 1, 1, 1, u, v});
      }
    }
    for (uint32_t j = 0; j < g; ++j) {
      for (uint32_t i = 0; i < g; ++i) {
        const uint32_t a = j * (g + 1) + i, b = a + 1, c = a + g + 1, e = c + 1;
        indices.insert(indices.end(), {a, b, c, b, e, c});
      }
    }
    expected.resize(size_t{n} * n);
    for (uint32_t y = 0; y < n; ++y) {
      for (uint32_t x = 0; x < n; ++x) expected[size_t{y} * n + x] = texels[size_t{y / 4} * t + x / 4];
    }
  } else {
    throw BenchError("unknown workload " + name);
  }
  const Target target = CreateTarget(h, d);
  const HostBuffer vertices = Upload(h, vertex_data.data(), vertex_data.size() * 4);
  const HostBuffer index_buffer = Upload(h, indices.data(), indices.size() * 4);
  const HostBuffer pixels = h.CreateBuffer(size_t{d.size} * d.size * 4);
  HostBuffer texel_buffer;
  if (!texels.empty()) texel_buffer = Upload(h, texels.data(), texels.size() * 4);
  prepared.commands = RecordScene(h, target, d, vertices, index_buffer, static_cast<uint32_t>(indices.size()),
                                  texels.empty() ? nullptr : &texel_buffer, pixels);
  prepared.check = [pixels, expected] { return ComparePixels(pixels, expected); };
  prepared.invocations = size_t{d.size} * d.size;  // pixels of the target
  prepared.lane_ops = 0;
  return prepared;
}

}  // namespace bench
