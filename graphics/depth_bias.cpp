// Depth bias computation (see depth_bias.h).
#include "graphics/depth_bias.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

double MaxDepthSlope(const SetupTriangle& triangle, const TriangleInterpolants& interpolants) {
  // z(X, Y) = sum_i E_i(X, Y) z_i / 2A with X, Y in 1/256 pixel: dz/dX = sum_i a_i z_i / 2A.
  double dzdx = 0, dzdy = 0;
  for (size_t i = 0; i < 3; ++i) {
    dzdx += static_cast<double>(triangle.edge[i].a) * interpolants.z[i];
    dzdy += static_cast<double>(triangle.edge[i].b) * interpolants.z[i];
  }
  const double scale = static_cast<double>(kSubpixelScale) / static_cast<double>(triangle.double_area);
  return std::max(std::fabs(dzdx * scale), std::fabs(dzdy * scale));
}

double MinimumResolvableDifference(const DepthRepresentation& representation, double max_abs_z) {
  if (!representation.is_float) {
    return std::ldexp(1.0, -static_cast<int>(representation.unorm_bits));
  }
  const int exponent =
      (max_abs_z > 0 && std::isfinite(max_abs_z)) ? std::max(std::ilogb(max_abs_z), -126) : -126;
  return std::ldexp(1.0, exponent - 23);
}

double DepthBiasOffset(const DepthBiasState& state, const DepthRepresentation& representation,
                       double max_slope, double max_abs_z) {
  if (!state.enable) return 0;
  double offset = max_slope * state.slope_factor +
                  MinimumResolvableDifference(representation, max_abs_z) * state.constant_factor;
  if (!std::isfinite(offset)) return 0;
  if (state.clamp > 0) offset = std::min(offset, state.clamp);
  if (state.clamp < 0) offset = std::max(offset, state.clamp);
  return offset;
}

}  // namespace vksim::graphics
