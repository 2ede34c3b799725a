// The machine's builtin inputs and the value of each for one lane, in one place for both ways
// builtins are read: computed by loads (the executors' load handlers) and, when a shader
// indexes them dynamically, written into each lane's input memory by the runner
// (workgroup_runner.cpp). Keyed by the machine's own enum; each executor maps its language's
// names onto it (SPIR-V: spirv_exec/builtins.cpp).
#pragma once

#include <cstdint>

#include "simt/dim3.h"
#include "simt/lane_mask.h"

namespace vksim::simt {

enum class Builtin : uint32_t {
  kLocalInvocationIndex,
  kLocalInvocationId,
  kGlobalInvocationId,
  kWorkgroupId,
  kNumWorkgroups,
  kSubgroupSize,
  kSubgroupLocalInvocationId,
  kSubgroupId,
  kNumSubgroups,
  kSubgroupEqMask,
  kSubgroupGeMask,
  kSubgroupGtMask,
  kSubgroupLeMask,
  kSubgroupLtMask,
};

struct BuiltinContext {
  Dim3 workgroup_size;
  Dim3 workgroup;      // WorkgroupId
  Dim3 total_groups;   // NumWorkgroups
  uint32_t warp = 0;         // SubgroupId
  uint32_t warps = 1;        // NumSubgroups
  uint32_t width = 32;       // SubgroupSize
};

constexpr uint32_t Component(const Dim3& d, uint32_t c) { return c == 0 ? d.x : c == 1 ? d.y : d.z; }

// Component `c` of builtin `builtin` for `lane`.
inline uint32_t BuiltinValue(Builtin builtin, uint32_t c, const BuiltinContext& ctx, uint32_t lane) {
  const Dim3& size = ctx.workgroup_size;
  const uint32_t index = ctx.warp * ctx.width + lane;
  auto local = [&]() {
    return c == 0 ? index % size.x : c == 1 ? (index / size.x) % size.y : index / (size.x * size.y);
  };
  auto mask = [&](uint64_t m) { return c == 0 ? static_cast<uint32_t>(m) : c == 1 ? static_cast<uint32_t>(m >> 32) : 0u; };
  const uint64_t bit = uint64_t{1} << lane, all = FullMask(ctx.width);
  switch (builtin) {
    case Builtin::kLocalInvocationIndex: return index;
    case Builtin::kLocalInvocationId: return local();
    case Builtin::kGlobalInvocationId: return Component(ctx.workgroup, c) * Component(size, c) + local();
    case Builtin::kWorkgroupId: return Component(ctx.workgroup, c);
    case Builtin::kNumWorkgroups: return Component(ctx.total_groups, c);
    case Builtin::kSubgroupSize: return ctx.width;
    case Builtin::kSubgroupLocalInvocationId: return lane;
    case Builtin::kSubgroupId: return ctx.warp;
    case Builtin::kNumSubgroups: return ctx.warps;
    case Builtin::kSubgroupEqMask: return mask(bit);
    case Builtin::kSubgroupGeMask: return mask(all & ~(bit - 1));
    case Builtin::kSubgroupGtMask: return mask(all & ~(bit - 1) & ~bit);
    case Builtin::kSubgroupLeMask: return mask((bit - 1) | bit);
    case Builtin::kSubgroupLtMask: return mask(bit - 1);
  }
  return 0;
}

// Whether a builtin has the same value on every lane of a warp (a load computes it once).
inline bool BuiltinIsWarpUniform(Builtin builtin) {
  switch (builtin) {
    case Builtin::kWorkgroupId: case Builtin::kNumWorkgroups: case Builtin::kSubgroupSize:
    case Builtin::kSubgroupId: case Builtin::kNumSubgroups:
      return true;
    case Builtin::kLocalInvocationIndex: case Builtin::kLocalInvocationId: case Builtin::kGlobalInvocationId:
    case Builtin::kSubgroupLocalInvocationId: case Builtin::kSubgroupEqMask: case Builtin::kSubgroupGeMask:
    case Builtin::kSubgroupGtMask: case Builtin::kSubgroupLeMask: case Builtin::kSubgroupLtMask:
      return false;
  }
  return false;
}

// Components of a builtin as it sits in memory (uvec3 ids, uvec4 masks, uint scalars).
inline uint32_t BuiltinComponents(Builtin builtin) {
  switch (builtin) {
    case Builtin::kGlobalInvocationId: case Builtin::kLocalInvocationId:
    case Builtin::kWorkgroupId: case Builtin::kNumWorkgroups:
      return 3;
    case Builtin::kSubgroupEqMask: case Builtin::kSubgroupGeMask: case Builtin::kSubgroupGtMask:
    case Builtin::kSubgroupLeMask: case Builtin::kSubgroupLtMask:
      return 4;
    case Builtin::kLocalInvocationIndex: case Builtin::kSubgroupSize:
    case Builtin::kSubgroupLocalInvocationId: case Builtin::kSubgroupId: case Builtin::kNumSubgroups:
      return 1;
  }
  return 1;
}

}  // namespace vksim::simt
