// The texture unit's images and samplers (simt/texture_unit.h) implemented with the format table
// and the sampling functions: a TextureImage is one image view (or texel-buffer view) as plain
// data, a TextureSampler one sampler state. The ICD creates one per VkImageView, VkBufferView
// and VkSampler and hands them to the executors with its descriptors; executors call them per
// lane, from worker threads, and they never change after creation.
#pragma once

#include "graphics/sampling.h"
#include "simt/texture_unit.h"

namespace vksim::graphics {

class TextureSampler final : public simt::ShaderSampler {
 public:
  explicit TextureSampler(const SamplerState& state) : state_(state) {}
  const SamplerState& state() const { return state_; }

 private:
  SamplerState state_;
};

class TextureImage final : public simt::ShaderImage {
 public:
  // `image`: the view's levels and layers (sampling.h). Samplers handed to it must be
  // TextureSamplers (the ICD creates no other kind).
  explicit TextureImage(const SampledImage& image) : image_(image) {}
  // A texel buffer: `elements` texels of `format` from `data`, one dimension, one level.
  static TextureImage TexelBuffer(const FormatInfo& format, std::byte* data, uint32_t elements);

  const SampledImage& image() const { return image_; }

  simt::TexelWords Sample(const simt::ShaderSampler& sampler,
                          const simt::SampleRequest& request) const override;
  simt::TexelWords Gather(const simt::ShaderSampler& sampler, const simt::SampleRequest& request,
                          uint32_t component) const override;
  std::array<float, 2> QueryLod(const simt::ShaderSampler& sampler,
                                const simt::SampleRequest& request) const override;
  simt::TexelWords Load(std::array<int32_t, 3> texel, int32_t layer, int32_t level) const override;
  void Store(std::array<int32_t, 3> texel, int32_t layer, const simt::TexelWords& value) const override;
  std::byte* AtomicTexel(std::array<int32_t, 3> texel, int32_t layer) const override;
  uint32_t RawTexelBytes() const override;
  std::byte* RawTexel(std::array<int32_t, 3> texel, int32_t layer) const override;
  simt::ImageExtent Size(int32_t level) const override;
  uint32_t Levels() const override { return image_.level_count; }
  uint32_t Samples() const override { return 1; }

  // The words a shader reads for `texel` (the format's texel class decides: float bits or
  // integers), and the texel a shader's words store.
  simt::TexelWords ToWords(const Texel& texel) const;
  Texel FromWords(const simt::TexelWords& words) const;

 private:
  // The texel's address in level 0 of `layer`, or null outside the image.
  std::byte* TexelAddress(std::array<int32_t, 3> texel, int32_t layer) const;
  // The level of detail a request asks for, before the sampler's bias and clamps.
  double RequestedLod(const simt::SampleRequest& request) const;

  SampledImage image_;
};

}  // namespace vksim::graphics
