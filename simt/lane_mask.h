// Lane masks: one bit per lane of a warp (up to 64 lanes). A warp's masks say which lanes
// execute the current instruction (active), which exist at all (launched: the last warp of
// a workgroup may be partial), and which have finished. Every place that changes a mask is
// a control-flow rule of docs/architecture.md ("Control flow on a warp").
#pragma once

#include <bit>
#include <cstdint>

namespace vksim::simt {

using LaneMask = uint64_t;

inline constexpr uint32_t kMaxWarpWidth = 64;

// All lanes of a warp of `width` lanes (1..64).
constexpr LaneMask FullMask(uint32_t width) {
  return width >= 64 ? ~LaneMask{0} : (LaneMask{1} << width) - 1;
}

constexpr bool LaneIsSet(LaneMask mask, uint32_t lane) { return (mask >> lane) & 1u; }

constexpr uint32_t LaneCount(LaneMask mask) { return static_cast<uint32_t>(std::popcount(mask)); }

// Calls f(lane) for each set lane, lowest first.
template <typename F>
inline void ForEachLane(LaneMask mask, F&& f) {
  while (mask) {
    const uint32_t lane = static_cast<uint32_t>(std::countr_zero(mask));
    f(lane);
    mask &= mask - 1;
  }
}

}  // namespace vksim::simt
