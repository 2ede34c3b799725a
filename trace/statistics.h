// Statistics of one dispatch, gathered as an observer (simt/observer.h) of the SIMT machine:
// dynamic instruction counts and active lanes per instruction (SIMD efficiency), divergent
// branches and reconvergence points, memory traffic per space with coalescing and
// shared-memory bank conflicts, atomics and their contention, barrier arrivals, and counts per
// warp. Everything counted is a sum over events, so the totals are the same for any number of
// host threads and any run; each host thread counts into its own shard, merged by Result().
//
// The memory model the figures assume (docs/trace.md):
//   sectors      global and constant memory move in 32-byte sectors: a warp access costs the
//                number of distinct sectors its lanes' bytes touch, counted from the binding's
//                start (as if every binding began on a 32-byte boundary) or, for device
//                addresses, from address 0.
//   bank conflicts  workgroup memory has 32 banks of 4-byte words; lanes reading the same word
//                share it (broadcast), distinct words in one bank serialize. A warp access
//                costs as many wavefronts as the most distinct words any one bank holds;
//                conflicts = wavefronts - 1.
//   contention   an atomic access whose lanes hit the same address serializes them: it counts
//                (lanes - distinct addresses) contended lanes.
#pragma once

#include <array>
#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <span>
#include <thread>
#include <unordered_map>
#include <vector>

#include "simt/observer.h"
#include "trace/memory_spaces.h"

namespace vksim::trace {

inline constexpr uint32_t kSectorBytes = 32;
inline constexpr uint32_t kSharedBanks = 32;
inline constexpr uint32_t kSharedBankBytes = 4;

// Memory figures of one instruction, of one space, or of the whole dispatch.
struct MemoryCounters {
  uint64_t warp_accesses = 0;      // warp-level access events
  uint64_t lane_accesses = 0;      // lanes that accessed (in bounds or not)
  uint64_t out_of_bounds_lanes = 0;
  uint64_t loads = 0, stores = 0, atomics = 0;  // warp-level, by kind
  uint64_t bytes = 0;              // bytes the in-bounds lanes moved
  uint64_t sectors = 0;            // global/constant: 32-byte sectors touched
  uint64_t wavefronts = 0;         // workgroup: bank wavefronts
  uint64_t bank_conflicts = 0;     // workgroup: wavefronts beyond the first
  uint64_t atomic_lanes = 0;
  uint64_t contended_atomic_lanes = 0;
  void Add(const MemoryCounters& o);
};

struct InstructionCounters {
  uint64_t executions = 0;     // warp instructions
  uint64_t active_lanes = 0;   // lanes active over those executions
  uint64_t divergences = 0;    // times a branch here split the warp
  uint64_t divergent_paths = 0;  // paths those splits made (2 for an if, up to N for a switch)
  uint64_t reconvergences = 0;   // times split lanes met again here
  uint64_t barrier_arrivals = 0;
  MemoryCounters memory;
  void Add(const InstructionCounters& o);
};

struct WarpCounters {
  uint64_t instructions = 0;
  uint64_t active_lanes = 0;
  uint64_t divergences = 0;
  uint64_t barrier_arrivals = 0;
};

// A warp's key, ordered by workgroup (z, y, x) then warp, so reports are stable.
struct WarpKey {
  uint32_t z = 0, y = 0, x = 0, warp = 0;
  friend auto operator<=>(const WarpKey&, const WarpKey&) = default;
  static WarpKey Of(const simt::WarpId& id) { return WarpKey{id.workgroup.z, id.workgroup.y, id.workgroup.x, id.warp}; }
};

struct DispatchStatistics {
  uint32_t warp_width = 32;
  std::vector<InstructionCounters> instructions;  // by the Program's instruction index
  std::array<MemoryCounters, kMemorySpaceCount> spaces{};
  std::map<WarpKey, WarpCounters> warps;
  InstructionCounters totals;
  // SIMD efficiency: active lanes per executed warp instruction, over the warp width.
  double SimdEfficiency() const;
};

class StatisticsCollector : public simt::Observer {
 public:
  StatisticsCollector(uint32_t instruction_count, uint32_t warp_width);
  ~StatisticsCollector() override;

  void OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override;
  bool WantsInstructionBatches() const override { return true; }
  void OnInstructions(const simt::WarpId& warp, std::span<const simt::InstructionEvent> batch) override;
  void OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction, const simt::MemoryAccess& access) override;
  void OnBarrier(const simt::WarpId& warp, uint32_t instruction) override;
  void OnDivergence(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active,
                    std::span<const simt::LaneMask> paths) override;
  void OnReconvergence(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override;

  // The merged statistics; call after the dispatch returned (no event may be in flight).
  DispatchStatistics Result() const;

 private:
  struct Shard;
  Shard& Local();

  uint32_t instruction_count_;
  uint32_t warp_width_;
  uint64_t generation_;  // tells this collector's shards from an earlier one's at the same address
  std::mutex mutex_;
  std::unordered_map<std::thread::id, std::unique_ptr<Shard>> shards_;
};

// The cost figures of one warp access (exposed for tests of the memory model above).
MemoryCounters CountAccess(const simt::MemoryAccess& access);

}  // namespace vksim::trace
