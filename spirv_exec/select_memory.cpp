// Memory instructions: variables, access chains, loads, stores, OpCopyMemory,
// OpArrayLength and the pointer comparisons of variable pointers (OpPtrEqual, OpPtrNotEqual,
// OpPtrDiff). Every access is checked against its root's bounds; out of bounds, loads
// give zero and stores are dropped (robustBufferAccess2 rules), and the observer hears of it.
#include <algorithm>
#include <cstring>

#include <spirv/unified1/spirv.hpp11>

#include "simt/superinstruction.h"
#include "spirv_exec/builtins.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/type_dispatch.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

inline uint64_t ReadIndex(const Warp& w, const AccessStep& step, uint32_t lane, bool& bad) {
  const std::byte* p = w.regs + step.index_reg + size_t{lane} * step.index_bytes;
  int64_t v = 0;
  switch (step.index_bytes) {
    case 1: { uint8_t x; std::memcpy(&x, p, 1); v = step.index_signed ? static_cast<int8_t>(x) : x; break; }
    case 2: { uint16_t x; std::memcpy(&x, p, 2); v = step.index_signed ? static_cast<int16_t>(x) : x; break; }
    case 4: { uint32_t x; std::memcpy(&x, p, 4); v = step.index_signed ? static_cast<int32_t>(x) : static_cast<int64_t>(x); break; }
    default: { std::memcpy(&v, p, 8); if (!step.index_signed && v < 0) bad = true; break; }
  }
  // Negative indices leave the object, except the element operand of OpPtrAccessChain, which
  // may step back within the array the base points into (the final offset is checked).
  if ((v < 0 && !step.may_be_negative) || v > (int64_t{1} << 40) || v < -(int64_t{1} << 40)) bad = true;
  return static_cast<uint64_t>(v);  // negative: wraps, and the sum wraps back
}

inline uint64_t Advance(const Warp& w, const AccessChain& ac, uint64_t pointer, uint32_t lane) {
  const uint64_t root_bits = pointer & ~kOffsetMask;
  uint64_t from = pointer & kOffsetMask;
  if (from == kOutOfRangeOffset) return pointer;
  bool bad = false;
  if (ac.selects_element) {
    // The element goes into the offset's element bits; the count is checked at the access,
    // against what the dispatch has bound (runtime-sized and variable-count arrays).
    const uint64_t index = ReadIndex(w, ac.element_step, lane, bad);
    if (bad || index >= kMaxDescriptorArrayElements) return root_bits | kOutOfRangeOffset;
    from |= index << kElementShift;
  }
  uint64_t offset = from + ac.constant_offset;
  for (const AccessStep& step : ac.steps) offset += ReadIndex(w, step, lane, bad) * step.stride;
  if (bad || LeavesItsRoot(pointer, from, offset)) offset = kOutOfRangeOffset;
  return root_bits | offset;
}

bool AccessChainHandler(const Instr& in, Warp& w) {
  const AccessChain& ac = ProgramOf(w).access_chains[in.aux];
  const uint64_t* base = w.Reg<uint64_t>(in.a);
  uint64_t* r = w.Reg<uint64_t>(in.r);
  if (w.AllActive() && ac.steps.size() == 1 && !ac.selects_element) {
    // The common case (buffer[index]): one loop the compiler can keep tight.
    const AccessStep& step = ac.steps[0];
    for (uint32_t l = 0; l < w.width; ++l) r[l] = Advance(w, ac, base[l], l);
    (void)step;
    return true;
  }
  simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = Advance(w, ac, base[l], l); });
  return true;
}

// The common chain `buffer.member[index]`: one 32-bit index, a small stride, a constant
// offset. b: index register, c: stride (< 2^16), n: constant offset (< 2^32).
template <bool kSigned>
bool AccessChainOneIndexHandler(const Instr& in, Warp& w) {
  const uint64_t* __restrict base = w.Reg<uint64_t>(in.a);
  const uint32_t* __restrict index = w.Reg<uint32_t>(in.b);
  uint64_t* __restrict r = w.Reg<uint64_t>(in.r);
  const uint64_t stride = in.c, add = in.n;
  auto one = [&](uint32_t l) {
    const uint64_t p = base[l];
    const uint64_t offset = p & kOffsetMask;
    const uint64_t i = kSigned ? static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(index[l]))) : index[l];
    uint64_t o = offset + add + i * stride;  // cannot overflow 64 bits: offset < 2^48, i * stride < 2^48
    if (offset == kOutOfRangeOffset || LeavesItsRoot(p, offset, o)) o = kOutOfRangeOffset;
    r[l] = (p & ~kOffsetMask) | o;
  };
  if (w.AllActive()) {
    const uint32_t width = w.width;
    for (uint32_t l = 0; l < width; ++l) one(l);
  } else {
    simt::ForEachLane(w.active, one);
  }
  return true;
}

// Chains of two or three 32-bit indices with small strides (2-D shared arrays, arrays of
// structs of arrays): aux: AccessChain. Sums cannot overflow: each product is below 2^48.
template <uint32_t kSteps>
bool AccessChainFewIndicesHandler(const Instr& in, Warp& w) {
  const AccessChain& ac = ProgramOf(w).access_chains[in.aux];
  const uint64_t* __restrict base = w.Reg<uint64_t>(in.a);
  uint64_t* __restrict r = w.Reg<uint64_t>(in.r);
  const uint32_t* index[kSteps];
  uint64_t stride[kSteps];
  bool is_signed[kSteps];
  for (uint32_t s = 0; s < kSteps; ++s) {
    index[s] = w.Reg<uint32_t>(ac.steps[s].index_reg);
    stride[s] = ac.steps[s].stride;
    is_signed[s] = ac.steps[s].index_signed;
  }
  const uint64_t add = ac.constant_offset;
  auto one = [&](uint32_t l) {
    const uint64_t p = base[l];
    const uint64_t offset = p & kOffsetMask;
    uint64_t o = offset + add;
    for (uint32_t s = 0; s < kSteps; ++s) {
      const uint64_t i = is_signed[s] ? static_cast<uint64_t>(static_cast<int64_t>(static_cast<int32_t>(index[s][l]))) : index[s][l];
      o += i * stride[s];
    }
    if (offset == kOutOfRangeOffset || LeavesItsRoot(p, offset, o)) o = kOutOfRangeOffset;
    r[l] = (p & ~kOffsetMask) | o;
  };
  if (w.AllActive()) {
    const uint32_t width = w.width;
    for (uint32_t l = 0; l < width; ++l) one(l);
  } else {
    simt::ForEachLane(w.active, one);
  }
  return true;
}

// Constant-only chains: a fixed offset added to every lane's pointer.
bool AccessChainConstantHandler(const Instr& in, Warp& w) {
  const uint64_t* base = w.Reg<uint64_t>(in.a);
  uint64_t* r = w.Reg<uint64_t>(in.r);
  const uint64_t add = uint64_t{in.b} | (uint64_t{in.c} << 32);
  // `add` may be a negative offset wrapped to 64 bits (OpPtrAccessChain stepping back): the sum
  // is taken on the offset alone, so it can never borrow from the root.
  auto one = [&](uint32_t l) {
    const uint64_t p = base[l];
    const uint64_t off = p & kOffsetMask;
    const uint64_t o = off + add;
    r[l] = off == kOutOfRangeOffset ? p : (p & ~kOffsetMask) | (LeavesItsRoot(p, off, o) ? kOutOfRangeOffset : o);
  };
  if (w.AllActive()) {
    for (uint32_t l = 0; l < w.width; ++l) one(l);
  } else {
    simt::ForEachLane(w.active, one);
  }
  return true;
}

void ReportAccess(Warp& w, const Instr& in, simt::MemoryAccessKind kind, uint32_t bytes, LaneMask oob,
                  LaneMask lanes) {
  simt::ReportMemoryAccess(w, in, kind, bytes, lanes, oob, w.Reg<uint64_t>(in.a));
}

// VKSIM_ROBUST_ACCESS=fault: the first out-of-bounds access loses the device with a report
// naming the instruction, the lane and its offset (by default it is contained silently).
bool OutOfBoundsFault(Warp& w, const Instr& in, LaneMask oob) {
  const auto lane = static_cast<uint32_t>(std::countr_zero(oob));
  const uint64_t p = w.Reg<uint64_t>(in.a)[lane];
  return RaiseFault(w, in, simt::FaultKind::kOutOfBoundsAccess, lane,
                    "lane " + std::to_string(lane) + " accessed offset " + std::to_string(p & kOffsetMask) +
                        " of memory root " + std::to_string(p >> kRootShift) + ", outside its binding");
}

// r: destination register, a: pointer register, aux: MemLayout.
bool LoadHandler(const Instr& in, Warp& w) {
  const MemLayout& layout = ProgramOf(w).mem_layouts[in.aux];
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  const uint32_t width = w.width;
  LaneMask oob = 0;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const std::byte* src = LaneAddress(w, ptr[l], l, layout.extent, false);
    if (src == nullptr) {
      oob |= LaneMask{1} << l;
      for (const MemLeaf& leaf : layout.leaves) std::memset(w.regs + in.r + leaf.reg_prefix * width + l * leaf.size, 0, leaf.size);
      return;
    }
    for (const MemLeaf& leaf : layout.leaves) {
      std::memcpy(w.regs + in.r + leaf.reg_prefix * width + l * leaf.size, src + leaf.mem_offset, leaf.size);
    }
  });
  if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kLoad, layout.extent, oob, w.active);
  return oob == 0 || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, in, oob);
}

// A scalar of sizeof(T) bytes: the load of almost every buffer element.
template <typename T>
bool LoadScalarHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  T* dst = w.Reg<T>(in.r);
  LaneMask oob = 0;
  auto one = [&](uint32_t l) {
    const std::byte* src = LaneAddress(w, ptr[l], l, sizeof(T), false);
    if (src == nullptr) {
      oob |= LaneMask{1} << l;
      dst[l] = T{};
      return;
    }
    std::memcpy(&dst[l], src, sizeof(T));
  };
  if (w.AllActive()) {
    for (uint32_t l = 0; l < w.lanes; ++l) one(l);
  } else {
    simt::ForEachLane(w.active, one);
  }
  if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kLoad, sizeof(T), oob, w.active);
  return oob == 0 || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, in, oob);
}

// Scalar loads through a pointer whose root is known at decode (c: root): one bounds check
// for the whole warp when every lane is active and inside.
// Whether lane l's offset is lane 0's plus l elements: a coalesced access, done as one copy.
template <typename T>
bool IsContiguous(const uint64_t* __restrict ptr, uint32_t lanes) {
  const uint64_t first = ptr[0] & kOffsetMask;
  uint64_t mismatch = 0;
  for (uint32_t l = 0; l < lanes; ++l) mismatch |= (ptr[l] & kOffsetMask) ^ (first + uint64_t{l} * sizeof(T));
  return mismatch == 0;
}

// The gather and scatter loops below keep every pointer in a __restrict local so the
// compiler can turn them into vector gathers/scatters (AVX-512) instead of lane-by-lane code.
template <typename T>
bool LoadScalarStaticHandler(const Instr& in, Warp& w) {
  const uint64_t* __restrict ptr = w.Reg<uint64_t>(in.a);
  T* __restrict dst = w.Reg<T>(in.r);
  const RootView root = w.roots[in.c];
  const uint32_t lanes = w.lanes;
  // The fast paths below are taken observed too (every lane is then known in bounds), so that
  // attaching a tool does not send every access down the per-lane path.
  auto observed = [&] {
    if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kLoad, sizeof(T), 0, w.active);
    return true;
  };
  if (w.AllActive()) {
    // Coalesced: lane l reads element l of one contiguous run (buffer[base + lane]).
    if (root.lane_stride == 0 && IsContiguous<T>(ptr, lanes)) {
      const uint64_t first = ptr[0] & kOffsetMask;
      if (first + uint64_t{lanes} * sizeof(T) <= root.size) {
        std::memcpy(dst, root.base + first, size_t{lanes} * sizeof(T));
        return observed();
      }
    }
    uint64_t highest = 0;
    for (uint32_t l = 0; l < lanes; ++l) highest = std::max(highest, ptr[l] & kOffsetMask);
    if (highest + sizeof(T) <= root.size) {
      const std::byte* __restrict base = root.base;
      if (root.lane_stride == 0) {
        for (uint32_t l = 0; l < lanes; ++l) dst[l] = *reinterpret_cast<const T*>(base + (ptr[l] & kOffsetMask));
      } else {
        const uint64_t stride = root.lane_stride;
        for (uint32_t l = 0; l < lanes; ++l) dst[l] = *reinterpret_cast<const T*>(base + l * stride + (ptr[l] & kOffsetMask));
      }
      return observed();
    }
  }
  return LoadScalarHandler<T>(in, w);
}

template <typename T>
bool StoreScalarHandler(const Instr& in, Warp& w);

template <typename T>
bool StoreScalarStaticHandler(const Instr& in, Warp& w) {
  const uint64_t* __restrict ptr = w.Reg<uint64_t>(in.a);
  const T* __restrict src = w.Reg<T>(in.b);
  const RootView root = w.roots[in.c];
  const uint32_t lanes = w.lanes;
  // Every active lane stores: none is barred (helpers), or the root is invocation memory.
  const bool all_store = w.may_store == w.launched || root.lane_stride != 0;
  auto observed = [&] {
    if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kStore, sizeof(T), 0, w.active);
    return true;
  };
  if (w.AllActive() && all_store && root.writable) {
    if (root.lane_stride == 0 && IsContiguous<T>(ptr, lanes)) {
      const uint64_t first = ptr[0] & kOffsetMask;
      if (first + uint64_t{lanes} * sizeof(T) <= root.size) {
        std::memcpy(root.base + first, src, size_t{lanes} * sizeof(T));
        return observed();
      }
    }
    uint64_t highest = 0;
    for (uint32_t l = 0; l < lanes; ++l) highest = std::max(highest, ptr[l] & kOffsetMask);
    if (highest + sizeof(T) <= root.size) {
      std::byte* __restrict base = root.base;
      // Lanes store in lane order: when two lanes hit the same address the higher lane wins,
      // as the scatter instructions of vector hardware do.
      if (root.lane_stride == 0) {
        for (uint32_t l = 0; l < lanes; ++l) *reinterpret_cast<T*>(base + (ptr[l] & kOffsetMask)) = src[l];
      } else {
        const uint64_t stride = root.lane_stride;
        for (uint32_t l = 0; l < lanes; ++l) *reinterpret_cast<T*>(base + l * stride + (ptr[l] & kOffsetMask)) = src[l];
      }
      return observed();
    }
  }
  return StoreScalarHandler<T>(in, w);
}

// a: pointer register, b: value register, aux: MemLayout.
bool StoreHandler(const Instr& in, Warp& w) {
  const MemLayout& layout = ProgramOf(w).mem_layouts[in.aux];
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  const uint32_t width = w.width;
  const LaneMask storing = simt::StoringLanes(w, ptr);
  LaneMask oob = 0;
  simt::ForEachLane(storing, [&](uint32_t l) {
    std::byte* dst = LaneAddress(w, ptr[l], l, layout.extent, true);
    if (dst == nullptr) {
      oob |= LaneMask{1} << l;
      return;
    }
    for (const MemLeaf& leaf : layout.leaves) {
      std::memcpy(dst + leaf.mem_offset, w.regs + in.b + leaf.reg_prefix * width + l * leaf.size, leaf.size);
    }
  });
  if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kStore, layout.extent, oob, storing);
  return oob == 0 || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, in, oob);
}

template <typename T>
bool StoreScalarHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  const T* src = w.Reg<T>(in.b);
  const LaneMask storing = simt::StoringLanes(w, ptr);
  LaneMask oob = 0;
  auto one = [&](uint32_t l) {
    std::byte* dst = LaneAddress(w, ptr[l], l, sizeof(T), true);
    if (dst == nullptr) {
      oob |= LaneMask{1} << l;
      return;
    }
    std::memcpy(dst, &src[l], sizeof(T));
  };
  if (storing == w.launched) {
    for (uint32_t l = 0; l < w.lanes; ++l) one(l);
  } else {
    simt::ForEachLane(storing, one);
  }
  if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kStore, sizeof(T), oob, storing);
  return oob == 0 || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, in, oob);
}

// r: uint32 result, a: struct pointer, b: offset of the runtime array, c: its stride,
// aux: the static root (0: read each lane's root from its pointer).
bool ArrayLengthHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  uint32_t* r = w.Reg<uint32_t>(in.r);
  auto length = [&](uint64_t size) {
    return size > in.b ? static_cast<uint32_t>(std::min<uint64_t>((size - in.b) / in.c, 0xffffffffu)) : 0u;
  };
  if (in.aux != 0) {  // the same binding for every lane: one value, written to the active lanes
    const uint32_t value = length(w.roots[in.aux].size);
    simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = value; });
    return true;
  }
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint64_t offset = 0;
    const RootView* view = LaneRoot(w, ptr[l], offset);
    r[l] = view != nullptr ? length(view->size) : 0u;
  });
  return true;
}

// Loads of builtin inputs compute the values. Only active lanes are written, as by every
// handler: an inactive lane's register slot may hold another value it still needs
// (simt/register_allocation.h). aux: simt::Builtin, b: first component, n: components.
bool BuiltinLoadHandler(const Instr& in, Warp& w) {
  const Program& p = ProgramOf(w);
  const simt::BuiltinContext ctx{p.info.workgroup_size, w.id.workgroup, w.dispatch_groups, w.id.warp,
                           p.warps_per_workgroup, w.width};
  const auto builtin = static_cast<simt::Builtin>(in.aux);
  const uint32_t width = w.width;
  const bool all = w.AllActive();
  uint8_t sel[simt::kMaxWarpWidth];
  if (!all) ExpandMask(w.active, width, sel);
  uint32_t* r = w.Reg<uint32_t>(in.r);
  for (uint32_t k = 0; k < in.n; ++k) {
    const uint32_t c = in.b + k;
    uint32_t fresh[simt::kMaxWarpWidth];
    uint32_t* out = all ? r + k * width : fresh;
    const bool linear_x = c == 0 && ctx.workgroup_size.y == 1 && ctx.workgroup_size.z == 1;
    if (simt::BuiltinIsWarpUniform(builtin)) {
      // Workgroup ids, counts and subgroup sizes: one value for the whole warp.
      const uint32_t value = simt::BuiltinValue(builtin, c, ctx, 0);
      for (uint32_t l = 0; l < width; ++l) out[l] = value;
    } else if (builtin == simt::Builtin::kLocalInvocationIndex || builtin == simt::Builtin::kSubgroupLocalInvocationId ||
               (linear_x && (builtin == simt::Builtin::kGlobalInvocationId || builtin == simt::Builtin::kLocalInvocationId))) {
      // Consecutive values over the lanes (invocation indices, and x ids of 1-D workgroups): a
      // loop the compiler vectorizes.
      const uint32_t base = simt::BuiltinValue(builtin, 0, ctx, 0);
      for (uint32_t l = 0; l < width; ++l) out[l] = base + l;
    } else {
      for (uint32_t l = 0; l < width; ++l) out[l] = simt::BuiltinValue(builtin, c, ctx, l);
    }
    if (!all) {
      uint32_t* __restrict dst = r + k * width;
      for (uint32_t l = 0; l < width; ++l) dst[l] = Blend<uint32_t>(sel[l], fresh[l], dst[l]);
    }
  }
  return true;
}

// A load every lane makes from the same address (uniform pointer, c: its root): one bounds
// check and one read, then the value is given to each active lane.
bool LoadUniformHandler(const Instr& in, Warp& w) {
  const MemLayout& layout = ProgramOf(w).mem_layouts[in.aux];
  const RootView& root = w.roots[in.c];
  const uint32_t first = static_cast<uint32_t>(std::countr_zero(w.active));
  const uint64_t offset = w.Reg<uint64_t>(in.a)[first] & kOffsetMask;
  const bool inside = offset + layout.extent <= root.size;
  const uint32_t width = w.width;
  uint8_t sel[simt::kMaxWarpWidth];
  ExpandMask(w.active, width, sel);
  for (const MemLeaf& leaf : layout.leaves) {
    uint64_t value = 0;
    if (inside) std::memcpy(&value, root.base + offset + leaf.mem_offset, leaf.size);
    std::byte* dst = w.regs + in.r + leaf.reg_prefix * width;
    switch (leaf.size) {
      case 4: {
        uint32_t* __restrict d = reinterpret_cast<uint32_t*>(dst);
        const auto v = static_cast<uint32_t>(value);
        for (uint32_t l = 0; l < width; ++l) d[l] = sel[l] ? v : d[l];
        break;
      }
      case 8: {
        uint64_t* __restrict d = reinterpret_cast<uint64_t*>(dst);
        for (uint32_t l = 0; l < width; ++l) d[l] = sel[l] ? value : d[l];
        break;
      }
      default:
        simt::ForEachLane(w.active, [&](uint32_t l) { std::memcpy(dst + l * leaf.size, &value, leaf.size); });
        break;
    }
  }
  if (w.observer != nullptr) ReportAccess(w, in, simt::MemoryAccessKind::kLoad, layout.extent, inside ? 0 : w.active, w.active);
  return inside || !w.fault_on_out_of_bounds || OutOfBoundsFault(w, in, w.active);
}

// ---- Pointer comparison and difference (variable pointers) ----
// Two pointers are equal when root and offset are: the same variable (or binding element) at
// the same byte. r: bool, a/b: the pointers.
template <bool kEqual>
bool PointerCompareHandler(const Instr& in, Warp& w) {
  ApplyBinary<uint8_t, uint64_t, uint64_t>(w, in, [](uint64_t a, uint64_t b) { return static_cast<uint8_t>((a == b) == kEqual); });
  return true;
}

// OpPtrDiff: (a - b) in elements of c bytes, as a signed integer of the result's width. The
// operands must point into the same array (else the result is undefined): only offsets count.
template <typename R>
bool PointerDiffHandler(const Instr& in, Warp& w) {
  const auto stride = static_cast<int64_t>(in.c);
  ApplyBinary<R, uint64_t, uint64_t>(w, in, [stride](uint64_t a, uint64_t b) {
    const int64_t bytes = static_cast<int64_t>(a & kOffsetMask) - static_cast<int64_t>(b & kOffsetMask);
    return static_cast<R>(bytes / stride);
  });
  return true;
}

// ---- Buffer device addresses ----
// A raw 64-bit device address becomes a pointer with the physical root (and back).
inline uint64_t TagPhysical(uint64_t address) {
  return (kPhysicalRoot << kRootShift) | (address >= kOutOfRangeOffset ? kOutOfRangeOffset : address);
}
// r <- tagged a (uint64 addresses, or uvec2 halves when n == 2).
bool TagPhysicalHandler(const Instr& in, Warp& w) {
  uint64_t* r = w.Reg<uint64_t>(in.r);
  const uint32_t width = w.width;
  if (in.n == 2) {
    const uint32_t* a = w.Reg<uint32_t>(in.a);
    simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = TagPhysical(a[l] | (uint64_t{a[width + l]} << 32)); });
  } else {
    const uint64_t* a = w.Reg<uint64_t>(in.a);
    simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = TagPhysical(a[l]); });
  }
  return true;
}
// r <- the address of pointer a (0 for pointers that are not device addresses).
bool UntagPhysicalHandler(const Instr& in, Warp& w) {
  const uint64_t* a = w.Reg<uint64_t>(in.a);
  const uint32_t width = w.width;
  auto address = [](uint64_t p) {
    const uint64_t offset = p & kOffsetMask;
    return (p >> kRootShift) == kPhysicalRoot && offset != kOutOfRangeOffset ? offset : 0;
  };
  if (in.n == 2) {
    uint32_t* r = w.Reg<uint32_t>(in.r);
    simt::ForEachLane(w.active, [&](uint32_t l) {
      const uint64_t v = address(a[l]);
      r[l] = static_cast<uint32_t>(v);
      r[width + l] = static_cast<uint32_t>(v >> 32);
    });
  } else {
    uint64_t* r = w.Reg<uint64_t>(in.r);
    simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = address(a[l]); });
  }
  return true;
}

template <typename T> struct LoadScalarOf { static constexpr Handler value = LoadScalarHandler<T>; };
template <typename T> struct LoadScalarStaticOf { static constexpr Handler value = LoadScalarStaticHandler<T>; };
template <typename T> struct StoreScalarOf { static constexpr Handler value = StoreScalarHandler<T>; };
template <typename T> struct StoreScalarStaticOf { static constexpr Handler value = StoreScalarStaticHandler<T>; };

// One scalar at the pointer itself gets a handler for its size (with a warp-wide bounds check
// when the root is known at decode); anything else the general leaf-by-leaf one.
template <template <typename> class Static, template <typename> class Dynamic>
Handler PickAccess(const MemLayout& layout, bool static_root, Handler general) {
  if (layout.leaves.size() != 1 || layout.leaves[0].mem_offset != 0) return general;
  const Handler scalar = static_root ? ByLeafSize<Static>(layout.leaves[0].size) : ByLeafSize<Dynamic>(layout.leaves[0].size);
  return scalar != nullptr ? scalar : general;
}

Handler SelectLoad(const MemLayout& layout, bool static_root) {
  return PickAccess<LoadScalarStaticOf, LoadScalarOf>(layout, static_root, LoadHandler);
}

Handler SelectStore(const MemLayout& layout, bool static_root) {
  return PickAccess<StoreScalarStaticOf, StoreScalarOf>(layout, static_root, StoreHandler);
}

// An element's address and its 4-byte load or store right after it (`buffer[i]`), and a uniform
// push-constant or uniform-buffer member: its address, then its load.
template <bool kSigned, typename T>
void AddElementAccess(std::vector<FusedPair>& pairs) {
  constexpr Handler chain = AccessChainOneIndexHandler<kSigned>;
  pairs.push_back({chain, LoadScalarStaticHandler<T>, simt::Fused<chain, LoadScalarStaticHandler<T>>, 0});
  pairs.push_back({chain, StoreScalarStaticHandler<T>, simt::Fused<chain, StoreScalarStaticHandler<T>>, 0});
}

}  // namespace

const std::vector<FusedPair>& MemorySuperinstructions() {
  static const std::vector<FusedPair> pairs = [] {
    std::vector<FusedPair> v;
    AddElementAccess<false, uint32_t>(v);
    AddElementAccess<true, uint32_t>(v);
    v.push_back({AccessChainConstantHandler, LoadUniformHandler, simt::Fused<AccessChainConstantHandler, LoadUniformHandler>, 0});
    return v;
  }();
  return pairs;
}

namespace {

bool IsPhysicalPointer(const TypeTable& types, uint32_t type) {
  const Type& t = types.Get(type);
  return t.cls == TypeClass::kPointer && t.storage == static_cast<uint32_t>(spv::StorageClass::PhysicalStorageBuffer);
}

bool ContainsPhysicalPointer(const TypeTable& types, uint32_t type) {
  const Type& t = types.Get(type);
  switch (t.cls) {
    case TypeClass::kPointer: return t.storage == static_cast<uint32_t>(spv::StorageClass::PhysicalStorageBuffer);
    case TypeClass::kArray: case TypeClass::kRuntimeArray: return ContainsPhysicalPointer(types, t.element);
    case TypeClass::kStruct:
      for (uint32_t m : t.members) {
        if (ContainsPhysicalPointer(types, m)) return true;
      }
      return false;
    default: return false;
  }
}

PointerInfo PhysicalPointerInfo(const ProgramBuilder& b, uint32_t pointer_type) {
  PointerInfo info;
  info.pointee = b.types().Get(pointer_type).element;
  info.storage = static_cast<uint32_t>(spv::StorageClass::PhysicalStorageBuffer);
  info.space = simt::MemorySpace::kGlobal;
  info.root = 0;  // per lane: checked against the device address map
  return info;
}

bool EmitAccessChain(ProgramBuilder& b, const Inst& inst, bool ptr_chain) {
  const TypeTable& types = b.types();
  const uint32_t result = inst.word(2), base_id = inst.word(3);
  const PointerInfo* base = b.Pointer(base_id);
  if (base == nullptr) return b.Fail(inst, "access chain on a pointer vksim cannot trace to a variable");
  PointerInfo info = *base;
  AccessChain ac;
  uint32_t type = base->pointee;
  LayoutContext ctx = base->ctx;
  uint32_t first_index = 4;
  auto add_step = [&](uint32_t index_id, uint64_t stride) -> bool {
    uint64_t value = 0;
    if (b.ConstantValue(index_id, value)) {
      ac.constant_offset += value * stride;
      return true;
    }
    const Type& it = types.Get(b.ValueType(index_id));
    if (it.cls != TypeClass::kInt) return b.Fail(inst, "access chain index is not an integer");
    ac.steps.push_back(AccessStep{b.Reg(index_id), it.width / 8, it.is_signed, stride});
    return true;
  };
  if (ptr_chain) {
    // The element operand steps over whole pointees: by the pointer type's ArrayStride where
    // memory is laid out explicitly, else (Workgroup, Function, Private without explicit layout)
    // by the pointee's natural size, as an array of it would place its elements.
    uint64_t stride = types.Get(b.ValueType(base_id)).array_stride;
    const auto storage = static_cast<spv::StorageClass>(base->storage);
    if (stride == 0 && (storage == spv::StorageClass::Workgroup || storage == spv::StorageClass::Function ||
                        storage == spv::StorageClass::Private)) {
      const uint64_t align = types.MemAlign(base->pointee);
      stride = (types.MemSize(base->pointee, base->ctx) + align - 1) / align * align;
    }
    uint64_t element = 0;
    if (stride == 0 && !(b.ConstantValue(inst.word(4), element) && element == 0)) {
      return b.Fail(inst, "OpPtrAccessChain on a pointer without ArrayStride");
    }
    if (!add_step(inst.word(4), stride)) return false;
    if (!ac.steps.empty()) ac.steps.back().may_be_negative = true;
    first_index = 5;
  }
  for (uint32_t i = first_index; i < inst.in.count; ++i) {
    const uint32_t index_id = inst.word(i);
    const Type& t = types.Get(type);
    if (info.arrayed && i == first_index && !ptr_chain) {
      // Arrayed descriptor: the first index picks the binding element, per lane (it may be
      // non-uniform). Constant indices have registers too, so one rule serves both.
      const Type& it = types.Get(b.ValueType(index_id));
      if (it.cls != TypeClass::kInt) return b.Fail(inst, "descriptor array index is not an integer");
      ac.selects_element = true;
      ac.element_step = AccessStep{b.Reg(index_id), it.width / 8, it.is_signed, 0};
      info.root = 0;
      info.arrayed = false;
      type = t.element;
      continue;
    }
    switch (t.cls) {
      case TypeClass::kStruct: {
        uint64_t member = 0;
        if (!b.ConstantValue(index_id, member) || member >= t.members.size()) {
          return b.Fail(inst, "struct index is not a valid constant");
        }
        ac.constant_offset += types.MemberOffset(type, static_cast<uint32_t>(member));
        ctx = types.MemberContext(type, static_cast<uint32_t>(member));
        type = t.members[member];
        break;
      }
      case TypeClass::kArray:
      case TypeClass::kRuntimeArray:
        if (!add_step(index_id, types.ElementStride(type))) return false;
        type = t.element;
        // Arrays of matrices keep the member's matrix layout.
        break;
      case TypeClass::kMatrix: {
        const uint32_t comp = types.Get(types.Get(t.element).element).width / 8;
        LayoutContext column;
        if (ctx.row_major && ctx.matrix_stride != 0) {
          if (!add_step(index_id, comp)) return false;
          column.component_stride = ctx.matrix_stride;
        } else {
          const uint64_t stride = ctx.matrix_stride != 0 ? ctx.matrix_stride : types.MemSize(t.element);
          if (!add_step(index_id, stride)) return false;
        }
        ctx = column;
        type = t.element;
        break;
      }
      case TypeClass::kVector: {
        const uint64_t comp = types.Get(t.element).width / 8;
        if (!add_step(index_id, ctx.component_stride != 0 ? ctx.component_stride : comp)) return false;
        ctx = LayoutContext{};
        type = t.element;
        break;
      }
      default:
        return b.Fail(inst, "access chain indexes into a " + types.Describe(type));
    }
  }
  info.pointee = type;
  info.ctx = ctx;
  info.uniform = base->uniform && ac.steps.empty() && !ac.selects_element && info.root != 0;
  if (base->builtin != PointerInfo::kNotBuiltin) {
    uint64_t component = 0;
    if (inst.in.count == 5 && !ptr_chain && b.ConstantValue(inst.word(4), component)) {
      info.builtin_component = base->builtin_component + static_cast<uint32_t>(component);
    } else {
      info.builtin = PointerInfo::kNotBuiltin;
      b.program().builtins_in_memory = true;
    }
  }
  b.SetPointer(result, info);
  const uint32_t base_reg = b.Reg(base_id), result_reg = b.Reg(result);
  if (ac.steps.empty() && !ac.selects_element) {
    Instr& in = b.Emit(AccessChainConstantHandler, inst);
    in.r = result_reg;
    in.a = base_reg;
    in.b = static_cast<uint32_t>(ac.constant_offset);
    in.c = static_cast<uint32_t>(ac.constant_offset >> 32);
    return true;
  }
  if (!ac.selects_element && ac.steps.size() == 1 && ac.steps[0].index_bytes == 4 && ac.steps[0].stride < (1u << 16) &&
      ac.constant_offset < (uint64_t{1} << 32)) {
    Instr& in = b.Emit(ac.steps[0].index_signed ? AccessChainOneIndexHandler<true> : AccessChainOneIndexHandler<false>, inst);
    in.r = result_reg;
    in.a = base_reg;
    in.b = ac.steps[0].index_reg;
    in.c = static_cast<uint32_t>(ac.steps[0].stride);
    in.n = static_cast<uint32_t>(ac.constant_offset);
    return true;
  }
  bool small = !ac.selects_element && ac.constant_offset < (uint64_t{1} << 32) && (ac.steps.size() == 2 || ac.steps.size() == 3);
  for (const AccessStep& step : ac.steps) small = small && step.index_bytes == 4 && step.stride < (1u << 16);
  const size_t steps = ac.steps.size();
  b.program().access_chains.push_back(std::move(ac));
  Handler handler = AccessChainHandler;
  if (small) handler = steps == 2 ? AccessChainFewIndicesHandler<2> : AccessChainFewIndicesHandler<3>;
  Instr& in = b.Emit(handler, inst);
  in.r = result_reg;
  in.a = base_reg;
  in.aux = static_cast<uint32_t>(b.program().access_chains.size() - 1);
  return true;
}

}  // namespace

bool SelectMemory(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  switch (op) {
    case spv::Op::OpVariable: {
      if (inst.in.count <= 4) return true;  // no initializer: the address is a constant
      const PointerInfo* p = b.Pointer(inst.word(2));
      const uint32_t layout = b.MemLayoutIndex(p->pointee, p->ctx);
      Instr& in = b.Emit(SelectStore(b.program().mem_layouts[layout], p->root != 0), inst);
      in.a = b.Reg(inst.word(2));
      in.b = b.Reg(inst.word(4));
      in.c = p->root;
      in.aux = layout;
      return true;
    }
    case spv::Op::OpAccessChain:
    case spv::Op::OpInBoundsAccessChain:
      return EmitAccessChain(b, inst, false);
    case spv::Op::OpPtrAccessChain:
    case spv::Op::OpInBoundsPtrAccessChain:
      return EmitAccessChain(b, inst, true);
    case spv::Op::OpLoad: {
      const PointerInfo* p = b.Pointer(inst.word(3));
      if (p == nullptr) return b.Fail(inst, "load through a pointer vksim cannot trace to a variable");
      const TypeClass cls = b.types().Get(inst.word(1)).cls;
      if (cls == TypeClass::kOpaque) return EmitImageLoad(b, inst);
      if (p->builtin != PointerInfo::kNotBuiltin) {
        Instr& in = b.Emit(BuiltinLoadHandler, inst);
        in.r = b.Reg(inst.word(2));
        in.aux = p->builtin;
        in.b = p->builtin_component;
        in.n = b.types().Components(inst.word(1));
        return true;
      }
      if (p->storage == static_cast<uint32_t>(spv::StorageClass::Input)) b.program().builtins_in_memory = true;
      if (ContainsPhysicalPointer(b.types(), inst.word(1)) && !IsPhysicalPointer(b.types(), inst.word(1))) {
        return b.Unsupported(inst, "of a composite holding buffer device addresses (load the pointer members one by one)");
      }
      const uint32_t layout = b.MemLayoutIndex(inst.word(1), p->ctx);
      Instr& in = b.Emit(p->uniform ? LoadUniformHandler : SelectLoad(b.program().mem_layouts[layout], p->root != 0), inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.c = p->root;
      in.aux = layout;
      if (IsPhysicalPointer(b.types(), inst.word(1))) {
        // A device address read from memory: tag it as a pointer, and remember what it points to.
        // (A logical pointer - variable pointers in Function or Private memory - is stored in
        // its register form, root and offset, and read back as it is.)
        Instr& tag = b.Emit(TagPhysicalHandler, inst);
        tag.r = tag.a = b.Reg(inst.word(2));
        tag.n = 1;
        b.SetPointer(inst.word(2), PhysicalPointerInfo(b, inst.word(1)));
      }
      return true;
    }
    case spv::Op::OpStore: {
      const PointerInfo* p = b.Pointer(inst.word(1));
      if (p == nullptr) return b.Fail(inst, "store through a pointer vksim cannot trace to a variable");
      const uint32_t layout = b.MemLayoutIndex(p->pointee, p->ctx);
      uint32_t value = b.Reg(inst.word(2));
      if (IsPhysicalPointer(b.types(), p->pointee)) {
        // Memory holds the raw device address.
        const uint32_t raw = b.AllocateRegister(p->pointee);
        Instr& untag = b.Emit(UntagPhysicalHandler, inst);
        untag.r = raw;
        untag.a = value;
        untag.n = 1;
        value = raw;
      } else if (ContainsPhysicalPointer(b.types(), p->pointee)) {
        return b.Unsupported(inst, "of a composite holding buffer device addresses (store the pointer members one by one)");
      }
      Instr& in = b.Emit(SelectStore(b.program().mem_layouts[layout], p->root != 0), inst);
      in.a = b.Reg(inst.word(1));
      in.b = value;
      in.c = p->root;
      in.aux = layout;
      return true;
    }
    case spv::Op::OpCopyMemory: {
      const PointerInfo* dst = b.Pointer(inst.word(1));
      const PointerInfo* src = b.Pointer(inst.word(2));
      if (dst == nullptr || src == nullptr) return b.Fail(inst, "copy through untraceable pointers");
      // The copy goes through a register value, so it is bounded by the register limit.
      if (!b.types().Get(src->pointee).HasRegisterForm()) {
        return b.Unsupported(inst, "of a whole " + b.types().Describe(src->pointee) + " (" +
                                       b.types().RegisterLimitMessage(src->pointee) + ")");
      }
      const uint32_t temp = b.AllocateRegister(src->pointee);
      const uint32_t load_layout = b.MemLayoutIndex(src->pointee, src->ctx);
      const uint32_t store_layout = b.MemLayoutIndex(dst->pointee, dst->ctx);
      Instr& load = b.Emit(SelectLoad(b.program().mem_layouts[load_layout], src->root != 0), inst);
      load.c = src->root;
      load.r = temp;
      load.a = b.Reg(inst.word(2));
      load.aux = load_layout;
      Instr& store = b.Emit(SelectStore(b.program().mem_layouts[store_layout], dst->root != 0), inst);
      store.c = dst->root;
      store.a = b.Reg(inst.word(1));
      store.b = temp;
      store.aux = store_layout;
      return true;
    }
    case spv::Op::OpConvertUToPtr:
    case spv::Op::OpConvertPtrToU: {
      const bool to_pointer = op == spv::Op::OpConvertUToPtr;
      const uint32_t pointer_type = to_pointer ? inst.word(1) : b.ValueType(inst.word(3));
      if (b.types().Get(pointer_type).storage != static_cast<uint32_t>(spv::StorageClass::PhysicalStorageBuffer)) {
        return b.Unsupported(inst, "outside the PhysicalStorageBuffer storage class");
      }
      Instr& in = b.Emit(to_pointer ? TagPhysicalHandler : UntagPhysicalHandler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.n = 1;
      if (to_pointer) b.SetPointer(inst.word(2), PhysicalPointerInfo(b, pointer_type));
      return true;
    }
    case spv::Op::OpPtrEqual:
    case spv::Op::OpPtrNotEqual:
    case spv::Op::OpPtrDiff: {
      Handler handler = op == spv::Op::OpPtrEqual ? PointerCompareHandler<true> : PointerCompareHandler<false>;
      uint64_t stride = 0;
      if (op == spv::Op::OpPtrDiff) {
        const TypeTable& types = b.types();
        const uint32_t pointer_type = b.ValueType(inst.word(3));
        const uint32_t pointee = types.Get(pointer_type).element;
        const uint64_t align = types.MemAlign(pointee);
        stride = types.Get(pointer_type).array_stride != 0 ? types.Get(pointer_type).array_stride
                                                           : (types.MemSize(pointee) + align - 1) / align * align;
        switch (types.Get(inst.word(1)).width) {
          case 16: handler = PointerDiffHandler<uint16_t>; break;
          case 32: handler = PointerDiffHandler<uint32_t>; break;
          case 64: handler = PointerDiffHandler<uint64_t>; break;
          default: return b.Unsupported(inst, "with a result of " + types.Describe(inst.word(1)));
        }
        if (stride == 0 || stride >= (uint64_t{1} << 32)) return b.Unsupported(inst, "on pointers to " + types.Describe(pointee));
      }
      Instr& in = b.Emit(handler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.b = b.Reg(inst.word(4));
      in.c = static_cast<uint32_t>(stride);
      in.n = 1;
      return true;
    }
    case spv::Op::OpArrayLength: {
      const PointerInfo* p = b.Pointer(inst.word(3));
      if (p == nullptr) return b.Fail(inst, "array length of an untraceable pointer");
      const uint32_t member = inst.word(4);
      const Type& st = b.types().Get(p->pointee);
      if (st.cls != TypeClass::kStruct || member >= st.members.size()) return b.Fail(inst, "bad OpArrayLength");
      Instr& in = b.Emit(ArrayLengthHandler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.b = static_cast<uint32_t>(b.types().MemberOffset(p->pointee, member));
      in.c = static_cast<uint32_t>(std::max<uint64_t>(1, b.types().ElementStride(st.members[member])));
      in.aux = p->root;
      return true;
    }
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec

namespace vksim::spirv_exec {

bool EmitPointerBitcast(ProgramBuilder& b, const Inst& inst) {
  const TypeTable& types = b.types();
  const uint32_t from = b.ValueType(inst.word(3)), to = inst.word(1);
  const bool to_pointer = types.Get(to).cls == TypeClass::kPointer;
  const uint32_t pointer_type = to_pointer ? to : from;
  const uint32_t integer_type = to_pointer ? from : to;
  if (types.Get(pointer_type).storage != static_cast<uint32_t>(spv::StorageClass::PhysicalStorageBuffer)) {
    return b.Unsupported(inst, "of a pointer outside the PhysicalStorageBuffer storage class");
  }
  if (types.Get(from).cls == TypeClass::kPointer && types.Get(to).cls == TypeClass::kPointer) {
    Instr& in = b.Emit(UntagPhysicalHandler, inst);  // pointer to pointer: same address
    in.r = b.Reg(inst.word(2));
    in.a = b.Reg(inst.word(3));
    in.n = 1;
    Instr& tag = b.Emit(TagPhysicalHandler, inst);
    tag.r = tag.a = b.Reg(inst.word(2));
    tag.n = 1;
  } else {
    Instr& in = b.Emit(to_pointer ? TagPhysicalHandler : UntagPhysicalHandler, inst);
    in.r = b.Reg(inst.word(2));
    in.a = b.Reg(inst.word(3));
    in.n = types.Components(integer_type) == 2 ? 2 : 1;
  }
  if (to_pointer) b.SetPointer(inst.word(2), PhysicalPointerInfo(b, pointer_type));
  return true;
}

// A store of register `src` through pointer `ptr_id`, for instructions with a pointer output
// (GLSL.std.450 Modf and Frexp).
bool EmitStoreThrough(ProgramBuilder& b, const Inst& inst, uint32_t ptr_id, uint32_t src) {
  const PointerInfo* p = b.Pointer(ptr_id);
  if (p == nullptr) return b.Fail(inst, "store through a pointer vksim cannot trace to a variable");
  const uint32_t layout = b.MemLayoutIndex(p->pointee, p->ctx);
  Instr& in = b.Emit(SelectStore(b.program().mem_layouts[layout], p->root != 0), inst);
  in.a = b.Reg(ptr_id);
  in.b = src;
  in.c = p->root;
  in.aux = layout;
  return true;
}

}  // namespace vksim::spirv_exec
