// Names and sizes of the PTX instruction model's enums (instruction.h).
#include "ptx_exec/instruction.h"

#include <utility>

namespace vksim::ptx_exec {
namespace {

constexpr std::pair<ScalarType, std::string_view> kTypeNames[] = {
    {ScalarType::kPred, "pred"}, {ScalarType::kB8, "b8"},     {ScalarType::kB16, "b16"},
    {ScalarType::kB32, "b32"},   {ScalarType::kB64, "b64"},   {ScalarType::kB128, "b128"},
    {ScalarType::kU8, "u8"},     {ScalarType::kU16, "u16"},   {ScalarType::kU32, "u32"},
    {ScalarType::kU64, "u64"},   {ScalarType::kS8, "s8"},     {ScalarType::kS16, "s16"},
    {ScalarType::kS32, "s32"},   {ScalarType::kS64, "s64"},   {ScalarType::kF16, "f16"},
    {ScalarType::kF16x2, "f16x2"}, {ScalarType::kBF16, "bf16"}, {ScalarType::kBF16x2, "bf16x2"},
    {ScalarType::kF32, "f32"},   {ScalarType::kF64, "f64"},
};

}  // namespace

const char* ScalarTypeName(ScalarType type) {
  for (const auto& [t, name] : kTypeNames) {
    if (t == type) return name.data();
  }
  return "";
}

std::optional<ScalarType> ScalarTypeFromName(std::string_view name) {
  for (const auto& [t, spelled] : kTypeNames) {
    if (spelled == name) return t;
  }
  return std::nullopt;
}

uint32_t ScalarTypeBytes(ScalarType type) {
  switch (type) {
    case ScalarType::kNone: return 0;
    case ScalarType::kPred:
    case ScalarType::kB8:
    case ScalarType::kU8:
    case ScalarType::kS8: return 1;
    case ScalarType::kB16:
    case ScalarType::kU16:
    case ScalarType::kS16:
    case ScalarType::kF16:
    case ScalarType::kBF16: return 2;
    case ScalarType::kB32:
    case ScalarType::kU32:
    case ScalarType::kS32:
    case ScalarType::kF32:
    case ScalarType::kF16x2:
    case ScalarType::kBF16x2: return 4;
    case ScalarType::kB64:
    case ScalarType::kU64:
    case ScalarType::kS64:
    case ScalarType::kF64: return 8;
    case ScalarType::kB128: return 16;
  }
  return 0;
}

bool IsSigned(ScalarType type) {
  return type == ScalarType::kS8 || type == ScalarType::kS16 || type == ScalarType::kS32 ||
         type == ScalarType::kS64;
}

bool IsFloat(ScalarType type) {
  return type == ScalarType::kF16 || type == ScalarType::kF16x2 || type == ScalarType::kBF16 ||
         type == ScalarType::kBF16x2 || type == ScalarType::kF32 || type == ScalarType::kF64;
}

bool IsUnsignedOrBits(ScalarType type) {
  return type != ScalarType::kNone && type != ScalarType::kPred && !IsSigned(type) &&
         !IsFloat(type);
}

const char* OperationName(Operation operation) {
  switch (operation) {
    case Operation::kAdd: return "add";
    case Operation::kSub: return "sub";
    case Operation::kMul: return "mul";
    case Operation::kMad: return "mad";
    case Operation::kMul24: return "mul24";
    case Operation::kMad24: return "mad24";
    case Operation::kSad: return "sad";
    case Operation::kDiv: return "div";
    case Operation::kRem: return "rem";
    case Operation::kAbs: return "abs";
    case Operation::kNeg: return "neg";
    case Operation::kMin: return "min";
    case Operation::kMax: return "max";
    case Operation::kPopc: return "popc";
    case Operation::kClz: return "clz";
    case Operation::kBfind: return "bfind";
    case Operation::kFns: return "fns";
    case Operation::kBrev: return "brev";
    case Operation::kBfe: return "bfe";
    case Operation::kBfi: return "bfi";
    case Operation::kDp4a: return "dp4a";
    case Operation::kDp2a: return "dp2a";
    case Operation::kFma: return "fma";
    case Operation::kRcp: return "rcp";
    case Operation::kSqrt: return "sqrt";
    case Operation::kRsqrt: return "rsqrt";
    case Operation::kSin: return "sin";
    case Operation::kCos: return "cos";
    case Operation::kLg2: return "lg2";
    case Operation::kEx2: return "ex2";
    case Operation::kTanh: return "tanh";
    case Operation::kTestp: return "testp";
    case Operation::kCopysign: return "copysign";
    case Operation::kSet: return "set";
    case Operation::kSetp: return "setp";
    case Operation::kSelp: return "selp";
    case Operation::kSlct: return "slct";
    case Operation::kAnd: return "and";
    case Operation::kOr: return "or";
    case Operation::kXor: return "xor";
    case Operation::kNot: return "not";
    case Operation::kCnot: return "cnot";
    case Operation::kLop3: return "lop3";
    case Operation::kShf: return "shf";
    case Operation::kShl: return "shl";
    case Operation::kShr: return "shr";
    case Operation::kMov: return "mov";
    case Operation::kShfl: return "shfl";
    case Operation::kTex: return "tex";
    case Operation::kTld4: return "tld4";
    case Operation::kTxq: return "txq";
    case Operation::kSuld: return "suld";
    case Operation::kSust: return "sust";
    case Operation::kSuq: return "suq";
    case Operation::kPrmt: return "prmt";
    case Operation::kLd: return "ld";
    case Operation::kLdu: return "ldu";
    case Operation::kSt: return "st";
    case Operation::kPrefetch: return "prefetch";
    case Operation::kCvta: return "cvta";
    case Operation::kCvt: return "cvt";
    case Operation::kIsspacep: return "isspacep";
    case Operation::kBra: return "bra";
    case Operation::kCall: return "call";
    case Operation::kRet: return "ret";
    case Operation::kExit: return "exit";
    case Operation::kBarSync: return "bar.sync";
    case Operation::kBarArrive: return "bar.arrive";
    case Operation::kBarRed: return "bar.red";
    case Operation::kMembar: return "membar";
    case Operation::kFence: return "fence";
    case Operation::kAtom: return "atom";
    case Operation::kRed: return "red";
    case Operation::kVote: return "vote";
    case Operation::kActivemask: return "activemask";
    case Operation::kMatch: return "match";
    case Operation::kNanosleep: return "nanosleep";
    case Operation::kTrap: return "trap";
    case Operation::kBrkpt: return "brkpt";
    case Operation::kPmevent: return "pmevent";
  }
  return "";
}

}  // namespace vksim::ptx_exec
