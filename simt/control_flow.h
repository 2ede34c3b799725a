// The machine's control-flow handlers (branches over Kernel edges, switches, calls, returns,
// termination and barriers), which every executor's decoder emits by name; an executor's own
// arithmetic, memory and other handlers stay private to it.
#pragma once

#include "simt/kernel.h"

namespace vksim::simt::handlers {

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

}  // namespace vksim::simt::handlers
