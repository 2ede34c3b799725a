// Integer dot products (SPV_KHR_integer_dot_product, core in SPIR-V 1.6 and Vulkan 1.3):
// OpSDot, OpUDot, OpSUDot and their accumulating, saturating forms OpSDotAccSat,
// OpUDotAccSat, OpSUDotAccSat, on vectors of 8/16/32/64-bit integers and on 32-bit integers
// holding four 8-bit components (PackedVectorFormat4x8Bit). The arithmetic rules (extension by
// signedness, wrapping products, saturating accumulation) are in simt/scalar_semantics.h; this
// file picks the handler for the operand and result widths once, at decode.
#include <cstdint>

#include <spirv/unified1/spirv.hpp11>

#include "simt/scalar_semantics.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

enum class Accumulate : uint8_t { kNone, kSignedSaturating, kUnsignedSaturating };

// r: result (R), a/b: the two vectors of n components of A (or, packed, one 32-bit word each),
// c: the accumulator (R) of the AccSat forms.
template <typename A, typename R, bool kSignedA, bool kSignedB, Accumulate kAccumulate, bool kPacked>
bool IntegerDot(const Instr& in, Warp& w) {
  R* __restrict r = w.Reg<R>(in.r);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    R sum = 0;
    if constexpr (kPacked) {
      const uint32_t x = w.Reg<uint32_t>(in.a)[l], y = w.Reg<uint32_t>(in.b)[l];
      for (unsigned k = 0; k < 4; ++k) {
        sum = simt::DotProductStep<R, kSignedA, kSignedB>(sum, simt::PackedComponent(x, k), simt::PackedComponent(y, k));
      }
    } else {
      const A* x = w.Reg<A>(in.a);
      const A* y = w.Reg<A>(in.b);
      for (uint32_t c = 0; c < in.n; ++c) {
        sum = simt::DotProductStep<R, kSignedA, kSignedB>(sum, x[c * width + l], y[c * width + l]);
      }
    }
    if constexpr (kAccumulate == Accumulate::kSignedSaturating) {
      sum = simt::SaturatingAddSigned(sum, w.Reg<R>(in.c)[l]);
    } else if constexpr (kAccumulate == Accumulate::kUnsignedSaturating) {
      sum = simt::SaturatingAddUnsigned(sum, w.Reg<R>(in.c)[l]);
    }
    r[l] = sum;
  });
  return true;
}

// The handler for component width `input_bits` (8 when packed) and result width
// `result_bits`, or null for a pair SPIR-V does not allow (a result narrower than its inputs).
template <bool kSignedA, bool kSignedB, Accumulate kAccumulate>
Handler PickIntegerDot(uint32_t input_bits, uint32_t result_bits, bool packed) {
  auto for_result = [&]<typename R>() -> Handler {
    if (packed) return IntegerDot<uint8_t, R, kSignedA, kSignedB, kAccumulate, true>;
    switch (input_bits) {
      case 8: return IntegerDot<uint8_t, R, kSignedA, kSignedB, kAccumulate, false>;
      case 16:
        if constexpr (sizeof(R) >= 2) return IntegerDot<uint16_t, R, kSignedA, kSignedB, kAccumulate, false>;
        return nullptr;
      case 32:
        if constexpr (sizeof(R) >= 4) return IntegerDot<uint32_t, R, kSignedA, kSignedB, kAccumulate, false>;
        return nullptr;
      case 64:
        if constexpr (sizeof(R) >= 8) return IntegerDot<uint64_t, R, kSignedA, kSignedB, kAccumulate, false>;
        return nullptr;
      default: return nullptr;
    }
  };
  switch (result_bits) {
    case 8: return for_result.template operator()<uint8_t>();
    case 16: return for_result.template operator()<uint16_t>();
    case 32: return for_result.template operator()<uint32_t>();
    case 64: return for_result.template operator()<uint64_t>();
    default: return nullptr;
  }
}

}  // namespace

bool SelectIntegerDot(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  bool accumulates = false;
  switch (op) {
    case spv::Op::OpSDot: case spv::Op::OpUDot: case spv::Op::OpSUDot: break;
    case spv::Op::OpSDotAccSat: case spv::Op::OpUDotAccSat: case spv::Op::OpSUDotAccSat: accumulates = true; break;
    default:
      handled = false;
      return true;
  }
  const TypeTable& types = b.types();
  const uint32_t operand_type = b.ValueType(inst.word(3));
  const bool packed = types.Get(operand_type).cls == TypeClass::kInt;
  const uint32_t format_word = accumulates ? 6 : 5;  // the optional Packed Vector Format operand
  if (packed) {
    if (inst.in.count <= format_word || inst.word(format_word) != static_cast<uint32_t>(spv::PackedVectorFormat::PackedVectorFormat4x8Bit)) {
      return b.Unsupported(inst, "on scalar operands without PackedVectorFormat4x8Bit");
    }
    if (types.Get(operand_type).width != 32) return b.Fail(inst, "packed dot product operands must be 32-bit integers");
  }
  const uint32_t input_bits = packed ? 8 : types.Scalar(operand_type).width;
  const uint32_t result_bits = types.Get(inst.word(1)).width;
  Handler handler = nullptr;
  switch (op) {
    case spv::Op::OpSDot: handler = PickIntegerDot<true, true, Accumulate::kNone>(input_bits, result_bits, packed); break;
    case spv::Op::OpUDot: handler = PickIntegerDot<false, false, Accumulate::kNone>(input_bits, result_bits, packed); break;
    case spv::Op::OpSUDot: handler = PickIntegerDot<true, false, Accumulate::kNone>(input_bits, result_bits, packed); break;
    case spv::Op::OpSDotAccSat:
      handler = PickIntegerDot<true, true, Accumulate::kSignedSaturating>(input_bits, result_bits, packed);
      break;
    case spv::Op::OpUDotAccSat:
      handler = PickIntegerDot<false, false, Accumulate::kUnsignedSaturating>(input_bits, result_bits, packed);
      break;
    case spv::Op::OpSUDotAccSat:
      handler = PickIntegerDot<true, false, Accumulate::kSignedSaturating>(input_bits, result_bits, packed);
      break;
    default: break;
  }
  if (handler == nullptr) {
    return b.Unsupported(inst, "with " + std::to_string(input_bits) + "-bit components and a " +
                                   std::to_string(result_bits) + "-bit result");
  }
  Instr& in = b.Emit(handler, inst);
  in.r = b.Reg(inst.word(2));
  in.a = b.Reg(inst.word(3));
  in.b = b.Reg(inst.word(4));
  if (accumulates) in.c = b.Reg(inst.word(5));
  in.n = packed ? 4 : types.Components(operand_type);
  return true;
}

}  // namespace vksim::spirv_exec
