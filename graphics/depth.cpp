// Depth conversion and test (see depth.h).
#include "graphics/depth.h"

#include <algorithm>
#include <cmath>

namespace vksim::graphics {

double DepthToAttachment(const DepthState& state, const DepthRepresentation& representation,
                         double z) {
  if (state.clamp_enable) z = std::clamp(z, state.range_min, state.range_max);
  if (std::isnan(z)) z = 0;
  if (representation.is_float) {
    return std::clamp(static_cast<double>(static_cast<float>(z)), 0.0, 1.0);
  }
  const double max_code = std::ldexp(1.0, static_cast<int>(representation.unorm_bits)) - 1;
  return std::nearbyint(std::clamp(z, 0.0, 1.0) * max_code) / max_code;
}

bool DepthBoundsPass(const DepthState& state, double stored) {
  if (!state.bounds_test_enable) return true;
  return stored >= state.bounds_min && stored <= state.bounds_max;
}

DepthOutcome DepthTest(const DepthState& state, double fragment, double stored) {
  if (!state.test_enable) return DepthOutcome{true, false};
  const bool pass = Compare(state.compare_op, fragment, stored);
  return DepthOutcome{pass, pass && state.write_enable};
}

}  // namespace vksim::graphics
