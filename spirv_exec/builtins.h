// The SPIR-V names of the machine's builtin inputs (simt/builtins.h): which spv::BuiltIn values
// a compute entry point may read, and the machine builtin each one is.
#pragma once

#include <cstdint>
#include <optional>

#include <spirv/unified1/spirv.hpp11>

#include "simt/builtins.h"

namespace vksim::spirv_exec {

// The machine builtin for a SPIR-V BuiltIn decoration, or nothing when vksim has none.
inline std::optional<simt::Builtin> MachineBuiltin(uint32_t spirv_builtin) {
  using simt::Builtin;
  switch (static_cast<spv::BuiltIn>(spirv_builtin)) {
    case spv::BuiltIn::LocalInvocationIndex: return Builtin::kLocalInvocationIndex;
    case spv::BuiltIn::LocalInvocationId: return Builtin::kLocalInvocationId;
    case spv::BuiltIn::GlobalInvocationId: return Builtin::kGlobalInvocationId;
    case spv::BuiltIn::WorkgroupId: return Builtin::kWorkgroupId;
    case spv::BuiltIn::NumWorkgroups: return Builtin::kNumWorkgroups;
    case spv::BuiltIn::SubgroupSize: return Builtin::kSubgroupSize;
    case spv::BuiltIn::SubgroupLocalInvocationId: return Builtin::kSubgroupLocalInvocationId;
    case spv::BuiltIn::SubgroupId: return Builtin::kSubgroupId;
    case spv::BuiltIn::NumSubgroups: return Builtin::kNumSubgroups;
    case spv::BuiltIn::SubgroupEqMask: return Builtin::kSubgroupEqMask;
    case spv::BuiltIn::SubgroupGeMask: return Builtin::kSubgroupGeMask;
    case spv::BuiltIn::SubgroupGtMask: return Builtin::kSubgroupGtMask;
    case spv::BuiltIn::SubgroupLeMask: return Builtin::kSubgroupLeMask;
    case spv::BuiltIn::SubgroupLtMask: return Builtin::kSubgroupLtMask;
    default: return std::nullopt;  // spv::BuiltIn is SPIR-V's enum, not ours: default is right
  }
}

}  // namespace vksim::spirv_exec
