// Register allocation by liveness: which values of a kernel may share a slot of the per-warp
// register file (kernel.h, "Registers"), executor-independent. An executor describes one
// function: its blocks in the linear order it emits them (positions are instruction indices in
// that order), the successor edges every lane may take, and per value its slot size and the
// positions where it is written (defs) and read (uses). At one position every read happens
// before every write (a phi copy reads all its sources first; an instruction reads its operands
// before its result is complete).
//
// Liveness is the classic backward dataflow over the CFG (live-in = upward-exposed uses plus
// live-out less defs; live-out = union of the successors' live-in, iterated to a fixed point,
// loops included). Each value's live range is the hull, in the linear order, of every position
// where it is live (its defs, its uses, the first position of a block it is live into and the
// last of a block it is live out of): a superset of the exact range, so it is safe. Ranges are
// closed: a value whose last read is at position p and one written at p never share, so no
// instruction's result overlaps one of its own operands. Slots are assigned by a linear scan
// over range starts, reusing a freed slot of the same size.
//
// Why per-lane CFG liveness is exact on a SIMT warp: every handler writes registers only for
// its active lanes (inactive lanes keep their values: warp.h), so each lane's registers evolve
// as one scalar thread's would along the path that lane takes, whatever order the scheduler
// runs the lane groups in. Two values whose ranges are disjoint are never both live at one
// point of any lane's path, so the later one's writes cannot clobber the earlier one for any
// lane that still reads it. Cross-lane reads (subgroup permutes, derivatives) read other lanes
// that execute the same instruction, where the value is live too; reads of inactive lanes are
// undefined by the spec and answer the reading lane's own value (spirv_exec/select_subgroup.cpp).
//
// VKSIM_REGISTER_REUSE=off turns sharing off for every program built afterwards (one slot per
// value, as a reference to compare results and register file sizes against); "on" is the
// default. Executors read it through ReuseRegistersByDefault() each time they build a program.
//
// Every handler of every executor writes registers only for the active lanes (with all lanes
// active it may write the lanes past `launched` too): an inactive lane's slot may hold another
// value that lane still needs. warp.h's elementwise helpers are the model.
//
// A value that must keep its slot for the whole kernel (constants copied once into each pooled
// warp, anything read outside the instruction stream) is not given to this allocator.
//
// Coalescing (issue 17): an executor names the copies it would emit (a phi's incoming value into
// the phi's result, on an edge) and the allocator gives both values one slot when their exact
// live sets are disjoint, so the copy reads and writes the same slot and the executor drops it.
// The exact live set of a value is computed per position, with each position split in two: every
// read and every ordinary write happens in the first half (so a result still never shares with
// an operand), and the "late" writes in the second: a parallel copy's writes (phi copies happen
// after every read of the terminator they belong to) and the results of instructions the
// executor declares in place (each lane's operands are read before that lane's result is written,
// component by component: elementwise operations), whose result may then share a slot with an
// operand of the same size, such as `i = i + 1` with the phi of `i`. Coalesced values form a class
// that the linear scan places as one value over the hull of their ranges; the values of one
// class never interfere, so per-lane exactness (above) holds for them as for any shared slot.
// With reuse off nothing is coalesced.
#pragma once

#include <cstdint>
#include <vector>

namespace vksim::simt {

struct AllocationBlock {
  uint32_t begin = 0, end = 0;       // positions [begin, end) in the linear order
  std::vector<uint32_t> successors;  // indices into RegisterAllocationProblem::blocks
};

struct AllocationValue {
  uint32_t bytes = 0;      // the slot's size (every lane); rounded up to `alignment`
  uint32_t alignment = 1;  // a power of two
  std::vector<uint32_t> defs;  // positions where lanes write the value (fully, for those lanes)
  std::vector<uint32_t> uses;  // positions where lanes read it
  // Positions where a parallel copy writes the value after every read there (phi copies at a
  // predecessor's terminator). They count as defs for the dataflow and the ranges.
  std::vector<uint32_t> late_defs;
};

// `dst` takes `src`'s value by a copy the executor emits only if their slots differ.
struct AllocationCopy {
  uint32_t dst = 0, src = 0;  // indices into RegisterAllocationProblem::values
};

struct RegisterAllocationProblem {
  std::vector<AllocationBlock> blocks;  // blocks[0] is the entry
  std::vector<AllocationValue> values;
  uint32_t base = 0;   // the first offset to hand out (aligned for every value)
  bool reuse = true;   // false: one slot per value for the whole function (for comparison)
  // Copies to coalesce where the values allow, most important first (loop back edges).
  std::vector<AllocationCopy> copies;
  // Positions whose instruction is in place (see "Coalescing" above); sorted or not.
  std::vector<uint32_t> in_place;
};

struct LiveRange {
  uint32_t first = 0, last = 0;  // closed: [first, last]
  bool empty = true;             // never written nor read
};

struct RegisterAllocation {
  std::vector<uint32_t> offsets;  // per value: its slot's offset
  std::vector<LiveRange> ranges;  // per value
  uint32_t end = 0;               // one past the last byte handed out (>= base)
  uint32_t coalesced = 0;         // copies of problem.copies whose two values share a slot
};

// Whether VKSIM_REGISTER_REUSE asks for shared slots (read at each call, so a test can build
// both ways in one process; an invalid value is reported on stderr and the default kept).
bool ReuseRegistersByDefault();

// Each value's live range, from the dataflow described above.
std::vector<LiveRange> ComputeLiveRanges(const RegisterAllocationProblem& problem);

// A closed interval of half-positions: 2p is the first half of position p, 2p + 1 the second.
struct HalfInterval {
  uint32_t first = 0, last = 0;
};
// Each value's exact live set (see "Coalescing"), as sorted disjoint intervals.
std::vector<std::vector<HalfInterval>> ComputeExactLiveSets(const RegisterAllocationProblem& problem);

// Slots for every value: disjoint for values whose live ranges overlap (all of them when
// problem.reuse is false).
RegisterAllocation AllocateRegisters(const RegisterAllocationProblem& problem);

}  // namespace vksim::simt
