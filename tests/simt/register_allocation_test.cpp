// Register allocation by liveness (simt/register_allocation.h) on hand-made CFGs: values in
// the two arms of an if share a slot, loop-carried values stay live through the whole loop, a
// value read after a loop keeps its slot inside it, and a property test runs random paths
// through random CFGs as a scalar thread would and checks that every read finds the value
// last written, which fails for any allocation that lets two live values share; coalesced
// copies (a phi and its incoming value in one slot) are checked the same way.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "simt/register_allocation.h"

namespace vksim::simt {
namespace {

AllocationValue Value(std::vector<uint32_t> defs, std::vector<uint32_t> uses, uint32_t bytes = 128) {
  AllocationValue v;
  v.bytes = bytes;
  v.alignment = 32;
  v.defs = std::move(defs);
  v.uses = std::move(uses);
  return v;
}

bool Overlap(const RegisterAllocation& a, const RegisterAllocationProblem& p, size_t x, size_t y) {
  const uint32_t x_end = a.offsets[x] + p.values[x].bytes, y_end = a.offsets[y] + p.values[y].bytes;
  return a.offsets[x] < y_end && a.offsets[y] < x_end;
}

// entry [0,2) -> then [2,4) | else [4,6) -> merge [6,8)
RegisterAllocationProblem IfElse() {
  RegisterAllocationProblem p;
  p.blocks = {{0, 2, {1, 2}}, {2, 4, {3}}, {4, 6, {3}}, {6, 8, {}}};
  p.base = 64;
  return p;
}

TEST(RegisterAllocation, ValuesOfTheTwoArmsOfAnIfShareASlot) {
  RegisterAllocationProblem p = IfElse();
  p.values = {Value({2}, {3}), Value({4}, {5}), Value({0}, {7})};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_EQ(a.offsets[0], a.offsets[1]);
  EXPECT_FALSE(Overlap(a, p, 0, 2));
  EXPECT_FALSE(Overlap(a, p, 1, 2));
  EXPECT_EQ(a.end, 64u + 2 * 128u);
}

TEST(RegisterAllocation, AValueLiveIntoOneArmKeepsItsSlotInTheOther) {
  // Defined in the entry, read only in the else arm, which comes after the then arm: the then
  // arm's value must not take its slot.
  RegisterAllocationProblem p = IfElse();
  p.values = {Value({0}, {5}), Value({2}, {3})};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, AResultNeverSharesWithAnOperandOfItsOwnInstruction) {
  RegisterAllocationProblem p;
  p.blocks = {{0, 3, {}}};
  p.values = {Value({0}, {1}), Value({1}, {2})};  // value 1 = f(value 0) at position 1
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, SlotsAreReusedOnlyBySameSizedValues) {
  RegisterAllocationProblem p;
  p.blocks = {{0, 4, {}}};
  p.values = {Value({0}, {1}, 128), Value({2}, {3}, 256)};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

// entry [0,2) -> header [2,4) -> body [4,6) -> header (back edge); header -> exit [6,8)
RegisterAllocationProblem Loop() {
  RegisterAllocationProblem p;
  p.blocks = {{0, 2, {1}}, {2, 4, {2, 3}}, {4, 6, {1}}, {6, 8, {}}};
  return p;
}

TEST(RegisterAllocation, AValueReadInTheLoopHeaderStaysLiveThroughTheBody) {
  // Read only at the header (position 3), defined before the loop: the back edge brings every
  // iteration to that read, so the body's temporary may not take its slot. A def-to-last-use
  // range without the dataflow would end at 3 and let them share.
  RegisterAllocationProblem p = Loop();
  p.values = {Value({0}, {3}), Value({4}, {5})};
  const std::vector<LiveRange> ranges = ComputeLiveRanges(p);
  EXPECT_EQ(ranges[0].first, 0u);
  EXPECT_GE(ranges[0].last, 5u);
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, ALoopCarriedValueStaysLiveThroughTheLoop) {
  // A phi: written at the entry's terminator (1) and the body's (5), read at the header (2) and
  // in the body (4). The body's temporary, defined at 4 and read at 5, overlaps it.
  RegisterAllocationProblem p = Loop();
  p.values = {Value({1, 5}, {2, 4}), Value({4}, {5})};
  const std::vector<LiveRange> ranges = ComputeLiveRanges(p);
  EXPECT_EQ(ranges[0].first, 1u);
  EXPECT_EQ(ranges[0].last, 5u);
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, AValueReadAfterALoopIsNotReusedInsideIt) {
  RegisterAllocationProblem p = Loop();
  p.values = {Value({0}, {7}), Value({4}, {5}), Value({2}, {3})};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
  EXPECT_FALSE(Overlap(a, p, 0, 2));
  EXPECT_EQ(a.offsets[1], a.offsets[2]);  // header and body temporaries do not overlap
}

TEST(RegisterAllocation, ReuseOffGivesEveryValueItsOwnSlot) {
  RegisterAllocationProblem p = IfElse();
  p.values = {Value({2}, {3}), Value({4}, {5}), Value({0}, {7})};
  p.reuse = false;
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
  EXPECT_FALSE(Overlap(a, p, 0, 2));
  EXPECT_FALSE(Overlap(a, p, 1, 2));
}

AllocationValue Phi(std::vector<uint32_t> copy_defs, std::vector<uint32_t> uses) {
  AllocationValue v = Value({}, std::move(uses));
  v.late_defs = std::move(copy_defs);
  return v;
}

TEST(RegisterAllocation, ALoopCarriedPhiTakesTheSlotOfItsBackEdgeValue) {
  // x = phi(0 from the entry, y from the body); read at the header (3) and the body (4); the
  // body computes y = f(x) at 4, an elementwise instruction (in place), read by the back edge's
  // copy at 5. Their exact live sets touch only at 4, where the result is written after the
  // operand is read, so the copy can read and write one slot.
  RegisterAllocationProblem p = Loop();
  p.values = {Phi({1, 5}, {3, 4}), Value({4}, {5})};
  p.copies = {{0, 1}};
  p.in_place = {4};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_EQ(a.coalesced, 1u);
  EXPECT_EQ(a.offsets[0], a.offsets[1]);
}

TEST(RegisterAllocation, AResultSharesWithItsOperandOnlyWhenItsInstructionIsInPlace) {
  RegisterAllocationProblem p = Loop();
  p.values = {Phi({1, 5}, {3, 4}), Value({4}, {5})};
  p.copies = {{0, 1}};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_EQ(a.coalesced, 0u);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, APhiStillReadAfterItsIncomingValueIsWrittenKeepsItsOwnSlot) {
  // y is written at 4 but x is read again at 5 (x and y both live there): one slot would lose x.
  RegisterAllocationProblem p = Loop();
  p.values = {Phi({1, 5}, {3, 5}), Value({4}, {5})};
  p.copies = {{0, 1}};
  p.in_place = {4, 5};
  const RegisterAllocation a = AllocateRegisters(p);
  EXPECT_EQ(a.coalesced, 0u);
  EXPECT_FALSE(Overlap(a, p, 0, 1));
}

TEST(RegisterAllocation, ExactLiveSetsSplitPositionsIntoReadsAndLateWrites) {
  RegisterAllocationProblem p = Loop();
  p.values = {Phi({1, 5}, {3, 4}), Value({4}, {5})};
  p.in_place = {4};
  const std::vector<std::vector<HalfInterval>> live = ComputeExactLiveSets(p);
  // x: written late at 1 (half 3), live through the header (halves 4..7) into the body, last
  // read there at 4 (half 8); written late again at 5 (half 11), live out of the body.
  ASSERT_EQ(live[0].size(), 4u);
  const uint32_t expected[4][2] = {{3, 3}, {4, 7}, {8, 8}, {11, 11}};
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(live[0][i].first, expected[i][0]) << i;
    EXPECT_EQ(live[0][i].last, expected[i][1]) << i;
  }
  // y: written in place at 4 (half 9), read by the copy at 5 (half 10).
  ASSERT_EQ(live[1].size(), 1u);
  EXPECT_EQ(live[1][0].first, 9u);
  EXPECT_EQ(live[1][0].last, 10u);
}

// Random CFGs and values with several defs each (PTX-like registers), run along random paths as
// one lane would: every read of a value written earlier on the path must find that write in its
// slot. Slots are checked byte by byte, so values of different sizes are covered too.
TEST(RegisterAllocation, RandomPathsReadWhatTheyWrote) {
  std::mt19937 rng(12345);
  int shared_slots = 0;
  uint32_t coalesced = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    RegisterAllocationProblem p;
    const uint32_t blocks = 1 + rng() % 8;
    uint32_t position = 0;
    for (uint32_t b = 0; b < blocks; ++b) {
      const uint32_t length = 1 + rng() % 4;
      AllocationBlock block{position, position + length, {}};
      const uint32_t successors = rng() % 3;
      for (uint32_t s = 0; s < successors; ++s) block.successors.push_back(rng() % blocks);
      p.blocks.push_back(block);
      position += length;
    }
    const uint32_t values = 1 + rng() % 12;
    for (uint32_t v = 0; v < values; ++v) {
      AllocationValue value = Value({}, {}, 32u * (1 + rng() % 2));
      const uint32_t defs = 1 + rng() % 2, uses = rng() % 4;
      for (uint32_t d = 0; d < defs; ++d) value.defs.push_back(rng() % position);
      for (uint32_t u = 0; u < uses; ++u) value.uses.push_back(rng() % position);
      p.values.push_back(value);
    }
    // Copies to coalesce (the destination written after every read at the copy's position)
    // and in-place positions, on three trials of four.
    if (trial % 4 != 0) {
      const uint32_t copies = rng() % 9;
      for (uint32_t c = 0; c < copies && values > 1; ++c) {
        const uint32_t dst = rng() % values, src = rng() % values;
        if (dst == src) continue;
        const uint32_t at = rng() % position;
        p.values[dst].late_defs.push_back(at);
        p.values[src].uses.push_back(at);
        p.copies.push_back({dst, src});
      }
      for (uint32_t q = 0; q < position; ++q) {
        if (rng() % 2 == 0) p.in_place.push_back(q);
      }
    }
    const RegisterAllocation a = AllocateRegisters(p);
    coalesced += a.coalesced;
    for (uint32_t x = 0; x < values; ++x) {
      for (uint32_t y = x + 1; y < values; ++y) shared_slots += Overlap(a, p, x, y) ? 1 : 0;
    }
    // Bytes of the file: (value, write number) of the last write.
    std::vector<std::pair<int, int>> file(a.end, {-1, -1});
    std::vector<int> last_write(values, -1);
    std::vector<std::vector<uint32_t>> defs_at(position), uses_at(position);
    // At one position: every read, then the ordinary writes, then the late ones (copies, and
    // results of in-place instructions), as register_allocation.h orders them.
    std::vector<std::vector<uint32_t>> late_defs_at(position);
    std::vector<uint8_t> in_place(position, 0);
    for (uint32_t q : p.in_place) in_place[q] = 1;
    for (uint32_t v = 0; v < values; ++v) {
      for (uint32_t d : p.values[v].defs) (in_place[d] ? late_defs_at : defs_at)[d].push_back(v);
      for (uint32_t d : p.values[v].late_defs) late_defs_at[d].push_back(v);
      for (uint32_t u : p.values[v].uses) uses_at[u].push_back(v);
    }
    uint32_t block = 0;
    int writes = 0;
    for (int step = 0; step < 40; ++step) {
      for (uint32_t pos = p.blocks[block].begin; pos < p.blocks[block].end; ++pos) {
        for (uint32_t v : uses_at[pos]) {
          if (last_write[v] < 0) continue;  // read before any write: undefined, not checked
          for (uint32_t byte = a.offsets[v]; byte < a.offsets[v] + p.values[v].bytes; ++byte) {
            ASSERT_EQ(file[byte], std::make_pair(static_cast<int>(v), last_write[v]))
                << "trial " << trial << ": value " << v << " clobbered at position " << pos;
          }
        }
        for (const auto* writes_at : {&defs_at, &late_defs_at}) {
          for (uint32_t v : (*writes_at)[pos]) {
            last_write[v] = writes++;
            for (uint32_t byte = a.offsets[v]; byte < a.offsets[v] + p.values[v].bytes; ++byte) {
              file[byte] = {static_cast<int>(v), last_write[v]};
            }
          }
        }
      }
      const auto& successors = p.blocks[block].successors;
      if (successors.empty()) break;
      block = successors[rng() % successors.size()];
    }
  }
  EXPECT_GT(shared_slots, 100);  // the property was checked on allocations that do share
  EXPECT_GT(coalesced, 50u);     // and on coalesced copies
}

}  // namespace
}  // namespace vksim::simt
