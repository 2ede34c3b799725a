// Runs a grid of workgroups on the machine: workgroups spread over worker threads
// (simt/grid_scheduler.h); inside a workgroup, its warps are stepped on one thread. A warp stops only at a workgroup
// barrier, at its end, or on a fault, so a shader without barriers runs each warp to the end
// in one go and pays nothing for barriers. Per-thread state (register files, arenas, root
// tables) is created once per dispatch and reused for every workgroup the thread runs.
#include "simt/workgroup_runner.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cstring>
#include <memory>
#include <mutex>

#include "simt/builtins.h"
#include "simt/grid_scheduler.h"
#include "simt/warp.h"

namespace vksim::simt {
namespace {

struct DispatchContext {
  const Kernel* program = nullptr;
  const GridLaunch* request = nullptr;
  Dim3 total_groups;  // NumWorkgroups
  std::vector<RootView> descriptor_roots;  // resolved once; per-thread roots are added later
  std::atomic<uint64_t> instructions{0};
  uint64_t budget = 0;            // warp instructions for the whole dispatch
  uint64_t workgroup_budget = 0;  // warp instructions for one workgroup
  bool fault_on_out_of_bounds = false;
};

// Register files are 64-byte aligned (vector loads); the aligned new needs the aligned delete.
struct AlignedDelete {
  void operator()(std::byte* p) const { operator delete[](p, std::align_val_t{64}); }
};

// Cache-line aligned: each worker writes its counters once per workgroup, and two workers'
// states side by side in one vector must not share a line (false sharing).
struct alignas(64) WorkerState {
  bool ready = false;
  std::unique_ptr<std::byte[], AlignedDelete> registers;  // all warps' register files (+ scratch)
  std::unique_ptr<std::byte[]> invocation_arena;
  std::unique_ptr<std::byte[]> workgroup_arena;
  std::vector<Warp> warps;
  std::vector<RootView> roots;  // warps x program roots
  Fault fault;
  uint64_t instructions = 0;
  uint64_t lane_instructions = 0;
  uint64_t peak_workgroup_instructions = 0;
  // Instructions this worker ran that the dispatch's shared counter has not heard of yet: the
  // counter (one cache line every worker writes) is told in batches, not once per workgroup.
  uint64_t unreported = 0;
};

// Warp instructions a batch of workgroups may run before the shared counter is told.
constexpr uint64_t kInstructionReportBatch = uint64_t{1} << 16;

// The dispatch's instructions as this worker knows them: the shared count plus its own unreported
// ones (exact with one worker; with several, others' last batches may be missing).
uint64_t DispatchInstructionsUsed(const DispatchContext& ctx, const WorkerState& ws) {
  return ctx.instructions.load(std::memory_order_relaxed) + ws.unreported;
}

// Adds `count` instructions to the dispatch's; returns the dispatch's total as the worker knows
// it (DispatchInstructionsUsed). The shared counter is told when the batch is full or when the
// total passes the budget, so an overrun is always seen by the shared count.
uint64_t ReportInstructions(DispatchContext& ctx, WorkerState& ws, uint64_t count) {
  ws.unreported += count;
  const uint64_t known = DispatchInstructionsUsed(ctx, ws);
  if (ws.unreported < kInstructionReportBatch && known <= ctx.budget) return known;
  const uint64_t batch = ws.unreported;
  ws.unreported = 0;
  return ctx.instructions.fetch_add(batch, std::memory_order_relaxed) + batch;
}

void PrepareWorker(const DispatchContext& ctx, WorkerState& ws) {
  const Kernel& p = *ctx.program;
  const uint32_t warps = p.warps_per_workgroup, width = p.width;
  const size_t file_bytes = size_t{p.register_bytes} + p.scratch_bytes;
  ws.registers.reset(new (std::align_val_t{64}) std::byte[file_bytes * warps]);
  const size_t arena_per_warp = std::max<size_t>(8, p.invocation_bytes * width);
  ws.invocation_arena.reset(new std::byte[arena_per_warp * warps]());
  ws.workgroup_arena.reset(new std::byte[std::max<uint64_t>(16, p.workgroup_bytes)]());
  ws.warps.assign(warps, Warp{});
  ws.roots.assign(size_t{warps} * p.roots.size(), RootView{});
  for (uint32_t k = 0; k < warps; ++k) {
    std::byte* regs = ws.registers.get() + file_bytes * k;
    std::memcpy(regs, p.constant_image.data(), p.constant_image.size());
    std::byte* arena = ws.invocation_arena.get() + arena_per_warp * k;
    RootView* roots = &ws.roots[size_t{k} * p.roots.size()];
    for (size_t r = 0; r < p.roots.size(); ++r) {
      const RootInfo& info = p.roots[r];
      switch (info.kind) {
        case RootKind::kNull: break;
        case RootKind::kBinding:
        case RootKind::kBindingArray:
        case RootKind::kParameter: roots[r] = ctx.descriptor_roots[r]; break;
        case RootKind::kWorkgroup:
          roots[r] = RootView{ws.workgroup_arena.get() + info.offset, info.size, 0, true};
          break;
        case RootKind::kInvocation:
          roots[r] = RootView{arena + info.offset, info.size, p.invocation_bytes, info.writable};
          break;
      }
    }
    Warp& w = ws.warps[k];
    w.program = &p;
    w.regs = regs;
    w.scratch = regs + p.register_bytes;
    w.roots = roots;
    w.root_count = static_cast<uint32_t>(p.roots.size());
    w.addresses = ctx.request->addresses;
    w.width = width;
    w.observer = ctx.request->observer;
    w.fault_on_out_of_bounds = ctx.fault_on_out_of_bounds;
    w.fault = &ws.fault;
    w.pending.reserve(16);
    w.frames.reserve(8);
  }
  ws.ready = true;
}

// Each lane's builtin values in its input memory, for shaders that index builtins dynamically.
void FillBuiltins(const DispatchContext& ctx, const Warp& w, std::byte* arena) {
  const Kernel& p = *ctx.program;
  const BuiltinContext bctx{p.workgroup_size, w.id.workgroup, ctx.total_groups, w.id.warp,
                            p.warps_per_workgroup, p.width};
  for (const BuiltinInput& b : p.builtins) {
    const Builtin builtin = b.builtin;
    for (uint32_t l = 0; l < p.width && LaneIsSet(w.launched, l); ++l) {
      uint32_t v[4] = {0, 0, 0, 0};
      const uint32_t n = BuiltinComponents(builtin);
      for (uint32_t c = 0; c < n; ++c) v[c] = BuiltinValue(builtin, c, bctx, l);
      std::memcpy(arena + size_t{l} * p.invocation_bytes + b.offset, v, n * sizeof(uint32_t));
    }
  }
}

// Which watchdog budget ran out, and the variable that raises it.
std::string BudgetReport(const DispatchContext& ctx, bool workgroup) {
  if (workgroup) {
    return "the workgroup ran past its instruction budget of " + std::to_string(ctx.workgroup_budget) +
           " warp instructions (" + std::to_string(ctx.workgroup_budget / ctx.program->warps_per_workgroup) +
           " per warp; set VKSIM_WORKGROUP_BUDGET to raise it): an endless loop?";
  }
  return "the dispatch ran past its instruction budget of " + std::to_string(ctx.budget) +
         " warp instructions (set VKSIM_INSTRUCTION_BUDGET to raise it): an endless loop?";
}

// A warp at the start of the entry point with the lanes (the lowest ones of the warp) and
// may-store mask given, its watchdog limit, and the kernel's invocation-memory initializers
// copied into each launched lane of `arena`.
void LaunchWarp(const DispatchContext& ctx, Warp& w, LaneMask launched, LaneMask may_store, uint64_t limit,
                WarpId id, std::byte* arena) {
  const Kernel& p = *ctx.program;
  const uint32_t lanes = static_cast<uint32_t>(std::bit_width(launched));
  w.launched = launched;
  w.lanes = lanes;
  w.active = launched;
  w.may_store = may_store;
  w.exited = 0;
  w.pc = p.entry_pc;
  w.state = WarpState::kRunning;
  w.pending.clear();
  w.frames.clear();
  w.pending_base = 0;
  w.instructions = 0;
  w.lane_instructions = 0;
  w.instruction_limit = limit;
  w.id = id;
  w.dispatch_groups = ctx.total_groups;
  for (const auto& [offset, bytes] : p.invocation_initializers) {
    for (uint32_t l = 0; l < lanes; ++l) std::memcpy(arena + size_t{l} * p.invocation_bytes + offset, bytes.data(), bytes.size());
  }
}

// What the observer hears of a launch.
LaunchInfo DescribeLaunch(const Kernel& p, uint64_t id, const char* label, Dim3 base, Dim3 count) {
  LaunchInfo info;
  info.id = id;
  info.label = label;
  info.base_group = base;
  info.group_count = count;
  info.workgroup_size = p.workgroup_size;
  info.warp_width = p.width;
  info.warps_per_workgroup = p.warps_per_workgroup;
  return info;
}

bool RunWorkgroup(DispatchContext& ctx, WorkerState& ws, const Dim3& group) {
  const Kernel& p = *ctx.program;
  const uint32_t width = p.width;
  const uint64_t invocations = p.workgroup_size.Volume();
  // Initializers and the fill of uninitialized workgroup memory (kernel.h).
  if (p.workgroup_bytes > 0 && p.workgroup_image.size() == p.workgroup_bytes) {
    std::memcpy(ws.workgroup_arena.get(), p.workgroup_image.data(), p.workgroup_bytes);
  } else if (p.workgroup_bytes > 0) {
    std::memset(ws.workgroup_arena.get(), static_cast<int>(kUninitializedWorkgroupByte), p.workgroup_bytes);
  }
  // The watchdog: the workgroup may run its own budget, or what is left of the dispatch's
  // when that is less (then the dispatch's budget is the one named when it runs out).
  const uint64_t used = DispatchInstructionsUsed(ctx, ws);
  const uint64_t dispatch_left = used >= ctx.budget ? 0 : ctx.budget - used;
  const uint64_t limit = std::min(dispatch_left, ctx.workgroup_budget);
  const size_t arena_per_warp = std::max<size_t>(8, p.invocation_bytes * width);
  for (uint32_t k = 0; k < p.warps_per_workgroup; ++k) {
    Warp& w = ws.warps[k];
    const uint64_t first = uint64_t{k} * width;
    const uint32_t lanes = static_cast<uint32_t>(std::min<uint64_t>(width, invocations - first));
    std::byte* arena = ws.invocation_arena.get() + arena_per_warp * k;
    LaunchWarp(ctx, w, FullMask(lanes), FullMask(lanes), limit, WarpId{group, k}, arena);
    if (p.builtins_in_memory) FillBuiltins(ctx, w, arena);
  }
  bool faulted = false;
  // The watchdog counts the whole workgroup: each warp may run only what the others left.
  uint64_t remaining = limit;
  for (;;) {
    bool any_at_barrier = false, any_done = false;
    for (uint32_t k = 0; k < p.warps_per_workgroup; ++k) {
      Warp& w = ws.warps[k];
      if (w.state == WarpState::kDone) {
        any_done = true;
        continue;
      }
      const uint64_t before = w.instructions;
      w.instruction_limit = before + remaining;
      RunWarp(w);
      remaining -= std::min(remaining, w.instructions - before);
      if (w.state == WarpState::kFaulted) {
        faulted = true;
        break;
      }
      if (w.state == WarpState::kAtBarrier) any_at_barrier = true;
      if (w.state == WarpState::kDone) any_done = true;
    }
    if (faulted || !any_at_barrier) break;
    // Every warp still running waits at a barrier. All invocations must reach it (Vulkan
    // requires workgroup barriers in uniform control flow); invocations that returned or
    // that wait elsewhere never will, which on hardware is a hang: report it as a deadlock.
    for (uint32_t k = 0; k < p.warps_per_workgroup && !faulted; ++k) {
      Warp& w = ws.warps[k];
      if (w.state != WarpState::kAtBarrier) continue;
      const LaneMask missing = w.launched & ~w.active;
      if (any_done || missing != 0) {
        const uint32_t lane = static_cast<uint32_t>(std::countr_zero(w.active | (LaneMask{1} << 63)));
        const Instr& at = p.code[w.pc - 1];
        RaiseFault(w, at, FaultKind::kBarrierDeadlock, lane,
                   any_done ? "a workgroup barrier is waited for while other invocations of the workgroup "
                              "have finished and can never arrive (barrier in non-uniform control flow?)"
                            : "a workgroup barrier is reached by only some lanes of a warp; the others "
                              "returned or wait elsewhere and can never arrive (barrier in non-uniform "
                              "control flow?)");
        faulted = true;
      }
    }
    if (faulted) break;
  }
  uint64_t total = 0;
  for (uint32_t k = 0; k < p.warps_per_workgroup; ++k) {
    total += ws.warps[k].instructions;
    ws.lane_instructions += ws.warps[k].lane_instructions;
  }
  ws.instructions += total;
  ws.peak_workgroup_instructions = std::max(ws.peak_workgroup_instructions, total);
  const uint64_t after = ReportInstructions(ctx, ws, total);
  const bool over_workgroup_budget = limit == ctx.workgroup_budget && limit < dispatch_left;
  if (faulted && ws.fault.kind == FaultKind::kInstructionBudgetExceeded) {
    ws.fault.detail = BudgetReport(ctx, over_workgroup_budget);
  } else if (!faulted && after > ctx.budget) {
    ws.fault.kind = FaultKind::kInstructionBudgetExceeded;
    ws.fault.shader = p.name;
    ws.fault.entry_point = p.entry_point;
    ws.fault.workgroup = group;
    ws.fault.detail = BudgetReport(ctx, false);
    faulted = true;
  }
  return !faulted;
}

// One warp of a WarpLaunch: lanes and masks from the launch, inputs placed into each lane's
// invocation memory, the warp run to its end, outputs copied back for every launched lane.
bool RunInvocationWarp(DispatchContext& ctx, WorkerState& ws, std::span<const InvocationSlot> inputs,
                       std::span<const InvocationSlot> outputs, std::span<WarpInvocations> warps, uint32_t index) {
  const Kernel& p = *ctx.program;
  WarpInvocations& desc = warps[index];
  Warp& w = ws.warps[0];
  const uint32_t width = p.width;
  const uint32_t lanes = static_cast<uint32_t>(std::bit_width(desc.launched));
  if (desc.launched != FullMask(lanes) || lanes > width) {
    ws.fault.kind = FaultKind::kInternal;
    ws.fault.shader = p.name;
    ws.fault.entry_point = p.entry_point;
    ws.fault.detail = "a warp launch must use the lowest lanes of the warp";
    return false;
  }
  const uint64_t used = DispatchInstructionsUsed(ctx, ws);
  std::byte* arena = ws.invocation_arena.get();
  const size_t lane_bytes = p.invocation_bytes;
  if (lane_bytes > 0) std::memset(arena, 0, lane_bytes * width);  // outputs start at zero
  LaunchWarp(ctx, w, desc.launched, desc.may_store & desc.launched, used >= ctx.budget ? 0 : ctx.budget - used,
             WarpId{Dim3{index, 0, 0}, 0}, arena);
  uint64_t base = 0;
  if (desc.place_inputs != nullptr) {
    desc.place_inputs(desc.context, arena, lane_bytes, lanes);
  } else {
    for (const InvocationSlot& slot : inputs) {
      for (uint32_t l = 0; l < lanes; ++l) {
        CopySlotValue(arena + l * lane_bytes + slot.offset, desc.inputs + base + uint64_t{l} * slot.bytes, slot.bytes);
      }
      base += uint64_t{slot.bytes} * width;
    }
  }
  if (p.builtins_in_memory) FillBuiltins(ctx, w, arena);
  RunWarp(w);
  ws.instructions += w.instructions;
  ws.lane_instructions += w.lane_instructions;
  const uint64_t after = ReportInstructions(ctx, ws, w.instructions);
  if (w.state == WarpState::kFaulted) return false;
  if (w.state == WarpState::kAtBarrier) {
    RaiseFault(w, p.code[w.pc - 1], FaultKind::kBarrierDeadlock, 0,
               "a workgroup barrier in a stage whose invocations have no workgroup");
    return false;
  }
  if (after > ctx.budget) {
    ws.fault.kind = FaultKind::kInstructionBudgetExceeded;
    ws.fault.shader = p.name;
    ws.fault.entry_point = p.entry_point;
    ws.fault.detail = "the launch ran past its instruction budget of " + std::to_string(ctx.budget) +
                      " warp instructions (set VKSIM_INSTRUCTION_BUDGET to raise it)";
    return false;
  }
  base = 0;
  if (desc.take_outputs != nullptr) {
    desc.take_outputs(desc.context, arena, lane_bytes, lanes);
  } else {
    for (const InvocationSlot& slot : outputs) {
      for (uint32_t l = 0; l < lanes; ++l) {
        CopySlotValue(desc.outputs + base + uint64_t{l} * slot.bytes, arena + l * lane_bytes + slot.offset, slot.bytes);
      }
      base += uint64_t{slot.bytes} * width;
    }
  }
  desc.kept = w.may_store & w.launched;
  return true;
}

}  // namespace

GridResult RunGrid(const GridLaunch& request) {
  GridResult result;
  if (request.kernel == nullptr) {
    result.fault.kind = FaultKind::kInternal;
    result.fault.detail = "no program";
    return result;
  }
  const Kernel& p = *request.kernel;
  const MachineConfig& machine = request.machine ? *request.machine : DefaultMachineConfig();
  DispatchContext ctx;
  ctx.program = &p;
  ctx.request = &request;
  ctx.total_groups = request.group_count;
  ctx.budget = machine.instruction_budget;
  const uint64_t per_warp = std::max<uint64_t>(1, machine.workgroup_budget_per_warp);
  ctx.workgroup_budget = per_warp > UINT64_MAX / p.warps_per_workgroup ? UINT64_MAX : per_warp * p.warps_per_workgroup;
  ctx.fault_on_out_of_bounds = machine.fault_on_out_of_bounds;
  ctx.descriptor_roots = request.bound_roots;
  ctx.descriptor_roots.resize(p.roots.size());
  const uint32_t threads = std::max(1u, machine.worker_threads);
  std::vector<WorkerState> workers(threads);
  const LaunchInfo info = DescribeLaunch(p, request.launch_id, request.label != nullptr ? request.label : "dispatch",
                                         request.base_group, request.group_count);
  if (request.observer != nullptr) request.observer->OnLaunchBegin(info);
  RunWorkgroups(request.base_group, request.group_count, threads,
                [&](const Dim3& group, uint32_t worker) {
                  WorkerState& ws = workers[std::min(worker, threads - 1)];
                  if (!ws.ready) PrepareWorker(ctx, ws);
                  if (request.observer == nullptr) return RunWorkgroup(ctx, ws, group);
                  request.observer->OnWorkgroupBegin(group);
                  const bool ok = RunWorkgroup(ctx, ws, group);
                  request.observer->OnWorkgroupEnd(group);
                  return ok;
                });
  for (WorkerState& ws : workers) {
    result.warp_instructions += ws.instructions;
    result.lane_instructions += ws.lane_instructions;
    result.peak_workgroup_warp_instructions =
        std::max(result.peak_workgroup_warp_instructions, ws.peak_workgroup_instructions);
    if (ws.fault && !result.fault) result.fault = ws.fault;
  }
  if (request.observer != nullptr) request.observer->OnLaunchEnd(info);
  return result;
}

}  // namespace vksim::simt

namespace vksim::simt {

namespace {

// The dispatch context of a warp launch (what RunWarps and a WarpSession share). `grid` is
// what the per-thread state is prepared from; it must outlive `ctx`.
void PrepareWarpContext(const WarpLaunch& launch, const MachineConfig& machine, GridLaunch& grid,
                        DispatchContext& ctx) {
  grid.kernel = launch.kernel;
  grid.bound_roots = launch.bound_roots;
  grid.addresses = launch.addresses;
  grid.observer = launch.observer;
  grid.machine = launch.machine;
  grid.group_count = Dim3{static_cast<uint32_t>(launch.warps.size()), 1, 1};
  ctx.program = launch.kernel;
  ctx.request = &grid;
  ctx.total_groups = grid.group_count;
  ctx.budget = machine.instruction_budget;
  ctx.fault_on_out_of_bounds = machine.fault_on_out_of_bounds;
  ctx.descriptor_roots = launch.bound_roots;
  ctx.descriptor_roots.resize(launch.kernel->roots.size());
}

bool IsWarpKernel(const Kernel* kernel) { return kernel != nullptr && kernel->warps_per_workgroup == 1; }

constexpr const char* kNotAWarpKernel = "a warp launch needs a kernel of one-warp workgroups";

}  // namespace

GridResult RunWarps(const WarpLaunch& launch) {
  GridResult result;
  if (!IsWarpKernel(launch.kernel)) {
    result.fault.kind = FaultKind::kInternal;
    result.fault.detail = kNotAWarpKernel;
    return result;
  }
  const Kernel& p = *launch.kernel;
  const MachineConfig& machine = launch.machine ? *launch.machine : DefaultMachineConfig();
  GridLaunch grid;
  DispatchContext ctx;
  PrepareWarpContext(launch, machine, grid, ctx);
  if (launch.warps.empty()) return result;
  const uint32_t threads = std::max(1u, machine.worker_threads);
  std::vector<WorkerState> workers(threads);
  const LaunchInfo info = DescribeLaunch(p, launch.launch_id, launch.label != nullptr ? launch.label : "warps",
                                         Dim3{0, 0, 0}, grid.group_count);
  if (launch.observer != nullptr) launch.observer->OnLaunchBegin(info);
  RunWorkgroups(Dim3{0, 0, 0}, grid.group_count, threads, [&](const Dim3& group, uint32_t worker) {
    WorkerState& ws = workers[std::min(worker, threads - 1)];
    if (!ws.ready) PrepareWorker(ctx, ws);
    if (launch.observer == nullptr) return RunInvocationWarp(ctx, ws, launch.inputs, launch.outputs, launch.warps, group.x);
    launch.observer->OnWorkgroupBegin(group);
    const bool ok = RunInvocationWarp(ctx, ws, launch.inputs, launch.outputs, launch.warps, group.x);
    launch.observer->OnWorkgroupEnd(group);
    return ok;
  });
  if (launch.observer != nullptr) launch.observer->OnLaunchEnd(info);
  for (WorkerState& ws : workers) {
    result.warp_instructions += ws.instructions;
    result.lane_instructions += ws.lane_instructions;
    if (ws.fault && !result.fault) result.fault = ws.fault;
  }
  return result;
}

struct WarpSession::State {
  WarpLaunch launch;  // without warps
  std::vector<InvocationSlot> inputs, outputs;
  const MachineConfig* machine = nullptr;
  GridLaunch grid;
  DispatchContext ctx;
  WorkerState worker;
};

WarpSession::WarpSession(const WarpLaunch& launch) : state_(std::make_unique<State>()) {
  State& s = *state_;
  s.launch = launch;
  s.launch.warps = {};
  s.inputs.assign(launch.inputs.begin(), launch.inputs.end());
  s.outputs.assign(launch.outputs.begin(), launch.outputs.end());
  s.launch.inputs = s.inputs;
  s.launch.outputs = s.outputs;
  s.machine = launch.machine ? launch.machine : &DefaultMachineConfig();
  if (IsWarpKernel(launch.kernel)) PrepareWarpContext(s.launch, *s.machine, s.grid, s.ctx);
}

WarpSession::~WarpSession() = default;

GridResult WarpSession::Run(std::span<WarpInvocations> warps) {
  State& s = *state_;
  GridResult result;
  if (!IsWarpKernel(s.launch.kernel)) {
    result.fault.kind = FaultKind::kInternal;
    result.fault.detail = kNotAWarpKernel;
    return result;
  }
  if (warps.empty()) return result;
  // Each run is a launch of its own, as RunWarps would make it: its own instruction budget,
  // counters and observer events; only the machine state is kept.
  WorkerState& ws = s.worker;
  if (!ws.ready) PrepareWorker(s.ctx, ws);
  s.ctx.instructions.store(0, std::memory_order_relaxed);
  s.ctx.total_groups = s.grid.group_count = Dim3{static_cast<uint32_t>(warps.size()), 1, 1};
  ws.unreported = 0;
  ws.instructions = 0;
  ws.lane_instructions = 0;
  ws.fault = Fault{};
  Observer* observer = s.launch.observer;
  const LaunchInfo info = DescribeLaunch(*s.launch.kernel, s.launch.launch_id,
                                         s.launch.label != nullptr ? s.launch.label : "warps", Dim3{0, 0, 0},
                                         s.grid.group_count);
  if (observer != nullptr) observer->OnLaunchBegin(info);
  for (uint32_t index = 0; index < warps.size(); ++index) {
    const Dim3 group{index, 0, 0};
    if (observer != nullptr) observer->OnWorkgroupBegin(group);
    const bool ok = RunInvocationWarp(s.ctx, ws, s.inputs, s.outputs, warps, index);
    if (observer != nullptr) observer->OnWorkgroupEnd(group);
    if (!ok) break;
  }
  if (observer != nullptr) observer->OnLaunchEnd(info);
  result.warp_instructions = ws.instructions;
  result.lane_instructions = ws.lane_instructions;
  result.fault = ws.fault;
  return result;
}

}  // namespace vksim::simt
