// Barycentrics and attribute interpolation (see interpolation.h).
#include "graphics/interpolation.h"

#include <bit>
#include <cmath>

namespace vksim::graphics {

TriangleInterpolants MakeInterpolants(const std::array<const PolygonVertex*, 3>& corners,
                                      const std::array<WindowVertex, 3>& window,
                                      const std::array<double, 3>& original_w) {
  TriangleInterpolants t;
  for (size_t i = 0; i < 3; ++i) {
    t.z[i] = window[i].z;
    t.inv_w[i] = window[i].inv_w;
    t.clip_weight[i] = corners[i]->weight;
    double w_corner = 0;
    for (size_t k = 0; k < 3; ++k) w_corner += corners[i]->weight[k] * original_w[k];
    for (size_t k = 0; k < 3; ++k) {
      t.screen_weight[i][k] = corners[i]->weight[k] * original_w[k] / w_corner;
    }
  }
  return t;
}

namespace {

// The one formula of the weights (interpolation.h), at N points: every point takes the same
// operations in the same order whatever N is, so one point and a quad's four agree bit for bit.
// Which products are fused into their sums is written out (std::fma), and this file is compiled
// with -ffp-contract=off (graphics/CMakeLists.txt), so the bits do not depend on how the
// compiler unrolls or vectorizes these loops: depth, 1/w and the perspective denominator are
// rounded products added; the attribute weights and the interpolated values are fused.
template <size_t N>
PointWeights<N> ScreenWeights(const SetupTriangle& triangle, const int64_t* x, const int64_t* y) {
  const double area = static_cast<double>(triangle.double_area);
  PointWeights<N> w;
  for (size_t i = 0; i < 3; ++i) {
    const EdgeFunction& e = triangle.edge[i];
    for (size_t p = 0; p < N; ++p) w.l[i][p] = static_cast<double>(e.Evaluate(x[p], y[p])) / area;
  }
  return w;
}

template <size_t N>
void DepthOf(const TriangleInterpolants& interpolants, const PointWeights<N>& w,
             std::array<double, N>& z) {
  z.fill(0);
  for (size_t i = 0; i < 3; ++i) {
    for (size_t p = 0; p < N; ++p) z[p] += w.l[i][p] * interpolants.z[i];
  }
}

template <size_t N>
void WeightsAt(const TriangleInterpolants& interpolants, const PointWeights<N>& w,
               BarycentricNeeds needs, std::array<std::array<double, N>, 3>& perspective,
               std::array<std::array<double, N>, 3>& linear, std::array<double, N>& z,
               std::array<double, N>& inv_w) {
  DepthOf(interpolants, w, z);
  inv_w.fill(0);
  for (size_t i = 0; i < 3; ++i) {
    for (size_t p = 0; p < N; ++p) inv_w[p] += w.l[i][p] * interpolants.inv_w[i];
  }
  if (needs.perspective) {
    std::array<std::array<double, N>, 3> q{};
    std::array<double, N> q_sum{};
    for (size_t i = 0; i < 3; ++i) {
      for (size_t p = 0; p < N; ++p) {
        q[i][p] = w.l[i][p] * interpolants.inv_w[i];
        q_sum[p] += q[i][p];
      }
    }
    for (size_t i = 0; i < 3; ++i) {
      std::array<double, N> qi{};
      for (size_t p = 0; p < N; ++p) qi[p] = q[i][p] / q_sum[p];
      for (size_t k = 0; k < 3; ++k) {
        const double weight = interpolants.clip_weight[i][k];
        for (size_t p = 0; p < N; ++p) perspective[k][p] = std::fma(qi[p], weight, perspective[k][p]);
      }
    }
  }
  if (needs.linear) {
    for (size_t i = 0; i < 3; ++i) {
      for (size_t k = 0; k < 3; ++k) {
        const double weight = interpolants.screen_weight[i][k];
        for (size_t p = 0; p < N; ++p) linear[k][p] = std::fma(w.l[i][p], weight, linear[k][p]);
      }
    }
  }
}

// The interpolated word at N points (out[p * stride]).
template <size_t N>
void InterpolateAt(InterpolationMode mode, const std::array<uint32_t, 3>& values, uint32_t provoking,
                   const std::array<std::array<double, N>, 3>& perspective,
                   const std::array<std::array<double, N>, 3>& linear, uint32_t* out,
                   size_t stride) {
  const std::array<std::array<double, N>, 3>* weights = nullptr;
  switch (mode) {
    case InterpolationMode::kFlat:
      for (size_t p = 0; p < N; ++p) out[p * stride] = values[provoking];
      return;
    case InterpolationMode::kSmooth:
      weights = &perspective;
      break;
    case InterpolationMode::kNoPerspective:
      weights = &linear;
      break;
  }
  std::array<double, N> sum{};
  for (size_t k = 0; k < 3; ++k) {
    const double value = static_cast<double>(std::bit_cast<float>(values[k]));
    for (size_t p = 0; p < N; ++p) sum[p] = std::fma((*weights)[k][p], value, sum[p]);
  }
  for (size_t p = 0; p < N; ++p) out[p * stride] = std::bit_cast<uint32_t>(static_cast<float>(sum[p]));
}

}  // namespace

Barycentrics BarycentricsAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants,
                            int64_t x, int64_t y, BarycentricNeeds needs) {
  const PointWeights<1> w = ScreenWeights<1>(triangle, &x, &y);
  std::array<std::array<double, 1>, 3> perspective{}, linear{};
  std::array<double, 1> z{}, inv_w{};
  WeightsAt(interpolants, w, needs, perspective, linear, z, inv_w);
  Barycentrics b;
  for (size_t k = 0; k < 3; ++k) {
    b.perspective[k] = perspective[k][0];
    b.linear[k] = linear[k][0];
  }
  b.z = z[0];
  b.inv_w = inv_w[0];
  return b;
}

double DepthAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants, int64_t x,
               int64_t y) {
  std::array<double, 1> z{};
  DepthOf(interpolants, ScreenWeights<1>(triangle, &x, &y), z);
  return z[0];
}

QuadWeights QuadWeightsAt(const SetupTriangle& triangle, const QuadPoints& points) {
  return ScreenWeights<kQuadPoints>(triangle, points.x.data(), points.y.data());
}

void QuadBarycentricsAt(const TriangleInterpolants& interpolants, const QuadWeights& weights,
                        BarycentricNeeds needs, QuadBarycentrics& out) {
  out = QuadBarycentrics{};
  WeightsAt(interpolants, weights, needs, out.perspective, out.linear, out.z, out.inv_w);
}

std::array<double, kQuadPoints> QuadDepthAt(const TriangleInterpolants& interpolants,
                                            const QuadWeights& weights) {
  std::array<double, kQuadPoints> z{};
  DepthOf(interpolants, weights, z);
  return z;
}

uint32_t InterpolateComponent(InterpolationMode mode, const std::array<uint32_t, 3>& values,
                              uint32_t provoking, const Barycentrics& at) {
  std::array<std::array<double, 1>, 3> perspective{}, linear{};
  for (size_t k = 0; k < 3; ++k) {
    perspective[k][0] = at.perspective[k];
    linear[k][0] = at.linear[k];
  }
  uint32_t out = 0;
  InterpolateAt<1>(mode, values, provoking, perspective, linear, &out, 1);
  return out;
}

void InterpolateQuadComponent(InterpolationMode mode, const std::array<uint32_t, 3>& values,
                              uint32_t provoking, const QuadBarycentrics& at, uint32_t* out,
                              size_t out_stride) {
  InterpolateAt<kQuadPoints>(mode, values, provoking, at.perspective, at.linear, out, out_stride);
}

}  // namespace vksim::graphics
