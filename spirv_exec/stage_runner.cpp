// The stage runner (stage_runner.h): binds a launch's descriptors and push constants to the
// Program's roots, then runs the grid (compute) or the described warps (vertex, fragment) on
// the machine.
#include "spirv_exec/stage_runner.h"

#include <algorithm>
#include <memory>
#include <string>

#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

// The views of the roots a launch binds (buffers, descriptor arrays, push constants), one per
// root of the Program; an arrayed binding's element views live here for the whole run.
struct BoundRoots {
  std::vector<RootView> views;
  std::vector<std::vector<RootView>> array_elements;  // per kBindingArray root
};

BoundRoots BindRoots(const Program& p, const BoundResources& resources) {
  BoundRoots bound;
  bound.views.assign(p.roots.size(), RootView{});
  bound.array_elements.resize(p.roots.size());
  auto set_of = [&](const RootInfo& info) {
    return info.set < kMaxBoundDescriptorSets ? resources.sets[info.set] : nullptr;
  };
  auto view_of = [&](const RootInfo& info, uint32_t element) {
    const DescriptorSetContents* set = set_of(info);
    const Descriptor* d = set ? set->Find(info.binding, element) : nullptr;
    if (d == nullptr || d->kind == DescriptorKind::kNone) return RootView{};
    if (d->kind != DescriptorKind::kStorageBuffer && d->kind != DescriptorKind::kUniformBuffer) {
      // Images, samplers, texel buffers: the root's one "byte range" is the descriptor itself,
      // which OpLoad reads the texture unit's objects from (select_image.cpp).
      return RootView{reinterpret_cast<std::byte*>(const_cast<Descriptor*>(d)), sizeof(Descriptor), 0, false};
    }
    if (d->buffer.data == nullptr) return RootView{};
    return RootView{d->buffer.data, d->buffer.size, 0, info.writable};
  };
  for (size_t r = 0; r < p.roots.size(); ++r) {
    const RootInfo& info = p.roots[r];
    switch (info.kind) {
      case RootKind::kBinding: bound.views[r] = view_of(info, info.element); break;
      case RootKind::kBindingArray: {
        // The elements bound now: a variable-count binding's allocated count, at most the
        // declared one; unwritten elements stay empty (partially bound: null descriptors).
        const DescriptorSetContents* set = set_of(info);
        uint64_t count = set != nullptr && info.binding < set->bindings.size() ? set->bindings[info.binding].size() : 0;
        if (info.element != 0) count = std::min<uint64_t>(count, info.element);
        count = std::min<uint64_t>(count, kMaxDescriptorArrayElements);
        std::vector<RootView>& elements = bound.array_elements[r];
        elements.resize(count);
        for (uint32_t e = 0; e < count; ++e) elements[e] = view_of(info, e);
        RootView array;
        array.elements = elements.data();
        array.element_count = count;
        bound.views[r] = array;
        break;
      }
      case RootKind::kParameter:
        bound.views[r] = RootView{const_cast<std::byte*>(resources.push_constants.data()), resources.push_constants.size(), 0, false};
        break;
      case RootKind::kNull:
      case RootKind::kWorkgroup:
      case RootKind::kInvocation: break;
    }
  }
  return bound;
}

std::vector<simt::InvocationSlot> MachineSlots(const std::vector<InterfaceSlot>& slots) {
  std::vector<simt::InvocationSlot> out;
  out.reserve(slots.size());
  for (const InterfaceSlot& s : slots) out.push_back(simt::InvocationSlot{s.offset, s.bytes});
  return out;
}

// What every launch of `launch` names (simt::LaunchBase) from its bound roots.
void Bind(const StageLaunch& launch, const BoundRoots& bound, simt::LaunchBase& base) {
  base.kernel = launch.program;
  base.bound_roots = bound.views;
  base.addresses = launch.resources.addresses;
  base.observer = launch.observer;
  base.machine = launch.machine;
  base.launch_id = launch.launch_id;
  base.label = launch.label;
}

void CopyRun(const simt::GridResult& run, DispatchResult& result) {
  result.fault = run.fault;
  result.stats.warp_instructions = run.warp_instructions;
  result.stats.lane_instructions = run.lane_instructions;
  result.stats.peak_workgroup_warp_instructions = run.peak_workgroup_warp_instructions;
}

}  // namespace

uint64_t InterfaceOffset(std::span<const InterfaceSlot> slots, size_t slot, uint32_t width) {
  uint64_t base = 0;
  for (size_t s = 0; s < slot && s < slots.size(); ++s) base += uint64_t{slots[s].bytes} * width;
  return base;
}

DispatchResult RunStage(const StageLaunch& launch) {
  DispatchResult result;
  if (launch.program == nullptr) {
    result.fault.kind = simt::FaultKind::kInternal;
    result.fault.detail = "no program";
    return result;
  }
  const Program& p = *launch.program;
  const BoundRoots bound = BindRoots(p, launch.resources);
  auto bind = [&](simt::LaunchBase& base) { Bind(launch, bound, base); };
  simt::GridResult run;
  if (p.info.stage == ShaderStage::kCompute) {
    simt::GridLaunch grid;
    bind(grid);
    grid.base_group = launch.base_group;
    grid.group_count = launch.group_count;
    run = simt::RunGrid(grid);
    result.stats.warps_per_workgroup = p.warps_per_workgroup;
    result.stats.invocations = launch.group_count.Volume() * p.info.workgroup_size.Volume();
  } else {
    const std::vector<simt::InvocationSlot> inputs = MachineSlots(p.info.inputs);
    const std::vector<simt::InvocationSlot> outputs = MachineSlots(p.info.outputs);
    simt::WarpLaunch warps;
    bind(warps);
    warps.inputs = inputs;
    warps.outputs = outputs;
    warps.warps = launch.warps;
    run = simt::RunWarps(warps);
    for (const StageWarp& w : launch.warps) result.stats.invocations += simt::LaneCount(w.launched);
  }
  CopyRun(run, result);
  return result;
}

struct StageSession::State {
  BoundRoots bound;
  std::vector<simt::InvocationSlot> inputs, outputs;
  std::unique_ptr<simt::WarpSession> session;
  std::string error;  // why the session cannot run (a compute program, no program)
};

StageSession::StageSession(const StageLaunch& launch) : state_(std::make_unique<State>()) {
  State& s = *state_;
  if (launch.program == nullptr) {
    s.error = "no program";
    return;
  }
  const Program& p = *launch.program;
  if (p.info.stage == ShaderStage::kCompute) {
    s.error = "a stage session runs vertex or fragment warps, not a compute grid";
    return;
  }
  s.bound = BindRoots(p, launch.resources);
  s.inputs = MachineSlots(p.info.inputs);
  s.outputs = MachineSlots(p.info.outputs);
  simt::WarpLaunch warps;
  Bind(launch, s.bound, warps);
  warps.inputs = s.inputs;
  warps.outputs = s.outputs;
  s.session = std::make_unique<simt::WarpSession>(warps);
}

StageSession::~StageSession() = default;

DispatchResult StageSession::Run(std::span<StageWarp> warps) {
  DispatchResult result;
  State& s = *state_;
  if (!s.session) {
    result.fault.kind = simt::FaultKind::kInternal;
    result.fault.detail = s.error;
    return result;
  }
  CopyRun(s.session->Run(warps), result);
  for (const StageWarp& w : warps) result.stats.invocations += simt::LaneCount(w.launched);
  return result;
}

}  // namespace vksim::spirv_exec
