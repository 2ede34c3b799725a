// A warp: plain mutable data stepped by the machine (registers, masks, pc, call stack, the
// lanes waiting at other blocks). The Kernel it runs is read through a const pointer.
//
// Lane masks (docs/architecture.md, "Control flow on a warp"):
//   launched  lanes that exist (the last warp of a workgroup may be partial)
//   active    lanes executing the current block
//   exited    lanes that returned from the entry point or were terminated
//   may_store lanes whose stores and atomics reach memory outside their own invocation
//             memory: launched lanes, less fragment helper lanes (never set), lanes demoted to
//             helpers (OpDemoteToHelperInvocation) and terminated lanes (OpKill). Every store
//             and atomic honours it through StoringLanes (SwiftShader's storesAndAtomicsMask);
//             a launch reads it back to learn which invocations' outputs count.
// Lanes that are neither active nor exited wait in `pending` at the block they go to next.
// A warp runs the waiting group whose block comes first in the block order the executor gave
// each edge (Edge::target_order; SPIR-V: the function's structured order, PTX: immediate
// post-dominator order), so lanes that split at a branch meet again at its merge block
// (reconvergence), and loops run until every lane has left them.
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

#include "simt/fault.h"
#include "simt/kernel.h"
#include "simt/lane_mask.h"
#include "simt/observer.h"
#include "simt/resources.h"

namespace vksim::simt {

struct TextureObject;  // simt/texture_unit.h

struct RootView {
  std::byte* base = nullptr;
  uint64_t size = 0;
  uint64_t lane_stride = 0;  // per-invocation roots: bytes between lanes
  bool writable = false;
  // A descriptor array (RootKind::kBindingArray): the views of its bound elements, indexed
  // by the pointer's element bits; elements never written are empty views (null descriptors).
  const RootView* elements = nullptr;
  uint64_t element_count = 0;
  // A texture/surface/sampler handle's root (PTX tex, suld, sust): what the handle names. Its
  // memory window is empty, so loads and stores through a handle reach nothing.
  const TextureObject* texture = nullptr;
};

struct PendingEntry {
  uint32_t order;
  uint32_t pc;
  LaneMask mask;
  bool joined = false;  // lanes of separate paths were merged here: running it reconverges them
};

struct Frame {
  uint32_t return_pc = 0;
  uint32_t pending_base = 0;  // pending entries below this belong to callers
  LaneMask returned = 0;      // lanes that have returned from this call
  uint32_t call = 0;          // CallSite index
};

enum class WarpState : uint8_t { kRunning, kAtBarrier, kDone, kFaulted };

struct Warp {
  const Kernel* program = nullptr;
  std::byte* regs = nullptr;
  std::byte* scratch = nullptr;
  const RootView* roots = nullptr;
  uint32_t root_count = 0;
  const DeviceAddressMap* addresses = nullptr;
  uint32_t width = 32;
  LaneMask launched = 0;
  uint32_t lanes = 0;  // launched lanes (always the lowest ones); memory is touched only by these
  LaneMask active = 0;
  LaneMask exited = 0;
  LaneMask may_store = 0;
  uint32_t pc = 0;
  WarpState state = WarpState::kRunning;
  std::vector<PendingEntry> pending;  // sorted by order, highest first: back() runs next
  std::vector<Frame> frames;
  uint32_t pending_base = 0;

  uint64_t instructions = 0;       // warp instructions issued (watchdog and statistics)
  uint64_t lane_instructions = 0;
  uint64_t instruction_limit = 0;  // the watchdog: past this the warp faults
  Observer* observer = nullptr;
  bool fault_on_out_of_bounds = false;  // MachineConfig::fault_on_out_of_bounds
  WarpId id{};
  Dim3 dispatch_groups{};  // NumWorkgroups
  Fault* fault = nullptr;  // where a fault is written (first one wins)

  template <typename T>
  T* Reg(uint32_t offset) {
    return reinterpret_cast<T*>(regs + offset);
  }
  bool AllActive() const { return active == launched; }
};

// Runs the warp until it finishes, reaches a workgroup barrier, or faults.
void RunWarp(Warp& warp);

// The view pointer `p` points into (the element's, for a descriptor array) and the offset in
// it, or null for device addresses and pointers to no root or to an element not bound.
inline const RootView* LaneRoot(const Warp& w, uint64_t p, uint64_t& offset) {
  const uint64_t root = p >> kRootShift;
  offset = p & kOffsetMask;
  if (root >= w.root_count) return nullptr;
  const RootView* view = &w.roots[root];
  if (view->elements != nullptr) {
    const uint64_t element = offset >> kElementShift;
    if (element >= view->element_count) return nullptr;
    offset &= kElementOffsetMask;
    return &view->elements[element];
  }
  return view;
}

// The host address lane `lane` reaches through pointer `p` for `bytes` bytes, or null when the
// access is outside its binding (or not writable, for stores): the one bounds rule every
// generic memory handler applies. (The static-root fast paths check whole warps instead.)
inline std::byte* LaneAddress(const Warp& w, uint64_t p, uint32_t lane, uint64_t bytes, bool write) {
  const uint64_t root = p >> kRootShift;
  if (root < w.root_count) {
    uint64_t offset = 0;
    const RootView* view = LaneRoot(w, p, offset);
    if (view == nullptr || offset + bytes > view->size || (write && !view->writable)) return nullptr;
    return view->base + lane * view->lane_stride + offset;
  }
  const uint64_t offset = p & kOffsetMask;
  if (root == kPhysicalRoot && w.addresses != nullptr && offset != kOutOfRangeOffset) {
    const BufferView view = w.addresses->Find(offset);
    const auto begin = reinterpret_cast<uint64_t>(view.data);
    if (view.data == nullptr || offset < begin || offset + bytes > begin + view.size) return nullptr;
    return view.data + (offset - begin);
  }
  return nullptr;
}

// The lanes of the active mask whose store (or atomic) through the per-lane pointers `ptr`
// takes effect: all active lanes unless some may not store; those still write their own
// invocation memory (a helper's local variables work as any lane's), never shared memory.
// The one rule for stores and atomics; handlers take their fast paths only when it returns
// every launched lane.
// The same rule for one lane and its pointer (executors that walk lanes one by one).
inline bool LaneMayStore(const Warp& w, uint64_t pointer, uint32_t lane) {
  if (LaneIsSet(w.may_store, lane)) return true;
  const uint64_t root = pointer >> kRootShift;
  return root < w.root_count && w.roots[root].lane_stride != 0;
}
inline LaneMask StoringLanes(const Warp& w, const uint64_t* ptr) {
  if (w.may_store == w.launched) return w.active;
  LaneMask lanes = w.active & w.may_store;
  ForEachLane(w.active & ~w.may_store, [&](uint32_t l) {
    if (LaneMayStore(w, ptr[l], l)) lanes |= LaneMask{1} << l;
  });
  return lanes;
}

// Tells the warp's observer (there must be one) of a memory access by `instruction` through the
// per-lane pointers `pointers` (observer.cpp): offsets, the root the lanes used and its space.
void ReportMemoryAccess(const Warp& w, const Instr& instruction, MemoryAccessKind kind, uint32_t bytes_per_lane,
                        LaneMask lanes, LaneMask out_of_bounds, const uint64_t* pointers);

// Bit l set where the bool (one byte, 0 or 1) of lane l is 1.
LaneMask Ballot(const uint8_t* bools, uint32_t width);

// Records a fault for the warp's current instruction and stops the warp.
bool RaiseFault(Warp& warp, const Instr& instr, FaultKind kind, uint32_t lane,
                std::string detail);

// ---- Elementwise helpers: loop over components x lanes once, here. ----
// With every lane active the loop runs over each component's lanes unmasked, so the compiler
// vectorizes it (the result may share its slot with an operand, so the compiler must check for
// overlap at run time: simt/ and spirv_exec/ are built with -fvect-cost-model=dynamic, without
// which GCC 12 at -O2 leaves such loops scalar). Otherwise every lane is still computed (these operations have no side
// effects and never trap) and only active lanes keep the result, through a per-lane select
// the compiler turns into masked vector stores; inactive lanes keep their values. Every
// handler must keep that rule: register slots shared by liveness (register_allocation.h) are
// exact per lane only because an inactive lane's registers never change.

// sel[l] = 1 for active lanes.
inline void ExpandMask(LaneMask mask, uint32_t width, uint8_t* __restrict sel) {
  for (uint32_t l = 0; l < width; ++l) sel[l] = static_cast<uint8_t>((mask >> l) & 1u);
}

// `fresh` where sel is 1, else `old`: written as bit operations on the value's bits, which the
// compiler vectorizes reliably (a conditional assignment it often leaves scalar).
template <typename T>
inline T Blend(uint8_t sel, T fresh, T old) {
  using Bits = std::conditional_t<sizeof(T) == 1, uint8_t,
               std::conditional_t<sizeof(T) == 2, uint16_t, std::conditional_t<sizeof(T) == 4, uint32_t, uint64_t>>>;
  const Bits m = static_cast<Bits>(Bits{0} - static_cast<Bits>(sel));
  return std::bit_cast<T>(static_cast<Bits>((std::bit_cast<Bits>(fresh) & m) | (std::bit_cast<Bits>(old) & static_cast<Bits>(~m))));
}

// kWidth: the warp width when known at compile time (handlers are instantiated for the
// default 32 lanes too, so their loops have fixed trip counts), 0 for any width.
template <typename R, typename A, uint32_t kWidth = 0, typename F>
inline void ApplyUnary(Warp& w, const Instr& in, F f) {
  R* __restrict r = w.Reg<R>(in.r);
  const A* __restrict a = w.Reg<A>(in.a);
  const uint32_t width = kWidth != 0 ? kWidth : w.width;
  if (w.AllActive()) {
    for (uint32_t c = 0; c < in.n; ++c) {
      R* __restrict rc = r + c * width;
      const A* __restrict ac = a + c * width;
      for (uint32_t l = 0; l < width; ++l) rc[l] = f(ac[l]);
    }
    return;
  }
  uint8_t sel[kMaxWarpWidth];
  ExpandMask(w.active, width, sel);
  for (uint32_t c = 0; c < in.n; ++c) {
    R* __restrict rc = r + c * width;
    const A* __restrict ac = a + c * width;
    R fresh[kMaxWarpWidth];
    for (uint32_t l = 0; l < width; ++l) fresh[l] = f(ac[l]);
    for (uint32_t l = 0; l < width; ++l) rc[l] = Blend<R>(sel[l], fresh[l], rc[l]);
  }
}

template <typename R, typename A, typename B, uint32_t kWidth = 0, typename F>
inline void ApplyBinary(Warp& w, const Instr& in, F f) {
  R* __restrict r = w.Reg<R>(in.r);
  const A* __restrict a = w.Reg<A>(in.a);
  const B* __restrict b = w.Reg<B>(in.b);
  const uint32_t width = kWidth != 0 ? kWidth : w.width;
  if (w.AllActive()) {
    for (uint32_t c = 0; c < in.n; ++c) {
      R* __restrict rc = r + c * width;
      const A* __restrict ac = a + c * width;
      const B* __restrict bc = b + c * width;
      for (uint32_t l = 0; l < width; ++l) rc[l] = f(ac[l], bc[l]);
    }
    return;
  }
  uint8_t sel[kMaxWarpWidth];
  ExpandMask(w.active, width, sel);
  for (uint32_t c = 0; c < in.n; ++c) {
    R* __restrict rc = r + c * width;
    const A* __restrict ac = a + c * width;
    const B* __restrict bc = b + c * width;
    R fresh[kMaxWarpWidth];
    for (uint32_t l = 0; l < width; ++l) fresh[l] = f(ac[l], bc[l]);
    for (uint32_t l = 0; l < width; ++l) rc[l] = Blend<R>(sel[l], fresh[l], rc[l]);
  }
}

template <typename R, typename A, typename B, typename C, uint32_t kWidth = 0, typename F>
inline void ApplyTernary(Warp& w, const Instr& in, F f) {
  R* __restrict r = w.Reg<R>(in.r);
  const A* __restrict a = w.Reg<A>(in.a);
  const B* __restrict b = w.Reg<B>(in.b);
  const C* __restrict c3 = w.Reg<C>(in.c);
  const uint32_t width = kWidth != 0 ? kWidth : w.width;
  if (w.AllActive()) {
    for (uint32_t c = 0; c < in.n; ++c) {
      R* __restrict rc = r + c * width;
      const A* __restrict ac = a + c * width;
      const B* __restrict bc = b + c * width;
      const C* __restrict cc = c3 + c * width;
      for (uint32_t l = 0; l < width; ++l) rc[l] = f(ac[l], bc[l], cc[l]);
    }
    return;
  }
  uint8_t sel[kMaxWarpWidth];
  ExpandMask(w.active, width, sel);
  for (uint32_t c = 0; c < in.n; ++c) {
    R* __restrict rc = r + c * width;
    const A* __restrict ac = a + c * width;
    const B* __restrict bc = b + c * width;
    const C* __restrict cc = c3 + c * width;
    R fresh[kMaxWarpWidth];
    for (uint32_t l = 0; l < width; ++l) fresh[l] = f(ac[l], bc[l], cc[l]);
    for (uint32_t l = 0; l < width; ++l) rc[l] = Blend<R>(sel[l], fresh[l], rc[l]);
  }
}

// Copies a value of `layout` between register offsets, for the lanes of `mask`.
void CopyValue(Warp& w, uint32_t dst, uint32_t src, const RegLayout& layout, LaneMask mask);

}  // namespace vksim::simt
