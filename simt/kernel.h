// The machine's program: the instruction encoding the SIMT machine runs and the side tables
// its control-flow handlers read (edges, switches, calls), as an executor decodes them. A
// Kernel knows nothing of the language it came from; each executor's Program derives from it
// (spirv_exec/program_internal.h) and adds what only its own handlers read. A Kernel is
// immutable after decoding and shared by every warp.
//
// Registers: every value has a slot in a per-warp register file, laid out lane-contiguous
// (structure of arrays); values never live at the same time share a slot (the executor's
// allocation by liveness, simt/register_allocation.h). A value is a list of scalar "leaves" (a vec3 has 3,
// a struct flattens recursively); leaf k of a value at byte `slot` lives at
// slot + width * prefix(k), its lanes contiguous, so an elementwise operation on a vector is
// one loop over components*width elements. Constants and variable addresses live at the start
// of the file, broadcast over lanes, copied once into each pooled warp, and keep their slots.
// Slot sharing is exact per lane because every handler writes only its active lanes (warp.h).
//
// Pointers are 64-bit per lane: (root << 48) | byte offset. A root is one binding, one
// workgroup variable or one per-invocation variable; its bounds are checked on every access.
// The offset of a pointer into any root but device addresses is 32 bits (maxStorageBufferRange
// is 2^31; arenas are smaller), and bits 32..47 above it name the element of a descriptor array
// (RootKind::kBindingArray; 0 for every other root). So a whole binding `bufs[]`, however
// many elements it has, fixed or runtime-sized, is one root, and each lane's pointer carries its
// own element: non-uniform indices cost nothing, and an index is checked against the count bound
// at dispatch time, not at decode. Offset arithmetic that would carry into the element bits (or
// borrow from them) is out of range instead (LeavesItsRoot), so no lane can step from one
// element's buffer into another's. Device addresses (kPhysicalRoot) use all 48 bits.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "simt/builtins.h"
#include "simt/dim3.h"
#include "simt/lane_mask.h"
#include "simt/machine_config.h"
#include "simt/observer.h"
#include "simt/resources.h"

namespace vksim::simt {

struct Warp;
struct Instr;

// A handler runs one instruction on a warp. It returns false when the warp must stop
// (barrier, exit, fault); control-flow handlers set warp.pc themselves.
using Handler = bool (*)(const Instr&, Warp&);

struct Instr {
  Handler run = nullptr;
  uint32_t r = 0;  // result register offset (bytes)
  uint32_t a = 0, b = 0, c = 0;  // operand register offsets, or handler-specific
  uint32_t n = 1;  // components (elementwise ops) or leaf count
  uint32_t aux = 0;  // index into a Program side table, handler-specific
  uint32_t source = 0;  // index into Program::sources, for traces and reports
};

inline constexpr uint32_t kRootShift = 48;
inline constexpr uint64_t kOffsetMask = (uint64_t{1} << kRootShift) - 1;
inline constexpr uint64_t kOutOfRangeOffset = kOffsetMask;  // never inside any root
inline constexpr uint32_t kElementShift = 32;
inline constexpr uint64_t kElementOffsetMask = (uint64_t{1} << kElementShift) - 1;
// The most elements an arrayed root (kBindingArray) may address: the element bits of an
// offset, less the all-ones value of kOutOfRangeOffset, which is never valid.
inline constexpr uint32_t kMaxRootElements = 0xffff;
static_assert(kMaxRootElements <= (kOffsetMask >> kElementShift));
// Pointers into PhysicalStorageBuffer memory (buffer device addresses) carry this root and the
// host address as offset; they are checked against the dispatch's DeviceAddressMap.
inline constexpr uint64_t kPhysicalRoot = 0xffff;

// Workgroup memory without an initializer is undefined at the start of a workgroup (Vulkan
// spec, "Shader Interfaces"). vksim fills it with this byte in every workgroup, so a result is
// deterministic but a shader that relies on zeroed shared memory without asking for it (with
// a null initializer) shows the mistake instead of passing by luck.
inline constexpr std::byte kUninitializedWorkgroupByte{0xa5};

// Whether offset `to`, computed from the offset `from` of pointer `p`, has left p's memory:
// past 48 bits for device addresses; for every other root, out of the 32-bit offset (into
// another descriptor array element, or below zero).
inline bool LeavesItsRoot(uint64_t p, uint64_t from, uint64_t to) {
  return (p >> kRootShift) == kPhysicalRoot ? to > kOffsetMask : ((to ^ from) >> kElementShift) != 0;
}

enum class RootKind : uint8_t {
  kNull,           // root 0: nothing is inside it
  kBinding,        // memory the launch binds (a buffer): set, binding, element
  kBindingArray,   // every element of an arrayed binding: set, binding; element = the declared
                   // count (0: runtime-sized, the count bound at launch)
  kParameter,      // the launch's parameter block (push constants)
  kWorkgroup,      // per workgroup, offset into the workgroup arena
  kInvocation,     // per lane: Function, Private and Input variables, in the warp arena
};

struct RootInfo {
  RootKind kind = RootKind::kNull;
  simt::MemorySpace space = simt::MemorySpace::kGlobal;
  uint32_t set = 0, binding = 0, element = 0;
  uint64_t offset = 0;  // workgroup/invocation: offset in the arena (per lane for invocation)
  uint64_t size = 0;    // workgroup/invocation: bytes
  bool writable = true;
};

// A type's register leaves (sizes in order).
struct RegLayout {
  std::vector<uint8_t> leaf_sizes;
  std::vector<uint32_t> prefix;  // prefix[k] = bytes per lane before leaf k; size leaves+1
  uint32_t lane_bytes() const { return prefix.empty() ? 0 : prefix.back(); }
};

struct PhiCopy {
  uint32_t dst, src;
  uint32_t layout;  // RegLayout index
};

struct Edge {
  uint32_t target_pc = 0;
  uint32_t target_order = 0;  // scheduling priority: lower runs first
  uint32_t first_copy = 0, copy_count = 0;
  bool copies_overlap = false;  // a phi reads another phi of the same block: copy via scratch
};

struct SwitchTable {
  uint32_t selector_bytes = 4;
  uint32_t default_edge = 0;
  std::vector<uint64_t> values;
  std::vector<uint32_t> edges;
};

struct FunctionInfo {
  uint32_t entry_pc = 0;
  uint32_t result_reg = 0;
  uint32_t result_layout = 0;
};

struct CallSite {
  uint32_t function = 0;  // FunctionInfo index
  std::vector<PhiCopy> args;  // argument -> parameter copies
  uint32_t result_reg = 0;
  uint32_t result_layout = 0;
  bool has_result = false;
};

struct BuiltinInput {
  Builtin builtin = Builtin::kLocalInvocationIndex;
  uint64_t offset = 0;   // in the per-lane invocation arena
};

inline constexpr uint32_t kNoResultRegister = ~uint32_t{0};

struct SourceRef {
  uint32_t word_offset = 0;  // the source instruction (SPIR-V: word offset)
  uint32_t opcode = 0;
  std::string text;  // disassembled
  // Where the source instruction's result lives once it ran (for traces): its register offset
  // and RegLayout index, or kNoResultRegister.
  uint32_t result_register = kNoResultRegister;
  uint32_t result_layout = 0;
};

class Kernel {
 public:
  std::string name;
  std::string entry_point;
  uint32_t width = 32;
  Dim3 workgroup_size{1, 1, 1};

  std::vector<Instr> code;
  uint32_t entry_pc = 0;
  uint32_t register_bytes = 0;   // per warp
  std::vector<std::byte> constant_image;  // registers [0, constant_image.size())
  uint32_t scratch_bytes = 0;    // per warp, for overlapping phi copies and temporaries

  std::vector<RootInfo> roots;  // roots[0] is the null root
  uint64_t invocation_bytes = 0;  // per lane arena
  uint64_t workgroup_bytes = 0;
  // The workgroup arena as each workgroup starts (workgroup_bytes long): variables with an
  // initializer (zero for VK_KHR_zero_initialize_workgroup_memory, or any constant) hold it;
  // every other byte holds kUninitializedWorkgroupByte. Empty: no initializers at all.
  std::vector<std::byte> workgroup_image;
  std::vector<std::pair<uint32_t, std::vector<std::byte>>> invocation_initializers;  // offset, bytes
  std::vector<BuiltinInput> builtins;
  // Builtins are read through memory (a dynamic index, a pointer passed to a function): the
  // runner then writes each lane's builtin values into its arena. Otherwise loads compute them.
  bool builtins_in_memory = false;
  uint32_t warps_per_workgroup = 1;

  std::vector<RegLayout> reg_layouts;
  std::vector<Edge> edges;
  std::vector<PhiCopy> phi_copies;
  std::vector<SwitchTable> switches;
  std::vector<FunctionInfo> functions;
  std::vector<CallSite> calls;
  std::vector<uint32_t> extra;  // handler-specific operand lists
  std::vector<SourceRef> sources;
  // Superinstructions (issue 17; simt/superinstruction.h): where code[i].run runs both code[i] and
  // code[i + 1] (the second stays in `code`, so instruction indices, block lengths and the
  // instruction budget are unchanged), plain_handlers[i] is code[i]'s own handler. An observed
  // warp runs plain_handlers, one instruction at a time, so an observer sees one event per
  // instruction with its own index. Empty when no instruction is fused.
  std::vector<Handler> plain_handlers;
};

}  // namespace vksim::simt
