// The depth test and depth write (Vulkan spec, "Fragment Operations": "Depth Test").
//
// The fragment's depth z_f (interpolated window depth, or FragDepth) is clamped to the viewport's
// depth range when depth clamping is on, then converted to the attachment's representation: a
// fixed-point attachment of n bits takes clamp(z, 0, 1) rounded to the nearest multiple of
// 1 / (2^n - 1); a 32-bit float attachment takes z rounded to float, clamped to [0, 1] (vksim
// does not offer VK_EXT_depth_range_unrestricted). The test compares that value with the stored
// one by the pipeline's compare op (the same comparison as sampler depth compare, sampling.h).
// A disabled depth test passes every fragment and never writes: depthWriteEnable only takes
// effect with depthTestEnable (spec: "Depth Test").
//
// The depth bounds test (spec: "Depth Bounds Test") runs before the stencil and depth tests: with
// bounds_test_enable, a sample whose *stored* depth (the attachment's value, not the fragment's)
// lies outside [bounds_min, bounds_max] loses its coverage, and so writes nothing at all.
#pragma once

#include <cstdint>

#include "graphics/sampling.h"

namespace vksim::graphics {

// How a depth attachment stores depth: kUnorm with `unorm_bits` (16 or 24), or 32-bit float.
struct DepthRepresentation {
  bool is_float = true;
  uint32_t unorm_bits = 0;
};

struct DepthState {
  bool test_enable = false;
  bool write_enable = false;
  CompareOp compare_op = CompareOp::kLess;
  bool clamp_enable = false;  // depth clamp: z clamped to [min, max] of the viewport depth range
  double range_min = 0, range_max = 1;  // min(minDepth, maxDepth), max(minDepth, maxDepth)
  bool bounds_test_enable = false;      // depthBoundsTestEnable
  double bounds_min = 0, bounds_max = 1;  // minDepthBounds, maxDepthBounds
};

// The fragment depth as the attachment would store it (its value, in [0, 1]).
double DepthToAttachment(const DepthState& state, const DepthRepresentation& representation,
                         double z);

struct DepthOutcome {
  bool pass = true;
  bool write = false;  // whether `value` is written to the attachment
};

// Whether the depth bounds test keeps a sample whose attachment holds `stored` (true when the
// test is disabled).
bool DepthBoundsPass(const DepthState& state, double stored);

// Depth test of a fragment whose converted depth is `fragment` against the stored `stored`.
DepthOutcome DepthTest(const DepthState& state, double fragment, double stored);

}  // namespace vksim::graphics
