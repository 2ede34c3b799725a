// What the rendering samples share on top of sample_app.h: 2-D images with a view, a render
// pass with one color and an optional depth attachment and its framebuffer, a graphics pipeline
// from a vertex and a fragment shader, the download of a color image into host memory, and PNG
// output (stb_image_write). Like sample_app.h it knows nothing of vksim: only the loader.
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <string>
#include <vector>

#include "common/sample_app.h"

namespace samples {

struct Image2D {
  VkImage image = VK_NULL_HANDLE;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_UNDEFINED;
  uint32_t width = 0, height = 0;
};

// An optimal-tiling image of one level and layer (and `samples` samples); its memory and view are
// destroyed with the Context.
Image2D CreateImage2D(Context& ctx, VkFormat format, uint32_t width, uint32_t height,
                      VkImageUsageFlags usage, VkImageAspectFlags aspect,
                      VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

// A render pass of one subpass: a color attachment cleared at the start and kept for a transfer
// afterwards (TRANSFER_SRC_OPTIMAL at the end), and, when depth_format is not UNDEFINED, a depth
// attachment cleared and discarded; plus its framebuffer over the views.
struct RenderTarget {
  VkRenderPass render_pass = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  Image2D color, depth;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // Multisampled targets: the single-sampled image the color resolves into at the end of the
  // subpass (the one to copy out; `color` is then only an attachment).
  Image2D resolve;
  const Image2D& result() const { return samples == VK_SAMPLE_COUNT_1_BIT ? color : resolve; }
};
RenderTarget CreateRenderTarget(Context& ctx, VkFormat color_format, VkFormat depth_format,
                                uint32_t width, uint32_t height);
// The same with `samples` samples per pixel: color and depth/stencil attachments multisampled
// and discarded, a resolve attachment kept for the transfer; a depth_format with stencil gets
// its stencil cleared too.
RenderTarget CreateMultisampleTarget(Context& ctx, VkFormat color_format, VkFormat depth_format,
                                     VkSampleCountFlagBits samples, uint32_t width, uint32_t height);

struct VertexLayout {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
};

struct GraphicsPipelineDesc {
  std::string vertex_shader;    // file names in the shader directory
  std::string fragment_shader;
  VertexLayout vertex_layout;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkCullModeFlags cull_mode = VK_CULL_MODE_NONE;
  bool depth_test = false;
  std::vector<VkDescriptorSetLayoutBinding> set_bindings;  // one set when not empty
  uint32_t push_constant_size = 0;                         // vertex stage
  bool stencil_test = false;
  VkStencilOpState stencil{};  // both faces, when stencil_test
  bool alpha_blend = false;    // src * alpha + dst * (1 - alpha), for color and alpha
  VkColorComponentFlags color_write_mask = VK_COLOR_COMPONENT_R_BIT | VK_COLOR_COMPONENT_G_BIT |
                                           VK_COLOR_COMPONENT_B_BIT | VK_COLOR_COMPONENT_A_BIT;
};

struct GraphicsPipeline {
  VkDescriptorSetLayout set_layout = VK_NULL_HANDLE;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkPipeline pipeline = VK_NULL_HANDLE;
};
// The viewport and scissor cover the whole target (static state); the target's sample count.
GraphicsPipeline CreateGraphicsPipeline(Context& ctx, const Options& options,
                                        const GraphicsPipelineDesc& desc, const RenderTarget& target);

// An RGBA8 texture of one level for a combined image sampler: the image, its sampler (`filter`
// for magnification and minification, `address` on every axis, level 0 only) and the staging
// buffer holding `rgba` (width * height * 4 bytes) until CmdUploadTexture copies it.
struct Texture {
  Image2D image;
  VkSampler sampler = VK_NULL_HANDLE;
  HostBuffer staging;
};
Texture CreateTexture(Context& ctx, const std::vector<uint8_t>& rgba, uint32_t width, uint32_t height,
                      VkFilter filter, VkSamplerAddressMode address);
// Records the upload: UNDEFINED -> TRANSFER_DST, the copy, -> SHADER_READ_ONLY for fragment shaders.
void CmdUploadTexture(VkCommandBuffer commands, const Texture& texture);
// A descriptor set of `pipeline`'s set layout whose binding 0 is `texture` as a combined image
// sampler (its own pool, destroyed with the Context).
VkDescriptorSet CreateTextureSet(Context& ctx, const GraphicsPipeline& pipeline, const Texture& texture);

// Records the copy of `image` (in TRANSFER_SRC_OPTIMAL) into `buffer`, tightly packed, and the
// barrier that makes it visible to the host.
void CmdCopyImageToHost(VkCommandBuffer commands, const Image2D& image, const HostBuffer& buffer);

// Writes RGBA8 pixels (row-major, 4 bytes each) as a PNG file; false when it cannot.
bool WritePng(const std::string& path, uint32_t width, uint32_t height, const uint8_t* rgba);

}  // namespace samples
