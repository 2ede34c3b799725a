// Guards inserted into a module before SPIRV-Tools' optimizer runs, so that nothing it folds
// at pipeline creation differs from what vksim computes at run time (tests/cases/folding and
// tests/cases/bitcast check every operation both ways, in both precision modes).
//
// SPIRV-Tools 2023.1 folds some operations differently from vksim's handlers:
//   - OpBitcast from a vector of 8- or 16-bit components to one scalar (packFloat2x16 of a
//     constant) writes one word per component into a malformed OpConstant, which later folds
//     read as its first word only: a silent wrong value;
//   - integer division and remainder by zero, INT_MIN / -1 and arithmetic shifts past the width,
//     which SPIR-V leaves undefined and vksim defines (simt/scalar_semantics.h), fold to 0;
//   - float-to-integer conversions fold without vksim's saturation, QuantizeToF16 without the
//     flush of values below half's normal range, and the GLSL.std.450 functions in the host's
//     own precision, not vksim's (double evaluation in precise mode, float in fast mode).
// Rather than trusting each folding rule, the operand such an instruction could be folded
// through is wrapped in an opaque copy: an OpExtInst of vksim's own non-semantic set
// kOpaqueSet, which the optimizer cannot see through, and which the decoder treats as the value
// it wraps (an alias of its register, or one copy). Folding elsewhere is unaffected.
#pragma once

#include <cstdint>
#include <vector>

namespace vksim::spirv_exec {

inline constexpr const char* kOpaqueSet = "NonSemantic.vksim.opaque";

// Wraps the operands described above; adds the kOpaqueSet import when it wraps anything.
void GuardFolding(std::vector<uint32_t>& words);

}  // namespace vksim::spirv_exec
