// Superinstructions (issue 17): one handler that runs two consecutive instructions of a block,
// so the handler loop dispatches once for both and the compiler can inline both bodies into one
// function. Both instructions stay in the Kernel's code (the second is never dispatched on its
// own while the first is fused, since nothing jumps into the middle of a block), and
// Kernel::plain_handlers keeps the first one's own handler for observed warps (kernel.h). Which
// pairs are fused is the executor's choice, from measured dynamic pair counts
// (bench/micro/pair_count.cpp, docs/performance.md).
#pragma once

#include "simt/warp.h"

namespace vksim::simt {

// `First` must not be a control-flow handler (it returns with w.pc just past its instruction,
// as the handler loop left it); `Second` may be any handler, a branch included.
template <Handler First, Handler Second>
bool Fused(const Instr& in, Warp& w) {
  if (!First(in, w)) return false;
  const Instr& next = (&in)[1];
  ++w.pc;
  return Second(next, w);
}

}  // namespace vksim::simt
