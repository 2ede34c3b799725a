// Clip, divide, transform, cull and set up triangles (see triangle_setup.h).
#include "graphics/triangle_setup.h"

#include <optional>

#include "graphics/lines.h"
#include "graphics/multisample.h"
#include "graphics/points.h"

namespace vksim::graphics {

PixelRect ClipRectangle(const RasterState& state) {
  return Intersect(Intersect(ViewportPixels(state.viewport), state.scissor), state.render_area);
}

SetupOutcome AppendPiece(const RasterState& state, const PixelRect& clip_rect,
                         const std::array<const PolygonVertex*, 3>& corners,
                         const std::array<WindowVertex, 3>& window,
                         const std::array<double, 3>& original_w, const Primitive& primitive,
                         bool front_facing, std::vector<RasterTriangle>& out) {
  RasterTriangle piece;
  const std::optional<SamplePattern> pattern = StandardSamplePattern(state.samples);
  const SetupOutcome outcome = SetupTriangleFromWindow(
      window, CullMode::kNone, FrontFace::kCounterClockwise, clip_rect,
      pattern ? *pattern : SingleSamplePattern(), piece.setup);
  if (outcome != SetupOutcome::kVisible) return outcome;
  piece.setup.front_facing = front_facing;
  piece.interpolants = MakeInterpolants(corners, window, original_w);
  piece.vertex = primitive.vertex;
  piece.provoking = primitive.provoking;
  piece.primitive_id = primitive.primitive_id;
  out.push_back(piece);
  return outcome;
}

ClipState ClipStateOf(const RasterState& state) {
  ClipState clip_state;
  clip_state.guard_band = GuardBandPlanes(state.viewport);
  clip_state.depth_clip = state.depth_clip;
  clip_state.clip_distance_count = state.clip_distance_count;
  clip_state.cull_distance_count = state.cull_distance_count;
  return clip_state;
}

bool CountClipOutcome(ClipOutcome outcome, SetupCounters& counters) {
  switch (outcome) {
    case ClipOutcome::kInside:
      return true;
    case ClipOutcome::kClipped:
      ++counters.clipped;
      return true;
    case ClipOutcome::kOutside:
      ++counters.clipped_away;
      return false;
    case ClipOutcome::kCulled:
      ++counters.cull_distance_culled;
      return false;
    case ClipOutcome::kNonFinite:
      ++counters.non_finite;
      return false;
  }
  return false;
}

uint32_t AppendQuadrilateral(const RasterState& state,
                             const std::array<const PolygonVertex*, 4>& corners,
                             const std::array<WindowVertex, 4>& window,
                             const std::array<double, 3>& original_w, const Primitive& primitive,
                             bool front_facing, PieceKind kind, bool biased,
                             std::vector<RasterTriangle>& out, SetupCounters& counters) {
  const PixelRect clip_rect = ClipRectangle(state);
  uint32_t kept = 0;
  for (uint32_t i = 1; i <= 2; ++i) {
    const size_t before = out.size();
    if (AppendPiece(state, clip_rect, {corners[0], corners[i], corners[i + 1]},
                    {window[0], window[i], window[i + 1]}, original_w, primitive, front_facing,
                    out) == SetupOutcome::kVisible) {
      out[before].kind = kind;
      out[before].biased = biased;
      ++counters.kept_pieces;
      ++kept;
    }
  }
  if (kept == 0) ++counters.outside_clip_rect;
  return kept;
}

namespace {

// Polygon mode line: every edge of the (clipped) polygon as a line of the pipeline's width;
// polygon mode point: every corner that is one of the primitive's own vertices, as a point of
// size 1. Both keep the polygon's facing and take depth bias.
void AppendPolygonOutline(const RasterState& state, const ClippedPolygon& polygon,
                          const std::array<WindowVertex, kMaxPolygonVertices>& window,
                          const std::array<double, 3>& original_w, const Primitive& primitive,
                          bool front_facing, std::vector<RasterTriangle>& out,
                          SetupCounters& counters) {
  for (uint32_t i = 0; i < polygon.count; ++i) {
    if (state.polygon_mode == PolygonMode::kLine) {
      const uint32_t j = (i + 1) % polygon.count;
      AppendLineRectangle(state, LineEnd{&polygon.vertex[i], window[i]},
                          LineEnd{&polygon.vertex[j], window[j]}, state.line_width, original_w,
                          primitive, front_facing, true, out, counters);
    } else {
      const std::array<double, 3>& w = polygon.vertex[i].weight;
      if (w[0] != 1 && w[1] != 1 && w[2] != 1) continue;  // a corner made by clipping
      AppendPointSquare(state, polygon.vertex[i], window[i], 1.0, original_w, primitive,
                        front_facing, true, out, counters);
    }
  }
}

void SetUpTriangle(const RasterState& state, const ClipState& clip_state, const PixelRect& clip_rect,
                   std::span<const ClipVertex> vertices, const Primitive& primitive,
                   std::vector<RasterTriangle>& out, SetupCounters& counters) {
  ++counters.primitives_in;
  if (clip_rect.Empty()) {
    ++counters.outside_clip_rect;
    return;
  }
  ClippedPolygon polygon;
  std::array<WindowVertex, kMaxPolygonVertices> window{};
  std::array<FixedPoint, kMaxPolygonVertices> snapped{};
  const std::array<const ClipVertex*, 3> corners{&vertices[primitive.vertex[0]],
                                                 &vertices[primitive.vertex[1]],
                                                 &vertices[primitive.vertex[2]]};
  if (!CountClipOutcome(ClipTriangle(clip_state, corners, polygon), counters)) return;
  for (uint32_t i = 0; i < polygon.count; ++i) {
    window[i] = ToWindow(state.viewport, polygon.vertex[i].clip);
    snapped[i] = FixedPoint{SnapToSubpixel(window[i].x), SnapToSubpixel(window[i].y)};
  }
  // Positive: clockwise on screen (the spec's a < 0).
  const int64_t outline = SnappedCrossProduct(snapped.data(), polygon.count);
  if (outline == 0) {
    ++counters.degenerate;
    return;
  }
  const bool front_facing = (outline < 0) == (state.front_face == FrontFace::kCounterClockwise);
  if (IsCulled(state.cull, front_facing)) {
    ++counters.face_culled;
    return;
  }
  const std::array<double, 3> original_w{corners[0]->position[3], corners[1]->position[3],
                                         corners[2]->position[3]};
  switch (state.polygon_mode) {
    case PolygonMode::kFill:
      break;
    case PolygonMode::kLine:
    case PolygonMode::kPoint:
      AppendPolygonOutline(state, polygon, window, original_w, primitive, front_facing, out,
                           counters);
      return;
  }
  bool kept_any = false, outside_rect = false;
  for (uint32_t i = 1; i + 1 < polygon.count; ++i) {
    switch (AppendPiece(state, clip_rect, {&polygon.vertex[0], &polygon.vertex[i], &polygon.vertex[i + 1]},
                        {window[0], window[i], window[i + 1]}, original_w, primitive,
                        front_facing, out)) {
      case SetupOutcome::kVisible:
        ++counters.kept_pieces;
        kept_any = true;
        break;
      case SetupOutcome::kCulled:
      case SetupOutcome::kDegenerate:
        break;
      case SetupOutcome::kNoPixels:
        outside_rect = true;
        break;
    }
  }
  if (!kept_any) {
    if (outside_rect) {
      ++counters.outside_clip_rect;
    } else {
      ++counters.degenerate;
    }
  }
}

}  // namespace

void SetUpTriangles(const RasterState& state, std::span<const ClipVertex> vertices,
                    std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                    SetupCounters& counters) {
  RasterState fill = state;
  fill.polygon_mode = PolygonMode::kFill;
  const PixelRect clip_rect = ClipRectangle(state);
  const ClipState clip_state = ClipStateOf(state);
  for (const Primitive& primitive : primitives) {
    if (primitive.vertex_count == 3) {
      SetUpTriangle(fill, clip_state, clip_rect, vertices, primitive, out, counters);
    }
  }
}

void SetUpPrimitives(const RasterState& state, std::span<const ClipVertex> vertices,
                     std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                     SetupCounters& counters) {
  const PixelRect clip_rect = ClipRectangle(state);
  const ClipState clip_state = ClipStateOf(state);
  for (const Primitive& primitive : primitives) {
    switch (primitive.vertex_count) {
      case 3:
        SetUpTriangle(state, clip_state, clip_rect, vertices, primitive, out, counters);
        break;
      case 2:
        SetUpLine(state, vertices, primitive, out, counters);
        break;
      case 1:
        SetUpPoint(state, vertices, primitive, out, counters);
        break;
      default:
        break;  // not a primitive assembly makes
    }
  }
}

}  // namespace vksim::graphics
