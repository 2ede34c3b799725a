// An ordinary headless rendering program, written the way an outside application renders
// off-screen: it shares no code with vksim or its samples, asks for Vulkan 1.0, embeds its
// SPIR-V, and uses a render pass with a color and a depth attachment, a vertex buffer and a
// 16-bit index buffer in one memory object, a graphics pipeline with depth testing and back-face
// culling, one indexed draw, and a copy of the color image into a buffer that it reads on the
// host. The scene: three overlapping rectangles of solid colors at different depths, drawn
// farthest first except the last (so the depth test must reject part of it), plus a rectangle
// wound the other way round (culled). Rectangles lie on whole pixels, so the expected image is
// exact; every pixel is checked. It runs on vksim, under the validation layer (enabled from
// outside, as a user would), and on another driver through VK_DRIVER_FILES.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <vector>

#include "headless_render_frag_spv.h"  // kHeadlessRenderFragSpv (glslangValidator --vn)
#include "headless_render_vert_spv.h"  // kHeadlessRenderVertSpv

namespace {

constexpr uint32_t kWidth = 160, kHeight = 120;

#define CHECK_VK(call)                                                           \
  do {                                                                           \
    const VkResult r_ = (call);                                                  \
    if (r_ != VK_SUCCESS) {                                                      \
      std::fprintf(stderr, "%s failed: %d\n", #call, static_cast<int>(r_));      \
      std::exit(1);                                                              \
    }                                                                            \
  } while (0)

struct Vertex {
  float x, y, z;  // pixels, depth
  float r, g, b;
};

struct Rectangle {
  int x0, y0, x1, y1;
  float z;
  float r, g, b;
  bool clockwise;  // wound the other way: back-facing, culled
};

// Farthest first, then a near one, then a far one drawn last that the depth test must clip.
const Rectangle kScene[] = {
    {10, 10, 150, 110, 0.9f, 0, 0, 1, false},  // blue backdrop
    {40, 30, 120, 90, 0.5f, 0, 1, 0, false},   // green, nearer
    {20, 60, 80, 100, 0.2f, 1, 0, 0, false},   // red, nearest
    {0, 0, 100, 50, 0.7f, 1, 1, 0, false},     // yellow, between blue and green: drawn last
    {100, 0, 160, 40, 0.1f, 1, 1, 1, true},    // white, back-facing: culled
};

uint32_t Pack(float r, float g, float b) {
  auto c = [](float v) { return static_cast<uint32_t>(v * 255.0f + 0.5f); };
  return c(r) | c(g) << 8 | c(b) << 16 | 0xffu << 24;
}

uint32_t FindMemory(const VkPhysicalDeviceMemoryProperties& props, uint32_t bits, VkMemoryPropertyFlags want) {
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if ((bits & (1u << i)) && (props.memoryTypes[i].propertyFlags & want) == want) return i;
  }
  std::fprintf(stderr, "no memory type with flags 0x%x\n", want);
  std::exit(1);
}

VkShaderModule Module(VkDevice device, const uint32_t* words, size_t bytes) {
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = bytes;
  info.pCode = words;
  VkShaderModule module;
  CHECK_VK(vkCreateShaderModule(device, &info, nullptr, &module));
  return module;
}

}  // namespace

int main() {
  VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
  app.pApplicationName = "headless_render";
  app.apiVersion = VK_API_VERSION_1_0;
  VkInstanceCreateInfo instance_info{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
  instance_info.pApplicationInfo = &app;
  VkInstance instance;
  CHECK_VK(vkCreateInstance(&instance_info, nullptr, &instance));
  uint32_t count = 1;
  VkPhysicalDevice physical;
  VkResult enumerated = vkEnumeratePhysicalDevices(instance, &count, &physical);
  if ((enumerated != VK_SUCCESS && enumerated != VK_INCOMPLETE) || count == 0) {
    std::fprintf(stderr, "no Vulkan device\n");
    return 1;
  }
  VkPhysicalDeviceProperties properties;
  vkGetPhysicalDeviceProperties(physical, &properties);
  std::printf("device: %s\n", properties.deviceName);
  uint32_t family_count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, nullptr);
  std::vector<VkQueueFamilyProperties> families(family_count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &family_count, families.data());
  uint32_t family = family_count;
  for (uint32_t i = 0; i < family_count && family == family_count; ++i) {
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) family = i;
  }
  if (family == family_count) {
    std::fprintf(stderr, "no graphics queue\n");
    return 1;
  }
  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queue_info{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  queue_info.queueFamilyIndex = family;
  queue_info.queueCount = 1;
  queue_info.pQueuePriorities = &priority;
  VkDeviceCreateInfo device_info{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  device_info.queueCreateInfoCount = 1;
  device_info.pQueueCreateInfos = &queue_info;
  VkDevice device;
  CHECK_VK(vkCreateDevice(physical, &device_info, nullptr, &device));
  VkQueue queue;
  vkGetDeviceQueue(device, family, 0, &queue);
  VkPhysicalDeviceMemoryProperties memory_props;
  vkGetPhysicalDeviceMemoryProperties(physical, &memory_props);

  // Depth format: the first of the two the spec lets an application rely on most.
  VkFormat depth_format = VK_FORMAT_D32_SFLOAT;
  VkFormatProperties format_props;
  vkGetPhysicalDeviceFormatProperties(physical, depth_format, &format_props);
  if (!(format_props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT)) {
    depth_format = VK_FORMAT_D16_UNORM;
  }

  // Images: color (copied out afterwards) and depth.
  VkImage images[2];
  VkDeviceMemory image_memory[2];
  VkImageView views[2];
  const VkFormat formats[2] = {VK_FORMAT_R8G8B8A8_UNORM, depth_format};
  const VkImageUsageFlags usages[2] = {VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                       VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT};
  const VkImageAspectFlags aspects[2] = {VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_ASPECT_DEPTH_BIT};
  for (int i = 0; i < 2; ++i) {
    VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
    info.imageType = VK_IMAGE_TYPE_2D;
    info.format = formats[i];
    info.extent = {kWidth, kHeight, 1};
    info.mipLevels = 1;
    info.arrayLayers = 1;
    info.samples = VK_SAMPLE_COUNT_1_BIT;
    info.tiling = VK_IMAGE_TILING_OPTIMAL;
    info.usage = usages[i];
    CHECK_VK(vkCreateImage(device, &info, nullptr, &images[i]));
    VkMemoryRequirements req;
    vkGetImageMemoryRequirements(device, images[i], &req);
    VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    alloc.allocationSize = req.size;
    alloc.memoryTypeIndex = FindMemory(memory_props, req.memoryTypeBits, 0);
    CHECK_VK(vkAllocateMemory(device, &alloc, nullptr, &image_memory[i]));
    CHECK_VK(vkBindImageMemory(device, images[i], image_memory[i], 0));
    VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    view.image = images[i];
    view.viewType = VK_IMAGE_VIEW_TYPE_2D;
    view.format = formats[i];
    view.subresourceRange = {aspects[i], 0, 1, 0, 1};
    CHECK_VK(vkCreateImageView(device, &view, nullptr, &views[i]));
  }

  // Buffers in one host-visible memory object: vertices, indices, the readback.
  std::vector<Vertex> vertices;
  std::vector<uint16_t> indices;
  for (const Rectangle& r : kScene) {
    const uint16_t base = static_cast<uint16_t>(vertices.size());
    const float x0 = float(r.x0), x1 = float(r.x1), y0 = float(r.y0), y1 = float(r.y1);
    vertices.push_back({x0, y0, r.z, r.r, r.g, r.b});
    vertices.push_back({x1, y0, r.z, r.r, r.g, r.b});
    vertices.push_back({x1, y1, r.z, r.r, r.g, r.b});
    vertices.push_back({x0, y1, r.z, r.r, r.g, r.b});
    // (x0,y0) -> (x1,y1) -> (x1,y0) turns counter-clockwise on screen (y down): front-facing.
    const uint16_t front[6] = {0, 2, 1, 0, 3, 2}, back[6] = {0, 1, 2, 0, 2, 3};
    for (uint16_t k : r.clockwise ? back : front) indices.push_back(static_cast<uint16_t>(base + k));
  }
  const VkDeviceSize vertex_bytes = vertices.size() * sizeof(Vertex);
  const VkDeviceSize index_bytes = indices.size() * sizeof(uint16_t);
  const VkDeviceSize pixel_bytes = VkDeviceSize{kWidth} * kHeight * 4;
  VkBuffer buffers[3];
  const VkBufferUsageFlags buffer_usages[3] = {VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, VK_BUFFER_USAGE_INDEX_BUFFER_BIT,
                                               VK_BUFFER_USAGE_TRANSFER_DST_BIT};
  const VkDeviceSize sizes[3] = {vertex_bytes, index_bytes, pixel_bytes};
  VkDeviceSize offsets[3], total = 0;
  uint32_t type_bits = ~0u;
  for (int i = 0; i < 3; ++i) {
    VkBufferCreateInfo info{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    info.size = sizes[i];
    info.usage = buffer_usages[i];
    CHECK_VK(vkCreateBuffer(device, &info, nullptr, &buffers[i]));
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffers[i], &req);
    total = (total + req.alignment - 1) / req.alignment * req.alignment;
    offsets[i] = total;
    total += req.size;
    type_bits &= req.memoryTypeBits;
  }
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = total;
  alloc.memoryTypeIndex = FindMemory(memory_props, type_bits,
                                     VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  VkDeviceMemory buffer_memory;
  CHECK_VK(vkAllocateMemory(device, &alloc, nullptr, &buffer_memory));
  for (int i = 0; i < 3; ++i) CHECK_VK(vkBindBufferMemory(device, buffers[i], buffer_memory, offsets[i]));
  void* mapped;
  CHECK_VK(vkMapMemory(device, buffer_memory, 0, VK_WHOLE_SIZE, 0, &mapped));
  auto* bytes = static_cast<uint8_t*>(mapped);
  std::memcpy(bytes + offsets[0], vertices.data(), vertex_bytes);
  std::memcpy(bytes + offsets[1], indices.data(), index_bytes);

  // Render pass: clear both, keep color for the copy.
  VkAttachmentDescription attachments[2] = {};
  for (int i = 0; i < 2; ++i) {
    attachments[i].format = formats[i];
    attachments[i].samples = VK_SAMPLE_COUNT_1_BIT;
    attachments[i].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
    attachments[i].storeOp = i == 0 ? VK_ATTACHMENT_STORE_OP_STORE : VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[i].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
    attachments[i].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
    attachments[i].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  }
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  subpass.pDepthStencilAttachment = &depth_ref;
  VkSubpassDependency dependency{};
  dependency.srcSubpass = 0;
  dependency.dstSubpass = VK_SUBPASS_EXTERNAL;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependency.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo pass_info{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass_info.attachmentCount = 2;
  pass_info.pAttachments = attachments;
  pass_info.subpassCount = 1;
  pass_info.pSubpasses = &subpass;
  pass_info.dependencyCount = 1;
  pass_info.pDependencies = &dependency;
  VkRenderPass render_pass;
  CHECK_VK(vkCreateRenderPass(device, &pass_info, nullptr, &render_pass));
  VkFramebufferCreateInfo fb_info{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb_info.renderPass = render_pass;
  fb_info.attachmentCount = 2;
  fb_info.pAttachments = views;
  fb_info.width = kWidth;
  fb_info.height = kHeight;
  fb_info.layers = 1;
  VkFramebuffer framebuffer;
  CHECK_VK(vkCreateFramebuffer(device, &fb_info, nullptr, &framebuffer));

  // Pipeline.
  VkShaderModule vs = Module(device, kHeadlessRenderVertSpv, sizeof(kHeadlessRenderVertSpv));
  VkShaderModule fs = Module(device, kHeadlessRenderFragSpv, sizeof(kHeadlessRenderFragSpv));
  VkPipelineLayoutCreateInfo layout_info{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  VkPipelineLayout layout;
  CHECK_VK(vkCreatePipelineLayout(device, &layout_info, nullptr, &layout));
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = "main";
  VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attributes[2] = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                                                     {1, 0, VK_FORMAT_R32G32B32_SFLOAT, 12}};
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = 1;
  vertex_input.pVertexBindingDescriptions = &binding;
  vertex_input.vertexAttributeDescriptionCount = 2;
  vertex_input.pVertexAttributeDescriptions = attributes;
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkViewport viewport{0, 0, float(kWidth), float(kHeight), 0, 1};
  VkRect2D scissor{{0, 0}, {kWidth, kHeight}};
  VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_BACK_BIT;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = VK_TRUE;
  depth.depthWriteEnable = VK_TRUE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  depth.maxDepthBounds = 1.0f;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask = 0xf;
  VkPipelineColorBlendStateCreateInfo blend{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  blend.attachmentCount = 1;
  blend.pAttachments = &blend_attachment;
  VkGraphicsPipelineCreateInfo pipeline_info{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO};
  pipeline_info.stageCount = 2;
  pipeline_info.pStages = stages;
  pipeline_info.pVertexInputState = &vertex_input;
  pipeline_info.pInputAssemblyState = &assembly;
  pipeline_info.pViewportState = &viewport_state;
  pipeline_info.pRasterizationState = &raster;
  pipeline_info.pMultisampleState = &multisample;
  pipeline_info.pDepthStencilState = &depth;
  pipeline_info.pColorBlendState = &blend;
  pipeline_info.layout = layout;
  pipeline_info.renderPass = render_pass;
  VkPipeline pipeline;
  CHECK_VK(vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &pipeline_info, nullptr, &pipeline));

  // Record, submit, wait.
  VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pool_info.queueFamilyIndex = family;
  VkCommandPool pool;
  CHECK_VK(vkCreateCommandPool(device, &pool_info, nullptr, &pool));
  VkCommandBufferAllocateInfo cb_info{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  cb_info.commandPool = pool;
  cb_info.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  cb_info.commandBufferCount = 1;
  VkCommandBuffer cb;
  CHECK_VK(vkAllocateCommandBuffers(device, &cb_info, &cb));
  VkCommandBufferBeginInfo begin{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  CHECK_VK(vkBeginCommandBuffer(cb, &begin));
  VkClearValue clears[2];
  clears[0].color = {{0.0f, 0.0f, 0.0f, 1.0f}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo pass_begin{VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO};
  pass_begin.renderPass = render_pass;
  pass_begin.framebuffer = framebuffer;
  pass_begin.renderArea = {{0, 0}, {kWidth, kHeight}};
  pass_begin.clearValueCount = 2;
  pass_begin.pClearValues = clears;
  vkCmdBeginRenderPass(cb, &pass_begin, VK_SUBPASS_CONTENTS_INLINE);
  vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  const VkDeviceSize zero = 0;
  vkCmdBindVertexBuffers(cb, 0, 1, &buffers[0], &zero);
  vkCmdBindIndexBuffer(cb, buffers[1], 0, VK_INDEX_TYPE_UINT16);
  vkCmdDrawIndexed(cb, static_cast<uint32_t>(indices.size()), 1, 0, 0, 0);
  vkCmdEndRenderPass(cb);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kWidth, kHeight, 1};
  vkCmdCopyImageToBuffer(cb, images[0], VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffers[2], 1, &region);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(cb, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host, 0, nullptr,
                       0, nullptr);
  CHECK_VK(vkEndCommandBuffer(cb));
  VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  VkFence fence;
  CHECK_VK(vkCreateFence(device, &fence_info, nullptr, &fence));
  VkSubmitInfo submit{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  submit.commandBufferCount = 1;
  submit.pCommandBuffers = &cb;
  CHECK_VK(vkQueueSubmit(queue, 1, &submit, fence));
  CHECK_VK(vkWaitForFences(device, 1, &fence, VK_TRUE, UINT64_MAX));

  // The expected image: painter's order by depth (nearest wins), culled rectangles ignored.
  std::vector<uint32_t> expected(size_t{kWidth} * kHeight, Pack(0, 0, 0));
  std::vector<float> nearest(expected.size(), 1.0f);
  for (const Rectangle& r : kScene) {
    if (r.clockwise) continue;
    for (int y = r.y0; y < r.y1; ++y) {
      for (int x = r.x0; x < r.x1; ++x) {
        const size_t i = size_t(y) * kWidth + size_t(x);
        if (r.z < nearest[i]) {
          nearest[i] = r.z;
          expected[i] = Pack(r.r, r.g, r.b);
        }
      }
    }
  }
  const auto* pixels = reinterpret_cast<const uint32_t*>(bytes + offsets[2]);
  size_t wrong = 0;
  for (size_t i = 0; i < expected.size(); ++i) {
    if (pixels[i] == expected[i]) continue;
    if (++wrong <= 5) {
      std::printf("FAIL pixel (%zu, %zu): 0x%08x, expected 0x%08x\n", i % kWidth, i / kWidth, pixels[i], expected[i]);
    }
  }
  std::printf("%s: %zu of %zu pixels wrong\n", wrong == 0 ? "ok" : "FAIL", wrong, expected.size());

  vkDestroyFence(device, fence, nullptr);
  vkDestroyCommandPool(device, pool, nullptr);
  vkDestroyPipeline(device, pipeline, nullptr);
  vkDestroyPipelineLayout(device, layout, nullptr);
  vkDestroyShaderModule(device, vs, nullptr);
  vkDestroyShaderModule(device, fs, nullptr);
  vkDestroyFramebuffer(device, framebuffer, nullptr);
  vkDestroyRenderPass(device, render_pass, nullptr);
  for (int i = 0; i < 3; ++i) vkDestroyBuffer(device, buffers[i], nullptr);
  vkFreeMemory(device, buffer_memory, nullptr);
  for (int i = 0; i < 2; ++i) {
    vkDestroyImageView(device, views[i], nullptr);
    vkDestroyImage(device, images[i], nullptr);
    vkFreeMemory(device, image_memory[i], nullptr);
  }
  vkDestroyDevice(device, nullptr);
  vkDestroyInstance(instance, nullptr);
  return wrong == 0 ? 0 : 1;
}
