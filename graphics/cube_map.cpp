// Cube map face selection, face-coordinate derivatives and edge texels (cube_map.h), from the
// spec's table of each face's major, s and t axes.
#include "graphics/cube_map.h"

#include <cmath>
#include <cstdlib>

namespace vksim::graphics {
namespace {

using Axis = std::array<int64_t, 3>;

struct FaceAxes {
  Axis major, s, t;
};

// Spec, "Cube Map Face Selection and Transformations": for each face, the major axis direction
// and the directions sc and tc are read along (sc = -rz on +X means s is the -Z axis).
constexpr std::array<FaceAxes, kCubeFaces> kFaces{{
    {{+1, 0, 0}, {0, 0, -1}, {0, -1, 0}},  // +X: sc = -rz, tc = -ry
    {{-1, 0, 0}, {0, 0, +1}, {0, -1, 0}},  // -X: sc = +rz, tc = -ry
    {{0, +1, 0}, {+1, 0, 0}, {0, 0, +1}},  // +Y: sc = +rx, tc = +rz
    {{0, -1, 0}, {+1, 0, 0}, {0, 0, -1}},  // -Y: sc = +rx, tc = -rz
    {{0, 0, +1}, {+1, 0, 0}, {0, -1, 0}},  // +Z: sc = +rx, tc = -ry
    {{0, 0, -1}, {-1, 0, 0}, {0, -1, 0}},  // -Z: sc = -rx, tc = -ry
}};

template <typename T>
T Dot(const Axis& axis, const std::array<T, 3>& v) {
  return static_cast<T>(axis[0]) * v[0] + static_cast<T>(axis[1]) * v[1] + static_cast<T>(axis[2]) * v[2];
}

uint32_t FaceWithMajor(const Axis& major) {
  for (uint32_t f = 0; f < kCubeFaces; ++f) {
    if (kFaces[f].major == major) return f;
  }
  return 0;  // unreachable: every signed unit axis is some face's major axis
}

Axis Scaled(const Axis& axis, int64_t k) { return {axis[0] * k, axis[1] * k, axis[2] * k}; }

Axis Sum(const Axis& a, const Axis& b, const Axis& c) {
  return {a[0] + b[0] + c[0], a[1] + b[1] + c[1], a[2] + b[2] + c[2]};
}

}  // namespace

CubeFaceCoordinates SelectCubeFace(const std::array<double, 3>& r) {
  const double ax = std::fabs(r[0]), ay = std::fabs(r[1]), az = std::fabs(r[2]);
  CubeFaceCoordinates out;
  if (ax >= ay && ax >= az) {
    out.face = r[0] >= 0 ? 0 : 1;
  } else if (ay >= az) {
    out.face = r[1] >= 0 ? 2 : 3;
  } else {
    out.face = r[2] >= 0 ? 4 : 5;
  }
  const FaceAxes& axes = kFaces[out.face];
  const double ma = Dot(axes.major, r);
  if (!(ma > 0)) return out;  // zero (or NaN) direction: the face's centre
  out.s = 0.5 * Dot(axes.s, r) / ma + 0.5;
  out.t = 0.5 * Dot(axes.t, r) / ma + 0.5;
  return out;
}

std::array<double, 2> CubeFaceDerivative(uint32_t face, const std::array<double, 3>& r,
                                         const std::array<double, 3>& dr) {
  const FaceAxes& axes = kFaces[face];
  const double ma = Dot(axes.major, r), dma = Dot(axes.major, dr);
  if (!(ma > 0)) return {0, 0};
  const double sc = Dot(axes.s, r), dsc = Dot(axes.s, dr);
  const double tc = Dot(axes.t, r), dtc = Dot(axes.t, dr);
  return {0.5 * (dsc * ma - sc * dma) / (ma * ma), 0.5 * (dtc * ma - tc * dma) / (ma * ma)};
}

CubeTexel AcrossCubeEdge(uint32_t face, int64_t i, int64_t j, int64_t size) {
  // Half-texel units: the face spans [-size, size] along s and t, texel centres are odd offsets
  // (size - 1 - 2i mirrored), and the major axis is at distance `size`.
  const int64_t a = 2 * i + 1 - size, b = 2 * j + 1 - size;
  const int64_t past_a = std::llabs(a) - size, past_b = std::llabs(b) - size;
  if (past_a <= 0 && past_b <= 0) return {face, i, j};
  const FaceAxes& axes = kFaces[face];
  // The texel centre folded over the edge it lies past: the distance past the edge moves from
  // that axis to the major one.
  Axis folded;
  Axis next_major;
  if (past_a > 0) {
    const int64_t side = a > 0 ? 1 : -1;
    folded = Sum(Scaled(axes.major, size - past_a), Scaled(axes.s, side * size), Scaled(axes.t, b));
    next_major = Scaled(axes.s, side);
  } else {
    const int64_t side = b > 0 ? 1 : -1;
    folded = Sum(Scaled(axes.major, size - past_b), Scaled(axes.s, a), Scaled(axes.t, side * size));
    next_major = Scaled(axes.t, side);
  }
  const uint32_t next = FaceWithMajor(next_major);
  const int64_t next_a = Dot(kFaces[next].s, folded), next_b = Dot(kFaces[next].t, folded);
  return {next, (next_a + size - 1) / 2, (next_b + size - 1) / 2};
}

}  // namespace vksim::graphics
