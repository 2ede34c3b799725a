// The observer seam's events, in exact sequences on small shaders: launch, workgroup and warp
// begin/end with ids; every instruction with its mask; memory accesses with their space, root
// (set and binding) and offsets; a divergence with every path of an if or a switch; a
// reconvergence only where split lanes really meet (the merge block, not the other side of an
// if/else); barriers; register values after each instruction.
#include <gtest/gtest.h>

#include <map>
#include <mutex>
#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/introspection.h"
#include "tests/support/shader_runner.h"
#include "trace/memory_spaces.h"

namespace vksim::testing {
namespace {

std::string Hex(uint64_t v) {
  char text[24];
  std::snprintf(text, sizeof text, "%llx", static_cast<unsigned long long>(v));
  return text;
}

// Every event as one line of text, per warp (the launch and workgroup events under warp ~0).
class Recorder : public simt::Observer {
 public:
  explicit Recorder(const spirv_exec::ProgramDescription& program, bool registers = false, bool batches = false)
      : program_(program), registers_(registers), batches_(batches) {}

  void OnLaunchBegin(const simt::LaunchInfo& l) override {
    Add(kLaunch, "launch-begin " + std::to_string(l.id) + " " + std::string(l.label) + " groups " +
                     std::to_string(l.group_count.x) + "x" + std::to_string(l.group_count.y) + "x" +
                     std::to_string(l.group_count.z) + " warps/group " + std::to_string(l.warps_per_workgroup));
  }
  void OnLaunchEnd(const simt::LaunchInfo& l) override { Add(kLaunch, "launch-end " + std::to_string(l.id)); }
  void OnWorkgroupBegin(const simt::Dim3& g) override { Add(kLaunch, "workgroup-begin " + Group(g)); }
  void OnWorkgroupEnd(const simt::Dim3& g) override { Add(kLaunch, "workgroup-end " + Group(g)); }
  void OnWarpResume(const simt::WarpId& w) override { Add(w, "resume"); }
  void OnWarpPause(const simt::WarpId& w, simt::WarpPause why) override {
    Add(w, std::string("pause ") + (why == simt::WarpPause::kBarrier ? "barrier" : why == simt::WarpPause::kDone ? "done" : "fault"));
  }
  void OnInstruction(const simt::WarpId& w, uint32_t i, simt::LaneMask active) override {
    Add(w, "%" + std::to_string(i) + " " + Hex(active));
  }
  bool WantsInstructionBatches() const override { return batches_; }
  void OnInstructions(const simt::WarpId& w, std::span<const simt::InstructionEvent> batch) override {
    Add(w, "batch " + std::to_string(batch.size()));
    for (const simt::InstructionEvent& e : batch) OnInstruction(w, e.instruction, e.active);
  }
  bool WantsRegisters() const override { return registers_; }
  void OnRegisters(const simt::WarpId& w, uint32_t i, simt::LaneMask, const std::byte* regs) override {
    const spirv_exec::RegisterSlot& slot = program_.instructions[i].result;
    if (!slot.present || slot.leaf_sizes.size() != 1 || slot.leaf_sizes[0] != 4) return;
    uint32_t lane1 = 0;
    std::memcpy(&lane1, regs + slot.offset + 4, 4);
    Add(w, "value %" + std::to_string(i) + " lane1=" + std::to_string(lane1));
  }
  void OnMemoryAccess(const simt::WarpId& w, uint32_t i, const simt::MemoryAccess& a) override {
    std::string root = "root " + std::to_string(a.root);
    if (a.root < program_.roots.size() && program_.roots[a.root].is_binding) {
      root = "set " + std::to_string(program_.roots[a.root].set) + " binding " + std::to_string(program_.roots[a.root].binding);
    }
    std::string offsets;
    simt::ForEachLane(a.lanes, [&](uint32_t l) { offsets += (offsets.empty() ? "" : ",") + std::to_string(a.offsets[l]); });
    const char* kind = a.kind == simt::MemoryAccessKind::kLoad ? "load" : a.kind == simt::MemoryAccessKind::kStore ? "store" : "atomic";
    Add(w, std::string("memory %") + std::to_string(i) + " " + kind + " " + std::string(trace::SpaceName(a.space)) + " " +
               root + " " + std::to_string(a.bytes_per_lane) + "B " + Hex(a.lanes) + " [" + offsets + "]");
  }
  void OnBarrier(const simt::WarpId& w, uint32_t i) override { Add(w, "barrier %" + std::to_string(i)); }
  void OnDivergence(const simt::WarpId& w, uint32_t i, simt::LaneMask active,
                    std::span<const simt::LaneMask> paths) override {
    std::string p;
    for (simt::LaneMask m : paths) p += " " + Hex(m);
    Add(w, "diverge %" + std::to_string(i) + " " + Hex(active) + " ->" + p);
  }
  void OnReconvergence(const simt::WarpId& w, uint32_t i, simt::LaneMask active) override {
    Add(w, "reconverge %" + std::to_string(i) + " " + Hex(active));
  }

  // The events of one warp (or kLaunch), filtered to lines starting with one of `prefixes`.
  std::vector<std::string> Of(uint32_t warp, std::vector<std::string> prefixes = {}) {
    std::vector<std::string> out;
    for (const std::string& e : events_[warp]) {
      bool keep = prefixes.empty();
      for (const std::string& p : prefixes) keep = keep || e.rfind(p, 0) == 0;
      if (keep) out.push_back(e);
    }
    return out;
  }
  static constexpr uint32_t kLaunch = ~0u;

 private:
  static std::string Group(const simt::Dim3& g) {
    return "(" + std::to_string(g.x) + "," + std::to_string(g.y) + "," + std::to_string(g.z) + ")";
  }
  void Add(uint32_t key, std::string e) {
    std::lock_guard<std::mutex> lock(mutex_);
    events_[key].push_back(std::move(e));
  }
  void Add(const simt::WarpId& w, std::string e) { Add(w.workgroup.x * 1000 + w.warp, std::move(e)); }

  const spirv_exec::ProgramDescription& program_;
  bool registers_;
  bool batches_;
  std::mutex mutex_;
  std::map<uint32_t, std::vector<std::string>> events_;
};

struct Observed {
  ShaderRun run;
  spirv_exec::ProgramDescription program;
  std::unique_ptr<Recorder> recorder;
};

template <typename Setup>
std::unique_ptr<Observed> RunObserved(const std::string& shader, Setup&& setup, bool registers = false, bool optimize = false,
                                      bool batches = false) {
  auto o = std::make_unique<Observed>();
  o->run.shader_dir = VKSIM_TRACE_TEST_SHADER_DIR;
  o->run.optimize = optimize;
  o->run.threads = 1;
  setup(o->run);
  EXPECT_TRUE(o->run.Build(shader)) << o->run.build_error;
  if (!o->run.program) return o;
  o->program = spirv_exec::DescribeProgram(*o->run.program);
  o->recorder = std::make_unique<Recorder>(o->program, registers, batches);
  o->run.observer = o->recorder.get();
  o->run.Dispatch();
  EXPECT_FALSE(o->run.result.fault) << o->run.result.fault.Describe();
  return o;
}

// The instruction indices with `opcode`.
std::vector<uint32_t> IndicesOf(const spirv_exec::ProgramDescription& p, spv::Op opcode) {
  std::vector<uint32_t> out;
  for (const auto& i : p.instructions) {
    if (i.opcode == static_cast<uint32_t>(opcode)) out.push_back(i.index);
  }
  return out;
}

// The first instruction index on the source line whose text holds `marker`.
uint32_t FirstOnLine(const spirv_exec::ProgramDescription& p, const std::string& marker) {
  for (const auto& i : p.instructions) {
    if (p.source.LineText(i.location).find(marker) != std::string_view::npos) return i.index;
  }
  ADD_FAILURE() << "no instruction on the line of " << marker;
  return ~0u;
}

TEST(ObserverEvents, StraightLineShaderInOrder) {
  std::vector<uint32_t> data(32);
  std::vector<uint32_t> unused(1);
  auto o = RunObserved("store_lane.comp", [&](ShaderRun& r) {
    for (int b = 0; b < 3; ++b) r.Bind(unused);  // the harness binds buffer k to binding k
    r.Bind(data);
  }, false, true);
  // Launch and workgroup events with ids.
  EXPECT_EQ(o->recorder->Of(Recorder::kLaunch),
            (std::vector<std::string>{"launch-begin 0 dispatch groups 1x1x1 warps/group 1", "workgroup-begin (0,0,0)",
                                      "workgroup-end (0,0,0)", "launch-end 0"}));
  // The warp: resumed once, every instruction once in order with all lanes, one store to set 0
  // binding 3 at offsets 0, 4, ..., 124, then done.
  std::vector<std::string> expected{"resume"};
  std::string offsets;
  for (uint32_t l = 0; l < 32; ++l) offsets += (l == 0 ? "" : ",") + std::to_string(4 * l);
  for (const auto& i : o->program.instructions) {
    expected.push_back("%" + std::to_string(i.index) + " ffffffff");
    if (i.opcode == static_cast<uint32_t>(spv::Op::OpStore)) {
      expected.push_back("memory %" + std::to_string(i.index) + " store global set 0 binding 3 4B ffffffff [" +
                         offsets + "]");
    }
  }
  expected.push_back("pause done");
  EXPECT_EQ(o->recorder->Of(0), expected);
  EXPECT_EQ(IndicesOf(o->program, spv::Op::OpStore).size(), 1u);
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(data[l], l);
}

TEST(ObserverEvents, IfElseReconvergesOnlyAtItsMerge) {
  std::vector<uint32_t> data(64);
  auto o = RunObserved("half_branch.comp", [&](ShaderRun& r) { r.Bind(data); });
  const std::vector<uint32_t> branches = IndicesOf(o->program, spv::Op::OpBranchConditional);
  ASSERT_EQ(branches.size(), 1u);
  const uint32_t merge = FirstOnLine(o->program, "@merge");
  for (uint32_t warp : {0u, 1u}) {
    EXPECT_EQ(o->recorder->Of(warp, {"diverge", "reconverge"}),
              (std::vector<std::string>{"diverge %" + std::to_string(branches[0]) + " ffffffff -> 55555555 aaaaaaaa",
                                        "reconverge %" + std::to_string(merge) + " ffffffff"}))
        << "warp " << warp;
  }
}

TEST(ObserverEvents, SwitchReportsEveryTarget) {
  std::vector<uint32_t> data(32);
  auto o = RunObserved("switch4.comp", [&](ShaderRun& r) { r.Bind(data); });
  const std::vector<uint32_t> switches = IndicesOf(o->program, spv::Op::OpSwitch);
  ASSERT_EQ(switches.size(), 1u);
  EXPECT_EQ(o->recorder->Of(0, {"diverge", "reconverge"}),
            (std::vector<std::string>{"diverge %" + std::to_string(switches[0]) +
                                          " ffffffff -> 11111111 22222222 44444444 88888888",
                                      "reconverge %" + std::to_string(FirstOnLine(o->program, "@after_switch")) +
                                          " ffffffff"}));
  for (uint32_t l = 0; l < 32; ++l) EXPECT_EQ(data[l], 10 * (l % 4 + 1));
}

TEST(ObserverEvents, WorkgroupAtomicsAndBarriers) {
  std::vector<uint32_t> out(1);
  auto o = RunObserved("shared_atomic.comp", [&](ShaderRun& r) { r.Bind(out); });
  const std::vector<uint32_t> barriers = IndicesOf(o->program, spv::Op::OpControlBarrier);
  const std::vector<uint32_t> atomics = IndicesOf(o->program, spv::Op::OpAtomicIAdd);
  ASSERT_EQ(barriers.size(), 2u);
  ASSERT_EQ(atomics.size(), 1u);
  const std::vector<std::string> events = o->recorder->Of(0, {"barrier", "memory %" + std::to_string(atomics[0])});
  ASSERT_EQ(events.size(), 3u);
  EXPECT_EQ(events[0], "barrier %" + std::to_string(barriers[0]));
  EXPECT_EQ(events[1].rfind("memory %" + std::to_string(atomics[0]) + " atomic workgroup root ", 0), 0u) << events[1];
  EXPECT_NE(events[1].find(" 4B ffffffff [0,0,0,"), std::string::npos) << events[1];
  EXPECT_EQ(events[2], "barrier %" + std::to_string(barriers[1]));
  // Warp pauses: at each barrier (a one-warp workgroup does not stop there), then done.
  EXPECT_EQ(o->recorder->Of(0, {"pause", "resume"}), (std::vector<std::string>{"resume", "pause done"}));
  EXPECT_EQ(out[0], 32u);
}

TEST(ObserverEvents, RegisterValuesAfterEachInstruction) {
  std::vector<uint32_t> data(64);
  auto o = RunObserved("half_branch.comp", [&](ShaderRun& r) { r.Bind(data); }, true);
  // The value of `i * 3u` (the OpIMul on the @half line) in lane 1 is never computed there:
  // lane 1 is odd. Its `i + 7u` (the OpIAdd on @other) holds 8.
  uint32_t add = ~0u;
  for (const auto& i : o->program.instructions) {
    if (i.opcode == static_cast<uint32_t>(spv::Op::OpIAdd) &&
        o->program.source.LineText(i.location).find("@other") != std::string_view::npos) {
      add = i.index;
    }
  }
  ASSERT_NE(add, ~0u);
  const std::vector<std::string> values = o->recorder->Of(0, {"value %" + std::to_string(add) + " "});
  EXPECT_EQ(values, (std::vector<std::string>{"value %" + std::to_string(add) + " lane1=8"}));
}

// An observer that takes instruction events in batches (statistics) sees the same instructions
// in the same order as one that takes them one by one, in batches of at most kInstructionBatch,
// the last one before the warp pauses (at the barrier and at the end).
TEST(ObserverEvents, InstructionBatchesHoldTheSameInstructionsInOrder) {
  std::vector<uint32_t> one(128), batched(128);
  auto single = RunObserved("divergent_loop.comp", [&](ShaderRun& r) { r.Bind(one); r.groups = {2, 1, 1}; });
  auto batches = RunObserved("divergent_loop.comp", [&](ShaderRun& r) { r.Bind(batched); r.groups = {2, 1, 1}; },
                             false, false, true);
  EXPECT_EQ(one, batched);
  for (uint32_t warp : {0u, 1u, 1000u, 1001u}) {
    SCOPED_TRACE(warp);
    const std::vector<std::string> expected = single->recorder->Of(warp, {"%", "resume", "pause"});
    EXPECT_TRUE(single->recorder->Of(warp, {"batch"}).empty());
    const std::vector<std::string> seen = batches->recorder->Of(warp, {"%", "resume", "pause", "batch"});
    std::vector<std::string> without_batches;
    size_t batch_count = 0, expected_in_batch = 0, full_batches = 0;
    for (const std::string& e : seen) {
      if (e.rfind("batch ", 0) == 0) {
        EXPECT_EQ(expected_in_batch, 0u) << "a batch began before the last one's instructions were listed";
        expected_in_batch = std::stoul(e.substr(6));
        EXPECT_GT(expected_in_batch, 0u);
        EXPECT_LE(expected_in_batch, simt::kInstructionBatch);
        full_batches += expected_in_batch == simt::kInstructionBatch;
        ++batch_count;
        continue;
      }
      if (e[0] == '%') {
        EXPECT_GT(expected_in_batch, 0u) << "an instruction outside a batch: " << e;
        --expected_in_batch;
      } else {
        EXPECT_EQ(expected_in_batch, 0u) << e << " came before its run's last batch ended";
      }
      without_batches.push_back(e);
    }
    EXPECT_EQ(without_batches, expected);
    // Each warp runs twice (before and after the barrier); the loop fills more than one batch.
    EXPECT_GE(batch_count, 3u);
    EXPECT_GE(full_batches, 1u);
  }
}

}  // namespace
}  // namespace vksim::testing
