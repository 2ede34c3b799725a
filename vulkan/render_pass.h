// VkRenderPass and VkFramebuffer (Vulkan spec, "Render Pass"), and the attachments one
// rendering instance draws into, whether it began with vkCmdBeginRenderPass or with
// vkCmdBeginRendering (dynamic rendering, rendering.cpp).
//
// A render pass is kept as plain data: its attachment descriptions (format, samples, load and
// store ops), its subpasses (color, input, resolve and depth/stencil references by attachment
// index) and its dependencies. vkCreateRenderPass is translated into the same form as
// vkCreateRenderPass2, so the rest of the driver knows one shape. Commands of one queue run one
// after another, each complete before the next starts, so every subpass dependency is already
// satisfied; dependencies are kept for descriptions only.
//
// Load operations happen when the render pass instance begins (vkCmdBeginRenderPass), for every
// attachment at once, restricted to the render area: an attachment's first use is in some
// subpass, and no earlier subpass touches it, so clearing it at the start or at its first use
// gives the same memory (attachments that alias one another, VK_ATTACHMENT_DESCRIPTION_MAY_ALIAS_BIT,
// would see the difference; vksim clears them in attachment order). LOAD keeps the memory;
// DONT_CARE keeps it too (any contents are allowed). Store operations keep what was rendered
// (DONT_CARE included, which allows it); NONE keeps memory unchanged, which rendering only
// changes where it writes.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "graphics/image_access.h"
#include "vulkan/object.h"

namespace vksim::icd {

class Device;
class ImageView;

// The depth/stencil resolve modes vksim has (graphics::ResolveRegion), as
// VkPhysicalDeviceDepthStencilResolveProperties advertises them; each aspect resolves on its own
// (independentResolve, independentResolveNone).
inline constexpr VkResolveModeFlags kDepthResolveModes = VK_RESOLVE_MODE_SAMPLE_ZERO_BIT |
                                                         VK_RESOLVE_MODE_AVERAGE_BIT | VK_RESOLVE_MODE_MIN_BIT |
                                                         VK_RESOLVE_MODE_MAX_BIT;
inline constexpr VkResolveModeFlags kStencilResolveModes =
    VK_RESOLVE_MODE_SAMPLE_ZERO_BIT | VK_RESOLVE_MODE_MIN_BIT | VK_RESOLVE_MODE_MAX_BIT;

struct AttachmentDescription {
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkAttachmentLoadOp load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkAttachmentStoreOp store_op = VK_ATTACHMENT_STORE_OP_STORE;
  VkAttachmentLoadOp stencil_load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkAttachmentStoreOp stencil_store_op = VK_ATTACHMENT_STORE_OP_STORE;
};

struct SubpassDescription {
  std::vector<uint32_t> color;    // attachment indices; VK_ATTACHMENT_UNUSED allowed
  std::vector<uint32_t> input;    // attachment indices; VK_ATTACHMENT_UNUSED allowed
  std::vector<uint32_t> resolve;  // empty, or one per color attachment
  uint32_t depth_stencil = VK_ATTACHMENT_UNUSED;
  // VkSubpassDescriptionDepthStencilResolve: where the depth/stencil samples resolve to, and how.
  uint32_t depth_stencil_resolve = VK_ATTACHMENT_UNUSED;
  VkResolveModeFlagBits depth_resolve_mode = VK_RESOLVE_MODE_NONE;
  VkResolveModeFlagBits stencil_resolve_mode = VK_RESOLVE_MODE_NONE;
  uint32_t view_mask = 0;
};

class RenderPass {
 public:
  using VkHandle = VkRenderPass;
  RenderPass(std::vector<AttachmentDescription> attachments,
             std::vector<SubpassDescription> subpasses, uint32_t dependency_count)
      : attachments_(std::move(attachments)),
        subpasses_(std::move(subpasses)),
        dependency_count_(dependency_count) {}

  const std::vector<AttachmentDescription>& attachments() const { return attachments_; }
  const std::vector<SubpassDescription>& subpasses() const { return subpasses_; }
  uint32_t dependency_count() const { return dependency_count_; }

 private:
  std::vector<AttachmentDescription> attachments_;
  std::vector<SubpassDescription> subpasses_;
  uint32_t dependency_count_;
};

class Framebuffer {
 public:
  using VkHandle = VkFramebuffer;
  Framebuffer(std::vector<const ImageView*> views, bool imageless, uint32_t width,
              uint32_t height, uint32_t layers)
      : views_(std::move(views)), imageless_(imageless), width_(width), height_(height),
        layers_(layers) {}

  // Null entries for an imageless framebuffer: vkCmdBeginRenderPass names the views.
  const std::vector<const ImageView*>& views() const { return views_; }
  bool imageless() const { return imageless_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  uint32_t layers() const { return layers_; }

 private:
  std::vector<const ImageView*> views_;
  bool imageless_;
  uint32_t width_, height_, layers_;
};

// What a draw inside one subpass (or dynamic rendering instance) writes: the attachment views
// of its color outputs (null: VK_ATTACHMENT_UNUSED or VK_NULL_HANDLE), its depth/stencil view,
// the render area, and the layers rendered.
struct SubpassTargets {
  std::vector<const ImageView*> color;
  // Per color attachment, the single-sampled view its samples resolve into when the subpass
  // ends (null: none): pResolveAttachments, or VkRenderingAttachmentInfo::resolveImageView.
  std::vector<const ImageView*> resolve;
  const ImageView* depth_stencil = nullptr;
  // The single-sampled view the depth/stencil samples resolve into (null: none), and the mode of
  // each aspect (VK_RESOLVE_MODE_NONE: that aspect is not resolved).
  const ImageView* depth_stencil_resolve = nullptr;
  VkResolveModeFlagBits depth_resolve_mode = VK_RESOLVE_MODE_NONE;
  VkResolveModeFlagBits stencil_resolve_mode = VK_RESOLVE_MODE_NONE;
  VkRect2D render_area{};
  uint32_t layer_count = 1;
};

// One attachment's load operation at the start of a rendering instance.
struct AttachmentLoad {
  const ImageView* view = nullptr;
  VkAttachmentLoadOp load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkAttachmentLoadOp stencil_load_op = VK_ATTACHMENT_LOAD_OP_LOAD;
  VkClearValue clear{};
};

// Texel access to the view's base level and layer `base_layer + layer` of the image, in the
// view's format: what rendering writes.
graphics::SubresourceView AttachmentView(const ImageView& view, uint32_t layer = 0);

// Writes `value` into `aspects` (graphics::kAspect* bits) of every texel of `view` inside `rect`
// and layers [base_layer, base_layer + layer_count) of the view: load-op clears and
// vkCmdClearAttachments. The rectangle is clamped to the view's extent.
void ClearViewRect(const ImageView& view, uint32_t aspects, const VkClearValue& value,
                   const VkRect2D& rect, uint32_t base_layer, uint32_t layer_count);

// Resolves the multisampled color attachments of `targets` into their resolve attachments over
// the render area (graphics::ResolveRegion: float formats average, integer formats take sample
// 0), and the depth and stencil aspects of the depth/stencil attachment by their resolve modes
// (depth: sample zero, average, min, max; stencil: sample zero, min, max): what the end of a
// subpass, or of a dynamic rendering instance, does.
void ResolveAttachments(const SubpassTargets& targets);

// Performs the load operations of a rendering instance over `render_area`.
void ApplyLoadOps(const std::vector<AttachmentLoad>& loads, const VkRect2D& render_area,
                  uint32_t layer_count);

}  // namespace vksim::icd
