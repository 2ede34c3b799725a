// Folding of specialization-constant expressions: after SPIRV-Tools has given every
// OpSpecConstant its value (SetSpecConstantDefaultValue, FreezeSpecConstantValue), the module's
// OpSpecConstantOp and OpSpecConstantComposite instructions are evaluated here and replaced by
// plain constants, so the decoder never sees a specialization constant.
//
// vksim folds them itself rather than with SPIRV-Tools' FoldSpecConstantOpAndComposite pass,
// which (2023.1) folds only 32-bit integer arithmetic and skips OpUndef members, 8-, 16- and
// 64-bit operands, SConvert/UConvert/FConvert and QuantizeToF16. Every opcode the SPIR-V
// specification allows in OpSpecConstantOp for shaders is evaluated, at every width, with the
// scalar semantics the interpreter's own handlers use (simt/op_table.h, simt/scalar_semantics.h),
// so a folded expression and the same operation at run time give the same bits.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace vksim::spirv_exec {

// Rewrites `words` in place; returns an error naming the instruction when an expression cannot
// be folded (an opcode outside the specification's list, an index past a composite's end).
std::string FoldSpecConstants(std::vector<uint32_t>& words);

}  // namespace vksim::spirv_exec
