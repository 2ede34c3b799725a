// GLSL.std.450 as PTX sequences. The transcendental functions use PTX's .approx instructions
// (ex2, lg2, sin, cos, tanh, rsqrt), whose documented errors (PTX ISA 9.7.3) are inside the
// Vulkan spec's bounds for these functions (Vulkan 1.3, "Precision and Operation of SPIR-V
// Instructions"); the rest are the GLSL spec's formulas, rounded per operation. Inverse
// trigonometric functions are a range-reduced odd polynomial for atan (about 1e-5 absolute,
// far inside the 4096 ulp the Vulkan spec allows). 64-bit float versions exist only where PTX
// has a correctly rounded instruction (sqrt, fma, min/max, floor/ceil ...); the others are
// refused by name.
#include <spirv/unified1/GLSL.std.450.h>

#include <cmath>
#include <numbers>

#include "spirv_to_ptx/translator.h"

namespace vksim::spirv_to_ptx {

// Whether a GLSL.std.450 instruction on halves runs on widened 32-bit floats (translate_f16.cpp):
// all but Fma (PTX's fma.rn.f16 rounds once), Ldexp/Frexp (exact through 64-bit floats below)
// and the packings (no half in their types).
bool Translator::GlslRunsWidened(const SpirvInstruction& inst) const {
  const uint32_t op = inst.Operand(1);
  if (op == GLSLstd450Fma || op == GLSLstd450Ldexp || op == GLSLstd450Frexp || op == GLSLstd450FrexpStruct) return false;
  if (ContainsHalf(inst.type_id)) return true;
  for (size_t i = 2; i < inst.OperandCount(); ++i) {
    if (ContainsHalf(ResultType(inst.Operand(i)))) return true;
  }
  return false;
}

// Ldexp and Frexp for 16/32/64-bit floats, on the value widened to 64 bits (exact) and read as
// IEEE fields: a denormal input is first scaled by 2^54. Ldexp sets the exponent field when the
// result is normal, and otherwise (a denormal result) multiplies once by 2^-1022, so every
// result is rounded once, as the SPIR-V path's double evaluation does; exponents are clamped to
// +-4096 first (any result there is 0 or infinity already). Zero, infinity and NaN keep their
// value, with exponent 0 for Frexp.
namespace {
constexpr const char* kMantissaAndSign = "0x800FFFFFFFFFFFFF";
constexpr const char* kTwoTo54 = "0d4350000000000000";
constexpr const char* kTwoToMinus1022 = "0d0010000000000000";
}  // namespace

Translator::FloatFields Translator::Fields(uint32_t float_type, const std::string& x) {
  FloatFields f;
  f.value = ScalarWidth(float_type) == 64 ? x : Op1(RegClass::kF64, "cvt.f64" + FloatType(float_type), x);
  const std::string magnitude = Op1(RegClass::kF64, "abs.f64", f.value);
  const std::string denormal = Op2(RegClass::kPred, "and.pred", Op2(RegClass::kPred, "setp.lt.f64", magnitude, kTwoToMinus1022),
                                   Op2(RegClass::kPred, "setp.ne.f64", magnitude, "0d0000000000000000"));
  const std::string scaled = Select(RegClass::kF64, denormal, Op2(RegClass::kF64, "mul.rn.f64", f.value, kTwoTo54), f.value);
  f.bits = Op1(RegClass::kB64, "mov.b64", scaled);
  const std::string field = Op2(RegClass::kB32, "and.b32", Op1(RegClass::kB32, "cvt.u32.u64", Op2(RegClass::kB64, "shr.u64", f.bits, "52")), "2047");
  f.exponent = Op2(RegClass::kB32, "sub.s32", field, Select(RegClass::kB32, denormal, "54", "0"));
  f.special = Op2(RegClass::kPred, "or.pred", Op2(RegClass::kPred, "setp.eq.u32", field, "0"), Op2(RegClass::kPred, "setp.eq.u32", field, "2047"));
  return f;
}

std::string Translator::Ldexp(uint32_t float_type, const std::string& x, uint32_t exponent_type, const std::string& e) {
  std::string exponent = SignExtend(exponent_type, e);
  if (ScalarWidth(exponent_type) == 64) {
    exponent = Op1(RegClass::kB32, "cvt.u32.u64", Op2(RegClass::kB64, "max.s64", Op2(RegClass::kB64, "min.s64", exponent, "4096"), "-4096"));
  } else {
    exponent = Op2(RegClass::kB32, "max.s32", Op2(RegClass::kB32, "min.s32", exponent, "4096"), "-4096");
  }
  const FloatFields f = Fields(float_type, x);
  const std::string biased = Op2(RegClass::kB32, "add.s32", f.exponent, exponent);  // the result's exponent field
  const std::string kept = Op2(RegClass::kB64, "and.b64", f.bits, kMantissaAndSign);
  auto with_field = [&](const std::string& field) {
    const std::string shifted = Op2(RegClass::kB64, "shl.b64", Op1(RegClass::kB64, "cvt.u64.u32", field), "52");
    return Op1(RegClass::kF64, "mov.b64", Op2(RegClass::kB64, "or.b64", kept, shifted));
  };
  const std::string sign = Op2(RegClass::kB64, "and.b64", f.bits, "0x8000000000000000");
  const std::string infinity = Op1(RegClass::kF64, "mov.b64", Op2(RegClass::kB64, "or.b64", sign, "0x7FF0000000000000"));
  const std::string zero = Op1(RegClass::kF64, "mov.b64", sign);
  const std::string normal = with_field(biased);
  const std::string denormal = Op2(RegClass::kF64, "mul.rn.f64", with_field(Op2(RegClass::kB32, "add.s32", biased, "1022")), kTwoToMinus1022);
  std::string r = Select(RegClass::kF64, Op2(RegClass::kPred, "setp.ge.s32", biased, "-1021"), denormal, zero);
  r = Select(RegClass::kF64, Op2(RegClass::kPred, "setp.ge.s32", biased, "1"), normal, r);
  r = Select(RegClass::kF64, Op2(RegClass::kPred, "setp.gt.s32", biased, "2046"), infinity, r);
  r = Select(RegClass::kF64, f.special, f.value, r);
  if (ScalarWidth(float_type) == 64) return r;
  return Op1(ClassOf(float_type), "cvt.rn" + FloatType(float_type) + ".f64", r);
}

std::pair<std::string, std::string> Translator::Frexp(uint32_t float_type, const std::string& x, uint32_t exponent_type) {
  const FloatFields f = Fields(float_type, x);
  const std::string half_field = Op2(RegClass::kB64, "or.b64", Op2(RegClass::kB64, "and.b64", f.bits, kMantissaAndSign), "0x3FE0000000000000");
  std::string mantissa = Select(RegClass::kF64, f.special, f.value, Op1(RegClass::kF64, "mov.b64", half_field));
  if (ScalarWidth(float_type) != 64) mantissa = Op1(ClassOf(float_type), "cvt.rn" + FloatType(float_type) + ".f64", mantissa);
  std::string exponent = Select(RegClass::kB32, f.special, "0", Op2(RegClass::kB32, "sub.s32", f.exponent, "1022"));
  if (ScalarWidth(exponent_type) == 64) exponent = Op1(RegClass::kB64, "cvt.s64.s32", exponent);
  return {mantissa, Wrap(exponent_type, exponent)};
}

void Translator::TranslateGlsl(const SpirvInstruction& inst) {
  const uint32_t op = inst.Operand(1);
  auto arg = [&](size_t i) { return Get(inst.Operand(2 + i)).scalars; };
  auto arg_type = [&](size_t i) { return ResultType(inst.Operand(2 + i)); };
  const std::vector<uint32_t> types = ScalarTypes(inst.type_id);
  const uint32_t t = types.empty() ? 0 : types[0];
  std::vector<std::string> out;
  const bool is_float = t != 0 && Type(t).kind == SpirvType::Kind::kFloat;
  const RegClass c = t != 0 ? ClassOf(t) : RegClass::kB32;
  const std::string f = is_float ? FloatType(t) : "";
  const bool f32 = is_float && ScalarWidth(t) == 32;
  auto need_f32 = [&](const char* name) {
    if (!f32) Refuse(inst, std::string("GLSL.std.450 ") + name + " on 64-bit floats is not translated");
  };
  auto each = [&](const std::function<std::string(size_t)>& fn) {
    for (size_t i = 0; i < types.size(); ++i) out.push_back(fn(i));
  };
  // Scalar building blocks.
  auto add = [&](const std::string& a, const std::string& b) { return Op2(c, "add.rn" + f, a, b); };
  auto sub = [&](const std::string& a, const std::string& b) { return Op2(c, "sub.rn" + f, a, b); };
  auto mul = [&](const std::string& a, const std::string& b) { return Op2(c, "mul.rn" + f, a, b); };
  auto div = [&](const std::string& a, const std::string& b) { return Op2(c, "div.rn" + f, a, b); };
  auto k = [&](double v) { return FloatConst(t, v); };
  auto ex2 = [&](const std::string& a) { return Op1(c, "ex2.approx.f32", a); };
  auto lg2 = [&](const std::string& a) { return Op1(c, "lg2.approx.f32", a); };
  auto exp = [&](const std::string& a) { return ex2(mul(a, k(std::numbers::log2e))); };
  auto log = [&](const std::string& a) { return mul(lg2(a), k(std::numbers::ln2)); };
  auto sqrt = [&](const std::string& a) { return Op1(c, "sqrt.rn" + f, a); };
  auto fabs = [&](const std::string& a) { return Op1(c, "abs" + f, a); };
  auto neg = [&](const std::string& a) { return Op1(c, "neg" + f, a); };
  auto lt = [&](const std::string& a, const std::string& b) { return Op2(RegClass::kPred, "setp.lt" + f, a, b); };
  auto gt = [&](const std::string& a, const std::string& b) { return Op2(RegClass::kPred, "setp.gt" + f, a, b); };
  auto fmin = [&](const std::string& a, const std::string& b) { return Op2(c, "min" + f, a, b); };
  auto fmax = [&](const std::string& a, const std::string& b) { return Op2(c, "max" + f, a, b); };
  auto sign_of = [&](const std::string& x, const std::string& magnitude) {  // copysign(magnitude, x)
    return Select(c, lt(x, k(0.0)), neg(magnitude), magnitude);
  };
  // atan on [0, 1] (odd minimax polynomial), then atan2 by octant.
  auto atan01 = [&](const std::string& a) {
    const double coefficients[] = {-0.01172120, 0.05265332, -0.11643287, 0.19354346, -0.33262347, 0.99997726};
    const std::string a2 = mul(a, a);
    std::string p = k(coefficients[0]);
    for (size_t i = 1; i < 6; ++i) p = add(mul(p, a2), k(coefficients[i]));
    return mul(p, a);
  };
  auto atan2 = [&](const std::string& y, const std::string& x) {
    const std::string ax = fabs(x), ay = fabs(y);
    const std::string big = fmax(ax, ay), small = fmin(ax, ay);
    std::string r = atan01(div(small, big));
    r = Select(c, gt(ay, ax), sub(k(std::numbers::pi / 2), r), r);
    r = Select(c, lt(x, k(0.0)), sub(k(std::numbers::pi), r), r);
    return Select(c, lt(y, k(0.0)), neg(r), r);
  };
  auto dot = [&](const std::vector<std::string>& a, const std::vector<std::string>& b) {
    std::string sum = mul(a[0], b[0]);
    for (size_t i = 1; i < a.size(); ++i) sum = add(sum, mul(a[i], b[i]));
    return sum;
  };
  auto integer = [&](const char* name, bool is_signed, size_t n) {
    std::vector<std::vector<std::string>> a;
    for (size_t i = 0; i < n; ++i) a.push_back(arg(i));
    each([&](size_t i) {
      const uint32_t t_i = types[i];
      const std::string type = IntType(t_i, is_signed);
      auto x = [&](size_t j) { return is_signed ? SignExtend(t_i, a[j][i]) : a[j][i]; };
      if (std::string(name) == "clamp") {
        return Wrap(t_i, Op2(ClassOf(t_i), "min" + type, Op2(ClassOf(t_i), "max" + type, x(0), x(1)), x(2)));
      }
      if (n == 1) return Wrap(t_i, Op1(ClassOf(t_i), std::string(name) + type, x(0)));
      return Wrap(t_i, Op2(ClassOf(t_i), std::string(name) + type, x(0), x(1)));
    });
  };
  switch (op) {
    case GLSLstd450Round: {
      const auto x = arg(0);
      each([&](size_t i) {  // half-way cases away from zero
        const std::string a = fabs(x[i]);
        const std::string whole = Op1(c, "cvt.rzi" + f + f, a);
        const std::string up = Op2(RegClass::kPred, "setp.ge" + f, sub(a, whole), k(0.5));
        const std::string r = Select(c, up, add(whole, k(1.0)), whole);
        return sign_of(x[i], r);
      });
      break;
    }
    case GLSLstd450RoundEven: { const auto x = arg(0); each([&](size_t i) { return Op1(c, "cvt.rni" + f + f, x[i]); }); break; }
    case GLSLstd450Trunc: { const auto x = arg(0); each([&](size_t i) { return Op1(c, "cvt.rzi" + f + f, x[i]); }); break; }
    case GLSLstd450Floor: { const auto x = arg(0); each([&](size_t i) { return Op1(c, "cvt.rmi" + f + f, x[i]); }); break; }
    case GLSLstd450Ceil: { const auto x = arg(0); each([&](size_t i) { return Op1(c, "cvt.rpi" + f + f, x[i]); }); break; }
    case GLSLstd450Fract: {
      const auto x = arg(0);
      each([&](size_t i) { return sub(x[i], Op1(c, "cvt.rmi" + f + f, x[i])); });
      break;
    }
    case GLSLstd450FAbs: { const auto x = arg(0); each([&](size_t i) { return fabs(x[i]); }); break; }
    case GLSLstd450SAbs: integer("abs", true, 1); break;
    case GLSLstd450FSign: {
      const auto x = arg(0);
      each([&](size_t i) {  // +-1, or x itself for +-0 and NaN
        const std::string positive = Select(c, gt(x[i], k(0.0)), k(1.0), x[i]);
        return Select(c, lt(x[i], k(0.0)), k(-1.0), positive);
      });
      break;
    }
    case GLSLstd450SSign: {
      const auto x = arg(0);
      each([&](size_t i) {
        const std::string s = IntType(types[i], true);
        const RegClass ic = ClassOf(types[i]);
        if (IsNarrowInt(types[i])) {
          return Wrap(types[i], Op2(ic, "min.s32", Op2(ic, "max.s32", SignExtend(types[i], x[i]), "-1"), "1"));
        }
        return Op2(ic, "min" + s, Op2(ic, "max" + s, x[i], ConstantReg(types[i], ~uint64_t{0})), ConstantReg(types[i], 1));
      });
      break;
    }
    case GLSLstd450Radians: { const auto x = arg(0); each([&](size_t i) { return mul(x[i], k(std::numbers::pi / 180)); }); break; }
    case GLSLstd450Degrees: { const auto x = arg(0); each([&](size_t i) { return mul(x[i], k(180 / std::numbers::pi)); }); break; }
    case GLSLstd450Sin: need_f32("Sin"); { const auto x = arg(0); each([&](size_t i) { return Op1(c, "sin.approx.f32", x[i]); }); } break;
    case GLSLstd450Cos: need_f32("Cos"); { const auto x = arg(0); each([&](size_t i) { return Op1(c, "cos.approx.f32", x[i]); }); } break;
    case GLSLstd450Tan:
      need_f32("Tan");
      { const auto x = arg(0); each([&](size_t i) { return div(Op1(c, "sin.approx.f32", x[i]), Op1(c, "cos.approx.f32", x[i])); }); }
      break;
    case GLSLstd450Atan: need_f32("Atan"); { const auto x = arg(0); each([&](size_t i) { return atan2(x[i], k(1.0)); }); } break;
    case GLSLstd450Atan2: need_f32("Atan2"); { const auto y = arg(0), x = arg(1); each([&](size_t i) { return atan2(y[i], x[i]); }); } break;
    case GLSLstd450Asin:
    case GLSLstd450Acos: {
      need_f32("Asin/Acos");
      const auto x = arg(0);
      each([&](size_t i) {
        const std::string other = sqrt(sub(k(1.0), mul(x[i], x[i])));
        return op == GLSLstd450Asin ? atan2(x[i], other) : atan2(other, x[i]);
      });
      break;
    }
    case GLSLstd450Sinh:
    case GLSLstd450Cosh: {
      need_f32("Sinh/Cosh");
      const auto x = arg(0);
      each([&](size_t i) {
        const std::string e = exp(x[i]), e_neg = exp(neg(x[i]));
        return mul(op == GLSLstd450Sinh ? sub(e, e_neg) : add(e, e_neg), k(0.5));
      });
      break;
    }
    case GLSLstd450Tanh: need_f32("Tanh"); { const auto x = arg(0); each([&](size_t i) { return Op1(c, "tanh.approx.f32", x[i]); }); } break;
    case GLSLstd450Asinh: {
      need_f32("Asinh");
      const auto x = arg(0);
      each([&](size_t i) {
        const std::string a = fabs(x[i]);
        return sign_of(x[i], log(add(a, sqrt(add(mul(a, a), k(1.0))))));
      });
      break;
    }
    case GLSLstd450Acosh: need_f32("Acosh"); { const auto x = arg(0); each([&](size_t i) { return log(add(x[i], sqrt(sub(mul(x[i], x[i]), k(1.0))))); }); } break;
    case GLSLstd450Atanh:
      need_f32("Atanh");
      { const auto x = arg(0); each([&](size_t i) { return mul(log(div(add(k(1.0), x[i]), sub(k(1.0), x[i]))), k(0.5)); }); }
      break;
    case GLSLstd450Pow: need_f32("Pow"); { const auto x = arg(0), y = arg(1); each([&](size_t i) { return ex2(mul(y[i], lg2(x[i]))); }); } break;
    case GLSLstd450Exp: need_f32("Exp"); { const auto x = arg(0); each([&](size_t i) { return exp(x[i]); }); } break;
    case GLSLstd450Log: need_f32("Log"); { const auto x = arg(0); each([&](size_t i) { return log(x[i]); }); } break;
    case GLSLstd450Exp2: need_f32("Exp2"); { const auto x = arg(0); each([&](size_t i) { return ex2(x[i]); }); } break;
    case GLSLstd450Log2: need_f32("Log2"); { const auto x = arg(0); each([&](size_t i) { return lg2(x[i]); }); } break;
    case GLSLstd450Sqrt: { const auto x = arg(0); each([&](size_t i) { return sqrt(x[i]); }); break; }
    case GLSLstd450InverseSqrt: {
      const auto x = arg(0);
      each([&](size_t i) { return f32 ? Op1(c, "rsqrt.approx.f32", x[i]) : div(k(1.0), sqrt(x[i])); });
      break;
    }
    case GLSLstd450Modf:
    case GLSLstd450ModfStruct: {
      const auto x = arg(0);
      std::vector<std::string> whole, fraction;
      const size_t n = x.size();
      for (size_t i = 0; i < n; ++i) {
        whole.push_back(Op1(c, "cvt.rzi" + f + f, x[i]));
        fraction.push_back(sub(x[i], whole.back()));
      }
      if (op == GLSLstd450Modf) {
        const Pointer p = *Get(inst.Operand(3)).pointer;
        size_t next = 0;
        StoreFrom(p, p.pointee, 0, ConvertFloats(whole, inst.type_id, p.pointee), &next);  // widened halves
        out = fraction;
      } else {
        out = fraction;
        out.insert(out.end(), whole.begin(), whole.end());
      }
      break;
    }
    case GLSLstd450FMin:
    case GLSLstd450NMin: { const auto a = arg(0), b = arg(1); each([&](size_t i) { return fmin(a[i], b[i]); }); break; }
    case GLSLstd450FMax:
    case GLSLstd450NMax: { const auto a = arg(0), b = arg(1); each([&](size_t i) { return fmax(a[i], b[i]); }); break; }
    case GLSLstd450FClamp:
    case GLSLstd450NClamp: {
      const auto x = arg(0), lo = arg(1), hi = arg(2);
      each([&](size_t i) { return fmin(fmax(x[i], lo[i]), hi[i]); });
      break;
    }
    case GLSLstd450UMin: integer("min", false, 2); break;
    case GLSLstd450SMin: integer("min", true, 2); break;
    case GLSLstd450UMax: integer("max", false, 2); break;
    case GLSLstd450SMax: integer("max", true, 2); break;
    case GLSLstd450UClamp: integer("clamp", false, 3); break;
    case GLSLstd450SClamp: integer("clamp", true, 3); break;
    case GLSLstd450FMix: {
      const auto x = arg(0), y = arg(1), a = arg(2);
      each([&](size_t i) { return add(mul(x[i], sub(k(1.0), a[i])), mul(y[i], a[i])); });
      break;
    }
    case GLSLstd450Step: {
      const auto edge = arg(0), x = arg(1);
      each([&](size_t i) { return Select(c, lt(x[i], edge[i]), k(0.0), k(1.0)); });
      break;
    }
    case GLSLstd450SmoothStep: {
      const auto e0 = arg(0), e1 = arg(1), x = arg(2);
      each([&](size_t i) {
        const std::string u = fmin(fmax(div(sub(x[i], e0[i]), sub(e1[i], e0[i])), k(0.0)), k(1.0));
        return mul(mul(u, u), sub(k(3.0), mul(k(2.0), u)));
      });
      break;
    }
    case GLSLstd450Fma: {
      const auto a = arg(0), b = arg(1), d = arg(2);
      each([&](size_t i) { return Op3(c, "fma.rn" + f, a[i], b[i], d[i]); });
      break;
    }
    case GLSLstd450Length: {
      const auto x = arg(0);
      out.push_back(sqrt(dot(x, x)));
      break;
    }
    case GLSLstd450Distance: {
      const auto a = arg(0), b = arg(1);
      std::vector<std::string> d;
      for (size_t i = 0; i < a.size(); ++i) d.push_back(sub(a[i], b[i]));
      out.push_back(sqrt(dot(d, d)));
      break;
    }
    case GLSLstd450Normalize: {
      const auto x = arg(0);
      const std::string length = sqrt(dot(x, x));
      each([&](size_t i) { return div(x[i], length); });
      break;
    }
    case GLSLstd450Cross: {
      const auto a = arg(0), b = arg(1);
      out.push_back(sub(mul(a[1], b[2]), mul(b[1], a[2])));
      out.push_back(sub(mul(a[2], b[0]), mul(b[2], a[0])));
      out.push_back(sub(mul(a[0], b[1]), mul(b[0], a[1])));
      break;
    }
    case GLSLstd450FaceForward: {
      const auto n = arg(0), i_ = arg(1), nref = arg(2);
      const std::string facing = lt(dot(nref, i_), k(0.0));
      each([&](size_t i) { return Select(c, facing, n[i], neg(n[i])); });
      break;
    }
    case GLSLstd450Reflect: {
      const auto i_ = arg(0), n = arg(1);
      const std::string d2 = mul(k(2.0), dot(n, i_));
      each([&](size_t i) { return sub(i_[i], mul(d2, n[i])); });
      break;
    }
    case GLSLstd450Refract: {
      const auto i_ = arg(0), n = arg(1);
      const std::string eta = arg(2).at(0);
      const std::string d = dot(n, i_);
      const std::string kk = sub(k(1.0), mul(mul(eta, eta), sub(k(1.0), mul(d, d))));
      const std::string total = lt(kk, k(0.0));
      const std::string scale = add(mul(eta, d), sqrt(fmax(kk, k(0.0))));
      each([&](size_t i) { return Select(c, total, k(0.0), sub(mul(eta, i_[i]), mul(scale, n[i]))); });
      break;
    }
    case GLSLstd450FindILsb:
    case GLSLstd450FindSMsb:
    case GLSLstd450FindUMsb: {
      // bfind gives 0xffffffff (-1) for no bit found; 64-bit values widen the result again.
      const auto x = arg(0);
      const uint32_t source = ScalarTypes(arg_type(0)).at(0);
      const bool wide = ScalarWidth(source) == 64;
      const std::string w = wide ? "64" : "32";
      const RegClass vc = wide ? RegClass::kB64 : RegClass::kB32;
      each([&](size_t i) {
        std::string value = x[i];
        const char* find = "bfind.u";
        if (op == GLSLstd450FindILsb) {
          value = Op2(vc, "and.b" + w, value, Op1(vc, "neg.s" + w, value));  // the lowest set bit
        } else if (op == GLSLstd450FindSMsb) {
          value = SignExtend(source, value);
          find = "bfind.s";
        }
        std::string r = Op1(RegClass::kB32, find + w, value);
        if (ScalarWidth(types[i]) == 64) r = Op1(RegClass::kB64, "cvt.s64.s32", r);
        return r;
      });
      break;
    }
    case GLSLstd450Determinant:
    case GLSLstd450MatrixInverse: {
      // Cofactor expansion along the first column (the GLSL spec leaves the formula open); the
      // inverse is the adjugate divided by the determinant.
      const uint32_t matrix_type = arg_type(0);
      const uint32_t n = Type(matrix_type).count;
      const auto m = arg(0);  // column-major: element (column c, row r) is m[c * n + r]
      std::function<std::string(const std::vector<uint32_t>&, const std::vector<uint32_t>&)> det =
          [&](const std::vector<uint32_t>& columns, const std::vector<uint32_t>& rows) -> std::string {
        if (columns.size() == 1) return m[columns[0] * n + rows[0]];
        std::string sum;
        for (size_t i = 0; i < rows.size(); ++i) {
          std::vector<uint32_t> other_columns(columns.begin() + 1, columns.end()), other_rows;
          for (size_t j = 0; j < rows.size(); ++j) {
            if (j != i) other_rows.push_back(rows[j]);
          }
          const std::string term = mul(m[columns[0] * n + rows[i]], det(other_columns, other_rows));
          sum = sum.empty() ? term : (i % 2 == 0 ? add(sum, term) : sub(sum, term));
        }
        return sum;
      };
      std::vector<uint32_t> all(n);
      for (uint32_t i = 0; i < n; ++i) all[i] = i;
      const std::string d = det(all, all);
      if (op == GLSLstd450Determinant) {
        out.push_back(d);
        break;
      }
      for (uint32_t column = 0; column < n; ++column) {
        for (uint32_t row = 0; row < n; ++row) {
          // inverse(column, row) = (-1)^(c+r) * minor(delete column `row`, row `column`) / det
          std::vector<uint32_t> columns, rows;
          for (uint32_t i = 0; i < n; ++i) {
            if (i != row) columns.push_back(i);
            if (i != column) rows.push_back(i);
          }
          std::string cofactor = n == 1 ? k(1.0) : det(columns, rows);
          if ((column + row) % 2 == 1) cofactor = neg(cofactor);
          out.push_back(div(cofactor, d));
        }
      }
      break;
    }
    case GLSLstd450PackDouble2x32: {
      const auto x = arg(0);
      out.push_back(Op1(RegClass::kF64, "mov.b64", Join64(x[0], x[1])));
      break;
    }
    case GLSLstd450UnpackDouble2x32: {
      const auto x = arg(0);
      const std::string bits = Op1(RegClass::kB64, "mov.b64", x[0]);
      out.push_back(SplitLow(bits));
      out.push_back(SplitHigh(bits));
      break;
    }
    case GLSLstd450PackUnorm4x8:
    case GLSLstd450PackSnorm4x8:
    case GLSLstd450PackUnorm2x16:
    case GLSLstd450PackSnorm2x16: {
      const bool snorm = op == GLSLstd450PackSnorm4x8 || op == GLSLstd450PackSnorm2x16;
      const bool bytes = op == GLSLstd450PackUnorm4x8 || op == GLSLstd450PackSnorm4x8;
      const auto x = arg(0);
      const uint32_t ft = ScalarTypes(arg_type(0)).at(0);
      const double scale = bytes ? (snorm ? 127.0 : 255.0) : (snorm ? 32767.0 : 65535.0);
      const uint32_t bits = bytes ? 8 : 16;
      std::string packed = ConstantReg(inst.type_id, 0);
      for (size_t i = 0; i < x.size(); ++i) {
        const std::string lo = FloatConst(ft, snorm ? -1.0 : 0.0), hi = FloatConst(ft, 1.0);
        const std::string clamped = Op2(RegClass::kF32, "min.f32", Op2(RegClass::kF32, "max.f32", x[i], lo), hi);
        const std::string scaled = Op2(RegClass::kF32, "mul.rn.f32", clamped, FloatConst(ft, scale));
        std::string q = Op1(RegClass::kB32, snorm ? "cvt.rni.s32.f32" : "cvt.rni.u32.f32", scaled);
        q = Op2(RegClass::kB32, "and.b32", q, std::to_string((1u << bits) - 1));
        q = Op2(RegClass::kB32, "shl.b32", q, std::to_string(bits * i));
        packed = Op2(RegClass::kB32, "or.b32", packed, q);
      }
      out.push_back(packed);
      break;
    }
    case GLSLstd450UnpackUnorm4x8:
    case GLSLstd450UnpackSnorm4x8:
    case GLSLstd450UnpackUnorm2x16:
    case GLSLstd450UnpackSnorm2x16: {
      const bool snorm = op == GLSLstd450UnpackSnorm4x8 || op == GLSLstd450UnpackSnorm2x16;
      const bool bytes = op == GLSLstd450UnpackUnorm4x8 || op == GLSLstd450UnpackSnorm4x8;
      const std::string word = arg(0).at(0);
      const uint32_t bits = bytes ? 8 : 16;
      const double scale = bytes ? (snorm ? 127.0 : 255.0) : (snorm ? 32767.0 : 65535.0);
      each([&](size_t i) {
        const std::string field = Op3(RegClass::kB32, snorm ? "bfe.s32" : "bfe.u32", word, std::to_string(bits * i), std::to_string(bits));
        const std::string value = Op1(RegClass::kF32, snorm ? "cvt.rn.f32.s32" : "cvt.rn.f32.u32", field);
        const std::string r = div(value, k(scale));
        return snorm ? fmax(r, k(-1.0)) : r;
      });
      break;
    }
    case GLSLstd450Ldexp: {
      const auto x = arg(0), e = arg(1);
      const std::vector<uint32_t> exponent_types = ScalarTypes(arg_type(1));
      each([&](size_t i) { return Ldexp(types[i], x[i], exponent_types[i], e[i]); });
      break;
    }
    case GLSLstd450Frexp:
    case GLSLstd450FrexpStruct: {
      // Frexp stores the exponents through its pointer; FrexpStruct returns {mantissas, exponents}.
      const auto x = arg(0);
      const std::vector<uint32_t> x_types = ScalarTypes(arg_type(0));
      std::vector<uint32_t> exponent_types;
      std::optional<Pointer> exponent_pointer;
      if (op == GLSLstd450Frexp) {
        exponent_pointer = *Get(inst.Operand(3)).pointer;
        exponent_types = ScalarTypes(exponent_pointer->pointee);
      } else {
        exponent_types.assign(types.begin() + static_cast<std::ptrdiff_t>(x.size()), types.end());
      }
      std::vector<std::string> mantissas, exponents;
      for (size_t i = 0; i < x.size(); ++i) {
        const auto [m, e] = Frexp(x_types[i], x[i], exponent_types.at(i));
        mantissas.push_back(m);
        exponents.push_back(e);
      }
      out = mantissas;
      if (exponent_pointer) {
        size_t next = 0;
        StoreFrom(*exponent_pointer, exponent_pointer->pointee, 0, exponents, &next);
      } else {
        out.insert(out.end(), exponents.begin(), exponents.end());
      }
      break;
    }
    case GLSLstd450PackHalf2x16: {
      const auto x = arg(0);  // vec2 of f32, each rounded to nearest even
      const std::string low = HalfBits(Op1(RegClass::kB16, "cvt.rn.f16.f32", x[0]));
      const std::string high = HalfBits(Op1(RegClass::kB16, "cvt.rn.f16.f32", x[1]));
      out.push_back(Op2(RegClass::kB32, "or.b32", low, Op2(RegClass::kB32, "shl.b32", high, "16")));
      break;
    }
    case GLSLstd450UnpackHalf2x16: {
      const std::string word = arg(0).at(0);
      out.push_back(Op1(RegClass::kF32, "cvt.f32.f16", HalfFromBits(word)));
      out.push_back(Op1(RegClass::kF32, "cvt.f32.f16", HalfFromBits(Op2(RegClass::kB32, "shr.u32", word, "16"))));
      break;
    }
    default:
      Refuse(inst, "GLSL.std.450 instruction " + std::to_string(op) + " is not translated");
  }
  Value v;
  v.scalars = std::move(out);
  Set(inst.result_id, std::move(v));
}

}  // namespace vksim::spirv_to_ptx
