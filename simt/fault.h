// A structured shader fault: what went wrong and where, instead of aborting the host process.
// Faults lose the device (VK_ERROR_DEVICE_LOST) at the API; the report names the shader, entry
// point, instruction, workgroup, warp and lane.
#pragma once

#include <cstdint>
#include <string>

#include "simt/dim3.h"

namespace vksim::simt {

enum class FaultKind : uint8_t {
  kNone,
  kInstructionBudgetExceeded,  // the watchdog: endless or too long a loop
  kBarrierDeadlock,
  kOutOfBoundsAccess,  // only when robust access is set to fault
  kUnreachableExecuted,
  kInvalidHandle,  // a PTX texture/sampler/surface operand that names no handle of the launch
  kInternal,
};

struct Fault {
  FaultKind kind = FaultKind::kNone;
  std::string shader;       // shader/module name or hash
  std::string entry_point;
  std::string instruction;  // disassembled instruction text
  uint32_t instruction_index = 0;
  Dim3 workgroup{0, 0, 0};
  uint32_t warp = 0;
  uint32_t lane = 0;
  std::string detail;

  explicit operator bool() const { return kind != FaultKind::kNone; }
  std::string Describe() const;
};

const char* FaultKindName(FaultKind kind);

}  // namespace vksim::simt
