// Triangle clipping (see clipping.h): trivial accept and reject by per-plane distances, then
// Sutherland-Hodgman over the planes that cut the triangle, in double precision.
#include "graphics/clipping.h"

#include <cmath>

namespace vksim::graphics {

namespace {

// The planes a triangle is clipped against, in a fixed order; distances of a polygon corner are
// computed from its own clip coordinates and clip distances, so that a shared edge's corners
// depend only on that edge.
struct PlaneSet {
  std::array<ClipPlane, 7> geometric{};
  uint32_t geometric_count = 0;
  uint32_t user_count = 0;  // user clip distances, after the geometric planes

  uint32_t Count() const { return geometric_count + user_count; }
  double Distance(uint32_t plane, const PolygonVertex& v) const {
    return plane < geometric_count ? geometric[plane].Distance(v.clip)
                                   : v.clip_distance[plane - geometric_count];
  }
};

PlaneSet PlanesOf(const ClipState& state) {
  PlaneSet set;
  if (state.depth_clip) {
    set.geometric[set.geometric_count++] = ClipPlane{0, 0, 1, 0, 0};   // z >= 0
    set.geometric[set.geometric_count++] = ClipPlane{0, 0, -1, 1, 0};  // w - z >= 0
  }
  set.geometric[set.geometric_count++] = ClipPlane{0, 0, 0, 1, -kMinClipW};  // w > 0
  for (const ClipPlane& plane : state.guard_band) set.geometric[set.geometric_count++] = plane;
  set.user_count = state.clip_distance_count;
  return set;
}

bool Finite(const ClipVertex& v, const ClipState& state) {
  for (float c : v.position) {
    if (!std::isfinite(c)) return false;
  }
  for (uint32_t i = 0; i < state.clip_distance_count; ++i) {
    if (!std::isfinite(v.clip_distance[i])) return false;
  }
  return true;
}

// The corner where edge (inside, outside) crosses the plane, interpolated from the inside end.
PolygonVertex Intersect(const PolygonVertex& inside, double d_inside, const PolygonVertex& outside,
                        double d_outside) {
  const double t = d_inside / (d_inside - d_outside);
  PolygonVertex v;
  for (size_t i = 0; i < 4; ++i)
    v.clip[i] = inside.clip[i] + t * (outside.clip[i] - inside.clip[i]);
  for (size_t i = 0; i < kMaxClipDistances; ++i) {
    v.clip_distance[i] =
        inside.clip_distance[i] + t * (outside.clip_distance[i] - inside.clip_distance[i]);
  }
  for (size_t i = 0; i < 3; ++i)
    v.weight[i] = inside.weight[i] + t * (outside.weight[i] - inside.weight[i]);
  return v;
}

// One Sutherland-Hodgman pass: keeps the part of `in` where plane distance >= 0.
void ClipAgainst(const PlaneSet& planes, uint32_t plane, const ClippedPolygon& in,
                 ClippedPolygon& out) {
  out.count = 0;
  for (uint32_t i = 0; i < in.count; ++i) {
    const PolygonVertex& a = in.vertex[i];
    const PolygonVertex& b = in.vertex[(i + 1) % in.count];
    const double da = planes.Distance(plane, a);
    const double db = planes.Distance(plane, b);
    const bool a_in = da >= 0, b_in = db >= 0;
    if (a_in) out.vertex[out.count++] = a;
    if (a_in != b_in) {
      out.vertex[out.count++] = a_in ? Intersect(a, da, b, db) : Intersect(b, db, a, da);
    }
  }
}

}  // namespace

ClipOutcome ClipTriangle(const ClipState& state, const std::array<const ClipVertex*, 3>& vertices,
                         ClippedPolygon& out) {
  for (const ClipVertex* v : vertices) {
    if (!Finite(*v, state)) return ClipOutcome::kNonFinite;
  }
  for (uint32_t i = 0; i < state.cull_distance_count; ++i) {
    // NaN compares false, so a NaN cull distance never culls.
    if (vertices[0]->cull_distance[i] < 0 && vertices[1]->cull_distance[i] < 0 &&
        vertices[2]->cull_distance[i] < 0) {
      return ClipOutcome::kCulled;
    }
  }
  ClippedPolygon polygon;
  polygon.count = 3;
  for (size_t i = 0; i < 3; ++i) {
    PolygonVertex& p = polygon.vertex[i];
    for (size_t c = 0; c < 4; ++c) p.clip[c] = vertices[i]->position[c];
    for (size_t c = 0; c < kMaxClipDistances; ++c)
      p.clip_distance[c] = vertices[i]->clip_distance[c];
    p.weight[i] = 1;
  }
  const PlaneSet planes = PlanesOf(state);
  uint32_t cutting_planes = 0;  // bit p: plane p has a corner outside
  for (uint32_t p = 0; p < planes.Count(); ++p) {
    uint32_t outside = 0;
    for (uint32_t i = 0; i < 3; ++i) outside += planes.Distance(p, polygon.vertex[i]) < 0 ? 1 : 0;
    if (outside == 3) return ClipOutcome::kOutside;
    if (outside != 0) cutting_planes |= 1u << p;
  }
  if (cutting_planes == 0) {
    out = polygon;
    return ClipOutcome::kInside;
  }
  ClippedPolygon scratch;
  ClippedPolygon* current = &polygon;
  ClippedPolygon* next = &scratch;
  for (uint32_t p = 0; p < planes.Count(); ++p) {
    if ((cutting_planes & (1u << p)) == 0) continue;
    ClipAgainst(planes, p, *current, *next);
    if (next->count < 3) return ClipOutcome::kOutside;
    std::swap(current, next);
  }
  out = *current;
  return ClipOutcome::kClipped;
}

}  // namespace vksim::graphics
