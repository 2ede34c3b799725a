// Cube maps as pure functions (Vulkan spec, "Cube Map Face Selection and Transformations",
// "Cube Map Derivative Transformations", "Cube Map Edge Handling"): a direction picks a face and
// 2-D face coordinates; gradients of the direction become gradients of the face coordinates (for
// the level of detail); and a texel one step outside its face, as linear filtering reaches it,
// is the texel of the neighbouring face that touches it (seamless filtering).
//
// Face k of a cube is array layer 6 * cube + k, in the spec's order +X, -X, +Y, -Y, +Z, -Z. For
// face k, a direction r is r = M * |ma| + S * sc + T * tc with the face's three signed unit axes
// (major, s and t; the spec's table), so sc = S . r, tc = T . r, |ma| = M . r, and
// s_face = sc / (2 |ma|) + 1/2, t_face = tc / (2 |ma|) + 1/2.
//
// Edge texels are found by folding: the centre of a texel one step outside the face lies on the
// face's plane, half a texel past the edge; folding that point over the cube's edge onto the
// neighbouring face (the distance past the edge becomes distance inside the neighbour) lands on
// the centre of the neighbouring texel. Integer arithmetic in half-texel units keeps it exact.
// Corner texels (outside in both i and j) have no unique neighbour; the spec says they should be
// the average of the three texels that meet at the cube's corner, which sampling.cpp does.
#pragma once

#include <array>
#include <cstdint>

namespace vksim::graphics {

constexpr uint32_t kCubeFaces = 6;

struct CubeFaceCoordinates {
  uint32_t face = 0;   // 0..5: +X, -X, +Y, -Y, +Z, -Z
  double s = 0.5, t = 0.5;  // normalized face coordinates
};

// The face a direction selects (the component of largest magnitude; ties go to x, then y, then
// z, a choice the spec leaves to the implementation) and the coordinates on it. A zero direction
// gives face 0 at its centre.
CubeFaceCoordinates SelectCubeFace(const std::array<double, 3>& direction);

// The derivatives of (s_face, t_face) of `face` at `direction` for a derivative `d_direction` of
// the direction (spec: d(sc / |ma|) = (dsc |ma| - sc d|ma|) / ma^2, halved).
std::array<double, 2> CubeFaceDerivative(uint32_t face, const std::array<double, 3>& direction,
                                         const std::array<double, 3>& d_direction);

struct CubeTexel {
  uint32_t face = 0;
  int64_t i = 0, j = 0;
};

// Texel (i, j) of `face` of a cube whose faces are `size` texels square, where exactly one of i
// and j lies one step outside [0, size): the texel of the adjacent face that it stands for. A
// texel inside the face is returned as it is.
CubeTexel AcrossCubeEdge(uint32_t face, int64_t i, int64_t j, int64_t size);

}  // namespace vksim::graphics
