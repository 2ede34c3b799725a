// The write log (trace/write_log.h) on hand-made memory events: words per lane in order, atomics
// compared by address only, loads and workgroup memory ignored, the first difference found in
// warp, lane and position order, and the log cut at its limit.
#include <gtest/gtest.h>

#include <cstring>
#include <vector>

#include "trace/write_log.h"

namespace vksim::testing {
namespace {

trace::WriteLog::BindingOf RootIsBinding() {
  return [](uint32_t root) -> std::optional<trace::BindingName> {
    if (root == 0) return std::nullopt;
    return trace::BindingName{0, root};
  };
}

// A store (or atomic) by lanes 0 and 1 of 8 bytes each to root 1 at offsets 0 and 8, valued `v`.
void Write(trace::WriteLog& log, uint32_t warp, uint32_t v, simt::MemoryAccessKind kind = simt::MemoryAccessKind::kStore,
           simt::MemorySpace space = simt::MemorySpace::kGlobal, uint32_t root = 1) {
  uint64_t offsets[2] = {0, 8};
  std::vector<std::byte> values(16);
  for (uint32_t i = 0; i < 4; ++i) {
    const uint32_t word = v + i;
    std::memcpy(values.data() + 4 * i, &word, 4);
  }
  simt::MemoryAccess a{kind, space, 8, 0b11, 0, std::span<const uint64_t>(offsets, 2), root};
  a.values = values;
  a.valued = 0b11;
  log.OnMemoryAccess(simt::WarpId{{0, 0, 0}, warp}, 5, a);
}

TEST(WriteLog, KeepsEachLanesWordsInOrder) {
  trace::WriteLog log(RootIsBinding());
  Write(log, 0, 10);
  Write(log, 0, 20, simt::MemoryAccessKind::kLoad);                                // not a write
  Write(log, 0, 30, simt::MemoryAccessKind::kStore, simt::MemorySpace::kWorkgroup);  // not compared
  Write(log, 0, 40, simt::MemoryAccessKind::kStore, simt::MemorySpace::kGlobal, 0);  // not a binding
  ASSERT_EQ(log.lanes().size(), 1u);
  const auto& lanes = log.lanes().begin()->second;
  ASSERT_EQ(lanes.size(), 2u);
  ASSERT_EQ(lanes[1].size(), 2u);
  EXPECT_EQ(lanes[1][0].offset, 8u);
  EXPECT_EQ(lanes[1][0].value, 12u);
  EXPECT_EQ(lanes[1][1].offset, 12u);
  EXPECT_EQ(lanes[1][1].value, 13u);
  EXPECT_EQ(log.words(), 4u);
}

TEST(WriteLog, FirstDifferenceByWarpLaneAndPosition) {
  trace::WriteLog a(RootIsBinding()), b(RootIsBinding());
  Write(a, 0, 10);
  Write(b, 0, 10);
  EXPECT_FALSE(trace::FirstWriteDifference(a, b));
  Write(a, 1, 10);
  Write(b, 1, 11);  // lane 0 word 0 is 10 vs 11
  Write(a, 2, 1);
  Write(b, 2, 2);
  const auto d = trace::FirstWriteDifference(a, b);
  ASSERT_TRUE(d);
  EXPECT_EQ(d->warp.warp, 1u);
  EXPECT_EQ(d->lane, 0u);
  EXPECT_EQ(d->position, 0u);
  EXPECT_EQ(d->first->value, 10u);
  EXPECT_EQ(d->second->value, 11u);
  // One more write on one side only.
  trace::WriteLog c(RootIsBinding()), e(RootIsBinding());
  Write(c, 0, 10);
  Write(c, 0, 50);
  Write(e, 0, 10);
  const auto extra = trace::FirstWriteDifference(c, e);
  ASSERT_TRUE(extra);
  EXPECT_EQ(extra->position, 2u);
  EXPECT_TRUE(extra->first);
  EXPECT_FALSE(extra->second);
}

TEST(WriteLog, AtomicsAreComparedByAddressOnly) {
  trace::WriteLog a(RootIsBinding()), b(RootIsBinding());
  Write(a, 0, 10, simt::MemoryAccessKind::kAtomic);
  Write(b, 0, 99, simt::MemoryAccessKind::kAtomic);
  EXPECT_FALSE(trace::FirstWriteDifference(a, b));
  trace::WriteLog c(RootIsBinding());
  Write(c, 0, 10, simt::MemoryAccessKind::kAtomic, simt::MemorySpace::kGlobal, 2);  // another binding
  EXPECT_TRUE(trace::FirstWriteDifference(a, c));
}

TEST(WriteLog, StopsAtItsLimit) {
  trace::WriteLog log(RootIsBinding(), 3);
  Write(log, 0, 10);
  EXPECT_TRUE(log.truncated());
  EXPECT_EQ(log.words(), 3u);
}

}  // namespace
}  // namespace vksim::testing
