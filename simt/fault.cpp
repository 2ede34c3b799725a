#include "simt/fault.h"

#include <sstream>

namespace vksim::simt {

const char* FaultKindName(FaultKind kind) {
  switch (kind) {
    case FaultKind::kNone: return "no fault";
    case FaultKind::kInstructionBudgetExceeded: return "instruction budget exceeded";
    case FaultKind::kBarrierDeadlock: return "barrier deadlock";
    case FaultKind::kOutOfBoundsAccess: return "out-of-bounds access";
    case FaultKind::kUnreachableExecuted: return "OpUnreachable executed";
    case FaultKind::kInvalidHandle: return "invalid texture or surface handle";
    case FaultKind::kInternal: return "internal error";
  }
  return "unknown fault";
}

std::string Fault::Describe() const {
  std::ostringstream out;
  out << FaultKindName(kind) << " in shader " << (shader.empty() ? "<unnamed>" : shader)
      << " entry point '" << entry_point << "'";
  if (!instruction.empty()) out << " at instruction " << instruction_index << " (" << instruction << ")";
  out << ", workgroup (" << workgroup.x << "," << workgroup.y << "," << workgroup.z << ") warp "
      << warp << " lane " << lane;
  if (!detail.empty()) out << ": " << detail;
  return out.str();
}

}  // namespace vksim::simt
