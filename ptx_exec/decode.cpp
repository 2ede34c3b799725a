// The PTX decoder (decode.h): register tables, named variables, instruction meaning, basic
// blocks and post-dominators. Modifiers are read per operation against the categories PTX ISA
// 9.0 chapter 9 allows for it (types, rounding, comparison, state space, ...); a modifier
// outside those categories is refused by name. Cache and eviction hints (.ca .cg .cs .lu .cv
// .wb .wt .L1::* .L2::*) change no result in a functional model and are accepted and ignored.
#include "ptx_exec/decode.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <unordered_map>
#include <utility>

namespace vksim::ptx_exec {

std::string DecodeError::ToString() const {
  return std::to_string(where.line) + ":" + std::to_string(where.column) + ": " + message;
}

const FunctionCode* DecodedModule::FindFunction(std::string_view function_name) const {
  for (const FunctionCode& function : functions) {
    if (function.name == function_name) return &function;
  }
  return nullptr;
}

namespace {

struct DecodeFailure {
  DecodeError error;
};

[[noreturn]] void Fail(SourceLocation where, std::string message) {
  throw DecodeFailure{DecodeError{where, std::move(message)}};
}

// --- Modifier categories -------------------------------------------------------------------
enum Category : uint32_t {
  kTypes = 1u << 0,
  kRound = 1u << 1,       // .rn .rz .rm .rp
  kRoundInt = 1u << 2,    // .rni .rzi .rmi .rpi
  kFtz = 1u << 3,
  kSat = 1u << 4,
  kApprox = 1u << 5,      // .approx
  kFull = 1u << 6,        // .full
  kMulMode = 1u << 7,     // .lo .hi .wide
  kCompare = 1u << 8,
  kCombine = 1u << 9,     // .and .or .xor (setp/set)
  kSpace = 1u << 10,
  kVector = 1u << 11,     // .v2 .v4
  kCache = 1u << 12,      // cache operators and eviction hints (ignored)
  kScope = 1u << 13,      // .cta .cluster .gpu .sys, memory orders
  kAtomicOp = 1u << 14,
  kUni = 1u << 15,        // .uni
  kSync = 1u << 16,       // .sync
  kAligned = 1u << 17,    // .aligned
  kShuffle = 1u << 18,    // .up .down .bfly .idx
  kVote = 1u << 19,       // .all .any .uni .ballot
  kPermute = 1u << 20,    // .f4e .b4e .rc8 .ecl .ecr .rc16
  kTo = 1u << 21,         // .to
  kNc = 1u << 22,         // .nc
  kCc = 1u << 23,         // .cc
  kShf = 1u << 24,        // .l .r .clamp .wrap
  kShiftAmt = 1u << 25,   // .shiftamt
  kBarRed = 1u << 26,     // .popc .and .or (bar.red)
  kMembarLevel = 1u << 27,  // .cta .gl .sys
  kTexture = 1u << 28,    // geometries, .base .level .grad, tld4's component, queries, suld/sust clamps
};

std::optional<Rounding> RoundingOf(std::string_view m) {
  if (m == ".rn") return Rounding::kRn;
  if (m == ".rz") return Rounding::kRz;
  if (m == ".rm") return Rounding::kRm;
  if (m == ".rp") return Rounding::kRp;
  return std::nullopt;
}
std::optional<Rounding> RoundingIntOf(std::string_view m) {
  if (m == ".rni") return Rounding::kRni;
  if (m == ".rzi") return Rounding::kRzi;
  if (m == ".rmi") return Rounding::kRmi;
  if (m == ".rpi") return Rounding::kRpi;
  return std::nullopt;
}
std::optional<CompareOp> CompareOf(std::string_view m) {
  static const std::pair<std::string_view, CompareOp> kNames[] = {
      {".eq", CompareOp::kEq},   {".ne", CompareOp::kNe},   {".lt", CompareOp::kLt},
      {".le", CompareOp::kLe},   {".gt", CompareOp::kGt},   {".ge", CompareOp::kGe},
      {".lo", CompareOp::kLo},   {".ls", CompareOp::kLs},   {".hi", CompareOp::kHi},
      {".hs", CompareOp::kHs},   {".equ", CompareOp::kEqu}, {".neu", CompareOp::kNeu},
      {".ltu", CompareOp::kLtu}, {".leu", CompareOp::kLeu}, {".gtu", CompareOp::kGtu},
      {".geu", CompareOp::kGeu}, {".num", CompareOp::kNum}, {".nan", CompareOp::kNan}};
  for (const auto& [name, op] : kNames) {
    if (m == name) return op;
  }
  return std::nullopt;
}
std::optional<BoolOp> BoolOpOf(std::string_view m) {
  if (m == ".and") return BoolOp::kAnd;
  if (m == ".or") return BoolOp::kOr;
  if (m == ".xor") return BoolOp::kXor;
  return std::nullopt;
}
std::optional<AtomicOp> AtomicOf(std::string_view m) {
  static const std::pair<std::string_view, AtomicOp> kNames[] = {
      {".add", AtomicOp::kAdd}, {".min", AtomicOp::kMin}, {".max", AtomicOp::kMax},
      {".inc", AtomicOp::kInc}, {".dec", AtomicOp::kDec}, {".and", AtomicOp::kAnd},
      {".or", AtomicOp::kOr},   {".xor", AtomicOp::kXor}, {".exch", AtomicOp::kExch},
      {".cas", AtomicOp::kCas}};
  for (const auto& [name, op] : kNames) {
    if (m == name) return op;
  }
  return std::nullopt;
}
bool IsCacheHint(std::string_view m) {
  static constexpr std::string_view kHints[] = {".ca", ".cg", ".cs", ".lu", ".cv",
                                                ".wb", ".wt", ".volatile_hint"};
  for (std::string_view hint : kHints) {
    if (m == hint) return true;
  }
  return m.starts_with(".L1::") || m.starts_with(".L2::");
}

struct OperationSpec {
  std::string_view opcode;
  Operation operation;
  uint32_t categories;
  uint8_t min_types, max_types;
  uint8_t min_operands, max_operands;
};

// One row per opcode: the modifier categories it takes, how many types, how many operands.
constexpr uint32_t kFloatMods = kRound | kFtz | kSat;
const OperationSpec kOperations[] = {
    {"add", Operation::kAdd, kTypes | kFloatMods | kCc, 1, 1, 3, 3},
    {"sub", Operation::kSub, kTypes | kFloatMods | kCc, 1, 1, 3, 3},
    {"addc", Operation::kAdd, kTypes | kCc, 1, 1, 3, 3},
    {"subc", Operation::kSub, kTypes | kCc, 1, 1, 3, 3},
    {"mul", Operation::kMul, kTypes | kFloatMods | kMulMode, 1, 1, 3, 3},
    {"mad", Operation::kMad, kTypes | kFloatMods | kMulMode | kCc, 1, 1, 4, 4},
    {"mul24", Operation::kMul24, kTypes | kMulMode, 1, 1, 3, 3},
    {"mad24", Operation::kMad24, kTypes | kMulMode | kSat, 1, 1, 4, 4},
    {"sad", Operation::kSad, kTypes, 1, 1, 4, 4},
    {"div", Operation::kDiv, kTypes | kRound | kFtz | kApprox | kFull, 1, 1, 3, 3},
    {"rem", Operation::kRem, kTypes, 1, 1, 3, 3},
    {"abs", Operation::kAbs, kTypes | kFtz, 1, 1, 2, 2},
    {"neg", Operation::kNeg, kTypes | kFtz, 1, 1, 2, 2},
    {"min", Operation::kMin, kTypes | kFtz, 1, 1, 3, 3},
    {"max", Operation::kMax, kTypes | kFtz, 1, 1, 3, 3},
    {"popc", Operation::kPopc, kTypes, 1, 1, 2, 2},
    {"clz", Operation::kClz, kTypes, 1, 1, 2, 2},
    {"bfind", Operation::kBfind, kTypes | kShiftAmt, 1, 1, 2, 2},
    {"fns", Operation::kFns, kTypes, 1, 1, 4, 4},
    {"brev", Operation::kBrev, kTypes, 1, 1, 2, 2},
    {"bfe", Operation::kBfe, kTypes, 1, 1, 4, 4},
    {"bfi", Operation::kBfi, kTypes, 1, 1, 5, 5},
    {"dp4a", Operation::kDp4a, kTypes, 2, 2, 4, 4},
    {"dp2a", Operation::kDp2a, kTypes | kMulMode, 2, 2, 4, 4},
    {"fma", Operation::kFma, kTypes | kFloatMods, 1, 1, 4, 4},
    {"rcp", Operation::kRcp, kTypes | kRound | kFtz | kApprox, 1, 1, 2, 2},
    {"sqrt", Operation::kSqrt, kTypes | kRound | kFtz | kApprox, 1, 1, 2, 2},
    {"rsqrt", Operation::kRsqrt, kTypes | kFtz | kApprox, 1, 1, 2, 2},
    {"sin", Operation::kSin, kTypes | kFtz | kApprox, 1, 1, 2, 2},
    {"cos", Operation::kCos, kTypes | kFtz | kApprox, 1, 1, 2, 2},
    {"lg2", Operation::kLg2, kTypes | kFtz | kApprox, 1, 1, 2, 2},
    {"ex2", Operation::kEx2, kTypes | kFtz | kApprox, 1, 1, 2, 2},
    {"tanh", Operation::kTanh, kTypes | kApprox, 1, 1, 2, 2},
    {"testp", Operation::kTestp, kTypes, 1, 2, 2, 2},  // testp.op.type: op kept in `text`
    {"copysign", Operation::kCopysign, kTypes, 1, 1, 3, 3},
    {"set", Operation::kSet, kTypes | kCompare | kCombine | kFtz, 2, 2, 3, 4},
    {"setp", Operation::kSetp, kTypes | kCompare | kCombine | kFtz, 1, 1, 3, 4},
    {"selp", Operation::kSelp, kTypes, 1, 1, 4, 4},
    {"slct", Operation::kSlct, kTypes | kFtz, 2, 2, 4, 4},
    {"and", Operation::kAnd, kTypes, 1, 1, 3, 3},
    {"or", Operation::kOr, kTypes, 1, 1, 3, 3},
    {"xor", Operation::kXor, kTypes, 1, 1, 3, 3},
    {"not", Operation::kNot, kTypes, 1, 1, 2, 2},
    {"cnot", Operation::kCnot, kTypes, 1, 1, 2, 2},
    {"lop3", Operation::kLop3, kTypes, 1, 1, 5, 5},
    {"shf", Operation::kShf, kTypes | kShf, 1, 1, 4, 4},
    {"shl", Operation::kShl, kTypes, 1, 1, 3, 3},
    {"shr", Operation::kShr, kTypes, 1, 1, 3, 3},
    {"mov", Operation::kMov, kTypes, 1, 1, 2, 2},
    {"shfl", Operation::kShfl, kTypes | kSync | kShuffle, 1, 1, 4, 5},
    {"prmt", Operation::kPrmt, kTypes | kPermute, 1, 1, 4, 4},
    {"ld", Operation::kLd, kTypes | kSpace | kVector | kCache | kScope | kNc, 1, 1, 2, 3},
    {"ldu", Operation::kLdu, kTypes | kSpace | kVector, 1, 1, 2, 2},
    {"st", Operation::kSt, kTypes | kSpace | kVector | kCache | kScope, 1, 1, 2, 3},
    {"prefetch", Operation::kPrefetch, kSpace | kCache, 0, 0, 1, 1},
    {"prefetchu", Operation::kPrefetch, kCache, 0, 0, 1, 1},
    {"cvta", Operation::kCvta, kTypes | kSpace | kTo, 1, 1, 2, 2},
    {"cvt", Operation::kCvt, kTypes | kRound | kRoundInt | kFtz | kSat, 2, 2, 2, 2},
    {"isspacep", Operation::kIsspacep, kSpace, 0, 0, 2, 2},
    {"bra", Operation::kBra, kUni, 0, 0, 1, 1},
    {"call", Operation::kCall, kUni, 0, 0, 1, 2},
    {"ret", Operation::kRet, kUni, 0, 0, 0, 0},
    {"exit", Operation::kExit, 0, 0, 0, 0, 0},
    {"membar", Operation::kMembar, kMembarLevel, 0, 0, 0, 0},
    {"fence", Operation::kFence, kScope, 0, 0, 0, 0},
    {"atom", Operation::kAtom, kTypes | kSpace | kAtomicOp | kScope | kCache, 1, 1, 3, 4},
    {"red", Operation::kRed, kTypes | kSpace | kAtomicOp | kScope | kCache, 1, 1, 2, 2},
    {"vote", Operation::kVote, kTypes | kSync | kVote, 0, 1, 2, 3},
    {"activemask", Operation::kActivemask, kTypes, 1, 1, 1, 1},
    {"match", Operation::kMatch, kTypes | kSync | kVote, 1, 1, 3, 4},
    {"nanosleep", Operation::kNanosleep, kTypes, 1, 1, 1, 1},
    // tex.{lod}.geom.v4.dtype.ctype d, [a, {b,} c] {, lod | dPdx, dPdy} {, e} {, f}
    {"tex", Operation::kTex, kTypes | kVector | kTexture, 2, 2, 2, 6},
    {"tld4", Operation::kTld4, kTypes | kVector | kTexture, 2, 2, 2, 4},
    {"txq", Operation::kTxq, kTypes | kTexture, 1, 1, 2, 3},
    {"suld", Operation::kSuld, kTypes | kVector | kTexture | kCache, 1, 1, 2, 2},
    {"sust", Operation::kSust, kTypes | kVector | kTexture | kCache, 1, 1, 2, 2},
    {"suq", Operation::kSuq, kTypes | kTexture, 1, 1, 2, 2},
    {"trap", Operation::kTrap, 0, 0, 0, 0, 0},
    {"brkpt", Operation::kBrkpt, 0, 0, 0, 0, 0},
    {"pmevent", Operation::kPmevent, 0, 0, 0, 1, 1},
};

// bar / barrier take their own shapes: bar.sync a{, b}; bar.arrive a, b; bar.red.op.type
// d, a{, b}, {!}c; bar.warp.sync membermask; barrier.sync{.aligned} a{, b}.
const OperationSpec kBarrier{"bar", Operation::kBarSync,
                             kSync | kAligned | kTypes | kBarRed, 0, 1, 1, 4};

std::optional<SpecialRegister> SpecialRegisterOf(std::string_view name, bool& has_component) {
  static const std::pair<std::string_view, SpecialRegister> kVectors[] = {
      {"%tid", SpecialRegister::kTid},
      {"%ntid", SpecialRegister::kNtid},
      {"%ctaid", SpecialRegister::kCtaid},
      {"%nctaid", SpecialRegister::kNctaid}};
  static const std::pair<std::string_view, SpecialRegister> kScalars[] = {
      {"%laneid", SpecialRegister::kLaneid},
      {"%warpid", SpecialRegister::kWarpid},
      {"%nwarpid", SpecialRegister::kNwarpid},
      {"%smid", SpecialRegister::kSmid},
      {"%nsmid", SpecialRegister::kNsmid},
      {"%gridid", SpecialRegister::kGridid},
      {"%lanemask_eq", SpecialRegister::kLanemaskEq},
      {"%lanemask_le", SpecialRegister::kLanemaskLe},
      {"%lanemask_lt", SpecialRegister::kLanemaskLt},
      {"%lanemask_ge", SpecialRegister::kLanemaskGe},
      {"%lanemask_gt", SpecialRegister::kLanemaskGt},
      {"%clock", SpecialRegister::kClock},
      {"%clock64", SpecialRegister::kClock64},
      {"%globaltimer", SpecialRegister::kGlobaltimer},
      {"%dynamic_smem_size", SpecialRegister::kDynamicSmemSize},
      {"%total_smem_size", SpecialRegister::kTotalSmemSize}};
  for (const auto& [prefix, reg] : kVectors) {
    if (name == prefix) {
      has_component = true;
      return reg;
    }
  }
  for (const auto& [spelled, reg] : kScalars) {
    if (name == spelled) {
      has_component = false;
      return reg;
    }
  }
  return std::nullopt;
}

uint64_t VariableBytes(const Variable& variable) {
  std::optional<ScalarType> type = ScalarTypeFromName(variable.type.name);
  uint64_t bytes = type ? ScalarTypeBytes(*type) : 0;
  bytes *= variable.vector_width;
  for (uint64_t dimension : variable.dimensions) {
    if (dimension == 0) return 0;  // unsized: .extern dynamic shared or sized by the initializer
    if (dimension > kMaxPtxVariableBytes || bytes * dimension > kMaxPtxVariableBytes) {
      Fail(variable.where, "variable " + variable.name + " is larger than 1 GiB");
    }
    bytes *= dimension;
  }
  return bytes;
}

class FunctionDecoder {
 public:
  FunctionDecoder(const Module& module, const Function& function)
      : module_(module), function_(function) {}

  FunctionCode Decode() {
    code_.name = function_.name;
    code_.is_entry = function_.is_entry;
    code_.directives = function_.directives;
    for (size_t i = 0; i < function_.parameters.size(); ++i) {
      AddVariable(function_.parameters[i], /*is_parameter=*/true, false,
                  static_cast<uint32_t>(i));
    }
    for (size_t i = 0; i < function_.results.size(); ++i) {
      AddVariable(function_.results[i], false, /*is_result=*/true, static_cast<uint32_t>(i));
    }
    // Declarations and labels first: PTX may use a label before it appears.
    uint32_t instruction_count = 0;
    for (const Statement& statement : function_.body) {
      switch (statement.kind) {
        case StatementKind::kVariable:
          if (statement.variable.space == StateSpace::kReg) {
            DeclareRegisters(statement.variable);
          } else {
            AddVariable(statement.variable, false, false, 0);
          }
          break;
        case StatementKind::kLabel:
          if (!labels_.emplace(statement.label, instruction_count).second) {
            Fail(statement.where, "label " + statement.label + " is defined twice");
          }
          break;
        case StatementKind::kInstruction:
          ++instruction_count;
          break;
        case StatementKind::kBlockBegin:
        case StatementKind::kBlockEnd:
          break;
      }
    }
    for (const Statement& statement : function_.body) {
      if (statement.kind == StatementKind::kInstruction) {
        code_.instructions.push_back(DecodeInstruction(statement.instruction));
      }
    }
    BuildBlocks();
    return std::move(code_);
  }

 private:
  void AddVariable(const Variable& variable, bool is_parameter, bool is_result, uint32_t index) {
    NamedVariable named;
    named.name = variable.name;
    named.space = variable.space;
    named.bytes = VariableBytes(variable);
    named.alignment = variable.alignment != 0 ? variable.alignment : 1;
    named.is_parameter = is_parameter;
    named.is_result = is_result;
    named.index = index;
    if (!ScalarTypeFromName(variable.type.name)) {
      Fail(variable.where, "unsupported type ." + variable.type.name);
    }
    variables_[named.name] = static_cast<uint32_t>(code_.variables.size());
    code_.variables.push_back(std::move(named));
  }

  void DeclareRegisters(const Variable& variable) {
    std::optional<ScalarType> type = ScalarTypeFromName(variable.type.name);
    if (!type) Fail(variable.where, "unsupported register type ." + variable.type.name);
    if (!variable.dimensions.empty()) {
      Fail(variable.where, "register arrays are not supported (" + variable.name + ")");
    }
    const uint32_t count = variable.range_count == 0 ? 1 : variable.range_count;
    if (code_.registers.size() + count > kMaxPtxRegisters) {
      Fail(variable.where, "more than " + std::to_string(kMaxPtxRegisters) +
                               " registers in " + function_.name);
    }
    const uint32_t base = static_cast<uint32_t>(code_.registers.size());
    for (uint32_t i = 0; i < count; ++i) {
      RegisterInfo info;
      info.name = variable.range_count == 0 ? variable.name : variable.name + std::to_string(i);
      info.type = *type;
      info.vector_width = variable.vector_width;
      code_.registers.push_back(std::move(info));
    }
    if (variable.range_count == 0) {
      single_registers_[variable.name] = base;
    } else {
      register_ranges_[variable.name] = {base, count};
    }
  }

  std::optional<uint32_t> FindRegister(const std::string& name) const {
    if (auto it = single_registers_.find(name); it != single_registers_.end()) return it->second;
    size_t digits = name.size();
    while (digits > 0 && name[digits - 1] >= '0' && name[digits - 1] <= '9') --digits;
    if (digits == name.size() || (name[digits] == '0' && digits + 1 != name.size())) {
      return std::nullopt;
    }
    auto it = register_ranges_.find(name.substr(0, digits));
    if (it == register_ranges_.end()) return std::nullopt;
    uint32_t number = 0;
    auto [end, ec] = std::from_chars(name.data() + digits, name.data() + name.size(), number);
    if (ec != std::errc() || number >= it->second.second) return std::nullopt;
    return it->second.first + number;
  }

  bool IsKnownVariable(const std::string& name) const {
    if (variables_.count(name) != 0) return true;
    for (const Variable& variable : module_.variables) {
      if (variable.name == name) return true;
    }
    return false;
  }

  // --- Operands ------------------------------------------------------------------------------
  DecodedOperand DecodeOperand(const Operand& operand, Operation operation, bool is_target) {
    DecodedOperand out;
    out.negated = operand.negated;
    switch (operand.kind) {
      case Operand::Kind::kRegister:
      case Operand::Kind::kPredicatePair: {
        if (operand.kind == Operand::Kind::kPredicatePair) {
          Fail(operand.where, "a register pair (a|p) is only valid as the first operand of "
                              "setp or shfl");
        }
        DecodedOperand reg = DecodeRegister(operand.name, operand.where);
        reg.negated = operand.negated;
        return reg;
      }
      case Operand::Kind::kInteger:
        out.kind = DecodedOperand::Kind::kImmediate;
        out.bits = operand.integer_bits;
        return out;
      case Operand::Kind::kFloat:
        out.kind = DecodedOperand::Kind::kImmediate;
        out.bits = operand.integer_bits;
        out.immediate_is_float = true;
        out.immediate_is_f32 = operand.is_f32_literal;
        return out;
      case Operand::Kind::kSymbol:
        if (operation == Operation::kBra && is_target) {
          auto it = labels_.find(operand.name);
          if (it == labels_.end()) Fail(operand.where, "unknown label " + operand.name);
          out.kind = DecodedOperand::Kind::kLabel;
          out.label = it->second;
          return out;
        }
        if (operation == Operation::kCall && is_target) {
          if (module_.FindFunction(operand.name) == nullptr) {
            Fail(operand.where, "call of unknown function " + operand.name);
          }
          out.kind = DecodedOperand::Kind::kFunction;
          out.symbol = operand.name;
          return out;
        }
        if (!IsKnownVariable(operand.name)) {
          Fail(operand.where, "unknown symbol " + operand.name);
        }
        out.kind = DecodedOperand::Kind::kSymbolAddress;
        out.symbol = operand.name;
        return out;
      case Operand::Kind::kAddress:
        out.kind = DecodedOperand::Kind::kAddress;
        out.bits = operand.integer_bits;
        if (operand.base_is_register) {
          DecodedOperand base = DecodeRegister(operand.name, operand.where);
          if (base.kind != DecodedOperand::Kind::kRegister) {
            Fail(operand.where, "a special register cannot be an address base");
          }
          out.has_base_register = true;
          out.reg = base.reg;
        } else if (!operand.name.empty()) {
          if (!IsKnownVariable(operand.name)) {
            Fail(operand.where, "unknown variable " + operand.name + " in an address");
          }
          out.symbol = operand.name;
        }
        return out;
      case Operand::Kind::kImageAddress: {
        out.kind = DecodedOperand::Kind::kImageAddress;
        if (!operand.base_is_register) {
          Fail(operand.where, "texture references by name (" + operand.name +
                                  ") are not supported: pass a .u64 texture object");
        }
        DecodedOperand handle = DecodeRegister(operand.name, operand.where);
        if (handle.kind != DecodedOperand::Kind::kRegister) Fail(operand.where, "a texture handle must be a register");
        out.reg = handle.reg;
        for (const Operand& element : operand.elements) {
          out.elements.push_back(DecodeOperand(element, operation, false));
        }
        return out;
      }
      case Operand::Kind::kVector:
        out.kind = DecodedOperand::Kind::kVector;
        for (const Operand& element : operand.elements) {
          out.elements.push_back(DecodeOperand(element, operation, false));
        }
        return out;
      case Operand::Kind::kSink:
        out.kind = DecodedOperand::Kind::kSink;
        return out;
    }
    Fail(operand.where, "unsupported operand");
  }

  DecodedOperand DecodeRegister(const std::string& name, SourceLocation where) {
    DecodedOperand out;
    if (std::optional<uint32_t> reg = FindRegister(name)) {
      out.kind = DecodedOperand::Kind::kRegister;
      out.reg = *reg;
      return out;
    }
    // Special registers: %tid.x ... (component after the dot), %laneid ...
    const size_t dot = name.find('.');
    const std::string base = name.substr(0, dot);
    bool has_component = false;
    if (std::optional<SpecialRegister> special = SpecialRegisterOf(base, has_component)) {
      out.kind = DecodedOperand::Kind::kSpecial;
      out.special = *special;
      if (has_component) {
        if (dot == std::string::npos) Fail(where, name + " needs a component (.x, .y or .z)");
        const char c = name[dot + 1];
        if (c < 'x' || c > 'z') Fail(where, "unsupported component of " + name);
        out.component = static_cast<uint8_t>(c - 'x');
      } else if (dot != std::string::npos) {
        Fail(where, base + " has no components");
      }
      return out;
    }
    Fail(where, "unknown register " + name);
  }

  // --- Instructions --------------------------------------------------------------------------
  DecodedInstruction DecodeInstruction(const Instruction& instruction) {
    DecodedInstruction out;
    out.where = instruction.where;
    out.text = instruction.opcode;
    for (const std::string& m : instruction.modifiers) out.text += m;

    const OperationSpec* spec = nullptr;
    const bool is_barrier = instruction.opcode == "bar" || instruction.opcode == "barrier";
    if (is_barrier) {
      spec = &kBarrier;
    } else {
      for (const OperationSpec& row : kOperations) {
        if (row.opcode == instruction.opcode) {
          spec = &row;
          break;
        }
      }
    }
    if (spec == nullptr) {
      Fail(instruction.where, "unsupported instruction " + instruction.opcode);
    }
    out.operation = spec->operation;
    if (instruction.guard) {
      std::optional<uint32_t> guard = FindRegister(*instruction.guard);
      if (!guard) Fail(instruction.where, "unknown predicate " + *instruction.guard);
      if (code_.registers[*guard].type != ScalarType::kPred) {
        Fail(instruction.where, *instruction.guard + " guards an instruction but is not .pred");
      }
      out.guard = guard;
      out.guard_negated = instruction.guard_negated;
    }

    std::vector<ScalarType> types;
    ReadModifiers(instruction, *spec, is_barrier, out, types);
    if (types.size() < spec->min_types || types.size() > spec->max_types) {
      Fail(instruction.where,
           out.text + ": expected " +
               (spec->min_types == spec->max_types
                    ? std::to_string(spec->min_types)
                    : std::to_string(spec->min_types) + " to " +
                          std::to_string(spec->max_types)) +
               " type modifier(s), found " + std::to_string(types.size()));
    }
    if (!types.empty()) out.type = types[0];
    if (types.size() == 2) out.source_type = types[1];
    CheckModifierRules(instruction, out);

    // Operands.
    const size_t count = instruction.operands.size();
    if (count < spec->min_operands || count > spec->max_operands) {
      Fail(instruction.where, out.text + " takes " + std::to_string(spec->min_operands) +
                                  (spec->min_operands == spec->max_operands
                                       ? ""
                                       : " to " + std::to_string(spec->max_operands)) +
                                  " operands, found " + std::to_string(count));
    }
    for (size_t i = 0; i < count; ++i) {
      const Operand& operand = instruction.operands[i];
      if (operand.kind == Operand::Kind::kPredicatePair && i == 0 &&
          (out.operation == Operation::kSetp || out.operation == Operation::kShfl)) {
        DecodedOperand pair;
        pair.kind = DecodedOperand::Kind::kVector;
        pair.elements.push_back(DecodeRegister(operand.name, operand.where));
        pair.elements.push_back(DecodeRegister(operand.second, operand.where));
        out.operands.push_back(std::move(pair));
        continue;
      }
      out.operands.push_back(DecodeOperand(operand, out.operation, i == 0));
    }
    for (const Operand& operand : instruction.call_results) {
      out.call_results.push_back(DecodeOperand(operand, out.operation, false));
    }
    for (const Operand& operand : instruction.call_arguments) {
      out.call_arguments.push_back(DecodeOperand(operand, out.operation, false));
    }
    CheckOperandShapes(instruction, out);
    return out;
  }

  void ReadModifiers(const Instruction& instruction, const OperationSpec& spec, bool is_barrier,
                     DecodedInstruction& out, std::vector<ScalarType>& types) {
    const uint32_t allowed = spec.categories;
    for (const std::string& m : instruction.modifiers) {
      auto has = [&](uint32_t category) { return (allowed & category) != 0; };
      std::string_view name = std::string_view(m).substr(1);
      if (is_barrier) {
        if (m == ".sync") { out.operation = Operation::kBarSync; out.sync = true; continue; }
        if (m == ".arrive") { out.operation = Operation::kBarArrive; continue; }
        if (m == ".red") { out.operation = Operation::kBarRed; continue; }
        if (m == ".warp") { out.warp_barrier = true; continue; }
        if (m == ".aligned") { out.aligned = true; continue; }
        if (m == ".popc") { out.reduce_popc = true; continue; }
        if (std::optional<BoolOp> op = BoolOpOf(m); op && *op != BoolOp::kXor) {
          out.bool_op = *op;
          continue;
        }
      }
      if (has(kTypes)) {
        if (std::optional<ScalarType> type = ScalarTypeFromName(name)) {
          types.push_back(*type);
          continue;
        }
      }
      if (has(kMulMode)) {
        if (m == ".lo") { out.mul_mode = MulMode::kLo; continue; }
        if (m == ".hi") { out.mul_mode = MulMode::kHi; continue; }
        if (m == ".wide") { out.mul_mode = MulMode::kWide; continue; }
      }
      if (has(kCompare)) {
        if (std::optional<CompareOp> op = CompareOf(m)) {
          if (out.compare != CompareOp::kNone) Fail(instruction.where, "two comparisons in " + out.text);
          out.compare = *op;
          continue;
        }
      }
      if (has(kCombine)) {
        if (std::optional<BoolOp> op = BoolOpOf(m)) { out.combine = *op; continue; }
      }
      if (has(kAtomicOp)) {
        if (std::optional<AtomicOp> op = AtomicOf(m)) {
          if (out.atomic != AtomicOp::kNone) Fail(instruction.where, "two operations in " + out.text);
          out.atomic = *op;
          continue;
        }
      }
      if (has(kRound)) {
        if (std::optional<Rounding> r = RoundingOf(m)) { out.rounding = *r; continue; }
      }
      if (has(kRoundInt)) {
        if (std::optional<Rounding> r = RoundingIntOf(m)) { out.rounding = *r; continue; }
      }
      if (has(kFtz) && m == ".ftz") { out.ftz = true; continue; }
      if (has(kSat) && m == ".sat") { out.sat = true; continue; }
      if (has(kApprox) && m == ".approx") { out.approx = true; continue; }
      if (has(kFull) && m == ".full") { out.full = true; continue; }
      if (has(kCc) && m == ".cc") { out.cc = true; continue; }
      if (has(kNc) && m == ".nc") { out.non_coherent = true; continue; }
      if (has(kUni) && m == ".uni") { out.uniform = true; continue; }
      if (has(kSync) && m == ".sync") { out.sync = true; continue; }
      if (has(kAligned) && m == ".aligned") { out.aligned = true; continue; }
      if (has(kTo) && m == ".to") { out.cvta_to = true; continue; }
      if (has(kShiftAmt) && m == ".shiftamt") { out.bfind_shiftamt = true; continue; }
      if (has(kSpace)) {
        if (m == ".global") { out.space = StateSpace::kGlobal; continue; }
        if (m == ".shared" || m == ".shared::cta") { out.space = StateSpace::kShared; continue; }
        if (m == ".local") { out.space = StateSpace::kLocal; continue; }
        if (m == ".const") { out.space = StateSpace::kConst; continue; }
        if (m == ".param" || m == ".param::entry" || m == ".param::func") {
          out.space = StateSpace::kParam;
          continue;
        }
      }
      if (has(kVector) && (m == ".v2" || m == ".v4")) {
        out.vector_width = static_cast<uint32_t>(m[2] - '0');
        continue;
      }
      if (has(kCache) && IsCacheHint(m)) continue;
      if (has(kScope)) {
        if (m == ".cta") { out.scope = MemoryScope::kCta; continue; }
        if (m == ".cluster") { out.scope = MemoryScope::kCluster; continue; }
        if (m == ".gpu") { out.scope = MemoryScope::kGpu; continue; }
        if (m == ".sys") { out.scope = MemoryScope::kSys; continue; }
        if (m == ".relaxed") { out.order = MemoryOrder::kRelaxed; continue; }
        if (m == ".acquire") { out.order = MemoryOrder::kAcquire; continue; }
        if (m == ".release") { out.order = MemoryOrder::kRelease; continue; }
        if (m == ".acq_rel") { out.order = MemoryOrder::kAcqRel; continue; }
        if (m == ".sc") { out.order = MemoryOrder::kSc; continue; }
        if (m == ".weak") { out.order = MemoryOrder::kWeak; continue; }
        if (m == ".volatile") { out.order = MemoryOrder::kVolatile; continue; }
      }
      if (has(kMembarLevel)) {
        if (m == ".cta") { out.scope = MemoryScope::kCta; continue; }
        if (m == ".gl") { out.scope = MemoryScope::kGpu; continue; }
        if (m == ".sys") { out.scope = MemoryScope::kSys; continue; }
      }
      if (has(kShuffle)) {
        if (m == ".up") { out.shuffle = ShuffleMode::kUp; continue; }
        if (m == ".down") { out.shuffle = ShuffleMode::kDown; continue; }
        if (m == ".bfly") { out.shuffle = ShuffleMode::kBfly; continue; }
        if (m == ".idx") { out.shuffle = ShuffleMode::kIdx; continue; }
      }
      if (has(kVote)) {
        if (m == ".all") { out.vote = VoteMode::kAll; continue; }
        if (m == ".any") { out.vote = VoteMode::kAny; continue; }
        if (m == ".uni") { out.vote = VoteMode::kUni; continue; }
        if (m == ".ballot") { out.vote = VoteMode::kBallot; continue; }
      }
      if (has(kPermute)) {
        if (m == ".f4e") { out.permute = PermuteMode::kF4e; continue; }
        if (m == ".b4e") { out.permute = PermuteMode::kB4e; continue; }
        if (m == ".rc8") { out.permute = PermuteMode::kRc8; continue; }
        if (m == ".ecl") { out.permute = PermuteMode::kEcl; continue; }
        if (m == ".ecr") { out.permute = PermuteMode::kEcr; continue; }
        if (m == ".rc16") { out.permute = PermuteMode::kRc16; continue; }
      }
      if (has(kShf)) {
        if (m == ".l") { out.shift_direction = ShiftMode::kLeft; continue; }
        if (m == ".r") { out.shift_direction = ShiftMode::kRight; continue; }
        if (m == ".clamp") { out.shift = ShiftMode::kClamp; continue; }
        if (m == ".wrap") { out.shift = ShiftMode::kWrap; continue; }
      }
      if (has(kTexture) && ReadTextureModifier(m, spec.operation, out)) continue;
      if (spec.operation == Operation::kTestp) {
        // testp.finite/.infinite/.number/.notanumber/.normal/.subnormal: kept in `text`.
        static constexpr std::string_view kTests[] = {".finite", ".infinite", ".number",
                                                      ".notanumber", ".normal", ".subnormal"};
        if (std::find(std::begin(kTests), std::end(kTests), m) != std::end(kTests)) continue;
      }
      Fail(instruction.where, "unsupported modifier " + m + " on " + out.text);
    }
  }

  // A texture/surface modifier of `operation` (tex, tld4, txq, suld, sust, suq), read into out.
  static bool ReadTextureModifier(std::string_view m, Operation operation, DecodedInstruction& out) {
    static const std::pair<std::string_view, TextureGeometry> kGeometries[] = {
        {".1d", TextureGeometry::k1d},     {".2d", TextureGeometry::k2d},
        {".3d", TextureGeometry::k3d},     {".a1d", TextureGeometry::kA1d},
        {".a2d", TextureGeometry::kA2d},   {".cube", TextureGeometry::kCube},
        {".acube", TextureGeometry::kACube}, {".2dms", TextureGeometry::k2dms},
        {".a2dms", TextureGeometry::kA2dms}};
    static const std::pair<std::string_view, TextureQuery> kQueries[] = {
        {".width", TextureQuery::kWidth},   {".height", TextureQuery::kHeight},
        {".depth", TextureQuery::kDepth},   {".array_size", TextureQuery::kArraySize},
        {".num_mipmap_levels", TextureQuery::kNumMipmapLevels},
        {".num_samples", TextureQuery::kNumSamples}};
    const bool queries = operation == Operation::kTxq || operation == Operation::kSuq;
    if (!queries) {
      for (const auto& [name, geometry] : kGeometries) {
        if (m == name) {
          out.geometry = geometry;
          return true;
        }
      }
    }
    switch (operation) {
      case Operation::kTex:
        if (m == ".base") { out.lod = TextureLod::kBase; return true; }
        if (m == ".level") { out.lod = TextureLod::kLevel; return true; }
        if (m == ".grad") { out.lod = TextureLod::kGrad; return true; }
        return false;
      case Operation::kTld4:
        if (m.size() == 2 && std::string_view("rgba").find(m[1]) != std::string_view::npos) {
          out.gather_component = static_cast<uint8_t>(std::string_view("rgba").find(m[1]));
          return true;
        }
        return false;
      case Operation::kTxq:
      case Operation::kSuq:
        if (operation == Operation::kTxq && m == ".level") { out.query_level = true; return true; }
        for (const auto& [name, query] : kQueries) {
          if (m == name) {
            out.query = query;
            return true;
          }
        }
        return false;
      case Operation::kSuld:
      case Operation::kSust:
        if (m == ".b") { out.surface_raw = true; return true; }
        if (m == ".trap") { out.surface_clamp = SurfaceClamp::kTrap; return true; }
        if (m == ".clamp") { out.surface_clamp = SurfaceClamp::kClamp; return true; }
        if (m == ".zero") { out.surface_clamp = SurfaceClamp::kZero; return true; }
        return false;
      default:
        return false;
    }
  }

  // Rules between modifiers that the categories alone do not express.
  void CheckModifierRules(const Instruction& instruction, const DecodedInstruction& out) {
    auto fail = [&](const std::string& why) { Fail(instruction.where, out.text + ": " + why); };
    const bool is_float = IsFloat(out.type);
    const Operation op = out.operation;
    const bool rounded = out.rounding != Rounding::kNone;
    if (op == Operation::kMul || op == Operation::kMad) {
      if (!is_float && out.mul_mode == MulMode::kNone) fail("integer multiply needs .lo, .hi or .wide");
      if (is_float && out.mul_mode != MulMode::kNone) fail(".lo/.hi/.wide apply to integers only");
      if (op == Operation::kMad && out.type == ScalarType::kF64 && !rounded) {
        fail("mad.f64 needs a rounding modifier");
      }
    } else if (op == Operation::kMul24 || op == Operation::kMad24) {
      if (out.mul_mode != MulMode::kLo && out.mul_mode != MulMode::kHi) fail("needs .lo or .hi");
    } else if (op == Operation::kFma) {
      if (!rounded) fail("fma needs a rounding modifier (.rn .rz .rm .rp)");
    } else if (op == Operation::kDiv) {
      if (out.type == ScalarType::kF32 && !rounded && !out.approx && !out.full) {
        fail("div.f32 needs .approx, .full or a rounding modifier");
      }
      if (out.type == ScalarType::kF64 && !rounded) fail("div.f64 needs a rounding modifier");
    } else if (op == Operation::kSetp || op == Operation::kSet) {
      if (out.compare == CompareOp::kNone) fail("needs a comparison (.eq .lt ...)");
    } else if (op == Operation::kAtom || op == Operation::kRed) {
      if (out.atomic == AtomicOp::kNone) fail("needs an operation (.add .min ...)");
    } else if (op == Operation::kShfl) {
      if (out.shuffle == ShuffleMode::kNone) fail("needs a mode (.up .down .bfly .idx)");
    } else if (op == Operation::kVote) {
      if (out.vote == VoteMode::kNone) fail("needs a mode (.all .any .uni .ballot)");
    } else if (op == Operation::kCvta) {
      if (out.space == StateSpace::kGeneric) fail("needs a state space");
    } else if (op == Operation::kTex || op == Operation::kTld4 || op == Operation::kSuld || op == Operation::kSust) {
      if (out.geometry == TextureGeometry::kNone) fail("needs a geometry (.1d .2d .3d .a1d .a2d .cube .acube)");
      if ((op == Operation::kTex || op == Operation::kTld4) && out.vector_width != 4) fail("needs .v4");
      if ((op == Operation::kSuld || op == Operation::kSust) && !out.surface_raw) {
        fail("formatted surface access (.p) is not supported: only .b");
      }
    } else if (op == Operation::kTxq || op == Operation::kSuq) {
      if (out.query == TextureQuery::kNone) fail("needs an attribute (.width .height .depth ...)");
    } else if (op == Operation::kSqrt || op == Operation::kRcp) {
      if (is_float && !rounded && !out.approx) fail("needs a rounding modifier or .approx");
    } else if (op == Operation::kSin || op == Operation::kCos || op == Operation::kLg2 ||
               op == Operation::kEx2 || op == Operation::kTanh || op == Operation::kRsqrt) {
      if (!out.approx) fail("needs .approx (the only form PTX defines)");
    }
  }

  void CheckOperandShapes(const Instruction& instruction, const DecodedInstruction& out) {
    using Kind = DecodedOperand::Kind;
    auto fail = [&](const std::string& why) { Fail(instruction.where, out.text + ": " + why); };
    auto is_destination = [](const DecodedOperand& operand) {
      if (operand.kind == Kind::kRegister || operand.kind == Kind::kSink) return true;
      if (operand.kind != Kind::kVector) return false;
      for (const DecodedOperand& element : operand.elements) {
        if (element.kind != Kind::kRegister && element.kind != Kind::kSink) return false;
      }
      return true;
    };
    const Operation op = out.operation;
    if (op == Operation::kLd || op == Operation::kLdu) {
      if (!is_destination(out.operands[0])) fail("the destination must be a register");
      if (out.operands[1].kind != Kind::kAddress) fail("the source must be an address [..]");
    } else if (op == Operation::kSt) {
      if (out.operands[0].kind != Kind::kAddress) fail("the destination must be an address [..]");
    } else if (op == Operation::kAtom || op == Operation::kRed) {
      const size_t address = op == Operation::kAtom ? 1 : 0;
      if (out.operands[address].kind != Kind::kAddress) fail("needs an address [..]");
      const size_t expected =
          (op == Operation::kAtom ? 3u : 2u) + (out.atomic == AtomicOp::kCas ? 1u : 0u);
      if (out.operands.size() != expected) fail("wrong number of operands");
    } else if (op == Operation::kTex || op == Operation::kTld4 || op == Operation::kSuld) {
      if (!is_destination(out.operands[0])) fail("the destination must be registers");
      if (out.operands[1].kind != Kind::kImageAddress) fail("the source must be an image address [a, c]");
    } else if (op == Operation::kSust) {
      if (out.operands[0].kind != Kind::kImageAddress) fail("the destination must be an image address [a, c]");
    } else if (op == Operation::kTxq || op == Operation::kSuq) {
      if (!is_destination(out.operands[0])) fail("the destination must be a register");
      if (out.operands[1].kind != Kind::kAddress || !out.operands[1].has_base_register || out.operands[1].bits != 0) {
        fail("the source must be a handle register [a]");
      }
    } else if (op == Operation::kBra) {
      if (out.operands[0].kind != Kind::kLabel) fail("the target must be a label");
    } else if (op == Operation::kCall) {
      if (out.operands[0].kind != Kind::kFunction) fail("indirect calls are not supported");
    } else if (op != Operation::kPrefetch) {
      const bool first_is_source = op == Operation::kBarSync || op == Operation::kBarArrive ||
                                   op == Operation::kNanosleep || op == Operation::kPmevent;
      if (!out.operands.empty() && !first_is_source && !is_destination(out.operands[0])) {
        fail("the destination must be a register");
      }
      for (size_t i = 1; i < out.operands.size(); ++i) {
        if (out.operands[i].kind == Kind::kAddress) fail("an address [..] is not a value here");
        if (out.operands[i].kind == Kind::kLabel) fail("a label is not a value");
      }
    }
  }

  // --- Blocks --------------------------------------------------------------------------------
  void BuildBlocks() {
    const uint32_t n = static_cast<uint32_t>(code_.instructions.size());
    std::vector<bool> leader(n + 1, false);
    leader[0] = true;
    for (const auto& [name, target] : labels_) leader[target] = true;
    for (uint32_t i = 0; i < n; ++i) {
      const Operation op = code_.instructions[i].operation;
      if (op == Operation::kBra || op == Operation::kRet || op == Operation::kExit ||
          op == Operation::kTrap) {
        leader[i + 1] = true;
      }
    }
    code_.block_of_instruction.assign(n + 1, 0);
    for (uint32_t i = 0; i <= n; ++i) {
      if (leader[i] && (i < n || labels_target(n))) {
        BasicBlock block;
        block.first = i;
        code_.blocks.push_back(block);
      }
      code_.block_of_instruction[i] = static_cast<uint32_t>(code_.blocks.size() - 1);
    }
    for (size_t b = 0; b < code_.blocks.size(); ++b) {
      code_.blocks[b].end =
          b + 1 < code_.blocks.size() ? code_.blocks[b + 1].first : n;
    }
    std::vector<std::vector<uint32_t>> successors(code_.blocks.size());
    for (size_t b = 0; b < code_.blocks.size(); ++b) {
      BasicBlock& block = code_.blocks[b];
      const uint32_t next = static_cast<uint32_t>(b + 1);
      const bool has_next = next < code_.blocks.size();
      if (block.end == block.first) continue;  // the empty block after a final label: an exit
      const DecodedInstruction& last = code_.instructions[block.end - 1];
      const bool guarded = last.guard.has_value();
      std::vector<uint32_t>& out = successors[b];
      const Operation op = last.operation;
      if (op == Operation::kBra) {
        out.push_back(code_.block_of_instruction[last.operands[0].label]);
        if (guarded) out.push_back(has_next ? next : kExitBlock);
      } else if (op == Operation::kRet || op == Operation::kExit || op == Operation::kTrap) {
        if (guarded) {
          out.push_back(has_next ? next : kExitBlock);
          out.push_back(kExitBlock);
        }
      } else if (has_next) {
        out.push_back(next);
      }
      std::sort(out.begin(), out.end());
      out.erase(std::unique(out.begin(), out.end()), out.end());
      if (out.size() == 1 && out[0] == kExitBlock) out.clear();
      block.successors = out;
    }
    const std::vector<uint32_t> ipdom = ImmediatePostDominators(successors);
    for (size_t b = 0; b < code_.blocks.size(); ++b) {
      code_.blocks[b].immediate_post_dominator = ipdom[b];
    }
  }

  bool labels_target(uint32_t index) const {
    for (const auto& [name, target] : labels_) {
      if (target == index) return true;
    }
    return false;
  }

  const Module& module_;
  const Function& function_;
  FunctionCode code_;
  std::unordered_map<std::string, uint32_t> single_registers_;
  std::unordered_map<std::string, std::pair<uint32_t, uint32_t>> register_ranges_;
  std::unordered_map<std::string, uint32_t> variables_;
  std::map<std::string, uint32_t> labels_;
};

}  // namespace

std::vector<uint32_t> ImmediatePostDominators(
    const std::vector<std::vector<uint32_t>>& successors) {
  // Post-dominators are the dominators of the reversed graph rooted at a virtual exit node
  // (index n) that every returning block (no successors, or an explicit kExitBlock edge)
  // flows into. Cooper, Harvey, Kennedy: "A Simple, Fast Dominance Algorithm" (2001).
  const uint32_t n = static_cast<uint32_t>(successors.size());
  const uint32_t exit = n;
  std::vector<std::vector<uint32_t>> forward(n + 1);   // successors, exit mapped to n
  std::vector<std::vector<uint32_t>> reverse(n + 1);   // predecessors in the original graph
  for (uint32_t b = 0; b < n; ++b) {
    if (successors[b].empty()) forward[b].push_back(exit);
    for (uint32_t s : successors[b]) forward[b].push_back(s == kExitBlock ? exit : s);
    for (uint32_t s : forward[b]) reverse[s].push_back(b);
  }
  // Postorder of the reversed graph from the exit (iteratively: no recursion on user input).
  std::vector<uint32_t> order;
  std::vector<uint32_t> number(n + 1, kExitBlock);
  std::vector<bool> visited(n + 1, false);
  std::vector<std::pair<uint32_t, size_t>> stack{{exit, 0}};
  visited[exit] = true;
  while (!stack.empty()) {
    auto& [node, next_edge] = stack.back();
    if (next_edge < reverse[node].size()) {
      const uint32_t pred = reverse[node][next_edge++];
      if (!visited[pred]) {
        visited[pred] = true;
        stack.push_back({pred, 0});
      }
      continue;
    }
    number[node] = static_cast<uint32_t>(order.size());
    order.push_back(node);
    stack.pop_back();
  }
  std::vector<uint32_t> idom(n + 1, kExitBlock);
  idom[exit] = exit;
  auto intersect = [&](uint32_t a, uint32_t b) {
    while (a != b) {
      while (number[a] < number[b]) a = idom[a];
      while (number[b] < number[a]) b = idom[b];
    }
    return a;
  };
  bool changed = true;
  while (changed) {
    changed = false;
    for (size_t i = order.size(); i-- > 0;) {  // reverse postorder
      const uint32_t b = order[i];
      if (b == exit) continue;
      uint32_t new_idom = kExitBlock;
      for (uint32_t s : forward[b]) {  // predecessors in the reversed graph
        if (idom[s] == kExitBlock) continue;
        new_idom = new_idom == kExitBlock ? s : intersect(s, new_idom);
      }
      if (new_idom != idom[b]) {
        idom[b] = new_idom;
        changed = true;
      }
    }
  }
  std::vector<uint32_t> result(n, kExitBlock);
  for (uint32_t b = 0; b < n; ++b) {
    // Blocks that never reach the exit (endless loops) and those whose only post-dominator is
    // the exit itself reconverge nowhere inside the function.
    if (idom[b] != kExitBlock && idom[b] != exit) result[b] = idom[b];
  }
  return result;
}

DecodeResult DecodeModule(const Module& module) {
  DecodeResult result;
  try {
    DecodedModule decoded;
    decoded.address_size = module.address_size;
    for (const Function& function : module.functions) {
      if (!function.has_body) continue;
      decoded.functions.push_back(FunctionDecoder(module, function).Decode());
    }
    result.module = std::move(decoded);
  } catch (const DecodeFailure& failure) {
    result.error = failure.error;
  }
  return result;
}

}  // namespace vksim::ptx_exec
