// Depth bias of polygons (Vulkan spec, "Rasterization": "Depth Bias").
//
// With depthBiasEnable, every fragment of a polygon (whatever its polygon mode; never points or
// lines drawn as such) has the same offset added to its rasterized depth before the depth clamp
// and the tests:
//   o = m * slope_factor + r * constant_factor,  then  o = min(o, clamp) if clamp > 0,
//                                                       o = max(o, clamp) if clamp < 0
// m is the polygon's maximum depth slope; vksim uses the spec's permitted approximation
//   m = max(|dz/dx|, |dz/dy|)   (window z per pixel)
// r is the minimum resolvable difference of the depth attachment's format: 2^-n for an n-bit
// UNORM format (vksim takes the spec's lower choice, without the factor 2 it allows), and
// 2^(e - 23) for 32-bit float, e being the largest exponent (floor(log2|z|)) of the polygon's
// vertex depths (a polygon whose depths are all zero takes e = -126, the smallest normal
// exponent). A FragDepth written by the shader replaces the biased depth (bias never applies
// to it).
#pragma once

#include "graphics/depth.h"
#include "graphics/interpolation.h"
#include "graphics/rasterizer.h"

namespace vksim::graphics {

// VkPipelineRasterizationStateCreateInfo's depth bias members (or their dynamic values).
struct DepthBiasState {
  bool enable = false;
  double constant_factor = 0;
  double clamp = 0;
  double slope_factor = 0;
};

// The polygon's depth slope m = max(|dz/dx|, |dz/dy|) per pixel.
double MaxDepthSlope(const SetupTriangle& triangle, const TriangleInterpolants& interpolants);

// The format's minimum resolvable difference r for a polygon whose largest |z| is `max_abs_z`.
double MinimumResolvableDifference(const DepthRepresentation& representation, double max_abs_z);

// The offset o for a polygon of slope `max_slope` and largest |z| `max_abs_z` (0 when disabled;
// non-finite factors or slopes give 0 rather than poisoning every fragment's depth).
double DepthBiasOffset(const DepthBiasState& state, const DepthRepresentation& representation,
                       double max_slope, double max_abs_z);

}  // namespace vksim::graphics
