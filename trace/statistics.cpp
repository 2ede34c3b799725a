// The statistics observer (statistics.h): per-thread shards of plain counters, a memory cost
// model applied to each warp access as it happens, and a merge in a fixed order.
#include "trace/statistics.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstddef>
#include <optional>

namespace vksim::trace {
namespace {

std::atomic<uint64_t> next_generation{1};

struct CachedShard {
  const void* owner = nullptr;
  uint64_t generation = 0;
  void* shard = nullptr;
};
thread_local CachedShard cached_shard;


// The units (sectors, bank words, addresses) one warp access touches, sorted and made distinct
// in place. Counted on every observed access, so it must not allocate: up to kInlineUnits units
// live on the stack (a 64-lane access of 16 bytes per lane spanning two sectors each needs 128);
// wider accesses (large composites) spill into a per-thread vector that keeps its capacity.
class UnitSet {
 public:
  void Add(uint64_t unit) {
    // Lanes of a coalesced access come in address order: repeats are dropped as they come and
    // the sort is skipped while the order holds.
    if (count_ > 0) {
      const uint64_t last = Data()[count_ - 1];
      if (unit == last && ordered_) return;
      ordered_ = ordered_ && unit > last;
    }
    if (count_ < kInlineUnits) {
      inline_[count_++] = unit;
      return;
    }
    if (count_ == kInlineUnits) {
      spill_.assign(inline_.begin(), inline_.end());
      spilled_ = true;
    }
    spill_.push_back(unit);
    ++count_;
  }
  // Sorts and removes repeats; returns the distinct count. Data() then holds them in order.
  size_t MakeDistinct() {
    if (ordered_) return count_;
    uint64_t* first = MutableData();
    std::sort(first, first + count_);
    count_ = static_cast<size_t>(std::unique(first, first + count_) - first);
    if (count_ <= kInlineUnits && spilled_) {
      std::copy(spill_.begin(), spill_.begin() + static_cast<ptrdiff_t>(count_), inline_.begin());
      spilled_ = false;
    }
    return count_;
  }
  const uint64_t* Data() const { return spilled_ ? spill_.data() : inline_.data(); }
  void Clear() {
    count_ = 0;
    spilled_ = false;
    ordered_ = true;
  }

 private:
  static constexpr size_t kInlineUnits = 256;
  uint64_t* MutableData() { return spilled_ ? spill_.data() : inline_.data(); }
  std::array<uint64_t, kInlineUnits> inline_;
  size_t count_ = 0;
  bool ordered_ = true;   // every unit added so far is greater than the one before
  bool spilled_ = false;  // the units are in spill_ (shared by this thread's UnitSets, one at a time)
  static thread_local std::vector<uint64_t> spill_;
};
thread_local std::vector<uint64_t> UnitSet::spill_;

// Adds the units of `unit_bytes` each that lane l's `size` bytes at offsets[l] touch.
void AddSpans(UnitSet& units, const simt::MemoryAccess& access, simt::LaneMask lanes, uint64_t size,
              uint64_t unit_bytes) {
  simt::ForEachLane(lanes, [&](uint32_t l) {
    const uint64_t first = access.offsets[l] / unit_bytes, last = (access.offsets[l] + size - 1) / unit_bytes;
    for (uint64_t u = first; u <= last; ++u) units.Add(u);
  });
}

// The number of distinct units the lanes touch when the lanes' spans come in address order
// (each lane's first unit at or past the previous lane's last: coalesced and broadcast
// accesses, nearly every access of real shaders), counted without a set; nullopt otherwise.
std::optional<uint64_t> CountOrderedUnits(const simt::MemoryAccess& access, simt::LaneMask lanes, uint64_t size,
                                          uint64_t unit_bytes) {
  uint64_t count = 0, previous_last = 0;
  bool first_lane = true;
  for (simt::LaneMask m = lanes; m != 0; m &= m - 1) {
    const uint64_t offset = access.offsets[static_cast<uint32_t>(std::countr_zero(m))];
    const uint64_t first = offset / unit_bytes, last = (offset + size - 1) / unit_bytes;
    if (!first_lane && first < previous_last) return std::nullopt;
    count += last - first + 1 - (!first_lane && first == previous_last ? 1 : 0);
    previous_last = last;
    first_lane = false;
  }
  return count;
}

}  // namespace

void MemoryCounters::Add(const MemoryCounters& o) {
  warp_accesses += o.warp_accesses;
  lane_accesses += o.lane_accesses;
  out_of_bounds_lanes += o.out_of_bounds_lanes;
  loads += o.loads;
  stores += o.stores;
  atomics += o.atomics;
  bytes += o.bytes;
  sectors += o.sectors;
  wavefronts += o.wavefronts;
  bank_conflicts += o.bank_conflicts;
  atomic_lanes += o.atomic_lanes;
  contended_atomic_lanes += o.contended_atomic_lanes;
}

void InstructionCounters::Add(const InstructionCounters& o) {
  executions += o.executions;
  active_lanes += o.active_lanes;
  divergences += o.divergences;
  divergent_paths += o.divergent_paths;
  reconvergences += o.reconvergences;
  barrier_arrivals += o.barrier_arrivals;
  memory.Add(o.memory);
}

double DispatchStatistics::SimdEfficiency() const {
  if (totals.executions == 0) return 0.0;
  return static_cast<double>(totals.active_lanes) / (static_cast<double>(totals.executions) * warp_width);
}

MemoryCounters CountAccess(const simt::MemoryAccess& access) {
  MemoryCounters c;
  c.warp_accesses = 1;
  c.lane_accesses = simt::LaneCount(access.lanes);
  c.out_of_bounds_lanes = simt::LaneCount(access.lanes & access.out_of_bounds);
  switch (access.kind) {
    case simt::MemoryAccessKind::kLoad: c.loads = 1; break;
    case simt::MemoryAccessKind::kStore: c.stores = 1; break;
    case simt::MemoryAccessKind::kAtomic: c.atomics = 1; break;
  }
  const simt::LaneMask inside = access.lanes & ~access.out_of_bounds;
  const uint64_t lanes = simt::LaneCount(inside);
  const uint64_t size = access.bytes_per_lane;
  c.bytes = lanes * size;
  if (lanes == 0 || size == 0) return c;
  UnitSet units;
  if (IsSectored(access.space)) {
    if (const std::optional<uint64_t> ordered = CountOrderedUnits(access, inside, size, kSectorBytes)) {
      c.sectors = *ordered;
    } else {
      AddSpans(units, access, inside, size, kSectorBytes);
      c.sectors = units.MakeDistinct();
    }
  } else if (access.space == simt::MemorySpace::kWorkgroup) {
    // Distinct 4-byte words, then the most any one bank holds.
    AddSpans(units, access, inside, size, kSharedBankBytes);
    const size_t words = units.MakeDistinct();
    const uint64_t* word = units.Data();
    uint32_t per_bank[kSharedBanks] = {};
    uint32_t most = 0;
    for (size_t i = 0; i < words; ++i) most = std::max(most, ++per_bank[word[i] % kSharedBanks]);
    const uint64_t ideal = (words + kSharedBanks - 1) / kSharedBanks;
    c.wavefronts = most;
    c.bank_conflicts = most - ideal;
  }
  if (access.kind == simt::MemoryAccessKind::kAtomic) {
    units.Clear();
    simt::ForEachLane(inside, [&](uint32_t l) { units.Add(access.offsets[l]); });
    c.atomic_lanes = lanes;
    c.contended_atomic_lanes = lanes - units.MakeDistinct();
  }
  return c;
}

struct StatisticsCollector::Shard {
  explicit Shard(uint32_t instruction_count) : instructions(instruction_count) {}
  std::vector<InstructionCounters> instructions;
  std::array<MemoryCounters, kMemorySpaceCount> spaces{};
  // Per-warp counters, one entry per run of consecutive events from one warp (a warp comes back
  // after a barrier or a pause, so a key may appear more than once): appending never allocates
  // per warp, unlike a map node per warp did, and Result() sums the entries of each key.
  std::vector<std::pair<WarpKey, WarpCounters>> warp_runs;

  WarpCounters& Warp(const simt::WarpId& id) {
    const WarpKey key = WarpKey::Of(id);
    if (warp_runs.empty() || warp_runs.back().first != key) warp_runs.emplace_back(key, WarpCounters{});
    return warp_runs.back().second;
  }
  InstructionCounters& At(uint32_t instruction) {
    if (instruction >= instructions.size()) instructions.resize(instruction + 1);
    return instructions[instruction];
  }
};

StatisticsCollector::StatisticsCollector(uint32_t instruction_count, uint32_t warp_width)
    : instruction_count_(instruction_count), warp_width_(warp_width), generation_(next_generation++) {}

StatisticsCollector::~StatisticsCollector() = default;

StatisticsCollector::Shard& StatisticsCollector::Local() {
  CachedShard& cache = cached_shard;
  if (cache.owner == this && cache.generation == generation_) return *static_cast<Shard*>(cache.shard);
  std::lock_guard<std::mutex> lock(mutex_);
  std::unique_ptr<Shard>& shard = shards_[std::this_thread::get_id()];
  if (!shard) shard = std::make_unique<Shard>(instruction_count_);
  cache = CachedShard{this, generation_, shard.get()};
  return *shard;
}

void StatisticsCollector::OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) {
  const simt::InstructionEvent event{instruction, active};
  OnInstructions(warp, std::span<const simt::InstructionEvent>(&event, 1));
}

void StatisticsCollector::OnInstructions(const simt::WarpId& warp, std::span<const simt::InstructionEvent> batch) {
  Shard& s = Local();
  uint64_t lanes_total = 0;
  for (const simt::InstructionEvent& e : batch) {
    InstructionCounters& c = s.At(e.instruction);
    const uint32_t lanes = simt::LaneCount(e.active);
    ++c.executions;
    c.active_lanes += lanes;
    lanes_total += lanes;
  }
  WarpCounters& w = s.Warp(warp);
  w.instructions += batch.size();
  w.active_lanes += lanes_total;
}

void StatisticsCollector::OnMemoryAccess(const simt::WarpId&, uint32_t instruction, const simt::MemoryAccess& access) {
  Shard& s = Local();
  const MemoryCounters c = CountAccess(access);
  s.At(instruction).memory.Add(c);
  s.spaces[static_cast<size_t>(access.space)].Add(c);
}

void StatisticsCollector::OnBarrier(const simt::WarpId& warp, uint32_t instruction) {
  Shard& s = Local();
  ++s.At(instruction).barrier_arrivals;
  ++s.Warp(warp).barrier_arrivals;
}

void StatisticsCollector::OnDivergence(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask,
                                       std::span<const simt::LaneMask> paths) {
  Shard& s = Local();
  InstructionCounters& c = s.At(instruction);
  ++c.divergences;
  c.divergent_paths += paths.size();
  ++s.Warp(warp).divergences;
}

void StatisticsCollector::OnReconvergence(const simt::WarpId&, uint32_t instruction, simt::LaneMask) {
  ++Local().At(instruction).reconvergences;
}

DispatchStatistics StatisticsCollector::Result() const {
  DispatchStatistics r;
  r.warp_width = warp_width_;
  r.instructions.resize(instruction_count_);
  // Every shard's warp runs, sorted by warp, then summed per warp: the map is built in key order
  // (one hinted insertion per warp, no lookups), which matters at 100,000s of warps.
  std::vector<std::pair<WarpKey, WarpCounters>> runs;
  size_t run_count = 0;
  for (const auto& [thread, shard] : shards_) run_count += shard->warp_runs.size();
  runs.reserve(run_count);
  for (const auto& [thread, shard] : shards_) {
    if (shard->instructions.size() > r.instructions.size()) r.instructions.resize(shard->instructions.size());
    for (size_t i = 0; i < shard->instructions.size(); ++i) r.instructions[i].Add(shard->instructions[i]);
    for (size_t k = 0; k < kMemorySpaceCount; ++k) r.spaces[k].Add(shard->spaces[k]);
    runs.insert(runs.end(), shard->warp_runs.begin(), shard->warp_runs.end());
  }
  std::sort(runs.begin(), runs.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  for (size_t i = 0; i < runs.size();) {
    WarpCounters sum;
    const WarpKey key = runs[i].first;
    for (; i < runs.size() && runs[i].first == key; ++i) {
      const WarpCounters& w = runs[i].second;
      sum.instructions += w.instructions;
      sum.active_lanes += w.active_lanes;
      sum.divergences += w.divergences;
      sum.barrier_arrivals += w.barrier_arrivals;
    }
    r.warps.emplace_hint(r.warps.end(), key, sum);
  }
  for (const InstructionCounters& c : r.instructions) r.totals.Add(c);
  return r;
}

}  // namespace vksim::trace
