// Multisampling against the spec written out in reference_draw.h and here: per-sample coverage
// of random triangles at 4 (and 2) samples compared sample for sample with the reference (edge
// pixels included), with pipeline sample masks, depth and stencil per sample; the standard
// sample positions; alpha-to-coverage and alpha-to-one; the shader's SampleMask output; sample
// shading (one invocation per covered sample, SampleId, SamplePosition, SampleMaskIn, FragCoord
// at the sample); resolves (average, sample zero for integers, depth min/max).
#include <gtest/gtest.h>

#include <random>

#include "tests/graphics/reference_draw.h"

namespace vksim::graphics {
namespace {

using reference::Attachment;

TEST(MultisampleTest, StandardPositions) {
  for (uint32_t samples : {1u, 2u, 4u}) {
    const std::optional<SamplePattern> pattern = StandardSamplePattern(samples);
    ASSERT_TRUE(pattern);
    ASSERT_EQ(pattern->count, samples);
    const auto want = reference::StandardLocations(samples);
    for (uint32_t s = 0; s < samples; ++s) {
      EXPECT_EQ(pattern->offset[s].x, static_cast<int64_t>(want[s][0] * 256));
      EXPECT_EQ(pattern->offset[s].y, static_cast<int64_t>(want[s][1] * 256));
    }
  }
  EXPECT_FALSE(StandardSamplePattern(3));
  EXPECT_FALSE(StandardSamplePattern(8));  // not offered
}

struct CoverageCase {
  uint32_t samples;
  uint32_t sample_mask;
};

class MultisampleCoverageTest : public testing::TestWithParam<CoverageCase> {};

TEST_P(MultisampleCoverageTest, EverySampleMatchesTheReference) {
  const CoverageCase c = GetParam();
  constexpr int32_t kSize = 72;
  std::mt19937 rng(c.samples * 31 + c.sample_mask);
  int mismatches = 0;
  uint64_t edge_pixels = 0;  // pixels with some but not all samples covered
  for (int round = 0; round < 6; ++round) {
    std::vector<reference::Triangle> triangles;
    // Vertices on a fine grid (1/16 pixel) so that many sample points fall on edges.
    std::uniform_int_distribution<int> coord(-4 * 16, (kSize + 4) * 16);
    const double depths[] = {0.25, 0.5, 0.75};
    for (int i = 0; i < 30; ++i) {
      reference::Triangle t;
      for (auto& p : t.xy) p = {coord(rng) / 16.0, coord(rng) / 16.0};
      const double z = depths[rng() % 3];
      t.z = {z, z, z};
      t.color = static_cast<uint32_t>(rng()) | 0xFF000000u;
      triangles.push_back(t);
    }
    reference::State state;
    state.samples = c.samples;
    state.sample_mask = c.sample_mask;
    state.has_depth = true;
    state.depth.test_enable = state.depth.write_enable = true;
    state.depth.compare_op = CompareOp::kLessOrEqual;
    state.has_stencil = true;
    state.stencil.test_enable = true;
    state.stencil.front.pass_op = StencilOp::kIncrementAndClamp;
    state.stencil.back.pass_op = StencilOp::kInvert;
    state.stencil.front.depth_fail_op = StencilOp::kDecrementAndWrap;
    reference::Image ref{kSize, kSize, c.samples, {}, {}, {}};
    const size_t n = size_t{kSize} * kSize * c.samples;
    ref.depth.assign(n, 1.0);
    ref.stencil.assign(n, 0);
    ref.color.assign(n, 0);
    reference::Draw(state, triangles, ref);

    Attachment color(FormatId::kR8G8B8A8_UNORM, kSize, kSize, c.samples);
    Attachment ds(FormatId::kD32_SFLOAT_S8_UINT, kSize, kSize, c.samples);
    for (uint32_t s = 0; s < c.samples; ++s) {
      for (uint32_t y = 0; y < kSize; ++y) {
        for (uint32_t x = 0; x < kSize; ++x) {
          Texel t;
          t.f[0] = 1.0;
          WriteTexel(SamplePlane(ds.view, s), x, y, 0, kAspectDepth, t);
        }
      }
    }
    const reference::Geometry g = reference::MakeGeometry(triangles, kSize, kSize);
    DrawInput input = reference::MakeInput(g, kSize, kSize);
    input.multisample.samples = c.samples;
    input.multisample.sample_mask = c.sample_mask;
    input.fragment_shader.may_discard = round % 2 == 0;  // late and early (inferred) tests
    input.fragment_shader.has_side_effects = false;
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    targets.depth = DepthTarget{ds.view, 0, state.depth};
    targets.stencil = StencilTarget{ds.view, 0, state.stencil};
    reference::FlatColorStage stage;
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    for (int32_t y = 0; y < kSize; ++y) {
      for (int32_t x = 0; x < kSize; ++x) {
        uint32_t covered = 0;
        for (uint32_t s = 0; s < c.samples; ++s) {
          const size_t at = ref.At(x, y, s);
          const uint32_t ux = static_cast<uint32_t>(x), uy = static_cast<uint32_t>(y);
          covered += ref.color[at] != 0;
          if (reference::ColorBytes(color, ux, uy, s) != ref.color[at] ||
              reference::StencilBytes(ds, ux, uy, s) != ref.stencil[at] ||
              reference::DepthBytes(ds, ux, uy, s) != ref.depth[at]) {
            if (++mismatches < 5) {
              ADD_FAILURE() << "round " << round << " (" << x << ", " << y << ") sample " << s
                            << ": color " << reference::ColorBytes(color, ux, uy, s) << " want "
                            << ref.color[at];
            }
          }
        }
        edge_pixels += covered != 0 && covered != c.samples;
      }
    }
  }
  EXPECT_EQ(mismatches, 0);
  if (c.samples > 1 && c.sample_mask == ~0u) {
    EXPECT_GT(edge_pixels, 500u);
  }
}

INSTANTIATE_TEST_SUITE_P(Samples, MultisampleCoverageTest,
                         testing::Values(CoverageCase{4, ~0u}, CoverageCase{4, 0b1010},
                                         CoverageCase{4, 0b0001}, CoverageCase{2, ~0u},
                                         CoverageCase{1, ~0u}));

TEST(MultisampleTest, AlphaToCoverageMapping) {
  EXPECT_EQ(AlphaToCoverageMask(0.0f, 4), 0u);
  EXPECT_EQ(AlphaToCoverageMask(-1.0f, 4), 0u);
  EXPECT_EQ(AlphaToCoverageMask(std::nanf(""), 4), 0u);
  EXPECT_EQ(AlphaToCoverageMask(1.0f, 4), 0xFu);
  EXPECT_EQ(AlphaToCoverageMask(7.0f, 4), 0xFu);
  EXPECT_EQ(AlphaToCoverageMask(0.5f, 4), 0x3u);
  EXPECT_EQ(AlphaToCoverageMask(0.3f, 4), 0x1u);  // floor(0.3 * 4 + 0.5) = 1 sample
  EXPECT_EQ(AlphaToCoverageMask(0.9f, 4), 0xFu);
  EXPECT_EQ(AlphaToCoverageMask(0.4f, 1), 0x0u);
  EXPECT_EQ(AlphaToCoverageMask(0.5f, 1), 0x1u);
}

// A fullscreen pair with a constant color output (alpha given), drawn at 4 samples.
struct Fullscreen {
  reference::Geometry geometry;
  Fullscreen() {
    reference::Triangle a, b;
    a.xy = {{{0, 0}, {8, 0}, {0, 8}}};
    b.xy = {{{8, 0}, {8, 8}, {0, 8}}};
    geometry = reference::MakeGeometry({a, b}, 8, 8);
  }
};

class ConstantStage : public FragmentStage {
 public:
  std::array<float, 4> rgba{1, 0, 0, 1};
  uint32_t sample_mask_out = ~0u;
  bool Shade(FragmentBatch& batch) override {
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      for (uint32_t c = 0; c < 4; ++c) batch.color[lane][c] = std::bit_cast<uint32_t>(rgba[c]);
      batch.sample_mask[lane] = sample_mask_out;
    }
    return true;
  }
  bool WritesDepth() const override { return false; }
};

TEST(MultisampleTest, AlphaToCoverageAlphaToOneAndSampleMaskOutput) {
  for (int mode = 0; mode < 3; ++mode) {
    Fullscreen f;
    Attachment color(FormatId::kR8G8B8A8_UNORM, 8, 8, 4);
    DrawInput input = reference::MakeInput(f.geometry, 8, 8);
    input.multisample.samples = 4;
    ConstantStage stage;
    stage.rgba = {1, 0, 0, 0.5f};
    uint32_t want_mask = 0xF;
    if (mode == 0) {
      input.multisample.alpha_to_coverage = true;
      want_mask = AlphaToCoverageMask(0.5f, 4);
    } else if (mode == 1) {
      input.multisample.alpha_to_coverage = true;
      input.multisample.alpha_to_one = true;
      want_mask = AlphaToCoverageMask(0.5f, 4);
    } else {
      input.fragment_shader.writes_sample_mask = true;
      stage.sample_mask_out = 0b1001;
      want_mask = 0b1001;
    }
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    const uint32_t alpha = mode == 1 ? 255u : 128u;
    for (uint32_t s = 0; s < 4; ++s) {
      const uint32_t want = ((want_mask >> s) & 1) ? (0xFFu | alpha << 24) : 0u;
      EXPECT_EQ(reference::ColorBytes(color, 3, 5, s), want) << mode << " sample " << s;
    }
  }
}

TEST(MultisampleTest, SampleShadingRunsOncePerCoveredSample) {
  // One triangle covering part of an 8x8 target at 4 samples; the shader writes its SampleId,
  // SamplePosition and SampleMaskIn into the color, so each sample's color says which
  // invocation wrote it.
  reference::Triangle t;
  t.xy = {{{0.3, 0.2}, {7.9, 1.1}, {2.2, 7.7}}};
  const reference::Geometry g = reference::MakeGeometry({t}, 8, 8);
  class SampleStage : public FragmentStage {
   public:
    std::atomic<int> wrong{0};
    bool Shade(FragmentBatch& batch) override {
      if (!batch.per_sample) ++wrong;
      for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
        const FragmentLane& l = batch.lane[lane];
        const auto want = reference::StandardLocations(4)[l.sample_id];
        if (l.sample_position[0] != static_cast<float>(want[0]) ||
            l.sample_position[1] != static_cast<float>(want[1])) {
          ++wrong;
        }
        const float px = l.frag_coord[0] - std::floor(l.frag_coord[0]);
        const float py = l.frag_coord[1] - std::floor(l.frag_coord[1]);
        if (px != l.sample_position[0] || py != l.sample_position[1]) ++wrong;
        if (!l.helper && l.sample_mask_in != (1u << l.sample_id)) ++wrong;
        batch.color[lane] = {std::bit_cast<uint32_t>(static_cast<float>(l.sample_id) / 255.0f),
                             std::bit_cast<uint32_t>(l.sample_position[0]),
                             std::bit_cast<uint32_t>(l.sample_position[1]),
                             std::bit_cast<uint32_t>(1.0f)};
      }
      return true;
    }
    bool WritesDepth() const override { return false; }
  };
  for (bool via_shader : {false, true}) {
    Attachment color(FormatId::kR8G8B8A8_UNORM, 8, 8, 4);
    DrawInput input = reference::MakeInput(g, 8, 8);
    input.multisample.samples = 4;
    if (via_shader) {
      input.fragment_shader.per_sample = true;  // reads SampleId
    } else {
      input.multisample.sample_shading_enable = true;
      input.multisample.min_sample_shading = 0.5;
    }
    DrawTargets targets;
    targets.color.push_back(ColorTarget{color.view, 0, {}});
    SampleStage stage;
    DrawCounters counters;
    ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
    EXPECT_EQ(stage.wrong.load(), 0);
    reference::State state;
    state.samples = 4;
    reference::Image ref{8, 8, 4, {}, {}, {}};
    ref.depth.assign(256, 1.0);
    ref.stencil.assign(256, 0);
    ref.color.assign(256, 0);
    reference::Draw(state, {t}, ref);
    uint64_t covered_samples = 0;
    for (int32_t y = 0; y < 8; ++y) {
      for (int32_t x = 0; x < 8; ++x) {
        for (uint32_t s = 0; s < 4; ++s) {
          const bool covered = ref.color[ref.At(x, y, s)] != 0;
          covered_samples += covered;
          const uint32_t got = reference::ColorBytes(color, static_cast<uint32_t>(x), static_cast<uint32_t>(y), s);
          const auto pos = reference::StandardLocations(4)[s];
          const uint32_t want =
              covered ? (s | static_cast<uint32_t>(std::lround(pos[0] * 255)) << 8 |
                         static_cast<uint32_t>(std::lround(pos[1] * 255)) << 16 | 0xFFu << 24)
                      : 0u;
          EXPECT_EQ(got, want) << x << "," << y << " sample " << s;
        }
      }
    }
    EXPECT_EQ(counters.fragment_invocations, covered_samples);
  }
}

TEST(MultisampleTest, ResolveAveragesFloatsAndTakesSampleZeroOfIntegers) {
  Attachment ms(FormatId::kR8G8B8A8_UNORM, 2, 1, 4);
  Attachment ms_int(FormatId::kR8G8B8A8_UINT, 2, 1, 4);
  for (uint32_t s = 0; s < 4; ++s) {
    const std::byte v[4] = {std::byte(s * 60), std::byte(255), std::byte(0), std::byte(s == 0 ? 255 : 0)};
    std::memcpy(ms.bytes.data() + s * ms.view.sample_pitch + 4, v, 4);
    std::memcpy(ms_int.bytes.data() + s * ms_int.view.sample_pitch + 4, v, 4);
  }
  Attachment out(FormatId::kR8G8B8A8_UNORM, 2, 1), out_int(FormatId::kR8G8B8A8_UINT, 2, 1);
  ResolveRegion(ms.view, 0, 4, out.view, 0, 0, 0, 2, 1, kAspectColor, ResolveMode::kAverage);
  ResolveRegion(ms_int.view, 0, 4, out_int.view, 0, 0, 0, 2, 1, kAspectColor, ResolveMode::kAverage);
  // (0 + 60 + 120 + 180) / 4 = 90; alpha (255 + 0 + 0 + 0) / 4 = 63.75 -> 64.
  EXPECT_EQ(reference::ColorBytes(out, 1, 0, 0), 90u | 255u << 8 | 0u << 16 | 64u << 24);
  EXPECT_EQ(reference::ColorBytes(out_int, 1, 0, 0), 0u | 255u << 8 | 0u << 16 | 255u << 24);
  Attachment depth(FormatId::kD32_SFLOAT, 1, 1, 4);
  for (uint32_t s = 0; s < 4; ++s) {
    const float d = 0.1f * static_cast<float>(s + 1);
    std::memcpy(depth.bytes.data() + s * depth.view.sample_pitch, &d, 4);
  }
  for (auto [mode, want] : {std::pair{ResolveMode::kSampleZero, 0.1f}, std::pair{ResolveMode::kMin, 0.1f},
                            std::pair{ResolveMode::kMax, 0.4f}}) {
    Attachment d(FormatId::kD32_SFLOAT, 1, 1);
    ResolveRegion(depth.view, 0, 4, d.view, 0, 0, 0, 1, 1, kAspectDepth, mode);
    EXPECT_EQ(static_cast<float>(reference::DepthBytes(d, 0, 0, 0)), want);
  }
}

}  // namespace
}  // namespace vksim::graphics
