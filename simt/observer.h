// The observer seam: what the SIMT machine reports as it runs, for the trace tool, statistics
// and the consistency checker. Executors call these only when an observer is attached, behind
// one predictable branch, so an unobserved run pays nothing measurable.
#pragma once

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

struct WarpId {
  Dim3 workgroup;   // id of the workgroup
  uint32_t warp;    // index of the warp inside its workgroup
};

struct MemoryAccess {
  MemoryAccessKind kind;
  MemorySpace space;
  uint32_t bytes_per_lane;
  LaneMask lanes;                   // lanes that made the access
  LaneMask out_of_bounds;           // lanes whose access was outside their binding
  std::span<const uint64_t> offsets;  // per lane (indexed by lane), offset inside the binding
};

class Observer {
 public:
  virtual ~Observer() = default;
  // `instruction` is the executor's instruction index (Program-specific), `active` its lanes.
  virtual void OnInstruction(const WarpId& warp, uint32_t instruction, LaneMask active) = 0;
  virtual void OnMemoryAccess(const WarpId& warp, uint32_t instruction, const MemoryAccess& access) = 0;
  virtual void OnBarrier(const WarpId& warp, uint32_t instruction) = 0;
  // A branch split the active lanes; `taken` went one way, the rest of `active` another.
  virtual void OnDivergence(const WarpId& warp, uint32_t instruction, LaneMask active, LaneMask taken) = 0;
  // Lanes that had split came together again at `instruction`.
  virtual void OnReconvergence(const WarpId& warp, uint32_t instruction, LaneMask active) = 0;
};

}  // namespace vksim::simt
