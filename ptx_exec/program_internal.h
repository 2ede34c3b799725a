// The PTX Program as the machine and the PTX handlers see it: a simt::Kernel (instructions,
// registers, roots, edges) plus the side tables only PTX handlers read (memory accesses,
// comparisons, shuffles, guarded instructions). Built by program.cpp, run by handlers.cpp.
#pragma once

#include <cstdint>
#include <vector>

#include "ptx_exec/instruction.h"
#include "ptx_exec/program.h"
#include "simt/kernel.h"
#include "simt/warp.h"

namespace vksim::ptx_exec {

// Where an address points: the state space decides the root (param, shared, local) or that the
// register already holds a generic/global pointer (root << 48 | offset).
enum class AddressSpace : uint8_t { kParam, kShared, kLocal, kPointer };

struct MemoryOp {
  AddressSpace space = AddressSpace::kPointer;
  uint32_t root = 0;          // kParam/kShared/kLocal: the root of the window
  bool has_base = false;
  uint32_t base_reg = 0;      // register offset of the address base
  uint32_t base_bytes = 8;    // 4 for 32-bit shared/local window addresses
  uint64_t offset = 0;        // added to the base (two's complement)
  uint32_t element_bytes = 4;  // bytes in memory per element
  uint32_t register_bytes = 4;  // bytes of each destination/source register
  bool sign_extend = false;   // ld.s8/.s16/.s32 into a wider register
  uint32_t count = 1;         // vector elements
  uint32_t regs[4] = {0, 0, 0, 0};  // per element: register offset
  bool sink[4] = {false, false, false, false};  // per element: '_' (not written)
};

struct AtomicOpInfo {
  MemoryOp memory;     // element_bytes = the operation's size
  AtomicOp op = AtomicOp::kAdd;
  ScalarType type = ScalarType::kU32;
  bool has_result = true;  // atom (true) or red (false)
  uint32_t dest = 0, b = 0, c = 0;  // register offsets (c: cas's new value)
};

struct CompareInfo {
  CompareOp compare = CompareOp::kEq;
  BoolOp combine = BoolOp::kNone;
  bool has_c = false, c_negated = false;
  uint32_t c = 0;                 // predicate register offset
  bool has_second = false;        // p|q: q receives the complement
  uint32_t second = 0;
};

struct ShuffleInfo {
  ShuffleMode mode = ShuffleMode::kDown;
  uint32_t b = 0, c = 0, membermask = 0;  // register offsets
  bool has_predicate = false;
  uint32_t predicate = 0;
};

// tex, tld4, txq, suld, sust, suq (handlers_texture.cpp): register offsets of the operands.
struct TextureOp {
  Operation operation = Operation::kTex;
  TextureGeometry geometry = TextureGeometry::k2d;
  TextureLod lod = TextureLod::kNone;
  TextureQuery query = TextureQuery::kNone;
  SurfaceClamp clamp = SurfaceClamp::kNone;
  uint8_t component = 0;           // tld4
  bool integer_coordinates = false;  // tex/tld4 .s32 coordinates (an unfiltered texel fetch)
  uint32_t handle = 0;             // the .u64 texture or surface handle a
  bool has_sampler = false;
  uint32_t sampler = 0;            // the .u64 sampler handle b
  uint32_t coord_count = 0;        // elements of c
  uint32_t coords[4] = {};
  uint32_t value_count = 0;        // destination (tex tld4 suld txq suq) or source (sust) elements
  uint32_t values[4] = {};
  bool sink[4] = {};
  uint32_t value_bytes = 4;        // bytes of each destination/source register
  bool has_lod = false;            // tex.level's lod, txq.level's lod
  uint32_t lod_reg = 0;
  bool has_gradients = false;
  uint32_t grad_count = 0, grad_x[4] = {}, grad_y[4] = {};
  bool has_offset = false;
  uint32_t offset_count = 0, offset[4] = {};
  bool has_dref = false;
  uint32_t dref = 0;
};

struct GuardedInfo {
  simt::Instr inner;
  uint32_t guard = 0;  // predicate register offset
  bool negated = false;
};

struct SpecialInfo {
  SpecialRegister special = SpecialRegister::kTid;
  uint32_t component = 0;
  uint32_t bytes = 4;  // destination register size
};

class Program : public simt::Kernel {
 public:
  PtxProgramInfo info;
  uint32_t param_root = 0, shared_root = 0, local_root = 0;
  std::vector<MemoryOp> memory_ops;
  std::vector<AtomicOpInfo> atomics;
  std::vector<CompareInfo> compares;
  std::vector<ShuffleInfo> shuffles;
  std::vector<GuardedInfo> guarded;
  std::vector<TextureOp> textures;
  std::vector<SpecialInfo> specials;
  std::vector<PtxInstructionSource> instruction_sources;  // by machine instruction index (kernel.h's sources: by PTX instruction)
};

inline const Program& ProgramOf(const simt::Warp& w) { return static_cast<const Program&>(*w.program); }

// Handler pickers (handlers.cpp). Each returns null when the combination is not supported.
simt::Handler PickBinary(Operation op, ScalarType type, const DecodedInstruction& inst);
simt::Handler PickUnary(Operation op, ScalarType type, const DecodedInstruction& inst);
simt::Handler PickTernary(Operation op, ScalarType type, const DecodedInstruction& inst);
simt::Handler PickCompare(ScalarType type);
simt::Handler PickSelect(ScalarType type);
simt::Handler PickConvert(ScalarType to, ScalarType from, const DecodedInstruction& inst);
simt::Handler PickMove(uint32_t bytes);
simt::Handler PickLoad();
simt::Handler PickStore();
simt::Handler PickAtomic(const AtomicOpInfo& atomic);
simt::Handler PickCvtaToGeneric();
simt::Handler PickCvtaToWindow();
simt::Handler PickShuffle();
simt::Handler PickVote(VoteMode mode);
simt::Handler PickActivemask();
simt::Handler PickSpecial();
simt::Handler PickGuarded();
// Textures and surfaces (handlers_texture.cpp).
simt::Handler PickTexture(Operation op);
simt::Handler PickBitField(Operation op, ScalarType type, const DecodedInstruction& inst);
simt::Handler PickFloatFunction(Operation op, ScalarType type, const DecodedInstruction& inst);
// Half precision (handlers_f16.cpp).
simt::Handler PickHalfArithmetic(Operation op, ScalarType type, const DecodedInstruction& inst);
simt::Handler PickHalfConvert(ScalarType to, ScalarType from, const DecodedInstruction& inst);

}  // namespace vksim::ptx_exec
