// Lines, points, polygon modes and logic ops against references written from the spec here:
// rectangular line pixel sets (every sample inside the snapped rectangle, tested by orientation
// against its four edges with the top-left rule, at 1 and 4 samples) and the line's attribute
// parameter t; point squares of several PointSizes with PointCoord; triangles drawn in line and
// point polygon modes; every logic op on UNORM, UINT and SINT attachments with write masks
// (float attachments pass through); hostile lines and points (NaN, huge coordinates, zero
// width, NaN size) that never crash nor write outside the attachment.
#include <gtest/gtest.h>

#include <random>
#include <set>

#include "graphics/lines.h"
#include "graphics/points.h"
#include "tests/graphics/reference_draw.h"

namespace vksim::graphics {
namespace {

using reference::Attachment;

int64_t Snap(double v) { return static_cast<int64_t>(std::nearbyint(v * 256)); }

// The samples inside the convex quadrilateral `q` (sub-pixel corners in order), owned by the
// top-left rule on its edges.
std::set<std::array<int32_t, 3>> QuadSamples(std::array<std::array<int64_t, 2>, 4> q, int32_t size,
                                             uint32_t samples) {
  auto orient = [](const std::array<int64_t, 2>& a, const std::array<int64_t, 2>& b, int64_t px,
                   int64_t py) { return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]); };
  if (orient(q[0], q[1], q[2][0], q[2][1]) < 0) std::swap(q[1], q[3]);
  std::set<std::array<int32_t, 3>> covered;
  const auto locations = reference::StandardLocations(samples);
  for (int32_t y = 0; y < size; ++y) {
    for (int32_t x = 0; x < size; ++x) {
      for (uint32_t s = 0; s < samples; ++s) {
        const int64_t px = int64_t{x} * 256 + std::llround(locations[s][0] * 256);
        const int64_t py = int64_t{y} * 256 + std::llround(locations[s][1] * 256);
        bool inside = true;
        for (int e = 0; e < 4; ++e) {
          const auto& a = q[e];
          const auto& b = q[(e + 1) % 4];
          const int64_t value = orient(a, b, px, py);
          const int64_t dx = b[0] - a[0], dy = b[1] - a[1];
          const bool top_left = -dy > 0 || (dy == 0 && dx > 0);
          if (value < 0 || (value == 0 && !top_left)) inside = false;
        }
        if (inside) covered.insert({x, y, static_cast<int32_t>(s)});
      }
    }
  }
  return covered;
}

std::set<std::array<int32_t, 3>> LineSamples(std::array<double, 2> a, std::array<double, 2> b,
                                             double width, int32_t size, uint32_t samples) {
  const double dx = b[0] - a[0], dy = b[1] - a[1], length = std::hypot(dx, dy);
  const double nx = -dy / length * width / 2, ny = dx / length * width / 2;
  return QuadSamples({{{Snap(a[0] + nx), Snap(a[1] + ny)},
                       {Snap(a[0] - nx), Snap(a[1] - ny)},
                       {Snap(b[0] - nx), Snap(b[1] - ny)},
                       {Snap(b[0] + nx), Snap(b[1] + ny)}}},
                     size, samples);
}

// Records every covered sample's fragment and writes a constant color.
class RecordingStage : public FragmentStage {
 public:
  std::mutex mutex;
  std::vector<std::pair<FragmentLane, std::vector<uint32_t>>> fragments;
  bool Shade(FragmentBatch& batch) override {
    std::lock_guard<std::mutex> lock(mutex);
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      if (batch.color_count > 0) {
        batch.color[size_t{lane} * batch.color_count] = {std::bit_cast<uint32_t>(1.0f), 0, 0,
                                                         std::bit_cast<uint32_t>(1.0f)};
      }
      if (batch.lane[lane].helper) continue;
      fragments.emplace_back(batch.lane[lane],
                             std::vector<uint32_t>(batch.varyings.begin() + lane * batch.varying_count,
                                                   batch.varyings.begin() + (lane + 1) * batch.varying_count));
    }
    return true;
  }
  bool WritesDepth() const override { return false; }
};

struct Drawn {
  std::set<std::array<int32_t, 3>> samples;
  DrawCounters counters;
};

// Draws `vertices` as `topology` (one NoPerspective varying: word 0) and returns the covered
// samples (red written).
Drawn DrawPrimitives(const std::vector<ClipVertex>& vertices, const std::vector<float>& varying,
                     Topology topology, int32_t size, uint32_t samples, RasterState raster,
                     RecordingStage& stage) {
  std::vector<uint32_t> words;
  for (float v : varying) words.push_back(std::bit_cast<uint32_t>(v));
  std::vector<uint32_t> stream(vertices.size());
  for (uint32_t i = 0; i < stream.size(); ++i) stream[i] = i;
  std::vector<Primitive> primitives;
  AssemblePrimitives(topology, ProvokingVertexMode::kFirst, stream, primitives);
  const std::vector<VaryingSource> varyings{{0, InterpolationMode::kNoPerspective}};
  DrawInput input;
  raster.viewport = Viewport{0, 0, static_cast<float>(size), static_cast<float>(size), 0, 1};
  raster.scissor = raster.render_area = PixelRect{0, 0, size, size};
  input.raster = raster;
  input.vertices = vertices;
  input.vertex_words = words;
  input.words_per_vertex = 1;
  input.primitives = primitives;
  input.varyings = varyings;
  input.multisample.samples = samples;
  Attachment color(FormatId::kR8G8B8A8_UNORM, static_cast<uint32_t>(size), static_cast<uint32_t>(size), samples);
  DrawTargets targets;
  targets.color.push_back(ColorTarget{color.view, 0, {}});
  Drawn d;
  EXPECT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, d.counters));
  for (int32_t y = 0; y < size; ++y) {
    for (int32_t x = 0; x < size; ++x) {
      for (uint32_t s = 0; s < samples; ++s) {
        if (reference::ColorBytes(color, static_cast<uint32_t>(x), static_cast<uint32_t>(y), s) != 0) {
          d.samples.insert({x, y, static_cast<int32_t>(s)});
        }
      }
    }
  }
  return d;
}

ClipVertex At(double x, double y, int32_t size, double z = 0.5, double w = 1) {
  ClipVertex v;
  v.position = {static_cast<float>((x * 2 / size - 1) * w), static_cast<float>((y * 2 / size - 1) * w),
                static_cast<float>(z * w), static_cast<float>(w)};
  return v;
}

TEST(LinesTest, RectangularLinePixelSetsMatchTheReference) {
  constexpr int32_t kSize = 40;
  std::mt19937 rng(9);
  std::uniform_int_distribution<int> coord(-2 * 16, (kSize + 2) * 16);
  for (uint32_t samples : {1u, 4u}) {
    for (int i = 0; i < 60; ++i) {
      const std::array<double, 2> a{coord(rng) / 16.0, coord(rng) / 16.0};
      std::array<double, 2> b{coord(rng) / 16.0, coord(rng) / 16.0};
      if (i % 5 == 0) b[1] = a[1];  // horizontal
      if (i % 5 == 1) b[0] = a[0];  // vertical
      if (a == b) continue;
      const double width = i % 3 == 0 ? 1.0 : (i % 3 == 1 ? 2.5 : 4.0);
      RasterState raster;
      raster.line_width = static_cast<float>(width);
      RecordingStage stage;
      const Drawn d = DrawPrimitives({At(a[0], a[1], kSize), At(b[0], b[1], kSize)}, {0, 1},
                                     Topology::kLineList, kSize, samples, raster, stage);
      EXPECT_EQ(d.samples, LineSamples(a, b, width, kSize, samples))
          << "line (" << a[0] << ", " << a[1] << ") - (" << b[0] << ", " << b[1] << ") width "
          << width << " samples " << samples;
      // The attribute is the spec's t = ((p - a) . (b - a)) / |b - a|^2 at the pixel centre.
      const double dx = b[0] - a[0], dy = b[1] - a[1];
      for (const auto& [lane, values] : stage.fragments) {
        const double t = ((lane.frag_coord[0] - a[0]) * dx + (lane.frag_coord[1] - a[1]) * dy) /
                         (dx * dx + dy * dy);
        // Corners snapped to 1/256 pixel move t by up to about 2/256 over the line's length.
        EXPECT_NEAR(std::bit_cast<float>(values[0]), t, 2.0 / 256 / std::hypot(dx, dy) + 1e-5);
        EXPECT_TRUE(lane.front_facing);
      }
    }
  }
}

TEST(LinesTest, PerspectiveCorrectAlongTheLine) {
  // A horizontal line from w = 1 to w = 3: the smooth attribute at screen parameter t is
  // (t / w_b) / ((1 - t) / w_a + t / w_b).
  constexpr int32_t kSize = 32;
  std::vector<ClipVertex> v{At(2, 10.5, kSize, 0.5, 1), At(30, 10.5, kSize, 0.5, 3)};
  std::vector<uint32_t> words{std::bit_cast<uint32_t>(0.0f), std::bit_cast<uint32_t>(1.0f)};
  std::vector<Primitive> primitives;
  AssemblePrimitives(Topology::kLineList, ProvokingVertexMode::kFirst, std::vector<uint32_t>{0, 1}, primitives);
  const std::vector<VaryingSource> varyings{{0, InterpolationMode::kSmooth}};
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, kSize, kSize, 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, kSize, kSize};
  input.vertices = v;
  input.vertex_words = words;
  input.words_per_vertex = 1;
  input.primitives = primitives;
  input.varyings = varyings;
  RecordingStage stage;
  DrawTargets targets;
  DrawCounters counters;
  ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
  ASSERT_EQ(stage.fragments.size(), 28u);  // pixels 2..29 of row 10
  for (const auto& [lane, values] : stage.fragments) {
    const double t = (lane.frag_coord[0] - 2) / 28;
    EXPECT_NEAR(std::bit_cast<float>(values[0]), (t / 3) / ((1 - t) / 1 + t / 3), 1e-5);
  }
}

TEST(PointsTest, SquaresOfPointSizeWithPointCoord) {
  constexpr int32_t kSize = 40;
  std::mt19937 rng(4);
  std::uniform_int_distribution<int> coord(0, kSize * 256);
  const double sizes[] = {1.0, 2.0, 2.5, 7.0, 12.5};
  for (uint32_t samples : {1u, 4u}) {
    for (int i = 0; i < 40; ++i) {
      const double cx = coord(rng) / 256.0, cy = coord(rng) / 256.0, size = sizes[i % 5];
      ClipVertex v = At(cx, cy, kSize);
      v.point_size = static_cast<float>(size);
      RecordingStage stage;
      const Drawn d = DrawPrimitives({v}, {0.25f}, Topology::kPointList, kSize, samples, RasterState{}, stage);
      const double h = size / 2;
      const auto want = QuadSamples({{{Snap(cx - h), Snap(cy - h)},
                                      {Snap(cx + h), Snap(cy - h)},
                                      {Snap(cx + h), Snap(cy + h)},
                                      {Snap(cx - h), Snap(cy + h)}}},
                                    kSize, samples);
      EXPECT_EQ(d.samples, want) << cx << ", " << cy << " size " << size;
      for (const auto& [lane, values] : stage.fragments) {
        EXPECT_NEAR(lane.point_coord[0], 0.5 + (lane.frag_coord[0] - cx) / size, 1e-5);
        EXPECT_NEAR(lane.point_coord[1], 0.5 + (lane.frag_coord[1] - cy) / size, 1e-5);
        if (samples == 1) {  // at 4 samples a pixel may be covered with its centre outside
          EXPECT_GE(lane.point_coord[0], 0.0f);
          EXPECT_LE(lane.point_coord[0], 1.0f);
        }
        EXPECT_EQ(std::bit_cast<float>(values[0]), 0.25f);
      }
    }
  }
}

TEST(PointsTest, APointOutsideTheClipVolumeIsDiscardedWhole) {
  constexpr int32_t kSize = 16;
  ClipVertex v = At(-0.5, 8, kSize);  // centre left of the viewport, size 8 would reach x = 3.5
  v.point_size = 8;
  RecordingStage stage;
  const Drawn d = DrawPrimitives({v}, {0}, Topology::kPointList, kSize, 1, RasterState{}, stage);
  EXPECT_TRUE(d.samples.empty());
  EXPECT_EQ(d.counters.setup.clipped_away, 1u);
}

TEST(PolygonModeTest, LineAndPointModesDrawEdgesAndCorners) {
  constexpr int32_t kSize = 32;
  const std::array<std::array<double, 2>, 3> tri{{{3.25, 4.5}, {28.75, 9.0}, {10.5, 27.25}}};
  std::vector<ClipVertex> v;
  for (const auto& p : tri) v.push_back(At(p[0], p[1], kSize));
  for (PolygonMode mode : {PolygonMode::kLine, PolygonMode::kPoint}) {
    RasterState raster;
    raster.polygon_mode = mode;
    RecordingStage stage;
    const Drawn d = DrawPrimitives(v, {0, 0.5f, 1}, Topology::kTriangleList, kSize, 1, raster, stage);
    std::set<std::array<int32_t, 3>> want;
    for (int i = 0; i < 3; ++i) {
      std::set<std::array<int32_t, 3>> part;
      if (mode == PolygonMode::kLine) {
        part = LineSamples(tri[i], tri[(i + 1) % 3], 1.0, kSize, 1);
      } else {
        const double cx = tri[i][0], cy = tri[i][1];
        part = QuadSamples({{{Snap(cx - 0.5), Snap(cy - 0.5)},
                             {Snap(cx + 0.5), Snap(cy - 0.5)},
                             {Snap(cx + 0.5), Snap(cy + 0.5)},
                             {Snap(cx - 0.5), Snap(cy + 0.5)}}},
                           kSize, 1);
      }
      want.insert(part.begin(), part.end());
    }
    EXPECT_EQ(d.samples, want) << static_cast<int>(mode);
    EXPECT_FALSE(d.samples.empty());
  }
}

TEST(LogicOpTest, EveryOpOnIntegerAndNormalizedFormats) {
  constexpr LogicOp kOps[] = {LogicOp::kClear,  LogicOp::kAnd,          LogicOp::kAndReverse,
                              LogicOp::kCopy,   LogicOp::kAndInverted,  LogicOp::kNoOp,
                              LogicOp::kXor,    LogicOp::kOr,           LogicOp::kNor,
                              LogicOp::kEquivalent, LogicOp::kInvert,   LogicOp::kOrReverse,
                              LogicOp::kCopyInverted, LogicOp::kOrInverted, LogicOp::kNand,
                              LogicOp::kSet};
  // The spec's table, on 8-bit values.
  auto reference_op = [](LogicOp op, uint8_t s, uint8_t d) -> uint8_t {
    const int table[16] = {0, s & d, s & ~d, s, ~s & d, d, s ^ d, s | d, ~(s | d), ~(s ^ d), ~d,
                           s | ~d, ~s, ~s | d, ~(s & d), 0xFF};
    return static_cast<uint8_t>(table[static_cast<int>(op)] & 0xFF);
  };
  for (LogicOp op : kOps) {
    for (uint8_t mask : {uint8_t{kWriteAll}, uint8_t{kWriteR | kWriteB}}) {
      // UNORM: the source is encoded first (0.6 -> round(153) = 153; 0.2 -> 51).
      Attachment unorm(FormatId::kR8G8B8A8_UNORM, 1, 1);
      const uint8_t d8[4] = {0x5A, 0xF0, 0x0F, 0x33};
      std::memcpy(unorm.bytes.data(), d8, 4);
      ColorTarget target{unorm.view, 0, {}};
      target.blend.write_mask = mask;
      target.blend.blend_enable = true;  // ignored with logic ops
      const std::array<uint32_t, 4> out{std::bit_cast<uint32_t>(0.6f), std::bit_cast<uint32_t>(0.2f),
                                        std::bit_cast<uint32_t>(1.0f), std::bit_cast<uint32_t>(0.0f)};
      WriteLogicOpFragment(target, 0, 0, 0, out, op);
      const uint8_t s8[4] = {153, 51, 255, 0};
      for (int c = 0; c < 4; ++c) {
        const uint8_t want = ((mask >> c) & 1) ? reference_op(op, s8[c], d8[c]) : d8[c];
        EXPECT_EQ(static_cast<uint8_t>(unorm.bytes[static_cast<size_t>(c)]), want)
            << static_cast<int>(op) << " c " << c;
      }
      // SINT 16: two's-complement bits, saturated to the channel first.
      Attachment sint(FormatId::kR16G16_SINT, 1, 1);
      const int16_t d16[2] = {-2, 0x1234};
      std::memcpy(sint.bytes.data(), d16, 4);
      ColorTarget sint_target{sint.view, 0, {}};
      sint_target.blend.write_mask = mask;
      WriteLogicOpFragment(sint_target, 0, 0, 0,
                           {static_cast<uint32_t>(-300), 100000u, 0, 0}, op);
      const uint16_t s16[2] = {static_cast<uint16_t>(-300), 0x7FFF};
      for (int c = 0; c < 2; ++c) {
        int16_t got;
        std::memcpy(&got, sint.bytes.data() + 2 * c, 2);
        const auto d = static_cast<uint16_t>(d16[c]);
        const uint16_t want =
            ((mask >> c) & 1)
                ? static_cast<uint16_t>(reference_op(op, static_cast<uint8_t>(s16[c]), static_cast<uint8_t>(d)) |
                                        reference_op(op, static_cast<uint8_t>(s16[c] >> 8), static_cast<uint8_t>(d >> 8)) << 8)
                : d;
        EXPECT_EQ(static_cast<uint16_t>(got), want) << static_cast<int>(op) << " c " << c;
      }
    }
  }
  // A float attachment takes the output as it is.
  Attachment f(FormatId::kR32_SFLOAT, 1, 1);
  WriteLogicOpFragment(ColorTarget{f.view, 0, {}}, 0, 0, 0, {std::bit_cast<uint32_t>(0.75f), 0, 0, 0},
                       LogicOp::kXor);
  float value;
  std::memcpy(&value, f.bytes.data(), 4);
  EXPECT_EQ(value, 0.75f);
  EXPECT_FALSE(LogicOpApplies(LookUpFormat(FormatId::kR8G8B8A8_SRGB)));
  EXPECT_TRUE(LogicOpApplies(LookUpFormat(FormatId::kR8G8B8A8_SNORM)));
}

TEST(HostileTest, LinesAndPointsNeverCrashNorWriteOutside) {
  constexpr int32_t kSize = 24;
  const float nan = std::nanf(""), inf = std::numeric_limits<float>::infinity();
  std::vector<ClipVertex> v;
  auto add = [&](float x, float y, float z, float w, float size = 1) {
    ClipVertex c;
    c.position = {x, y, z, w};
    c.point_size = size;
    v.push_back(c);
  };
  add(nan, 0, 0.5f, 1);
  add(0.5f, 0.5f, 0.5f, 1);
  add(-1e30f, 0, 0.5f, 1);
  add(1e30f, 0.1f, 0.5f, 1);
  add(0, 0, 0.5f, 1, nan);
  add(0, 0, 0.5f, 1, 1e30f);
  add(0, inf, 0.5f, 1);
  add(0.1f, 0.1f, 0.5f, 1e-38f);
  add(0.2f, 0.2f, 0.5f, -1);
  add(0.2f, 0.2f, 0.5f, 1);
  add(0.2f, 0.2f, 0.5f, 1);  // a zero-length line with the one before
  for (Topology topology : {Topology::kPointList, Topology::kLineStrip, Topology::kLineList}) {
    for (float width : {0.0f, 1.0f, nan, 1e30f}) {
      std::vector<uint32_t> words(v.size(), 0);
      std::vector<uint32_t> stream(v.size());
      for (uint32_t i = 0; i < stream.size(); ++i) stream[i] = i;
      std::vector<Primitive> primitives;
      AssemblePrimitives(topology, ProvokingVertexMode::kFirst, stream, primitives);
      DrawInput input;
      input.raster.viewport = Viewport{0, 0, kSize, kSize, 0, 1};
      input.raster.scissor = input.raster.render_area = PixelRect{0, 0, kSize, kSize};
      input.raster.line_width = width;
      input.vertices = v;
      input.vertex_words = words;
      input.words_per_vertex = 1;
      input.primitives = primitives;
      const std::vector<VaryingSource> varyings{{0, InterpolationMode::kSmooth}};
      input.varyings = varyings;
      // The attachment sits inside a larger buffer whose guard bytes must stay untouched.
      std::vector<std::byte> buffer(kSize * kSize * 4 + 2048, std::byte{0xEE});
      SubresourceView view;
      view.format = &LookUpFormat(FormatId::kR8G8B8A8_UNORM);
      view.width = view.height = kSize;
      view.depth = 1;
      view.row_pitch = kSize * 4;
      view.slice_pitch = view.row_pitch * kSize;
      view.data = buffer.data() + 1024;
      DrawTargets targets;
      targets.color.push_back(ColorTarget{view, 0, {}});
      RecordingStage stage;
      DrawCounters counters;
      ASSERT_TRUE(RasterizeDraw(input, targets, stage, DrawOptions{}, counters));
      for (size_t i = 0; i < 1024; ++i) {
        ASSERT_EQ(buffer[i], std::byte{0xEE});
        ASSERT_EQ(buffer[buffer.size() - 1 - i], std::byte{0xEE});
      }
    }
  }
}

}  // namespace
}  // namespace vksim::graphics
