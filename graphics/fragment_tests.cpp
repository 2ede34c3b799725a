// Depth bounds, stencil and depth tests of one sample (see fragment_tests.h).
#include "graphics/fragment_tests.h"

#include "graphics/multisample.h"

namespace vksim::graphics {

namespace {

void WriteStencil(const SubresourceView& view, uint32_t x, uint32_t y, uint32_t layer,
                  uint8_t old_value, uint8_t new_value) {
  if (new_value == old_value) return;
  Texel t;
  t.i[0] = new_value;
  WriteTexel(view, x, y, layer, kAspectStencil, t);
}

}  // namespace

SampleTestResult TestSample(const DepthTarget* depth, const StencilTarget* stencil,
                            const DepthRepresentation& representation, uint32_t x, uint32_t y,
                            uint32_t sample, double z, bool front_facing,
                            FragmentTestCounters& counters) {
  SubresourceView depth_view;
  bool whole_float = false;
  double stored_depth = 0;
  const bool has_depth = depth != nullptr && (depth->state.test_enable || depth->state.bounds_test_enable);
  if (has_depth) {
    depth_view = SamplePlane(depth->view, sample);
    whole_float = IsWholeFloatDepth(*depth_view.format);
    stored_depth = ReadDepthTexel(depth_view, whole_float, x, y, depth->layer);
    if (!DepthBoundsPass(depth->state, stored_depth)) {
      ++counters.depth_bounds_failed;
      return SampleTestResult{false, false};
    }
  }
  const bool has_stencil = stencil != nullptr && stencil->state.test_enable;
  SubresourceView stencil_view;
  uint8_t stored_stencil = 0;
  const StencilFaceState* face = nullptr;
  if (has_stencil) {
    stencil_view = SamplePlane(stencil->view, sample);
    stored_stencil =
        static_cast<uint8_t>(ReadTexel(stencil_view, x, y, stencil->layer, kAspectStencil).i[0]);
    face = &stencil->state.Face(front_facing);
    if (!StencilTestPasses(*face, stored_stencil)) {
      ++counters.stencil_failed;
      WriteStencil(stencil_view, x, y, stencil->layer, stored_stencil,
                   StencilAfter(*face, face->fail_op, stored_stencil));
      return SampleTestResult{false, false};
    }
  }
  SampleTestResult result;
  if (has_depth && depth->state.test_enable) {
    const double fragment = DepthToAttachment(depth->state, representation, z);
    const DepthOutcome outcome = DepthTest(depth->state, fragment, stored_depth);
    if (!outcome.pass) {
      ++counters.depth_failed;
      if (has_stencil) {
        WriteStencil(stencil_view, x, y, stencil->layer, stored_stencil,
                     StencilAfter(*face, face->depth_fail_op, stored_stencil));
      }
      return SampleTestResult{false, false};
    }
    if (outcome.write) {
      WriteDepthTexel(depth_view, whole_float, x, y, depth->layer, fragment);
      result.depth_written = true;
    }
  }
  if (has_stencil) {
    WriteStencil(stencil_view, x, y, stencil->layer, stored_stencil,
                 StencilAfter(*face, face->pass_op, stored_stencil));
  }
  return result;
}

}  // namespace vksim::graphics
