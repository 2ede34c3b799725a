// Clip, divide, transform, cull and set up triangles (see triangle_setup.h).
#include "graphics/triangle_setup.h"

namespace vksim::graphics {

PixelRect ClipRectangle(const RasterState& state) {
  return Intersect(Intersect(ViewportPixels(state.viewport), state.scissor), state.render_area);
}

void SetUpTriangles(const RasterState& state, std::span<const ClipVertex> vertices,
                    std::span<const Primitive> primitives, std::vector<RasterTriangle>& out,
                    SetupCounters& counters) {
  const PixelRect clip_rect = ClipRectangle(state);
  ClipState clip_state;
  clip_state.guard_band = GuardBandPlanes(state.viewport);
  clip_state.depth_clip = state.depth_clip;
  clip_state.clip_distance_count = state.clip_distance_count;
  clip_state.cull_distance_count = state.cull_distance_count;
  ClippedPolygon polygon;
  std::array<WindowVertex, kMaxPolygonVertices> window{};
  std::array<FixedPoint, kMaxPolygonVertices> snapped{};
  for (const Primitive& primitive : primitives) {
    if (primitive.vertex_count != 3) continue;
    ++counters.primitives_in;
    if (clip_rect.Empty()) {
      ++counters.outside_clip_rect;
      continue;
    }
    const std::array<const ClipVertex*, 3> corners{&vertices[primitive.vertex[0]],
                                                   &vertices[primitive.vertex[1]],
                                                   &vertices[primitive.vertex[2]]};
    switch (ClipTriangle(clip_state, corners, polygon)) {
      case ClipOutcome::kInside:
        break;
      case ClipOutcome::kClipped:
        ++counters.clipped;
        break;
      case ClipOutcome::kOutside:
        ++counters.clipped_away;
        continue;
      case ClipOutcome::kCulled:
        ++counters.cull_distance_culled;
        continue;
      case ClipOutcome::kNonFinite:
        ++counters.non_finite;
        continue;
    }
    for (uint32_t i = 0; i < polygon.count; ++i) {
      window[i] = ToWindow(state.viewport, polygon.vertex[i].clip);
      snapped[i] = FixedPoint{SnapToSubpixel(window[i].x), SnapToSubpixel(window[i].y)};
    }
    // Positive: clockwise on screen (the spec's a < 0).
    const int64_t outline = SnappedCrossProduct(snapped.data(), polygon.count);
    if (outline == 0) {
      ++counters.degenerate;
      continue;
    }
    const bool front_facing = (outline < 0) == (state.front_face == FrontFace::kCounterClockwise);
    if (IsCulled(state.cull, front_facing)) {
      ++counters.face_culled;
      continue;
    }
    const std::array<double, 3> original_w{corners[0]->position[3], corners[1]->position[3],
                                           corners[2]->position[3]};
    bool kept_any = false, outside_rect = false;
    for (uint32_t i = 1; i + 1 < polygon.count; ++i) {
      RasterTriangle piece;
      const std::array<WindowVertex, 3> piece_window{window[0], window[i], window[i + 1]};
      const SetupOutcome outcome = SetupTriangleFromWindow(
          piece_window, CullMode::kNone, state.front_face, clip_rect, piece.setup);
      switch (outcome) {
        case SetupOutcome::kVisible:
          break;
        case SetupOutcome::kCulled:
        case SetupOutcome::kDegenerate:
          continue;
        case SetupOutcome::kNoPixels:
          outside_rect = true;
          continue;
      }
      piece.setup.front_facing = front_facing;
      piece.interpolants =
          MakeInterpolants({&polygon.vertex[0], &polygon.vertex[i], &polygon.vertex[i + 1]},
                           piece_window, original_w);
      piece.vertex = primitive.vertex;
      piece.provoking = primitive.provoking;
      piece.primitive_id = primitive.primitive_id;
      out.push_back(piece);
      ++counters.kept_pieces;
      kept_any = true;
    }
    if (!kept_any) {
      if (outside_rect) {
        ++counters.outside_clip_rect;
      } else {
        ++counters.degenerate;
      }
    }
  }
}

}  // namespace vksim::graphics
