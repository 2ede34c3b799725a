// The machine's side of the observer seam (observer.h) that executors share: one report of a
// memory access, decoding the per-lane pointers (kernel.h: root << 48 | offset) into offsets,
// the root every lane used and that root's memory space.
#include <cstring>
#include <vector>

#include "simt/kernel.h"
#include "simt/warp.h"

namespace vksim::simt {

void ReportMemoryAccess(const Warp& w, const Instr& instruction, MemoryAccessKind kind, uint32_t bytes_per_lane,
                        LaneMask lanes, LaneMask out_of_bounds, const uint64_t* pointers) {
  uint64_t offsets[kMaxWarpWidth] = {};
  for (uint32_t l = 0; l < w.width; ++l) offsets[l] = pointers[l] & kOffsetMask;
  const uint64_t first = pointers[std::countr_zero(lanes | (LaneMask{1} << 63)) % w.width] >> kRootShift;
  uint32_t root = static_cast<uint32_t>(first);
  ForEachLane(lanes, [&](uint32_t l) {
    if ((pointers[l] >> kRootShift) != first) root = kMixedRoots;
  });
  const Kernel& p = *w.program;
  const MemorySpace space = first < p.roots.size() ? p.roots[first].space : MemorySpace::kGlobal;
  MemoryAccess access{kind, space, bytes_per_lane, lanes, out_of_bounds, std::span<const uint64_t>(offsets, w.width),
                      root};
  if (w.observer->WantsMemoryValues()) {
    // Read back through the one bounds rule, so only memory the lane could reach is shown.
    thread_local std::vector<std::byte> values;
    values.assign(size_t{w.width} * bytes_per_lane, std::byte{0});
    ForEachLane(lanes & ~out_of_bounds, [&](uint32_t l) {
      const std::byte* at = LaneAddress(w, pointers[l], l, bytes_per_lane, false);
      if (at == nullptr) return;
      std::memcpy(values.data() + size_t{l} * bytes_per_lane, at, bytes_per_lane);
      access.valued |= LaneMask{1} << l;
    });
    access.values = values;
  }
  w.observer->OnMemoryAccess(w.id, static_cast<uint32_t>(&instruction - p.code.data()), access);
}

}  // namespace vksim::simt
