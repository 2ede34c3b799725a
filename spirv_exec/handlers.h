// Handlers the builder refers to by name (control flow and barriers); the arithmetic,
// memory and other families keep their handlers private to their select_*.cpp files.
#pragma once

#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec::handlers {

bool Branch(const Instr& in, Warp& w);             // a: edge
bool BranchConditional(const Instr& in, Warp& w);  // r: condition, a/b: edges
bool Switch(const Instr& in, Warp& w);             // r: selector, aux: switch table
bool Return(const Instr& in, Warp& w);
bool ReturnValue(const Instr& in, Warp& w);        // a: value
bool Terminate(const Instr& in, Warp& w);          // OpKill, OpTerminateInvocation
bool Unreachable(const Instr& in, Warp& w);
bool FunctionCall(const Instr& in, Warp& w);       // aux: call site
bool WorkgroupBarrier(const Instr& in, Warp& w);
bool SingleWarpBarrier(const Instr& in, Warp& w);  // a workgroup of one warp
bool Nop(const Instr& in, Warp& w);

}  // namespace vksim::spirv_exec::handlers
