// Atomics, barriers and subgroup operations as PTX. Atomics become atom.{global,shared}; a
// workgroup control barrier becomes bar.sync 0 (after membar.gl when its memory scope reaches
// past the workgroup); subgroup operations become shfl.sync / vote.sync over the lanes that are
// active when they run (activemask), so they see exactly the lanes SPIR-V says they see.
// Reductions and scans visit the warp's lanes in ascending order with a loop of shuffles,
// accumulating only active lanes (in a cluster, when clustered), which gives the same result
// for any active mask - not the fastest PTX, but never a wrong one.
#include <cmath>

#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

namespace {

bool Is64(const std::string& reg) { return reg.rfind("%rd", 0) == 0 || reg.rfind("%fd", 0) == 0; }

}  // namespace

std::string Translator::ActiveMask() {
  const std::string mask = NewReg(RegClass::kB32);
  Emit("activemask.b32 " + mask);
  return mask;
}

bool Translator::TranslateAtomic(const SpirvInstruction& inst) {
  const char* operation = nullptr;
  bool is_signed = false, has_value = true, bits = false;
  switch (inst.opcode) {
    case spv::OpAtomicLoad: {
      const Pointer p = *Get(inst.Operand(0)).pointer;
      Value v;
      LoadInto(p, inst.type_id, 0, &v.scalars);
      Set(inst.result_id, std::move(v));
      return true;
    }
    case spv::OpAtomicStore: {
      const Pointer p = *Get(inst.Operand(0)).pointer;
      const Value value = Get(inst.Operand(3));
      size_t next = 0;
      StoreFrom(p, p.pointee, 0, value.scalars, &next);
      return true;
    }
    case spv::OpAtomicExchange: operation = "exch"; bits = true; break;
    case spv::OpAtomicCompareExchange: operation = "cas"; bits = true; break;
    case spv::OpAtomicIIncrement: operation = "add"; has_value = false; break;
    case spv::OpAtomicIDecrement: operation = "add"; has_value = false; break;
    case spv::OpAtomicIAdd: operation = "add"; break;
    case spv::OpAtomicISub: operation = "add"; break;
    case spv::OpAtomicSMin: operation = "min"; is_signed = true; break;
    case spv::OpAtomicUMin: operation = "min"; break;
    case spv::OpAtomicSMax: operation = "max"; is_signed = true; break;
    case spv::OpAtomicUMax: operation = "max"; break;
    case spv::OpAtomicAnd: operation = "and"; bits = true; break;
    case spv::OpAtomicOr: operation = "or"; bits = true; break;
    case spv::OpAtomicXor: operation = "xor"; bits = true; break;
    case spv::OpAtomicFAddEXT: operation = "add"; break;
    case spv::OpAtomicFMinEXT:
    case spv::OpAtomicFMaxEXT:
      AtomicFloatMinMax(inst);
      return true;
    default:
      return false;
  }
  const Pointer p = *Get(inst.Operand(0)).pointer;
  if (p.space != Space::kGlobal && p.space != Space::kShared) Refuse(inst, "atomics outside buffers and workgroup memory");
  const uint32_t t = inst.type_id;
  if (IsNarrowInt(t)) Refuse(inst, "8- and 16-bit atomics have no PTX instruction");
  const RegClass c = ClassOf(t);
  const bool is_float = Type(t).kind == SpirvType::Kind::kFloat;
  // exch and cas move bits (.b32/.b64 also for floats); add is typed.
  const std::string type = bits ? BitType(t) : is_float ? FloatType(t) : IntType(t, is_signed);
  std::string value;
  if (inst.opcode == spv::OpAtomicIIncrement || inst.opcode == spv::OpAtomicIDecrement) {
    value = ConstantReg(t, inst.opcode == spv::OpAtomicIIncrement ? 1 : ~uint64_t{0});
  } else if (has_value) {
    value = Get(inst.Operand(inst.opcode == spv::OpAtomicCompareExchange ? 4 : 3)).scalars.at(0);
    if (inst.opcode == spv::OpAtomicISub) value = Op1(c, "neg" + IntType(t, true), value);
  }
  const std::string result = NewReg(c);
  std::string line = std::string("atom") + SpaceName(p.space) + "." + operation + type + " " + result + ", " + Address(p, 0);
  if (inst.opcode == spv::OpAtomicCompareExchange) line += ", " + Get(inst.Operand(5)).scalars.at(0);
  line += ", " + value;
  Emit(line);
  Value v;
  v.scalars.push_back(result);
  Set(inst.result_id, std::move(v));
  return true;
}

// PTX has no atom.min/max for 32/64-bit floats (CUDA has no atomicMin(float*) either): a
// compare-and-swap loop, as CUDA code writes it. min/max.fN give SPIR-V's FMin/FMax (a NaN
// operand yields the other, -0 < +0); the loop ends when no other store came in between, and
// the result is the value the successful swap replaced.
void Translator::AtomicFloatMinMax(const SpirvInstruction& inst) {
  const Pointer p = *Get(inst.Operand(0)).pointer;
  if (p.space != Space::kGlobal && p.space != Space::kShared) Refuse(inst, "atomics outside buffers and workgroup memory");
  const uint32_t t = inst.type_id;
  const uint32_t width = ScalarWidth(t);
  if (width != 32 && width != 64) Refuse(inst, "16-bit float atomic min/max are not translated");
  const RegClass float_class = ClassOf(t);
  const RegClass bits_class = width == 64 ? RegClass::kB64 : RegClass::kB32;
  const std::string b = ".b" + std::to_string(width);
  const std::string value = Get(inst.Operand(3)).scalars.at(0);
  const std::string expected = NewReg(bits_class);
  Emit(std::string("ld") + SpaceName(p.space) + b + " " + expected + ", " + Address(p, 0));
  const std::string loop = NewLabel("atomic_retry");
  *out_ += loop + ":\n";
  const std::string current = Op1(float_class, "mov" + b, expected);
  const std::string desired = Op2(float_class, std::string(inst.opcode == spv::OpAtomicFMinEXT ? "min" : "max") + FloatType(t), current, value);
  const std::string found = NewReg(bits_class);
  Emit(std::string("atom") + SpaceName(p.space) + ".cas" + b + " " + found + ", " + Address(p, 0) + ", " + expected + ", " +
       Op1(bits_class, "mov" + b, desired));
  const std::string retry = Op2(RegClass::kPred, "setp.ne" + b, found, expected);
  Emit("mov" + b + " " + expected + ", " + found);
  Emit("@" + retry + " bra " + loop);
  Value v;
  v.scalars.push_back(Op1(float_class, "mov" + b, found));
  Set(inst.result_id, std::move(v));
}

bool Translator::TranslateBarrier(const SpirvInstruction& inst) {
  auto scope_of = [&](size_t i) {
    std::optional<uint64_t> scope = EvaluateConstantInteger(inst.Operand(i));
    if (!scope) Refuse(inst, "a scope that is not a constant");
    return static_cast<spv::Scope>(*scope);
  };
  auto semantics_of = [&](size_t i) { return EvaluateConstantInteger(inst.Operand(i)).value_or(0); };
  switch (inst.opcode) {
    case spv::OpControlBarrier: {
      const spv::Scope execution = scope_of(0), memory = scope_of(1);
      const uint64_t semantics = semantics_of(2);
      if (execution == spv::ScopeSubgroup) {
        // The lanes that are active are the lanes that run together: nothing to wait for.
        if (semantics != 0) Emit(memory == spv::ScopeDevice || memory == spv::ScopeCrossDevice ? "membar.gl" : "membar.cta");
        return true;
      }
      if (execution != spv::ScopeWorkgroup) Refuse(inst, "a control barrier wider than the workgroup");
      if (semantics != 0 && (memory == spv::ScopeDevice || memory == spv::ScopeCrossDevice || memory == spv::ScopeQueueFamily)) {
        Emit("membar.gl");
      }
      Emit("bar.sync 0");
      return true;
    }
    case spv::OpMemoryBarrier: {
      const spv::Scope memory = scope_of(0);
      Emit(memory == spv::ScopeWorkgroup || memory == spv::ScopeSubgroup || memory == spv::ScopeInvocation ? "membar.cta" : "membar.gl");
      return true;
    }
    default:
      return false;
  }
}

bool Translator::TranslateSubgroup(const SpirvInstruction& inst) {
  const spv::Op op = inst.opcode;
  if (op < spv::OpGroupNonUniformElect || op > spv::OpGroupNonUniformQuadSwap) {
    if (op != spv::OpGroupNonUniformRotateKHR) return false;
  }
  if (EvaluateConstantInteger(inst.Operand(0)).value_or(0) != spv::ScopeSubgroup) Refuse(inst, "a non-uniform group wider than the subgroup");
  const std::string width = std::to_string(options_.warp_width);
  // Shuffles one scalar of any class: predicates and 64-bit values go through 32-bit words.
  auto shuffle = [&](RegClass c, const std::string& value, const char* mode, const std::string& lane,
                     const std::string& mask) -> std::string {
    const std::string clamp = std::string(mode) == "up" ? "0" : "31";
    auto word = [&](const std::string& w) {
      const std::string r = NewReg(RegClass::kB32);
      Emit(std::string("shfl.sync.") + mode + ".b32 " + r + ", " + w + ", " + lane + ", " + clamp + ", " + mask);
      return r;
    };
    switch (c) {
      case RegClass::kPred: {
        const std::string r = word(Op3(RegClass::kB32, "selp.u32", "1", "0", value));
        return Op2(RegClass::kPred, "setp.ne.u32", r, "0");
      }
      case RegClass::kB32: return word(value);
      case RegClass::kF32: return Op1(RegClass::kF32, "mov.b32", word(Op1(RegClass::kB32, "mov.b32", value)));
      case RegClass::kB64:
      case RegClass::kF64: {
        const std::string bits = c == RegClass::kF64 ? Op1(RegClass::kB64, "mov.b64", value) : value;
        const std::string joined = Join64(word(SplitLow(bits)), word(SplitHigh(bits)));
        return c == RegClass::kF64 ? Op1(RegClass::kF64, "mov.b64", joined) : joined;
      }
      case RegClass::kB16: return HalfFromBits(word(HalfBits(value)));  // a half
    }
    Refuse(inst, "a value of no register class");
  };
  const std::string lane = Special("%laneid");
  const std::vector<uint32_t> types = ScalarTypes(inst.type_id);
  Value v;
  auto first_lane = [&](const std::string& mask) {
    const std::string lowest = Op2(RegClass::kB32, "and.b32", mask, Op1(RegClass::kB32, "neg.s32", mask));
    return Op1(RegClass::kB32, "bfind.u32", lowest);
  };
  auto ballot_word = [&](size_t operand) { return Get(inst.Operand(operand)).scalars.at(0); };
  switch (op) {
    case spv::OpGroupNonUniformElect: {
      const std::string mask = ActiveMask();
      v.scalars.push_back(Op2(RegClass::kPred, "setp.eq.u32", lane, first_lane(mask)));
      break;
    }
    case spv::OpGroupNonUniformAll:
    case spv::OpGroupNonUniformAny: {
      const std::string mask = ActiveMask();
      const std::string r = NewReg(RegClass::kPred);
      Emit(std::string("vote.sync.") + (op == spv::OpGroupNonUniformAll ? "all" : "any") + ".pred " + r + ", " +
           Get(inst.Operand(1)).scalars.at(0) + ", " + mask);
      v.scalars.push_back(r);
      break;
    }
    case spv::OpGroupNonUniformAllEqual: {
      const std::string mask = ActiveMask();
      const std::string first = first_lane(mask);
      const std::vector<uint32_t> value_types = ScalarTypes(ResultType(inst.Operand(1)));
      const std::vector<std::string> value = Get(inst.Operand(1)).scalars;
      std::string same;
      for (size_t i = 0; i < value.size(); ++i) {
        const RegClass c = ClassOf(value_types[i]);
        const std::string other = shuffle(c, value[i], "idx", first, mask);
        std::string eq;
        if (c == RegClass::kPred) {
          eq = Op1(RegClass::kPred, "not.pred", Op2(RegClass::kPred, "xor.pred", value[i], other));
        } else {
          eq = Op2(RegClass::kPred, "setp.eq" + (c == RegClass::kF32 || c == RegClass::kF64 || c == RegClass::kB16 ? FloatType(value_types[i]) : BitType(value_types[i])), value[i], other);
        }
        same = same.empty() ? eq : Op2(RegClass::kPred, "and.pred", same, eq);
      }
      const std::string r = NewReg(RegClass::kPred);
      Emit("vote.sync.all.pred " + r + ", " + same + ", " + mask);
      v.scalars.push_back(r);
      break;
    }
    case spv::OpGroupNonUniformBroadcast:
    case spv::OpGroupNonUniformBroadcastFirst:
    case spv::OpGroupNonUniformShuffle:
    case spv::OpGroupNonUniformShuffleXor:
    case spv::OpGroupNonUniformShuffleUp:
    case spv::OpGroupNonUniformShuffleDown:
    case spv::OpGroupNonUniformQuadBroadcast:
    case spv::OpGroupNonUniformQuadSwap: {
      const std::string mask = ActiveMask();
      std::string index;
      const char* mode = "idx";
      if (op == spv::OpGroupNonUniformBroadcastFirst) {
        index = first_lane(mask);
      } else {
        index = Get(inst.Operand(2)).scalars.at(0);
        if (Is64(index)) index = Op1(RegClass::kB32, "cvt.u32.u64", index);
      }
      if (op == spv::OpGroupNonUniformShuffleXor) mode = "bfly";
      if (op == spv::OpGroupNonUniformShuffleUp) mode = "up";
      if (op == spv::OpGroupNonUniformShuffleDown) mode = "down";
      if (op == spv::OpGroupNonUniformQuadBroadcast) {
        index = Op2(RegClass::kB32, "or.b32", Op2(RegClass::kB32, "and.b32", lane, "-4"), index);
      }
      if (op == spv::OpGroupNonUniformQuadSwap) {
        const uint64_t direction = EvaluateConstantInteger(inst.Operand(2)).value_or(0);
        index = std::to_string(direction == 0 ? 1 : direction == 1 ? 2 : 3);
        mode = "bfly";
      }
      const std::vector<std::string> value = Get(inst.Operand(1)).scalars;
      for (size_t i = 0; i < value.size(); ++i) v.scalars.push_back(shuffle(ClassOf(types[i]), value[i], mode, index, mask));
      break;
    }
    case spv::OpGroupNonUniformBallot: {
      const std::string mask = ActiveMask();
      const std::string r = NewReg(RegClass::kB32);
      Emit("vote.sync.ballot.b32 " + r + ", " + Get(inst.Operand(1)).scalars.at(0) + ", " + mask);
      v.scalars = {r, ConstantReg(types[1], 0), ConstantReg(types[2], 0), ConstantReg(types[3], 0)};
      break;
    }
    case spv::OpGroupNonUniformInverseBallot: {
      const std::string bit = Op2(RegClass::kB32, "and.b32", Op2(RegClass::kB32, "shr.u32", ballot_word(1), lane), "1");
      v.scalars.push_back(Op2(RegClass::kPred, "setp.ne.u32", bit, "0"));
      break;
    }
    case spv::OpGroupNonUniformBallotBitExtract: {
      const std::vector<std::string> words = Get(inst.Operand(1)).scalars;
      std::string index = Get(inst.Operand(2)).scalars.at(0);
      if (Is64(index)) index = Op1(RegClass::kB32, "cvt.u32.u64", index);
      const std::string which = Op2(RegClass::kB32, "shr.u32", index, "5");
      std::string word = words[0];
      for (size_t i = 1; i < 4; ++i) {
        word = Select(RegClass::kB32, Op2(RegClass::kPred, "setp.eq.u32", which, std::to_string(i)), words[i], word);
      }
      const std::string bit = Op2(RegClass::kB32, "and.b32", Op2(RegClass::kB32, "shr.u32", word, Op2(RegClass::kB32, "and.b32", index, "31")), "1");
      v.scalars.push_back(Op2(RegClass::kPred, "setp.ne.u32", bit, "0"));
      break;
    }
    case spv::OpGroupNonUniformBallotBitCount: {
      const uint64_t group = EvaluateConstantInteger(inst.Operand(1)).value_or(0);
      (void)group;
      const uint32_t operation = inst.Operand(1);
      std::string word = ballot_word(2);
      if (options_.warp_width != 32) Refuse(inst, "ballot counts need 32-lane warps");
      if (operation == spv::GroupOperationInclusiveScan) word = Op2(RegClass::kB32, "and.b32", word, Special("%lanemask_le"));
      if (operation == spv::GroupOperationExclusiveScan) word = Op2(RegClass::kB32, "and.b32", word, Special("%lanemask_lt"));
      if (operation > spv::GroupOperationExclusiveScan) Refuse(inst, "a clustered ballot count");
      v.scalars.push_back(Op1(RegClass::kB32, "popc.b32", word));
      break;
    }
    case spv::OpGroupNonUniformBallotFindLSB: {
      const std::string word = ballot_word(1);
      v.scalars.push_back(Op1(RegClass::kB32, "bfind.u32", Op2(RegClass::kB32, "and.b32", word, Op1(RegClass::kB32, "neg.s32", word))));
      break;
    }
    case spv::OpGroupNonUniformBallotFindMSB:
      v.scalars.push_back(Op1(RegClass::kB32, "bfind.u32", ballot_word(1)));
      break;
    case spv::OpGroupNonUniformIAdd: case spv::OpGroupNonUniformFAdd: case spv::OpGroupNonUniformIMul:
    case spv::OpGroupNonUniformFMul: case spv::OpGroupNonUniformSMin: case spv::OpGroupNonUniformUMin:
    case spv::OpGroupNonUniformFMin: case spv::OpGroupNonUniformSMax: case spv::OpGroupNonUniformUMax:
    case spv::OpGroupNonUniformFMax: case spv::OpGroupNonUniformBitwiseAnd: case spv::OpGroupNonUniformBitwiseOr:
    case spv::OpGroupNonUniformBitwiseXor: case spv::OpGroupNonUniformLogicalAnd: case spv::OpGroupNonUniformLogicalOr:
    case spv::OpGroupNonUniformLogicalXor: {
      const uint32_t operation = inst.Operand(1);
      uint64_t cluster = 0;
      if (operation == spv::GroupOperationClusteredReduce) {
        std::optional<uint64_t> size = EvaluateConstantInteger(inst.Operand(3));
        if (!size) Refuse(inst, "a cluster size that is not a constant");
        cluster = *size;
      } else if (operation > spv::GroupOperationExclusiveScan) {
        Refuse(inst, "group operation " + std::to_string(operation));
      }
      const std::vector<std::string> value = Get(inst.Operand(2)).scalars;
      const std::string mask = ActiveMask();
      for (size_t s = 0; s < value.size(); ++s) {
        const uint32_t t = types[s];
        const RegClass c = ClassOf(t);
        const bool logical = c == RegClass::kPred;
        // Logical operations run on 0/1 words.
        const RegClass work = logical ? RegClass::kB32 : c;
        const bool signed_order = op == spv::OpGroupNonUniformSMin || op == spv::OpGroupNonUniformSMax;
        const std::string x = logical ? Op3(RegClass::kB32, "selp.u32", "1", "0", value[s])
                              : signed_order ? SignExtend(t, value[s]) : value[s];
        const bool is_float = c == RegClass::kF32 || c == RegClass::kF64 || c == RegClass::kB16;
        const std::string w = std::to_string(logical ? 32 : RegisterWidth(t));
        std::string combine;
        uint64_t identity = 0;
        double float_identity = 0;
        switch (op) {
          case spv::OpGroupNonUniformIAdd: combine = "add.s" + w; break;
          case spv::OpGroupNonUniformFAdd: combine = "add.rn.f" + w; float_identity = -0.0; break;
          case spv::OpGroupNonUniformIMul: combine = "mul.lo.s" + w; identity = 1; break;
          case spv::OpGroupNonUniformFMul: combine = "mul.rn.f" + w; float_identity = 1.0; break;
          case spv::OpGroupNonUniformSMin: combine = "min.s" + w; identity = w == "32" ? 0x7fffffffu : 0x7fffffffffffffffull; break;
          case spv::OpGroupNonUniformUMin: combine = "min.u" + w; identity = ~uint64_t{0}; break;
          case spv::OpGroupNonUniformFMin: combine = "min.f" + w; float_identity = HUGE_VAL; break;
          case spv::OpGroupNonUniformSMax: combine = "max.s" + w; identity = w == "32" ? 0x80000000u : 0x8000000000000000ull; break;
          case spv::OpGroupNonUniformUMax: combine = "max.u" + w; identity = 0; break;
          case spv::OpGroupNonUniformFMax: combine = "max.f" + w; float_identity = -HUGE_VAL; break;
          case spv::OpGroupNonUniformBitwiseAnd: case spv::OpGroupNonUniformLogicalAnd:
            combine = "and.b" + w; identity = logical ? 1 : ~uint64_t{0}; break;
          case spv::OpGroupNonUniformBitwiseOr: case spv::OpGroupNonUniformLogicalOr: combine = "or.b" + w; break;
          case spv::OpGroupNonUniformBitwiseXor: case spv::OpGroupNonUniformLogicalXor: combine = "xor.b" + w; break;
          default: break;
        }
        std::string start;
        if (is_float) {
          start = FloatConst(t, float_identity);
        } else if (logical) {
          start = Mov(RegClass::kB32, std::to_string(identity));
        } else if (IsNarrowInt(t)) {
          start = Mov(RegClass::kB32, std::to_string(static_cast<uint32_t>(identity)));  // unwrapped
        } else {
          start = ConstantReg(t, identity);
        }
        const std::string acc = Mov(work, start);
        const std::string i = Mov(RegClass::kB32, "0");
        const std::string loop = NewLabel("lanes");
        *out_ += loop + ":\n";
        const std::string other = shuffle(work, x, "idx", i, mask);
        const std::string active_bit = Op2(RegClass::kB32, "and.b32", Op2(RegClass::kB32, "shr.u32", mask, i), "1");
        std::string take = Op2(RegClass::kPred, "setp.ne.u32", active_bit, "0");
        if (operation == spv::GroupOperationInclusiveScan) take = Op2(RegClass::kPred, "and.pred", take, Op2(RegClass::kPred, "setp.le.u32", i, lane));
        if (operation == spv::GroupOperationExclusiveScan) take = Op2(RegClass::kPred, "and.pred", take, Op2(RegClass::kPred, "setp.lt.u32", i, lane));
        if (cluster != 0) {
          const std::string cluster_mask = std::to_string(~static_cast<uint32_t>(cluster - 1));
          const std::string mine = Op2(RegClass::kB32, "and.b32", lane, cluster_mask);
          const std::string theirs = Op2(RegClass::kB32, "and.b32", i, cluster_mask);
          take = Op2(RegClass::kPred, "and.pred", take, Op2(RegClass::kPred, "setp.eq.u32", mine, theirs));
        }
        Emit("@" + take + " " + combine + " " + acc + ", " + acc + ", " + other);
        Emit("add.u32 " + i + ", " + i + ", 1");
        const std::string again = Op2(RegClass::kPred, "setp.lt.u32", i, width);
        Emit("@" + again + " bra " + loop);
        v.scalars.push_back(logical ? Op2(RegClass::kPred, "setp.ne.u32", acc, "0") : Wrap(t, acc));
      }
      break;
    }
    default:
      Refuse(inst, "not translated to PTX yet");
  }
  Set(inst.result_id, std::move(v));
  return true;
}

}  // namespace vksim::spirv_to_ptx
