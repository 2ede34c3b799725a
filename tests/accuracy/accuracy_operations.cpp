// The operations of the accuracy suite and their bounds. Spec bounds come from the Vulkan
// specification's appendix "Precision and Operation of SPIR-V Instructions" (fp32 and fp16
// columns; fp64 rows use the same numbers read as fp64 ULP, stricter than the spec's "at least
// single precision"). Rows the spec calls "inherited from <formula>" use a bound derived here
// by adding the formula's steps' bounds, to first order; their text says "derived". vksim's
// claim (precise mode) is: basic operations, sqrt, fma and conversions correctly rounded
// (<= 0.5 ULP); exact operations exact; transcendentals <= 1 ULP; composites computed in double
// and rounded once <= 1 ULP of their scale.
#include "tests/accuracy/accuracy_operations.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace vksim::accuracy {
namespace {

constexpr double kPi = std::numbers::pi;

bool IsFiniteNormalOrZero(const FloatFormat& f, double x) {
  return std::isfinite(x) && (x == 0 || std::fabs(x) >= std::ldexp(1.0, f.min_exponent));
}

// The spec speaks only about finite, non-denormal inputs and results (denormals may flush,
// NaN and Inf need SignedZeroInfNanPreserve).
Predicate SpecCovers(const FloatFormat& f, Predicate also = nullptr) {
  return [&f, also](const Sample& s) {
    for (double x : s.in) {
      if (!IsFiniteNormalOrZero(f, x)) return false;
    }
    // Results that overflow the format are as undefined as Inf inputs.
    const double largest = std::ldexp(2 - std::ldexp(1.0, -(f.precision - 1)), f.max_exponent);
    if (!IsFiniteNormalOrZero(f, s.exact) || std::fabs(s.exact) > largest) return false;
    return also == nullptr || also(s);
  };
}

Bound Ulps(double limit, std::string text = "") {
  if (text.empty()) {
    text = limit == 0 ? "exact" : limit == 0.5 ? "correctly rounded" : std::to_string(limit).substr(0, 4) + " ULP";
  }
  return {text, [limit](const Sample& s) { return s.ulps <= limit; }, nullptr};
}
Bound SpecUlps(const FloatFormat& f, double limit, std::string text = "") {
  Bound b = Ulps(limit, std::move(text));
  b.covers = SpecCovers(f);
  return b;
}

double Uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * std::uniform_real_distribution<double>(0.0, 1.0)(rng);
}
double AnyBits(std::mt19937_64& rng, const FloatFormat& f) {
  const uint64_t mask = f.width == 64 ? ~uint64_t{0} : (uint64_t{1} << f.width) - 1;
  return ValueOfBits(f, rng() & mask);
}
// A value with a uniformly drawn exponent in [lo_exp, hi_exp] and random sign.
double AnyMagnitude(std::mt19937_64& rng, const FloatFormat& f, int lo_exp, int hi_exp, bool positive = false) {
  const double m = std::ldexp(Uniform(rng, 1.0, 2.0), static_cast<int>(Uniform(rng, lo_exp, hi_exp + 0.999)));
  return RoundToFormat(f, positive || (rng() & 1) ? m : -m);
}

using MpfrUnary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_rnd_t);
std::function<void(Inputs, Exact&)> Unary(MpfrUnary fn) {
  return [fn](Inputs in, Exact& e) {
    Real x(in[0]);
    fn(e.value[0].get(), x.get(), MPFR_RNDN);
  };
}
using MpfrRound = int (*)(mpfr_ptr, mpfr_srcptr);
std::function<void(Inputs, Exact&)> Rounding(MpfrRound fn) {
  return [fn](Inputs in, Exact& e) {
    Real x(in[0]);
    fn(e.value[0].get(), x.get());
  };
}
void Set(Exact& e, int k, double v) { mpfr_set_d(e.value[k].get(), v, MPFR_RNDN); }

// The absolute errors the spec allows where it bounds absolutely.
double SinCosAbsolute(const FloatFormat& f) { return f.width == 16 ? std::ldexp(1.0, -7) : std::ldexp(1.0, -11); }
double LogAbsolute(const FloatFormat& f) { return f.width == 16 ? std::ldexp(1.0, -7) : std::ldexp(1.0, -21); }
double ExpUlps(const FloatFormat& f, double x) { return (f.width == 16 ? 1.0 : 3.0) + 2.0 * std::fabs(x); }
double AtanUlps(const FloatFormat& f) { return f.width == 16 ? 5.0 : 4096.0; }
// Absolute error of the spec's log/log2 at a (3 ULP, or absolute inside [0.5, 2]).
double LogError(const FloatFormat& f, double a, double log_a) {
  return (a >= 0.5 && a <= 2.0) ? LogAbsolute(f) : 3.0 * UlpAt(f, log_a);
}
double ExpAbsError(const FloatFormat& f, double x) { return ExpUlps(f, x) * UlpAt(f, std::exp(x)); }
double RelativeUnit(const FloatFormat& f) { return std::ldexp(1.0, -(f.precision - 1)); }

// A bound given as an absolute error at each sample (derived bounds of inherited formulas).
Bound AbsoluteAt(const FloatFormat& f, std::string text, std::function<double(const Sample&)> limit,
                 Predicate covers = nullptr) {
  // A limit that is not a number (a formula step overflowed) bounds nothing.
  return {std::move(text), [limit](const Sample& s) {
    const double l = limit(s);
    return std::isnan(l) || s.abs_error <= l;
  }, SpecCovers(f, covers)};
}

void AddUnary(std::vector<FloatOperation>& ops, const FloatFormat& f, std::string name, uint32_t index,
              std::function<void(Inputs, Exact&)> reference, std::function<double(std::mt19937_64&)> domain,
              Bound spec, Bound claim) {
  FloatOperation op;
  op.name = std::move(name);
  op.family = Family::kUnary;
  op.index = index;
  op.format = &f;
  op.arity = 1;
  op.specials = SpecialValues(f);
  op.random = [domain, &f](std::mt19937_64& rng, std::span<double> in) {
    in[0] = (rng() & 1) ? AnyBits(rng, f) : RoundToFormat(f, domain(rng));
  };
  op.reference = std::move(reference);
  op.spec = std::move(spec);
  op.claim = std::move(claim);
  op.exhaustive = f.width == 16;
  ops.push_back(std::move(op));
}

void AddUnaryOperations(std::vector<FloatOperation>& ops, const FloatFormat& f) {
  const bool narrow = f.width != 64;
  auto wide = [&f](std::mt19937_64& rng) { return AnyMagnitude(rng, f, -8, 8); };
  auto positive = [&f](std::mt19937_64& rng) { return AnyMagnitude(rng, f, f.min_exponent, f.max_exponent, true); };
  const Bound exact = SpecUlps(f, 0, "exact");
  AddUnary(ops, f, "FNegate", 0, Unary(mpfr_neg), wide, exact, Ulps(0));
  AddUnary(ops, f, "FAbs", 1, Unary(mpfr_abs), wide, exact, Ulps(0));
  AddUnary(ops, f, "FSign", 2, [](Inputs in, Exact& e) {
    Set(e, 0, in[0] > 0 ? 1.0 : in[0] < 0 ? -1.0 : in[0]);
  }, wide, exact, Ulps(0));
  AddUnary(ops, f, "Floor", 3, Rounding(mpfr_floor), wide, exact, Ulps(0));
  AddUnary(ops, f, "Ceil", 4, Rounding(mpfr_ceil), wide, exact, Ulps(0));
  AddUnary(ops, f, "Trunc", 5, Rounding(mpfr_trunc), wide, exact, Ulps(0));
  // GLSL lets round() send halves either way; vksim rounds them away from zero.
  Bound round_spec{"exact (halves either way)", [](const Sample& s) {
    return s.ulps == 0 || (std::fabs(s.got - s.in[0]) == 0.5 && s.got == std::trunc(s.got));
  }, SpecCovers(f)};
  AddUnary(ops, f, "Round", 6, Rounding(mpfr_round), wide, round_spec, Ulps(0, "exact (halves away from 0)"));
  AddUnary(ops, f, "RoundEven", 7, Rounding(mpfr_roundeven), wide, exact, Ulps(0));
  // The spec gives Fract the precision of its formula x - floor(x): floor is exact and the
  // subtraction correctly rounded, so the bound is 0.5 ULP. fract() of a tiny negative number is
  // 1 - tiny, which rounds to exactly 1.0 (the sample set includes such inputs).
  AddUnary(ops, f, "Fract", 8, [](Inputs in, Exact& e) {
    Real x(in[0]), fl;
    mpfr_floor(fl.get(), x.get());
    mpfr_sub(e.value[0].get(), x.get(), fl.get(), MPFR_RNDN);
  }, wide, SpecUlps(f, 0.5, "inherited: correctly rounded (x - floor(x))"), Ulps(0.5));
  AddUnary(ops, f, "Sqrt", 9, Unary(mpfr_sqrt), positive, SpecUlps(f, 4.5, "derived: 4.5 ULP (1/inversesqrt)"), Ulps(0.5));
  // IEEE 754's rSqrt(-0) is -inf; MPFR's rec_sqrt returns +inf there.
  AddUnary(ops, f, "InverseSqrt", 10, [](Inputs in, Exact& e) {
    Real x(in[0]);
    if (in[0] == 0) mpfr_set_d(e.value[0].get(), 1 / in[0], MPFR_RNDN);
    else mpfr_rec_sqrt(e.value[0].get(), x.get(), MPFR_RNDN);
  }, positive, SpecUlps(f, 2), Ulps(1));
  for (int part = 0; part < 2; ++part) {
    // Modf and Frexp have two results; the suite compares both (r and r2 of the shader).
    AddUnary(ops, f, part == 0 ? "Modf" : "Frexp", 11 + part, [part](Inputs in, Exact& e) {
      e.count = 2;
      Real x(in[0]);
      if (part == 0) {
        mpfr_modf(e.value[1].get(), e.value[0].get(), x.get(), MPFR_RNDN);
      } else {
        mpfr_exp_t exponent = 0;
        mpfr_frexp(&exponent, e.value[0].get(), x.get(), MPFR_RNDN);
        Set(e, 1, std::isfinite(in[0]) ? static_cast<double>(exponent) : 0.0);
      }
    }, wide, exact, Ulps(0));
  }
  if (!narrow) return;
  const Bound one_ulp = Ulps(1);
  auto angle = [](std::mt19937_64& rng) { return Uniform(rng, -4 * kPi, 4 * kPi); };
  auto unit = [](std::mt19937_64& rng) { return Uniform(rng, -1, 1); };
  AddUnary(ops, f, "Radians", 20, [](Inputs in, Exact& e) {
    Real x(in[0]), pi;
    mpfr_const_pi(pi.get(), MPFR_RNDN);
    mpfr_mul(e.value[0].get(), x.get(), pi.get(), MPFR_RNDN);
    mpfr_div_ui(e.value[0].get(), e.value[0].get(), 180, MPFR_RNDN);
  }, wide, SpecUlps(f, 1, "derived: 1 ULP (x*C)"), one_ulp);
  AddUnary(ops, f, "Degrees", 21, [](Inputs in, Exact& e) {
    Real x(in[0]), pi;
    mpfr_const_pi(pi.get(), MPFR_RNDN);
    mpfr_mul_ui(e.value[0].get(), x.get(), 180, MPFR_RNDN);
    mpfr_div(e.value[0].get(), e.value[0].get(), pi.get(), MPFR_RNDN);
  }, wide, SpecUlps(f, 1, "derived: 1 ULP (x*C)"), one_ulp);
  const double sincos = SinCosAbsolute(f);
  const std::string sincos_text = std::string(f.width == 16 ? "2^-7" : "2^-11") + " abs on [-pi, pi]";
  auto in_pi = [](const Sample& s) { return std::fabs(s.in[0]) <= kPi; };
  AddUnary(ops, f, "Sin", 22, Unary(mpfr_sin), angle,
           AbsoluteAt(f, sincos_text, [sincos](const Sample&) { return sincos; }, in_pi), one_ulp);
  AddUnary(ops, f, "Cos", 23, Unary(mpfr_cos), angle,
           AbsoluteAt(f, sincos_text, [sincos](const Sample&) { return sincos; }, in_pi), one_ulp);
  AddUnary(ops, f, "Tan", 24, Unary(mpfr_tan), angle,
           AbsoluteAt(f, "derived from sin/cos on [-pi, pi]", [&f, sincos](const Sample& s) {
             const double c = std::fabs(std::cos(s.in[0]));
             return (sincos + std::fabs(s.exact) * sincos) / std::max(c - sincos, 1e-300) + 2.5 * UlpAt(f, s.exact);
           }, in_pi), one_ulp);
  const double atan_ulps = AtanUlps(f);
  auto in_unit = [](const Sample& s) { return std::fabs(s.in[0]) <= 1; };
  Bound asin_spec = SpecUlps(f, atan_ulps + 8, "derived: " + std::to_string(static_cast<int>(atan_ulps + 8)) + " ULP (atan2)");
  asin_spec.covers = SpecCovers(f, in_unit);
  AddUnary(ops, f, "Asin", 25, Unary(mpfr_asin), unit, asin_spec, one_ulp);
  AddUnary(ops, f, "Acos", 26, Unary(mpfr_acos), unit, asin_spec, one_ulp);
  AddUnary(ops, f, "Atan", 27, Unary(mpfr_atan), wide, SpecUlps(f, atan_ulps), one_ulp);
  auto hyperbolic = [&f](std::mt19937_64& rng) { return Uniform(rng, f.width == 16 ? -11 : -88, f.width == 16 ? 11 : 88); };
  // sinh, cosh: (exp(x) -+ exp(-x)) / 2, each exp within its bound, then a subtraction.
  auto sinh_cosh_error = [&f](const Sample& s) {
    const double x = s.in[0];
    return 0.5 * (ExpAbsError(f, x) + ExpAbsError(f, -x)) + UlpAt(f, std::exp(std::fabs(x))) + UlpAt(f, s.exact);
  };
  AddUnary(ops, f, "Sinh", 28, Unary(mpfr_sinh), hyperbolic, AbsoluteAt(f, "derived from exp", sinh_cosh_error), one_ulp);
  AddUnary(ops, f, "Cosh", 29, Unary(mpfr_cosh), hyperbolic, AbsoluteAt(f, "derived from exp", sinh_cosh_error), one_ulp);
  AddUnary(ops, f, "Tanh", 30, Unary(mpfr_tanh), hyperbolic,
           AbsoluteAt(f, "derived from sinh/cosh", [&f, sinh_cosh_error](const Sample& s) {
             const double c = std::cosh(s.in[0]);
             return (1 + std::fabs(s.exact)) * sinh_cosh_error(s) / c + 2.5 * UlpAt(f, s.exact);
           }), one_ulp);
  // asinh, acosh, atanh: log of an argument A computed with a few roundings (relative error
  // ~8u, plus the cancellation inside acosh's sqrt(x*x - 1)), then log's own error.
  const double u = RelativeUnit(f);
  AddUnary(ops, f, "Asinh", 31, Unary(mpfr_asinh), wide,
           AbsoluteAt(f, "derived from log", [&f, u](const Sample& s) {
             const double x = s.in[0], root = std::sqrt(x * x + 1), a = x + root;
             return 8 * u * (std::fabs(x) + root) / std::fabs(a) + LogError(f, a, std::log(a));
           }), one_ulp);
  AddUnary(ops, f, "Acosh", 32, Unary(mpfr_acosh), [&f](std::mt19937_64& rng) { return AnyMagnitude(rng, f, 0, 10, true); },
           AbsoluteAt(f, "derived from log", [&f, u](const Sample& s) {
             const double x = s.in[0], root = std::sqrt(x * x - 1), a = x + root;
             return (8 * u * x + u * x * x / std::max(root, 1e-300)) / a + LogError(f, a, std::log(a));
           }, [](const Sample& s) { return s.in[0] >= 1; }), one_ulp);
  AddUnary(ops, f, "Atanh", 33, Unary(mpfr_atanh), unit,
           AbsoluteAt(f, "derived from log", [&f, u](const Sample& s) {
             const double x = s.in[0], ratio = (1 + x) / (1 - x);
             return 0.5 * (8 * u + LogError(f, ratio, std::log(ratio)));
           }, [](const Sample& s) { return std::fabs(s.in[0]) < 1; }), one_ulp);
  auto exp_domain = [&f](std::mt19937_64& rng) { return Uniform(rng, f.width == 16 ? -17 : -104, f.width == 16 ? 11.1 : 88.8); };
  auto exp2_domain = [&f](std::mt19937_64& rng) { return Uniform(rng, f.width == 16 ? -25 : -150, f.width == 16 ? 16 : 128); };
  const std::string exp_text = f.width == 16 ? "1 + 2|x| ULP" : "3 + 2|x| ULP";
  Bound exp_spec{exp_text, [&f](const Sample& s) { return s.ulps <= ExpUlps(f, s.in[0]); }, SpecCovers(f)};
  AddUnary(ops, f, "Exp", 34, Unary(mpfr_exp), exp_domain, exp_spec, one_ulp);
  AddUnary(ops, f, "Exp2", 36, Unary(mpfr_exp2), exp2_domain, exp_spec, one_ulp);
  const std::string log_text = std::string("3 ULP; ") + (f.width == 16 ? "2^-7" : "2^-21") + " abs on [0.5, 2]";
  Bound log_spec{log_text, [&f](const Sample& s) {
    const double x = s.in[0];
    return (x >= 0.5 && x <= 2.0) ? s.abs_error <= LogAbsolute(f) : s.ulps <= 3;
  }, SpecCovers(f, [](const Sample& s) { return s.in[0] > 0; })};
  AddUnary(ops, f, "Log", 35, Unary(mpfr_log), positive, log_spec, one_ulp);
  AddUnary(ops, f, "Log2", 37, Unary(mpfr_log2), positive, log_spec, one_ulp);
}

void AddBinary(std::vector<FloatOperation>& ops, const FloatFormat& f, std::string name, uint32_t index,
               std::function<void(Inputs, Exact&)> reference,
               std::function<void(std::mt19937_64&, std::span<double>)> domain, Bound spec, Bound claim) {
  FloatOperation op;
  op.name = std::move(name);
  op.family = Family::kBinary;
  op.index = index;
  op.format = &f;
  op.arity = 2;
  op.specials = SpecialValues(f);
  op.random = [domain, &f](std::mt19937_64& rng, std::span<double> in) {
    if (rng() & 1) {
      in[0] = AnyBits(rng, f);
      in[1] = AnyBits(rng, f);
    } else {
      domain(rng, in);
      for (double& x : in) x = RoundToFormat(f, x);
    }
  };
  op.reference = std::move(reference);
  op.spec = std::move(spec);
  op.claim = std::move(claim);
  ops.push_back(std::move(op));
}

using MpfrBinary = int (*)(mpfr_ptr, mpfr_srcptr, mpfr_srcptr, mpfr_rnd_t);
std::function<void(Inputs, Exact&)> Binary(MpfrBinary fn) {
  return [fn](Inputs in, Exact& e) {
    Real x(in[0]), y(in[1]);
    fn(e.value[0].get(), x.get(), y.get(), MPFR_RNDN);
  };
}

void AddBinaryOperations(std::vector<FloatOperation>& ops, const FloatFormat& f) {
  // Operands in nearby binades make the interesting cases of +, - (cancellation) and /.
  auto nearby = [&f](std::mt19937_64& rng, std::span<double> in) {
    const int e = static_cast<int>(Uniform(rng, f.min_exponent, f.max_exponent));
    in[0] = AnyMagnitude(rng, f, e - 2, e + 2);
    in[1] = AnyMagnitude(rng, f, e - 2, e + 2);
  };
  const Bound cr_spec = SpecUlps(f, 0.5);
  AddBinary(ops, f, "FAdd", 0, Binary(mpfr_add), nearby, cr_spec, Ulps(0.5));
  AddBinary(ops, f, "FSub", 1, Binary(mpfr_sub), nearby, cr_spec, Ulps(0.5));
  AddBinary(ops, f, "FMul", 2, Binary(mpfr_mul), nearby, cr_spec, Ulps(0.5));
  const double lo = f.width == 16 ? std::ldexp(1.0, -14) : std::ldexp(1.0, -126);
  const double hi = f.width == 16 ? std::ldexp(1.0, 14) : std::ldexp(1.0, 126);
  Bound div_spec = SpecUlps(f, 2.5, std::string("2.5 ULP for |y| in ") + (f.width == 16 ? "[2^-14, 2^14]" : "[2^-126, 2^126]"));
  div_spec.covers = SpecCovers(f, [lo, hi](const Sample& s) { return std::fabs(s.in[1]) >= lo && std::fabs(s.in[1]) <= hi; });
  AddBinary(ops, f, "FDiv", 3, Binary(mpfr_div), nearby, div_spec, Ulps(0.5));
  // mod(x, y) = x - y * floor(x / y). The exact value comes from MPFR's exact remainder: a
  // quotient rounded to 320 bits could floor to the wrong integer for huge x / y.
  auto fmod_exact = [](Inputs in, Exact& e) {
    Real x(in[0]), y(in[1]);
    mpfr_fmod(e.value[0].get(), x.get(), y.get(), MPFR_RNDN);
    if (!mpfr_zero_p(e.value[0].get()) && mpfr_number_p(e.value[0].get()) &&
        mpfr_sgn(e.value[0].get()) != mpfr_sgn(y.get())) {
      mpfr_add(e.value[0].get(), e.value[0].get(), y.get(), MPFR_RNDN);
    }
  };
  // Inherited from x - y * floor(x / y): an inexact quotient can floor to the neighbouring
  // integer, so the spec allows an error of up to |y|.
  Bound mod_spec = AbsoluteAt(f, "derived: |y| abs", [&f](const Sample& s) {
    return std::fabs(s.in[1]) * (1 + 8 * RelativeUnit(f)) + 4 * UlpAt(f, s.in[0]);
  }, [](const Sample& s) { return s.in[1] != 0; });
  AddBinary(ops, f, "FMod", 4, fmod_exact, nearby, mod_spec, Ulps(0.5));
  auto min_max = [](bool is_max) {
    return [is_max](Inputs in, Exact& e) {
      const double a = in[0], b = in[1];
      double r;
      if (a != a) r = b;
      else if (b != b) r = a;
      else if (a == b) r = (std::signbit(a) != is_max) ? a : b;
      else r = (is_max ? a > b : a < b) ? a : b;
      Set(e, 0, r);
    };
  };
  AddBinary(ops, f, "FMin", 5, min_max(false), nearby, SpecUlps(f, 0), Ulps(0, "exact, NaN -> other"));
  AddBinary(ops, f, "FMax", 6, min_max(true), nearby, SpecUlps(f, 0), Ulps(0, "exact, NaN -> other"));
  AddBinary(ops, f, "Step", 7, [](Inputs in, Exact& e) { Set(e, 0, in[1] < in[0] ? 0.0 : 1.0); }, nearby,
            SpecUlps(f, 0), Ulps(0));
  AddBinary(ops, f, "Ldexp", 8, [](Inputs in, Exact& e) {
    Real x(in[0]);
    const double clamped = std::clamp(in[1], -100000.0, 100000.0);
    mpfr_mul_2si(e.value[0].get(), x.get(), std::isnan(in[1]) ? 0 : static_cast<long>(clamped), MPFR_RNDN);
  }, [&f](std::mt19937_64& rng, std::span<double> in) {
    in[0] = AnyMagnitude(rng, f, -4, 4);
    in[1] = std::round(Uniform(rng, -(f.max_exponent * 2 + f.precision), f.max_exponent * 2 + f.precision));
  }, SpecUlps(f, 0.5, "correct result"), Ulps(0.5));
  if (f.width == 64) return;
  // The exponent must travel as an integer-valued float: bit-pattern inputs are replaced.
  ops.back().random = [&f](std::mt19937_64& rng, std::span<double> in) {
    in[0] = (rng() & 1) ? AnyBits(rng, f) : AnyMagnitude(rng, f, -4, 4);
    in[1] = RoundToFormat(f, std::round(Uniform(rng, -(f.max_exponent * 2 + f.precision), f.max_exponent * 2 + f.precision)));
  };
  AddBinary(ops, f, "Atan2", 20, Binary(mpfr_atan2), [](std::mt19937_64& rng, std::span<double> in) {
    in[0] = Uniform(rng, -10, 10);
    in[1] = Uniform(rng, -10, 10);
  }, SpecUlps(f, AtanUlps(f)), Ulps(1));
  // pow inherits exp2(y * log2(x)): log2's error times |y|, the multiply's rounding, then
  // exp2's own 3 + 2|z| ULP (1 + 2|z| for fp16), where z = y * log2(x).
  Bound pow_spec{"derived from exp2(y*log2(x))", [&f](const Sample& s) {
    const double x = s.in[0], y = s.in[1], l = std::log2(x), z = y * l;
    const double dz = std::fabs(y) * LogError(f, x, l) / std::numbers::ln2 + 0.5 * UlpAt(f, z);
    return s.ulps <= ExpUlps(f, z) + dz * std::numbers::ln2 / RelativeUnit(f) + 1;
  }, SpecCovers(f, [](const Sample& s) { return s.in[0] > 0; })};
  AddBinary(ops, f, "Pow", 21, Binary(mpfr_pow), [&f](std::mt19937_64& rng, std::span<double> in) {
    in[0] = Uniform(rng, 0, f.width == 16 ? 4 : 16);
    in[1] = Uniform(rng, f.width == 16 ? -8 : -30, f.width == 16 ? 8 : 30);
  }, pow_spec, Ulps(1));
}

void AddTernaryOperations(std::vector<FloatOperation>& ops, const FloatFormat& f) {
  auto add = [&](std::string name, uint32_t index, std::function<void(Inputs, Exact&)> reference,
                 std::function<void(std::mt19937_64&, std::span<double>)> domain, Bound spec, Bound claim,
                 std::string unit = "ULP") {
    FloatOperation op;
    op.name = std::move(name);
    op.family = Family::kTernary;
    op.index = index;
    op.format = &f;
    op.arity = 3;
    // A short list: the cross product of three lists grows fast.
    for (double v : {0.0, -0.0, 1.0, -1.0, 0.5, 2.0, kInfinity, -kInfinity, std::nan(""), std::ldexp(1.0, f.min_exponent),
                     std::ldexp(1.0, f.min_exponent - f.precision + 1), 3.0}) {
      op.specials.push_back(RoundToFormat(f, v));
    }
    op.random = [domain, &f](std::mt19937_64& rng, std::span<double> in) {
      domain(rng, in);
      for (double& x : in) x = RoundToFormat(f, x);
    };
    op.reference = std::move(reference);
    op.spec = std::move(spec);
    op.claim = std::move(claim);
    op.unit = std::move(unit);
    ops.push_back(std::move(op));
  };
  // fma: products near a rounding midpoint of the format plus a tiny addend are where an fma
  // computed in a wider type and rounded twice goes wrong.
  add("Fma", 0, [](Inputs in, Exact& e) {
    Real x(in[0]), y(in[1]), z(in[2]);
    mpfr_fma(e.value[0].get(), x.get(), y.get(), z.get(), MPFR_RNDN);
  }, [&f](std::mt19937_64& rng, std::span<double> in) {
    switch (rng() % 3) {
      case 0:
        for (double& x : in) x = AnyBits(rng, f);
        break;
      case 1:
        in[0] = AnyMagnitude(rng, f, -4, 4);
        in[1] = AnyMagnitude(rng, f, -4, 4);
        in[2] = -RoundToFormat(f, in[0] * in[1]) * (1 + Uniform(rng, -4, 4) * RelativeUnit(f));
        break;
      default: {
        // x = y = 1 + k 2^-(p/2) squares to a value with bits below the format's last place.
        const double k = std::round(Uniform(rng, 1, 64));
        in[0] = in[1] = 1 + k * std::ldexp(1.0, -(f.precision / 2));
        // Below the double's last place too, so fma in double loses it (fp16's range is too
        // small for that: its products and addends always fit a double exactly).
        const int below = f.width == 16 ? 24 : 2 * f.precision + 8 + static_cast<int>(rng() % 20);
        in[2] = std::ldexp((rng() & 1) ? 1.0 : -1.0, -below);
        break;
      }
    }
  }, Bound{"derived: 1 ULP of |xy|+|z| (mul then add)", [&f](const Sample& s) {
    return s.abs_error <= UlpAt(f, std::fabs(s.in[0] * s.in[1]) + std::fabs(s.in[2]));
  }, SpecCovers(f)}, Ulps(0.5));
  // mix(x, y, a) = x * (1 - a) + y * a: measured in ULP of |x (1 - a)| + |y a|.
  add("FMix", 1, [](Inputs in, Exact& e) {
    Real x(in[0]), y(in[1]), a(in[2]), one_minus(1.0), t;
    mpfr_sub(one_minus.get(), one_minus.get(), a.get(), MPFR_RNDN);
    mpfr_mul(t.get(), x.get(), one_minus.get(), MPFR_RNDN);
    mpfr_fma(e.value[0].get(), y.get(), a.get(), t.get(), MPFR_RNDN);
    e.scale[0] = std::fabs(in[0] * (1 - in[2])) + std::fabs(in[1] * in[2]);
  }, [](std::mt19937_64& rng, std::span<double> in) {
    in[0] = Uniform(rng, -10, 10);
    in[1] = Uniform(rng, -10, 10);
    in[2] = Uniform(rng, 0, 1);
  }, SpecUlps(f, 2.5, "derived: 2.5 ULP(S)"), Ulps(2.5, "2.5 ULP(S) (the formula in T)"), "ULP of S=|x(1-a)|+|ya|");
  add("SmoothStep", 2, [](Inputs in, Exact& e) {
    Real e0(in[0]), e1(in[1]), x(in[2]), t, w;
    mpfr_sub(t.get(), x.get(), e0.get(), MPFR_RNDN);
    mpfr_sub(w.get(), e1.get(), e0.get(), MPFR_RNDN);
    mpfr_div(t.get(), t.get(), w.get(), MPFR_RNDN);
    if (mpfr_nan_p(t.get())) mpfr_set_ui(t.get(), 0, MPFR_RNDN);  // clamp(NaN, 0, 1) is 0 (FMax rule)
    if (mpfr_cmp_ui(t.get(), 0) < 0) mpfr_set_ui(t.get(), 0, MPFR_RNDN);
    if (mpfr_cmp_ui(t.get(), 1) > 0) mpfr_set_ui(t.get(), 1, MPFR_RNDN);
    mpfr_mul_2ui(w.get(), t.get(), 1, MPFR_RNDN);
    mpfr_ui_sub(w.get(), 3, w.get(), MPFR_RNDN);
    mpfr_mul(w.get(), w.get(), t.get(), MPFR_RNDN);
    mpfr_mul(e.value[0].get(), w.get(), t.get(), MPFR_RNDN);
  }, [](std::mt19937_64& rng, std::span<double> in) {
    in[0] = Uniform(rng, -10, 9);
    in[1] = in[0] + Uniform(rng, 0.01, 10);
    in[2] = Uniform(rng, in[0] - 1, in[1] + 1);
  }, Bound{"derived: 16 ULP", [](const Sample& s) { return s.ulps <= 16; },
           SpecCovers(f, [](const Sample& s) { return s.in[0] < s.in[1]; })},
      f.width == 64 ? Ulps(4) : Ulps(1));
  // smoothstep is undefined for edge0 >= edge1.
  ops.back().claim.covers = [](const Sample& s) { return s.in[0] < s.in[1]; };
  add("FClamp", 3, [](Inputs in, Exact& e) {
    auto fmax = [](double a, double b) { return a != a ? b : b != b ? a : a == b ? (std::signbit(a) ? b : a) : a > b ? a : b; };
    auto fmin = [](double a, double b) { return a != a ? b : b != b ? a : a == b ? (std::signbit(a) ? a : b) : a < b ? a : b; };
    Set(e, 0, fmin(fmax(in[0], in[1]), in[2]));
  }, [&f](std::mt19937_64& rng, std::span<double> in) {
    in[0] = AnyBits(rng, f);
    in[1] = AnyMagnitude(rng, f, -4, 4);
    in[2] = AnyMagnitude(rng, f, -4, 4);
    if (in[1] > in[2]) std::swap(in[1], in[2]);
  }, SpecUlps(f, 0), Ulps(0, "exact, NaN -> bound"));
  // The spec leaves clamp undefined for lo > hi: specials must not claim it.
  ops.back().spec.covers = SpecCovers(f, [](const Sample& s) { return s.in[1] <= s.in[2]; });
  ops.back().claim.covers = [](const Sample& s) { return !(s.in[1] > s.in[2]); };
}

// ---- Vector and matrix operations ----
double DetAbs(const double* m, int n, int stride) {  // permanent of |m| (column-major)
  if (n == 1) return std::fabs(m[0]);
  double sum = 0, minor[9];
  for (int c = 0; c < n; ++c) {
    int k = 0;
    for (int cc = 0; cc < n; ++cc) {
      if (cc == c) continue;
      for (int r = 1; r < n; ++r) minor[k++] = m[cc * stride + r];
    }
    sum += std::fabs(m[c * stride]) * DetAbs(minor, n - 1, n - 1);
  }
  return sum;
}
void DetExact(mpfr_ptr out, const double* m, int n, int stride) {
  if (n == 1) {
    mpfr_set_d(out, m[0], MPFR_RNDN);
    return;
  }
  mpfr_set_ui(out, 0, MPFR_RNDN);
  double minor[9];
  Real sub, term;
  for (int c = 0; c < n; ++c) {
    int k = 0;
    for (int cc = 0; cc < n; ++cc) {
      if (cc == c) continue;
      for (int r = 1; r < n; ++r) minor[k++] = m[cc * stride + r];
    }
    DetExact(sub.get(), minor, n - 1, n - 1);
    mpfr_mul_d(term.get(), sub.get(), m[c * stride], MPFR_RNDN);
    if (c & 1) mpfr_sub(out, out, term.get(), MPFR_RNDN);
    else mpfr_add(out, out, term.get(), MPFR_RNDN);
  }
}
void DotExact(mpfr_ptr out, const double* a, const double* b, int n) {
  mpfr_set_ui(out, 0, MPFR_RNDN);
  Real t;
  for (int i = 0; i < n; ++i) {
    mpfr_set_d(t.get(), a[i], MPFR_RNDN);
    mpfr_mul_d(t.get(), t.get(), b[i], MPFR_RNDN);
    mpfr_add(out, out, t.get(), MPFR_RNDN);
  }
}
double DotAbs(const double* a, const double* b, int n) {
  double s = 0;
  for (int i = 0; i < n; ++i) s += std::fabs(a[i] * b[i]);
  return s;
}

void AddGeometryOperations(std::vector<FloatOperation>& ops, const FloatFormat& f) {
  const bool wide = f.width == 64;
  auto add = [&](std::string name, uint32_t index, std::function<void(Inputs, Exact&)> reference,
                 std::function<void(std::mt19937_64&, std::span<double>)> domain, double spec_ulps,
                 double narrow_claim, std::string unit) {
    FloatOperation op;
    op.name = std::move(name);
    op.family = Family::kGeometry;
    op.index = index;
    op.format = &f;
    op.arity = 24;
    op.random = [domain, &f](std::mt19937_64& rng, std::span<double> in) {
      domain(rng, in);
      for (double& x : in) x = RoundToFormat(f, x);
    };
    op.reference = std::move(reference);
    char text[64];
    std::snprintf(text, sizeof text, "derived: %g ULP", spec_ulps);
    op.spec = SpecUlps(f, spec_ulps, text);
    // vksim evaluates fp16/fp32 composites in double and rounds once; fp64 ones make no claim
    // beyond the spec's formula.
    op.claim = wide ? Ulps(spec_ulps, text) : Ulps(narrow_claim);
    op.unit = std::move(unit);
    ops.push_back(std::move(op));
  };
  const int range = f.width == 16 ? 2 : 8;
  auto vectors = [range](std::mt19937_64& rng, std::span<double> in) {
    const double s = std::ldexp(1.0, static_cast<int>(Uniform(rng, -range, range)));
    for (double& x : in) x = Uniform(rng, -s, s);
  };
  for (int n = 2; n <= 4; ++n) {
    add("Dot" + std::to_string(n), static_cast<uint32_t>(n - 2), [n](Inputs in, Exact& e) {
      DotExact(e.value[0].get(), &in[0], &in[4], n);
      e.scale[0] = DotAbs(&in[0], &in[4], n);
    }, vectors, n, n, "ULP of sum|a_i b_i|");
  }
  add("VectorTimesScalar", 3, [](Inputs in, Exact& e) {
    e.count = 4;
    for (int c = 0; c < 4; ++c) {
      Real x(in[c]);
      mpfr_mul_d(e.value[c].get(), x.get(), in[4], MPFR_RNDN);
    }
  }, vectors, 0.5, 0.5, "ULP");
  add("MatrixTimesVector", 4, [](Inputs in, Exact& e) {
    e.count = 4;
    for (int r = 0; r < 4; ++r) {
      const double row[4] = {in[r], in[4 + r], in[8 + r], in[12 + r]};
      DotExact(e.value[r].get(), row, &in[16], 4);
      e.scale[r] = DotAbs(row, &in[16], 4);
    }
  }, vectors, 4, 4, "ULP of sum|m_rc v_c|");
  add("Length", 5, [](Inputs in, Exact& e) {
    DotExact(e.value[0].get(), &in[0], &in[0], 4);
    mpfr_sqrt(e.value[0].get(), e.value[0].get(), MPFR_RNDN);
  }, vectors, 2 + 4.5 + 1, 1, "ULP");
  add("Distance", 6, [](Inputs in, Exact& e) {
    Real t;
    mpfr_set_ui(e.value[0].get(), 0, MPFR_RNDN);
    for (int c = 0; c < 4; ++c) {
      mpfr_set_d(t.get(), in[c], MPFR_RNDN);
      mpfr_sub_d(t.get(), t.get(), in[4 + c], MPFR_RNDN);
      mpfr_sqr(t.get(), t.get(), MPFR_RNDN);
      mpfr_add(e.value[0].get(), e.value[0].get(), t.get(), MPFR_RNDN);
    }
    mpfr_sqrt(e.value[0].get(), e.value[0].get(), MPFR_RNDN);
  }, vectors, 2 + 4.5 + 2, 1, "ULP");
  add("Normalize", 7, [](Inputs in, Exact& e) {
    e.count = 4;
    Real length;
    DotExact(length.get(), &in[0], &in[0], 4);
    mpfr_sqrt(length.get(), length.get(), MPFR_RNDN);
    for (int c = 0; c < 4; ++c) {
      mpfr_set_d(e.value[c].get(), in[c], MPFR_RNDN);
      mpfr_div(e.value[c].get(), e.value[c].get(), length.get(), MPFR_RNDN);
      e.scale[c] = 1.0;
    }
  }, vectors, 2 + 4.5 + 1 + 2.5, 1, "ULP of 1 (|result|)");
  add("Cross", 8, [](Inputs in, Exact& e) {
    e.count = 3;
    const double* a = &in[0];
    const double* b = &in[4];
    for (int c = 0; c < 3; ++c) {
      const int i = (c + 1) % 3, j = (c + 2) % 3;
      const double p[2] = {a[i], -b[i]}, q[2] = {b[j], a[j]};
      DotExact(e.value[c].get(), p, q, 2);
      e.scale[c] = DotAbs(p, q, 2);
    }
  }, vectors, 1.5, 1, "ULP of |a_i b_j|+|a_j b_i|");
  // reflect(I, N) = I - 2 dot(N, I) N with unit N.
  auto unit_normal = [](std::mt19937_64& rng, std::span<double> in) {
    for (double& x : in) x = Uniform(rng, -1, 1);
    const double n = std::sqrt(in[4] * in[4] + in[5] * in[5] + in[6] * in[6]);
    for (int c = 4; c < 7; ++c) in[c] /= n;
    const double i = std::sqrt(in[0] * in[0] + in[1] * in[1] + in[2] * in[2]);
    for (int c = 0; c < 3; ++c) in[c] /= i;
    in[8] = Uniform(rng, 0.5, 1.0);
  };
  add("Reflect", 9, [](Inputs in, Exact& e) {
    e.count = 3;
    Real d, t;
    DotExact(d.get(), &in[4], &in[0], 3);
    const double d_abs = DotAbs(&in[4], &in[0], 3);
    for (int c = 0; c < 3; ++c) {
      mpfr_mul_d(t.get(), d.get(), 2 * in[4 + c], MPFR_RNDN);
      mpfr_d_sub(e.value[c].get(), in[c], t.get(), MPFR_RNDN);
      e.scale[c] = std::fabs(in[c]) + 2 * d_abs * std::fabs(in[4 + c]);
    }
  }, unit_normal, 3 + 2, 1, "ULP of |I|+2|N.I||N|");
  // refract(I, N, eta): k = 1 - eta^2 (1 - dot(N, I)^2); eta I - (eta dot(N, I) + sqrt(k)) N.
  add("Refract", 10, [](Inputs in, Exact& e) {
    e.count = 3;
    Real d, k, t, coefficient;
    DotExact(d.get(), &in[4], &in[0], 3);
    mpfr_sqr(k.get(), d.get(), MPFR_RNDN);
    mpfr_ui_sub(k.get(), 1, k.get(), MPFR_RNDN);
    mpfr_mul_d(k.get(), k.get(), in[8] * in[8], MPFR_RNDN);  // eta^2 is exact in double
    mpfr_ui_sub(k.get(), 1, k.get(), MPFR_RNDN);
    const bool total_reflection = mpfr_sgn(k.get()) < 0;
    mpfr_sqrt(k.get(), total_reflection ? d.get() : k.get(), MPFR_RNDN);
    mpfr_mul_d(coefficient.get(), d.get(), in[8], MPFR_RNDN);
    mpfr_add(coefficient.get(), coefficient.get(), k.get(), MPFR_RNDN);
    // sqrt(k) near grazing incidence (k -> 0) amplifies k's rounding (~1 ULP of 1) by
    // 1 / (2 sqrt(k)); that conditioning belongs to the formula, so it joins the scale.
    const double root = mpfr_get_d(k.get(), MPFR_RNDN);
    const double c_abs = std::fabs(in[8] * mpfr_get_d(d.get(), MPFR_RNDN)) + root + 1 / (2 * std::max(root, 1e-300));
    for (int c = 0; c < 3; ++c) {
      if (total_reflection) {
        mpfr_set_ui(e.value[c].get(), 0, MPFR_RNDN);
        continue;
      }
      mpfr_mul_d(t.get(), coefficient.get(), in[4 + c], MPFR_RNDN);
      mpfr_set_d(e.value[c].get(), in[8], MPFR_RNDN);
      mpfr_mul_d(e.value[c].get(), e.value[c].get(), in[c], MPFR_RNDN);
      mpfr_sub(e.value[c].get(), e.value[c].get(), t.get(), MPFR_RNDN);
      e.scale[c] = std::fabs(in[8] * in[c]) + c_abs * std::fabs(in[4 + c]) + 1e-300;
    }
  }, unit_normal, 32, 1, "ULP of |eta I|+|eta d + sqrt k||N|");
  for (int n = 2; n <= 4; ++n) {
    add("Determinant" + std::to_string(n), static_cast<uint32_t>(9 + n), [n](Inputs in, Exact& e) {
      DetExact(e.value[0].get(), in.data(), n, n);
      e.scale[0] = DetAbs(in.data(), n, n);
    }, vectors, n == 2 ? 1.5 : n == 3 ? 6 : 24, 1, "ULP of perm(|M|)");
  }
  // Inverses of diagonally dominant (well-conditioned) matrices, in ULP of the largest entry
  // of the exact inverse.
  for (int n = 2; n <= 4; ++n) {
    add("MatrixInverse" + std::to_string(n), static_cast<uint32_t>(12 + n), [n](Inputs in, Exact& e) {
      e.count = n * n;
      Real det, cofactor;
      DetExact(det.get(), in.data(), n, n);
      double largest = 0;
      for (int c = 0; c < n; ++c) {
        for (int r = 0; r < n; ++r) {
          // inverse(r, c) = (-1)^(r+c) minor(c, r) / det: drop row c and column r.
          double minor[9];
          int k = 0;
          for (int cc = 0; cc < n; ++cc) {
            if (cc == r) continue;
            for (int rr = 0; rr < n; ++rr) {
              if (rr != c) minor[k++] = in[cc * n + rr];
            }
          }
          if (n == 1) mpfr_set_ui(cofactor.get(), 1, MPFR_RNDN);
          else DetExact(cofactor.get(), minor, n - 1, n - 1);
          if ((r + c) & 1) mpfr_neg(cofactor.get(), cofactor.get(), MPFR_RNDN);
          mpfr_div(e.value[c * n + r].get(), cofactor.get(), det.get(), MPFR_RNDN);
          largest = std::max(largest, std::fabs(mpfr_get_d(e.value[c * n + r].get(), MPFR_RNDN)));
        }
      }
      for (int k = 0; k < n * n; ++k) e.scale[k] = largest;
    }, [n](std::mt19937_64& rng, std::span<double> in) {
      for (double& x : in) x = Uniform(rng, -1, 1);
      for (int d = 0; d < n; ++d) in[d * n + d] += (rng() & 1) ? n : -n;
    }, n == 2 ? 8 : n == 3 ? 16 : 64, 1, "ULP of max|inverse|");
  }
}

}  // namespace

double NextUp(const FloatFormat& f, double x) {
  if (std::isnan(x) || x == kInfinity) return x;
  if (x == 0) return ValueOfBits(f, 1);
  const uint64_t bits = BitsOf(f, x);
  return ValueOfBits(f, x > 0 ? bits + 1 : bits - 1);
}
double NextDown(const FloatFormat& f, double x) { return -NextUp(f, -x); }

std::vector<double> SpecialValues(const FloatFormat& f) {
  std::vector<double> magnitudes;
  const double min_normal = std::ldexp(1.0, f.min_exponent);
  const double min_subnormal = std::ldexp(1.0, f.min_exponent - (f.precision - 1));
  const double largest = std::ldexp(2 - std::ldexp(1.0, -(f.precision - 1)), f.max_exponent);
  for (double m : {0.0, min_subnormal, 2 * min_subnormal, min_normal - min_subnormal, min_normal, largest, kInfinity,
                   std::ldexp(1.0, f.max_exponent), 1e-3, 0.1, 0.25, 1.0 / 3, 10.0, 100.0, 1000.0, 1e4}) {
    magnitudes.push_back(m);
  }
  if (f.width >= 32) {
    for (double m : {1e5, 1e10, 1e20, 1e30, 88.72283935546875, 89.0, 103.9, 126.0, 127.0, 128.0, 149.0, 150.0}) magnitudes.push_back(m);
  } else {
    for (double m : {11.09, 11.1, 14.0, 15.0, 16.0, 17.0, 24.0, 25.0}) magnitudes.push_back(m);
  }
  if (f.width == 64) {
    for (double m : {1e100, 1e300, 709.78, 710.0, 745.0, 1022.0, 1024.0, 1074.0}) magnitudes.push_back(m);
  }
  // Integers, halves and multiples of pi/2, each with both neighbours.
  std::vector<double> centres;
  for (double k : {1.0, 2.0, 3.0, 4.0, 5.0, 7.0, 8.0, 16.0, 0.5, 1.5, 2.5, 3.5}) centres.push_back(k);
  centres.push_back(std::ldexp(1.0, f.precision - 1));
  centres.push_back(std::ldexp(1.0, f.precision));
  for (int k = 1; k <= 8; ++k) centres.push_back(k * kPi / 2);
  centres.push_back(100 * kPi);
  for (double c : centres) {
    const double r = RoundToFormat(f, c);
    magnitudes.push_back(r);
    magnitudes.push_back(NextUp(f, r));
    magnitudes.push_back(NextDown(f, r));
  }
  std::vector<double> values;
  for (double m : magnitudes) {
    const double r = RoundToFormat(f, m);
    values.push_back(r);
    values.push_back(-r);
  }
  values.push_back(std::nan(""));
  std::vector<uint64_t> seen;
  std::vector<double> unique;
  for (double v : values) {
    const uint64_t bits = BitsOf(f, v);
    if (std::find(seen.begin(), seen.end(), bits) != seen.end()) continue;
    seen.push_back(bits);
    unique.push_back(v);
  }
  return unique;
}

std::string ShaderName(Family family, const FloatFormat& format) {
  const char* base = "unary";
  switch (family) {
    case Family::kUnary: base = "unary"; break;
    case Family::kBinary: base = "binary"; break;
    case Family::kTernary: base = "ternary"; break;
    case Family::kGeometry: base = "geometry"; break;
  }
  return std::string(base) + "_f" + std::to_string(format.width) + ".comp";
}

std::vector<FloatOperation> FloatOperations() {
  std::vector<FloatOperation> ops;
  for (const FloatFormat* f : {&kHalf, &kSingle, &kDouble}) {
    AddUnaryOperations(ops, *f);
    AddBinaryOperations(ops, *f);
    AddTernaryOperations(ops, *f);
    AddGeometryOperations(ops, *f);
  }
  return ops;
}

}  // namespace vksim::accuracy
