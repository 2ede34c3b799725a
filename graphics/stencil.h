// The stencil test and stencil operations (Vulkan spec, "Fragment Operations": "Stencil Test").
//
// Each sample of a fragment selects the front state (front-facing polygons, and every point and
// line) or the back state (back-facing polygons). The test compares the masked reference with the
// masked stored value by the state's compare op, the reference on the left as in the depth test:
//   (reference & compare_mask) op (stored & compare_mask)
// Then exactly one of three operations updates the stored value: fail_op when the stencil test
// fails, depth_fail_op when it passes and the depth test fails, pass_op when both pass. The new
// value reaches the attachment only in the bits of write_mask:
//   stored' = (stored & ~write_mask) | (op(stored) & write_mask)
// With 8 stencil bits (every stencil format vksim offers: S8_UINT, D24_UNORM_S8_UINT,
// D32_SFLOAT_S8_UINT), INCREMENT/DECREMENT_AND_CLAMP clamp to [0, 255] and the WRAP ops wrap
// modulo 256. A disabled stencil test passes and writes nothing; so does a draw without a stencil
// attachment. References and masks are the low 8 bits of the 32-bit API values.
#pragma once

#include <cstdint>

#include "graphics/sampling.h"

namespace vksim::graphics {

// In VkStencilOp order.
enum class StencilOp : uint8_t {
  kKeep,
  kZero,
  kReplace,
  kIncrementAndClamp,
  kDecrementAndClamp,
  kInvert,
  kIncrementAndWrap,
  kDecrementAndWrap,
};

// VkStencilOpState (the reference and masks may come from dynamic state: the caller fills in
// the values in effect for the draw).
struct StencilFaceState {
  StencilOp fail_op = StencilOp::kKeep;
  StencilOp pass_op = StencilOp::kKeep;
  StencilOp depth_fail_op = StencilOp::kKeep;
  CompareOp compare_op = CompareOp::kAlways;
  uint32_t compare_mask = 0xFF;
  uint32_t write_mask = 0xFF;
  uint32_t reference = 0;
};

struct StencilState {
  bool test_enable = false;
  StencilFaceState front, back;
  const StencilFaceState& Face(bool front_facing) const { return front_facing ? front : back; }
};

// The stencil test of one sample.
bool StencilTestPasses(const StencilFaceState& face, uint8_t stored);

// The value `op` gives for a sample whose stored stencil is `stored` (before the write mask).
uint8_t ApplyStencilOp(StencilOp op, uint8_t stored, uint32_t reference);

// The stored value after `op` under the face's write mask.
uint8_t StencilAfter(const StencilFaceState& face, StencilOp op, uint8_t stored);

// Whether a sample that fails the stencil or the depth test can leave the stencil value as it
// was (both failure ops keep it, or the write mask is 0): the condition for rejecting such
// samples without evaluating them (hierarchical depth).
bool StencilFailuresKeepValue(const StencilState& state);

}  // namespace vksim::graphics
