// Multisampling (Vulkan spec, "Rasterization": "Multisampling", "Sample Shading", "Multisample
// Coverage"; "Copy Commands": "Resolving Multisample Images").
//
// Sample positions are the spec's standard locations (standardSampleLocations), in 1/256 pixel
// within the pixel, sample i at offset[i]:
//   1 sample:  (0.5, 0.5)
//   2 samples: (0.75, 0.75), (0.25, 0.25)
//   4 samples: (0.375, 0.125), (0.875, 0.375), (0.125, 0.625), (0.625, 0.875)
// All are exact on the 8-bit sub-pixel grid. A sample is covered when its point passes the
// triangle's three edge functions with the same top-left rule as a pixel centre (rasterizer.h).
//
// Coverage of a fragment: rasterized coverage AND the pipeline's sample mask (pSampleMask, bit i
// for sample i); after the shader, AND its SampleMask output (if written) and the
// alpha-to-coverage mask. Alpha-to-coverage maps the alpha of color output 0 to a mask
// (the mapping is the implementation's): n = round-half-up(clamp(alpha, 0, 1) * samples) samples
// kept, the first n (alpha 0 keeps none, 1 all; NaN keeps none). Alpha-to-one then replaces the
// alpha of every color output by 1.
//
// Sample shading: a fragment shader runs once per sample (instead of once per pixel) when
// sample shading is on with minSampleShading * samples > 1, or when the shader reads SampleId or
// SamplePosition or has Sample-decorated inputs (the spec makes those imply full sample
// shading). vksim always shades every sample then, which satisfies any minSampleShading.
//
// Storage: sample s of a multisampled attachment is the plane at data + s * sample_pitch of its
// SubresourceView (image_access.h), each plane laid out like a single-sampled image.
// Resolve (vkCmdResolveImage, resolve attachments): float-class color formats average their
// samples' decoded values (sRGB averages in linear space, as decoding gives it) and encode the
// mean; integer formats take sample 0. Depth/stencil resolve modes are those of
// VkResolveModeFlagBits: sample zero, average (depth only), min, max.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "graphics/image_access.h"
#include "graphics/rasterizer.h"

namespace vksim::graphics {

// The standard pattern of `count` samples (1, 2 or 4); nullopt for other counts.
std::optional<SamplePattern> StandardSamplePattern(uint32_t count);
// VkPipelineMultisampleStateCreateInfo in effect for a draw.
struct MultisampleState {
  uint32_t samples = 1;                 // rasterizationSamples (1, 2 or 4)
  uint32_t sample_mask = 0xFFFFFFFFu;   // pSampleMask[0] (all ones when NULL)
  bool sample_shading_enable = false;
  double min_sample_shading = 0;
  bool alpha_to_coverage = false;
  bool alpha_to_one = false;
};

// The alpha-to-coverage mask of `alpha` for `samples` samples.
uint32_t AlphaToCoverageMask(float alpha, uint32_t samples);

// The view of sample plane `sample` of a multisampled view.
SubresourceView SamplePlane(const SubresourceView& view, uint32_t sample);

enum class ResolveMode : uint8_t { kSampleZero, kAverage, kMin, kMax };

// Resolves `samples` planes of `src` into the single-sampled `dst` over the rectangle
// [x0, x0 + width) x [y0, y0 + height) of both (same format class; the caller checked the
// rectangle lies inside both), for `aspect`. Color aspects use kAverage for float classes and
// kSampleZero for integer classes whatever `mode` says.
void ResolveRegion(const SubresourceView& src, uint32_t src_layer, uint32_t samples,
                   const SubresourceView& dst, uint32_t dst_layer, uint32_t x0, uint32_t y0,
                   uint32_t width, uint32_t height, uint32_t aspect, ResolveMode mode);

}  // namespace vksim::graphics
