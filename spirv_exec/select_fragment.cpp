// Fragment-only instructions: derivatives as differences inside 2x2 quads, demotion to helper
// invocations and the helper query (OpKill and OpTerminateInvocation are terminators, handled
// by the machine's Terminate). A fragment warp holds whole quads: lanes 4q..4q+3 are the
// pixels (x, y), (x+1, y), (x, y+1), (x+1, y+1) of quad q (stage_runner.h), so the horizontal
// neighbour of lane l is l ^ 1 and the vertical one l ^ 2.
//
// Derivatives (SPIR-V 3.42.17): the fine ones differ per row (x) or column (y) of the quad;
// the coarse ones use the quad's first row and column for all four lanes; OpDPdx / OpDPdy /
// OpFwidth without a suffix are the fine ones here (the spec lets the implementation choose).
// Helper lanes take part like any lane: they are active, only their stores are dropped.
#include <cmath>

#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

enum class Derivative : uint8_t { kX, kY, kWidth };

template <Derivative kKind, bool kFine>
bool DerivativeOp(const Instr& in, Warp& w) {
  float* r = w.Reg<float>(in.r);
  const float* a = w.Reg<float>(in.a);
  const uint32_t width = w.width;
  uint8_t sel[simt::kMaxWarpWidth];
  ExpandMask(w.active, width, sel);
  for (uint32_t c = 0; c < in.n; ++c) {
    const float* v = a + c * width;
    float* out = r + c * width;
    for (uint32_t l = 0; l < width; ++l) {
      const uint32_t quad = l & ~3u;
      const uint32_t row = kFine ? (l & 2u) : 0u;     // first lane of l's row in the quad
      const uint32_t column = kFine ? (l & 1u) : 0u;  // first lane of l's column
      const float dx = v[quad + row + 1] - v[quad + row];
      const float dy = v[quad + column + 2] - v[quad + column];
      float fresh;
      if constexpr (kKind == Derivative::kX) fresh = dx;
      else if constexpr (kKind == Derivative::kY) fresh = dy;
      else fresh = std::fabs(dx) + std::fabs(dy);
      out[l] = Blend<float>(sel[l], fresh, out[l]);
    }
  }
  return true;
}

// OpDemoteToHelperInvocation: the active lanes keep running as helpers; from now on their
// stores and atomics are dropped and their outputs do not count.
bool DemoteToHelper(const Instr&, Warp& w) {
  w.may_store &= ~w.active;
  return true;
}

// OpIsHelperInvocationEXT: true for lanes that may not store (launched as helpers or demoted).
bool IsHelperInvocation(const Instr& in, Warp& w) {
  uint8_t* r = w.Reg<uint8_t>(in.r);
  simt::ForEachLane(w.active, [&](uint32_t l) { r[l] = simt::LaneIsSet(w.may_store, l) ? 0 : 1; });
  return true;
}

}  // namespace

bool SelectFragment(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const auto op = static_cast<spv::Op>(inst.opcode());
  auto derivative = [&](Handler h) {
    if (b.program().info.stage != ShaderStage::kFragment) return b.Unsupported(inst, "outside fragment shaders");
    const uint32_t type = inst.word(1);
    if (b.types().Scalar(type).cls != TypeClass::kFloat || b.types().Scalar(type).width != 32) {
      return b.Unsupported(inst, "on other than 32-bit floats");
    }
    Instr& in = b.Emit(h, inst);
    in.r = b.Reg(inst.word(2));
    in.a = b.Reg(inst.word(3));
    in.n = b.types().Components(type);
    b.program().info.uses_derivatives = true;
    return true;
  };
  using enum Derivative;
  switch (op) {
    case spv::Op::OpDPdx: case spv::Op::OpDPdxFine: return derivative(DerivativeOp<kX, true>);
    case spv::Op::OpDPdy: case spv::Op::OpDPdyFine: return derivative(DerivativeOp<kY, true>);
    case spv::Op::OpFwidth: case spv::Op::OpFwidthFine: return derivative(DerivativeOp<kWidth, true>);
    case spv::Op::OpDPdxCoarse: return derivative(DerivativeOp<kX, false>);
    case spv::Op::OpDPdyCoarse: return derivative(DerivativeOp<kY, false>);
    case spv::Op::OpFwidthCoarse: return derivative(DerivativeOp<kWidth, false>);
    case spv::Op::OpDemoteToHelperInvocation:
      if (b.program().info.stage != ShaderStage::kFragment) return b.Unsupported(inst, "outside fragment shaders");
      b.Emit(DemoteToHelper, inst);
      return true;
    case spv::Op::OpIsHelperInvocationEXT: {
      Instr& in = b.Emit(IsHelperInvocation, inst);
      in.r = b.Reg(inst.word(2));
      return true;
    }
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
