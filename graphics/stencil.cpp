// Stencil test and operations (see stencil.h).
#include "graphics/stencil.h"

namespace vksim::graphics {

bool StencilTestPasses(const StencilFaceState& face, uint8_t stored) {
  const uint32_t mask = face.compare_mask & 0xFF;
  return Compare(face.compare_op, static_cast<double>(face.reference & mask),
                 static_cast<double>(stored & mask));
}

uint8_t ApplyStencilOp(StencilOp op, uint8_t stored, uint32_t reference) {
  switch (op) {
    case StencilOp::kKeep:
      return stored;
    case StencilOp::kZero:
      return 0;
    case StencilOp::kReplace:
      return static_cast<uint8_t>(reference & 0xFF);
    case StencilOp::kIncrementAndClamp:
      return stored == 0xFF ? stored : static_cast<uint8_t>(stored + 1);
    case StencilOp::kDecrementAndClamp:
      return stored == 0 ? stored : static_cast<uint8_t>(stored - 1);
    case StencilOp::kInvert:
      return static_cast<uint8_t>(~stored);
    case StencilOp::kIncrementAndWrap:
      return static_cast<uint8_t>(stored + 1);
    case StencilOp::kDecrementAndWrap:
      return static_cast<uint8_t>(stored - 1);
  }
  return stored;
}

uint8_t StencilAfter(const StencilFaceState& face, StencilOp op, uint8_t stored) {
  const uint32_t write = face.write_mask & 0xFF;
  const uint32_t value = ApplyStencilOp(op, stored, face.reference);
  return static_cast<uint8_t>((stored & ~write) | (value & write));
}

bool StencilFailuresKeepValue(const StencilState& state) {
  if (!state.test_enable) return true;
  for (const StencilFaceState* face : {&state.front, &state.back}) {
    if ((face->write_mask & 0xFF) == 0) continue;
    if (face->fail_op != StencilOp::kKeep || face->depth_fail_op != StencilOp::kKeep) return false;
  }
  return true;
}

}  // namespace vksim::graphics
