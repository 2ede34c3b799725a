// Primitive clipping and culling in clip coordinates (Vulkan spec, "Fixed-Function Vertex
// Post-Processing": "Primitive Clipping", and "Clip and Cull Distances").
//
// Strategy: guard band plus exact clipping where it changes pixels. A triangle is clipped
// exactly (Sutherland-Hodgman, in double precision) against the near and far planes
// (0 <= z <= w, unless depth clipping is off), against w > 0, against every enabled user clip
// distance (d >= 0), and against four guard-band planes that keep window coordinates inside
// +-kGuardBandPixels (viewport.h computes them), far outside any viewport. Inside the guard band
// the triangle is not clipped to the viewport's x/y planes: the rasterizer keeps to the pixels
// whose centres lie inside the viewport instead, which produces exactly the fragments of a
// triangle clipped to those planes, without moving its visible edges by re-snapping new vertices.
//
// A new vertex on an edge is always interpolated from the edge's inside end toward its outside
// end, so two triangles that share an edge compute bit-identical new vertices (no cracks).
// Every polygon vertex carries its weights with respect to the primitive's three original
// vertices (linear in clip space): attributes are never interpolated during clipping, they are
// interpolated once per fragment from the original vertices (interpolation.h), and flat
// attributes still come from the original provoking vertex.
//
// Cull distances: a primitive is discarded if, for some cull distance, every vertex has a
// negative value. A primitive with any non-finite position or clip distance is discarded whole
// (the spec leaves its rasterization undefined; vksim draws nothing for it).
#pragma once

#include <array>
#include <cstdint>

namespace vksim::graphics {

inline constexpr uint32_t kMaxClipDistances = 8;
inline constexpr uint32_t kMaxCullDistances = 8;
// Combined clip and cull distances a vertex may have (maxCombinedClipAndCullDistances).
inline constexpr uint32_t kMaxCombinedClipAndCullDistances = 8;

// One vertex as the vertex stage left it.
struct ClipVertex {
  std::array<float, 4> position{};  // clip coordinates (x, y, z, w)
  std::array<float, kMaxClipDistances> clip_distance{};
  std::array<float, kMaxCullDistances> cull_distance{};
  float point_size = 1.0f;  // PointSize (points only; 1.0 when the shader does not write it)
};

// The half-space a * x + b * y + c * z + d * w + offset >= 0 of clip coordinates.
struct ClipPlane {
  double a = 0, b = 0, c = 0, d = 0, offset = 0;
  double Distance(const std::array<double, 4>& clip) const {
    return a * clip[0] + b * clip[1] + c * clip[2] + d * clip[3] + offset;
  }
};

struct ClipState {
  std::array<ClipPlane, 4> guard_band{};  // from GuardBandPlanes(viewport)
  bool depth_clip = true;                 // clip to 0 <= z <= w (off with depth clamp)
  uint32_t clip_distance_count = 0;
  uint32_t cull_distance_count = 0;
};

// One corner of a clipped polygon.
struct PolygonVertex {
  std::array<double, 4> clip{};  // clip coordinates
  std::array<double, kMaxClipDistances> clip_distance{};
  std::array<double, 3> weight{};  // clip = sum of weight[i] * original vertex i (sums to 1)
};

// Each plane can add one corner: 3 + near, far, w, 4 guard-band planes, 8 clip distances.
inline constexpr uint32_t kMaxPolygonVertices = 3 + 7 + kMaxClipDistances;

struct ClippedPolygon {
  std::array<PolygonVertex, kMaxPolygonVertices> vertex{};
  uint32_t count = 0;
};

enum class ClipOutcome : uint8_t {
  kInside,     // no plane cuts it: the polygon is the triangle itself
  kClipped,    // the polygon is what remains inside every plane (3 or more corners)
  kOutside,    // nothing remains (all of it outside some plane, or clipped to nothing)
  kCulled,     // discarded by a cull distance
  kNonFinite,  // a position or distance is NaN or infinite
};

// Clips triangle (v0, v1, v2) and writes the remaining convex polygon, in the triangle's own
// winding, to `out` (for kInside and kClipped).
ClipOutcome ClipTriangle(const ClipState& state, const std::array<const ClipVertex*, 3>& vertices,
                         ClippedPolygon& out);

// The smallest positive w a polygon corner keeps (the w > 0 plane, as w >= this).
inline constexpr double kMinClipW = 1e-30;

}  // namespace vksim::graphics
