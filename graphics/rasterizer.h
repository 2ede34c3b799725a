// Triangle setup and coverage in fixed point (Vulkan spec, "Rasterization": "Polygons", "Basic
// Polygon Rasterization"; subPixelPrecisionBits = 8).
//
// Setup snaps the three window-coordinate vertices to a grid of 1/256 pixel (round to nearest
// even), computes the polygon's area from the snapped coordinates exactly (int64), and from its
// sign the facing: the spec's a = -1/2 * sum(x_i y_(i+1) - x_(i+1) y_i) is positive for a
// triangle that turns counter-clockwise on screen (y grows downward), which is front-facing with
// VK_FRONT_FACE_COUNTER_CLOCKWISE. Zero-area triangles produce no fragments.
//
// Coverage uses one integer edge function per edge, oriented so that the interior is positive:
//   E(X, Y) = a * X + b * Y + c   (X, Y: a sample point in 1/256 pixel)
// A sample point exactly on an edge belongs to the triangle only if the edge is a top edge
// (horizontal, interior below it) or a left edge (interior to its right): with y down and the
// interior positive, that is an edge direction (dx, dy) with dy < 0, or dy == 0 and dx > 0. Two
// triangles sharing an edge see it in opposite directions, so exactly one owns each point on it:
// no pixel is drawn twice or missed (the spec's requirement for a shared edge). Single-sample
// coverage is tested at pixel centres (x + 0.5, y + 0.5); multisampled coverage tests each
// sample point of a SamplePattern (multisample.h holds the standard patterns) the same way.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "graphics/viewport.h"

namespace vksim::graphics {

inline constexpr int kSubpixelBits = 8;
inline constexpr int64_t kSubpixelScale = int64_t{1} << kSubpixelBits;

enum class CullMode : uint8_t { kNone, kFront, kBack, kFrontAndBack };
enum class FrontFace : uint8_t { kCounterClockwise, kClockwise };

// Whether `cull` discards a primitive of this facing.
bool IsCulled(CullMode cull, bool front_facing);

struct FixedPoint {
  int64_t x = 0, y = 0;  // 1/256 pixel
};

// Snaps a window coordinate to the sub-pixel grid (coordinates are within the guard band).
int64_t SnapToSubpixel(double window_coordinate);

struct EdgeFunction {
  int64_t a = 0, b = 0, c = 0;
  int64_t bias = 0;  // 0 for a top or left edge, -1 otherwise: inside iff E + bias >= 0
  int64_t Evaluate(int64_t x, int64_t y) const { return a * x + b * y + c; }
  bool Inside(int64_t value) const { return value + bias >= 0; }
};

struct SetupTriangle {
  std::array<FixedPoint, 3> vertex{};  // snapped, in the primitive's order
  // edge[i] is the edge opposite vertex i (from vertex i+1 to vertex i+2, reversed for negative
  // area): its value at vertex i is double_area, so edge[i](p) / double_area is the screen-space
  // barycentric coordinate of vertex i at p.
  std::array<EdgeFunction, 3> edge{};
  int64_t double_area = 0;  // |2 * area| in 1/256^2 pixel, > 0
  bool front_facing = false;
  PixelRect bounds;  // pixels whose centres lie in the bounding box, within the clip rectangle
};

enum class SetupOutcome : uint8_t { kVisible, kCulled, kDegenerate, kNoPixels };

// Sets up triangle (v0, v1, v2) given in framebuffer coordinates. `clip_rect` is the pixels
// fragments may land on: viewport pixels, scissor and render area intersected.
// `bounds` then holds the pixels one of whose sample points of `pattern` lies in the bounding box
// (with one sample: whose centre does).
SetupOutcome SetupTriangleFromWindow(const std::array<WindowVertex, 3>& vertices, CullMode cull,
                                     FrontFace front_face, const PixelRect& clip_rect,
                                     SetupTriangle& out);
struct SamplePattern;
SetupOutcome SetupTriangleFromWindow(const std::array<WindowVertex, 3>& vertices, CullMode cull,
                                     FrontFace front_face, const PixelRect& clip_rect,
                                     const SamplePattern& pattern, SetupTriangle& out);

// Facing of an already snapped polygon (clipped triangles share their polygon's facing): the
// spec's a, times -2 * 256^2 (so positive means clockwise on screen).
int64_t SnappedCrossProduct(const FixedPoint* corners, uint32_t count);

inline constexpr uint32_t kMaxSamples = 4;

// Where a pixel's samples lie: sample s at pixel corner + offset[s] (1/256 pixel).
struct SamplePattern {
  uint32_t count = 1;
  std::array<FixedPoint, kMaxSamples> offset{};
  // Bounds of the offsets, for classifying a region by its extreme sample points.
  int64_t min_x = 128, min_y = 128, max_x = 128, max_y = 128;
};

// A 2x2 block of pixels at (x, y), (x + 1, y), (x, y + 1), (x + 1, y + 1) with even x and y;
// bit i of `coverage` says pixel i is covered (some sample of it is), bit kMaxSamples * i + s of
// `samples` that sample s of pixel i is. Uncovered pixels of a quad run as helpers.
struct Quad {
  int32_t x = 0, y = 0;
  uint8_t coverage = 0;
  uint16_t samples = 0;
};

// The bits of Quad::samples that belong to pixel `pixel`, shifted down to bits 0..count-1.
inline uint32_t PixelSamples(uint16_t samples, uint32_t pixel) {
  return (samples >> (kMaxSamples * pixel)) & ((1u << kMaxSamples) - 1);
}

// Pixel centre of pixel index p in sub-pixel units.
inline int64_t PixelCentre(int32_t p) { return int64_t{p} * kSubpixelScale + kSubpixelScale / 2; }

enum class RegionCoverage : uint8_t { kNone, kPartial, kFull };

// Whether the triangle covers no pixel centre, some, or all of `region` (non-empty), decided
// from the region's corner pixel centres (edge functions are linear).
RegionCoverage ClassifyRegion(const SetupTriangle& triangle, const PixelRect& region);
// The same for the sample points of `pattern` (the corners of the region's sample-point box).
RegionCoverage ClassifyRegion(const SetupTriangle& triangle, const PixelRect& region,
                              const SamplePattern& pattern);

// Appends the quads of `region` that hold at least one covered pixel, in row-major order of
// quads. A pixel is covered when it lies in `region` and inside all three edges; with
// `region_fully_covered` (ClassifyRegion said kFull) the edge tests are skipped.
void CoverQuads(const SetupTriangle& triangle, const PixelRect& region, bool region_fully_covered,
                std::vector<Quad>& out);
// The same with per-sample coverage at the points of `pattern` (a pixel is covered when any of
// its samples is).
void CoverQuads(const SetupTriangle& triangle, const PixelRect& region, bool region_fully_covered,
                const SamplePattern& pattern, std::vector<Quad>& out);

// The 1-sample pattern (the pixel centre).
const SamplePattern& SingleSamplePattern();

}  // namespace vksim::graphics
