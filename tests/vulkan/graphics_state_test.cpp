// Fragment-stage and fixed-function state through the loader (issue 14), on the fixture of
// graphics_fixture.h: when fragments are tested (early fragment tests declared by the shader,
// or inferred from what its module does, spirv_exec/fragment_traits.h), and the stencil, depth
// bounds, depth bias and depth clamp states, static and dynamic, each against an expected image
// computed here. Every test also runs under the validation layer and can be pointed at another
// driver (VKSIM_TEST_DRIVER) to check the test itself; vksim-only counts are marked OnVksim.
#include <bit>
#include <cmath>

#include "graphics_fixture.h"

namespace vksim::test {
namespace {

// --- When fragments are tested ----------------------------------------------------------------

// A near red rectangle over the left 48 columns, then a far green one over the whole image, with
// the depth test LESS: 48 x 64 + 64 x 64 fragments are rasterized, 48 x 64 + 16 x 64 pass.
constexpr uint64_t kRasterized = 48 * 64 + 64 * 64, kVisible = 48 * 64 + 16 * 64;

struct OcclusionRun {
  std::vector<uint32_t> pixels;
  uint64_t invocations = 0;  // FRAGMENT_SHADER_INVOCATIONS
  uint32_t counted = 0;      // what the fragment shader counted in its storage buffer
};

class EarlyTests : public GraphicsState {
 protected:
  OcclusionRun Render(const char* skips, VkShaderModule fragment, const Buffer* counter) {
    VkRenderPass pass = MakeRenderPass(1, true);
    if (depth_.image == VK_NULL_HANDLE) {
      depth_ = MakeImage(VK_FORMAT_D32_SFLOAT, VK_IMAGE_USAGE_DEPTH_STENCIL_ATTACHMENT_BIT, VK_IMAGE_ASPECT_DEPTH_BIT);
    }
    VkFramebuffer framebuffer = MakeFramebuffer(pass, {color_.view, depth_.view});
    PipelineOptions o;
    o.render_pass = pass;
    o.depth = true;
    o.fragment = fragment;
    if (counter != nullptr) o.layout = counter_layout_;
    VkPipeline pipeline = MakePipeline(o);
    Buffer vertices = VertexBuffer<4>({Rect(0, 0, 48, 64, 0.25f, kRed), Rect(0, 0, 64, 64, 0.75f, kGreen)});
    if (counter != nullptr) std::memset(counter->mapped, 0, 4);
    setenv("VKSIM_GRAPHICS_SKIPS", skips, 1);
    VkQueryPool queries = FragmentInvocationQueries();
    VkCommandBuffer cb = BeginCommands();
    vkCmdResetQueryPool(cb, queries, 0, 1);
    BeginPass(cb, pass, framebuffer, 2, true);
    vkCmdBeginQuery(cb, queries, 0, 0);
    vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
    if (counter != nullptr) {
      vkCmdBindDescriptorSets(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, counter_layout_, 0, 1, &counter_set_, 0, nullptr);
    }
    Push(cb, 0, 0);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
    vkCmdDraw(cb, 4, 1, 0, 0);
    vkCmdDraw(cb, 4, 1, 4, 0);
    vkCmdEndQuery(cb, queries, 0);
    vkCmdEndRenderPass(cb);
    OcclusionRun run;
    run.pixels = Finish(cb, color_);
    unsetenv("VKSIM_GRAPHICS_SKIPS");
    run.invocations = FragmentInvocations();
    if (counter != nullptr) std::memcpy(&run.counted, counter->mapped, 4);
    ExpectImage(run.pixels, 0, {{0, 0, 48, 64, Rgba8(kRed)}, {48, 0, 64, 64, Rgba8(kGreen)}});
    return run;
  }

  Image depth_;
};

TEST_F(EarlyTests, InferredForAPlainShaderSkippingOccludedFragmentsWithTheSameImage) {
  // graphics_color.frag cannot discard, write depth or memory: the draw tests its fragments
  // before shading, so the occluded part of the green rectangle is never shaded.
  const OcclusionRun on = Render("on", VK_NULL_HANDLE, nullptr);
  const OcclusionRun off = Render("off", VK_NULL_HANDLE, nullptr);
  EXPECT_TRUE(on.pixels == off.pixels);
  if (OnVksim()) {
    EXPECT_EQ(on.invocations, kVisible);
    EXPECT_EQ(off.invocations, kRasterized);  // skips off: every fragment shaded, tested late
  }
}

TEST_F(EarlyTests, NotInferredForAShaderWithSideEffects) {
  // graphics_counter.frag counts its invocations in a storage buffer: every rasterized fragment
  // must run, skips or not (spec: without EarlyFragmentTests the tests follow the shader).
  ASSERT_TRUE(offered_.fragmentStoresAndAtomics);
  Buffer counter = MakeBuffer(16);
  MakeCounterLayout(counter);
  VkShaderModule shader = Module("graphics_counter.frag");
  const OcclusionRun on = Render("on", shader, &counter);
  const OcclusionRun off = Render("off", shader, &counter);
  EXPECT_TRUE(on.pixels == off.pixels);
  EXPECT_EQ(on.counted, kRasterized);
  EXPECT_EQ(off.counted, kRasterized);
  if (OnVksim()) {
    EXPECT_EQ(on.invocations, kRasterized);
  }
}

TEST_F(EarlyTests, DeclaredEarlyTestsHoldWithSkipsOff) {
  // graphics_counter_early.frag declares early_fragment_tests: fragments that fail the depth
  // test never run, whatever VKSIM_GRAPHICS_SKIPS says (a declaration is semantics, not a skip).
  ASSERT_TRUE(offered_.fragmentStoresAndAtomics);
  Buffer counter = MakeBuffer(16);
  MakeCounterLayout(counter);
  VkShaderModule shader = Module("graphics_counter_early.frag");
  const OcclusionRun on = Render("on", shader, &counter);
  const OcclusionRun off = Render("off", shader, &counter);
  EXPECT_TRUE(on.pixels == off.pixels);
  EXPECT_EQ(on.counted, kVisible);
  EXPECT_EQ(off.counted, kVisible);
}


// --- Stencil ----------------------------------------------------------------------------------

// The spec's stencil test and operations on 8 bits, written here without graphics/ (the
// independent reference of these tests).
struct StencilFace {
  VkStencilOp fail = VK_STENCIL_OP_KEEP, pass = VK_STENCIL_OP_KEEP, depth_fail = VK_STENCIL_OP_KEEP;
  VkCompareOp compare = VK_COMPARE_OP_ALWAYS;
  uint32_t compare_mask = 0xFF, write_mask = 0xFF, reference = 0;
};

bool Compares(VkCompareOp op, uint32_t a, uint32_t b) {
  switch (op) {
    case VK_COMPARE_OP_NEVER: return false;
    case VK_COMPARE_OP_LESS: return a < b;
    case VK_COMPARE_OP_EQUAL: return a == b;
    case VK_COMPARE_OP_LESS_OR_EQUAL: return a <= b;
    case VK_COMPARE_OP_GREATER: return a > b;
    case VK_COMPARE_OP_NOT_EQUAL: return a != b;
    case VK_COMPARE_OP_GREATER_OR_EQUAL: return a >= b;
    default: return true;
  }
}

uint8_t Operated(VkStencilOp op, uint8_t s, uint32_t reference) {
  switch (op) {
    case VK_STENCIL_OP_ZERO: return 0;
    case VK_STENCIL_OP_REPLACE: return static_cast<uint8_t>(reference);
    case VK_STENCIL_OP_INCREMENT_AND_CLAMP: return s == 255 ? 255 : static_cast<uint8_t>(s + 1);
    case VK_STENCIL_OP_DECREMENT_AND_CLAMP: return s == 0 ? 0 : static_cast<uint8_t>(s - 1);
    case VK_STENCIL_OP_INVERT: return static_cast<uint8_t>(~s);
    case VK_STENCIL_OP_INCREMENT_AND_WRAP: return static_cast<uint8_t>(s + 1);
    case VK_STENCIL_OP_DECREMENT_AND_WRAP: return static_cast<uint8_t>(s - 1);
    default: return s;  // KEEP
  }
}

// One rectangle drawn with stencil (and optionally depth LESS) tests: the expected color and
// stencil planes, pixel by pixel.
struct Planes {
  std::vector<uint32_t> color = std::vector<uint32_t>(kWidth * kHeight, 0);
  std::vector<uint8_t> stencil = std::vector<uint8_t>(kWidth * kHeight, 0);
  std::vector<float> depth = std::vector<float>(kWidth * kHeight, 1.0f);
};

struct StencilDraw {
  int x0, y0, x1, y1;
  bool front;            // front-facing (else back-facing)
  bool stencil_test = true;
  bool depth_test = false;  // LESS against the stored depth, no depth write
  float z = 0.5f;
  StencilFace front_face, back_face;
  std::array<float, 4> color = kRed;
};

void Model(Planes& planes, const StencilDraw& d) {
  const StencilFace& f = d.front ? d.front_face : d.back_face;
  for (int y = d.y0; y < d.y1; ++y) {
    for (int x = d.x0; x < d.x1; ++x) {
      const size_t i = size_t(y) * kWidth + size_t(x);
      uint8_t& s = planes.stencil[i];
      VkStencilOp op = f.pass;
      bool pass = true;
      if (d.stencil_test && !Compares(f.compare, f.reference & f.compare_mask & 0xFF, s & f.compare_mask)) {
        op = f.fail;
        pass = false;
      } else if (d.depth_test && !(d.z < planes.depth[i])) {
        op = f.depth_fail;
        pass = false;
      }
      if (d.stencil_test) {
        const uint32_t mask = f.write_mask & 0xFF;
        s = static_cast<uint8_t>((s & ~mask) | (Operated(op, s, f.reference) & mask));
      }
      if (pass) planes.color[i] = Rgba8(d.color);
    }
  }
}

// A rectangle's corners as a strip, back-facing (Rect's order) or front-facing (mirrored).
std::array<Vertex, 4> FacingRect(const StencilDraw& d) {
  std::array<Vertex, 4> r = Rect(float(d.x0), float(d.y0), float(d.x1), float(d.y1), d.z, d.color);
  if (d.front) return {r[1], r[0], r[3], r[2]};
  return r;
}

VkStencilOpState OpState(const StencilFace& f) {
  return {f.fail, f.pass, f.depth_fail, f.compare, f.compare_mask, f.write_mask, f.reference};
}

class Stencil : public GraphicsState {
 protected:
  // A pipeline with the stencil state of `d` (static), or with `dynamic` states taken from the
  // command buffer.
  VkPipeline StencilPipeline(const StencilDraw& d, std::vector<VkDynamicState> dynamic = {}) {
    PipelineOptions o;
    o.render_pass = pass_;
    o.stencil = d.stencil_test;
    o.dynamic = std::move(dynamic);
    o.edit = [d](VkPipelineRasterizationStateCreateInfo&, VkPipelineDepthStencilStateCreateInfo& ds,
                 VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo&) {
      ds.depthTestEnable = d.depth_test ? VK_TRUE : VK_FALSE;
      ds.depthWriteEnable = VK_FALSE;
      ds.depthCompareOp = VK_COMPARE_OP_LESS;
      ds.front = OpState(d.front_face);
      ds.back = OpState(d.back_face);
    };
    return MakePipeline(o);
  }

  void SetUp() override {
    GraphicsState::SetUp();
    if (HasFatalFailure()) return;
    pass_ = MakeDepthStencilPass(DepthStencilFormat(), &framebuffer_);
  }

  // Draws every (pipeline, draw) in order after `prepare` (inside the pass), each preceded by
  // its `before` commands, and compares color and stencil with the model.
  struct Step {
    VkPipeline pipeline;
    StencilDraw draw;
    std::function<void(VkCommandBuffer)> before;
  };
  void RunAndCompare(const std::vector<Step>& steps, const std::function<void(VkCommandBuffer, Planes&)>& prepare) {
    std::vector<std::array<Vertex, 4>> rects;
    for (const Step& step : steps) rects.push_back(FacingRect(step.draw));
    Buffer vertices = VertexBuffer<4>(rects);
    Planes expected;
    VkCommandBuffer cb = BeginCommands();
    BeginDepthStencilPass(cb, pass_, framebuffer_, 1.0f, 0);
    prepare(cb, expected);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
    for (uint32_t i = 0; i < steps.size(); ++i) {
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, steps[i].pipeline);
      Push(cb, 0, 0);
      if (steps[i].before) steps[i].before(cb);
      vkCmdDraw(cb, 4, 1, 4 * i, 0);
      Model(expected, steps[i].draw);
    }
    vkCmdEndRenderPass(cb);
    const Readback got = FinishWithDepthStencil(cb);
    int wrong = 0;
    for (uint32_t i = 0; i < kWidth * kHeight && wrong < 8; ++i) {
      if (got.stencil[i] != expected.stencil[i] || got.color[i] != expected.color[i]) {
        ADD_FAILURE() << "pixel (" << i % kWidth << ", " << i / kWidth << "): stencil " << int(got.stencil[i])
                      << " color " << std::hex << got.color[i] << ", expected stencil " << std::dec
                      << int(expected.stencil[i]) << " color " << std::hex << expected.color[i];
        ++wrong;
      }
    }
  }

  // Sets the stored stencil of rows [y0, y1) to `value` (in the pass and in the model).
  void StencilRows(VkCommandBuffer cb, Planes& planes, int y0, int y1, uint8_t value) {
    ClearDepthStencil(cb, VK_IMAGE_ASPECT_STENCIL_BIT, {{0, y0}, {kWidth, uint32_t(y1 - y0)}}, 0, value);
    for (int y = y0; y < y1; ++y) {
      for (uint32_t x = 0; x < kWidth; ++x) planes.stencil[size_t(y) * kWidth + x] = value;
    }
  }

  VkRenderPass pass_ = VK_NULL_HANDLE;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
};

constexpr VkStencilOp kAllStencilOps[8] = {
    VK_STENCIL_OP_KEEP,   VK_STENCIL_OP_ZERO,   VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_INCREMENT_AND_CLAMP,
    VK_STENCIL_OP_DECREMENT_AND_CLAMP, VK_STENCIL_OP_INVERT, VK_STENCIL_OP_INCREMENT_AND_WRAP,
    VK_STENCIL_OP_DECREMENT_AND_WRAP};

TEST_F(Stencil, EveryOpOnPassOnStoredValuesAtBothEnds) {
  // Column i (8 pixels) runs op i on pass over rows holding 0, 1, 0x80 and 255: the clamps and
  // wraps at both ends, against reference 0x5A.
  std::vector<Step> steps;
  for (int i = 0; i < 8; ++i) {
    StencilDraw d{8 * i, 0, 8 * i + 8, 64, false};
    d.back_face.pass = kAllStencilOps[i];
    d.back_face.reference = 0x5A;
    d.front_face = d.back_face;
    steps.push_back({StencilPipeline(d), d, {}});
  }
  RunAndCompare(steps, [&](VkCommandBuffer cb, Planes& planes) {
    StencilRows(cb, planes, 0, 16, 0);
    StencilRows(cb, planes, 16, 32, 1);
    StencilRows(cb, planes, 32, 48, 0x80);
    StencilRows(cb, planes, 48, 64, 255);
  });
}

TEST_F(Stencil, EveryCompareWithFailAndDepthFailOpsAndBothFaces) {
  // Column i compares with op i against rows holding 0x7F, 0x80, 0x81 and (rows 48-63, whose
  // depth is 0 so the depth test fails) 0x80. Back faces (left half of each column): reference
  // 0x80, fail INVERT, depth fail ZERO, pass INCREMENT_AND_CLAMP; front faces (right half):
  // reference 0x81, masks 0xFE, fail DECREMENT_AND_WRAP, depth fail REPLACE, pass INVERT.
  constexpr VkCompareOp kCompares[8] = {VK_COMPARE_OP_NEVER, VK_COMPARE_OP_LESS, VK_COMPARE_OP_EQUAL,
                                        VK_COMPARE_OP_LESS_OR_EQUAL, VK_COMPARE_OP_GREATER,
                                        VK_COMPARE_OP_NOT_EQUAL, VK_COMPARE_OP_GREATER_OR_EQUAL,
                                        VK_COMPARE_OP_ALWAYS};
  std::vector<Step> steps;
  for (int i = 0; i < 8; ++i) {
    StencilDraw d{8 * i, 0, 8 * i + 4, 64, false};
    d.depth_test = true;
    d.back_face = {VK_STENCIL_OP_INVERT, VK_STENCIL_OP_INCREMENT_AND_CLAMP, VK_STENCIL_OP_ZERO, kCompares[i],
                   0xFF, 0xFF, 0x80};
    d.front_face = {VK_STENCIL_OP_DECREMENT_AND_WRAP, VK_STENCIL_OP_INVERT, VK_STENCIL_OP_REPLACE, kCompares[i],
                    0xFE, 0xFE, 0x81};
    VkPipeline pipeline = StencilPipeline(d);
    steps.push_back({pipeline, d, {}});
    d.x0 += 4;
    d.x1 += 4;
    d.front = true;
    d.color = kGreen;
    steps.push_back({pipeline, d, {}});
  }
  RunAndCompare(steps, [&](VkCommandBuffer cb, Planes& planes) {
    StencilRows(cb, planes, 0, 16, 0x7F);
    StencilRows(cb, planes, 16, 32, 0x80);
    StencilRows(cb, planes, 32, 48, 0x81);
    StencilRows(cb, planes, 48, 64, 0x80);
    ClearDepthStencil(cb, VK_IMAGE_ASPECT_DEPTH_BIT, {{0, 48}, {kWidth, 16}}, 0.0f, 0);
    for (size_t i = 48 * kWidth; i < planes.depth.size(); ++i) planes.depth[i] = 0.0f;
  });
}

TEST_F(Stencil, DynamicMasksReferencesOpsAndEnable) {
  const std::vector<VkDynamicState> dynamic = {
      VK_DYNAMIC_STATE_STENCIL_COMPARE_MASK, VK_DYNAMIC_STATE_STENCIL_WRITE_MASK, VK_DYNAMIC_STATE_STENCIL_REFERENCE,
      VK_DYNAMIC_STATE_STENCIL_OP, VK_DYNAMIC_STATE_STENCIL_TEST_ENABLE};
  StencilDraw static_state{0, 0, 0, 0, false};  // what the pipeline says (all dynamic, so unused)
  static_state.back_face = static_state.front_face = {VK_STENCIL_OP_ZERO, VK_STENCIL_OP_ZERO, VK_STENCIL_OP_ZERO,
                                                      VK_COMPARE_OP_NEVER, 0, 0, 0};
  VkPipeline pipeline = StencilPipeline(static_state, dynamic);
  auto set = [](bool enable, const StencilFace& front, const StencilFace& back) {
    return [=](VkCommandBuffer cb) {
      vkCmdSetStencilTestEnable(cb, enable ? VK_TRUE : VK_FALSE);
      for (auto [face, f] : {std::pair{VK_STENCIL_FACE_FRONT_BIT, front}, std::pair{VK_STENCIL_FACE_BACK_BIT, back}}) {
        vkCmdSetStencilOp(cb, face, f.fail, f.pass, f.depth_fail, f.compare);
        vkCmdSetStencilCompareMask(cb, face, f.compare_mask);
        vkCmdSetStencilWriteMask(cb, face, f.write_mask);
        vkCmdSetStencilReference(cb, face, f.reference);
      }
    };
  };
  std::vector<Step> steps;
  // Test off: the color lands, the stencil (0x0F) stays.
  StencilDraw off{0, 0, 16, 64, false};
  off.stencil_test = false;
  steps.push_back({pipeline, off, set(false, {}, {})});
  // REPLACE 0xAB under write mask 0x0F: 0x0F becomes 0x0B.
  StencilDraw replace{16, 0, 32, 64, false};
  replace.back_face = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS, 0xFF,
                       0x0F, 0xAB};
  replace.front_face = replace.back_face;
  steps.push_back({pipeline, replace, set(true, replace.front_face, replace.back_face)});
  // EQUAL under compare mask 0x0F with reference 0x1B: passes on 0x0B (then INVERT to 0xF4);
  // fails on 0x0F (then DECREMENT_AND_CLAMP under write mask 0xF0: 0x0F stays).
  StencilDraw equal{16, 0, 32, 64, false};
  equal.back_face = {VK_STENCIL_OP_DECREMENT_AND_CLAMP, VK_STENCIL_OP_INVERT, VK_STENCIL_OP_KEEP,
                     VK_COMPARE_OP_EQUAL, 0x0F, 0xFF, 0x1B};
  equal.front_face = equal.back_face;
  equal.color = kGreen;
  steps.push_back({pipeline, equal, set(true, equal.front_face, equal.back_face)});
  StencilDraw decrement = equal;
  decrement.x0 = 32;
  decrement.x1 = 48;
  decrement.back_face.write_mask = 0xF0;
  decrement.front_face = decrement.back_face;
  decrement.color = kBlue;
  steps.push_back({pipeline, decrement, set(true, decrement.front_face, decrement.back_face)});
  // Per face: REPLACE with 0x11 on front faces and 0x22 on back faces.
  StencilDraw back{48, 0, 56, 64, false};
  back.back_face = {VK_STENCIL_OP_KEEP, VK_STENCIL_OP_REPLACE, VK_STENCIL_OP_KEEP, VK_COMPARE_OP_ALWAYS, 0xFF, 0xFF,
                    0x22};
  back.front_face = back.back_face;
  back.front_face.reference = 0x11;
  steps.push_back({pipeline, back, set(true, back.front_face, back.back_face)});
  StencilDraw front = back;
  front.x0 = 56;
  front.x1 = 64;
  front.front = true;
  steps.push_back({pipeline, front, {}});
  RunAndCompare(steps, [&](VkCommandBuffer cb, Planes& planes) { StencilRows(cb, planes, 0, 64, 0x0F); });
}

// --- Depth bounds, depth bias, depth clamp ----------------------------------------------------

class DepthState : public GraphicsState {
 protected:
  struct DepthDraw {
    int x0, x1;            // columns; every draw covers all rows
    float z_left, z_right;  // depth at the left and right edges (clip z, w = 1)
    VkPipeline pipeline;
    std::function<void(VkCommandBuffer)> before;
  };
  // Draws each rectangle (rows 0-63) in order after `prepare`, and returns what was rendered.
  Readback Run(VkRenderPass pass, VkFramebuffer framebuffer, const std::vector<DepthDraw>& draws,
               const std::function<void(VkCommandBuffer)>& prepare) {
    std::vector<std::array<Vertex, 4>> rects;
    for (const DepthDraw& d : draws) {
      std::array<Vertex, 4> r = Rect(float(d.x0), 0, float(d.x1), 64, 0, kRed);
      r[0].z = r[2].z = d.z_left;
      r[1].z = r[3].z = d.z_right;
      rects.push_back(r);
    }
    Buffer vertices = VertexBuffer<4>(rects);
    VkCommandBuffer cb = BeginCommands();
    BeginDepthStencilPass(cb, pass, framebuffer, 1.0f, 0);
    if (prepare) prepare(cb);
    VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cb, 0, 1, &vertices.buffer, &offset);
    for (uint32_t i = 0; i < draws.size(); ++i) {
      vkCmdBindPipeline(cb, VK_PIPELINE_BIND_POINT_GRAPHICS, draws[i].pipeline);
      Push(cb, 0, 0);
      if (draws[i].before) draws[i].before(cb);
      vkCmdDraw(cb, 4, 1, 4 * i, 0);
    }
    vkCmdEndRenderPass(cb);
    return FinishWithDepthStencil(cb);
  }

  // A pipeline that writes depth with compare op ALWAYS, after `edit`.
  VkPipeline DepthPipeline(VkRenderPass pass, std::vector<VkDynamicState> dynamic,
                           std::function<void(VkPipelineRasterizationStateCreateInfo&,
                                              VkPipelineDepthStencilStateCreateInfo&)> edit) {
    PipelineOptions o;
    o.render_pass = pass;
    o.dynamic = std::move(dynamic);
    o.edit = [edit](VkPipelineRasterizationStateCreateInfo& raster, VkPipelineDepthStencilStateCreateInfo& ds,
                    VkPipelineMultisampleStateCreateInfo&, VkPipelineColorBlendStateCreateInfo&) {
      ds.depthTestEnable = VK_TRUE;
      ds.depthWriteEnable = VK_TRUE;
      ds.depthCompareOp = VK_COMPARE_OP_ALWAYS;
      edit(raster, ds);
    };
    return MakePipeline(o);
  }
};

TEST_F(DepthState, BoundsTestOnTheStoredDepthStaticAndDynamic) {
  if (!offered_.depthBounds) {
    ASSERT_FALSE(OnVksim()) << "vksim offers depthBounds";
    GTEST_SKIP() << "the driver has no depthBounds";
  }
  VkFramebuffer framebuffer;
  VkRenderPass pass = MakeDepthStencilPass(DepthStencilFormat(), &framebuffer);
  // No depth test: only the bounds test on what rows 0-15 (0.2), 16-31 (0.5), 32-47 (0.8) and
  // 48-63 (1.0) hold decides, and nothing is written to depth.
  auto bounds = [&](std::vector<VkDynamicState> dynamic, float min, float max) {
    return DepthPipeline(pass, std::move(dynamic), [=](auto&, VkPipelineDepthStencilStateCreateInfo& ds) {
      ds.depthTestEnable = VK_FALSE;
      ds.depthWriteEnable = VK_FALSE;
      ds.depthBoundsTestEnable = VK_TRUE;
      ds.minDepthBounds = min;
      ds.maxDepthBounds = max;
    });
  };
  VkPipeline fixed = bounds({}, 0.3f, 0.6f);
  VkPipeline dynamic = bounds({VK_DYNAMIC_STATE_DEPTH_BOUNDS, VK_DYNAMIC_STATE_DEPTH_BOUNDS_TEST_ENABLE}, 0, 0);
  const Readback got = Run(pass, framebuffer,
                           {{0, 32, 0.5f, 0.5f, fixed, {}},
                            {32, 48, 0.5f, 0.5f, dynamic,
                             [](VkCommandBuffer cb) {
                               vkCmdSetDepthBoundsTestEnable(cb, VK_TRUE);
                               vkCmdSetDepthBounds(cb, 0.7f, 1.0f);
                             }},
                            {48, 64, 0.5f, 0.5f, dynamic,
                             [](VkCommandBuffer cb) { vkCmdSetDepthBoundsTestEnable(cb, VK_FALSE); }}},
                           [&](VkCommandBuffer cb) {
                             ClearDepthStencil(cb, VK_IMAGE_ASPECT_DEPTH_BIT, {{0, 0}, {64, 16}}, 0.2f, 0);
                             ClearDepthStencil(cb, VK_IMAGE_ASPECT_DEPTH_BIT, {{0, 16}, {64, 16}}, 0.5f, 0);
                             ClearDepthStencil(cb, VK_IMAGE_ASPECT_DEPTH_BIT, {{0, 32}, {64, 16}}, 0.8f, 0);
                           });
  ExpectImage(got.color, 0, {{0, 16, 32, 32, Rgba8(kRed)}, {32, 32, 48, 64, Rgba8(kRed)}, {48, 0, 64, 64, Rgba8(kRed)}});
}

TEST_F(DepthState, BiasConstantSlopeClampAndDynamic) {
  if (!offered_.depthBiasClamp) {
    ASSERT_FALSE(OnVksim()) << "vksim offers depthBiasClamp";
    GTEST_SKIP() << "the driver has no depthBiasClamp";
  }
  VkFramebuffer framebuffer;
  VkRenderPass pass = MakeDepthStencilPass(VK_FORMAT_D32_SFLOAT, &framebuffer);
  auto biased = [&](float constant, float slope, float clamp) {
    return DepthPipeline(pass, {}, [=](VkPipelineRasterizationStateCreateInfo& raster, auto&) {
      raster.depthBiasEnable = VK_TRUE;
      raster.depthBiasConstantFactor = constant;
      raster.depthBiasSlopeFactor = slope;
      raster.depthBiasClamp = clamp;
    });
  };
  // D32_SFLOAT: r = 2^(e - 23) with e the largest exponent of the primitive's depths (-1 for
  // depths in [0.5, 1), -2 in [0.25, 0.5)); m = |dz/dx| of a rectangle whose depth changes along x.
  VkPipeline constant = biased(1048576.0f, 0, 0);  // 2^20 * 2^-24 = 1/16
  VkPipeline slope = biased(0, 1.0f, 0);           // 1 * (0.25 / 16 per pixel) = 1/64
  VkPipeline clamped = biased(0, 1.0f, 0.01f);     // 1/64, clamped to 0.01
  VkPipeline dynamic = DepthPipeline(pass, {VK_DYNAMIC_STATE_DEPTH_BIAS, VK_DYNAMIC_STATE_DEPTH_BIAS_ENABLE},
                                     [](auto&, auto&) {});
  const Readback got = Run(pass, framebuffer,
                           {{0, 8, 0.5f, 0.5f, constant, {}},
                            {8, 24, 0.5f, 0.75f, slope, {}},
                            {24, 40, 0.5f, 0.75f, clamped, {}},
                            {40, 48, 0.5f, 0.5f, dynamic,
                             [](VkCommandBuffer cb) {
                               vkCmdSetDepthBiasEnable(cb, VK_TRUE);
                               vkCmdSetDepthBias(cb, -1048576.0f, 0, 0);
                             }},
                            {48, 64, 0.5f, 0.5f, dynamic,
                             [](VkCommandBuffer cb) { vkCmdSetDepthBiasEnable(cb, VK_FALSE); }}},
                           {});
  auto expected = [](int x) -> double {
    auto sloped = [](int column, int x0) { return 0.5 + 0.25 * (column - x0 + 0.5) / 16.0; };
    if (x < 8) return 0.5 + 1.0 / 16;
    if (x < 24) return sloped(x, 8) + 1.0 / 64;
    if (x < 40) return sloped(x, 24) + 0.01;
    if (x < 48) return 0.5 - 1.0 / 16;
    return 0.5;
  };
  int wrong = 0;
  for (uint32_t i = 0; i < kWidth * kHeight && wrong < 8; ++i) {
    const double want = expected(int(i % kWidth));
    if (std::abs(got.depth[i] - want) > 2e-6) {
      ADD_FAILURE() << "pixel (" << i % kWidth << ", " << i / kWidth << ") depth " << got.depth[i] << ", expected "
                    << want;
      ++wrong;
    }
  }
}

TEST_F(DepthState, ClampKeepsPrimitivesOutsideTheDepthRange) {
  ASSERT_TRUE(offered_.depthClamp);
  VkFramebuffer framebuffer;
  VkRenderPass pass = MakeDepthStencilPass(VK_FORMAT_D32_SFLOAT, &framebuffer);
  auto clamp = [&](bool enable) {
    return DepthPipeline(pass, {VK_DYNAMIC_STATE_VIEWPORT},
                         [=](VkPipelineRasterizationStateCreateInfo& raster, auto&) {
                           raster.depthClampEnable = enable ? VK_TRUE : VK_FALSE;
                         });
  };
  VkPipeline clamped = clamp(true), clipped = clamp(false);
  auto viewport = [](VkCommandBuffer cb) {
    VkViewport v{0, 0, kWidth, kHeight, 0.0f, 0.5f};
    vkCmdSetViewport(cb, 0, 1, &v);
  };
  // Viewport depth range [0, 0.5]: z = 1.5 clamps to 0.5, z = -0.5 to 0; without clamping both
  // are clipped away; z = 0.5 maps to 0.25 either way.
  const Readback got = Run(pass, framebuffer,
                           {{0, 16, 1.5f, 1.5f, clamped, viewport},
                            {16, 32, -0.5f, -0.5f, clamped, {}},
                            {32, 40, 1.5f, 1.5f, clipped, viewport},
                            {40, 48, -0.5f, -0.5f, clipped, {}},
                            {48, 64, 0.5f, 0.5f, clipped, {}}},
                           {});
  ExpectImage(got.color, 0, {{0, 0, 32, 64, Rgba8(kRed)}, {48, 0, 64, 64, Rgba8(kRed)}});
  for (uint32_t x = 0; x < kWidth; ++x) {
    const float want = x < 16 ? 0.5f : x < 32 ? 0.0f : x < 48 ? 1.0f : 0.25f;
    EXPECT_EQ(got.depth[x], want) << "column " << x;
  }
}


}  // namespace
}  // namespace vksim::test
