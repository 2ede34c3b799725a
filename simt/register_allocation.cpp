// Liveness dataflow, exact live sets for coalescing copies, and linear-scan slot assignment (the
// rules are in register_allocation.h).
#include "simt/register_allocation.h"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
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

namespace {

// The block dataflow of a problem: which block each position is in, and per block the values
// live into and out of it.
struct Dataflow {
  uint32_t positions = 0;
  std::vector<uint32_t> block_of;
  BlockSets live_in, live_out;
  Dataflow(size_t blocks, size_t values) : live_in(blocks, values), live_out(blocks, values) {}
  uint32_t BlockAt(uint32_t position) const { return position < positions ? block_of[position] : kNoBlock; }
};

template <typename F>
void ForEachDef(const AllocationValue& value, F&& f) {
  for (uint32_t p : value.defs) f(p);
  for (uint32_t p : value.late_defs) f(p);
}

template <typename F>
void ForEachBit(const uint64_t* set, size_t words, F&& f) {
  for (size_t i = 0; i < words; ++i) {
    for (uint64_t bits = set[i]; bits != 0; bits &= bits - 1) f(i * 64 + static_cast<size_t>(std::countr_zero(bits)));
  }
}

Dataflow SolveDataflow(const RegisterAllocationProblem& problem) {
  const size_t block_count = problem.blocks.size();
  const size_t value_count = problem.values.size();
  Dataflow flow(block_count, value_count);
  for (const AllocationBlock& b : problem.blocks) flow.positions = std::max(flow.positions, b.end);
  flow.block_of.assign(flow.positions, kNoBlock);
  for (uint32_t b = 0; b < block_count; ++b) {
    for (uint32_t p = problem.blocks[b].begin; p < problem.blocks[b].end; ++p) flow.block_of[p] = b;
  }

  // gen: read in the block before any write there (a read and a write at one position: the
  // read comes first); kill: written in the block.
  BlockSets gen(block_count, value_count), kill(block_count, value_count);
  std::vector<uint32_t> first_def(block_count, kNone), first_use(block_count, kNone);
  std::vector<uint32_t> touched;
  for (size_t v = 0; v < value_count; ++v) {
    const AllocationValue& value = problem.values[v];
    touched.clear();
    ForEachDef(value, [&](uint32_t p) {
      const uint32_t b = flow.BlockAt(p);
      if (b == kNoBlock) return;
      if (first_def[b] == kNone && first_use[b] == kNone) touched.push_back(b);
      first_def[b] = std::min(first_def[b], p);
    });
    for (uint32_t p : value.uses) {
      const uint32_t b = flow.BlockAt(p);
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
  const size_t words = flow.live_in.words();
  for (bool changed = true; changed;) {
    changed = false;
    for (size_t b = block_count; b-- > 0;) {
      uint64_t* out = flow.live_out[b];
      for (uint32_t s : problem.blocks[b].successors) {
        if (s >= block_count) continue;
        const uint64_t* in = flow.live_in[s];
        for (size_t i = 0; i < words; ++i) out[i] |= in[i];
      }
      uint64_t* in = flow.live_in[b];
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
  return flow;
}

}  // namespace

std::vector<LiveRange> ComputeLiveRanges(const RegisterAllocationProblem& problem) {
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
  for (size_t v = 0; v < value_count; ++v) {
    ForEachDef(problem.values[v], [&](uint32_t p) { include(v, p); });
    for (uint32_t p : problem.values[v].uses) include(v, p);
  }
  const Dataflow flow = SolveDataflow(problem);
  // A value live into a block is live at its first position; live out of it, at its last.
  const size_t words = flow.live_in.words();
  for (uint32_t b = 0; b < problem.blocks.size(); ++b) {
    const AllocationBlock& block = problem.blocks[b];
    if (block.end <= block.begin) continue;
    ForEachBit(flow.live_in[b], words, [&](size_t v) { include(v, block.begin); });
    ForEachBit(flow.live_out[b], words, [&](size_t v) { include(v, block.end - 1); });
  }
  return ranges;
}

// Per value and block, a backward walk over the value's own reads and writes there, from "live
// out of the block" to its first position: a half-position is occupied where the value is live
// across it, read or written there.
std::vector<std::vector<HalfInterval>> ComputeExactLiveSets(const RegisterAllocationProblem& problem) {
  const size_t value_count = problem.values.size();
  std::vector<std::vector<HalfInterval>> sets(value_count);
  const Dataflow flow = SolveDataflow(problem);
  const size_t words = flow.live_in.words();
  std::vector<uint8_t> in_place(flow.positions, 0);
  for (uint32_t p : problem.in_place) {
    if (p < flow.positions) in_place[p] = 1;
  }
  // Blocks each value is live out of.
  std::vector<std::vector<uint32_t>> live_out_blocks(value_count);
  for (uint32_t b = 0; b < problem.blocks.size(); ++b) {
    ForEachBit(flow.live_out[b], words, [&](size_t v) { live_out_blocks[v].push_back(b); });
  }
  enum : uint8_t { kUse = 1, kEarlyDef = 2, kLateDef = 4 };
  struct Event {
    uint32_t position;
    uint8_t kinds;
  };
  std::vector<Event> events;
  std::vector<uint32_t> blocks;
  for (size_t v = 0; v < value_count; ++v) {
    const AllocationValue& value = problem.values[v];
    events.clear();
    for (uint32_t p : value.uses) events.push_back({p, kUse});
    for (uint32_t p : value.defs) events.push_back({p, (p < flow.positions && in_place[p]) ? kLateDef : kEarlyDef});
    for (uint32_t p : value.late_defs) events.push_back({p, kLateDef});
    std::sort(events.begin(), events.end(), [](const Event& a, const Event& b) { return a.position > b.position; });
    blocks = live_out_blocks[v];
    for (const Event& e : events) {
      if (const uint32_t b = flow.BlockAt(e.position); b != kNoBlock) blocks.push_back(b);
    }
    std::sort(blocks.begin(), blocks.end());
    blocks.erase(std::unique(blocks.begin(), blocks.end()), blocks.end());
    std::vector<HalfInterval>& set = sets[v];
    for (uint32_t b : blocks) {
      const AllocationBlock& block = problem.blocks[b];
      if (block.end <= block.begin) continue;
      bool live = (flow.live_out[b][v / 64] >> (v % 64)) & 1u;
      constexpr uint32_t kClosed = kNone;
      uint32_t top = live ? 2 * (block.end - 1) + 1 : kClosed;
      // Events of this block, last position first, kinds at one position merged.
      auto it = std::find_if(events.begin(), events.end(), [&](const Event& e) { return e.position < block.end; });
      while (it != events.end() && it->position >= block.begin) {
        const uint32_t p = it->position;
        uint8_t kinds = 0;
        for (; it != events.end() && it->position == p; ++it) kinds |= it->kinds;
        const bool late = kinds & kLateDef, early = kinds & kEarlyDef, use = kinds & kUse;
        if ((live || late) && top == kClosed) top = 2 * p + 1;
        const bool live_between = live && !late;  // between the two halves of p
        const bool first_half = live_between || use || early;
        if (first_half && top == kClosed) top = 2 * p;
        if (!first_half && top != kClosed) {
          set.push_back({2 * p + 1, top});
          top = kClosed;
        }
        live = use || (live_between && !early);
        if (first_half && !live) {
          set.push_back({2 * p, top});
          top = kClosed;
        }
      }
      if (top != kClosed) set.push_back({2 * block.begin, top});
    }
    std::sort(set.begin(), set.end(), [](const HalfInterval& a, const HalfInterval& b) { return a.first < b.first; });
  }
  return sets;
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
  using SlotKind = std::pair<uint32_t, uint32_t>;  // rounded bytes, alignment
  auto kind_of = [&](uint32_t v) {
    const uint32_t alignment = std::max(1u, problem.values[v].alignment);
    return SlotKind{AlignUp(std::max(1u, problem.values[v].bytes), alignment), alignment};
  };

  // Coalescing: classes of values that take one slot (union-find, each root holding the union
  // of its members' exact live sets and the hull of their ranges).
  std::vector<uint32_t> class_of(value_count);
  for (uint32_t v = 0; v < value_count; ++v) class_of[v] = v;
  auto find = [&](uint32_t v) {
    while (class_of[v] != v) v = class_of[v] = class_of[class_of[v]];
    return v;
  };
  std::vector<LiveRange> class_range = result.ranges;
  if (!problem.copies.empty()) {
    std::vector<std::vector<HalfInterval>> live = ComputeExactLiveSets(problem);
    auto disjoint = [](const std::vector<HalfInterval>& a, const std::vector<HalfInterval>& b) {
      size_t i = 0, j = 0;
      while (i < a.size() && j < b.size()) {
        if (a[i].last < b[j].first) {
          ++i;
        } else if (b[j].last < a[i].first) {
          ++j;
        } else {
          return false;
        }
      }
      return true;
    };
    for (const AllocationCopy& copy : problem.copies) {
      if (copy.dst >= value_count || copy.src >= value_count) continue;
      const uint32_t a = find(copy.dst), b = find(copy.src);
      if (a == b) {
        ++result.coalesced;
        continue;
      }
      if (result.ranges[a].empty || result.ranges[b].empty || kind_of(a) != kind_of(b)) continue;
      if (!disjoint(live[a], live[b])) continue;
      std::vector<HalfInterval> merged;
      merged.reserve(live[a].size() + live[b].size());
      std::merge(live[a].begin(), live[a].end(), live[b].begin(), live[b].end(), std::back_inserter(merged),
                 [](const HalfInterval& x, const HalfInterval& y) { return x.first < y.first; });
      const uint32_t root = std::min(a, b), other = std::max(a, b);
      class_of[other] = root;
      live[root] = std::move(merged);
      live[other].clear();
      class_range[root].first = std::min(class_range[a].first, class_range[b].first);
      class_range[root].last = std::max(class_range[a].last, class_range[b].last);
      ++result.coalesced;
    }
  }

  // Linear scan over the classes (a value not coalesced is a class of its own): classes by the
  // start of their range; a slot returns to the free pool (by size and alignment) once the range
  // of the class holding it has ended before the next start.
  std::vector<uint32_t> by_start;
  for (uint32_t v = 0; v < value_count; ++v) {
    if (result.ranges[v].empty) {
      result.offsets[v] = bump(problem.values[v]);  // never touched: a slot of its own
    } else if (find(v) == v) {
      by_start.push_back(v);
    }
  }
  std::stable_sort(by_start.begin(), by_start.end(),
                   [&](uint32_t a, uint32_t b) { return class_range[a].first < class_range[b].first; });
  std::map<SlotKind, std::set<uint32_t>> free_slots;  // lowest offset first: deterministic
  std::multimap<uint32_t, uint32_t> active;            // range end -> class
  for (uint32_t v : by_start) {
    const uint32_t start = class_range[v].first;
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
    active.emplace(class_range[v].last, v);
  }
  for (uint32_t v = 0; v < value_count; ++v) {
    if (!result.ranges[v].empty) result.offsets[v] = result.offsets[find(v)];
  }
  return result;
}

}  // namespace vksim::simt
