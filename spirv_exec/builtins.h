// The value of each compute builtin input for one lane, in one place for both ways builtins
// are read: computed by loads (select_memory.cpp) and, when a shader indexes them dynamically,
// written into each lane's input memory by the runner (compute_runner.cpp).
#pragma once

#include <cstdint>

#include <spirv/unified1/spirv.hpp11>

#include "simt/dim3.h"
#include "simt/lane_mask.h"

namespace vksim::spirv_exec {

struct BuiltinContext {
  simt::Dim3 workgroup_size;
  simt::Dim3 workgroup;      // WorkgroupId
  simt::Dim3 total_groups;   // NumWorkgroups
  uint32_t warp = 0;         // SubgroupId
  uint32_t warps = 1;        // NumSubgroups
  uint32_t width = 32;       // SubgroupSize
};

constexpr uint32_t Component(const simt::Dim3& d, uint32_t c) { return c == 0 ? d.x : c == 1 ? d.y : d.z; }

// Component `c` of builtin `builtin` for `lane`.
inline uint32_t BuiltinValue(spv::BuiltIn builtin, uint32_t c, const BuiltinContext& ctx, uint32_t lane) {
  const simt::Dim3& size = ctx.workgroup_size;
  const uint32_t index = ctx.warp * ctx.width + lane;
  auto local = [&]() {
    return c == 0 ? index % size.x : c == 1 ? (index / size.x) % size.y : index / (size.x * size.y);
  };
  auto mask = [&](uint64_t m) { return c == 0 ? static_cast<uint32_t>(m) : c == 1 ? static_cast<uint32_t>(m >> 32) : 0u; };
  const uint64_t bit = uint64_t{1} << lane, all = simt::FullMask(ctx.width);
  switch (builtin) {
    case spv::BuiltIn::LocalInvocationIndex: return index;
    case spv::BuiltIn::LocalInvocationId: return local();
    case spv::BuiltIn::GlobalInvocationId: return Component(ctx.workgroup, c) * Component(size, c) + local();
    case spv::BuiltIn::WorkgroupId: return Component(ctx.workgroup, c);
    case spv::BuiltIn::NumWorkgroups: return Component(ctx.total_groups, c);
    case spv::BuiltIn::SubgroupSize: return ctx.width;
    case spv::BuiltIn::SubgroupLocalInvocationId: return lane;
    case spv::BuiltIn::SubgroupId: return ctx.warp;
    case spv::BuiltIn::NumSubgroups: return ctx.warps;
    case spv::BuiltIn::SubgroupEqMask: return mask(bit);
    case spv::BuiltIn::SubgroupGeMask: return mask(all & ~(bit - 1));
    case spv::BuiltIn::SubgroupGtMask: return mask(all & ~(bit - 1) & ~bit);
    case spv::BuiltIn::SubgroupLeMask: return mask((bit - 1) | bit);
    case spv::BuiltIn::SubgroupLtMask: return mask(bit - 1);
    default: return 0;
  }
}

// Components of a builtin as it sits in memory (uvec3 ids, uvec4 masks, uint scalars).
inline uint32_t BuiltinComponents(spv::BuiltIn builtin) {
  switch (builtin) {
    case spv::BuiltIn::GlobalInvocationId: case spv::BuiltIn::LocalInvocationId:
    case spv::BuiltIn::WorkgroupId: case spv::BuiltIn::NumWorkgroups:
      return 3;
    case spv::BuiltIn::SubgroupEqMask: case spv::BuiltIn::SubgroupGeMask: case spv::BuiltIn::SubgroupGtMask:
    case spv::BuiltIn::SubgroupLeMask: case spv::BuiltIn::SubgroupLtMask:
      return 4;
    default:
      return 1;
  }
}

}  // namespace vksim::spirv_exec
