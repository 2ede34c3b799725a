"""Generates the float families: float_arith (+ - * / and negation for half, float, double)
and std450_float (the GLSL.std.450 float library at every width GLSL allows).

Expected values come from Python's math module in double precision, rounded once to the
result type. Tolerances follow the Vulkan spec's "Precision and Operation of SPIR-V
Instructions" table: + - * and the rounding/selection functions are exact; division 2.5 ULP;
exp/exp2 3+2|x| ULP; log/log2 3 ULP or 2^-21 absolute in [0.5, 2]; sin/cos 2^-11 absolute in
[-pi, pi]; inversesqrt 2 ULP; sqrt inherits 1/inversesqrt; the rest inherit from their
defining formula, for which a tolerance a conforming driver can meet is chosen per function.
Inputs avoid denormals (flush-to-zero is allowed) and the cases where GLSL leaves results
undefined (round() of exact halves, NaN in min/max/clamp, pow of negatives).
"""

import math
import os
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (clean_family, elementwise_case, kernel_case, pad_to, random_floats, round_to, f32)

GEN = os.path.basename(__file__)
N = 128
MIN_NORMAL = {"half": 2.0 ** -14, "float": 2.0 ** -126, "double": 2.0 ** -1022}
MANTISSA = {"half": 10, "float": 23, "double": 52}


def rnd(t, x):
    return round_to(t, x)


def round_exact(t, q):
    """Correctly round an exact Fraction to the type (no double rounding)."""
    d = float(q)
    if t == "double" or q == 0:
        return d
    r = rnd(t, d)
    if r == 0 or math.isinf(r):
        return r
    e = math.frexp(r)[1] - 1
    ulp = 2.0 ** (e - MANTISSA[t])
    best = None
    for cand in (r - ulp, r, r + ulp):
        err = abs(Fraction(cand) - q)
        if best is None or err < best[0] or (err == best[0] and _even(t, cand)):
            best = (err, cand)
    return best[1]


def _even(t, x):
    m, e = math.frexp(abs(x))
    return int(m * 2 ** (MANTISSA[t] + 1)) % 2 == 0


def is_denormal(t, x):
    return x != 0 and not math.isinf(x) and not math.isnan(x) and abs(x) < MIN_NORMAL[t]


def rand(t, seed, lo, hi, count=N):
    return [rnd(t, v) for v in random_floats(count, seed, lo, hi, t)]


def fix_denormals(t, a, b, fn):
    """Replace operands whose result would be denormal (its handling is implementation-defined)."""
    for i in range(len(a)):
        try:
            r = fn(a[i], b[i])
        except (ZeroDivisionError, OverflowError, ValueError):
            continue
        if is_denormal(t, rnd(t, r)):
            a[i] = rnd(t, 1.5)


def float_arith():
    fam = "float_arith"
    clean_family(fam, GEN)
    for seed, t in enumerate(("half", "float", "double")):
        hi = 60.0 if t == "half" else 1e6
        special = [0.0, -0.0, math.inf, -math.inf, math.nan, 1.0, -1.0, 0.5]
        a = special + rand(t, 700 + seed, -hi, hi, N - 8)
        b = [1.0, 3.0, 2.0, math.inf, 1.0, -0.0, math.nan, 0.25] + rand(t, 800 + seed, -hi, hi, N - 8)
        b[40:60] = [rnd(t, x * 1.0000001) for x in a[40:60]]  # near-cancellation

        def ieee(fn):
            def op(x, y):
                try:
                    return fn(x, y)
                except ZeroDivisionError:
                    if x == 0 or math.isnan(x):
                        return math.nan
                    return math.copysign(math.inf, x) * math.copysign(1.0, y)
            return op

        for op, sym, fn, tol in (("add", "+", lambda x, y: x + y, ""),
                                 ("sub", "-", lambda x, y: x - y, ""),
                                 ("mul", "*", lambda x, y: x * y, ""),
                                 ("div", "/", lambda x, y: x / y, "ulp=2.5")):
            aa, bb = list(a), list(b)
            if op == "div":
                bb = [y if y != 0 else 7.0 for y in bb]  # x/0 is covered by IEEE but not required
                bb = [y if not math.isinf(y) else 3.0 for y in bb]
            fix_denormals(t, aa, bb, fn)
            exp = []
            for x, y in zip(aa, bb):
                try:
                    r = fn(x, y)
                except OverflowError:
                    r = math.inf
                if op == "mul" and (math.isinf(x) and y == 0 or math.isinf(y) and x == 0):
                    r = math.nan
                exp.append(rnd(t, r) if not math.isnan(r) else math.nan)
            elementwise_case(fam, "%s_%s" % (t, op), "%s %s: special values (signed zeros, "
                             "infinities, NaN), near-cancellation and random operands; %s." %
                             (t, op, "2.5 ULP as Vulkan allows" if tol else "exact (correctly rounded)"),
                             [(t, aa), (t, bb)], t, "a0 %s a1" % sym, exp, tol).write(GEN)
        elementwise_case(fam, "%s_negate" % t, "%s unary minus flips the sign bit, also of 0 and NaN." % t,
                         [(t, a)], t, "-a0", [-x for x in a]).write(GEN)


def precision_cases():
    """(name, glsl, python fn, arity, input range(s), tolerance, types)."""
    pi = math.pi

    def step(e, x):
        return 0.0 if x < e else 1.0

    def smooth(e0, e1, x):
        tt = min(max((x - e0) / (e1 - e0), 0.0), 1.0)
        return tt * tt * (3 - 2 * tt)

    def round_half_even(x):
        return float(round(x))

    all3 = ("half", "float", "double")
    f_only = ("float",)
    f_h = ("half", "float")
    return [
        ("sin", "sin(a0)", math.sin, [(-pi, pi)], "abs=0.00048828125", f_h),
        ("cos", "cos(a0)", math.cos, [(-pi, pi)], "abs=0.00048828125", f_h),
        ("tan", "tan(a0)", math.tan, [(-1.0, 1.0)], "abs=0.003", f_only),
        ("asin", "asin(a0)", math.asin, [(-0.99, 0.99)], "abs=0.002", f_only),
        ("acos", "acos(a0)", math.acos, [(-0.99, 0.99)], "abs=0.002", f_only),
        ("atan", "atan(a0)", math.atan, [(-10, 10)], "ulp=4096 abs=1e-6", f_only),
        ("atan2", "atan(a0, a1)", math.atan2, [(-10, 10), (-10, 10)], "ulp=4096 abs=1e-6", f_only),
        ("sinh", "sinh(a0)", math.sinh, [(-3, 3)], "ulp=64 abs=1e-4", f_only),
        ("cosh", "cosh(a0)", math.cosh, [(-3, 3)], "ulp=64 abs=1e-4", f_only),
        ("tanh", "tanh(a0)", math.tanh, [(-3, 3)], "ulp=64 abs=1e-4", f_only),
        ("asinh", "asinh(a0)", math.asinh, [(-10, 10)], "ulp=64 abs=1e-4", f_only),
        ("acosh", "acosh(a0)", math.acosh, [(1.01, 10)], "ulp=64 abs=1e-4", f_only),
        ("atanh", "atanh(a0)", math.atanh, [(-0.9, 0.9)], "ulp=64 abs=1e-4", f_only),
        ("radians", "radians(a0)", math.radians, [(-720, 720)], "ulp=2", f_only),
        ("degrees", "degrees(a0)", math.degrees, [(-7, 7)], "ulp=2", f_only),
        ("exp", "exp(a0)", math.exp, [(-4, 4)], "ulp=11", f_h),
        ("exp2", "exp2(a0)", lambda x: 2.0 ** x, [(-4, 4)], "ulp=11", f_h),
        ("log", "log(a0)", math.log, [(0.01, 100)], "ulp=3 abs=4.76837158203125e-07", f_h),
        ("log2", "log2(a0)", math.log2, [(0.01, 100)], "ulp=3 abs=4.76837158203125e-07", f_h),
        ("pow", "pow(a0, a1)", math.pow, [(0.5, 4), (-2, 2)], "ulp=128", f_only),
        ("sqrt", "sqrt(a0)", math.sqrt, [(0.001, 1000)], "ulp=4.5", all3),
        ("inversesqrt", "inversesqrt(a0)", lambda x: 1 / math.sqrt(x), [(0.001, 1000)], "ulp=2", all3),
        ("abs", "abs(a0)", abs, [(-100, 100)], "", all3),
        ("sign", "sign(a0)", lambda x: math.copysign(1.0, x) if x != 0 else 0.0, [(-2, 2)], "", all3),
        ("floor", "floor(a0)", lambda x: float(math.floor(x)), [(-100, 100)], "", all3),
        ("ceil", "ceil(a0)", lambda x: float(math.ceil(x)), [(-100, 100)], "", all3),
        ("trunc", "trunc(a0)", lambda x: float(math.trunc(x)), [(-100, 100)], "", all3),
        ("fract", "fract(a0)", lambda x: x - math.floor(x), [(-100, 100)], "", all3),
        ("round", "round(a0)", round_half_even, [(-100, 100)], "", all3),
        ("round_even", "roundEven(a0)", round_half_even, [(-100, 100)], "", all3),
        ("mod", "mod(a0, a1)", lambda x, y: x - y * math.floor(x / y), [(-50, 50), (0.5, 7)],
         "ulp=4 abs=1e-5", f_only),
        ("min", "min(a0, a1)", min, [(-10, 10), (-10, 10)], "", all3),
        ("max", "max(a0, a1)", max, [(-10, 10), (-10, 10)], "", all3),
        ("clamp", "clamp(a0, a1, a1 + 2.0)", lambda x, lo: min(max(x, lo), lo + 2.0),
         [(-10, 10), (-5, 5)], "", all3),
        ("step", "step(a1, a0)", lambda x, e: step(e, x), [(-2, 2), (-2, 2)], "", all3),
        ("smoothstep", "smoothstep(a1, a1 + 1.5, a0)", lambda x, e: smooth(e, e + 1.5, x),
         [(-2, 2), (-2, 2)], "abs=2e-6", ("float", "double")),
        ("mix", "mix(a0, a1, a2)", lambda x, y, a: x * (1 - a) + y * a, [(-10, 10), (-10, 10), (0, 1)],
         "ulp=4 abs=2e-5", ("float", "double")),
        ("ldexp", "ldexp(a0, int(a1))", lambda x, e: math.ldexp(x, int(e)), [(-100, 100), (-20, 20)], "", all3),
    ]


def std450_float():
    fam = "std450_float"
    clean_family(fam, GEN)
    for index, (name, expr, fn, ranges, tol, types) in enumerate(precision_cases()):
        for t in types:
            seed = 1000 + index * 10 + len(t)
            inputs = [rand(t, seed + k, lo, hi) for k, (lo, hi) in enumerate(ranges)]
            if name in ("round", "round_even"):
                # roundEven is defined at exact halves; round() is not, so only roundEven sees them.
                halves = [rnd(t, k + 0.5) for k in range(-8, 8)]
                if name == "round_even":
                    inputs[0][:16] = halves
                else:
                    inputs[0] = [x if abs(x - math.floor(x) - 0.5) > 1e-3 else x + 0.1 for x in inputs[0]]
            if name == "ldexp":
                inputs[1] = [float(int(e)) for e in inputs[1]]
                if t == "half":
                    inputs[0] = [rnd(t, x / 64) for x in inputs[0]]
                    inputs[1] = [float(int(e) % 9 - 4) for e in inputs[1]]
            if name == "sign":
                inputs[0][:3] = [0.0, -0.0, 1.0]
            expected = []
            for args in zip(*inputs):
                r = fn(*args)
                expected.append(rnd(t, r))
            expr_t, tol_t = expr, tol
            if t == "half":
                # float16_t arithmetic needs float16_t constants, and half's precision table
                # allows 2^-7 absolute error where float's allows 2^-11 or 2^-21.
                expr_t = expr.replace("2.0", "float16_t(2.0)").replace("1.5", "float16_t(1.5)")
                if name in ("sin", "cos"):
                    tol_t = "abs=0.0078125"
                if name in ("log", "log2"):
                    tol_t = "ulp=3 abs=0.0078125"
            suffix = "" if t == "float" else "_" + t
            desc = "GLSL.std.450 %s on %s%s." % (expr_t, t, " within " + tol_t if tol_t else ", exact")
            elementwise_case(fam, name + suffix, desc, [(t, v) for v in inputs], t, expr_t, expected,
                             tol_t).write(GEN)

    # fma: with operands of at most 12 significant bits a*b is exact, so fused and unfused
    # evaluation agree and every conforming driver must match bit for bit.
    for t in ("float", "double", "half"):
        bits = {"half": 2, "float": 9, "double": 24}[t]  # |a|, |b| <= 4: at most half the significand
        a = [rnd(t, math.ldexp(round(v * 2 ** bits), -bits)) for v in random_floats(N, 1900, -4, 4)]
        b = [rnd(t, math.ldexp(round(v * 2 ** bits), -bits)) for v in random_floats(N, 1901, -4, 4)]
        c = rand(t, 1902, -16, 16)
        exp = [round_exact(t, Fraction(x) * Fraction(y) + Fraction(z)) for x, y, z in zip(a, b, c)]
        suffix = "" if t == "float" else "_" + t
        elementwise_case(fam, "fma_exact_product" + suffix,
                         "fma(a, b, c) on %s where a*b is exact, so fused and unfused agree." % t,
                         [(t, a), (t, b), (t, c)], t, "fma(a0, a1, a2)", exp).write(GEN)
    # fma that only a fused implementation gets right: a*b - round(a*b) recovers the rounding
    # error of the product. Vulkan lets fma be unfused, so drivers that split it skip this.
    a = rand("float", 1903, 1, 2)
    b = rand("float", 1904, 1, 2)
    c = [-f32(x * y) for x, y in zip(a, b)]
    exp = [round_exact("float", Fraction(x) * Fraction(y) + Fraction(z)) for x, y, z in zip(a, b, c)]
    elementwise_case(fam, "fma_fused", "fma(a, b, -round(a*b)) yields the product's rounding error "
                     "only when fused (vksim uses a fused fma).", [("float", a), ("float", b), ("float", c)],
                     "float", "fma(a0, a1, a2)", exp).line(
                         "skip_on lavapipe llvmpipe may evaluate fma unfused, which Vulkan allows").line(
                         "skip_on other Vulkan allows fma to be evaluated unfused").write(GEN)

    # frexp and modf return two results.
    for t in ("float", "double", "half"):
        suffix = "" if t == "float" else "_" + t
        x = [0.0, 1.0, -1.0, 0.5, 3.0, -1024.0] + rand(t, 1950, -1000, 1000, N - 6)
        if t == "half":
            x = [rnd(t, v / 20) for v in x]
        mant, expo = [], []
        for v in x:
            m, e = math.frexp(v)
            mant.append(m)
            expo.append(e)
        kernel_case(fam, "frexp" + suffix, "frexp on %s: mantissa in [0.5, 1) and exponent; 0 gives 0, 0." % t,
                    [(t, x)], [(t, mant, ""), ("int32", expo, "")],
                    "int e;\nout0[i] = frexp(a0, e);\nout1[i] = e;").write(GEN)
        frac, whole = [], []
        for v in x:
            fr, w = math.modf(v)
            frac.append(fr)
            whole.append(w)
        kernel_case(fam, "modf" + suffix, "modf on %s: fraction and whole part, both with x's sign." % t,
                    [(t, x)], [(t, frac, ""), (t, whole, "")],
                    "%s w;\nout0[i] = modf(a0, w);\nout1[i] = w;" % {"float": "float", "double": "double", "half": "float16_t"}[t]).write(GEN)
    # fract(x) is x - floor(x) rounded once: for tiny negative x, 1 - |x| rounds to exactly 1.0
    # (not the largest value below 1), and the spec's precision for fract is that formula's.
    for t in ("float", "double", "half"):
        suffix = "" if t == "float" else "_" + t
        tiny = {"half": [2.0 ** -14, 2.0 ** -12, 2.0 ** -11, 2.0 ** -10],
                "float": [1e-30, 2.0 ** -126, 2.0 ** -25, 2.0 ** -24],
                "double": [1e-300, 2.0 ** -1022, 2.0 ** -54, 2.0 ** -53]}[t]
        x = [rnd(t, -v) for v in tiny] + [rnd(t, v) for v in tiny] + [rnd(t, -1.0 - v) for v in tiny[2:]]
        x = pad_to(x, 16)
        exp = [round_exact(t, Fraction(v) - math.floor(v)) for v in x]
        elementwise_case(fam, "fract_tiny" + suffix, "fract on tiny %s: x - floor(x) rounded once, so "
                         "fract(-tiny) is exactly 1.0 where 1 - tiny rounds up, and the largest value "
                         "below 1 where it does not." % t, [(t, x)], t, "fract(a0)", exp,
                         shapes="16x1x1").write(GEN)
    # isnan / isinf on every class of value.
    for t in ("float", "double", "half"):
        suffix = "" if t == "float" else "_" + t
        x = [0.0, -0.0, math.inf, -math.inf, math.nan, 1.0, -2.5, 1e-3] * (N // 8)
        kernel_case(fam, "isnan_isinf" + suffix, "isnan and isinf on zeros, infinities, NaN and finite %s." % t,
                    [(t, x)], [("uint32", [int(math.isnan(v)) | int(math.isinf(v)) << 1 for v in x], "")],
                    "out0[i] = (isnan(a0) ? 1u : 0u) | (isinf(a0) ? 2u : 0u);").write(GEN)


if __name__ == "__main__":
    float_arith()
    std450_float()
