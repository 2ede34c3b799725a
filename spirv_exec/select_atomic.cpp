// Atomic instructions on storage buffers and workgroup memory, 32- and 64-bit integers and
// 32/64-bit float add/min/max (SPV_EXT_shader_atomic_float_add / _min_max), and memory
// barriers. Workgroups run on several host threads at once, so buffer atomics are real host
// atomics (std::atomic_ref) on the application's memory; within a warp, lanes apply in lane
// order, which keeps results that depend on the order (exchange, returned old values)
// deterministic per warp.
//
// The memory model (Vulkan memory model appendix; GLSL.450 shaders get the same rules through
// their OpMemoryBarrier): each atomic's memory semantics become the C++ memory order of its host
// operation (HostOrder), and an OpMemoryBarrier, or the memory half of an OpControlBarrier, whose
// scope reaches past the workgroup becomes a std::atomic_thread_fence of that order. C++'s
// fence-to-atomic synchronization is the SPIR-V one, so a release (store, or fence then relaxed
// atomic) read by an acquire (load, or relaxed atomic then fence) on another host thread makes
// every earlier store visible there, whatever the host's hardware model; and neither the
// compiler nor the processor may move a memory access across them the wrong way. Scopes up to
// the workgroup need nothing: a workgroup's warps are all stepped on one host thread, so its
// invocations see each other's accesses in the order they ran.
#include <atomic>
#include <cstring>

#include <spirv/unified1/spirv.hpp11>

#include "simt/scalar_semantics.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

enum class AtomicKind : uint8_t {
  kLoad, kStore, kExchange, kCompareExchange, kIncrement, kDecrement, kAdd, kSub,
  kSMin, kUMin, kSMax, kUMax, kAnd, kOr, kXor, kFAdd, kFMin, kFMax,
};

// The host order of an atomic with these SPIR-V memory semantics. Vulkan treats
// SequentiallyConsistent as AcquireRelease; seq_cst is stronger, so it is kept.
std::memory_order HostOrder(uint32_t semantics) {
  const auto has = [&](spv::MemorySemanticsMask bit) { return (semantics & static_cast<uint32_t>(bit)) != 0; };
  using enum spv::MemorySemanticsMask;
  if (has(SequentiallyConsistent)) return std::memory_order_seq_cst;
  if (has(AcquireRelease) || (has(Acquire) && has(Release))) return std::memory_order_acq_rel;
  if (has(Acquire)) return std::memory_order_acquire;
  if (has(Release)) return std::memory_order_release;
  return std::memory_order_relaxed;
}

// The orders C++ allows for a load, a store, and a compare-exchange that fails (none may
// release; the store may not acquire), from the instruction's order.
std::memory_order LoadOrder(std::memory_order order) {
  if (order == std::memory_order_seq_cst) return order;
  return order == std::memory_order_acquire || order == std::memory_order_acq_rel ? std::memory_order_acquire
                                                                                   : std::memory_order_relaxed;
}
std::memory_order StoreOrder(std::memory_order order) {
  if (order == std::memory_order_seq_cst) return order;
  return order == std::memory_order_release || order == std::memory_order_acq_rel ? std::memory_order_release
                                                                                   : std::memory_order_relaxed;
}

// The orders of one atomic instruction (decoded from its semantics operands).
struct AtomicOrders {
  std::memory_order order = std::memory_order_seq_cst;    // loads, stores, read-modify-writes
  std::memory_order failure = std::memory_order_seq_cst;  // compare-exchange that does not store
};

template <typename T, AtomicKind kKind>
T Apply(std::atomic_ref<T> ref, T value, T comparator, AtomicOrders orders) {
  using enum AtomicKind;
  const std::memory_order order = orders.order;
  if constexpr (kKind == kLoad) {
    return ref.load(LoadOrder(order));
  } else if constexpr (kKind == kStore) {
    ref.store(value, StoreOrder(order));
    return T{};
  } else if constexpr (kKind == kExchange) {
    return ref.exchange(value, order);
  } else if constexpr (kKind == kCompareExchange) {
    T expected = comparator;
    ref.compare_exchange_strong(expected, value, order, LoadOrder(orders.failure));
    return expected;  // the original value either way
  } else if constexpr (kKind == kIncrement) {
    return ref.fetch_add(T{1}, order);
  } else if constexpr (kKind == kDecrement) {
    return ref.fetch_sub(T{1}, order);
  } else if constexpr (kKind == kAdd) {
    return ref.fetch_add(value, order);
  } else if constexpr (kKind == kSub) {
    return ref.fetch_sub(value, order);
  } else if constexpr (kKind == kAnd) {
    return ref.fetch_and(value, order);
  } else if constexpr (kKind == kOr) {
    return ref.fetch_or(value, order);
  } else if constexpr (kKind == kXor) {
    return ref.fetch_xor(value, order);
  } else if constexpr (kKind == kFAdd) {
    return ref.fetch_add(value, order);
  } else {
    // Min/max: a compare-exchange loop (integer min/max and float min/max alike). An unchanged
    // value is stored again only when the instruction releases (the store is what releases).
    T old = ref.load(LoadOrder(order));
    for (;;) {
      T desired;
      if constexpr (kKind == kFMin) desired = simt::FMin(old, value);
      else if constexpr (kKind == kFMax) desired = simt::FMax(old, value);
      else if constexpr (kKind == kSMin || kKind == kUMin) desired = simt::IMin(old, value);
      else desired = simt::IMax(old, value);
      const bool unchanged = std::memcmp(&desired, &old, sizeof(T)) == 0;
      if (unchanged && StoreOrder(order) == std::memory_order_relaxed) return old;
      if (ref.compare_exchange_weak(old, desired, order, LoadOrder(order))) return old;
    }
  }
}

// r: result (old value), a: pointer, b: value, c: comparator, n and aux: the host orders (of
// the instruction and of a failing compare-exchange) as std::memory_order values.
// kImageTexel: the pointers come from OpImageTexelPointer (select_image.cpp) and are the
// texels' host addresses, null for a texel outside the image (robustImageAccess: no access,
// result 0).
template <typename T, AtomicKind kKind, bool kImageTexel = false>
bool AtomicHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  T* result = w.Reg<T>(in.r);
  const T* value = w.Reg<T>(in.b);
  const T* comparator = w.Reg<T>(in.c);
  const AtomicOrders orders{static_cast<std::memory_order>(in.n), static_cast<std::memory_order>(in.aux)};
  LaneMask oob = 0;
  // Lanes that may not store (helpers) make no atomic access; their results are zero. Atomic
  // loads change nothing and run for every active lane.
  const LaneMask lanes = kKind == AtomicKind::kLoad ? w.active
                         : kImageTexel              ? w.active & w.may_store
                                                    : simt::StoringLanes(w, ptr);
  if (lanes != w.active && kKind != AtomicKind::kStore) {
    simt::ForEachLane(w.active & ~lanes, [&](uint32_t l) { result[l] = T{}; });
  }
  simt::ForEachLane(lanes, [&](uint32_t l) {
    std::byte* target = kImageTexel ? reinterpret_cast<std::byte*>(ptr[l])
                                    : LaneAddress(w, ptr[l], l, sizeof(T), kKind != AtomicKind::kLoad);
    if (target == nullptr || reinterpret_cast<uintptr_t>(target) % sizeof(T) != 0) {
      oob |= LaneMask{1} << l;
      if constexpr (kKind != AtomicKind::kStore) result[l] = T{};
      return;
    }
    T* address = reinterpret_cast<T*>(target);
    const T old = Apply<T, kKind>(std::atomic_ref<T>(*address), value[l], comparator[l], orders);
    if constexpr (kKind != AtomicKind::kStore) result[l] = old;
  });
  if (w.observer != nullptr) simt::ReportMemoryAccess(w, in, simt::MemoryAccessKind::kAtomic, sizeof(T), lanes, oob, ptr);
  if (oob != 0 && w.fault_on_out_of_bounds) {
    const auto lane = static_cast<uint32_t>(std::countr_zero(oob));
    return RaiseFault(w, in, simt::FaultKind::kOutOfBoundsAccess, lane,
                      "lane " + std::to_string(lane) + " made an atomic access outside its binding");
  }
  return true;
}

// Image texel atomics (kImageTexel) are 32-bit only: R32_UINT / R32_SINT texels.
template <AtomicKind kKind>
Handler ForInt(uint32_t width, bool image_texel) {
  constexpr bool kSignedOp = kKind == AtomicKind::kSMin || kKind == AtomicKind::kSMax;
  if (image_texel) {
    if (width != 32) return nullptr;
    return kSignedOp ? AtomicHandler<int32_t, kKind, true> : AtomicHandler<uint32_t, kKind, true>;
  }
  switch (width) {
    case 32: return kSignedOp ? AtomicHandler<int32_t, kKind> : AtomicHandler<uint32_t, kKind>;
    case 64: return kSignedOp ? AtomicHandler<int64_t, kKind> : AtomicHandler<uint64_t, kKind>;
    default: return nullptr;
  }
}

template <AtomicKind kKind>
Handler ForFloat(uint32_t width, bool image_texel) {
  if (image_texel) return nullptr;  // no float image atomics (shaderImageFloat32Atomics is off)
  switch (width) {
    case 32: return AtomicHandler<float, kKind>;
    case 64: return AtomicHandler<double, kKind>;
    default: return nullptr;
  }
}

// Loads, stores and exchanges move bits: floats use the integer of the same width.
template <AtomicKind kKind>
Handler ForBits(uint32_t width, bool image_texel) {
  if (image_texel) return width == 32 ? AtomicHandler<uint32_t, kKind, true> : nullptr;
  switch (width) {
    case 32: return AtomicHandler<uint32_t, kKind>;
    case 64: return AtomicHandler<uint64_t, kKind>;
    default: return nullptr;
  }
}

// A device-scope memory barrier: a fence of the barrier's order. ThreadSanitizer does not model
// std::atomic_thread_fence (GCC warns, -Wtsan); under it an acquire-release read-modify-write of
// one process-wide atomic stands in, which orders the same accesses for TSan's happens-before.
bool DeviceFenceHandler(const Instr& in, Warp&) {
  const auto order = static_cast<std::memory_order>(in.n);
#if defined(__SANITIZE_THREAD__)
  static std::atomic<uint32_t> tsan_fence{0};
  tsan_fence.fetch_add(0, order == std::memory_order_seq_cst ? order : std::memory_order_acq_rel);
#else
  std::atomic_thread_fence(order);
#endif
  return true;
}

bool ConstantOperand(const ProgramBuilder& b, const Inst& inst, uint32_t word, uint32_t& value) {
  uint64_t v = 0;
  if (!b.ConstantValue(inst.word(word), v)) return false;
  value = static_cast<uint32_t>(v);
  return true;
}

}  // namespace

bool EmitMemoryBarrier(ProgramBuilder& b, const Inst& inst, uint32_t scope_word, uint32_t semantics_word) {
  uint32_t scope = 0, semantics = 0;
  if (!ConstantOperand(b, inst, scope_word, scope) || !ConstantOperand(b, inst, semantics_word, semantics)) {
    return b.Fail(inst, "memory barrier scope or semantics is not a constant");
  }
  const std::memory_order order = HostOrder(semantics);
  const bool wider_than_workgroup = scope == static_cast<uint32_t>(spv::Scope::CrossDevice) ||
                                    scope == static_cast<uint32_t>(spv::Scope::Device) ||
                                    scope == static_cast<uint32_t>(spv::Scope::QueueFamily);
  if (!wider_than_workgroup || order == std::memory_order_relaxed) return true;  // see the file's opening
  Instr& in = b.Emit(DeviceFenceHandler, inst);
  in.n = static_cast<uint32_t>(order);
  return true;
}

bool SelectAtomic(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  const TypeTable& types = b.types();
  // Operand positions: stores have no result; compare-exchange has two semantics operands.
  uint32_t result_type = inst.word(1);
  uint32_t pointer = inst.word(3);
  if (op == spv::Op::OpAtomicStore) {
    pointer = inst.word(1);
    result_type = types.Get(b.ValueType(pointer)).element;
  }
  // Memory semantics follow the scope: word 5 (word 3 for stores); compare-exchange has the
  // semantics of a failing compare after them.
  const uint32_t semantics_word = op == spv::Op::OpAtomicStore ? 3 : 5;
  const PointerInfo* pointer_info = b.Pointer(pointer);
  const bool image_texel =
      pointer_info != nullptr && pointer_info->storage == static_cast<uint32_t>(spv::StorageClass::Image);
  auto emit = [&](Handler h, uint32_t value_word, uint32_t comparator_word) -> bool {
    const Type& t = types.Get(result_type);
    if (image_texel && t.cls == TypeClass::kFloat) {
      return b.Unsupported(inst, "on float image texels (shaderImageFloat32Atomics and "
                                 "shaderImageFloat32AtomicAdd are not advertised)");
    }
    if (image_texel && t.width != 32) {
      return b.Unsupported(inst, "on " + std::to_string(t.width) +
                                     "-bit image texels (shaderImageInt64Atomics is not advertised)");
    }
    if (h == nullptr) return b.Unsupported(inst, "on " + types.Describe(result_type));
    if (t.cls != TypeClass::kInt && t.cls != TypeClass::kFloat) return b.Unsupported(inst, "on " + types.Describe(result_type));
    if (b.Pointer(pointer) == nullptr) return b.Fail(inst, "atomic on a pointer vksim cannot trace to a variable");
    uint32_t semantics = 0, failure_semantics = 0;
    if (!ConstantOperand(b, inst, semantics_word, semantics) ||
        (op == spv::Op::OpAtomicCompareExchange && !ConstantOperand(b, inst, semantics_word + 1, failure_semantics))) {
      return b.Fail(inst, "atomic memory semantics are not a constant");
    }
    if (op != spv::Op::OpAtomicCompareExchange) failure_semantics = semantics;
    Instr& in = b.Emit(h, inst);
    in.n = static_cast<uint32_t>(HostOrder(semantics));
    in.aux = static_cast<uint32_t>(HostOrder(failure_semantics));
    if (op != spv::Op::OpAtomicStore) {
      in.r = b.Reg(inst.word(2));
    } else {
      in.r = b.AllocateRegister(result_type);  // the handler writes no result; a dummy slot
    }
    in.a = b.Reg(pointer);
    in.b = value_word ? b.Reg(inst.word(value_word)) : in.r;
    in.c = comparator_word ? b.Reg(inst.word(comparator_word)) : in.r;
    return true;
  };
  const uint32_t width = types.Get(result_type).width;
  using enum AtomicKind;
  switch (op) {
    case spv::Op::OpAtomicLoad: return emit(ForBits<kLoad>(width, image_texel), 0, 0);
    case spv::Op::OpAtomicStore: return emit(ForBits<kStore>(width, image_texel), 4, 0);
    case spv::Op::OpAtomicExchange: return emit(ForBits<kExchange>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicCompareExchange: return emit(ForBits<kCompareExchange>(width, image_texel), 7, 8);
    case spv::Op::OpAtomicIIncrement: return emit(ForInt<kIncrement>(width, image_texel), 0, 0);
    case spv::Op::OpAtomicIDecrement: return emit(ForInt<kDecrement>(width, image_texel), 0, 0);
    case spv::Op::OpAtomicIAdd: return emit(ForInt<kAdd>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicISub: return emit(ForInt<kSub>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicSMin: return emit(ForInt<kSMin>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicUMin: return emit(ForInt<kUMin>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicSMax: return emit(ForInt<kSMax>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicUMax: return emit(ForInt<kUMax>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicAnd: return emit(ForInt<kAnd>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicOr: return emit(ForInt<kOr>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicXor: return emit(ForInt<kXor>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicFAddEXT: return emit(ForFloat<kFAdd>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicFMinEXT: return emit(ForFloat<kFMin>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicFMaxEXT: return emit(ForFloat<kFMax>(width, image_texel), 6, 0);
    case spv::Op::OpAtomicFlagTestAndSet: case spv::Op::OpAtomicFlagClear:
      return b.Unsupported(inst, "(kernel-only)");
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
