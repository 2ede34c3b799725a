// Barycentrics and attribute interpolation (see interpolation.h).
#include "graphics/interpolation.h"

#include <bit>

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

Barycentrics BarycentricsAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants,
                            int64_t x, int64_t y, BarycentricNeeds needs) {
  const double area = static_cast<double>(triangle.double_area);
  std::array<double, 3> l{};
  for (size_t i = 0; i < 3; ++i) l[i] = static_cast<double>(triangle.edge[i].Evaluate(x, y)) / area;
  Barycentrics b;
  for (size_t i = 0; i < 3; ++i) {
    b.z += l[i] * interpolants.z[i];
    b.inv_w += l[i] * interpolants.inv_w[i];
  }
  if (needs.perspective) {
    std::array<double, 3> q{};
    double q_sum = 0;
    for (size_t i = 0; i < 3; ++i) {
      q[i] = l[i] * interpolants.inv_w[i];
      q_sum += q[i];
    }
    for (size_t i = 0; i < 3; ++i) {
      const double qi = q[i] / q_sum;
      for (size_t k = 0; k < 3; ++k) b.perspective[k] += qi * interpolants.clip_weight[i][k];
    }
  }
  if (needs.linear) {
    for (size_t i = 0; i < 3; ++i) {
      for (size_t k = 0; k < 3; ++k) b.linear[k] += l[i] * interpolants.screen_weight[i][k];
    }
  }
  return b;
}

double DepthAt(const SetupTriangle& triangle, const TriangleInterpolants& interpolants, int64_t x,
               int64_t y) {
  const double area = static_cast<double>(triangle.double_area);
  double z = 0;
  for (size_t i = 0; i < 3; ++i) {
    z += static_cast<double>(triangle.edge[i].Evaluate(x, y)) / area * interpolants.z[i];
  }
  return z;
}

uint32_t InterpolateComponent(InterpolationMode mode, const std::array<uint32_t, 3>& values,
                              uint32_t provoking, const Barycentrics& at) {
  const std::array<double, 3>* weights = nullptr;
  switch (mode) {
    case InterpolationMode::kFlat:
      return values[provoking];
    case InterpolationMode::kSmooth:
      weights = &at.perspective;
      break;
    case InterpolationMode::kNoPerspective:
      weights = &at.linear;
      break;
  }
  double sum = 0;
  for (size_t k = 0; k < 3; ++k)
    sum += (*weights)[k] * static_cast<double>(std::bit_cast<float>(values[k]));
  return std::bit_cast<uint32_t>(static_cast<float>(sum));
}

}  // namespace vksim::graphics
