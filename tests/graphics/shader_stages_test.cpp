// The programmable stages on the stage-runner seam with GLSL shaders compiled by glslang: the
// seed thesis's triangle (its vertex shader rotates an upright triangle 90 degrees clockwise,
// its fragment shader paints red) rendered by graphics/ into a 256x256 R8G8B8A8_UNORM image,
// compared pixel for pixel with the Vulkan rasterization rules evaluated here in exact integer
// arithmetic; and varyings (perspective, NoPerspective, Flat), discard, FrontFacing and
// derivatives into two color attachments. Each runs at warp widths 8, 32 and 64 (a batch of 8
// quads spans several warps, one, or half of one).
#include "graphics/shader_stages.h"

#include <gtest/gtest.h>

#include <cstring>

#include "tests/support/shader_runner.h"

namespace vksim::graphics {
namespace {

std::shared_ptr<const spirv_exec::Program> Build(const std::string& name,
                                                 spirv_exec::ShaderStage stage,
                                                 uint32_t warp_width) {
  const std::vector<uint32_t> words = testing::LoadSpirv(VKSIM_GRAPHICS_TEST_SHADER_DIR, name);
  spirv_exec::ProgramOptions options;
  options.warp_width = warp_width;
  options.name = name;
  spirv_exec::BuildResult built = spirv_exec::BuildProgram(words, "main", stage, {}, options);
  EXPECT_TRUE(built.program) << built.error;
  return built.program;
}

struct Image {
  std::vector<std::byte> bytes;
  SubresourceView view;
  Image(uint32_t w, uint32_t h, uint32_t clear) {
    view.format = &LookUpFormat(FormatId::kR8G8B8A8_UNORM);
    view.width = w;
    view.height = h;
    view.depth = 1;
    view.row_pitch = 4 * w;
    view.slice_pitch = view.row_pitch * h;
    bytes.resize(view.slice_pitch);
    for (size_t i = 0; i < bytes.size(); i += 4) std::memcpy(bytes.data() + i, &clear, 4);
    view.data = bytes.data();
  }
  uint32_t At(uint32_t x, uint32_t y) const {
    uint32_t v;
    std::memcpy(&v, bytes.data() + y * view.row_pitch + 4 * x, 4);
    return v;
  }
};

class ShaderStagesTest : public ::testing::TestWithParam<uint32_t> {};

// Runs the vertex stage over `positions` (Location 0) and `colors` (Location 1, if the shader has
// it), then rasterizes a triangle list into `targets`.
bool Draw(const spirv_exec::Program& vs, const spirv_exec::Program& fs,
          const std::vector<std::array<float, 4>>& positions,
          const std::vector<std::array<float, 4>>& colors, uint32_t w, uint32_t h,
          DrawTargets& targets, DrawCounters& counters) {
  std::vector<uint32_t> indices(positions.size());
  for (uint32_t i = 0; i < indices.size(); ++i) indices[i] = i;
  VertexStageLaunch launch;
  launch.program = &vs;
  launch.vertex_index = indices;
  launch.fetch = [&](uint32_t v, const spirv_exec::InterfaceSlot& slot, std::byte* out) {
    const auto& source = slot.location == 0 ? positions[v] : colors[v];
    std::memcpy(out, source.data(), std::min<size_t>(slot.bytes, 16));
  };
  ShadedVertices shaded;
  const spirv_exec::DispatchResult vertex_result = RunVertexStage(launch, shaded);
  EXPECT_FALSE(vertex_result.fault) << vertex_result.fault.Describe();
  std::vector<Primitive> primitives;
  AssemblePrimitives(Topology::kTriangleList, ProvokingVertexMode::kFirst, indices, primitives);
  const std::vector<VaryingSource> varyings = FragmentVaryings(fs);
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, static_cast<float>(w), static_cast<float>(h), 0, 1};
  input.raster.scissor = input.raster.render_area =
      PixelRect{0, 0, static_cast<int32_t>(w), static_cast<int32_t>(h)};
  input.vertices = shaded.clip;
  input.vertex_words = shaded.words;
  input.words_per_vertex = shaded.words_per_vertex;
  input.primitives = primitives;
  input.varyings = varyings;
  SeamFragmentStage stage(fs, {}, nullptr);
  const bool ok = RasterizeDraw(input, targets, stage, DrawOptions{}, counters);
  EXPECT_TRUE(ok) << stage.FaultReport();
  return ok;
}

TEST_P(ShaderStagesTest, ThesisTriangleIsExactlyWhatTheRasterizationRulesGive) {
  const auto vs = Build("thesis_triangle.vert", spirv_exec::ShaderStage::kVertex, GetParam());
  const auto fs = Build("thesis_triangle.frag", spirv_exec::ShaderStage::kFragment, GetParam());
  ASSERT_TRUE(vs && fs);
  Image image(256, 256, 0xff000000u);  // opaque black
  DrawTargets targets;
  targets.color.push_back(ColorTarget{image.view, 0, {}});
  DrawCounters counters;
  // The thesis's upright triangle: top middle, bottom right, bottom left.
  ASSERT_TRUE(Draw(*vs, *fs, {{0, -1, 0, 1}, {1, 1, 0, 1}, {-1, 1, 0, 1}}, {}, 256, 256, targets,
                   counters));
  // Rotated: (1, 0), (-1, 1), (-1, -1) -> framebuffer (256, 128), (0, 256), (0, 0). Pixel (x, y)
  // is covered when its centre lies strictly between the edges y = x / 2 and y = 256 - x / 2
  // (x > 0 holds for every centre); no centre lies exactly on an edge, so the fill rule's ties
  // never arise: in integers, 2x + 1 < 4y + 2 and 4y + 2 < 1023 - 2x.
  uint64_t red = 0;
  for (uint32_t y = 0; y < 256; ++y) {
    for (uint32_t x = 0; x < 256; ++x) {
      const bool inside = 2 * x + 1 < 4 * y + 2 && 4 * y + 2 < 1023 - 2 * x;
      ASSERT_EQ(image.At(x, y), inside ? 0xff0000ffu : 0xff000000u) << x << "," << y;
      red += inside ? 1 : 0;
    }
  }
  EXPECT_EQ(counters.fragment_invocations, red);
  EXPECT_EQ(red, 32768u);  // half the image: the triangle's area, 256 * 256 / 2
  // The thesis lists its first fragments as (row, column): row r covers columns 0..2r for rows
  // 0-9 (its list stops at (9, 18)); the same pixels here, and nothing else in those rows.
  for (uint32_t row = 0; row < 10; ++row) {
    for (uint32_t column = 0; column < 256; ++column) {
      EXPECT_EQ(image.At(column, row) == 0xff0000ffu, column <= 2 * row) << row << "," << column;
    }
  }
}

TEST_P(ShaderStagesTest, VaryingsDiscardFrontFacingAndDerivatives) {
  const auto vs = Build("varyings.vert", spirv_exec::ShaderStage::kVertex, GetParam());
  const auto fs = Build("varyings.frag", spirv_exec::ShaderStage::kFragment, GetParam());
  ASSERT_TRUE(vs && fs);
  Image color(64, 64, 0), extra(64, 64, 0);
  DrawTargets targets;
  targets.color.push_back(ColorTarget{color.view, 0, {}});
  targets.color.push_back(ColorTarget{extra.view, 0, {}});
  DrawCounters counters;
  // Triangle 0 (vertices 0-2, provoking vertex 0: id 1) is the lower-right half, clockwise on
  // screen (back-facing); triangle 1 (vertices 3-5, provoking 3: id 22) the upper-left half,
  // counter-clockwise (front-facing). Neither id is 8, so nothing is discarded.
  const std::vector<std::array<float, 4>> positions{{1, -1, 0.5f, 1}, {1, 1, 0.5f, 1},
                                                    {-1, 1, 0.5f, 1}, {-1, -1, 0.5f, 1},
                                                    {-1, 1, 0.5f, 1}, {1, -1, 0.5f, 1}};
  const std::vector<std::array<float, 4>> colors{{1, 0, 0, 1},          {0, 1, 0, 1},
                                                 {0, 0, 1, 1},          {0.5f, 0.5f, 0.5f, 1},
                                                 {0.5f, 0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}};
  ASSERT_TRUE(Draw(*vs, *fs, positions, colors, 64, 64, targets, counters));
  // Upper-left triangle: flat id 22 -> 22/255, gray, NoPerspective x = 0.5, dFdx(x) = 1.
  const uint32_t upper_left = extra.At(5, 5);
  EXPECT_NEAR(static_cast<double>(upper_left & 0xff), 127.5, 0.5);  // 0.5
  EXPECT_EQ((upper_left >> 8) & 0xff, 22u);                         // flat id
  EXPECT_EQ((upper_left >> 16) & 0xff, 255u);                       // front-facing
  EXPECT_EQ(upper_left >> 24, 255u);                                // dFdx(FragCoord.x) = 1
  EXPECT_NEAR(static_cast<double>(color.At(5, 5) & 0xff), 127.5, 0.5);
  // Lower-right triangle (id 1, vertices (64,0), (64,64), (0,64): clockwise, back-facing).
  // At pixel (60, 40), centre (60.5, 40.5): barycentrics of (64,0), (64,64), (0,64) are
  // (23.5/64, 37/64, 3.5/64), so color = (0.3672, 0.5781, 0.0547) and linear x the same as red.
  const uint32_t lower = color.At(60, 40);
  EXPECT_NEAR(static_cast<double>(lower & 0xff), 23.5 / 64 * 255, 0.51);
  EXPECT_NEAR(static_cast<double>((lower >> 8) & 0xff), 37.0 / 64 * 255, 0.51);
  EXPECT_NEAR(static_cast<double>((lower >> 16) & 0xff), 3.5 / 64 * 255, 0.51);
  const uint32_t lower_extra = extra.At(60, 40);
  EXPECT_NEAR(static_cast<double>(lower_extra & 0xff), 23.5 / 64 * 255, 0.51);
  EXPECT_EQ((lower_extra >> 8) & 0xff, 1u);
  EXPECT_EQ((lower_extra >> 16) & 0xff, 0u);  // back-facing
  EXPECT_EQ(counters.fragment_invocations, 64u * 64u);
  EXPECT_EQ(counters.discarded, 0u);
}

TEST_P(ShaderStagesTest, DiscardedFragmentsWriteNothing) {
  const auto vs = Build("varyings.vert", spirv_exec::ShaderStage::kVertex, GetParam());
  const auto fs = Build("varyings.frag", spirv_exec::ShaderStage::kFragment, GetParam());
  ASSERT_TRUE(vs && fs);
  Image color(32, 32, 0x12345678u);
  DrawTargets targets;
  targets.color.push_back(ColorTarget{color.view, 0, {}});
  DrawCounters counters;
  // Vertex 0 is shaded but unused; the triangle (1, 2, 3) has provoking vertex 1.
  const std::vector<std::array<float, 4>> positions{
      {0, 0, 0, 1}, {-1, -1, 0.5f, 1}, {-1, 1, 0.5f, 1}, {1, -1, 0.5f, 1}};
  const std::vector<std::array<float, 4>> colors(4, {1, 1, 1, 1});
  std::vector<uint32_t> indices{0, 1, 2, 3};
  VertexStageLaunch launch;
  launch.program = vs.get();
  launch.vertex_index = indices;
  launch.fetch = [&](uint32_t v, const spirv_exec::InterfaceSlot& slot, std::byte* out) {
    std::memcpy(out, (slot.location == 0 ? positions[v] : colors[v]).data(),
                std::min<size_t>(slot.bytes, 16));
  };
  ShadedVertices shaded;
  ASSERT_FALSE(RunVertexStage(launch, shaded).fault);
  // One triangle (1, 2, 3): provoking vertex 1, id 1 * 7 + 1 = 8 -> every fragment discards.
  const std::vector<Primitive> primitives{Primitive{{1, 2, 3}, 3, 0, 0}};
  const std::vector<VaryingSource> varyings = FragmentVaryings(*fs);
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, 32, 32, 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, 32, 32};
  input.vertices = shaded.clip;
  input.vertex_words = shaded.words;
  input.words_per_vertex = shaded.words_per_vertex;
  input.primitives = primitives;
  input.varyings = varyings;
  SeamFragmentStage stage(*fs, {}, nullptr);
  ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters)) << stage.FaultReport();
  EXPECT_GT(counters.fragment_invocations, 400u);
  EXPECT_EQ(counters.discarded, counters.fragment_invocations);
  for (uint32_t y = 0; y < 32; ++y) {
    for (uint32_t x = 0; x < 32; ++x) ASSERT_EQ(color.At(x, y), 0x12345678u);
  }
}

INSTANTIATE_TEST_SUITE_P(WarpWidths, ShaderStagesTest, ::testing::Values(8u, 32u, 64u));

}  // namespace
}  // namespace vksim::graphics
