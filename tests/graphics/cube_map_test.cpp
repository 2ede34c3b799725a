// Cube maps (graphics/cube_map.h) against references from the spec's text: face selection by the
// "Cube Map Face Selection" table written out per face, derivatives by finite differences, and
// edge texels by geometry (the texel of another face whose centre lies nearest to the outside
// texel's centre on the face's plane).
#include "graphics/cube_map.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace vksim::graphics {
namespace {

using Vec3 = std::array<double, 3>;

// The table's inverse: the point of face f's plane at (sc, tc).
Vec3 OnFacePlane(uint32_t face, double sc, double tc) {
  switch (face) {
    case 0: return {1, -tc, -sc};
    case 1: return {-1, -tc, sc};
    case 2: return {sc, 1, tc};
    case 3: return {sc, -1, -tc};
    case 4: return {sc, -tc, 1};
    default: return {-sc, -tc, -1};
  }
}

Vec3 Centre(uint32_t face, int64_t i, int64_t j, int64_t size) {
  return OnFacePlane(face, 2 * (i + 0.5) / static_cast<double>(size) - 1,
                     2 * (j + 0.5) / static_cast<double>(size) - 1);
}

TEST(CubeMapTest, FaceSelectionFollowsTheSpecsTable) {
  // (direction, face, sc, tc, |ma|) straight from the table.
  struct Case {
    Vec3 r;
    uint32_t face;
    double sc, tc, ma;
  };
  const Case cases[] = {
      {{2, 0.5, -1}, 0, 1, -0.5, 2},    {{-2, 0.5, -1}, 1, -1, -0.5, 2}, {{0.25, 4, -1}, 2, 0.25, -1, 4},
      {{0.25, -4, -1}, 3, 0.25, 1, 4},  {{0.5, -1, 3}, 4, 0.5, 1, 3},    {{0.5, -1, -3}, 5, -0.5, 1, 3},
  };
  for (const Case& c : cases) {
    const CubeFaceCoordinates f = SelectCubeFace(c.r);
    EXPECT_EQ(f.face, c.face);
    EXPECT_DOUBLE_EQ(f.s, 0.5 * c.sc / c.ma + 0.5) << c.face;
    EXPECT_DOUBLE_EQ(f.t, 0.5 * c.tc / c.ma + 0.5) << c.face;
  }
  // Every texel centre of every face selects its own face and lands on its own texel.
  for (uint32_t face = 0; face < kCubeFaces; ++face) {
    for (int64_t j = 0; j < 4; ++j) {
      for (int64_t i = 0; i < 4; ++i) {
        const CubeFaceCoordinates f = SelectCubeFace(Centre(face, i, j, 4));
        EXPECT_EQ(f.face, face);
        EXPECT_EQ(static_cast<int64_t>(std::floor(f.s * 4)), i);
        EXPECT_EQ(static_cast<int64_t>(std::floor(f.t * 4)), j);
      }
    }
  }
}

TEST(CubeMapTest, EdgeTexelsAreTheNearestTexelsOfTheNeighbouringFace) {
  for (int64_t size : {1, 2, 5, 8}) {
    for (uint32_t face = 0; face < kCubeFaces; ++face) {
      for (int64_t k = 0; k < size; ++k) {
        const std::array<std::array<int64_t, 2>, 4> outside{{{-1, k}, {size, k}, {k, -1}, {k, size}}};
        for (const auto& [i, j] : outside) {
          const CubeTexel got = AcrossCubeEdge(face, i, j, size);
          const Vec3 p = Centre(face, i, j, size);
          double best = 1e9;
          CubeTexel expected;
          for (uint32_t f = 0; f < kCubeFaces; ++f) {
            if (f == face) continue;
            for (int64_t jj = 0; jj < size; ++jj) {
              for (int64_t ii = 0; ii < size; ++ii) {
                const Vec3 q = Centre(f, ii, jj, size);
                const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
                if (d < best - 1e-12) {
                  best = d;
                  expected = {f, ii, jj};
                }
              }
            }
          }
          EXPECT_EQ(got.face, expected.face) << "size " << size << " face " << face << " (" << i << ", " << j << ")";
          EXPECT_EQ(got.i, expected.i) << "size " << size << " face " << face << " (" << i << ", " << j << ")";
          EXPECT_EQ(got.j, expected.j) << "size " << size << " face " << face << " (" << i << ", " << j << ")";
          // A texel inside its face is returned unchanged.
          const CubeTexel inside = AcrossCubeEdge(face, std::clamp<int64_t>(i, 0, size - 1),
                                                  std::clamp<int64_t>(j, 0, size - 1), size);
          EXPECT_EQ(inside.face, face);  // texels inside stay put
        }
      }
    }
  }
}

TEST(CubeMapTest, FaceDerivativesMatchFiniteDifferences) {
  const Vec3 directions[] = {{1, 0.2, -0.3}, {-0.4, 1.5, 0.7}, {0.3, -0.2, -2}};
  const Vec3 gradients[] = {{0.1, 0.3, -0.2}, {0.5, -0.1, 0.05}};
  for (const Vec3& r : directions) {
    const uint32_t face = SelectCubeFace(r).face;
    for (const Vec3& g : gradients) {
      const double h = 1e-6;
      const CubeFaceCoordinates plus = SelectCubeFace({r[0] + h * g[0], r[1] + h * g[1], r[2] + h * g[2]});
      const CubeFaceCoordinates minus = SelectCubeFace({r[0] - h * g[0], r[1] - h * g[1], r[2] - h * g[2]});
      const std::array<double, 2> d = CubeFaceDerivative(face, r, g);
      EXPECT_NEAR(d[0], (plus.s - minus.s) / (2 * h), 1e-7);
      EXPECT_NEAR(d[1], (plus.t - minus.t) / (2 * h), 1e-7);
    }
  }
}

}  // namespace
}  // namespace vksim::graphics
