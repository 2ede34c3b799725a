// The compute stage runner: binds a dispatch's descriptors and push constants to the
// Program's roots and runs the grid on the machine (simt/workgroup_runner.h).
#include "spirv_exec/compute_runner.h"

#include "simt/workgroup_runner.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {

DispatchResult RunCompute(const DispatchRequest& request) {
  DispatchResult result;
  if (request.program == nullptr) {
    result.fault.kind = simt::FaultKind::kInternal;
    result.fault.detail = "no program";
    return result;
  }
  const Program& p = *request.program;
  simt::GridLaunch launch;
  launch.kernel = &p;
  launch.addresses = request.resources.addresses;
  launch.base_group = request.base_group;
  launch.group_count = request.group_count;
  launch.observer = request.observer;
  launch.machine = request.machine;
  launch.bound_roots.assign(p.roots.size(), RootView{});
  for (size_t r = 0; r < p.roots.size(); ++r) {
    const RootInfo& info = p.roots[r];
    if (info.kind == RootKind::kDescriptor) {
      const simt::DescriptorSetContents* set = info.set < simt::kMaxBoundDescriptorSets ? request.resources.sets[info.set] : nullptr;
      const simt::Descriptor* d = set ? set->Find(info.binding, info.element) : nullptr;
      if (d != nullptr && d->kind != simt::DescriptorKind::kNone && d->buffer.data != nullptr) {
        launch.bound_roots[r] = RootView{d->buffer.data, d->buffer.size, 0, info.writable};
      }
    } else if (info.kind == RootKind::kPushConstant) {
      launch.bound_roots[r] = RootView{const_cast<std::byte*>(request.resources.push_constants.data()),
                                       request.resources.push_constants.size(), 0, false};
    }
  }
  const simt::GridResult grid = simt::RunGrid(launch);
  result.fault = grid.fault;
  result.stats.warp_instructions = grid.warp_instructions;
  result.stats.lane_instructions = grid.lane_instructions;
  result.stats.invocations = request.group_count.Volume() * p.info.workgroup_size.Volume();
  return result;
}

}  // namespace vksim::spirv_exec
