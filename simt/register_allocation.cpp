// Liveness dataflow and linear-scan slot assignment (the rules are in register_allocation.h).
#include "simt/register_allocation.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <map>
#include <set>

namespace vksim::simt {
namespace {

constexpr uint32_t kNoBlock = std::numeric_limits<uint32_t>::max();
constexpr uint32_t kNone = std::numeric_limits<uint32_t>::max();

uint32_t AlignUp(uint32_t v, uint32_t a) { return (v + a - 1) / a * a; }

// One bit per value, one set per block.
class BlockSets {
 public:
  BlockSets(size_t blocks, size_t values) : words_((values + 63) / 64), bits_(blocks * words_, 0) {}
  uint64_t* operator[](size_t block) { return bits_.data() + block * words_; }
  const uint64_t* operator[](size_t block) const { return bits_.data() + block * words_; }
  size_t words() const { return words_; }
  static void Set(uint64_t* set, size_t v) { set[v / 64] |= uint64_t{1} << (v % 64); }

 private:
  size_t words_;
  std::vector<uint64_t> bits_;
};

}  // namespace

bool ReuseRegistersByDefault() {
  const char* text = std::getenv("VKSIM_REGISTER_REUSE");
  if (text == nullptr || *text == '\0' || std::strcmp(text, "on") == 0) return true;
  if (std::strcmp(text, "off") == 0) return false;
  std::fprintf(stderr, "vksim: ignoring VKSIM_REGISTER_REUSE=%s (use on or off)\n", text);
  return true;
}

std::vector<LiveRange> ComputeLiveRanges(const RegisterAllocationProblem& problem) {
  const size_t block_count = problem.blocks.size();
  const size_t value_count = problem.values.size();
  std::vector<LiveRange> ranges(value_count);
  auto include = [&](size_t v, uint32_t position) {
    LiveRange& r = ranges[v];
    if (r.empty) {
      r = LiveRange{position, position, false};
    } else {
      r.first = std::min(r.first, position);
      r.last = std::max(r.last, position);
    }
  };
  uint32_t positions = 0;
  for (const AllocationBlock& b : problem.blocks) positions = std::max(positions, b.end);
  std::vector<uint32_t> block_of(positions, kNoBlock);
  for (uint32_t b = 0; b < block_count; ++b) {
    for (uint32_t p = problem.blocks[b].begin; p < problem.blocks[b].end; ++p) block_of[p] = b;
  }
  auto block_at = [&](uint32_t position) { return position < positions ? block_of[position] : kNoBlock; };

  // gen: read in the block before any write there (a read and a write at one position: the
  // read comes first); kill: written in the block.
  BlockSets gen(block_count, value_count), kill(block_count, value_count);
  std::vector<uint32_t> first_def(block_count, kNone), first_use(block_count, kNone);
  std::vector<uint32_t> touched;
  for (size_t v = 0; v < value_count; ++v) {
    const AllocationValue& value = problem.values[v];
    touched.clear();
    for (uint32_t p : value.defs) {
      include(v, p);
      const uint32_t b = block_at(p);
      if (b == kNoBlock) continue;
      if (first_def[b] == kNone && first_use[b] == kNone) touched.push_back(b);
      first_def[b] = std::min(first_def[b], p);
    }
    for (uint32_t p : value.uses) {
      include(v, p);
      const uint32_t b = block_at(p);
      if (b == kNoBlock) continue;
      if (first_def[b] == kNone && first_use[b] == kNone) touched.push_back(b);
      first_use[b] = std::min(first_use[b], p);
    }
    for (uint32_t b : touched) {
      if (first_use[b] != kNone && first_use[b] <= first_def[b]) BlockSets::Set(gen[b], v);
      if (first_def[b] != kNone) BlockSets::Set(kill[b], v);
      first_def[b] = first_use[b] = kNone;
    }
  }

  // live_in = gen | (live_out & ~kill), live_out = union of the successors' live_in, to the
  // fixed point. Blocks are visited last to first, which suits the backward flow.
  BlockSets live_in(block_count, value_count), live_out(block_count, value_count);
  const size_t words = live_in.words();
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = block_count; b-- > 0;) {
      uint64_t* out = live_out[b];
      for (uint32_t s : problem.blocks[b].successors) {
        if (s >= block_count) continue;
        const uint64_t* in = live_in[s];
        for (size_t i = 0; i < words; ++i) out[i] |= in[i];
      }
      uint64_t* in = live_in[b];
      const uint64_t* g = gen[b];
      const uint64_t* k = kill[b];
      for (size_t i = 0; i < words; ++i) {
        const uint64_t fresh = g[i] | (out[i] & ~k[i]);
        if (fresh != in[i]) {
          in[i] = fresh;
          changed = true;
        }
      }
    }
  }

  // A value live into a block is live at its first position; live out of it, at its last.
  auto for_each_bit = [&](const uint64_t* set, auto&& f) {
    for (size_t i = 0; i < words; ++i) {
      for (uint64_t bits = set[i]; bits != 0; bits &= bits - 1) f(i * 64 + static_cast<size_t>(std::countr_zero(bits)));
    }
  };
  for (uint32_t b = 0; b < block_count; ++b) {
    const AllocationBlock& block = problem.blocks[b];
    if (block.end <= block.begin) continue;
    for_each_bit(live_in[b], [&](size_t v) { include(v, block.begin); });
    for_each_bit(live_out[b], [&](size_t v) { include(v, block.end - 1); });
  }
  return ranges;
}

RegisterAllocation AllocateRegisters(const RegisterAllocationProblem& problem) {
  const size_t value_count = problem.values.size();
  RegisterAllocation result;
  result.offsets.assign(value_count, 0);
  result.end = problem.base;
  auto bump = [&](const AllocationValue& value) {
    const uint32_t alignment = std::max(1u, value.alignment);
    const uint32_t offset = AlignUp(result.end, alignment);
    result.end = offset + AlignUp(std::max(1u, value.bytes), alignment);
    return offset;
  };
  if (!problem.reuse) {
    result.ranges.assign(value_count, LiveRange{});
    for (size_t v = 0; v < value_count; ++v) result.offsets[v] = bump(problem.values[v]);
    return result;
  }
  result.ranges = ComputeLiveRanges(problem);

  // Linear scan: values by the start of their range; a slot returns to the free pool (by size
  // and alignment) once the range of the value holding it has ended before the next start.
  std::vector<uint32_t> by_start;
  for (uint32_t v = 0; v < value_count; ++v) {
    if (result.ranges[v].empty) {
      result.offsets[v] = bump(problem.values[v]);  // never touched: a slot of its own
    } else {
      by_start.push_back(v);
    }
  }
  std::stable_sort(by_start.begin(), by_start.end(),
                   [&](uint32_t a, uint32_t b) { return result.ranges[a].first < result.ranges[b].first; });
  using SlotKind = std::pair<uint32_t, uint32_t>;  // rounded bytes, alignment
  std::map<SlotKind, std::set<uint32_t>> free_slots;  // lowest offset first: deterministic
  std::multimap<uint32_t, uint32_t> active;            // range end -> value
  auto kind_of = [&](uint32_t v) {
    const uint32_t alignment = std::max(1u, problem.values[v].alignment);
    return SlotKind{AlignUp(std::max(1u, problem.values[v].bytes), alignment), alignment};
  };
  for (uint32_t v : by_start) {
    const uint32_t start = result.ranges[v].first;
    while (!active.empty() && active.begin()->first < start) {
      const uint32_t done = active.begin()->second;
      active.erase(active.begin());
      free_slots[kind_of(done)].insert(result.offsets[done]);
    }
    auto pool = free_slots.find(kind_of(v));
    if (pool != free_slots.end() && !pool->second.empty()) {
      result.offsets[v] = *pool->second.begin();
      pool->second.erase(pool->second.begin());
    } else {
      result.offsets[v] = bump(problem.values[v]);
    }
    active.emplace(result.ranges[v].last, v);
  }
  return result;
}

}  // namespace vksim::simt
