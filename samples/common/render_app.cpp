// The rendering samples' shared helpers (see render_app.h).
#include "common/render_app.h"

#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb/stb_image_write.h>

#include <cstring>

namespace samples {

namespace {

uint32_t DeviceMemoryType(VkPhysicalDevice physical, uint32_t allowed) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(physical, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if ((allowed & (1u << i)) && (props.memoryTypes[i].propertyFlags & VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT)) return i;
  }
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i) {
    if (allowed & (1u << i)) return i;
  }
  throw SampleError("no memory type for an image");
}

VkShaderModule LoadModule(Context& ctx, const Options& options, const std::string& name) {
  const std::vector<uint32_t> words = ReadSpirv(options.shader_dir + "/" + name + ".spv");
  VkShaderModuleCreateInfo info{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
  info.codeSize = words.size() * sizeof(uint32_t);
  info.pCode = words.data();
  VkShaderModule module;
  SAMPLE_CHECK(vkCreateShaderModule(ctx.device(), &info, nullptr, &module));
  return module;
}

// The framebuffer of `pass` over `views`, destroyed with the Context.
VkFramebuffer CreateFramebuffer(Context& ctx, VkRenderPass pass, const VkImageView* views, uint32_t count,
                                uint32_t width, uint32_t height) {
  VkDevice device = ctx.device();
  VkFramebufferCreateInfo fb{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fb.renderPass = pass;
  fb.attachmentCount = count;
  fb.pAttachments = views;
  fb.width = width;
  fb.height = height;
  fb.layers = 1;
  VkFramebuffer framebuffer;
  SAMPLE_CHECK(vkCreateFramebuffer(device, &fb, nullptr, &framebuffer));
  ctx.Defer([device, framebuffer] { vkDestroyFramebuffer(device, framebuffer, nullptr); });
  return framebuffer;
}

}  // namespace

Image2D CreateImage2D(Context& ctx, VkFormat format, uint32_t width, uint32_t height,
                      VkImageUsageFlags usage, VkImageAspectFlags aspect, VkSampleCountFlagBits samples) {
  VkDevice device = ctx.device();
  VkImageCreateInfo info{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = format;
  info.extent = {width, height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = usage;
  Image2D image;
  image.format = format;
  image.width = width;
  image.height = height;
  SAMPLE_CHECK(vkCreateImage(device, &info, nullptr, &image.image));
  ctx.Defer([device, handle = image.image] { vkDestroyImage(device, handle, nullptr); });
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device, image.image, &req);
  VkMemoryAllocateInfo alloc{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  alloc.allocationSize = req.size;
  alloc.memoryTypeIndex = DeviceMemoryType(ctx.physical_device(), req.memoryTypeBits);
  SAMPLE_CHECK(vkAllocateMemory(device, &alloc, nullptr, &image.memory));
  ctx.Defer([device, memory = image.memory] { vkFreeMemory(device, memory, nullptr); });
  SAMPLE_CHECK(vkBindImageMemory(device, image.image, image.memory, 0));
  VkImageViewCreateInfo view{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  view.image = image.image;
  view.viewType = VK_IMAGE_VIEW_TYPE_2D;
  view.format = format;
  view.subresourceRange = {aspect, 0, 1, 0, 1};
  SAMPLE_CHECK(vkCreateImageView(device, &view, nullptr, &image.view));
  ctx.Defer([device, handle = image.view] { vkDestroyImageView(device, handle, nullptr); });
  return image;
}

RenderTarget CreateRenderTarget(Context& ctx, VkFormat color_format, VkFormat depth_format,
                                uint32_t width, uint32_t height) {
  VkDevice device = ctx.device();
  RenderTarget target;
  target.color = CreateImage2D(ctx, color_format, width, height,
                               VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT);
  const bool has_depth = depth_format != VK_FORMAT_UNDEFINED;
  if (has_depth) {
    target.depth = CreateImage2D(ctx, depth_format, width, height, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                                 VK_IMAGE_ASPECT_DEPTH_BIT);
  }
  VkAttachmentDescription attachments[2] = {};
  attachments[0].format = color_format;
  attachments[0].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  attachments[1] = attachments[0];
  attachments[1].format = depth_format;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  if (has_depth) subpass.pDepthStencilAttachment = &depth_ref;
  // The copy after the pass waits for the color writes.
  VkSubpassDependency dependency{};
  dependency.srcSubpass = 0;
  dependency.dstSubpass = VK_SUBPASS_EXTERNAL;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependency.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass.attachmentCount = has_depth ? 2 : 1;
  pass.pAttachments = attachments;
  pass.subpassCount = 1;
  pass.pSubpasses = &subpass;
  pass.dependencyCount = 1;
  pass.pDependencies = &dependency;
  SAMPLE_CHECK(vkCreateRenderPass(device, &pass, nullptr, &target.render_pass));
  ctx.Defer([device, handle = target.render_pass] { vkDestroyRenderPass(device, handle, nullptr); });
  const VkImageView views[2] = {target.color.view, target.depth.view};
  target.framebuffer = CreateFramebuffer(ctx, target.render_pass, views, has_depth ? 2 : 1, width, height);
  return target;
}

RenderTarget CreateMultisampleTarget(Context& ctx, VkFormat color_format, VkFormat depth_format,
                                     VkSampleCountFlagBits samples, uint32_t width, uint32_t height) {
  VkDevice device = ctx.device();
  RenderTarget target;
  target.samples = samples;
  target.color = CreateImage2D(ctx, color_format, width, height, VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_COLOR_BIT, samples);
  target.resolve = CreateImage2D(ctx, color_format, width, height,
                                 VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT,
                                 VK_IMAGE_ASPECT_COLOR_BIT);
  const bool stencil = depth_format == VK_FORMAT_D24_UNORM_S8_UINT || depth_format == VK_FORMAT_D32_SFLOAT_S8_UINT ||
                       depth_format == VK_FORMAT_D16_UNORM_S8_UINT;
  target.depth = CreateImage2D(ctx, depth_format, width, height, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT,
                               VK_IMAGE_ASPECT_DEPTH_BIT | (stencil ? VK_IMAGE_ASPECT_STENCIL_BIT : 0), samples);
  VkAttachmentDescription attachments[3] = {};
  attachments[0].format = color_format;
  attachments[0].samples = samples;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[0].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[0].finalLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  attachments[1] = attachments[0];
  attachments[1].format = depth_format;
  attachments[1].stencilLoadOp = stencil ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  attachments[2] = attachments[0];
  attachments[2].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[2].finalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  VkAttachmentReference color_ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depth_ref{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkAttachmentReference resolve_ref{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &color_ref;
  subpass.pResolveAttachments = &resolve_ref;
  subpass.pDepthStencilAttachment = &depth_ref;
  VkSubpassDependency dependency{};
  dependency.srcSubpass = 0;
  dependency.dstSubpass = VK_SUBPASS_EXTERNAL;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependency.dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  VkRenderPassCreateInfo pass{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  pass.attachmentCount = 3;
  pass.pAttachments = attachments;
  pass.subpassCount = 1;
  pass.pSubpasses = &subpass;
  pass.dependencyCount = 1;
  pass.pDependencies = &dependency;
  SAMPLE_CHECK(vkCreateRenderPass(device, &pass, nullptr, &target.render_pass));
  ctx.Defer([device, handle = target.render_pass] { vkDestroyRenderPass(device, handle, nullptr); });
  const VkImageView views[3] = {target.color.view, target.depth.view, target.resolve.view};
  target.framebuffer = CreateFramebuffer(ctx, target.render_pass, views, 3, width, height);
  return target;
}

GraphicsPipeline CreateGraphicsPipeline(Context& ctx, const Options& options,
                                        const GraphicsPipelineDesc& desc, const RenderTarget& target) {
  VkDevice device = ctx.device();
  GraphicsPipeline result;
  if (!desc.set_bindings.empty()) {
    VkDescriptorSetLayoutCreateInfo set{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
    set.bindingCount = static_cast<uint32_t>(desc.set_bindings.size());
    set.pBindings = desc.set_bindings.data();
    SAMPLE_CHECK(vkCreateDescriptorSetLayout(device, &set, nullptr, &result.set_layout));
    ctx.Defer([device, handle = result.set_layout] { vkDestroyDescriptorSetLayout(device, handle, nullptr); });
  }
  VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, desc.push_constant_size};
  VkPipelineLayoutCreateInfo layout{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  layout.setLayoutCount = result.set_layout != VK_NULL_HANDLE ? 1 : 0;
  layout.pSetLayouts = &result.set_layout;
  layout.pushConstantRangeCount = desc.push_constant_size > 0 ? 1 : 0;
  layout.pPushConstantRanges = &push;
  SAMPLE_CHECK(vkCreatePipelineLayout(device, &layout, nullptr, &result.layout));
  ctx.Defer([device, handle = result.layout] { vkDestroyPipelineLayout(device, handle, nullptr); });

  VkShaderModule vs = LoadModule(ctx, options, desc.vertex_shader);
  VkShaderModule fs = LoadModule(ctx, options, desc.fragment_shader);
  VkPipelineShaderStageCreateInfo stages[2] = {{VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO},
                                               {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO}};
  stages[0].stage = VK_SHADER_STAGE_VERTEX_BIT;
  stages[0].module = vs;
  stages[0].pName = "main";
  stages[1].stage = VK_SHADER_STAGE_FRAGMENT_BIT;
  stages[1].module = fs;
  stages[1].pName = "main";
  VkPipelineVertexInputStateCreateInfo vertex_input{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  vertex_input.vertexBindingDescriptionCount = static_cast<uint32_t>(desc.vertex_layout.bindings.size());
  vertex_input.pVertexBindingDescriptions = desc.vertex_layout.bindings.data();
  vertex_input.vertexAttributeDescriptionCount = static_cast<uint32_t>(desc.vertex_layout.attributes.size());
  vertex_input.pVertexAttributeDescriptions = desc.vertex_layout.attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  assembly.topology = desc.topology;
  VkViewport viewport{0, 0, static_cast<float>(target.color.width), static_cast<float>(target.color.height), 0, 1};
  VkRect2D scissor{{0, 0}, {target.color.width, target.color.height}};
  VkPipelineViewportStateCreateInfo viewport_state{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  viewport_state.viewportCount = 1;
  viewport_state.pViewports = &viewport;
  viewport_state.scissorCount = 1;
  viewport_state.pScissors = &scissor;
  VkPipelineRasterizationStateCreateInfo raster{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = desc.cull_mode;
  raster.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  raster.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo multisample{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  multisample.rasterizationSamples = target.samples;
  VkPipelineDepthStencilStateCreateInfo depth{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  depth.depthTestEnable = desc.depth_test ? VK_TRUE : VK_FALSE;
  depth.depthWriteEnable = desc.depth_test ? VK_TRUE : VK_FALSE;
  depth.depthCompareOp = VK_COMPARE_OP_LESS;
  depth.maxDepthBounds = 1.0f;
  depth.stencilTestEnable = desc.stencil_test ? VK_TRUE : VK_FALSE;
  depth.front = depth.back = desc.stencil;
  VkPipelineColorBlendAttachmentState blend_attachment{};
  blend_attachment.colorWriteMask = desc.color_write_mask;
  if (desc.alpha_blend) {
    blend_attachment.blendEnable = VK_TRUE;
    blend_attachment.srcColorBlendFactor = blend_attachment.srcAlphaBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
    blend_attachment.dstColorBlendFactor = blend_attachment.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
    blend_attachment.colorBlendOp = blend_attachment.alphaBlendOp = VK_BLEND_OP_ADD;
  }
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
  info.pDepthStencilState = target.depth.image != VK_NULL_HANDLE ? &depth : nullptr;
  info.pColorBlendState = &blend;
  info.layout = result.layout;
  info.renderPass = target.render_pass;
  info.subpass = 0;
  const VkResult created = vkCreateGraphicsPipelines(device, VK_NULL_HANDLE, 1, &info, nullptr, &result.pipeline);
  vkDestroyShaderModule(device, vs, nullptr);
  vkDestroyShaderModule(device, fs, nullptr);
  SAMPLE_CHECK(created);
  ctx.Defer([device, handle = result.pipeline] { vkDestroyPipeline(device, handle, nullptr); });
  return result;
}

Texture CreateTexture(Context& ctx, const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                      VkFilter filter, VkSamplerAddressMode address) {
  VkDevice device = ctx.device();
  Texture texture;
  texture.image = CreateImage2D(ctx, VK_FORMAT_R8G8B8A8_UNORM, width, height,
                                VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT);
  VkSamplerCreateInfo info{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  info.magFilter = info.minFilter = filter;
  info.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  info.addressModeU = info.addressModeV = info.addressModeW = address;
  info.maxLod = 0;
  SAMPLE_CHECK(vkCreateSampler(device, &info, nullptr, &texture.sampler));
  ctx.Defer([device, sampler = texture.sampler] { vkDestroySampler(device, sampler, nullptr); });
  texture.staging = ctx.CreateHostBuffer(rgba.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT);
  std::memcpy(texture.staging.mapped, rgba.data(), rgba.size());
  ctx.FlushToDevice(texture.staging);
  return texture;
}

void CmdUploadTexture(VkCommandBuffer commands, const Texture& texture) {
  VkImageMemoryBarrier barrier{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  barrier.srcQueueFamilyIndex = barrier.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  barrier.image = texture.image.image;
  barrier.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  barrier.oldLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  barrier.newLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  barrier.dstAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, 0, 0, nullptr, 0,
                       nullptr, 1, &barrier);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {texture.image.width, texture.image.height, 1};
  vkCmdCopyBufferToImage(commands, texture.staging.buffer, texture.image.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         1, &region);
  barrier.oldLayout = VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL;
  barrier.newLayout = VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL;
  barrier.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  barrier.dstAccessMask = VK_ACCESS_SHADER_READ_BIT;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, 0, 0, nullptr,
                       0, nullptr, 1, &barrier);
}

VkDescriptorSet CreateTextureSet(Context& ctx, const GraphicsPipeline& pipeline, const Texture& texture) {
  VkDevice device = ctx.device();
  VkDescriptorPoolSize pool_size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1};
  VkDescriptorPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pool_info.maxSets = 1;
  pool_info.poolSizeCount = 1;
  pool_info.pPoolSizes = &pool_size;
  VkDescriptorPool pool;
  SAMPLE_CHECK(vkCreateDescriptorPool(device, &pool_info, nullptr, &pool));
  ctx.Defer([device, pool] { vkDestroyDescriptorPool(device, pool, nullptr); });
  VkDescriptorSetAllocateInfo allocate{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  allocate.descriptorPool = pool;
  allocate.descriptorSetCount = 1;
  allocate.pSetLayouts = &pipeline.set_layout;
  VkDescriptorSet set;
  SAMPLE_CHECK(vkAllocateDescriptorSets(device, &allocate, &set));
  VkDescriptorImageInfo image_info{texture.sampler, texture.image.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  write.dstSet = set;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &image_info;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
  return set;
}

void CmdCopyImageToHost(VkCommandBuffer commands, const Image2D& image, const HostBuffer& buffer) {
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {image.width, image.height, 1};
  vkCmdCopyImageToBuffer(commands, image.image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, buffer.buffer, 1, &region);
  VkMemoryBarrier to_host{VK_STRUCTURE_TYPE_MEMORY_BARRIER};
  to_host.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  to_host.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  vkCmdPipelineBarrier(commands, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_HOST_BIT, 0, 1, &to_host,
                       0, nullptr, 0, nullptr);
}

bool WritePng(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba) {
  return stbi_write_png(path.c_str(), static_cast<int>(width), static_cast<int>(height), 4, rgba,
                        static_cast<int>(width * 4)) != 0;
}

}  // namespace samples
