// The GLSL.std.450 extended instructions that apply to compute (all but the three
// Interpolate* instructions, which need fragment shaders).
//
// Precision: fp16 and fp32 functions are evaluated in double precision with the C library's
// double functions (within 1 ULP of the exact result in double) and then rounded once, which
// makes them correctly rounded or within a hair of it; fp64 uses the double functions
// directly. Results never depend on the host's floating-point environment: rounding-mode
// sensitive steps (RoundEven) are computed exactly.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp11>

#include "simt/scalar_semantics.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/type_dispatch.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

// The evaluation type: double for every float width (see the file comment).
template <typename T>
using Eval = double;

// ---- Componentwise float functions: F::Apply(double...) -> double ----
#define VKSIM_GLSL_FLOAT_UNARY(X)                                     \
  X(Round, std::round(a))                                             \
  X(RoundEven, simt::RoundEven(a))                                     \
  X(Trunc, std::trunc(a))                                             \
  X(FAbs, std::fabs(a))                                               \
  X(FSign, a > 0 ? 1.0 : (a < 0 ? -1.0 : a))                          \
  X(Floor, std::floor(a))                                             \
  X(Ceil, std::ceil(a))                                               \
  X(Radians, a * 0.017453292519943295769)                             \
  X(Degrees, a * 57.295779513082320877)                               \
  X(Sin, std::sin(a))                                                 \
  X(Cos, std::cos(a))                                                 \
  X(Tan, std::tan(a))                                                 \
  X(Asin, std::asin(a))                                               \
  X(Acos, std::acos(a))                                               \
  X(Atan, std::atan(a))                                               \
  X(Sinh, std::sinh(a))                                               \
  X(Cosh, std::cosh(a))                                               \
  X(Tanh, std::tanh(a))                                               \
  X(Asinh, std::asinh(a))                                             \
  X(Acosh, std::acosh(a))                                             \
  X(Atanh, std::atanh(a))                                             \
  X(Exp, std::exp(a))                                                 \
  X(Log, std::log(a))                                                 \
  X(Exp2, std::exp2(a))                                               \
  X(Log2, std::log2(a))                                               \
  X(Sqrt, std::sqrt(a))

#define VKSIM_GLSL_FLOAT_BINARY(X)                                    \
  X(Atan2, std::atan2(a, b))                                          \
  X(Pow, std::pow(a, b))                                              \
  X(FMin, simt::FMin(a, b))                                           \
  X(FMax, simt::FMax(a, b))                                           \
  X(NMin, simt::FMin(a, b))                                           \
  X(NMax, simt::FMax(a, b))                                           \
  X(Step, b < a ? 0.0 : 1.0)

#define VKSIM_GLSL_FLOAT_TERNARY(X)                                   \
  X(FClamp, simt::FClamp(a, b, c))                                    \
  X(NClamp, simt::FClamp(a, b, c))                                    \
  X(SmoothStep, SmoothStepOf(a, b, c))

inline double SmoothStepOf(double e0, double e1, double x) {
  const double t = simt::FClamp((x - e0) / (e1 - e0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

#define VKSIM_DEFINE_F1(name, expr) \
  struct name##Fn { static double Apply(double a) { return expr; } };
#define VKSIM_DEFINE_F2(name, expr) \
  struct name##Fn { static double Apply(double a, double b) { return expr; } };
#define VKSIM_DEFINE_F3(name, expr) \
  struct name##Fn { static double Apply(double a, double b, double c) { return expr; } };
VKSIM_GLSL_FLOAT_UNARY(VKSIM_DEFINE_F1)
VKSIM_GLSL_FLOAT_BINARY(VKSIM_DEFINE_F2)
VKSIM_GLSL_FLOAT_TERNARY(VKSIM_DEFINE_F3)

// FMix, with fp32 operands, must round like the shader would if written out: the expression
// is evaluated in T so that mix(x, y, 0) == x and mix(x, y, 1) == y exactly.
template <typename T, typename F>
bool Float1(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) { return static_cast<T>(F::Apply(static_cast<double>(a))); });
  return true;
}
// Fast mode: fp32 functions in single precision (the C library's float functions, within a few
// ULP, inside the Vulkan bounds), skipping the conversions to and from double.
#define VKSIM_GLSL_FAST_FLOAT_UNARY(X) \
  X(Sin, std::sin) X(Cos, std::cos) X(Tan, std::tan) X(Asin, std::asin) X(Acos, std::acos) \
  X(Atan, std::atan) X(Sinh, std::sinh) X(Cosh, std::cosh) X(Tanh, std::tanh) X(Asinh, std::asinh) \
  X(Acosh, std::acosh) X(Atanh, std::atanh) X(Exp, std::exp) X(Log, std::log) X(Exp2, std::exp2) \
  X(Log2, std::log2)
#define VKSIM_DEFINE_FAST(name, fn) \
  bool Fast##name(const Instr& in, Warp& w) { ApplyUnary<float, float>(w, in, [](float a) { return fn(a); }); return true; }
VKSIM_GLSL_FAST_FLOAT_UNARY(VKSIM_DEFINE_FAST)
#undef VKSIM_DEFINE_FAST
bool FastPow(const Instr& in, Warp& w) {
  ApplyBinary<float, float, float>(w, in, [](float a, float b) { return std::pow(a, b); });
  return true;
}
bool FastAtan2(const Instr& in, Warp& w) {
  ApplyBinary<float, float, float>(w, in, [](float a, float b) { return std::atan2(a, b); });
  return true;
}

template <typename T, typename F>
bool Float2(const Instr& in, Warp& w) {
  ApplyBinary<T, T, T>(w, in, [](T a, T b) { return static_cast<T>(F::Apply(static_cast<double>(a), static_cast<double>(b))); });
  return true;
}
template <typename T, typename F>
bool Float3(const Instr& in, Warp& w) {
  ApplyTernary<T, T, T, T>(w, in, [](T a, T b, T c) {
    return static_cast<T>(F::Apply(static_cast<double>(a), static_cast<double>(b), static_cast<double>(c)));
  });
  return true;
}
// Fract is x - floor(x) (GLSL.std.450), and Vulkan gives it exactly the precision of that
// formula: floor is exact and the subtraction is correctly rounded, so the result is the
// difference rounded once to T. For tiny negative x that rounds up to exactly 1.0 (fract(-1e-30)
// is 1.0 in fp32), as the formula does on any conforming device; fract(inf) is inf - inf, NaN.
// Half and float subtract in double and round to T: double has more than 2p + 2 bits, so the
// double rounding of a sum is still correctly rounded (Figueroa, "When is double rounding
// innocuous?", 1995).
template <typename T>
bool FractOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) {
    const double x = static_cast<double>(a);
    return static_cast<T>(x - std::floor(x));
  });
  return true;
}
template <typename T>
bool FMixOp(const Instr& in, Warp& w) {
  ApplyTernary<T, T, T, T>(w, in, [](T x, T y, T a) { return static_cast<T>(x * static_cast<T>(T(1) - a) + static_cast<T>(y * a)); });
  return true;
}
// Fma must round once: a double fma rounded to float rounds twice (wrong in the last bit
// for some inputs), so each width uses the fused operation of its own precision. Halves are
// safe through double: 2 * 11 + 2 bits fit in double's 53.
template <typename T>
bool FmaOp(const Instr& in, Warp& w) {
  ApplyTernary<T, T, T, T>(w, in, [](T a, T b, T c) {
    if constexpr (std::is_same_v<T, float>) return std::fmaf(a, b, c);
    else if constexpr (std::is_same_v<T, double>) return std::fma(a, b, c);
    else return static_cast<T>(std::fma(static_cast<double>(a), static_cast<double>(b), static_cast<double>(c)));
  });
  return true;
}
// 1/sqrt(x): for fp64 the quotient of two double roundings can be 1.4 ULP off, so it is
// computed in long double (64-bit significand) and rounded once more, within 1 ULP.
template <typename T>
bool InverseSqrtOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) {
    if constexpr (std::is_same_v<T, double>) return static_cast<double>(1.0L / std::sqrt(static_cast<long double>(a)));
    else return static_cast<T>(1.0 / std::sqrt(static_cast<double>(a)));
  });
  return true;
}
// Ldexp's exponent may be an integer of any width (E); its bits are read as a signed number, as
// for GLSL's int exponents (past the type's exponent range the result is undefined anyway, so
// the declared signedness changes nothing defined). Exponents beyond any float's range are
// clamped before the C library sees them, which keeps 64-bit exponents exact: x * 2^e rounds
// to 0 or infinity there either way. Double evaluation rounds once for half and float: x * 2^e
// is exact in double until it leaves T's range, and the conversion to T then rounds it.
template <typename T, typename E>
bool LdexpOp(const Instr& in, Warp& w) {
  ApplyBinary<T, T, E>(w, in, [](T x, E e) {
    const auto exponent = static_cast<int64_t>(static_cast<std::make_signed_t<E>>(e));
    const int clamped = static_cast<int>(std::clamp<int64_t>(exponent, -4096, 4096));
    return static_cast<T>(std::ldexp(static_cast<double>(x), clamped));
  });
  return true;
}
template <typename E>
struct LdexpWith {
  template <typename T>
  struct Of {
    static constexpr Handler value = LdexpOp<T, E>;
  };
};
Handler PickLdexp(uint32_t float_width, uint32_t exponent_width) {
  switch (exponent_width) {
    case 8: return ByFloatWidth<LdexpWith<int8_t>::Of>(float_width);
    case 16: return ByFloatWidth<LdexpWith<int16_t>::Of>(float_width);
    case 32: return ByFloatWidth<LdexpWith<int32_t>::Of>(float_width);
    case 64: return ByFloatWidth<LdexpWith<int64_t>::Of>(float_width);
    default: return nullptr;
  }
}

// ---- Integer functions ----
template <typename T>
bool SAbsOp(const Instr& in, Warp& w) {
  using U = std::make_unsigned_t<T>;
  ApplyUnary<T, T>(w, in, [](T a) { return a < 0 ? static_cast<T>(U{0} - static_cast<U>(a)) : a; });
  return true;
}
template <typename T>
bool SSignOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) { return static_cast<T>(a > 0 ? 1 : (a < 0 ? -1 : 0)); });
  return true;
}
template <typename T, int kKind>  // 0 min, 1 max
bool IMinMax(const Instr& in, Warp& w) {
  ApplyBinary<T, T, T>(w, in, [](T a, T b) { return kKind == 0 ? simt::IMin(a, b) : simt::IMax(a, b); });
  return true;
}
template <typename T>
bool IClamp(const Instr& in, Warp& w) {
  ApplyTernary<T, T, T, T>(w, in, [](T x, T lo, T hi) { return simt::IClamp(x, lo, hi); });
  return true;
}
template <typename T>
bool FindILsbOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) { return simt::FindLsb(a); });
  return true;
}
template <typename T>
bool FindUMsbOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) { return simt::FindUMsb(a); });
  return true;
}
template <typename T>
bool FindSMsbOp(const Instr& in, Warp& w) {
  ApplyUnary<T, T>(w, in, [](T a) { return simt::FindSMsb(a); });
  return true;
}

// ---- Geometric functions over vectors of n components ----
template <typename T>
bool LengthOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    double s = 0;
    for (uint32_t c = 0; c < in.n; ++c) s += static_cast<double>(a[c * width + l]) * static_cast<double>(a[c * width + l]);
    r[l] = static_cast<T>(std::sqrt(s));
  });
  return true;
}
template <typename T>
bool DistanceOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    double s = 0;
    for (uint32_t c = 0; c < in.n; ++c) {
      const double d = static_cast<double>(a[c * width + l]) - static_cast<double>(b[c * width + l]);
      s += d * d;
    }
    r[l] = static_cast<T>(std::sqrt(s));
  });
  return true;
}
template <typename T>
bool NormalizeOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    double s = 0;
    for (uint32_t c = 0; c < in.n; ++c) s += static_cast<double>(a[c * width + l]) * static_cast<double>(a[c * width + l]);
    const double inv = 1.0 / std::sqrt(s);
    for (uint32_t c = 0; c < in.n; ++c) r[c * width + l] = static_cast<T>(static_cast<double>(a[c * width + l]) * inv);
  });
  return true;
}
template <typename T>
bool CrossOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const T* b = w.Reg<T>(in.b);
  const uint32_t W = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const double ax = static_cast<double>(a[l]), ay = static_cast<double>(a[W + l]), az = static_cast<double>(a[2 * W + l]);
    const double bx = static_cast<double>(b[l]), by = static_cast<double>(b[W + l]), bz = static_cast<double>(b[2 * W + l]);
    r[l] = static_cast<T>(ay * bz - by * az);
    r[W + l] = static_cast<T>(az * bx - bz * ax);
    r[2 * W + l] = static_cast<T>(ax * by - bx * ay);
  });
  return true;
}
inline double DotLane(const auto* a, const auto* b, uint32_t n, uint32_t width, uint32_t l) {
  double s = 0;
  for (uint32_t c = 0; c < n; ++c) s += static_cast<double>(a[c * width + l]) * static_cast<double>(b[c * width + l]);
  return s;
}
template <typename T>
bool FaceForwardOp(const Instr& in, Warp& w) {  // (N, I, Nref)
  T* r = w.Reg<T>(in.r);
  const T* n = w.Reg<T>(in.a);
  const T* i = w.Reg<T>(in.b);
  const T* nref = w.Reg<T>(in.c);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const bool keep = DotLane(nref, i, in.n, width, l) < 0;
    for (uint32_t c = 0; c < in.n; ++c) r[c * width + l] = keep ? n[c * width + l] : static_cast<T>(-n[c * width + l]);
  });
  return true;
}
template <typename T>
bool ReflectOp(const Instr& in, Warp& w) {  // (I, N): I - 2 dot(N, I) N
  T* r = w.Reg<T>(in.r);
  const T* i = w.Reg<T>(in.a);
  const T* n = w.Reg<T>(in.b);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const double d = DotLane(n, i, in.n, width, l);
    for (uint32_t c = 0; c < in.n; ++c) {
      r[c * width + l] = static_cast<T>(static_cast<double>(i[c * width + l]) - 2.0 * d * static_cast<double>(n[c * width + l]));
    }
  });
  return true;
}
template <typename T>
bool RefractOp(const Instr& in, Warp& w) {  // (I, N, eta scalar)
  T* r = w.Reg<T>(in.r);
  const T* i = w.Reg<T>(in.a);
  const T* n = w.Reg<T>(in.b);
  const T* eta = w.Reg<T>(in.c);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const double d = DotLane(n, i, in.n, width, l), e = static_cast<double>(eta[l]);
    const double k = 1.0 - e * e * (1.0 - d * d);
    for (uint32_t c = 0; c < in.n; ++c) {
      r[c * width + l] = k < 0 ? T(0)
                               : static_cast<T>(e * static_cast<double>(i[c * width + l]) -
                                                (e * d + std::sqrt(k)) * static_cast<double>(n[c * width + l]));
    }
  });
  return true;
}

// ---- Matrices (square, n x n, column-major registers) ----
double Det(const double* m, uint32_t n) {  // m[col * n + row]
  if (n == 1) return m[0];
  if (n == 2) return m[0] * m[3] - m[2] * m[1];
  double sum = 0;
  double minor[9];
  for (uint32_t c = 0; c < n; ++c) {
    uint32_t k = 0;
    for (uint32_t cc = 0; cc < n; ++cc) {
      if (cc == c) continue;
      for (uint32_t rr = 1; rr < n; ++rr) minor[k++] = m[cc * n + rr];
    }
    sum += ((c & 1) ? -1.0 : 1.0) * m[c * n] * Det(minor, n - 1);
  }
  return sum;
}
template <typename T>
bool DeterminantOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width, n = in.n;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    double m[16];
    for (uint32_t k = 0; k < n * n; ++k) m[k] = static_cast<double>(a[k * width + l]);
    r[l] = static_cast<T>(Det(m, n));
  });
  return true;
}
template <typename T>
bool InverseOp(const Instr& in, Warp& w) {
  T* r = w.Reg<T>(in.r);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width, n = in.n;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    double m[16], minor[9];
    for (uint32_t k = 0; k < n * n; ++k) m[k] = static_cast<double>(a[k * width + l]);
    const double det = Det(m, n);
    for (uint32_t c = 0; c < n; ++c) {
      for (uint32_t row = 0; row < n; ++row) {
        // inverse[c][row] = cofactor(row, c) / det (adjugate is the transposed cofactor matrix)
        uint32_t k = 0;
        for (uint32_t cc = 0; cc < n; ++cc) {
          if (cc == row) continue;
          for (uint32_t rr = 0; rr < n; ++rr) {
            if (rr == c) continue;
            minor[k++] = m[cc * n + rr];
          }
        }
        const double cof = (((row + c) & 1) ? -1.0 : 1.0) * (n == 1 ? 1.0 : Det(minor, n - 1));
        r[(c * n + row) * width + l] = static_cast<T>(cof / det);
      }
    }
  });
  return true;
}

// ---- Modf / Frexp: a result and a second output (pointer store or struct member) ----
// r: fraction (n comps); b: whole-number/exponent destination register; both written here.
template <typename T>
bool ModfOp(const Instr& in, Warp& w) {
  T* frac = w.Reg<T>(in.r);
  T* whole = w.Reg<T>(in.b);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t c = 0; c < in.n; ++c) {
      double ip = 0;
      const double f = std::modf(static_cast<double>(a[c * width + l]), &ip);
      frac[c * width + l] = static_cast<T>(f);
      whole[c * width + l] = static_cast<T>(ip);
    }
  });
  return true;
}
// E: the exponent's integer type, of any width (the exponent wraps into it, as a conversion).
template <typename T, typename E>
bool FrexpOp(const Instr& in, Warp& w) {
  T* mant = w.Reg<T>(in.r);
  E* exp = w.Reg<E>(in.b);
  const T* a = w.Reg<T>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (uint32_t c = 0; c < in.n; ++c) {
      int e = 0;
      const double x = static_cast<double>(a[c * width + l]);
      const double m = std::isfinite(x) ? std::frexp(x, &e) : x;
      mant[c * width + l] = static_cast<T>(m);
      exp[c * width + l] = static_cast<E>(std::isfinite(x) ? e : 0);
    }
  });
  return true;
}
template <typename E>
struct FrexpWith {
  template <typename T>
  struct Of {
    static constexpr Handler value = FrexpOp<T, E>;
  };
};
Handler PickFrexp(uint32_t float_width, uint32_t exponent_width) {
  switch (exponent_width) {
    case 8: return ByFloatWidth<FrexpWith<int8_t>::Of>(float_width);
    case 16: return ByFloatWidth<FrexpWith<int16_t>::Of>(float_width);
    case 32: return ByFloatWidth<FrexpWith<int32_t>::Of>(float_width);
    case 64: return ByFloatWidth<FrexpWith<int64_t>::Of>(float_width);
    default: return nullptr;
  }
}

// ---- Packing ----
inline uint32_t PackComponents(const float* v, int count, int bits, bool snorm) {
  uint32_t out = 0;
  const double scale = snorm ? (1 << (bits - 1)) - 1 : (1 << bits) - 1;
  for (int i = 0; i < count; ++i) {
    const double x = snorm ? simt::FClamp<double>(v[i], -1.0, 1.0) : simt::FClamp<double>(v[i], 0.0, 1.0);
    const auto q = static_cast<int32_t>(simt::RoundEven(x * scale));
    out |= (static_cast<uint32_t>(q) & ((1u << bits) - 1)) << (i * bits);
  }
  return out;
}
template <int kCount, int kBits, bool kSnorm>
bool PackOp(const Instr& in, Warp& w) {  // r: uint, a: vecN float
  uint32_t* r = w.Reg<uint32_t>(in.r);
  const float* a = w.Reg<float>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    float v[4];
    for (int i = 0; i < kCount; ++i) v[i] = a[i * width + l];
    r[l] = PackComponents(v, kCount, kBits, kSnorm);
  });
  return true;
}
template <int kCount, int kBits, bool kSnorm>
bool UnpackOp(const Instr& in, Warp& w) {  // r: vecN float, a: uint
  float* r = w.Reg<float>(in.r);
  const uint32_t* a = w.Reg<uint32_t>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    for (int i = 0; i < kCount; ++i) {
      const uint32_t raw = (a[l] >> (i * kBits)) & ((1u << kBits) - 1);
      float f;
      if (kSnorm) {
        const int32_t s = static_cast<int32_t>(raw << (32 - kBits)) >> (32 - kBits);
        f = std::max(-1.0f, static_cast<float>(s) / static_cast<float>((1 << (kBits - 1)) - 1));
      } else {
        f = static_cast<float>(raw) / static_cast<float>((1u << kBits) - 1);
      }
      r[i * width + l] = f;
    }
  });
  return true;
}
bool PackHalf2x16Op(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  const float* a = w.Reg<float>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const _Float16 x = static_cast<_Float16>(a[l]), y = static_cast<_Float16>(a[width + l]);
    uint16_t hx, hy;
    std::memcpy(&hx, &x, 2);
    std::memcpy(&hy, &y, 2);
    r[l] = hx | (uint32_t{hy} << 16);
  });
  return true;
}
bool UnpackHalf2x16Op(const Instr& in, Warp& w) {
  float* r = w.Reg<float>(in.r);
  const uint32_t* a = w.Reg<uint32_t>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const uint16_t hx = static_cast<uint16_t>(a[l]), hy = static_cast<uint16_t>(a[l] >> 16);
    _Float16 x, y;
    std::memcpy(&x, &hx, 2);
    std::memcpy(&y, &hy, 2);
    r[l] = static_cast<float>(x);
    r[width + l] = static_cast<float>(y);
  });
  return true;
}
bool PackDouble2x32Op(const Instr& in, Warp& w) {  // uvec2 -> double: same bits
  double* r = w.Reg<double>(in.r);
  const uint32_t* a = w.Reg<uint32_t>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const uint64_t bits = a[l] | (uint64_t{a[width + l]} << 32);
    std::memcpy(&r[l], &bits, 8);
  });
  return true;
}
bool UnpackDouble2x32Op(const Instr& in, Warp& w) {
  uint32_t* r = w.Reg<uint32_t>(in.r);
  const double* a = w.Reg<double>(in.a);
  const uint32_t width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    uint64_t bits;
    std::memcpy(&bits, &a[l], 8);
    r[l] = static_cast<uint32_t>(bits);
    r[width + l] = static_cast<uint32_t>(bits >> 32);
  });
  return true;
}

#define VKSIM_HANDLER_OF(name, fn) \
  template <typename T> struct name { static constexpr Handler value = fn; };
VKSIM_HANDLER_OF(FractOf, FractOp<T>)
VKSIM_HANDLER_OF(FMixOf, FMixOp<T>)
VKSIM_HANDLER_OF(FmaOf, FmaOp<T>)
VKSIM_HANDLER_OF(InverseSqrtOf, InverseSqrtOp<T>)
VKSIM_HANDLER_OF(SAbsOf, SAbsOp<T>)
VKSIM_HANDLER_OF(SSignOf, SSignOp<T>)
VKSIM_HANDLER_OF(MinOf, (IMinMax<T, 0>))
VKSIM_HANDLER_OF(MaxOf, (IMinMax<T, 1>))
VKSIM_HANDLER_OF(ClampOf, IClamp<T>)
VKSIM_HANDLER_OF(FindILsbOf, FindILsbOp<T>)
VKSIM_HANDLER_OF(FindUMsbOf, FindUMsbOp<std::make_signed_t<T>>)
VKSIM_HANDLER_OF(FindSMsbOf, FindSMsbOp<T>)
VKSIM_HANDLER_OF(LengthOf, LengthOp<T>)
VKSIM_HANDLER_OF(DistanceOf, DistanceOp<T>)
VKSIM_HANDLER_OF(NormalizeOf, NormalizeOp<T>)
VKSIM_HANDLER_OF(CrossOf, CrossOp<T>)
VKSIM_HANDLER_OF(FaceForwardOf, FaceForwardOp<T>)
VKSIM_HANDLER_OF(ReflectOf, ReflectOp<T>)
VKSIM_HANDLER_OF(RefractOf, RefractOp<T>)
VKSIM_HANDLER_OF(DeterminantOf, DeterminantOp<T>)
VKSIM_HANDLER_OF(InverseOf, InverseOp<T>)
VKSIM_HANDLER_OF(ModfOf, ModfOp<T>)
#define VKSIM_FN_HANDLERS(name, expr)                                                        \
  template <typename T> struct name##Of1 { static constexpr Handler value = Float1<T, name##Fn>; };
VKSIM_GLSL_FLOAT_UNARY(VKSIM_FN_HANDLERS)
#undef VKSIM_FN_HANDLERS
#define VKSIM_FN_HANDLERS(name, expr)                                                        \
  template <typename T> struct name##Of2 { static constexpr Handler value = Float2<T, name##Fn>; };
VKSIM_GLSL_FLOAT_BINARY(VKSIM_FN_HANDLERS)
#undef VKSIM_FN_HANDLERS
#define VKSIM_FN_HANDLERS(name, expr)                                                        \
  template <typename T> struct name##Of3 { static constexpr Handler value = Float3<T, name##Fn>; };
VKSIM_GLSL_FLOAT_TERNARY(VKSIM_FN_HANDLERS)
#undef VKSIM_FN_HANDLERS

}  // namespace

bool SelectGlsl450(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = false;
  if (static_cast<spv::Op>(inst.opcode()) != spv::Op::OpExtInst) return true;
  auto set = b.module().ext_inst_sets.find(inst.word(3));
  if (set == b.module().ext_inst_sets.end() || set->second != "GLSL.std.450") {
    return b.Fail(inst, "vksim does not support the extended instruction set '" +
                            (set == b.module().ext_inst_sets.end() ? std::string("?") : set->second) + "'");
  }
  handled = true;
  const TypeTable& types = b.types();
  const uint32_t result_type = inst.word(1);
  const uint32_t opcode = inst.word(4);
  const Type& scalar = types.Scalar(result_type);
  const uint32_t width = scalar.width;
  const uint32_t n = types.Components(result_type);
  auto emit = [&](Handler h, uint32_t count) -> Instr* {
    if (h == nullptr) {
      b.Fail(inst, std::string("vksim does not support GLSL.std.450 ") + grammar::GlslStd450Name(opcode) +
                       " for " + types.Describe(result_type));
      return nullptr;
    }
    Instr& in = b.Emit(h, inst);
    in.r = b.Reg(inst.word(2));
    if (inst.in.count > 5) in.a = b.Reg(inst.word(5));
    if (inst.in.count > 6) in.b = b.Reg(inst.word(6));
    if (inst.in.count > 7) in.c = b.Reg(inst.word(7));
    in.n = count;
    return &in;
  };
  auto operand_components = [&](uint32_t i) { return types.Components(b.ValueType(inst.word(i))); };
  if (b.program().precision == simt::Precision::kFast && width == 32) {
    switch (opcode) {
#define VKSIM_FAST_CASE(name, fn) case GLSLstd450##name: return emit(Fast##name, n) != nullptr;
      VKSIM_GLSL_FAST_FLOAT_UNARY(VKSIM_FAST_CASE)
#undef VKSIM_FAST_CASE
      case GLSLstd450Pow: return emit(FastPow, n) != nullptr;
      case GLSLstd450Atan2: return emit(FastAtan2, n) != nullptr;
      default: break;
    }
  }
  switch (opcode) {
#define VKSIM_CASE1(name, expr) case GLSLstd450##name: return emit(ByFloatWidth<name##Of1>(width), n) != nullptr;
    VKSIM_GLSL_FLOAT_UNARY(VKSIM_CASE1)
#undef VKSIM_CASE1
#define VKSIM_CASE2(name, expr) case GLSLstd450##name: return emit(ByFloatWidth<name##Of2>(width), n) != nullptr;
    VKSIM_GLSL_FLOAT_BINARY(VKSIM_CASE2)
#undef VKSIM_CASE2
    case GLSLstd450FClamp: return emit(ByFloatWidth<FClampOf3>(width), n) != nullptr;
    case GLSLstd450NClamp: return emit(ByFloatWidth<NClampOf3>(width), n) != nullptr;
    case GLSLstd450SmoothStep: return emit(ByFloatWidth<SmoothStepOf3>(width), n) != nullptr;
    case GLSLstd450Fma: return emit(ByFloatWidth<FmaOf>(width), n) != nullptr;
    case GLSLstd450InverseSqrt: return emit(ByFloatWidth<InverseSqrtOf>(width), n) != nullptr;
    case GLSLstd450FMix: return emit(ByFloatWidth<FMixOf>(width), n) != nullptr;
    case GLSLstd450Fract: return emit(ByFloatWidth<FractOf>(width), n) != nullptr;
    case GLSLstd450Ldexp: return emit(PickLdexp(width, types.Scalar(b.ValueType(inst.word(6))).width), n) != nullptr;
    case GLSLstd450SAbs: return emit(BySintWidth<SAbsOf>(width), n) != nullptr;
    case GLSLstd450SSign: return emit(BySintWidth<SSignOf>(width), n) != nullptr;
    case GLSLstd450UMin: return emit(ByUintWidth<MinOf>(width), n) != nullptr;
    case GLSLstd450SMin: return emit(BySintWidth<MinOf>(width), n) != nullptr;
    case GLSLstd450UMax: return emit(ByUintWidth<MaxOf>(width), n) != nullptr;
    case GLSLstd450SMax: return emit(BySintWidth<MaxOf>(width), n) != nullptr;
    case GLSLstd450UClamp: return emit(ByUintWidth<ClampOf>(width), n) != nullptr;
    case GLSLstd450SClamp: return emit(BySintWidth<ClampOf>(width), n) != nullptr;
    case GLSLstd450FindILsb: return emit(BySintWidth<FindILsbOf>(width), n) != nullptr;
    case GLSLstd450FindUMsb: return emit(ByUintWidth<FindUMsbOf>(width), n) != nullptr;
    case GLSLstd450FindSMsb: return emit(BySintWidth<FindSMsbOf>(width), n) != nullptr;
    case GLSLstd450Length: return emit(ByFloatWidth<LengthOf>(width), operand_components(5)) != nullptr;
    case GLSLstd450Distance: return emit(ByFloatWidth<DistanceOf>(width), operand_components(5)) != nullptr;
    case GLSLstd450Normalize: return emit(ByFloatWidth<NormalizeOf>(width), n) != nullptr;
    case GLSLstd450Cross: return emit(ByFloatWidth<CrossOf>(width), 3) != nullptr;
    case GLSLstd450FaceForward: return emit(ByFloatWidth<FaceForwardOf>(width), n) != nullptr;
    case GLSLstd450Reflect: return emit(ByFloatWidth<ReflectOf>(width), n) != nullptr;
    case GLSLstd450Refract: return emit(ByFloatWidth<RefractOf>(width), n) != nullptr;
    case GLSLstd450Determinant:
      return emit(ByFloatWidth<DeterminantOf>(width), types.Get(b.ValueType(inst.word(5))).count) != nullptr;
    case GLSLstd450MatrixInverse: return emit(ByFloatWidth<InverseOf>(width), types.Get(result_type).count) != nullptr;
    case GLSLstd450Modf:
    case GLSLstd450Frexp: {
      // The second result goes through a pointer: compute it into a temporary, then store.
      const uint32_t ptr_id = inst.word(6);
      const PointerInfo* p = b.Pointer(ptr_id);
      if (p == nullptr) return b.Fail(inst, "output pointer cannot be traced to a variable");
      const uint32_t temp = b.AllocateRegister(p->pointee);
      Instr* in = emit(opcode == GLSLstd450Modf ? ByFloatWidth<ModfOf>(width)
                                                : PickFrexp(width, types.Scalar(p->pointee).width), n);
      if (in == nullptr) return false;
      in->b = temp;
      return EmitStoreThrough(b, inst, ptr_id, temp);
    }
    case GLSLstd450ModfStruct:
    case GLSLstd450FrexpStruct: {
      const Type& st = types.Get(result_type);
      const Type& first = types.Get(st.members[0]);
      const uint32_t w = types.Scalar(st.members[0]).width;
      Instr* in = emit(opcode == GLSLstd450ModfStruct ? ByFloatWidth<ModfOf>(w)
                                                      : PickFrexp(w, types.Scalar(st.members[1]).width),
                       types.Components(st.members[0]));
      if (in == nullptr) return false;
      in->b = in->r + first.regs.lane_bytes() * b.width();
      return true;
    }
    case GLSLstd450PackSnorm4x8: return emit(PackOp<4, 8, true>, 1) != nullptr;
    case GLSLstd450PackUnorm4x8: return emit(PackOp<4, 8, false>, 1) != nullptr;
    case GLSLstd450PackSnorm2x16: return emit(PackOp<2, 16, true>, 1) != nullptr;
    case GLSLstd450PackUnorm2x16: return emit(PackOp<2, 16, false>, 1) != nullptr;
    case GLSLstd450UnpackSnorm4x8: return emit(UnpackOp<4, 8, true>, 1) != nullptr;
    case GLSLstd450UnpackUnorm4x8: return emit(UnpackOp<4, 8, false>, 1) != nullptr;
    case GLSLstd450UnpackSnorm2x16: return emit(UnpackOp<2, 16, true>, 1) != nullptr;
    case GLSLstd450UnpackUnorm2x16: return emit(UnpackOp<2, 16, false>, 1) != nullptr;
    case GLSLstd450PackHalf2x16: return emit(PackHalf2x16Op, 1) != nullptr;
    case GLSLstd450UnpackHalf2x16: return emit(UnpackHalf2x16Op, 1) != nullptr;
    case GLSLstd450PackDouble2x32: return emit(PackDouble2x32Op, 1) != nullptr;
    case GLSLstd450UnpackDouble2x32: return emit(UnpackDouble2x32Op, 1) != nullptr;
    default:
      // Reached by the instructions vksim has not implemented in any stage (InterpolateAtCentroid,
      // InterpolateAtSample, InterpolateAtOffset: per-sample interpolation of fragment inputs).
      return b.Fail(inst, std::string("vksim does not support GLSL.std.450 ") + grammar::GlslStd450Name(opcode) +
                              " yet (in any shader stage)");
  }
}

}  // namespace vksim::spirv_exec
