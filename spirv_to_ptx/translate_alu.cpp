// Arithmetic, logic, comparison, composite and conversion instructions (SPIR-V 3.42.11-13,
// 3.42.15-16) as PTX, scalar by scalar. Floats round to nearest even (.rn) and no multiply-add
// is fused that the shader did not write, like the SPIR-V path in its precise mode. Integer
// results SPIR-V leaves undefined (division by zero, shifts past the width, float-to-int
// overflow) are PTX's, which simt/scalar_semantics.h also gives the SPIR-V path.
#include <bit>
#include <cmath>

#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

namespace {

bool Is64(const std::string& reg) { return reg.rfind("%rd", 0) == 0 || reg.rfind("%fd", 0) == 0; }

}  // namespace

// --- helpers shared by the families ------------------------------------------------------------

std::string Translator::Op1(RegClass c, const std::string& opcode, const std::string& a) {
  const std::string reg = NewReg(c);
  Emit(opcode + " " + reg + ", " + a);
  return reg;
}

std::string Translator::Op2(RegClass c, const std::string& opcode, const std::string& a, const std::string& b) {
  const std::string reg = NewReg(c);
  Emit(opcode + " " + reg + ", " + a + ", " + b);
  return reg;
}

std::string Translator::Op3(RegClass c, const std::string& opcode, const std::string& a, const std::string& b,
                            const std::string& d) {
  const std::string reg = NewReg(c);
  Emit(opcode + " " + reg + ", " + a + ", " + b + ", " + d);
  return reg;
}

std::string Translator::Select(RegClass c, const std::string& cond, const std::string& if_true,
                               const std::string& if_false) {
  if (c == RegClass::kPred) {
    const std::string t = Op2(RegClass::kPred, "and.pred", cond, if_true);
    const std::string not_cond = Op1(RegClass::kPred, "not.pred", cond);
    const std::string f = Op2(RegClass::kPred, "and.pred", not_cond, if_false);
    return Op2(RegClass::kPred, "or.pred", t, f);
  }
  const std::string reg = NewReg(c);
  Emit(std::string("selp") + RegType(c) + " " + reg + ", " + if_true + ", " + if_false + ", " + cond);
  return reg;
}

std::string Translator::BoolToInt(const std::string& pred, uint32_t int_type) {
  const RegClass c = ClassOf(int_type);
  const std::string reg = NewReg(c);
  Emit(std::string("selp") + (c == RegClass::kB64 ? ".u64 " : ".u32 ") + reg + ", 1, 0, " + pred);
  return reg;
}

std::string Translator::SplitLow(const std::string& reg64) {
  return Op1(RegClass::kB32, "cvt.u32.u64", reg64);
}

std::string Translator::SplitHigh(const std::string& reg64) {
  const std::string shifted = Op2(RegClass::kB64, "shr.u64", reg64, "32");
  return Op1(RegClass::kB32, "cvt.u32.u64", shifted);
}

std::string Translator::Join64(const std::string& low, const std::string& high) {
  const std::string h = Op1(RegClass::kB64, "cvt.u64.u32", high);
  const std::string hs = Op2(RegClass::kB64, "shl.b64", h, "32");
  const std::string l = Op1(RegClass::kB64, "cvt.u64.u32", low);
  return Op2(RegClass::kB64, "or.b64", hs, l);
}

std::vector<std::string> Translator::Unary(const SpirvInstruction& inst, uint32_t operand,
                                           const std::function<std::string(uint32_t, const std::string&)>& op) {
  const std::vector<uint32_t> types = ScalarTypes(ResultType(operand));
  const std::vector<std::string> a = Get(operand).scalars;
  std::vector<std::string> out;
  (void)inst;
  for (size_t i = 0; i < a.size(); ++i) out.push_back(op(types[i], a[i]));
  return out;
}

std::vector<std::string> Translator::Binary(
    const SpirvInstruction& inst, uint32_t lhs, uint32_t rhs,
    const std::function<std::string(uint32_t, const std::string&, const std::string&)>& op) {
  const std::vector<uint32_t> types = ScalarTypes(ResultType(lhs));
  const std::vector<std::string> a = Get(lhs).scalars;
  const std::vector<std::string> b = Get(rhs).scalars;
  if (a.size() != b.size()) Refuse(inst, "operands of different sizes");
  std::vector<std::string> out;
  for (size_t i = 0; i < a.size(); ++i) out.push_back(op(types[i], a[i], b[i]));
  return out;
}

// --- arithmetic, logic, comparison ------------------------------------------------------------

bool Translator::TranslateArithmetic(const SpirvInstruction& inst) {
  const uint32_t result_scalar = Type(inst.type_id).kind == SpirvType::Kind::kVector ? Type(inst.type_id).element
                                                                                     : inst.type_id;
  auto w = [&](uint32_t t) { return std::to_string(RegisterWidth(t)); };
  // Narrow integers: signed operations see sign-extended operands; results that can leave the
  // type's width are wrapped back (translator.h).
  auto binary = [&](const std::string& name, bool is_signed, bool is_float) {
    return Binary(inst, inst.Operand(0), inst.Operand(1), [&, name, is_signed, is_float](uint32_t t, const std::string& a, const std::string& b) {
      const std::string type = is_float ? FloatType(t) : IntType(t, is_signed);
      if (is_float && IsHalf(t) && name == "div.rn") {  // PTX has no div.f16 (translate_f16.cpp)
        return ThroughFloat(t, {a, b}, [&](uint32_t, const std::vector<std::string>& x) {
          return Op2(RegClass::kF32, "div.rn.f32", x[0], x[1]);
        });
      }
      if (is_float || !IsNarrowInt(t)) return Op2(ClassOf(t), name + type, a, b);
      const std::string x = is_signed ? SignExtend(t, a) : a, y = is_signed ? SignExtend(t, b) : b;
      return Wrap(t, Op2(ClassOf(t), name + type, x, y));
    });
  };
  auto compare = [&](const std::string& cmp, char kind) {
    return Binary(inst, inst.Operand(0), inst.Operand(1), [&, cmp, kind](uint32_t t, const std::string& a, const std::string& b) {
      const std::string type = kind == 'f' ? FloatType(t) : kind == 's' ? IntType(t, true) : IntType(t, false);
      if (kind == 's') return Op2(RegClass::kPred, "setp." + cmp + type, SignExtend(t, a), SignExtend(t, b));
      return Op2(RegClass::kPred, "setp." + cmp + type, a, b);
    });
  };
  auto unary = [&](const std::function<std::string(uint32_t, const std::string&)>& op) {
    return Unary(inst, inst.Operand(0), op);
  };
  std::vector<std::string> out;
  switch (inst.opcode) {
    case spv::OpIAdd: out = binary("add", true, false); break;
    case spv::OpISub: out = binary("sub", true, false); break;
    case spv::OpIMul: out = binary("mul.lo", true, false); break;
    case spv::OpUDiv: out = binary("div", false, false); break;
    case spv::OpSDiv: out = binary("div", true, false); break;
    case spv::OpUMod: out = binary("rem", false, false); break;
    case spv::OpSRem: out = binary("rem", true, false); break;
    case spv::OpSMod:
      out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t t, const std::string& a, const std::string& b) {
        // rem follows the dividend's sign; add the divisor when the signs differ (and r != 0).
        const RegClass c = ClassOf(t);
        const std::string s = IntType(t, true);
        const std::string sa = SignExtend(t, a), sb = SignExtend(t, b);
        const std::string r = Op2(c, "rem" + s, sa, sb);
        const std::string x = Op2(c, "xor.b" + w(t), r, sb);
        const std::string differ = Op2(RegClass::kPred, "setp.lt" + s, x, ConstantReg(t, 0));
        const std::string nonzero = Op2(RegClass::kPred, "setp.ne" + s, r, ConstantReg(t, 0));
        const std::string fix = Op2(RegClass::kPred, "and.pred", differ, nonzero);
        const std::string sum = Op2(c, "add" + s, r, sb);
        return Wrap(t, Select(c, fix, sum, r));
      });
      break;
    case spv::OpSNegate: out = unary([&](uint32_t t, const std::string& a) { return Wrap(t, Op1(ClassOf(t), "neg" + IntType(t, true), a)); }); break;
    case spv::OpFNegate: out = unary([&](uint32_t t, const std::string& a) { return Op1(ClassOf(t), "neg" + FloatType(t), a); }); break;
    case spv::OpFAdd: out = binary("add.rn", false, true); break;
    case spv::OpFSub: out = binary("sub.rn", false, true); break;
    case spv::OpFMul: out = binary("mul.rn", false, true); break;
    case spv::OpFDiv: out = binary("div.rn", false, true); break;
    case spv::OpFRem:
    case spv::OpFMod:
      out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t t, const std::string& a, const std::string& b) {
        // The Vulkan spec's definitions: x - y * trunc(x / y) (FRem), x - y * floor(x / y) (FMod).
        auto remainder = [&](uint32_t ft, const std::string& x, const std::string& y) {
          const RegClass c = ClassOf(ft);
          const std::string f = FloatType(ft);
          const std::string q = Op2(c, "div.rn" + f, x, y);
          const std::string i = Op1(c, std::string("cvt") + (inst.opcode == spv::OpFRem ? ".rzi" : ".rmi") + f + f, q);
          const std::string p = Op2(c, "mul.rn" + f, y, i);
          return Op2(c, "sub.rn" + f, x, p);
        };
        if (!IsHalf(t)) return remainder(t, a, b);
        return ThroughFloat(t, {a, b}, [&](uint32_t f32, const std::vector<std::string>& x) { return remainder(f32, x[0], x[1]); });
      });
      break;
    case spv::OpShiftLeftLogical:
    case spv::OpShiftRightLogical:
    case spv::OpShiftRightArithmetic: {
      const char* name = inst.opcode == spv::OpShiftLeftLogical ? "shl.b" : inst.opcode == spv::OpShiftRightLogical ? "shr.u" : "shr.s";
      out = Binary(inst, inst.Operand(0), inst.Operand(1), [&, name](uint32_t t, const std::string& a, const std::string& b) {
        std::string amount = b;
        if (Is64(b)) amount = Op1(RegClass::kB32, "cvt.u32.u64", Op2(RegClass::kB64, "min.u64", b, "64"));
        if (!IsNarrowInt(t)) return Op2(ClassOf(t), name + w(t), a, amount);
        if (inst.opcode == spv::OpShiftRightLogical) {  // past the width: 0, as at 32 bits
          return Op2(ClassOf(t), name + w(t), a, amount);
        }
        const std::string value = inst.opcode == spv::OpShiftRightArithmetic ? SignExtend(t, a) : a;
        return Wrap(t, Op2(ClassOf(t), name + w(t), value, amount));
      });
      break;
    }
    case spv::OpBitwiseAnd:
    case spv::OpBitwiseOr:
    case spv::OpBitwiseXor: {
      const char* name = inst.opcode == spv::OpBitwiseAnd ? "and.b" : inst.opcode == spv::OpBitwiseOr ? "or.b" : "xor.b";
      out = Binary(inst, inst.Operand(0), inst.Operand(1), [&, name](uint32_t t, const std::string& a, const std::string& b) {
        return Op2(ClassOf(t), name + w(t), a, b);
      });
      break;
    }
    case spv::OpNot: out = unary([&](uint32_t t, const std::string& a) { return Wrap(t, Op1(ClassOf(t), "not.b" + w(t), a)); }); break;
    case spv::OpBitCount:
      out = unary([&](uint32_t t, const std::string& a) {
        std::string count = Op1(RegClass::kB32, "popc.b" + w(t), a);
        if (ScalarWidth(result_scalar) == 64) count = Op1(RegClass::kB64, "cvt.u64.u32", count);
        return count;
      });
      break;
    case spv::OpBitReverse:
      out = unary([&](uint32_t t, const std::string& a) {
        const std::string reversed = Op1(ClassOf(t), "brev.b" + w(t), a);
        if (!IsNarrowInt(t)) return reversed;
        return Op2(RegClass::kB32, "shr.u32", reversed, std::to_string(32 - ScalarWidth(t)));
      });
      break;
    case spv::OpBitFieldInsert:
    case spv::OpBitFieldSExtract:
    case spv::OpBitFieldUExtract: {
      const bool insert = inst.opcode == spv::OpBitFieldInsert;
      const std::vector<uint32_t> types = ScalarTypes(inst.type_id);
      const std::vector<std::string> base = Get(inst.Operand(0)).scalars;
      const std::vector<std::string> inserted = insert ? Get(inst.Operand(1)).scalars : std::vector<std::string>{};
      auto u32 = [&](uint32_t id) {
        std::string r = Get(id).scalars.at(0);
        if (Is64(r)) r = Op1(RegClass::kB32, "cvt.u32.u64", r);
        return r;
      };
      const std::string offset = u32(inst.Operand(insert ? 2 : 1));
      const std::string count = u32(inst.Operand(insert ? 3 : 2));
      for (size_t i = 0; i < base.size(); ++i) {
        const RegClass c = ClassOf(types[i]);
        if (insert) {
          const std::string reg = NewReg(c);
          Emit("bfi.b" + w(types[i]) + " " + reg + ", " + inserted[i] + ", " + base[i] + ", " + offset + ", " + count);
          out.push_back(Wrap(types[i], reg));
        } else {
          out.push_back(Wrap(types[i], Op3(c, std::string("bfe") + (inst.opcode == spv::OpBitFieldSExtract ? ".s" : ".u") + w(types[i]),
                                           base[i], offset, count)));
        }
      }
      break;
    }
    case spv::OpIEqual: out = compare("eq", 'u'); break;
    case spv::OpINotEqual: out = compare("ne", 'u'); break;
    case spv::OpUGreaterThan: out = compare("gt", 'u'); break;
    case spv::OpSGreaterThan: out = compare("gt", 's'); break;
    case spv::OpUGreaterThanEqual: out = compare("ge", 'u'); break;
    case spv::OpSGreaterThanEqual: out = compare("ge", 's'); break;
    case spv::OpULessThan: out = compare("lt", 'u'); break;
    case spv::OpSLessThan: out = compare("lt", 's'); break;
    case spv::OpULessThanEqual: out = compare("le", 'u'); break;
    case spv::OpSLessThanEqual: out = compare("le", 's'); break;
    case spv::OpFOrdEqual: out = compare("eq", 'f'); break;
    case spv::OpFUnordEqual: out = compare("equ", 'f'); break;
    case spv::OpFOrdNotEqual: out = compare("ne", 'f'); break;
    case spv::OpFUnordNotEqual: out = compare("neu", 'f'); break;
    case spv::OpFOrdLessThan: out = compare("lt", 'f'); break;
    case spv::OpFUnordLessThan: out = compare("ltu", 'f'); break;
    case spv::OpFOrdGreaterThan: out = compare("gt", 'f'); break;
    case spv::OpFUnordGreaterThan: out = compare("gtu", 'f'); break;
    case spv::OpFOrdLessThanEqual: out = compare("le", 'f'); break;
    case spv::OpFUnordLessThanEqual: out = compare("leu", 'f'); break;
    case spv::OpFOrdGreaterThanEqual: out = compare("ge", 'f'); break;
    case spv::OpFUnordGreaterThanEqual: out = compare("geu", 'f'); break;
    case spv::OpQuantizeToF16: out = unary([&](uint32_t, const std::string& a) { return QuantizeToF16(a); }); break;
    case spv::OpIsNan:
      out = unary([&](uint32_t t, const std::string& a) { return Op2(RegClass::kPred, "setp.nan" + FloatType(t), a, a); });
      break;
    case spv::OpIsInf:
      out = unary([&](uint32_t t, const std::string& a) {
        const std::string magnitude = Op1(ClassOf(t), "abs" + FloatType(t), a);
        return Op2(RegClass::kPred, "setp.eq" + FloatType(t), magnitude, FloatConst(t, HUGE_VAL));
      });
      break;
    case spv::OpLogicalAnd: out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t, const std::string& a, const std::string& b) { return Op2(RegClass::kPred, "and.pred", a, b); }); break;
    case spv::OpLogicalOr: out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t, const std::string& a, const std::string& b) { return Op2(RegClass::kPred, "or.pred", a, b); }); break;
    case spv::OpLogicalNotEqual: out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t, const std::string& a, const std::string& b) { return Op2(RegClass::kPred, "xor.pred", a, b); }); break;
    case spv::OpLogicalEqual:
      out = Binary(inst, inst.Operand(0), inst.Operand(1), [&](uint32_t, const std::string& a, const std::string& b) {
        return Op1(RegClass::kPred, "not.pred", Op2(RegClass::kPred, "xor.pred", a, b));
      });
      break;
    case spv::OpLogicalNot: out = unary([&](uint32_t, const std::string& a) { return Op1(RegClass::kPred, "not.pred", a); }); break;
    case spv::OpAny:
    case spv::OpAll: {
      const std::vector<std::string> a = Get(inst.Operand(0)).scalars;
      std::string acc = a.at(0);
      for (size_t i = 1; i < a.size(); ++i) acc = Op2(RegClass::kPred, inst.opcode == spv::OpAny ? "or.pred" : "and.pred", acc, a[i]);
      out.push_back(acc);
      break;
    }
    case spv::OpSelect: {
      const Value condition = Get(inst.Operand(0));
      const Value a = Get(inst.Operand(1));
      const Value b = Get(inst.Operand(2));
      if (a.pointer) {
        if (!b.pointer || a.pointer->space != b.pointer->space) Refuse(inst, "a selection between pointers of different spaces");
        Pointer p = *a.pointer;
        p.base = Select(RegClass::kB64, condition.scalars.at(0), Materialize(*a.pointer), Materialize(*b.pointer));
        p.offset = 0;
        p.resource = -1;
        Value v;
        v.pointer = p;
        Set(inst.result_id, std::move(v));
        return true;
      }
      const std::vector<uint32_t> types = ScalarTypes(inst.type_id);
      for (size_t i = 0; i < a.scalars.size(); ++i) {
        const std::string& c = condition.scalars.size() == 1 ? condition.scalars[0] : condition.scalars.at(i);
        out.push_back(Select(ClassOf(types[i]), c, a.scalars[i], b.scalars[i]));
      }
      break;
    }
    case spv::OpPtrEqual:
    case spv::OpPtrNotEqual: {
      const Value a = Get(inst.Operand(0));
      const Value b = Get(inst.Operand(1));
      const std::string pa = Materialize(*a.pointer);
      const std::string pb = Materialize(*b.pointer);
      out.push_back(Op2(RegClass::kPred, inst.opcode == spv::OpPtrEqual ? "setp.eq.u64" : "setp.ne.u64", pa, pb));
      break;
    }
    case spv::OpSDot: case spv::OpUDot: case spv::OpSUDot:
    case spv::OpSDotAccSat: case spv::OpUDotAccSat: case spv::OpSUDotAccSat: {
      // Integer dot products (SPIR-V 1.6): components widened to the result's width (sign- or
      // zero-extended), products and their sum wrap at that width (simt/scalar_semantics.h's
      // rule); only the accumulation of the AccSat forms saturates.
      const bool accumulate = inst.opcode == spv::OpSDotAccSat || inst.opcode == spv::OpUDotAccSat ||
                              inst.opcode == spv::OpSUDotAccSat;
      const bool a_signed = inst.opcode == spv::OpSDot || inst.opcode == spv::OpSDotAccSat ||
                            inst.opcode == spv::OpSUDot || inst.opcode == spv::OpSUDotAccSat;
      const bool b_signed = inst.opcode == spv::OpSDot || inst.opcode == spv::OpSDotAccSat;
      const bool result_signed = a_signed;
      const uint32_t rt = inst.type_id;
      const uint32_t rw = ScalarWidth(rt);
      const bool wide = rw == 64;
      const RegClass c = ClassOf(rt);
      auto components = [&](uint32_t operand, bool is_signed) {
        const uint32_t type = ResultType(inst.Operand(operand));
        const std::vector<std::string> regs = Get(inst.Operand(operand)).scalars;
        std::vector<std::string> out_regs;
        if (Type(type).kind != SpirvType::Kind::kVector) {  // PackedVectorFormat4x8Bit
          for (int i = 0; i < 4; ++i) {
            const std::string field = Op3(RegClass::kB32, is_signed ? "bfe.s32" : "bfe.u32", regs.at(0),
                                          std::to_string(8 * i), "8");
            out_regs.push_back(wide ? Op1(RegClass::kB64, is_signed ? "cvt.s64.s32" : "cvt.u64.u32", field) : field);
          }
          return out_regs;
        }
        const uint32_t element = Type(type).element;
        for (const std::string& r : regs) {
          std::string v = is_signed ? SignExtend(element, r) : r;
          if (wide && ScalarWidth(element) < 64) v = Op1(RegClass::kB64, is_signed ? "cvt.s64.s32" : "cvt.u64.u32", v);
          out_regs.push_back(v);
        }
        return out_regs;
      };
      const std::vector<std::string> a = components(0, a_signed), b = components(1, b_signed);
      const char* mul = wide ? "mul.lo.s64" : "mul.lo.s32";
      const char* add = wide ? "add.s64" : "add.s32";
      std::string sum = Op2(c, mul, a[0], b[0]);
      for (size_t i = 1; i < a.size(); ++i) sum = Op2(c, add, sum, Op2(c, mul, a[i], b[i]));
      sum = Wrap(rt, sum);
      if (accumulate) {
        const std::string acc = Get(inst.Operand(2)).scalars.at(0);
        if (IsNarrowInt(rt)) {  // exact at 32 bits, then clamped to the width
          const std::string x = result_signed ? SignExtend(rt, sum) : sum;
          const std::string y = result_signed ? SignExtend(rt, acc) : acc;
          std::string total = Op2(c, "add.s32", x, y);
          if (result_signed) {
            const int64_t high = (int64_t{1} << (rw - 1)) - 1;
            total = Op2(c, "max.s32", Op2(c, "min.s32", total, std::to_string(high)), std::to_string(-high - 1));
          } else {
            total = Op2(c, "min.u32", total, std::to_string((1u << rw) - 1));
          }
          sum = Wrap(rt, total);
        } else if (result_signed && !wide) {
          sum = Op2(c, "add.sat.s32", sum, acc);
        } else if (result_signed) {
          const std::string total = Op2(c, "add.s64", sum, acc);
          const std::string overflow_bits = Op2(c, "and.b64", Op2(c, "xor.b64", sum, total), Op2(c, "xor.b64", acc, total));
          const std::string overflow = Op2(RegClass::kPred, "setp.lt.s64", overflow_bits, "0");
          const std::string negative = Op2(RegClass::kPred, "setp.lt.s64", acc, "0");
          const std::string limit = Select(c, negative, ConstantReg(rt, 0x8000000000000000ull), ConstantReg(rt, 0x7fffffffffffffffull));
          sum = Select(c, overflow, limit, total);
        } else {
          const std::string type = wide ? ".u64" : ".u32";
          const std::string total = Op2(c, std::string("add") + type, sum, acc);
          const std::string wrapped = Op2(RegClass::kPred, std::string("setp.lt") + type, total, acc);
          sum = Select(c, wrapped, ConstantReg(rt, ~uint64_t{0}), total);
        }
      }
      out.push_back(sum);
      break;
    }
    case spv::OpIAddCarry:
    case spv::OpISubBorrow:
    case spv::OpUMulExtended:
    case spv::OpSMulExtended: {
      // A struct of two: the low result, then the carry / borrow / high half.
      const std::vector<uint32_t> types = ScalarTypes(ResultType(inst.Operand(0)));
      const std::vector<std::string> a = Get(inst.Operand(0)).scalars;
      const std::vector<std::string> b = Get(inst.Operand(1)).scalars;
      std::vector<std::string> low, high;
      for (size_t i = 0; i < a.size(); ++i) {
        const uint32_t t = types[i];
        const RegClass c = ClassOf(t);
        switch (inst.opcode) {
          case spv::OpIAddCarry: {
            const std::string sum = Wrap(t, Op2(c, "add" + IntType(t, false), a[i], b[i]));
            low.push_back(sum);
            high.push_back(BoolToInt(Op2(RegClass::kPred, "setp.lt" + IntType(t, false), sum, a[i]), t));
            break;
          }
          case spv::OpISubBorrow:
            low.push_back(Wrap(t, Op2(c, "sub" + IntType(t, false), a[i], b[i])));
            high.push_back(BoolToInt(Op2(RegClass::kPred, "setp.lt" + IntType(t, false), a[i], b[i]), t));
            break;
          default: {
            const bool is_signed = inst.opcode == spv::OpSMulExtended;
            if (IsNarrowInt(t)) {  // the whole product fits 32 bits
              const std::string x = is_signed ? SignExtend(t, a[i]) : a[i], y = is_signed ? SignExtend(t, b[i]) : b[i];
              const std::string product = Op2(c, "mul.lo.s32", x, y);
              low.push_back(Wrap(t, product));
              high.push_back(Wrap(t, Op2(c, is_signed ? "shr.s32" : "shr.u32", product, std::to_string(ScalarWidth(t)))));
              break;
            }
            low.push_back(Op2(c, "mul.lo" + IntType(t, is_signed), a[i], b[i]));
            high.push_back(Op2(c, "mul.hi" + IntType(t, is_signed), a[i], b[i]));
            break;
          }
        }
      }
      out = low;
      out.insert(out.end(), high.begin(), high.end());
      break;
    }
    default:
      return false;
  }
  Value v;
  v.scalars = std::move(out);
  Set(inst.result_id, std::move(v));
  return true;
}

// --- composites ----------------------------------------------------------------------------------

bool Translator::TranslateComposite(const SpirvInstruction& inst) {
  // Where the scalars of part `indices` of a value of type `type` start, and how many there are.
  auto range = [&](uint32_t type, size_t first_index, size_t* start, size_t* count) {
    *start = 0;
    uint32_t t = type;
    for (size_t i = first_index; i < inst.OperandCount(); ++i) {
      const uint32_t index = inst.Operand(i);
      const SpirvType& ty = Type(t);
      if (ty.kind == SpirvType::Kind::kStruct) {
        for (uint32_t m = 0; m < index; ++m) *start += ScalarTypes(ty.members[m]).size();
        t = ty.members.at(index);
      } else {
        *start += index * ScalarTypes(ty.element).size();
        t = ty.element;
      }
    }
    *count = ScalarTypes(t).size();
  };
  Value v;
  switch (inst.opcode) {
    case spv::OpCompositeConstruct:
      for (size_t i = 0; i < inst.OperandCount(); ++i) {
        const Value& part = Get(inst.Operand(i));
        v.scalars.insert(v.scalars.end(), part.scalars.begin(), part.scalars.end());
      }
      break;
    case spv::OpCompositeExtract: {
      const Value whole = Get(inst.Operand(0));
      size_t start = 0, count = 0;
      range(ResultType(inst.Operand(0)), 1, &start, &count);
      v.scalars.assign(whole.scalars.begin() + static_cast<std::ptrdiff_t>(start),
                       whole.scalars.begin() + static_cast<std::ptrdiff_t>(start + count));
      break;
    }
    case spv::OpCompositeInsert: {
      const Value part = Get(inst.Operand(0));
      v = Get(inst.Operand(1));
      size_t start = 0, count = 0;
      range(inst.type_id, 2, &start, &count);
      for (size_t i = 0; i < count; ++i) v.scalars[start + i] = part.scalars[i];
      break;
    }
    case spv::OpVectorShuffle: {
      const Value a = Get(inst.Operand(0));
      const Value b = Get(inst.Operand(1));
      const uint32_t element = Type(inst.type_id).element;
      for (size_t i = 2; i < inst.OperandCount(); ++i) {
        const uint32_t c = inst.Operand(i);
        if (c == 0xffffffffu) {
          v.scalars.push_back(ConstantReg(element, 0));
        } else if (c < a.scalars.size()) {
          v.scalars.push_back(a.scalars[c]);
        } else {
          v.scalars.push_back(b.scalars.at(c - a.scalars.size()));
        }
      }
      break;
    }
    case spv::OpVectorExtractDynamic:
    case spv::OpVectorInsertDynamic: {
      const bool insert = inst.opcode == spv::OpVectorInsertDynamic;
      const Value vector = Get(inst.Operand(0));
      const std::string index = Get(inst.Operand(insert ? 2 : 1)).scalars.at(0);
      const uint32_t element = Type(ResultType(inst.Operand(0))).element;
      const RegClass c = ClassOf(element);
      const char* cmp = Is64(index) ? "setp.eq.u64" : "setp.eq.u32";
      if (insert) {
        const std::string part = Get(inst.Operand(1)).scalars.at(0);
        for (size_t i = 0; i < vector.scalars.size(); ++i) {
          const std::string is = Op2(RegClass::kPred, cmp, index, std::to_string(i));
          v.scalars.push_back(Select(c, is, part, vector.scalars[i]));
        }
      } else {
        // Out of range reads component 0 (SPIR-V leaves it undefined).
        std::string chosen = vector.scalars[0];
        for (size_t i = 1; i < vector.scalars.size(); ++i) {
          const std::string is = Op2(RegClass::kPred, cmp, index, std::to_string(i));
          chosen = Select(c, is, vector.scalars[i], chosen);
        }
        v.scalars.push_back(chosen);
      }
      break;
    }
    case spv::OpCopyObject:
    case spv::OpCopyLogical:
      v = Get(inst.Operand(0));
      break;
    case spv::OpUndef:
      for (uint32_t s : ScalarTypes(inst.type_id)) v.scalars.push_back(ConstantReg(s, 0));
      break;
    case spv::OpTranspose: {
      const SpirvType& t = Type(inst.type_id);
      const Value m = Get(inst.Operand(0));
      const uint32_t rows = t.count;  // columns of the input
      const uint32_t cols = Type(t.element).count;
      for (uint32_t c = 0; c < rows; ++c) {
        for (uint32_t r = 0; r < cols; ++r) v.scalars.push_back(m.scalars.at(r * rows + c));
      }
      break;
    }
    case spv::OpDot:
    case spv::OpVectorTimesScalar:
    case spv::OpMatrixTimesScalar:
    case spv::OpVectorTimesMatrix:
    case spv::OpMatrixTimesVector:
    case spv::OpMatrixTimesMatrix:
    case spv::OpOuterProduct: {
      const Value a = Get(inst.Operand(0));
      const Value b = Get(inst.Operand(1));
      const uint32_t scalar = ScalarTypes(inst.type_id).at(0);
      const RegClass c = ClassOf(scalar);
      const std::string f = FloatType(scalar);
      auto mul = [&](const std::string& x, const std::string& y) { return Op2(c, "mul.rn" + f, x, y); };
      auto dot = [&](const std::function<std::string(size_t)>& x, const std::function<std::string(size_t)>& y, size_t n) {
        std::string sum = mul(x(0), y(0));
        for (size_t k = 1; k < n; ++k) sum = Op2(c, "add.rn" + f, sum, mul(x(k), y(k)));
        return sum;
      };
      const uint32_t a_type = ResultType(inst.Operand(0));
      const uint32_t b_type = ResultType(inst.Operand(1));
      switch (inst.opcode) {
        case spv::OpDot:
          v.scalars.push_back(dot([&](size_t k) { return a.scalars[k]; }, [&](size_t k) { return b.scalars[k]; }, a.scalars.size()));
          break;
        case spv::OpVectorTimesScalar:
        case spv::OpMatrixTimesScalar:
          for (const std::string& x : a.scalars) v.scalars.push_back(mul(x, b.scalars.at(0)));
          break;
        case spv::OpVectorTimesMatrix: {  // v * M: component j is dot(v, column j)
          const size_t n = a.scalars.size();
          const uint32_t columns = Type(b_type).count;
          for (uint32_t j = 0; j < columns; ++j) {
            v.scalars.push_back(dot([&](size_t k) { return a.scalars[k]; }, [&](size_t k) { return b.scalars[j * n + k]; }, n));
          }
          break;
        }
        case spv::OpMatrixTimesVector: {  // M * v: row i is sum over columns k of M[k][i] * v[k]
          const uint32_t columns = Type(a_type).count;
          const uint32_t rows = Type(Type(a_type).element).count;
          for (uint32_t i = 0; i < rows; ++i) {
            v.scalars.push_back(dot([&](size_t k) { return a.scalars[k * rows + i]; }, [&](size_t k) { return b.scalars[k]; }, columns));
          }
          break;
        }
        case spv::OpMatrixTimesMatrix: {
          const uint32_t inner = Type(a_type).count;
          const uint32_t rows = Type(Type(a_type).element).count;
          const uint32_t columns = Type(b_type).count;
          for (uint32_t j = 0; j < columns; ++j) {
            for (uint32_t i = 0; i < rows; ++i) {
              v.scalars.push_back(dot([&](size_t k) { return a.scalars[k * rows + i]; },
                                      [&](size_t k) { return b.scalars[j * inner + k]; }, inner));
            }
          }
          break;
        }
        case spv::OpOuterProduct:  // column j is a * b[j]
          for (const std::string& y : b.scalars) {
            for (const std::string& x : a.scalars) v.scalars.push_back(mul(x, y));
          }
          break;
        default:
          break;
      }
      break;
    }
    default:
      return false;
  }
  Set(inst.result_id, std::move(v));
  return true;
}

// --- conversions ----------------------------------------------------------------------------------

bool Translator::TranslateConversion(const SpirvInstruction& inst) {
  if (inst.opcode != spv::OpConvertFToU && inst.opcode != spv::OpConvertFToS && inst.opcode != spv::OpConvertSToF &&
      inst.opcode != spv::OpConvertUToF && inst.opcode != spv::OpUConvert && inst.opcode != spv::OpSConvert &&
      inst.opcode != spv::OpFConvert && inst.opcode != spv::OpBitcast) {
    return false;
  }
  const std::vector<uint32_t> to_types = ScalarTypes(inst.type_id);
  std::vector<std::string> out;
  const uint32_t from_type = ResultType(inst.Operand(0));
  const std::vector<uint32_t> from = ScalarTypes(from_type);
  const std::vector<std::string> a = inst.opcode == spv::OpBitcast ? std::vector<std::string>{} : Get(inst.Operand(0)).scalars;
  for (size_t i = 0; i < a.size(); ++i) {
    const uint32_t to = to_types[i], src = from[i];
    const RegClass tc = ClassOf(to);
    const uint32_t to_width = ScalarWidth(to), from_width = ScalarWidth(src);
    std::string r;
    switch (inst.opcode) {
      case spv::OpConvertFToU:
      case spv::OpConvertFToS: {
        // Round toward zero; NaN gives 0 and out-of-range values saturate to the type's limits
        // (cvt's rule at 32 and 64 bits; clamped here for 8 and 16).
        const bool is_signed = inst.opcode == spv::OpConvertFToS;
        r = Op1(tc, "cvt.rzi" + IntType(to, is_signed) + FloatType(src), a[i]);
        if (IsNarrowInt(to)) {
          if (is_signed) {
            const int64_t high = (int64_t{1} << (to_width - 1)) - 1;
            r = Op2(tc, "max.s32", Op2(tc, "min.s32", r, std::to_string(high)), std::to_string(-high - 1));
            r = Wrap(to, r);
          } else {
            r = Op2(tc, "min.u32", r, std::to_string((1u << to_width) - 1));
          }
        }
        break;
      }
      case spv::OpConvertSToF:
        r = Op1(tc, "cvt.rn" + FloatType(to) + IntType(src, true), SignExtend(src, a[i]));
        break;
      case spv::OpConvertUToF:
        r = Op1(tc, "cvt.rn" + FloatType(to) + IntType(src, false), a[i]);
        break;
      case spv::OpUConvert:
      case spv::OpSConvert: {
        const bool is_signed = inst.opcode == spv::OpSConvert;
        std::string v = is_signed ? SignExtend(src, a[i]) : a[i];
        if (to_width == 64 && from_width < 64) {
          r = Op1(tc, std::string("cvt") + (is_signed ? ".s64.s32" : ".u64.u32"), v);
        } else if (to_width < 64 && from_width == 64) {
          r = Wrap(to, Op1(tc, "cvt.u32.u64", v));
        } else if (to_width == from_width) {
          r = a[i];
        } else {
          r = Wrap(to, v);  // between 8, 16 and 32 bits, all in 32-bit registers
        }
        break;
      }
      case spv::OpFConvert:
        if (to_width == from_width) {
          r = a[i];
        } else {
          r = Op1(tc, std::string("cvt") + (to_width < from_width ? ".rn" : "") + FloatType(to) + FloatType(src), a[i]);
        }
        break;
      default:
        break;
    }
    out.push_back(r);
  }
  switch (inst.opcode) {
    case spv::OpConvertFToU:
    case spv::OpConvertFToS:
    case spv::OpConvertSToF:
    case spv::OpConvertUToF:
    case spv::OpUConvert:
    case spv::OpSConvert:
    case spv::OpFConvert:
      break;
    case spv::OpBitcast: {
      const Value source = Get(inst.Operand(0));
      if (source.pointer || Type(inst.type_id).kind == SpirvType::Kind::kPointer) Refuse(inst, "bitcasts of pointers are not translated");
      // Bits as a list of (integer register, width) pieces, low first, regrouped into the result.
      struct Piece {
        std::string reg;
        uint32_t width;
      };
      std::vector<Piece> pieces;
      for (size_t i = 0; i < from.size(); ++i) {
        std::string bits = source.scalars[i];
        const RegClass c = ClassOf(from[i]);
        if (c == RegClass::kF32) bits = Op1(RegClass::kB32, "mov.b32", bits);
        if (c == RegClass::kF64) bits = Op1(RegClass::kB64, "mov.b64", bits);
        if (c == RegClass::kB16) bits = HalfBits(bits);
        pieces.push_back({bits, ScalarWidth(from[i])});
      }
      size_t next = 0;
      uint32_t used = 0;  // bits of pieces[next] already taken
      for (uint32_t t : to_types) {
        const uint32_t width = ScalarWidth(t);
        const bool wide = width == 64;
        std::string acc;
        uint32_t filled = 0;
        while (filled < width) {
          const Piece& p = pieces.at(next);
          const uint32_t take = std::min(width - filled, p.width - used);
          std::string part = p.reg;
          const bool part_wide = p.width == 64;
          if (used != 0) part = Op2(part_wide ? RegClass::kB64 : RegClass::kB32, part_wide ? "shr.u64" : "shr.u32", part, std::to_string(used));
          if (part_wide && !wide) part = Op1(RegClass::kB32, "cvt.u32.u64", part);
          if (!part_wide && wide) part = Op1(RegClass::kB64, "cvt.u64.u32", part);
          if (take < (wide ? 64u : 32u) && !(take == p.width && used == 0 && !part_wide)) {
            const uint64_t mask = (uint64_t{1} << take) - 1;
            part = Op2(wide ? RegClass::kB64 : RegClass::kB32, wide ? "and.b64" : "and.b32", part,
                       wide ? std::to_string(mask) : std::to_string(static_cast<uint32_t>(mask)));
          }
          if (filled != 0) part = Op2(wide ? RegClass::kB64 : RegClass::kB32, wide ? "shl.b64" : "shl.b32", part, std::to_string(filled));
          acc = acc.empty() ? part : Op2(wide ? RegClass::kB64 : RegClass::kB32, wide ? "or.b64" : "or.b32", acc, part);
          filled += take;
          used += take;
          if (used == p.width) {
            ++next;
            used = 0;
          }
        }
        const RegClass c = ClassOf(t);
        if (c == RegClass::kF32) acc = Op1(RegClass::kF32, "mov.b32", acc);
        if (c == RegClass::kF64) acc = Op1(RegClass::kF64, "mov.b64", acc);
        if (c == RegClass::kB16) acc = HalfFromBits(acc);
        out.push_back(acc);
      }
      break;
    }
    default:
      return false;
  }
  Value v;
  v.scalars = std::move(out);
  Set(inst.result_id, std::move(v));
  return true;
}

}  // namespace vksim::spirv_to_ptx
