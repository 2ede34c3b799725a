// The observer seam: what the SIMT machine reports as it runs, for the trace tool, statistics
// and the consistency checker. Executors call these only when an observer is attached, behind
// one predictable branch, so an unobserved run pays nothing measurable. Instruction indices
// and roots are the executor's (spirv_exec/introspection.h describes a SPIR-V Program's).
//
// The events one warp sees, in order: OnWarpResume, then per instruction OnInstruction, the
// instruction's own events (OnMemoryAccess, OnBarrier, OnDivergence, OnReconvergence at the
// instruction the lanes go to) and OnRegisters (for observers that want them), until
// OnWarpPause. A launch opens with OnLaunchBegin and closes with OnLaunchEnd, on the thread that
// called the launch, before and after every other event of it. Each workgroup (or independent
// warp) runs between OnWorkgroupBegin and OnWorkgroupEnd on one host thread, its events in
// order; different workgroups run at the same time on different threads, so an observer must
// accept calls from several threads at once.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "simt/dim3.h"
#include "simt/lane_mask.h"

namespace vksim::simt {

enum class MemoryAccessKind : uint8_t { kLoad, kStore, kAtomic };

// The machine's memory spaces, named for what they are; each executor maps its language's
// storage classes onto them (SPIR-V: StorageBuffer and PhysicalStorageBuffer -> global,
// Uniform -> constant, PushConstant -> parameter, Workgroup -> workgroup, Function, Private,
// Input and Output -> invocation; PTX: .global, .const, .param, .shared, .local).
enum class MemorySpace : uint8_t {
  kGlobal,      // device memory shared by every invocation (buffers, device addresses)
  kConstant,    // read-only device memory (uniform buffers)
  kParameter,   // the launch's small read-only parameter block (push constants)
  kWorkgroup,   // shared by one workgroup
  kInvocation,  // private to one invocation (function, private, input and output variables)
};

// One instruction a warp ran, as OnInstructions delivers it.
struct InstructionEvent {
  uint32_t instruction;  // the executor's instruction index
  LaneMask active;       // the lanes that ran it
};

// How many instruction events a warp gathers before OnInstructions is called.
inline constexpr uint32_t kInstructionBatch = 128;

struct WarpId {
  Dim3 workgroup;   // id of the workgroup (RunWarps: {warp index, 0, 0})
  uint32_t warp;    // index of the warp inside its workgroup
};

// The root a memory access went through when its lanes did not all use the same one.
inline constexpr uint32_t kMixedRoots = ~uint32_t{0};

struct MemoryAccess {
  MemoryAccessKind kind;
  MemorySpace space;                // of `root` (of the first lane's root when mixed)
  uint32_t bytes_per_lane;
  LaneMask lanes;                   // lanes that made the access
  LaneMask out_of_bounds;           // lanes whose access was outside their binding
  std::span<const uint64_t> offsets;  // per lane (indexed by lane), offset inside the root
  // The root every lane used (the executor's root index: a binding, a workgroup or invocation
  // variable, the parameter block; kernel.h's kPhysicalRoot for device addresses, whose offsets
  // are the addresses), or kMixedRoots.
  uint32_t root = 0;
  // Only for observers that ask (WantsMemoryValues): the bytes at each lane's address just after
  // the access, lane-major, bytes_per_lane per lane (a load's loaded value, a store's stored one,
  // an atomic's new memory value; where two lanes stored to one address, the winner's). Lanes
  // outside `valued` (inactive, out of bounds, image texels) are zero.
  std::span<const std::byte> values;
  LaneMask valued = 0;
};

// A launch: one dispatch of a grid (RunGrid) or one set of independent warps (RunWarps).
struct LaunchInfo {
  uint64_t id = 0;         // the caller's id for it (the ICD: the process's dispatch index)
  const char* label = "";  // what it is, e.g. "dispatch"
  Dim3 base_group{0, 0, 0};
  Dim3 group_count{1, 1, 1};  // RunWarps: {warps, 1, 1}
  Dim3 workgroup_size{1, 1, 1};
  uint32_t warp_width = 32;
  uint32_t warps_per_workgroup = 1;
};

// Why a warp stopped running (OnWarpPause).
enum class WarpPause : uint8_t {
  kBarrier,  // it waits at a workgroup barrier and resumes when every warp arrived
  kDone,     // every lane finished
  kFault,    // it faulted (the launch reports the fault)
};

class Observer {
 public:
  virtual ~Observer() = default;
  virtual void OnLaunchBegin(const LaunchInfo&) {}
  virtual void OnLaunchEnd(const LaunchInfo&) {}
  virtual void OnWorkgroupBegin(const Dim3& /*workgroup*/) {}
  virtual void OnWorkgroupEnd(const Dim3& /*workgroup*/) {}
  virtual void OnWarpResume(const WarpId&) {}
  virtual void OnWarpPause(const WarpId&, WarpPause) {}
  // `instruction` is the executor's instruction index, `active` the lanes about to run it.
  virtual void OnInstruction(const WarpId& warp, uint32_t instruction, LaneMask active) = 0;
  // Observers that need instruction events only in order among themselves, not interleaved
  // with the warp's other events (statistics: sums), may take them in batches: a virtual call
  // per instruction is most of what observing a short shader costs. A batch holds consecutive
  // instructions of one warp run, at most kInstructionBatch, and the last batch of a run
  // arrives before its OnWarpPause. Asked once per warp run; OnInstruction is then not called.
  virtual bool WantsInstructionBatches() const { return false; }
  virtual void OnInstructions(const WarpId& warp, std::span<const InstructionEvent> batch) {
    for (const InstructionEvent& e : batch) OnInstruction(warp, e.instruction, e.active);
  }
  // After `instruction` ran with `active` lanes: the warp's register file (kernel.h's layout),
  // for observers that show values. Asked once per warp run: WantsRegisters.
  virtual bool WantsRegisters() const { return false; }
  virtual void OnRegisters(const WarpId&, uint32_t /*instruction*/, LaneMask /*active*/,
                           const std::byte* /*registers*/) {}
  virtual void OnMemoryAccess(const WarpId& warp, uint32_t instruction, const MemoryAccess& access) = 0;
  // Whether OnMemoryAccess should carry the values (MemoryAccess::values); asked per access.
  virtual bool WantsMemoryValues() const { return false; }
  virtual void OnBarrier(const WarpId& warp, uint32_t instruction) = 0;
  // A branch or switch at `instruction` split the `active` lanes into `paths` (2 for a branch:
  // the lanes taking the true edge, then the rest; one per distinct target for a switch, in the
  // order of each group's lowest lane).
  virtual void OnDivergence(const WarpId& warp, uint32_t instruction, LaneMask active,
                            std::span<const LaneMask> paths) = 0;
  // Lanes that had split meet again at `instruction`, now `active` together. Only real meetings
  // count: a warp that goes on to run the other side of an if/else is not reconverging.
  virtual void OnReconvergence(const WarpId& warp, uint32_t instruction, LaneMask active) = 0;
};

}  // namespace vksim::simt
