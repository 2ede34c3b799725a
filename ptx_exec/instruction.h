// The PTX instruction model: what a parsed instruction (ptx_module.h) means, once its opcode and
// dot-modifiers are read against PTX ISA 9.0 chapter 9. A DecodedInstruction names its
// operation, types, rounding, comparison, state space and every flag nvcc or clang may write
// (.lo .hi .wide .sat .ftz .rn .rz .rm .rp .rni .rzi .rmi .rpi .approx .full .uni .sync
// .aligned ...), and its operands resolved to registers of the function's register table,
// immediates, addresses, labels (instruction indices) or special registers. Decoding refuses,
// by name and position, every opcode or modifier it does not know, so that the executor never
// meets an instruction it would run wrongly.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "ptx_exec/ptx_module.h"

namespace vksim::ptx_exec {

// Fundamental types (section 5.2.2). Bit-size types (bN) and predicates included.
enum class ScalarType : uint8_t {
  kNone, kPred,
  kB8, kB16, kB32, kB64, kB128,
  kU8, kU16, kU32, kU64,
  kS8, kS16, kS32, kS64,
  kF16, kF16x2, kBF16, kBF16x2, kF32, kF64,
};
const char* ScalarTypeName(ScalarType type);  // "u32"
std::optional<ScalarType> ScalarTypeFromName(std::string_view name);  // "u32" (no dot)
uint32_t ScalarTypeBytes(ScalarType type);  // pred: 1 (how the executor stores it)
bool IsSigned(ScalarType type);
bool IsFloat(ScalarType type);
bool IsUnsignedOrBits(ScalarType type);

enum class Operation : uint8_t {
  // Integer and float arithmetic (9.7.1-9.7.4)
  kAdd, kSub, kMul, kMad, kMul24, kMad24, kSad, kDiv, kRem, kAbs, kNeg, kMin, kMax,
  kPopc, kClz, kBfind, kFns, kBrev, kBfe, kBfi, kDp4a, kDp2a,
  kFma, kRcp, kSqrt, kRsqrt, kSin, kCos, kLg2, kEx2, kTanh, kTestp, kCopysign,
  // Comparison and selection (9.7.5-9.7.6)
  kSet, kSetp, kSelp, kSlct,
  // Logic and shift (9.7.7)
  kAnd, kOr, kXor, kNot, kCnot, kLop3, kShf, kShl, kShr,
  // Data movement and conversion (9.7.8-9.7.9)
  kMov, kShfl, kPrmt, kLd, kLdu, kSt, kPrefetch, kCvta, kCvt, kIsspacep,
  // Control flow (9.7.12)
  kBra, kCall, kRet, kExit,
  // Synchronization and communication (9.7.13)
  kBarSync, kBarArrive, kBarRed, kMembar, kFence, kAtom, kRed, kVote, kActivemask,
  kMatch, kNanosleep,
  // Texture and surface instructions (9.7.10-9.7.11)
  kTex, kTld4, kTxq, kSuld, kSust, kSuq,
  // Miscellaneous (9.7.19)
  kTrap, kBrkpt, kPmevent,
};
const char* OperationName(Operation operation);

enum class Rounding : uint8_t {
  kNone,
  kRn, kRz, kRm, kRp,       // floating-point result rounding
  kRni, kRzi, kRmi, kRpi,   // rounding to an integral value (cvt to int, cvt.f32.f32)
};

enum class CompareOp : uint8_t {
  kNone,
  kEq, kNe, kLt, kLe, kGt, kGe,          // ordered (signed for integers)
  kLo, kLs, kHi, kHs,                    // unsigned integer
  kEqu, kNeu, kLtu, kLeu, kGtu, kGeu,    // unordered float
  kNum, kNan,
};
enum class BoolOp : uint8_t { kNone, kAnd, kOr, kXor };
enum class MulMode : uint8_t { kNone, kLo, kHi, kWide };
enum class AtomicOp : uint8_t {
  kNone, kAdd, kMin, kMax, kInc, kDec, kAnd, kOr, kXor, kExch, kCas,
};
enum class ShuffleMode : uint8_t { kNone, kUp, kDown, kBfly, kIdx };
enum class VoteMode : uint8_t { kNone, kAll, kAny, kUni, kBallot };
enum class PermuteMode : uint8_t { kGeneric, kF4e, kB4e, kRc8, kEcl, kEcr, kRc16 };
enum class MemoryScope : uint8_t { kNone, kCta, kCluster, kGpu, kSys };
enum class MemoryOrder : uint8_t { kNone, kRelaxed, kAcquire, kRelease, kAcqRel, kSc, kWeak,
                                   kVolatile };
enum class ShiftMode : uint8_t { kNone, kClamp, kWrap, kLeft, kRight };

// Texture and surface geometries (.1d .2d .3d .a1d .a2d .cube .acube .2dms .a2dms).
enum class TextureGeometry : uint8_t { kNone, k1d, k2d, k3d, kA1d, kA2d, kCube, kACube, k2dms, kA2dms };
// tex's level-of-detail form: none (the texture's own rule), .base, .level (lod operand),
// .grad (dPdx, dPdy operands).
enum class TextureLod : uint8_t { kNone, kBase, kLevel, kGrad };
// txq / suq attributes.
enum class TextureQuery : uint8_t { kNone, kWidth, kHeight, kDepth, kArraySize, kNumMipmapLevels, kNumSamples };
// suld/sust out-of-range handling (.trap .clamp .zero).
enum class SurfaceClamp : uint8_t { kNone, kTrap, kClamp, kZero };

// Special registers (section 10).
enum class SpecialRegister : uint8_t {
  kTid, kNtid, kCtaid, kNctaid, kLaneid, kWarpid, kNwarpid, kWarpsize, kSmid, kNsmid,
  kGridid, kLanemaskEq, kLanemaskLe, kLanemaskLt, kLanemaskGe, kLanemaskGt, kClock,
  kClock64, kGlobaltimer, kDynamicSmemSize, kTotalSmemSize,
};

struct DecodedOperand {
  enum class Kind : uint8_t {
    kNone,
    kRegister,     // register: index into FunctionCode::registers
    kSpecial,      // special register + component (0..3 = x..w) in `component`
    kImmediate,    // bits (integer or float bits as the instruction's type reads them)
    kAddress,      // [register + offset] / [symbol + offset] / [offset]
    kSymbolAddress,  // a variable's address as a value (mov %r, sym)
    kLabel,        // bra target: `label` holds the instruction index
    kFunction,     // call target: `symbol` names it
    kVector,       // elements in `elements`
    kSink,         // _
    kImageAddress, // [a, {b,} c]: reg = handle a; elements = b (if any), then c
  };
  Kind kind = Kind::kNone;
  uint32_t reg = 0;            // kRegister; kAddress base register when has_base_register
  bool negated = false;        // !%p
  SpecialRegister special = SpecialRegister::kTid;
  uint8_t component = 0;
  uint64_t bits = 0;           // kImmediate value; kAddress offset
  bool immediate_is_f32 = false;  // kImmediate written 0f... (else f64 or integer)
  bool immediate_is_float = false;
  bool has_base_register = false;
  std::string symbol;          // kAddress/kSymbolAddress base variable, kFunction name
  uint32_t label = 0;          // kLabel: instruction index in FunctionCode::instructions
  std::vector<DecodedOperand> elements;
};

struct DecodedInstruction {
  SourceLocation where;
  Operation operation = Operation::kMov;
  std::string text;            // opcode and modifiers as written, for reports ("mul.wide.s32")
  ScalarType type = ScalarType::kNone;         // the instruction type (.s32 of add.s32)
  ScalarType source_type = ScalarType::kNone;  // cvt's source, set/slct's operand type
  StateSpace space = StateSpace::kGeneric;     // ld/st/atom/red/cvta/isspacep
  bool cvta_to = false;        // cvta.to.space (generic -> space) rather than space -> generic
  uint32_t vector_width = 1;   // .v2/.v4
  Rounding rounding = Rounding::kNone;
  CompareOp compare = CompareOp::kNone;
  BoolOp combine = BoolOp::kNone;   // setp/set .and/.or/.xor with a third predicate
  BoolOp bool_op = BoolOp::kNone;   // bar.red .and/.or, vote.all/any
  MulMode mul_mode = MulMode::kNone;
  AtomicOp atomic = AtomicOp::kNone;
  bool reduce_popc = false;         // bar.red.popc
  ShuffleMode shuffle = ShuffleMode::kNone;
  VoteMode vote = VoteMode::kNone;
  PermuteMode permute = PermuteMode::kGeneric;
  ShiftMode shift = ShiftMode::kNone, shift_direction = ShiftMode::kNone;
  MemoryScope scope = MemoryScope::kNone;
  MemoryOrder order = MemoryOrder::kNone;
  bool ftz = false, sat = false, approx = false, full = false, uniform = false, sync = false,
       aligned = false, cc = false, bfind_shiftamt = false, non_coherent = false,
       warp_barrier = false;  // bar.warp.sync
  TextureGeometry geometry = TextureGeometry::kNone;  // tex tld4 suld sust
  TextureLod lod = TextureLod::kNone;                 // tex
  TextureQuery query = TextureQuery::kNone;           // txq suq
  SurfaceClamp surface_clamp = SurfaceClamp::kNone;   // suld sust
  bool surface_raw = false;         // suld.b / sust.b (unformatted)
  uint8_t gather_component = 0;     // tld4.r .g .b .a
  bool query_level = false;         // txq.level
  std::optional<uint32_t> guard;    // predicate register index
  bool guard_negated = false;
  std::vector<DecodedOperand> operands;
  // call: results and arguments are .param variables of the caller's scope
  std::vector<DecodedOperand> call_results, call_arguments;
};

// A register of a function's register table: a declared .reg name (%r5 from %r<8>, %f1 ...).
struct RegisterInfo {
  std::string name;
  ScalarType type = ScalarType::kB32;
  uint32_t vector_width = 1;
};

// A variable the function's code addresses by name: a parameter, a local/shared/param variable
// declared in the body, or a module-scope variable (those are resolved by name at run time).
struct NamedVariable {
  std::string name;
  StateSpace space = StateSpace::kParam;
  uint64_t bytes = 0;
  uint32_t alignment = 1;
  bool is_parameter = false;   // of the function itself (not a call-scope .param)
  bool is_result = false;      // .func result parameter
  uint32_t index = 0;          // parameter position
};

struct BasicBlock {
  uint32_t first = 0, end = 0;       // instructions [first, end)
  std::vector<uint32_t> successors;  // block indices; empty: ends the function (ret/exit)
  // Immediate post-dominator: the block where lanes that diverged at this block's branch meet
  // again. kExitBlock when only the function's exit post-dominates it.
  uint32_t immediate_post_dominator = 0;
};
inline constexpr uint32_t kExitBlock = 0xffffffffu;

struct FunctionCode {
  std::string name;
  bool is_entry = false;
  std::vector<RegisterInfo> registers;
  std::vector<NamedVariable> variables;
  std::vector<DecodedInstruction> instructions;
  std::vector<BasicBlock> blocks;
  std::vector<uint32_t> block_of_instruction;  // instruction index -> block index
  KernelDirectives directives;
};

}  // namespace vksim::ptx_exec
