// The machine's two ways to launch a kernel; the first fault wins in both. The executor
// resolves the roots bound by the launch (buffers, parameters) into views; the machine places
// workgroup and per-invocation memory itself.
//   RunGrid   a grid of workgroups (compute): each workgroup's warps are launched from the
//             workgroup size and stepped until every warp is done (barriers, barrier-deadlock
//             reports, the workgroup-wide watchdog).
//   RunWarps  independent warps the caller describes lane by lane (vertex and fragment
//             stages): which lanes exist, which may store (fragment helpers may not), the
//             input values placed into each lane's invocation memory before the warp runs,
//             and the output values read back after it, with the lanes whose outputs count.
//   WarpSession  RunWarps again and again on one thread, the machine state kept between runs.
#pragma once

#include <cstdint>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "simt/dim3.h"
#include "simt/fault.h"
#include "simt/kernel.h"
#include "simt/machine_config.h"
#include "simt/observer.h"
#include "simt/resources.h"
#include "simt/warp.h"

namespace vksim::simt {

// What every launch names: the kernel, the memory it binds, and who watches it run.
struct LaunchBase {
  const Kernel* kernel = nullptr;
  // One view per kernel root (kernel->roots): what the launch binds to binding and parameter
  // roots; entries of other roots are ignored (the machine places them).
  std::vector<RootView> bound_roots;
  const DeviceAddressMap* addresses = nullptr;  // null: no buffer device addresses
  Observer* observer = nullptr;            // null: unobserved, no cost
  const MachineConfig* machine = nullptr;  // null: DefaultMachineConfig()
  uint64_t launch_id = 0;                  // what the observer hears of it (LaunchInfo)
  const char* label = nullptr;             // null: "dispatch" (RunGrid) or "warps" (RunWarps)
};

struct GridLaunch : LaunchBase {
  Dim3 base_group{0, 0, 0};
  Dim3 group_count{1, 1, 1};
};

struct GridResult {
  Fault fault;  // kind == kNone on success
  uint64_t warp_instructions = 0;  // instructions issued, counted once per warp
  uint64_t lane_instructions = 0;  // the same, counted once per active lane
  uint64_t peak_workgroup_warp_instructions = 0;  // the most one workgroup ran (the watchdog's)
};

GridResult RunGrid(const GridLaunch& launch);

// A value a launch places into (input) or reads from (output) each lane's invocation memory.
struct InvocationSlot {
  uint32_t offset = 0;  // in the per-lane invocation memory
  uint32_t bytes = 0;
};

// Copies one lane's value of an interface slot. Slots are small (a scalar up to a vec4, or an
// array of them): the common sizes are copied with constant-size copies the compiler inlines,
// where a copy of a size known only at run time would be a library call per lane and slot.
inline void CopySlotValue(std::byte* to, const std::byte* from, uint32_t bytes) {
  switch (bytes) {
    case 4: std::memcpy(to, from, 4); return;
    case 8: std::memcpy(to, from, 8); return;
    case 12: std::memcpy(to, from, 12); return;
    case 16: std::memcpy(to, from, 16); return;
    default: std::memcpy(to, from, bytes); return;
  }
}

// One warp of independent invocations. Values are slot-major: slot s of lane l lies at
// (sum of slots[i].bytes * width for i < s) + l * slots[s].bytes from `inputs` (or `outputs`).
//
// A caller may instead move the values itself, straight between its own data and the lanes'
// invocation memory (graphics: a fragment batch's interpolated inputs and its color outputs,
// without a slot-major copy in between): `place_inputs`, when set, is called instead of copying
// `inputs`, with the warp's invocation memory (lane l's at memory + l * lane_bytes, each slot at
// its InvocationSlot::offset, zeroed) before the warp runs; `take_outputs`, when set, instead of
// copying to `outputs` after it ran to its end. Both get `context`.
using InvocationMemoryAccess = void (*)(void* context, std::byte* memory, size_t lane_bytes,
                                        uint32_t lanes);
struct WarpInvocations {
  LaneMask launched = 0;   // the lowest lanes of the warp
  LaneMask may_store = 0;  // launched lanes that are not helpers
  const std::byte* inputs = nullptr;
  std::byte* outputs = nullptr;
  LaneMask kept = 0;  // out: lanes that may still store at the end (not demoted, not killed)
  InvocationMemoryAccess place_inputs = nullptr;
  InvocationMemoryAccess take_outputs = nullptr;
  void* context = nullptr;
};

struct WarpLaunch : LaunchBase {  // kernel->warps_per_workgroup must be 1
  std::span<const InvocationSlot> inputs;
  std::span<const InvocationSlot> outputs;
  std::span<WarpInvocations> warps;
};

GridResult RunWarps(const WarpLaunch& launch);

// RunWarps for a caller that launches warp after warp of the same kernel and bindings on one
// thread (graphics: a tile's fragment batches). The warp's register file, arenas and root table
// are set up once, at the first run, instead of once per launch, which is most of what a launch
// of one small warp costs. Each Run is otherwise a launch of its own, as RunWarps makes it: its
// warps run in order on the calling thread, with their own instruction budget, counters and
// observer events. One session is used by one thread at a time.
class WarpSession {
 public:
  explicit WarpSession(const WarpLaunch& launch);  // launch.warps is not used
  ~WarpSession();
  WarpSession(const WarpSession&) = delete;
  WarpSession& operator=(const WarpSession&) = delete;
  GridResult Run(std::span<WarpInvocations> warps);

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace vksim::simt
