// TEMPORARY stub while the interpreter lands (issue 2).
#include "spirv_exec/compute_runner.h"

namespace vksim::spirv_exec {
DispatchResult RunCompute(const DispatchRequest&) {
  DispatchResult r;
  r.fault.kind = simt::FaultKind::kInternal;
  r.fault.detail = "interpreter not built yet";
  return r;
}
}  // namespace vksim::spirv_exec
