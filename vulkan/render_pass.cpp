// Render passes, framebuffers and load-op clears (see render_pass.h). vkCreateRenderPass and
// vkCreateRenderPass2 both become a RenderPass; what vksim cannot render is refused at creation
// with VK_ERROR_FEATURE_NOT_PRESENT and a message naming it: sample counts other than 1, 2 and 4,
// depth/stencil resolve, and multiview (view masks). Input attachments are attachments a later
// subpass's fragment shader reads through an input-attachment descriptor (subpassLoad); the
// subpasses of an instance run in order, so an earlier subpass's writes are in memory by then.
#include "vulkan/render_pass.h"

#include <algorithm>
#include <cstring>
#include <optional>

#include "vulkan/debug.h"
#include "vulkan/device.h"
#include "vulkan/entry_points.h"
#include "graphics/multisample.h"
#include "vulkan/format_map.h"
#include "vulkan/format_properties.h"
#include "vulkan/image.h"

namespace vksim::icd {

namespace {

// The graphics resolve mode of a depth/stencil resolve mode; none for NONE (nothing resolves)
// and for modes vksim does not have.
std::optional<graphics::ResolveMode> ResolveModeOf(VkResolveModeFlagBits mode) {
  switch (mode) {
    case VK_RESOLVE_MODE_SAMPLE_ZERO_BIT: return graphics::ResolveMode::kSampleZero;
    case VK_RESOLVE_MODE_AVERAGE_BIT: return graphics::ResolveMode::kAverage;
    case VK_RESOLVE_MODE_MIN_BIT: return graphics::ResolveMode::kMin;
    case VK_RESOLVE_MODE_MAX_BIT: return graphics::ResolveMode::kMax;
    default: return std::nullopt;  // a Vulkan enum: other modes are extensions vksim lacks
  }
}

// Empty when vksim can render `attachments` and `subpasses`; else what it cannot.
std::string Unsupported(const std::vector<AttachmentDescription>& attachments,
                        const std::vector<SubpassDescription>& subpasses) {
  for (size_t i = 0; i < attachments.size(); ++i) {
    if ((attachments[i].samples & kAttachmentSampleCounts) == 0) {
      return "attachment " + std::to_string(i) + " has " +
             std::to_string(static_cast<uint32_t>(attachments[i].samples)) +
             " samples: vksim renders 1, 2 or 4 (framebufferColorSampleCounts)";
    }
    if (FormatOf(attachments[i].format) == nullptr) {
      return "attachment " + std::to_string(i) + " has a format vksim does not know";
    }
  }
  for (size_t s = 0; s < subpasses.size(); ++s) {
    if (subpasses[s].view_mask != 0) {
      return "subpass " + std::to_string(s) + " has a view mask: multiview is not implemented";
    }
    for (VkResolveModeFlagBits mode : {subpasses[s].depth_resolve_mode, subpasses[s].stencil_resolve_mode}) {
      if (mode != VK_RESOLVE_MODE_NONE && !ResolveModeOf(mode)) {
        return "subpass " + std::to_string(s) + " resolves depth/stencil with mode " +
               std::to_string(static_cast<uint32_t>(mode)) +
               " (VkPhysicalDeviceDepthStencilResolveProperties lists the modes vksim has)";
      }
    }
  }
  return {};
}

VkResult CreateRenderPass(Device* device, const char* command,
                          std::vector<AttachmentDescription> attachments,
                          std::vector<SubpassDescription> subpasses, uint32_t dependencies,
                          const VkAllocationCallbacks* allocator, VkRenderPass* out) {
  *out = VK_NULL_HANDLE;
  const std::string why = Unsupported(attachments, subpasses);
  if (!why.empty()) {
    Report(device, MessageKind::kUnsupported, std::string(command) + ": " + why);
    return VK_ERROR_FEATURE_NOT_PRESENT;
  }
  return CreateObject<RenderPass>(allocator, out, std::move(attachments), std::move(subpasses),
                                  dependencies);
}

template <typename Reference>
std::vector<uint32_t> Indices(uint32_t count, const Reference* references) {
  std::vector<uint32_t> out;
  for (uint32_t i = 0; i < count && references != nullptr; ++i) out.push_back(references[i].attachment);
  return out;
}

}  // namespace

VkResult vkCreateRenderPass(VkDevice device, const VkRenderPassCreateInfo* pCreateInfo,
                            const VkAllocationCallbacks* pAllocator, VkRenderPass* pRenderPass) {
  std::vector<AttachmentDescription> attachments;
  for (uint32_t i = 0; i < pCreateInfo->attachmentCount; ++i) {
    const VkAttachmentDescription& a = pCreateInfo->pAttachments[i];
    attachments.push_back({a.format, a.samples, a.loadOp, a.storeOp, a.stencilLoadOp, a.stencilStoreOp});
  }
  const auto* multiview = FindInChain<VkRenderPassMultiviewCreateInfo>(
      pCreateInfo->pNext, VK_STRUCTURE_TYPE_RENDER_PASS_MULTIVIEW_CREATE_INFO);
  std::vector<SubpassDescription> subpasses;
  for (uint32_t s = 0; s < pCreateInfo->subpassCount; ++s) {
    const VkSubpassDescription& d = pCreateInfo->pSubpasses[s];
    SubpassDescription subpass;
    subpass.color = Indices(d.colorAttachmentCount, d.pColorAttachments);
    subpass.input = Indices(d.inputAttachmentCount, d.pInputAttachments);
    subpass.resolve = Indices(d.colorAttachmentCount, d.pResolveAttachments);
    if (d.pDepthStencilAttachment != nullptr) subpass.depth_stencil = d.pDepthStencilAttachment->attachment;
    if (multiview != nullptr && s < multiview->subpassCount) subpass.view_mask = multiview->pViewMasks[s];
    subpasses.push_back(std::move(subpass));
  }
  return CreateRenderPass(FromHandle<Device>(device), "vkCreateRenderPass", std::move(attachments),
                          std::move(subpasses), pCreateInfo->dependencyCount, pAllocator,
                          pRenderPass);
}

VkResult vkCreateRenderPass2(VkDevice device, const VkRenderPassCreateInfo2* pCreateInfo,
                             const VkAllocationCallbacks* pAllocator, VkRenderPass* pRenderPass) {
  std::vector<AttachmentDescription> attachments;
  for (uint32_t i = 0; i < pCreateInfo->attachmentCount; ++i) {
    const VkAttachmentDescription2& a = pCreateInfo->pAttachments[i];
    AttachmentDescription description{a.format, a.samples, a.loadOp, a.storeOp, a.stencilLoadOp,
                                      a.stencilStoreOp};
    // Separate stencil layouts change nothing in vksim's storage; the ops are the same.
    attachments.push_back(description);
  }
  std::vector<SubpassDescription> subpasses;
  for (uint32_t s = 0; s < pCreateInfo->subpassCount; ++s) {
    const VkSubpassDescription2& d = pCreateInfo->pSubpasses[s];
    SubpassDescription subpass;
    subpass.color = Indices(d.colorAttachmentCount, d.pColorAttachments);
    subpass.input = Indices(d.inputAttachmentCount, d.pInputAttachments);
    subpass.resolve = Indices(d.colorAttachmentCount, d.pResolveAttachments);
    if (d.pDepthStencilAttachment != nullptr) subpass.depth_stencil = d.pDepthStencilAttachment->attachment;
    subpass.view_mask = d.viewMask;
    if (const auto* resolve = FindInChain<VkSubpassDescriptionDepthStencilResolve>(
            d.pNext, VK_STRUCTURE_TYPE_SUBPASS_DESCRIPTION_DEPTH_STENCIL_RESOLVE);
        resolve != nullptr && resolve->pDepthStencilResolveAttachment != nullptr) {
      subpass.depth_stencil_resolve = resolve->pDepthStencilResolveAttachment->attachment;
      subpass.depth_resolve_mode = resolve->depthResolveMode;
      subpass.stencil_resolve_mode = resolve->stencilResolveMode;
    }
    subpasses.push_back(std::move(subpass));
  }
  return CreateRenderPass(FromHandle<Device>(device), "vkCreateRenderPass2", std::move(attachments),
                          std::move(subpasses), pCreateInfo->dependencyCount, pAllocator,
                          pRenderPass);
}

void vkDestroyRenderPass(VkDevice, VkRenderPass renderPass, const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<RenderPass>(renderPass));
}

void vkGetRenderAreaGranularity(VkDevice, VkRenderPass, VkExtent2D* pGranularity) {
  *pGranularity = {1, 1};  // any render area is as fast as any other
}

VkResult vkCreateFramebuffer(VkDevice, const VkFramebufferCreateInfo* pCreateInfo,
                             const VkAllocationCallbacks* pAllocator, VkFramebuffer* pFramebuffer) {
  const bool imageless = (pCreateInfo->flags & VK_FRAMEBUFFER_CREATE_IMAGELESS_BIT) != 0;
  std::vector<const ImageView*> views(pCreateInfo->attachmentCount, nullptr);
  if (!imageless) {
    for (uint32_t i = 0; i < pCreateInfo->attachmentCount; ++i) {
      views[i] = FromHandle<ImageView>(pCreateInfo->pAttachments[i]);
    }
  }
  return CreateObject<Framebuffer>(pAllocator, pFramebuffer, std::move(views), imageless,
                                   pCreateInfo->width, pCreateInfo->height, pCreateInfo->layers);
}

void vkDestroyFramebuffer(VkDevice, VkFramebuffer framebuffer,
                          const VkAllocationCallbacks* pAllocator) {
  DeleteObject(pAllocator, FromHandle<Framebuffer>(framebuffer));
}

// --- Clears -------------------------------------------------------------------------------

graphics::SubresourceView AttachmentView(const ImageView& view, uint32_t layer) {
  const VkImageSubresourceRange range = view.range();
  graphics::SubresourceView sub = view.image().View(range.baseMipLevel, range.baseArrayLayer + layer);
  sub.format = &view.format();
  return sub;
}

void ClearViewRect(const ImageView& view, uint32_t aspects, const VkClearValue& value,
                   const VkRect2D& rect, uint32_t base_layer, uint32_t layer_count) {
  const graphics::FormatInfo& format = view.format();
  graphics::Texel texel;
  if (format.has_depth() || format.has_stencil()) {
    texel.f[0] = std::clamp(value.depthStencil.depth, 0.0f, 1.0f);
    texel.i[0] = value.depthStencil.stencil & 0xFFu;
  } else {
    const graphics::TexelClass texel_class = format.texel_class(graphics::kAspectColor);
    for (size_t c = 0; c < 4; ++c) {
      texel.f[c] = value.color.float32[c];
      texel.i[c] = texel_class == graphics::TexelClass::kSint
                       ? static_cast<uint64_t>(static_cast<int64_t>(value.color.int32[c]))
                       : uint64_t{value.color.uint32[c]};
    }
  }
  const VkImageSubresourceRange range = view.range();
  for (uint32_t l = 0; l < layer_count; ++l) {
    if (range.baseArrayLayer + base_layer + l >= view.image().array_layers()) break;
    const graphics::SubresourceView sub = AttachmentView(view, base_layer + l);
    const int64_t x0 = std::max<int64_t>(rect.offset.x, 0), y0 = std::max<int64_t>(rect.offset.y, 0);
    const int64_t x1 = std::min<int64_t>(int64_t{rect.offset.x} + rect.extent.width, sub.width);
    const int64_t y1 = std::min<int64_t>(int64_t{rect.offset.y} + rect.extent.height, sub.height);
    if (x1 <= x0 || y1 <= y0) continue;
    // A clear of every aspect of a format whose channels fill its texels writes the same bytes
    // into every texel: encode the first texel, then copy it along the first row and the row
    // down the rectangle. A clear of one aspect of a combined depth/stencil texel keeps the
    // other's bits (and a format with unused bits, X8_D24, keeps those), texel by texel.
    uint32_t channel_bits = 0;
    for (uint8_t c = 0; c < format.channel_count; ++c) channel_bits += format.channels[c].bit_width;
    const bool whole_texels = (aspects & format.aspects) == format.aspects &&
                              format.encoding == graphics::Encoding::kChannels &&
                              channel_bits == 8u * format.texel_bytes;
    const size_t texel_bytes = format.texel_bytes;
    const size_t row_bytes = static_cast<size_t>(x1 - x0) * texel_bytes;
    auto encode = [&](std::byte* at) {
      for (uint32_t aspect : {graphics::kAspectColor, graphics::kAspectDepth, graphics::kAspectStencil}) {
        if ((aspects & aspect & format.aspects) != 0) graphics::EncodeTexel(format, texel, at, aspect);
      }
    };
    for (uint32_t sample = 0; sample < view.image().samples(); ++sample) {
      const graphics::SubresourceView plane = graphics::SamplePlane(sub, sample);
      auto row_at = [&](int64_t y) {
        return plane.BlockAt(static_cast<uint32_t>(x0), static_cast<uint32_t>(y), 0);
      };
      if (!whole_texels) {
        for (int64_t y = y0; y < y1; ++y) {
          std::byte* at = row_at(y);
          for (int64_t x = x0; x < x1; ++x, at += texel_bytes) encode(at);
        }
        continue;
      }
      std::byte* first = row_at(y0);
      encode(first);
      for (size_t offset = texel_bytes; offset < row_bytes; offset += texel_bytes) {
        std::memcpy(first + offset, first, texel_bytes);
      }
      for (int64_t y = y0 + 1; y < y1; ++y) std::memcpy(row_at(y), first, row_bytes);
    }
  }
}

namespace {

// Resolves `aspect` of the multisampled `from` into `to` over the render area of `targets`'
// layers.
void ResolveView(const SubpassTargets& targets, const ImageView* from, const ImageView* to, uint32_t aspect,
                 graphics::ResolveMode mode) {
  const VkRect2D& area = targets.render_area;
  if (from == nullptr || to == nullptr || from->image().samples() == 1) return;
  for (uint32_t layer = 0; layer < targets.layer_count; ++layer) {
    if (from->range().baseArrayLayer + layer >= from->image().array_layers() ||
        to->range().baseArrayLayer + layer >= to->image().array_layers()) {
      break;
    }
    const graphics::SubresourceView src = AttachmentView(*from, layer), dst = AttachmentView(*to, layer);
    // The render area, inside both views.
    const int64_t x0 = std::max<int64_t>(area.offset.x, 0), y0 = std::max<int64_t>(area.offset.y, 0);
    const int64_t x1 = std::min<int64_t>({int64_t{area.offset.x} + area.extent.width, src.width, dst.width});
    const int64_t y1 = std::min<int64_t>({int64_t{area.offset.y} + area.extent.height, src.height, dst.height});
    if (x1 <= x0 || y1 <= y0) continue;
    graphics::ResolveRegion(src, 0, from->image().samples(), dst, 0, static_cast<uint32_t>(x0),
                            static_cast<uint32_t>(y0), static_cast<uint32_t>(x1 - x0),
                            static_cast<uint32_t>(y1 - y0), aspect, mode);
  }
}

}  // namespace

void ResolveAttachments(const SubpassTargets& targets) {
  for (size_t i = 0; i < targets.resolve.size() && i < targets.color.size(); ++i) {
    ResolveView(targets, targets.color[i], targets.resolve[i], graphics::kAspectColor, graphics::ResolveMode::kAverage);
  }
  const ImageView* from = targets.depth_stencil;
  const ImageView* to = targets.depth_stencil_resolve;
  if (from == nullptr || to == nullptr) return;
  const std::optional<graphics::ResolveMode> depth = ResolveModeOf(targets.depth_resolve_mode);
  const std::optional<graphics::ResolveMode> stencil = ResolveModeOf(targets.stencil_resolve_mode);
  if (depth && from->format().has_depth() && to->format().has_depth()) {
    ResolveView(targets, from, to, graphics::kAspectDepth, *depth);
  }
  if (stencil && from->format().has_stencil() && to->format().has_stencil()) {
    ResolveView(targets, from, to, graphics::kAspectStencil, *stencil);
  }
}

void ApplyLoadOps(const std::vector<AttachmentLoad>& loads, const VkRect2D& render_area,
                  uint32_t layer_count) {
  for (const AttachmentLoad& load : loads) {
    if (load.view == nullptr) continue;
    const graphics::FormatInfo& format = load.view->format();
    uint32_t aspects = 0;
    if (format.has_depth() || !format.has_stencil()) {
      if (load.load_op == VK_ATTACHMENT_LOAD_OP_CLEAR) {
        aspects |= format.has_depth() ? graphics::kAspectDepth : graphics::kAspectColor;
      }
    }
    if (format.has_stencil() && load.stencil_load_op == VK_ATTACHMENT_LOAD_OP_CLEAR) {
      aspects |= graphics::kAspectStencil;
    }
    if (aspects != 0) ClearViewRect(*load.view, aspects, load.clear, render_area, 0, layer_count);
  }
}

}  // namespace vksim::icd
