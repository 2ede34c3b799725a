// Attribute interpolation (Vulkan spec, "Rasterization": "Barycentric Interpolation" and
// "Polygon Rasterization"; "Flat", "NoPerspective" decorations).
//
// A rasterized triangle may be one piece of a clipped primitive. Its corners carry weights with
// respect to the primitive's three original vertices (clipping.h), so every attribute is
// interpolated from the original vertices, once per fragment:
//   screen-space barycentrics of the piece:  l_i = E_i(p) / 2A        (rasterizer.h)
//   perspective-correct, of the piece:       q_i = (l_i / w_i) / sum_j (l_j / w_j)
//   of the primitive (perspective):          B = sum_i q_i * clip_weight_i
//   of the primitive (NoPerspective):        B' = sum_i l_i * screen_weight_i
// where screen_weight_i is the corner's weight measured in window space: the spec makes a
// clipped vertex's NoPerspective attributes interpolate in window coordinates (t' from t and the
// endpoints' w), which for a corner c = sum_k c_k * P_k is s_k = c_k * w_k / w_c. Depth is linear
// in window space: z = sum_i l_i * z_i over the piece's corners. Flat attributes take the
// provoking vertex's value unchanged (bit-exact, integers too).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "graphics/clipping.h"
#include "graphics/rasterizer.h"

namespace vksim::graphics {

enum class InterpolationMode : uint8_t { kSmooth, kNoPerspective, kFlat };

// What interpolation needs of one rasterized triangle, beyond its edge functions.
struct TriangleInterpolants {
  std::array<double, 3> z{};      // window depth of each corner (before depth clamp)
  std::array<double, 3> inv_w{};  // 1 / w_c of each corner
  std::array<std::array<double, 3>, 3> clip_weight{};    // [corner][original vertex]
  std::array<std::array<double, 3>, 3> screen_weight{};  // [corner][original vertex]
};

// Interpolants of a piece with corners `corners` (weights from clipping) whose original vertices
// have clip w `original_w`; `window` are the corners' window coordinates.
TriangleInterpolants MakeInterpolants(const std::array<const PolygonVertex*, 3>& corners,
                                      const std::array<WindowVertex, 3>& window,
                                      const std::array<double, 3>& original_w);

struct Barycentrics {
  std::array<double, 3> perspective{};  // of the primitive's original vertices
  std::array<double, 3> linear{};       // window-space (NoPerspective)
  double z = 0;                         // interpolated window depth
  double inv_w = 0;                     // 1 / w_c, linear in window space (FragCoord.w)
};

// Which weights of Barycentrics a caller reads: a draw whose fragment shader has no
// perspective-correct (or no NoPerspective) input skips computing them. z and inv_w are always
// computed, and every value computed is the same bits either way.
struct BarycentricNeeds {
  bool perspective = true;
  bool linear = true;
};

// Barycentrics at sub-pixel point (x, y) (also outside the triangle, for helper pixels); the
// weights `needs` leaves out stay zero.
Barycentrics BarycentricsAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants,
                            int64_t x, int64_t y, BarycentricNeeds needs = {});

// The interpolated window depth at sub-pixel point (x, y): BarycentricsAt(...).z, bit for bit,
// without the attribute weights (per-sample depth).
double DepthAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants, int64_t x,
               int64_t y);

// BarycentricsAt and DepthAt at the kQuadPoints points of a quad at once (its four pixel
// centres, or one sample point of each pixel): loops over the points that the compiler
// vectorizes, each point computed with the same operations in the same order as the one-point
// functions, so the same bits. `needs` as for BarycentricsAt.
inline constexpr size_t kQuadPoints = 4;
struct QuadPoints {
  std::array<int64_t, kQuadPoints> x{}, y{};  // sub-pixel
};
struct QuadBarycentrics {
  std::array<std::array<double, kQuadPoints>, 3> perspective{};  // [original vertex][point]
  std::array<std::array<double, kQuadPoints>, 3> linear{};
  std::array<double, kQuadPoints> z{};
  std::array<double, kQuadPoints> inv_w{};
};
// The screen-space barycentrics l_i of the piece at N points ([edge][point]): the first step of
// every function here, kept by a caller that needs several results at the same points.
template <size_t N>
struct PointWeights {
  std::array<std::array<double, N>, 3> l{};
};
using QuadWeights = PointWeights<kQuadPoints>;
QuadWeights QuadWeightsAt(const SetupTriangle& triangle, const QuadPoints& points);
void QuadBarycentricsAt(const TriangleInterpolants& interpolants, const QuadWeights& weights,
                        BarycentricNeeds needs, QuadBarycentrics& out);
std::array<double, kQuadPoints> QuadDepthAt(const TriangleInterpolants& interpolants,
                                            const QuadWeights& weights);

// One attribute component at a fragment: `values` are the component's 32-bit words at the three
// original vertices (float bits for kSmooth/kNoPerspective), `provoking` the provoking vertex's
// position. Returns the word for the fragment.
uint32_t InterpolateComponent(InterpolationMode mode, const std::array<uint32_t, 3>& values,
                              uint32_t provoking, const Barycentrics& at);
// InterpolateComponent at the quad's points: point p's word goes to out[p * out_stride].
void InterpolateQuadComponent(InterpolationMode mode, const std::array<uint32_t, 3>& values,
                              uint32_t provoking, const QuadBarycentrics& at, uint32_t* out,
                              size_t out_stride);

}  // namespace vksim::graphics
