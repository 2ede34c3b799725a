// The stage-runner seam with vertex and fragment entry points compiled from GLSL by glslang
// (shaders/stage_vertex.vert, shaders/stage_fragment.frag), run without Vulkan or graphics:
// the test is the launcher, placing per-lane inputs and reading outputs back. Vertex warps
// carry a partial last warp; fragment warps carry 2x2 quads with helper lanes, and check fine
// and coarse derivatives, dropped helper stores, demote-to-helper with the helper query, and
// discard (OpKill) against values computed by hand below. Each runs at several warp widths,
// with and without the SPIR-V optimizer.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "spirv_exec/stage_runner.h"
#include "tests/support/shader_runner.h"

namespace vksim::spirv_exec {
namespace {

struct Config {
  uint32_t warp_width;
  bool optimize;
};

std::shared_ptr<const Program> Build(const std::string& shader, ShaderStage stage, const Config& config,
                                     std::string* error) {
  const std::vector<uint32_t> words = testing::LoadSpirv(VKSIM_TEST_SHADER_DIR, shader);
  ProgramOptions options;
  options.warp_width = config.warp_width;
  options.optimize = config.optimize;
  options.name = shader;
  BuildResult built = BuildProgram(words, "main", stage, {}, options);
  *error = built.error;
  return built.program;
}

// A warp's values of the interface slots, slot-major (stage_runner.h).
class WarpValues {
 public:
  WarpValues(const std::vector<InterfaceSlot>& slots, uint32_t width)
      : slots_(slots), width_(width), bytes_(InterfaceOffset(slots, slots.size(), width)) {}
  const InterfaceSlot* Find(InterfaceBuiltin builtin, uint32_t location = 0) const {
    for (const InterfaceSlot& s : slots_) {
      if (s.builtin == builtin && (builtin != InterfaceBuiltin::kNone || s.location == location)) return &s;
    }
    return nullptr;
  }
  std::byte* At(const InterfaceSlot& slot, uint32_t lane) {
    const auto index = static_cast<size_t>(&slot - slots_.data());
    return bytes_.data() + InterfaceOffset(slots_, index, width_) + size_t{lane} * slot.bytes;
  }
  template <typename T>
  void Set(const InterfaceSlot& slot, uint32_t lane, const T& value) {
    ASSERT_LE(sizeof(T), slot.bytes);
    std::memcpy(At(slot, lane), &value, sizeof(T));
  }
  template <typename T>
  T Get(const InterfaceSlot& slot, uint32_t lane) {
    T value{};
    std::memcpy(&value, At(slot, lane), std::min<size_t>(sizeof(T), slot.bytes));
    return value;
  }
  std::byte* data() { return bytes_.data(); }

 private:
  const std::vector<InterfaceSlot>& slots_;
  uint32_t width_;
  std::vector<std::byte> bytes_;
};

class StageRunnerTest : public ::testing::TestWithParam<Config> {};

struct Vec4 { float x, y, z, w; };
struct Vec3 { float x, y, z; };
struct Vec2 { float x, y; };

TEST_P(StageRunnerTest, VertexWarpsReadInputsAndWriteOutputs) {
  std::string error;
  const auto program = Build("stage_vertex.vert", ShaderStage::kVertex, GetParam(), &error);
  ASSERT_TRUE(program) << error;
  const ProgramInfo& info = GetProgramInfo(*program);
  const uint32_t width = GetParam().warp_width;
  WarpValues probe_in(info.inputs, width), probe_out(info.outputs, width);
  const InterfaceSlot* position_in = probe_in.Find(InterfaceBuiltin::kNone, 0);
  const InterfaceSlot* uv_in = probe_in.Find(InterfaceBuiltin::kNone, 1);
  const InterfaceSlot* vertex_index = probe_in.Find(InterfaceBuiltin::kVertexIndex);
  const InterfaceSlot* instance_index = probe_in.Find(InterfaceBuiltin::kInstanceIndex);
  const InterfaceSlot* position = probe_out.Find(InterfaceBuiltin::kPosition);
  const InterfaceSlot* point_size = probe_out.Find(InterfaceBuiltin::kPointSize);
  const InterfaceSlot* uv_out = probe_out.Find(InterfaceBuiltin::kNone, 0);
  const InterfaceSlot* id_out = probe_out.Find(InterfaceBuiltin::kNone, 1);
  ASSERT_TRUE(position_in && uv_in && vertex_index && instance_index);
  ASSERT_TRUE(position && point_size && uv_out && id_out);
  EXPECT_EQ(position_in->bytes, 12u);
  EXPECT_EQ(position->bytes, 16u);

  // 1.5 warps of vertices: the second warp is partial.
  const uint32_t vertices = width + width / 2;
  const uint32_t warp_count = 2;
  std::vector<WarpValues> in, out;
  std::vector<StageWarp> warps(warp_count);
  for (uint32_t k = 0; k < warp_count; ++k) {
    in.emplace_back(info.inputs, width);
    out.emplace_back(info.outputs, width);
  }
  for (uint32_t k = 0; k < warp_count; ++k) {
    const uint32_t lanes = std::min(width, vertices - k * width);
    for (uint32_t l = 0; l < lanes; ++l) {
      const uint32_t v = k * width + l;
      in[k].Set(*position_in, l, Vec3{float(v), -float(v), 0.25f});
      in[k].Set(*uv_in, l, Vec2{float(v) / 4, 7.0f});
      in[k].Set(*vertex_index, l, v);
      in[k].Set(*instance_index, l, uint32_t{3});
    }
    warps[k].launched = simt::FullMask(lanes);
    warps[k].may_store = warps[k].launched;
    warps[k].inputs = in[k].data();
    warps[k].outputs = out[k].data();
  }
  StageLaunch launch;
  launch.program = program.get();
  launch.warps = warps;
  const DispatchResult result = RunStage(launch);
  ASSERT_FALSE(result.fault) << result.fault.Describe();
  EXPECT_EQ(result.stats.invocations, vertices);
  for (uint32_t k = 0; k < warp_count; ++k) {
    const uint32_t lanes = std::min(width, vertices - k * width);
    EXPECT_EQ(warps[k].kept, simt::FullMask(lanes));
    for (uint32_t l = 0; l < lanes; ++l) {
      const uint32_t v = k * width + l;
      const Vec4 p = out[k].Get<Vec4>(*position, l);
      EXPECT_EQ(p.x, 2.0f * float(v));
      EXPECT_EQ(p.y, -2.0f * float(v));
      EXPECT_EQ(p.z, 0.5f);
      EXPECT_EQ(p.w, 1.0f);
      EXPECT_EQ(out[k].Get<float>(*point_size, l), 3.0f);
      const Vec2 uv = out[k].Get<Vec2>(*uv_out, l);
      EXPECT_EQ(uv.x, 7.0f + float(v));
      EXPECT_EQ(uv.y, float(v) / 4 + 0.5f);
      EXPECT_EQ(out[k].Get<float>(*id_out, l), float(v * 10 + 3)) << "vertex " << v;
    }
  }
  // Hand-computed: vertex 5 of instance 3.
  if (width > 5) {
    EXPECT_EQ(out[0].Get<Vec4>(*position, 5).x, 10.0f);
    EXPECT_EQ(out[0].Get<float>(*id_out, 5), 53.0f);
  }
}

// The fragment test's 4x4 pixels, in 2x2 quads: v(x, y) = x*x + 3y + 5xy, so derivatives
// differ between the rows and columns of a quad (fine) and the quad's first ones (coarse).
float Value(uint32_t x, uint32_t y) { return float(x * x + 3 * y + 5 * x * y); }

enum Action : uint32_t { kKeep = 0, kDiscard = 1, kDemote = 2 };

TEST_P(StageRunnerTest, FragmentQuadsHaveDerivativesHelpersDemoteAndDiscard) {
  std::string error;
  const auto program = Build("stage_fragment.frag", ShaderStage::kFragment, GetParam(), &error);
  ASSERT_TRUE(program) << error;
  const ProgramInfo& info = GetProgramInfo(*program);
  EXPECT_TRUE(info.uses_derivatives);
  const uint32_t width = GetParam().warp_width;
  WarpValues probe_in(info.inputs, width), probe_out(info.outputs, width);
  const InterfaceSlot* value_in = probe_in.Find(InterfaceBuiltin::kNone, 0);
  const InterfaceSlot* action_in = probe_in.Find(InterfaceBuiltin::kNone, 1);
  const InterfaceSlot* frag_coord = probe_in.Find(InterfaceBuiltin::kFragCoord);
  const InterfaceSlot* derivatives = probe_out.Find(InterfaceBuiltin::kNone, 0);
  const InterfaceSlot* extra = probe_out.Find(InterfaceBuiltin::kNone, 1);
  ASSERT_TRUE(value_in && action_in && frag_coord && derivatives && extra);

  // Pixels (x, y) -> lane: quad q covers (2qx..2qx+1, 2qy..2qy+1); lanes 4q..4q+3.
  struct Pixel { uint32_t x, y, warp, lane; bool helper; Action action; };
  std::vector<Pixel> pixels;
  const uint32_t quads_per_warp = width / 4;
  uint32_t quad = 0;
  for (uint32_t qy = 0; qy < 2; ++qy) {
    for (uint32_t qx = 0; qx < 2; ++qx, ++quad) {
      for (uint32_t i = 0; i < 4; ++i) {
        const uint32_t x = 2 * qx + (i & 1), y = 2 * qy + (i >> 1);
        Pixel p{x, y, quad / quads_per_warp, (quad % quads_per_warp) * 4 + i, false, kKeep};
        p.helper = (x == 1 && y == 0) || (x == 3 && y == 3);  // outside the primitive
        if (x == 2 && y == 1) p.action = kDiscard;
        if (x == 0 && y == 3) p.action = kDemote;
        pixels.push_back(p);
      }
    }
  }
  const uint32_t warp_count = (quad + quads_per_warp - 1) / quads_per_warp;
  std::vector<WarpValues> in, out;
  for (uint32_t k = 0; k < warp_count; ++k) {
    in.emplace_back(info.inputs, width);
    out.emplace_back(info.outputs, width);
  }
  std::vector<StageWarp> warps(warp_count);
  for (const Pixel& p : pixels) {
    in[p.warp].Set(*value_in, p.lane, Value(p.x, p.y));
    in[p.warp].Set(*action_in, p.lane, static_cast<uint32_t>(p.action));
    in[p.warp].Set(*frag_coord, p.lane, Vec4{float(p.x) + 0.5f, float(p.y) + 0.5f, 0.0f, 1.0f});
    warps[p.warp].launched |= simt::LaneMask{1} << p.lane;
    if (!p.helper) warps[p.warp].may_store |= simt::LaneMask{1} << p.lane;
  }
  for (uint32_t k = 0; k < warp_count; ++k) {
    warps[k].inputs = in[k].data();
    warps[k].outputs = out[k].data();
  }
  std::vector<uint32_t> words(32, 0);
  DescriptorSetContents set;
  set.bindings.resize(1);
  set.bindings[0].push_back(Descriptor{DescriptorKind::kStorageBuffer,
                                       simt::BufferView{reinterpret_cast<std::byte*>(words.data()), words.size() * 4}});
  StageLaunch launch;
  launch.program = program.get();
  launch.resources.sets[0] = &set;
  launch.warps = warps;
  const DispatchResult result = RunStage(launch);
  ASSERT_FALSE(result.fault) << result.fault.Describe();

  for (const Pixel& p : pixels) {
    const std::string where = "pixel (" + std::to_string(p.x) + ", " + std::to_string(p.y) + ")";
    const uint32_t qx = p.x & ~1u, qy = p.y & ~1u;
    const float fine_dx = Value(qx + 1, p.y) - Value(qx, p.y);
    const float fine_dy = Value(p.x, qy + 1) - Value(p.x, qy);
    const float coarse_dx = Value(qx + 1, qy) - Value(qx, qy);
    const float coarse_dy = Value(qx, qy + 1) - Value(qx, qy);
    const Vec4 d = out[p.warp].Get<Vec4>(*derivatives, p.lane);
    EXPECT_EQ(d.x, fine_dx) << where;
    EXPECT_EQ(d.y, fine_dy) << where;
    EXPECT_EQ(d.z, coarse_dx) << where;
    EXPECT_EQ(d.w, coarse_dy) << where;
    const bool killed = p.action == kDiscard && !p.helper;
    const bool counts = !p.helper && p.action == kKeep;
    EXPECT_EQ(simt::LaneIsSet(warps[p.warp].kept, p.lane), counts) << where;
    // Helper lanes' stores are dropped; demoted lanes store until they are demoted.
    EXPECT_EQ(words[p.y * 4 + p.x], p.helper ? 0u : 1u) << where;
    EXPECT_EQ(words[16 + p.y * 4 + p.x], counts ? 2u : 0u) << where;
    if (!killed) {
      const Vec2 e = out[p.warp].Get<Vec2>(*extra, p.lane);
      EXPECT_EQ(e.x, std::fabs(fine_dx) + std::fabs(fine_dy)) << where;
      EXPECT_EQ(e.y, counts ? 0.0f : 1.0f) << where;  // helperInvocationEXT()
    }
  }
  // Hand-computed, pixel (3, 1): fine dx = v(3,1) - v(2,1) = 27 - 17 = 10; fine dy = v(3,1) -
  // v(3,0) = 27 - 9 = 18; coarse dx = v(3,0) - v(2,0) = 9 - 4 = 5; coarse dy = v(2,1) - v(2,0)
  // = 17 - 4 = 13.
  for (const Pixel& p : pixels) {
    if (p.x != 3 || p.y != 1) continue;
    const Vec4 d = out[p.warp].Get<Vec4>(*derivatives, p.lane);
    EXPECT_EQ(d.x, 10.0f);
    EXPECT_EQ(d.y, 18.0f);
    EXPECT_EQ(d.z, 5.0f);
    EXPECT_EQ(d.w, 13.0f);
  }
}

// A StageSession keeps the machine state between runs: launch after launch on it gives what
// RunStage gives each launch alone (nothing of one run's inputs, outputs or instruction count
// leaks into the next), and a session without a program says so when it is run.
TEST_P(StageRunnerTest, StageSessionRunsLaunchAfterLaunchLikeRunStage) {
  std::string error;
  const auto program = Build("stage_vertex.vert", ShaderStage::kVertex, GetParam(), &error);
  ASSERT_TRUE(program) << error;
  const ProgramInfo& info = GetProgramInfo(*program);
  const uint32_t width = GetParam().warp_width;
  WarpValues probe(info.inputs, width);
  const InterfaceSlot* position_in = probe.Find(InterfaceBuiltin::kNone, 0);
  const InterfaceSlot* uv_in = probe.Find(InterfaceBuiltin::kNone, 1);
  const InterfaceSlot* vertex_index = probe.Find(InterfaceBuiltin::kVertexIndex);
  const InterfaceSlot* instance_index = probe.Find(InterfaceBuiltin::kInstanceIndex);
  ASSERT_TRUE(position_in && uv_in && vertex_index && instance_index);
  // Launch `seed`: one warp of `lanes` vertices whose inputs depend on the seed.
  struct Launch {
    std::vector<WarpValues> in, out;
    std::vector<StageWarp> warps;
  };
  auto make = [&](uint32_t seed, uint32_t lanes) {
    Launch launch;
    launch.in.emplace_back(info.inputs, width);
    launch.out.emplace_back(info.outputs, width);
    launch.warps.resize(1);
    for (uint32_t l = 0; l < lanes; ++l) {
      launch.in[0].Set(*position_in, l, Vec3{float(l + seed), float(seed), 0.25f});
      launch.in[0].Set(*uv_in, l, Vec2{float(seed), float(l)});
      launch.in[0].Set(*vertex_index, l, l * seed);
      launch.in[0].Set(*instance_index, l, seed);
    }
    launch.warps[0].launched = simt::FullMask(lanes);
    launch.warps[0].may_store = launch.warps[0].launched;
    launch.warps[0].inputs = launch.in[0].data();
    launch.warps[0].outputs = launch.out[0].data();
    return launch;
  };
  const uint64_t output_bytes = InterfaceOffset(info.outputs, info.outputs.size(), width);
  StageLaunch base;
  base.program = program.get();
  StageSession session(base);
  for (uint32_t seed : {7u, 2u, 11u}) {
    const uint32_t lanes = seed == 2 ? width : width / 2;
    Launch alone = make(seed, lanes), reused = make(seed, lanes);
    StageLaunch launch = base;
    launch.warps = alone.warps;
    const DispatchResult expected = RunStage(launch);
    const DispatchResult got = session.Run(reused.warps);
    ASSERT_FALSE(expected.fault) << expected.fault.Describe();
    ASSERT_FALSE(got.fault) << got.fault.Describe();
    EXPECT_EQ(got.stats.invocations, expected.stats.invocations);
    EXPECT_EQ(got.stats.warp_instructions, expected.stats.warp_instructions);
    EXPECT_EQ(reused.warps[0].kept, alone.warps[0].kept);
    EXPECT_EQ(std::memcmp(reused.out[0].data(), alone.out[0].data(), output_bytes), 0) << "seed " << seed;
  }
  StageLaunch none;
  StageSession empty(none);
  std::vector<StageWarp> warps(1);
  const DispatchResult refused = empty.Run(warps);
  EXPECT_TRUE(refused.fault);
  EXPECT_NE(refused.fault.detail.find("no program"), std::string::npos) << refused.fault.detail;
}

TEST_P(StageRunnerTest, EntryPointMustMatchTheStage) {
  std::string error;
  EXPECT_FALSE(Build("stage_vertex.vert", ShaderStage::kFragment, GetParam(), &error));
  EXPECT_NE(error.find("no Fragment entry point named 'main'"), std::string::npos) << error;
}

INSTANTIATE_TEST_SUITE_P(Widths, StageRunnerTest,
                         ::testing::Values(Config{8, true}, Config{8, false}, Config{32, true}, Config{32, false},
                                           Config{64, true}),
                         [](const ::testing::TestParamInfo<Config>& param) {
                           return "warp" + std::to_string(param.param.warp_width) +
                                  (param.param.optimize ? "_optimized" : "_as_written");
                         });

}  // namespace
}  // namespace vksim::spirv_exec
