// Tests of simt/lane_mask.h: full masks at every warp width (including 64, where a plain shift
// would be undefined), lane queries, and ForEachLane's order and coverage.
#include "simt/lane_mask.h"

#include <gtest/gtest.h>

#include <vector>

namespace vksim::simt {
namespace {

TEST(LaneMaskTest, FullMaskHasOneBitPerLane) {
  for (uint32_t width = 1; width <= kMaxWarpWidth; ++width) {
    const LaneMask mask = FullMask(width);
    EXPECT_EQ(LaneCount(mask), width) << "width " << width;
    EXPECT_TRUE(LaneIsSet(mask, width - 1)) << "width " << width;
    if (width < kMaxWarpWidth) {
      EXPECT_FALSE(LaneIsSet(mask, width)) << "width " << width;
    }
  }
}

TEST(LaneMaskTest, FullMaskOf64LanesIsAllOnes) {
  EXPECT_EQ(FullMask(64), ~LaneMask{0});
  static_assert(FullMask(64) == ~LaneMask{0});
}

TEST(LaneMaskTest, FullMaskOf32LanesIsLowHalf) { EXPECT_EQ(FullMask(32), LaneMask{0xffffffffu}); }

TEST(LaneMaskTest, LaneIsSetReadsTheHighestLane) {
  const LaneMask mask = LaneMask{1} << 63;
  EXPECT_TRUE(LaneIsSet(mask, 63));
  EXPECT_FALSE(LaneIsSet(mask, 0));
}

TEST(LaneMaskTest, LaneCountOfEmptyMaskIsZero) { EXPECT_EQ(LaneCount(0), 0u); }

TEST(LaneMaskTest, ForEachLaneVisitsSetLanesLowestFirst) {
  const LaneMask mask = (LaneMask{1} << 0) | (LaneMask{1} << 5) | (LaneMask{1} << 31) |
                        (LaneMask{1} << 32) | (LaneMask{1} << 63);
  std::vector<uint32_t> lanes;
  ForEachLane(mask, [&](uint32_t lane) { lanes.push_back(lane); });
  EXPECT_EQ(lanes, (std::vector<uint32_t>{0, 5, 31, 32, 63}));
}

TEST(LaneMaskTest, ForEachLaneOnEmptyMaskVisitsNothing) {
  int calls = 0;
  ForEachLane(LaneMask{0}, [&](uint32_t) { ++calls; });
  EXPECT_EQ(calls, 0);
}

TEST(LaneMaskTest, ForEachLaneOnFullMaskVisitsEveryLaneOnce) {
  for (const uint32_t width : {4u, 8u, 16u, 32u, 64u}) {
    std::vector<int> visits(kMaxWarpWidth, 0);
    ForEachLane(FullMask(width), [&](uint32_t lane) { ++visits[lane]; });
    for (uint32_t lane = 0; lane < kMaxWarpWidth; ++lane) {
      EXPECT_EQ(visits[lane], lane < width ? 1 : 0) << "width " << width << " lane " << lane;
    }
  }
}

}  // namespace
}  // namespace vksim::simt
