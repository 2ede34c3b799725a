// Control flow on a warp: the scheduler of waiting lane groups, branches, switches, calls,
// returns, termination and barriers, and the handler loop that runs a warp. The rules for
// lane masks are in warp.h; the block order they rely on comes from the executor (SPIR-V: a
// topological order of each function's structured CFG, back edges removed, each loop's
// continue construct before its merge, built in spirv_exec/program_builder.cpp).
#include <algorithm>
#include <cstring>
#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "simt/control_flow.h"
#include "simt/warp.h"

namespace vksim::simt {
namespace {

// Lanes `mask` will run block (order, pc) next; merges with lanes already waiting there.
void Schedule(Warp& w, uint32_t order, uint32_t pc, LaneMask mask) {
  auto& p = w.pending;
  size_t i = p.size();
  while (i > w.pending_base && p[i - 1].order < order) --i;
  if (i > w.pending_base && p[i - 1].order == order) {
    p[i - 1].mask |= mask;
    p[i - 1].joined = true;
    return;
  }
  p.insert(p.begin() + static_cast<std::ptrdiff_t>(i), PendingEntry{order, pc, mask, false});
}

// Picks the next group of lanes to run; returns false when the warp has nothing left to run.
bool Resume(Warp& w) {
  for (;;) {
    if (w.pending.size() > w.pending_base) {
      const PendingEntry e = w.pending.back();
      w.pending.pop_back();
      if (w.observer != nullptr && e.joined) w.observer->OnReconvergence(w.id, e.pc, e.mask);
      w.active = e.mask;
      w.pc = e.pc;
      return true;
    }
    if (w.frames.empty()) {
      w.active = 0;
      w.state = WarpState::kDone;
      return false;
    }
    // Every lane of the call has returned (or was terminated): back to the caller.
    const Frame f = w.frames.back();
    w.frames.pop_back();
    w.pending_base = f.pending_base;
    w.active = f.returned;
    w.pc = f.return_pc;
    if (w.active != 0) return true;
  }
}

void CopyPhis(Warp& w, const Edge& e, LaneMask mask) {
  if (e.copy_count == 0) return;
  const Kernel& p = *w.program;
  const PhiCopy* copies = &p.phi_copies[e.first_copy];
  if (!e.copies_overlap) {
    for (uint32_t i = 0; i < e.copy_count; ++i) {
      CopyValue(w, copies[i].dst, copies[i].src, p.reg_layouts[copies[i].layout], mask);
    }
    return;
  }
  // Phis read each other: read every source (into scratch, at the end of the register
  // file) before writing any destination.
  uint32_t offset = p.register_bytes;
  for (uint32_t i = 0; i < e.copy_count; ++i) {
    const uint32_t bytes = p.reg_layouts[copies[i].layout].lane_bytes() * w.width;
    std::memcpy(w.regs + offset, w.regs + copies[i].src, bytes);
    offset += bytes;
  }
  offset = p.register_bytes;
  for (uint32_t i = 0; i < e.copy_count; ++i) {
    const RegLayout& layout = p.reg_layouts[copies[i].layout];
    CopyValue(w, copies[i].dst, offset, layout, mask);
    offset += layout.lane_bytes() * w.width;
  }
}

}  // namespace

// Bit l set where the bool byte of lane l is 1.
LaneMask Ballot(const uint8_t* bools, uint32_t width) {
  LaneMask t = 0;
  uint32_t l = 0;
#if defined(__SSE2__)
  for (; l + 16 <= width; l += 16) {
    const __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(bools + l));
    const auto bits = static_cast<uint32_t>(_mm_movemask_epi8(_mm_cmpgt_epi8(v, _mm_setzero_si128())));
    t |= LaneMask{bits} << l;
  }
#endif
  for (; l < width; ++l) t |= LaneMask{bools[l] & 1u} << l;
  return t;
}

namespace {

bool CountBlock(Warp& w, const Instr& in) {
  w.instructions += in.n;
  w.lane_instructions += uint64_t{in.n} * LaneCount(w.active);
  return w.instructions <= w.instruction_limit;
}

bool BudgetExceeded(Warp& w, const Instr& in) {
  return RaiseFault(w, in, FaultKind::kInstructionBudgetExceeded,
                    static_cast<uint32_t>(std::countr_zero(w.active | 1)),
                    "the dispatch ran past its instruction budget (" +
                        std::to_string(w.instruction_limit) +
                        " warp instructions; set VKSIM_INSTRUCTION_BUDGET to raise it): an "
                        "endless loop?");
}

bool TakeEdge(Warp& w, const Edge& e) {
  CopyPhis(w, e, w.active);
  if (w.pending.size() == w.pending_base) {
    w.pc = e.target_pc;
    return true;
  }
  Schedule(w, e.target_order, e.target_pc, w.active);
  return Resume(w);
}

bool Split(Warp& w, const Instr& in, const Edge& taken, const Edge& other, LaneMask t) {
  (void)in;
  const LaneMask f = w.active & ~t;
  if (w.observer != nullptr) {
    const LaneMask paths[2] = {t, f};
    w.observer->OnDivergence(w.id, w.pc - 1, w.active, paths);
  }
  CopyPhis(w, taken, t);
  CopyPhis(w, other, f);
  Schedule(w, taken.target_order, taken.target_pc, t);
  Schedule(w, other.target_order, other.target_pc, f);
  return Resume(w);
}

}  // namespace

// dst[l] = src[l] where sel[l], for `width` elements of T.
template <typename T>
void BlendLanes(std::byte* dst_bytes, const std::byte* src_bytes, const uint8_t* sel, uint32_t width) {
  T* __restrict d = reinterpret_cast<T*>(dst_bytes);
  const T* __restrict s = reinterpret_cast<const T*>(src_bytes);
  for (uint32_t l = 0; l < width; ++l) d[l] = Blend<T>(sel[l], s[l], d[l]);
}

bool RaiseFault(Warp& w, const Instr& in, FaultKind kind, uint32_t lane, std::string detail) {
  w.state = WarpState::kFaulted;
  if (w.fault != nullptr && !*w.fault) {
    const Kernel& p = *w.program;
    Fault& f = *w.fault;
    f.kind = kind;
    f.shader = p.name;
    f.entry_point = p.entry_point;
    f.instruction_index = static_cast<uint32_t>(&in - p.code.data());
    if (in.source < p.sources.size()) f.instruction = p.sources[in.source].text;
    f.workgroup = w.id.workgroup;
    f.warp = w.id.warp;
    f.lane = lane;
    f.detail = std::move(detail);
  }
  return false;
}

void CopyValue(Warp& w, uint32_t dst, uint32_t src, const RegLayout& layout, LaneMask mask) {
  const uint32_t width = w.width;
  if (mask == w.launched) {
    // Register slots never overlap; most values are a few 16-byte blocks, which an inline
    // loop copies faster than a call to memcpy.
    const size_t bytes = size_t{layout.lane_bytes()} * width;
    std::byte* __restrict d = w.regs + dst;
    const std::byte* __restrict s = w.regs + src;
    if (bytes % 64 == 0 && bytes <= 4096) {
      for (size_t i = 0; i < bytes; i += 64) std::memcpy(d + i, s + i, 64);
    } else if (bytes % 16 == 0 && bytes <= 1024) {
      for (size_t i = 0; i < bytes; i += 16) std::memcpy(d + i, s + i, 16);
    } else {
      std::memcpy(d, s, bytes);
    }
    return;
  }
  // Some lanes: a per-lane select over each leaf, typed by its size so it vectorizes.
  uint8_t sel[kMaxWarpWidth];
  ExpandMask(mask, width, sel);
  const size_t leaves = layout.leaf_sizes.size();
  for (size_t k = 0; k < leaves; ++k) {
    const uint32_t base = layout.prefix[k] * width;
    switch (layout.leaf_sizes[k]) {
      case 1: BlendLanes<uint8_t>(w.regs + dst + base, w.regs + src + base, sel, width); break;
      case 2: BlendLanes<uint16_t>(w.regs + dst + base, w.regs + src + base, sel, width); break;
      case 4: BlendLanes<uint32_t>(w.regs + dst + base, w.regs + src + base, sel, width); break;
      default: BlendLanes<uint64_t>(w.regs + dst + base, w.regs + src + base, sel, width); break;
    }
  }
}

namespace {
WarpPause PauseReason(const Warp& w) {
  return w.state == WarpState::kFaulted    ? WarpPause::kFault
         : w.state == WarpState::kAtBarrier ? WarpPause::kBarrier
                                            : WarpPause::kDone;
}
}  // namespace

void RunWarp(Warp& w) {
  const Instr* code = w.program->code.data();
  w.state = WarpState::kRunning;
  if (w.observer == nullptr) {
    for (;;) {
      const Instr& in = code[w.pc++];
      if (!in.run(in, w)) return;
    }
  }
  Observer& observer = *w.observer;
  const bool registers = observer.WantsRegisters();
  // Superinstructions run as their parts, so every instruction is seen (kernel.h).
  const Handler* plain = w.program->plain_handlers.empty() ? nullptr : w.program->plain_handlers.data();
  observer.OnWarpResume(w.id);
  if (!registers && observer.WantsInstructionBatches()) {
    InstructionEvent batch[kInstructionBatch];
    uint32_t n = 0;
    for (;;) {
      batch[n] = InstructionEvent{w.pc, w.active};
      if (++n == kInstructionBatch) {
        observer.OnInstructions(w.id, std::span<const InstructionEvent>(batch, n));
        n = 0;
      }
      const uint32_t pc = w.pc++;
      const Instr& in = code[pc];
      if (!(plain != nullptr ? plain[pc] : in.run)(in, w)) break;
    }
    if (n != 0) observer.OnInstructions(w.id, std::span<const InstructionEvent>(batch, n));
    observer.OnWarpPause(w.id, PauseReason(w));
    return;
  }
  for (;;) {
    const uint32_t pc = w.pc;
    const LaneMask active = w.active;
    const Instr& in = code[pc];
    observer.OnInstruction(w.id, pc, active);
    ++w.pc;
    const bool more = (plain != nullptr ? plain[pc] : in.run)(in, w);
    if (registers) observer.OnRegisters(w.id, pc, active, w.regs);
    if (!more) break;
  }
  observer.OnWarpPause(w.id, PauseReason(w));
}

namespace handlers {

bool Branch(const Instr& in, Warp& w) {
  if (!CountBlock(w, in)) return BudgetExceeded(w, in);
  return TakeEdge(w, w.program->edges[in.a]);
}

bool BranchConditional(const Instr& in, Warp& w) {
  if (!CountBlock(w, in)) return BudgetExceeded(w, in);
  const LaneMask t = Ballot(w.Reg<uint8_t>(in.r), w.width) & w.active;
  const Edge& on_true = w.program->edges[in.a];
  const Edge& on_false = w.program->edges[in.b];
  if (t == w.active) return TakeEdge(w, on_true);
  if (t == 0) return TakeEdge(w, on_false);
  return Split(w, in, on_true, on_false, t);
}

bool Switch(const Instr& in, Warp& w) {
  if (!CountBlock(w, in)) return BudgetExceeded(w, in);
  const Kernel& p = *w.program;
  const SwitchTable& table = p.switches[in.aux];
  auto edge_of = [&](uint32_t lane) -> uint32_t {
    uint64_t v = 0;
    std::memcpy(&v, w.regs + in.r + size_t{lane} * table.selector_bytes, table.selector_bytes);
    for (size_t i = 0; i < table.values.size(); ++i) {
      if (table.values[i] == v) return table.edges[i];
    }
    return table.default_edge;
  };
  // Group the active lanes by target.
  struct Group { uint32_t edge; LaneMask mask; };
  Group groups[kMaxWarpWidth];
  uint32_t group_count = 0;
  ForEachLane(w.active, [&](uint32_t l) {
    const uint32_t e = edge_of(l);
    for (uint32_t g = 0; g < group_count; ++g) {
      if (groups[g].edge == e) {
        groups[g].mask |= LaneMask{1} << l;
        return;
      }
    }
    groups[group_count++] = Group{e, LaneMask{1} << l};
  });
  if (group_count == 1) return TakeEdge(w, p.edges[groups[0].edge]);
  if (w.observer != nullptr) {
    LaneMask paths[kMaxWarpWidth];
    for (uint32_t g = 0; g < group_count; ++g) paths[g] = groups[g].mask;
    w.observer->OnDivergence(w.id, w.pc - 1, w.active, std::span<const LaneMask>(paths, group_count));
  }
  for (uint32_t g = 0; g < group_count; ++g) {
    const Edge& e = p.edges[groups[g].edge];
    CopyPhis(w, e, groups[g].mask);
    Schedule(w, e.target_order, e.target_pc, groups[g].mask);
  }
  return Resume(w);
}

bool Return(const Instr& in, Warp& w) {
  CountBlock(w, in);
  if (w.frames.empty()) {
    w.exited |= w.active;
  } else {
    w.frames.back().returned |= w.active;
  }
  w.active = 0;
  return Resume(w);
}

bool ReturnValue(const Instr& in, Warp& w) {
  const CallSite& call = w.program->calls[w.frames.back().call];
  CopyValue(w, call.result_reg, in.a, w.program->reg_layouts[call.result_layout], w.active);
  return Return(in, w);
}

bool Terminate(const Instr& in, Warp& w) {
  CountBlock(w, in);
  w.exited |= w.active;
  w.may_store &= ~w.active;  // a terminated invocation's outputs do not count
  w.active = 0;
  return Resume(w);
}

bool Unreachable(const Instr& in, Warp& w) {
  return RaiseFault(w, in, FaultKind::kUnreachableExecuted,
                    static_cast<uint32_t>(std::countr_zero(w.active | 1)),
                    "control reached OpUnreachable");
}

bool FunctionCall(const Instr& in, Warp& w) {
  if (!CountBlock(w, in)) return BudgetExceeded(w, in);
  const Kernel& p = *w.program;
  const CallSite& call = p.calls[in.aux];
  for (const PhiCopy& arg : call.args) CopyValue(w, arg.dst, arg.src, p.reg_layouts[arg.layout], w.active);
  w.frames.push_back(Frame{w.pc, w.pending_base, 0, in.aux});
  w.pending_base = static_cast<uint32_t>(w.pending.size());
  w.pc = p.functions[call.function].entry_pc;
  return true;
}

bool WorkgroupBarrier(const Instr& in, Warp& w) {
  if (w.observer != nullptr) w.observer->OnBarrier(w.id, static_cast<uint32_t>(&in - w.program->code.data()));
  w.state = WarpState::kAtBarrier;
  return false;
}

bool SingleWarpBarrier(const Instr& in, Warp& w) {
  if (w.observer != nullptr) w.observer->OnBarrier(w.id, static_cast<uint32_t>(&in - w.program->code.data()));
  if (w.active == w.launched) return true;
  return RaiseFault(w, in, FaultKind::kBarrierDeadlock, static_cast<uint32_t>(std::countr_zero(w.active | 1)),
                    "a workgroup barrier is reached by only some invocations; the others returned or "
                    "wait elsewhere and can never arrive (barrier in non-uniform control flow?)");
}

bool Nop(const Instr&, Warp&) { return true; }

}  // namespace handlers
}  // namespace vksim::simt
