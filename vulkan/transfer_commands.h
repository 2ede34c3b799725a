// Image transfer commands (Vulkan spec, "Copy Commands", "Clear Commands"): copies between
// buffers and images, between images, scaled blits, and clears, each a typed command that
// executes on the queue thread. Regions are checked when recorded: one that would reach
// outside its image or buffer is reported (vksim-invalid-usage) and dropped, so a transfer
// never touches memory outside its resources.
#pragma once

#include <string>
#include <vector>

#include "graphics/image_access.h"
#include "vulkan/commands.h"

namespace vksim::icd {

class Image;

class CopyBufferToImageCommand final : public Command {
 public:
  CopyBufferToImageCommand(const Buffer* buffer, const Image* image,
                           std::vector<VkBufferImageCopy> regions, bool to_image)
      : buffer_(buffer), image_(image), regions_(std::move(regions)), to_image_(to_image) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Buffer* buffer_;
  const Image* image_;
  std::vector<VkBufferImageCopy> regions_;
  bool to_image_;  // vkCmdCopyBufferToImage; else vkCmdCopyImageToBuffer
};

class CopyImageCommand final : public Command {
 public:
  CopyImageCommand(const Image* src, const Image* dst, std::vector<VkImageCopy> regions)
      : src_(src), dst_(dst), regions_(std::move(regions)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Image* src_;
  const Image* dst_;
  std::vector<VkImageCopy> regions_;
};

// vkCmdResolveImage: each region's samples averaged (float formats) or sample 0 taken (integer
// formats) into the single-sampled destination (graphics::ResolveRegion).
class ResolveImageCommand final : public Command {
 public:
  ResolveImageCommand(const Image* src, const Image* dst, std::vector<VkImageResolve> regions)
      : src_(src), dst_(dst), regions_(std::move(regions)) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Image* src_;
  const Image* dst_;
  std::vector<VkImageResolve> regions_;
};

class BlitImageCommand final : public Command {
 public:
  BlitImageCommand(const Image* src, const Image* dst, std::vector<VkImageBlit> regions,
                   graphics::BlitFilter filter)
      : src_(src), dst_(dst), regions_(std::move(regions)), filter_(filter) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Image* src_;
  const Image* dst_;
  std::vector<VkImageBlit> regions_;
  graphics::BlitFilter filter_;
};

// vkCmdClearColorImage and vkCmdClearDepthStencilImage: one texel value per aspect written
// over every texel of the ranges.
class ClearImageCommand final : public Command {
 public:
  ClearImageCommand(const Image* image, graphics::Texel value, uint32_t aspects,
                    std::vector<VkImageSubresourceRange> ranges, const char* name)
      : image_(image), value_(value), aspects_(aspects), ranges_(std::move(ranges)), name_(name) {}
  void Execute(ExecutionContext& context) const override;
  std::string Describe() const override;

 private:
  const Image* image_;
  graphics::Texel value_;
  uint32_t aspects_;
  std::vector<VkImageSubresourceRange> ranges_;
  const char* name_;
};

// The valid-usage checks of each region, as recording runs them: an empty string when the
// region lies inside its resources and the formats allow it, else the rule that fails.
std::string CheckBufferImageCopy(const Buffer& buffer, const Image& image, const VkBufferImageCopy& region);
std::string CheckImageCopy(const Image& src, const Image& dst, const VkImageCopy& region);
std::string CheckBlit(const Image& src, const Image& dst, const VkImageBlit& region, VkFilter filter);

class Device;
// Checks the image memory barriers of a pipeline barrier or event wait: valid images, ranges
// inside them, legal new layouts. Layout transitions change nothing in vksim's storage, so the
// check is all they do; findings are reported to the device's messengers.
void ValidateImageBarriers(const Device* device, const char* command, uint32_t count,
                           const VkImageMemoryBarrier* barriers);
void ValidateImageBarriers2(const Device* device, const char* command, const VkDependencyInfo* info);

}  // namespace vksim::icd
