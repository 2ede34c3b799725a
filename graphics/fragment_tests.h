// The per-sample fragment tests in the spec's order (Vulkan spec, "Fragment Operations"): depth
// bounds test, stencil test, depth test, with the stencil operation the outcome selects and the
// depth write. One call tests one sample of one fragment against the draw's depth and stencil
// attachments (either may be absent) and performs its writes; it is the same code whether the
// tests run early (before the fragment shader) or late (after it), so the two orders can only
// differ in *when* the tests run, never in what they compute.
//
//   1. depth bounds: the stored depth outside [min, max] -> the sample is dropped, nothing written
//   2. stencil test fails -> fail_op written, sample dropped
//   3. depth test fails -> depth_fail_op written, sample dropped
//   4. both pass -> pass_op written, depth written (if enabled), sample goes on to blending
// A missing attachment or a disabled test passes (spec: no depth attachment -> the depth test
// passes; no stencil attachment -> the stencil test passes and writes nothing).
#pragma once

#include <cstdint>

#include "graphics/attachments.h"

namespace vksim::graphics {

struct FragmentTestCounters {
  uint64_t depth_bounds_failed = 0;  // samples
  uint64_t stencil_failed = 0;       // samples
  uint64_t depth_failed = 0;         // samples
};

struct SampleTestResult {
  bool pass = true;
  bool depth_written = false;
};

// Tests sample `sample` at pixel (x, y) whose fragment depth (before conversion to the
// attachment, depth bias already added) is `z`. `representation` is the depth target's.
SampleTestResult TestSample(const DepthTarget* depth, const StencilTarget* stencil,
                            const DepthRepresentation& representation, uint32_t x, uint32_t y,
                            uint32_t sample, double z, bool front_facing,
                            FragmentTestCounters& counters);

}  // namespace vksim::graphics
