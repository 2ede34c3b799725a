// An instruction-level trace of chosen warps and lanes: every instruction each chosen warp
// executed, with its active lanes and, for instructions whose result lives in a register, the
// value each chosen lane holds afterwards, and for memory accesses each chosen lane's offset and
// the bytes at it after the access (a store's stored value included). Records are kept per warp and written ordered by
// warp, so the trace is the same for any number of host threads. It is bounded: at most
// `max_records` records per warp (later ones are counted, not kept).
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "simt/observer.h"
#include "trace/report.h"
#include "trace/statistics.h"

namespace vksim::trace {

struct TraceSelection {
  std::vector<WarpKey> warps;          // empty: every warp
  simt::LaneMask lanes = ~simt::LaneMask{0};  // the lanes whose values are shown
  size_t max_records = 10000;          // per warp
};

class InstructionTrace : public simt::Observer {
 public:
  // `listing` gives each instruction's result register; it must outlive the trace.
  InstructionTrace(const ProgramListing& listing, uint32_t warp_width, TraceSelection selection);

  void OnInstruction(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active) override;
  bool WantsRegisters() const override { return true; }
  void OnRegisters(const simt::WarpId& warp, uint32_t instruction, simt::LaneMask active,
                   const std::byte* registers) override;
  void OnMemoryAccess(const simt::WarpId& warp, uint32_t instruction, const simt::MemoryAccess& access) override;
  bool WantsMemoryValues() const override { return true; }
  void OnBarrier(const simt::WarpId&, uint32_t) override {}
  void OnDivergence(const simt::WarpId&, uint32_t, simt::LaneMask, std::span<const simt::LaneMask>) override {}
  void OnReconvergence(const simt::WarpId&, uint32_t, simt::LaneMask) override {}

  // One memory access of a record: the chosen lanes that made it, their offsets and the bytes
  // at them after the access (MemoryAccess::values).
  struct Access {
    simt::MemoryAccessKind kind = simt::MemoryAccessKind::kLoad;
    uint32_t root = 0;
    uint32_t bytes_per_lane = 0;
    std::vector<uint32_t> lanes;
    std::vector<uint64_t> offsets;   // per entry of `lanes`
    std::vector<std::byte> values;   // per entry of `lanes`, bytes_per_lane each
    simt::LaneMask out_of_bounds = 0;
    simt::LaneMask valued = 0;  // lanes whose value was read back
  };
  struct Record {
    uint32_t instruction = 0;
    simt::LaneMask active = 0;
    std::vector<uint64_t> values;  // chosen active lanes x leaves (lane-major), raw bits
    std::vector<Access> accesses;
  };
  struct WarpTrace {
    std::vector<Record> records;
    uint64_t dropped = 0;
  };
  const std::map<WarpKey, WarpTrace>& warps() const { return warps_; }

  // One line per record: warp, instruction index, active mask, the instruction's text (from
  // `listing`) and the chosen lanes' values.
  std::string Format() const;

 private:
  bool Selected(const WarpKey& key) const;
  WarpTrace* Find(const simt::WarpId& warp);
  Record* CurrentRecord(const simt::WarpId& warp, uint32_t instruction);

  const ProgramListing& listing_;
  uint32_t width_;
  TraceSelection selection_;
  std::mutex mutex_;
  std::map<WarpKey, WarpTrace> warps_;
};

// Parses "X,Y,Z:W" (workgroup X,Y,Z, warp W) or "X:W"; false when malformed.
bool ParseWarpKey(std::string_view text, WarpKey& key);

}  // namespace vksim::trace
