// The compute stage runner: binds a dispatch's descriptors and push constants to the
// Program's roots and runs the grid on the machine (simt/workgroup_runner.h).
#include "spirv_exec/compute_runner.h"

#include <algorithm>
#include <vector>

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
  std::vector<std::vector<RootView>> array_elements(p.roots.size());  // per descriptor array root
  auto view_of = [&](const RootInfo& info, uint32_t element) {
    const simt::DescriptorSetContents* set = info.set < simt::kMaxBoundDescriptorSets ? request.resources.sets[info.set] : nullptr;
    const simt::Descriptor* d = set ? set->Find(info.binding, element) : nullptr;
    if (d == nullptr || d->kind == simt::DescriptorKind::kNone || d->buffer.data == nullptr) return RootView{};
    return RootView{d->buffer.data, d->buffer.size, 0, info.writable};
  };
  for (size_t r = 0; r < p.roots.size(); ++r) {
    const RootInfo& info = p.roots[r];
    if (info.kind == RootKind::kDescriptor) {
      launch.bound_roots[r] = view_of(info, info.element);
    } else if (info.kind == RootKind::kDescriptorArray) {
      // The elements bound now: a variable-count binding's allocated count, at most the
      // declared one; unwritten elements stay empty (partially bound: null descriptors).
      const simt::DescriptorSetContents* set = info.set < simt::kMaxBoundDescriptorSets ? request.resources.sets[info.set] : nullptr;
      uint64_t count = set != nullptr && info.binding < set->bindings.size() ? set->bindings[info.binding].size() : 0;
      if (info.element != 0) count = std::min<uint64_t>(count, info.element);
      count = std::min<uint64_t>(count, kMaxDescriptorArrayElements);
      std::vector<RootView>& elements = array_elements[r];
      elements.resize(count);
      for (uint32_t e = 0; e < count; ++e) elements[e] = view_of(info, e);
      RootView array;
      array.elements = elements.data();
      array.element_count = count;
      launch.bound_roots[r] = array;
    } else if (info.kind == RootKind::kPushConstant) {
      launch.bound_roots[r] = RootView{const_cast<std::byte*>(request.resources.push_constants.data()),
                                       request.resources.push_constants.size(), 0, false};
    }
  }
  const simt::GridResult grid = simt::RunGrid(launch);
  result.fault = grid.fault;
  result.stats.warp_instructions = grid.warp_instructions;
  result.stats.lane_instructions = grid.lane_instructions;
  result.stats.peak_workgroup_warp_instructions = grid.peak_workgroup_warp_instructions;
  result.stats.warps_per_workgroup = p.warps_per_workgroup;
  result.stats.invocations = request.group_count.Volume() * p.info.workgroup_size.Volume();
  return result;
}

}  // namespace vksim::spirv_exec
