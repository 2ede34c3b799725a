// A toy executor on simt/ alone: the proof that the machine does not depend on SPIR-V. A dozen
// operations of a made-up instruction set (constants, lane ids, add, multiply, compare,
// loads and stores of 32-bit words, demote, unstructured branches, a workgroup barrier, exit)
// are assembled into a simt::Kernel by a few lines of "decoder" below and run by
// simt::RunGrid. The toy's block order is a reverse post-order of its CFG, which puts every
// branch's immediate post-dominator after both of its sides, so lanes that split reconverge
// there (the rule the PTX executor will use). The tests check divergence, reconvergence at
// the post-dominator, loops that run a different number of times per lane, the barrier
// between warps, the may-store mask, the barrier-deadlock report and the watchdog, at every
// warp width.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "simt/builtins.h"
#include "simt/control_flow.h"
#include "simt/kernel.h"
#include "simt/warp.h"
#include "simt/workgroup_runner.h"

namespace vksim::simt {
namespace {

// ---- The toy's handlers. Registers are 32-bit words; r/a/b are register byte offsets. ----
bool ToyConst(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  ForEachLane(w.active, [&](uint32_t l) { r[l] = in.aux; });
  return true;
}
bool ToyLaneId(const Instr& in, Warp& w) {  // the invocation's index in its workgroup
  const BuiltinContext ctx{w.program->workgroup_size, w.id.workgroup, w.dispatch_groups, w.id.warp,
                           w.program->warps_per_workgroup, w.width};
  uint32_t* r = w.Reg<uint32_t>(in.r);
  ForEachLane(w.active, [&](uint32_t l) { r[l] = BuiltinValue(Builtin::kLocalInvocationIndex, 0, ctx, l); });
  return true;
}
bool ToyAdd(const Instr& in, Warp& w) {
  ApplyBinary<uint32_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b) { return a + b; });
  return true;
}
bool ToyMul(const Instr& in, Warp& w) {
  ApplyBinary<uint32_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b) { return a * b; });
  return true;
}
bool ToyLess(const Instr& in, Warp& w) {  // r: a bool byte per lane
  ApplyBinary<uint8_t, uint32_t, uint32_t>(w, in, [](uint32_t a, uint32_t b) { return static_cast<uint8_t>(a < b); });
  return true;
}
// Word pointers: c is the root, a the register of word indices.
void ToyPointers(const Instr& in, Warp& w, uint64_t* ptr) {
  const uint32_t* index = w.Reg<uint32_t>(in.a);
  for (uint32_t l = 0; l < w.width; ++l) ptr[l] = (uint64_t{in.c} << kRootShift) | (uint64_t{index[l]} * 4);
}
bool ToyStore(const Instr& in, Warp& w) {  // mem[c][a] = b
  uint64_t ptr[kMaxWarpWidth];
  ToyPointers(in, w, ptr);
  const uint32_t* value = w.Reg<uint32_t>(in.b);
  ForEachLane(StoringLanes(w, ptr), [&](uint32_t l) {
    if (std::byte* dst = LaneAddress(w, ptr[l], l, 4, true)) std::memcpy(dst, &value[l], 4);
  });
  return true;
}
bool ToyLoad(const Instr& in, Warp& w) {  // r = mem[c][a]
  uint64_t ptr[kMaxWarpWidth];
  ToyPointers(in, w, ptr);
  uint32_t* r = w.Reg<uint32_t>(in.r);
  ForEachLane(w.active, [&](uint32_t l) {
    const std::byte* src = LaneAddress(w, ptr[l], l, 4, false);
    r[l] = 0;
    if (src != nullptr) std::memcpy(&r[l], src, 4);
  });
  return true;
}
bool ToyDemote(const Instr&, Warp& w) {  // the active lanes become helpers: no more stores
  w.may_store &= ~w.active;
  return true;
}

// ---- The toy's assembler ("decoder"): blocks of instructions ending in a branch or exit. ----
enum class Op { kConst, kLaneId, kAdd, kMul, kLess, kStore, kLoad, kDemote, kBarrier, kJump, kBranchIf, kExit };
struct ToyInst {
  Op op;
  uint32_t r = 0, a = 0, b = 0, imm = 0;  // registers are numbers 0..15; imm: constant or root
  std::string t, f;                       // branch targets (labels)
};
struct ToyBlock {
  std::string label;
  std::vector<ToyInst> code;
};

constexpr uint32_t kBufferRoot = 1;  // the launch binds one buffer of words
constexpr uint32_t kLocalRoot = 2;   // one word of per-invocation memory

Kernel Assemble(const std::vector<ToyBlock>& blocks, uint32_t width, uint32_t workgroup_invocations) {
  Kernel k;
  k.name = "toy";
  k.entry_point = "main";
  k.width = width;
  k.workgroup_size = Dim3{workgroup_invocations, 1, 1};
  k.warps_per_workgroup = (workgroup_invocations + width - 1) / width;
  k.register_bytes = 16 * 4 * width;
  k.roots.resize(3);
  k.roots[kBufferRoot].kind = RootKind::kBinding;
  k.roots[kBufferRoot].space = MemorySpace::kGlobal;
  k.roots[kLocalRoot].kind = RootKind::kInvocation;
  k.roots[kLocalRoot].space = MemorySpace::kInvocation;
  k.roots[kLocalRoot].size = 4;
  k.invocation_bytes = 8;
  // Block order: reverse post-order of the CFG from the first block.
  std::map<std::string, size_t> index;
  for (size_t i = 0; i < blocks.size(); ++i) index[blocks[i].label] = i;
  std::vector<uint32_t> order(blocks.size(), 0);
  std::vector<bool> seen(blocks.size(), false);
  std::vector<size_t> post;
  std::function<void(size_t)> visit = [&](size_t b) {
    seen[b] = true;
    const ToyInst& last = blocks[b].code.back();
    for (const std::string* target : {&last.f, &last.t}) {
      if (!target->empty() && !seen[index.at(*target)]) visit(index.at(*target));
    }
    post.push_back(b);
  };
  visit(0);
  for (size_t i = 0; i < post.size(); ++i) order[post[i]] = static_cast<uint32_t>(post.size() - 1 - i);
  // Code: blocks in order of appearance; branch edges are patched once every pc is known.
  std::vector<uint32_t> block_pc(blocks.size());
  struct Fixup { uint32_t edge; std::string target; };
  std::vector<Fixup> fixups;
  auto edge_to = [&](const std::string& target) {
    k.edges.push_back(Edge{});
    fixups.push_back({static_cast<uint32_t>(k.edges.size() - 1), target});
    return static_cast<uint32_t>(k.edges.size() - 1);
  };
  auto reg = [&](uint32_t r) { return r * 4 * width; };
  for (size_t bi = 0; bi < blocks.size(); ++bi) {
    block_pc[bi] = static_cast<uint32_t>(k.code.size());
    const auto length = static_cast<uint32_t>(blocks[bi].code.size());
    for (const ToyInst& t : blocks[bi].code) {
      Instr in;
      in.r = reg(t.r);
      in.a = reg(t.a);
      in.b = reg(t.b);
      in.source = static_cast<uint32_t>(k.sources.size());
      k.sources.push_back(SourceRef{0, static_cast<uint32_t>(t.op), blocks[bi].label + ": op " + std::to_string(static_cast<int>(t.op))});
      switch (t.op) {
        case Op::kConst: in.run = ToyConst; in.aux = t.imm; break;
        case Op::kLaneId: in.run = ToyLaneId; break;
        case Op::kAdd: in.run = ToyAdd; break;
        case Op::kMul: in.run = ToyMul; break;
        case Op::kLess: in.run = ToyLess; break;
        case Op::kStore: in.run = ToyStore; in.c = t.imm; break;
        case Op::kLoad: in.run = ToyLoad; in.c = t.imm; break;
        case Op::kDemote: in.run = ToyDemote; break;
        case Op::kBarrier: in.run = handlers::WorkgroupBarrier; break;
        case Op::kJump: in.run = handlers::Branch; in.a = edge_to(t.t); in.n = length; break;
        case Op::kBranchIf:  // r: the condition register
          in.run = handlers::BranchConditional;
          in.a = edge_to(t.t);
          in.b = edge_to(t.f);
          in.n = length;
          break;
        case Op::kExit: in.run = handlers::Return; in.n = length; break;
      }
      k.code.push_back(in);
    }
  }
  for (const Fixup& f : fixups) {
    k.edges[f.edge].target_pc = block_pc[index.at(f.target)];
    k.edges[f.edge].target_order = order[index.at(f.target)];
  }
  return k;
}

ToyInst Const(uint32_t r, uint32_t v) { return {Op::kConst, r, 0, 0, v, {}, {}}; }
ToyInst LaneId(uint32_t r) { return {Op::kLaneId, r, 0, 0, 0, {}, {}}; }
ToyInst Add(uint32_t r, uint32_t a, uint32_t b) { return {Op::kAdd, r, a, b, 0, {}, {}}; }
ToyInst Mul(uint32_t r, uint32_t a, uint32_t b) { return {Op::kMul, r, a, b, 0, {}, {}}; }
ToyInst Less(uint32_t r, uint32_t a, uint32_t b) { return {Op::kLess, r, a, b, 0, {}, {}}; }
ToyInst Store(uint32_t root, uint32_t index, uint32_t value) { return {Op::kStore, 0, index, value, root, {}, {}}; }
ToyInst Load(uint32_t r, uint32_t root, uint32_t index) { return {Op::kLoad, r, index, 0, root, {}, {}}; }
ToyInst Demote() { return {Op::kDemote, 0, 0, 0, 0, {}, {}}; }
ToyInst Barrier() { return {Op::kBarrier, 0, 0, 0, 0, {}, {}}; }
ToyInst Jump(std::string t) { return {Op::kJump, 0, 0, 0, 0, std::move(t), {}}; }
ToyInst BranchIf(uint32_t cond, std::string t, std::string f) { return {Op::kBranchIf, cond, 0, 0, 0, std::move(t), std::move(f)}; }
ToyInst Exit() { return {Op::kExit, 0, 0, 0, 0, {}, {}}; }

// Records what the machine reports about control flow.
class FlowObserver : public Observer {
 public:
  void OnInstruction(const WarpId&, uint32_t, LaneMask) override {}
  void OnMemoryAccess(const WarpId&, uint32_t, const MemoryAccess&) override {}
  void OnBarrier(const WarpId&, uint32_t) override { ++barriers; }
  void OnDivergence(const WarpId&, uint32_t, LaneMask, std::span<const LaneMask>) override { ++divergences; }
  void OnReconvergence(const WarpId& w, uint32_t pc, LaneMask active) override {
    if (w.warp == 0) reconvergences.emplace_back(pc, active);
  }
  int barriers = 0, divergences = 0;
  std::vector<std::pair<uint32_t, LaneMask>> reconvergences;
};

struct ToyRun {
  GridResult result;
  std::vector<uint32_t> buffer;
};

ToyRun RunToy(const Kernel& k, uint32_t words, Observer* observer = nullptr, uint64_t budget = uint64_t{1} << 32) {
  ToyRun run;
  run.buffer.assign(words, 0xdeadbeef);
  MachineConfig machine;
  machine.warp_width = k.width;
  machine.worker_threads = 1;
  machine.instruction_budget = budget;
  GridLaunch launch;
  launch.kernel = &k;
  launch.bound_roots.assign(k.roots.size(), RootView{});
  launch.bound_roots[kBufferRoot] = RootView{reinterpret_cast<std::byte*>(run.buffer.data()), words * 4ull, 0, true};
  launch.observer = observer;
  launch.machine = &machine;
  run.result = RunGrid(launch);
  return run;
}

class ToyExecutorTest : public ::testing::TestWithParam<uint32_t> {};

// if (lane < 3) x = lane * 10 else x = lane + 100; buffer[lane] = x, after the join.
TEST_P(ToyExecutorTest, DivergentLanesReconvergeAtThePostDominator) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble({{"entry", {LaneId(0), Const(1, 3), Less(2, 0, 1), BranchIf(2, "small", "large")}},
                             {"small", {Const(3, 10), Mul(4, 0, 3), Jump("join")}},
                             {"large", {Const(3, 100), Add(4, 0, 3), Jump("join")}},
                             {"join", {Store(kBufferRoot, 0, 4), Exit()}}},
                            width, width);
  FlowObserver observer;
  const ToyRun run = RunToy(k, width, &observer);
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t l = 0; l < width; ++l) EXPECT_EQ(run.buffer[l], l < 3 ? l * 10 : l + 100) << "lane " << l;
  EXPECT_EQ(observer.divergences, 1);
  // Every lane is together again exactly once, at the join block: the post-dominator. Running
  // the other side ("large") after "small" is no reconvergence, and is not reported as one.
  const uint32_t join_pc = 4 + 3 + 3;
  EXPECT_EQ(observer.reconvergences, (std::vector<std::pair<uint32_t, LaneMask>>{{join_pc, FullMask(width)}}));
}

// An unstructured CFG: "b" jumps into the middle of the other side's path, so the two sides
// share a block before the common post-dominator; no merge block is declared anywhere.
//   entry -> (lane even) a : b;  a -> c;  b -> (lane < 4) c : d;  c -> d;  d: store
TEST_P(ToyExecutorTest, UnstructuredBranchesMeetWhereTheirPathsJoin) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble(
      {{"entry", {LaneId(0), Const(1, 2), Const(5, 0), Const(6, 1), Const(7, 4),
                  // even = (lane * 2^31) < 1, i.e. lane's lowest bit is 0
                  Const(8, 0x80000000u), Mul(9, 0, 8), Less(2, 9, 6), BranchIf(2, "a", "b")}},
       {"a", {Const(5, 1000), Jump("c")}},
       {"b", {Less(3, 0, 7), Const(5, 2000), BranchIf(3, "c", "d")}},
       {"c", {Add(5, 5, 6), Jump("d")}},
       {"d", {Add(10, 5, 0), Store(kBufferRoot, 0, 10), Exit()}}},
      width, width);
  const ToyRun run = RunToy(k, width);
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t l = 0; l < width; ++l) {
    const uint32_t expected = l % 2 == 0 ? 1000 + 1 + l : (l < 4 ? 2000 + 1 + l : 2000 + l);
    EXPECT_EQ(run.buffer[l], expected) << "lane " << l;
  }
}

// Lane l runs the loop body l times: sum = 0 + 1 + ... + (l - 1); lanes leave one by one.
TEST_P(ToyExecutorTest, LoopsRunUntilEveryLaneHasLeft) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble({{"entry", {LaneId(0), Const(1, 0), Const(2, 0), Const(6, 1), Jump("header")}},
                             {"header", {Less(3, 1, 0), BranchIf(3, "body", "exit")}},
                             {"body", {Add(2, 2, 1), Add(1, 1, 6), Jump("header")}},
                             {"exit", {Store(kBufferRoot, 0, 2), Exit()}}},
                            width, width);
  const ToyRun run = RunToy(k, width);
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t l = 0; l < width; ++l) EXPECT_EQ(run.buffer[l], l == 0 ? 0 : l * (l - 1) / 2) << "lane " << l;
}

// Two warps: each invocation stores its id, waits at the barrier, then reads the id stored by
// the invocation mirrored across the workgroup (in the other warp) and stores it after.
TEST_P(ToyExecutorTest, BarrierOrdersStoresBetweenWarps) {
  const uint32_t width = GetParam();
  const uint32_t n = 2 * width;
  const Kernel k = Assemble({{"entry", {LaneId(0), Add(1, 0, 0), Const(2, 1000), Add(3, 0, 2),
                                        Store(kBufferRoot, 0, 3), Barrier(),
                                        // mirrored = n - 1 - lane, computed as (n - 1) + lane * (2^32 - 1)
                                        Const(4, n - 1), Const(5, 0xffffffffu), Mul(6, 0, 5), Add(7, 4, 6),
                                        Load(8, kBufferRoot, 7), Const(9, n), Add(10, 0, 9),
                                        Store(kBufferRoot, 10, 8), Exit()}}},
                            width, n);
  FlowObserver observer;
  const ToyRun run = RunToy(k, 2 * n, &observer);
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t i = 0; i < n; ++i) {
    EXPECT_EQ(run.buffer[i], 1000 + i);
    EXPECT_EQ(run.buffer[n + i], 1000 + (n - 1 - i)) << "invocation " << i;
  }
  EXPECT_EQ(observer.barriers, 2);
}

// Lanes demoted to helpers keep running (their invocation memory works) but their stores to
// the buffer are dropped.
TEST_P(ToyExecutorTest, LanesThatMayNotStoreLeaveSharedMemoryAlone) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble({{"entry", {LaneId(0), Const(1, 2), Const(9, 0), Store(kLocalRoot, 9, 0), Less(2, 0, 1),
                                        BranchIf(2, "demote", "join")}},
                             {"demote", {Demote(), Jump("join")}},
                             {"join", {Load(3, kLocalRoot, 9), Const(4, 7), Add(5, 3, 4), Store(kBufferRoot, 0, 5), Exit()}}},
                            width, width);
  const ToyRun run = RunToy(k, width);
  ASSERT_FALSE(run.result.fault) << run.result.fault.Describe();
  for (uint32_t l = 0; l < width; ++l) EXPECT_EQ(run.buffer[l], l < 2 ? 0xdeadbeefu : l + 7) << "lane " << l;
}

// A barrier that only some lanes reach can never complete: a deadlock report, not a hang.
TEST_P(ToyExecutorTest, BarrierInDivergentCodeIsReportedAsADeadlock) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble({{"entry", {LaneId(0), Const(1, 1), Less(2, 0, 1), BranchIf(2, "wait", "done")}},
                             {"wait", {Barrier(), Jump("done")}},
                             {"done", {Exit()}}},
                            width, 2 * width);
  const ToyRun run = RunToy(k, 1);
  EXPECT_EQ(run.result.fault.kind, FaultKind::kBarrierDeadlock) << run.result.fault.Describe();
  EXPECT_EQ(run.result.fault.entry_point, "main");
}

// An endless loop stops at the instruction budget with a report naming the watchdog.
TEST_P(ToyExecutorTest, WatchdogStopsAnEndlessLoop) {
  const uint32_t width = GetParam();
  const Kernel k = Assemble({{"entry", {Const(1, 0), Const(2, 1), Jump("spin")}},
                             {"spin", {Add(1, 1, 2), Jump("spin")}}},
                            width, width);
  const ToyRun run = RunToy(k, 1, nullptr, 10000);
  EXPECT_EQ(run.result.fault.kind, FaultKind::kInstructionBudgetExceeded) << run.result.fault.Describe();
  EXPECT_NE(run.result.fault.instruction.find("spin"), std::string::npos) << run.result.fault.Describe();
  EXPECT_LE(run.result.warp_instructions, 10000u + 2);
}

INSTANTIATE_TEST_SUITE_P(WarpWidths, ToyExecutorTest, ::testing::Values(4u, 8u, 16u, 32u, 64u),
                         [](const ::testing::TestParamInfo<uint32_t>& param) { return "warp" + std::to_string(param.param); });

}  // namespace
}  // namespace vksim::simt
