// An independent CPU reference for the per-fragment pipeline, written from the Vulkan spec's
// text ("Polygon Rasterization", "Multisampling", "Depth Bounds Test", "Stencil Test", "Depth
// Test", "Depth Bias") without graphics/'s code: the reference keeps its own attachments as
// plain arrays (depth as the attachment's quantized value, stencil as bytes, color as one RGBA8
// word per sample), rasterizes each triangle by brute force over every pixel and sample with
// integer orientation tests and the top-left rule, and applies the spec's tests and operations
// per sample in primitive order. Triangles are given in window coordinates on the 1/256 grid,
// with one depth and one flat color each, so that nothing here depends on interpolation
// rounding. Also a fixture that turns the same triangles into a graphics::RasterizeDraw call
// with a CPU fragment stage (flat color from varyings 0-3) and reads the attachments back from
// their bytes per the format table's documented layouts.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <vector>

#include "graphics/draw.h"

namespace vksim::graphics::reference {

// The spec's standard sample locations ("Multisampling", standard sample locations table).
inline std::vector<std::array<double, 2>> StandardLocations(uint32_t samples) {
  if (samples == 1) return {{0.5, 0.5}};
  if (samples == 2) return {{0.75, 0.75}, {0.25, 0.25}};
  return {{0.375, 0.125}, {0.875, 0.375}, {0.125, 0.625}, {0.625, 0.875}};
}

struct Triangle {
  std::array<std::array<double, 2>, 3> xy{};  // window coordinates, multiples of 1/256
  std::array<double, 3> z{0.5, 0.5, 0.5};
  uint32_t color = 0xFF0000FFu;  // RGBA8, R in the low byte
};

inline bool CompareRef(CompareOp op, double a, double b) {
  switch (op) {
    case CompareOp::kNever: return false;
    case CompareOp::kLess: return a < b;
    case CompareOp::kEqual: return a == b;
    case CompareOp::kLessOrEqual: return a <= b;
    case CompareOp::kGreater: return a > b;
    case CompareOp::kNotEqual: return a != b;
    case CompareOp::kGreaterOrEqual: return a >= b;
    case CompareOp::kAlways: return true;
  }
  return false;
}

// Spec table "Stencil operations", 8 stencil bits.
inline uint8_t StencilOpRef(StencilOp op, uint8_t s, uint8_t ref) {
  switch (op) {
    case StencilOp::kKeep: return s;
    case StencilOp::kZero: return 0;
    case StencilOp::kReplace: return ref;
    case StencilOp::kIncrementAndClamp: return static_cast<uint8_t>(std::min(255, s + 1));
    case StencilOp::kDecrementAndClamp: return static_cast<uint8_t>(std::max(0, s - 1));
    case StencilOp::kInvert: return static_cast<uint8_t>(255 - s);
    case StencilOp::kIncrementAndWrap: return static_cast<uint8_t>((s + 1) % 256);
    case StencilOp::kDecrementAndWrap: return static_cast<uint8_t>((s + 255) % 256);
  }
  return s;
}

struct State {
  uint32_t samples = 1;
  uint32_t sample_mask = ~0u;
  bool has_depth = false;
  uint32_t depth_unorm_bits = 0;  // 0: float depth
  DepthState depth;
  bool has_stencil = false;
  StencilState stencil;
  CullMode cull = CullMode::kNone;
  FrontFace front_face = FrontFace::kCounterClockwise;
};

struct Image {
  int32_t width = 0, height = 0;
  uint32_t samples = 1;
  std::vector<double> depth;     // [sample][y][x]
  std::vector<uint8_t> stencil;  // [sample][y][x]
  std::vector<uint32_t> color;   // [sample][y][x]
  size_t At(int32_t x, int32_t y, uint32_t s) const {
    return (size_t{s} * static_cast<size_t>(height) + static_cast<size_t>(y)) *
               static_cast<size_t>(width) + static_cast<size_t>(x);
  }
};

inline double QuantizeDepth(const State& state, double z) {
  if (state.depth.clamp_enable) z = std::min(std::max(z, state.depth.range_min), state.depth.range_max);
  if (state.depth_unorm_bits == 0) return std::min(std::max(static_cast<double>(static_cast<float>(z)), 0.0), 1.0);
  const double scale = std::pow(2.0, state.depth_unorm_bits) - 1;
  return std::nearbyint(std::min(std::max(z, 0.0), 1.0) * scale) / scale;
}

// Draws `triangles` into `image`. `bias[i]` is added to triangle i's depth.
inline void Draw(const State& state, const std::vector<Triangle>& triangles, Image& image,
                 const std::vector<double>& bias = {}) {
  const auto locations = StandardLocations(state.samples);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Triangle& tri = triangles[t];
    std::array<std::array<int64_t, 2>, 3> v{};
    for (int i = 0; i < 3; ++i) {
      v[i] = {static_cast<int64_t>(std::llround(tri.xy[i][0] * 256)),
              static_cast<int64_t>(std::llround(tri.xy[i][1] * 256))};
    }
    // The spec's a = -1/2 sum (x_i y_(i+1) - x_(i+1) y_i); a > 0 is counter-clockwise.
    int64_t twice_sum = 0;
    for (int i = 0; i < 3; ++i) twice_sum += v[i][0] * v[(i + 1) % 3][1] - v[(i + 1) % 3][0] * v[i][1];
    if (twice_sum == 0) continue;
    const bool ccw = twice_sum < 0;
    const bool front = (state.front_face == FrontFace::kCounterClockwise) == ccw;
    if (state.cull == CullMode::kFrontAndBack || (state.cull == CullMode::kFront && front) ||
        (state.cull == CullMode::kBack && !front)) {
      continue;
    }
    // Walk the corners so that the interior is where Orient > 0.
    std::array<std::array<int64_t, 2>, 3> o = v;
    std::array<double, 3> oz = tri.z;
    auto orient = [](const std::array<int64_t, 2>& a, const std::array<int64_t, 2>& b, int64_t px,
                     int64_t py) { return (b[0] - a[0]) * (py - a[1]) - (b[1] - a[1]) * (px - a[0]); };
    if (orient(o[0], o[1], o[2][0], o[2][1]) < 0) {
      std::swap(o[1], o[2]);
      std::swap(oz[1], oz[2]);
    }
    const double area = static_cast<double>(orient(o[0], o[1], o[2][0], o[2][1]));
    for (int32_t y = 0; y < image.height; ++y) {
      for (int32_t x = 0; x < image.width; ++x) {
        for (uint32_t s = 0; s < state.samples; ++s) {
          if (((state.sample_mask >> s) & 1) == 0) continue;
          const int64_t px = int64_t{x} * 256 + std::llround(locations[s][0] * 256);
          const int64_t py = int64_t{y} * 256 + std::llround(locations[s][1] * 256);
          bool inside = true;
          std::array<double, 3> lambda{};
          for (int e = 0; e < 3; ++e) {
            const auto& a = o[(e + 1) % 3];
            const auto& b = o[(e + 2) % 3];
            const int64_t value = orient(a, b, px, py);
            const int64_t dx = b[0] - a[0], dy = b[1] - a[1];
            // The edge's inward normal (-dy, dx): a top edge (normal straight down in y-down
            // window space) or a left edge (normal pointing to +x) owns its points.
            const bool top_left = -dy > 0 || (dy == 0 && dx > 0);
            if (value < 0 || (value == 0 && !top_left)) inside = false;
            lambda[static_cast<size_t>(e)] = static_cast<double>(value) / area;
          }
          if (!inside) continue;
          const double z_raw = lambda[0] * oz[0] + lambda[1] * oz[1] + lambda[2] * oz[2];
          const double z = static_cast<double>(static_cast<float>(z_raw)) + (bias.empty() ? 0 : bias[t]);
          const size_t at = image.At(x, y, s);
          if (state.has_depth && state.depth.bounds_test_enable &&
              (image.depth[at] < state.depth.bounds_min || image.depth[at] > state.depth.bounds_max)) {
            continue;
          }
          const StencilFaceState& face = front ? state.stencil.front : state.stencil.back;
          const bool stencil_on = state.has_stencil && state.stencil.test_enable;
          auto write_stencil = [&](StencilOp op) {
            if (!stencil_on) return;
            const uint8_t old = image.stencil[at];
            const uint8_t value = StencilOpRef(op, old, static_cast<uint8_t>(face.reference));
            const uint8_t wm = static_cast<uint8_t>(face.write_mask);
            image.stencil[at] = static_cast<uint8_t>((old & ~wm) | (value & wm));
          };
          if (stencil_on &&
              !CompareRef(face.compare_op, face.reference & face.compare_mask & 0xFF,
                          image.stencil[at] & face.compare_mask & 0xFF)) {
            write_stencil(face.fail_op);
            continue;
          }
          if (state.has_depth && state.depth.test_enable) {
            const double q = QuantizeDepth(state, z);
            if (!CompareRef(state.depth.compare_op, q, image.depth[at])) {
              write_stencil(face.depth_fail_op);
              continue;
            }
            if (state.depth.write_enable) image.depth[at] = q;
          }
          write_stencil(face.pass_op);
          image.color[at] = tri.color;
        }
      }
    }
  }
}

// Attachments in memory for the draw under test, with `samples` planes each.
struct Attachment {
  std::vector<std::byte> bytes;
  SubresourceView view;
  Attachment(FormatId format, uint32_t w, uint32_t h, uint32_t samples = 1) {
    view.format = &LookUpFormat(format);
    view.width = w;
    view.height = h;
    view.depth = 1;
    view.row_pitch = w * view.format->texel_bytes;
    view.slice_pitch = view.row_pitch * h;
    view.sample_pitch = view.slice_pitch;
    bytes.resize(view.slice_pitch * samples);
    view.data = bytes.data();
  }
  const std::byte* Texel(uint32_t x, uint32_t y, uint32_t s) const {
    return bytes.data() + s * view.sample_pitch + y * view.row_pitch + x * view.format->texel_bytes;
  }
};

// Depth and stencil read back from bytes per format.h's documented layouts.
inline double DepthBytes(const Attachment& a, uint32_t x, uint32_t y, uint32_t s) {
  const std::byte* p = a.Texel(x, y, s);
  switch (a.view.format->id) {
    case FormatId::kD24_UNORM_S8_UINT: {
      uint32_t word;
      std::memcpy(&word, p, 4);
      return static_cast<double>(word & 0xFFFFFF) / 16777215.0;
    }
    case FormatId::kD16_UNORM: {
      uint16_t word;
      std::memcpy(&word, p, 2);
      return word / 65535.0;
    }
    default: {
      float f;
      std::memcpy(&f, p, 4);
      return f;
    }
  }
}

inline uint8_t StencilBytes(const Attachment& a, uint32_t x, uint32_t y, uint32_t s) {
  const std::byte* p = a.Texel(x, y, s);
  switch (a.view.format->id) {
    case FormatId::kD24_UNORM_S8_UINT: return static_cast<uint8_t>(p[3]);
    case FormatId::kD32_SFLOAT_S8_UINT: return static_cast<uint8_t>(p[4]);
    default: return static_cast<uint8_t>(p[0]);
  }
}

inline uint32_t ColorBytes(const Attachment& a, uint32_t x, uint32_t y, uint32_t s) {
  uint32_t word;
  std::memcpy(&word, a.Texel(x, y, s), 4);
  return word;
}

// Writes the flat varyings 0-3 as the color.
class FlatColorStage : public FragmentStage {
 public:
  bool Shade(FragmentBatch& batch) override {
    if (batch.color_count == 0) return true;
    for (uint32_t lane = 0; lane < batch.LaneCount(); ++lane) {
      for (uint32_t c = 0; c < 4; ++c) {
        batch.color[size_t{lane} * batch.color_count][c] =
            batch.varyings[size_t{lane} * batch.varying_count + c];
      }
    }
    return true;
  }
  bool WritesDepth() const override { return false; }
};

// Vertices and primitives of `triangles` for a viewport (0, 0, w, h), depth range [0, 1].
struct Geometry {
  std::vector<ClipVertex> vertices;
  std::vector<uint32_t> words;  // 4 color floats per vertex
  std::vector<Primitive> primitives;
  std::vector<VaryingSource> varyings{{0, InterpolationMode::kFlat},
                                      {1, InterpolationMode::kFlat},
                                      {2, InterpolationMode::kFlat},
                                      {3, InterpolationMode::kFlat}};
};

inline Geometry MakeGeometry(const std::vector<Triangle>& triangles, int32_t w, int32_t h) {
  Geometry g;
  std::vector<uint32_t> stream;
  for (const Triangle& t : triangles) {
    for (int i = 0; i < 3; ++i) {
      ClipVertex v;
      v.position = {static_cast<float>(t.xy[i][0] * 2 / w - 1), static_cast<float>(t.xy[i][1] * 2 / h - 1),
                    static_cast<float>(t.z[i]), 1.0f};
      stream.push_back(static_cast<uint32_t>(g.vertices.size()));
      g.vertices.push_back(v);
      for (int c = 0; c < 4; ++c) {
        g.words.push_back(std::bit_cast<uint32_t>(static_cast<float>((t.color >> (8 * c)) & 0xFF) / 255.0f));
      }
    }
  }
  AssemblePrimitives(Topology::kTriangleList, ProvokingVertexMode::kFirst, stream, g.primitives);
  return g;
}

inline DrawInput MakeInput(const Geometry& g, int32_t w, int32_t h) {
  DrawInput input;
  input.raster.viewport = Viewport{0, 0, static_cast<float>(w), static_cast<float>(h), 0, 1};
  input.raster.scissor = input.raster.render_area = PixelRect{0, 0, w, h};
  input.vertices = g.vertices;
  input.vertex_words = g.words;
  input.words_per_vertex = 4;
  input.primitives = g.primitives;
  input.varyings = g.varyings;
  return input;
}

}  // namespace vksim::graphics::reference
