// Atomic instructions on storage buffers and workgroup memory, 32- and 64-bit integers and
// 32/64-bit float add/min/max (SPV_EXT_shader_atomic_float_add / _min_max). Workgroups run on
// several host threads at once, so buffer atomics are real host atomics (std::atomic_ref) on
// the application's memory; within a warp, lanes apply in lane order, which keeps results
// that depend on the order (exchange, returned old values) deterministic per warp.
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

template <typename T, AtomicKind kKind>
T Apply(std::atomic_ref<T> ref, T value, T comparator) {
  using enum AtomicKind;
  if constexpr (kKind == kLoad) {
    return ref.load();
  } else if constexpr (kKind == kStore) {
    ref.store(value);
    return T{};
  } else if constexpr (kKind == kExchange) {
    return ref.exchange(value);
  } else if constexpr (kKind == kCompareExchange) {
    T expected = comparator;
    ref.compare_exchange_strong(expected, value);
    return expected;  // the original value either way
  } else if constexpr (kKind == kIncrement) {
    return ref.fetch_add(T{1});
  } else if constexpr (kKind == kDecrement) {
    return ref.fetch_sub(T{1});
  } else if constexpr (kKind == kAdd) {
    return ref.fetch_add(value);
  } else if constexpr (kKind == kSub) {
    return ref.fetch_sub(value);
  } else if constexpr (kKind == kAnd) {
    return ref.fetch_and(value);
  } else if constexpr (kKind == kOr) {
    return ref.fetch_or(value);
  } else if constexpr (kKind == kXor) {
    return ref.fetch_xor(value);
  } else if constexpr (kKind == kFAdd) {
    return ref.fetch_add(value);
  } else {
    // Min/max: a compare-exchange loop (integer min/max and float min/max alike).
    T old = ref.load();
    for (;;) {
      T desired;
      if constexpr (kKind == kFMin) desired = simt::FMin(old, value);
      else if constexpr (kKind == kFMax) desired = simt::FMax(old, value);
      else if constexpr (kKind == kSMin || kKind == kUMin) desired = value < old ? value : old;
      else desired = old < value ? value : old;
      if (std::memcmp(&desired, &old, sizeof(T)) == 0 || ref.compare_exchange_weak(old, desired)) return old;
    }
  }
}

// r: result (old value), a: pointer, b: value, c: comparator.
template <typename T, AtomicKind kKind>
bool AtomicHandler(const Instr& in, Warp& w) {
  const uint64_t* ptr = w.Reg<uint64_t>(in.a);
  T* result = w.Reg<T>(in.r);
  const T* value = w.Reg<T>(in.b);
  const T* comparator = w.Reg<T>(in.c);
  LaneMask oob = 0;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    std::byte* target = LaneAddress(w, ptr[l], l, sizeof(T), kKind != AtomicKind::kLoad);
    if (target == nullptr || reinterpret_cast<uintptr_t>(target) % sizeof(T) != 0) {
      oob |= LaneMask{1} << l;
      if constexpr (kKind != AtomicKind::kStore) result[l] = T{};
      return;
    }
    T* address = reinterpret_cast<T*>(target);
    const T old = Apply<T, kKind>(std::atomic_ref<T>(*address), value[l], comparator[l]);
    if constexpr (kKind != AtomicKind::kStore) result[l] = old;
  });
  if (w.observer != nullptr) {
    uint64_t offsets[simt::kMaxWarpWidth] = {};
    for (uint32_t l = 0; l < w.width; ++l) offsets[l] = ptr[l] & kOffsetMask;
    simt::MemoryAccess access{simt::MemoryAccessKind::kAtomic, simt::MemorySpace::kStorageBuffer, sizeof(T),
                              w.active, oob, std::span<const uint64_t>(offsets, w.width)};
    w.observer->OnMemoryAccess(w.id, static_cast<uint32_t>(&in - w.program->code.data()), access);
  }
  if (oob != 0 && w.fault_on_out_of_bounds) {
    const auto lane = static_cast<uint32_t>(std::countr_zero(oob));
    return RaiseFault(w, in, simt::FaultKind::kOutOfBoundsAccess, lane,
                      "lane " + std::to_string(lane) + " made an atomic access outside its binding");
  }
  return true;
}

template <AtomicKind kKind>
Handler ForInt(uint32_t width) {
  constexpr bool kSignedOp = kKind == AtomicKind::kSMin || kKind == AtomicKind::kSMax;
  switch (width) {
    case 32: return kSignedOp ? AtomicHandler<int32_t, kKind> : AtomicHandler<uint32_t, kKind>;
    case 64: return kSignedOp ? AtomicHandler<int64_t, kKind> : AtomicHandler<uint64_t, kKind>;
    default: return nullptr;
  }
}

template <AtomicKind kKind>
Handler ForFloat(uint32_t width) {
  switch (width) {
    case 32: return AtomicHandler<float, kKind>;
    case 64: return AtomicHandler<double, kKind>;
    default: return nullptr;
  }
}

// Loads, stores and exchanges move bits: floats use the integer of the same width.
template <AtomicKind kKind>
Handler ForBits(uint32_t width) {
  switch (width) {
    case 32: return AtomicHandler<uint32_t, kKind>;
    case 64: return AtomicHandler<uint64_t, kKind>;
    default: return nullptr;
  }
}

}  // namespace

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
  auto emit = [&](Handler h, uint32_t value_word, uint32_t comparator_word) -> bool {
    const Type& t = types.Get(result_type);
    if (h == nullptr) return b.Unsupported(inst, "on " + types.Describe(result_type));
    if (t.cls != TypeClass::kInt && t.cls != TypeClass::kFloat) return b.Unsupported(inst, "on " + types.Describe(result_type));
    if (b.Pointer(pointer) == nullptr) return b.Fail(inst, "atomic on a pointer vksim cannot trace to a variable");
    Instr& in = b.Emit(h, inst);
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
  const Type& t = types.Get(result_type);
  const uint32_t width = t.width;
  using enum AtomicKind;
  switch (op) {
    case spv::Op::OpAtomicLoad: return emit(ForBits<kLoad>(width), 0, 0);
    case spv::Op::OpAtomicStore: return emit(ForBits<kStore>(width), 4, 0);
    case spv::Op::OpAtomicExchange: return emit(ForBits<kExchange>(width), 6, 0);
    case spv::Op::OpAtomicCompareExchange: return emit(ForBits<kCompareExchange>(width), 7, 8);
    case spv::Op::OpAtomicIIncrement: return emit(ForInt<kIncrement>(width), 0, 0);
    case spv::Op::OpAtomicIDecrement: return emit(ForInt<kDecrement>(width), 0, 0);
    case spv::Op::OpAtomicIAdd: return emit(ForInt<kAdd>(width), 6, 0);
    case spv::Op::OpAtomicISub: return emit(ForInt<kSub>(width), 6, 0);
    case spv::Op::OpAtomicSMin: return emit(ForInt<kSMin>(width), 6, 0);
    case spv::Op::OpAtomicUMin: return emit(ForInt<kUMin>(width), 6, 0);
    case spv::Op::OpAtomicSMax: return emit(ForInt<kSMax>(width), 6, 0);
    case spv::Op::OpAtomicUMax: return emit(ForInt<kUMax>(width), 6, 0);
    case spv::Op::OpAtomicAnd: return emit(ForInt<kAnd>(width), 6, 0);
    case spv::Op::OpAtomicOr: return emit(ForInt<kOr>(width), 6, 0);
    case spv::Op::OpAtomicXor: return emit(ForInt<kXor>(width), 6, 0);
    case spv::Op::OpAtomicFAddEXT: return emit(ForFloat<kFAdd>(width), 6, 0);
    case spv::Op::OpAtomicFMinEXT: return emit(ForFloat<kFMin>(width), 6, 0);
    case spv::Op::OpAtomicFMaxEXT: return emit(ForFloat<kFMax>(width), 6, 0);
    case spv::Op::OpAtomicFlagTestAndSet: case spv::Op::OpAtomicFlagClear:
      return b.Unsupported(inst, "(kernel-only)");
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
