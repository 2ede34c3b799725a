"""Generates the integer families: int_arith (+ - * / % and negation at every width),
bitwise (& | ^ ~ and in-range shifts) and compare (the six relational operators for integer
and float types, NaN included). Inputs are drawn so every result is defined by GLSL/SPIR-V on
every driver: divisors are non-zero, INT_MIN / -1 is avoided, % sees only non-negative
operands, and shift amounts stay below the width. The out-of-range cases live in
gen_vksim_defined.py, because only vksim defines them.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (INT_TYPES, clean_family, elementwise_case, int_range, pad_to, random_floats,
                     random_ints, wrap, round_to, extensions, requirements)

GEN = os.path.basename(__file__)
N = 128


def trunc_div(a, b):
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def edge_values(t):
    lo, hi = int_range(t)
    return [0, 1, lo, hi, lo + 1, hi - 1, -1 if lo < 0 else hi // 2, 2]


def operands(t, seed, count=N):
    lo, hi = int_range(t)
    a = edge_values(t) + random_ints(count - 8, seed, lo, hi)
    b = list(reversed(edge_values(t))) + random_ints(count - 8, seed + 1, lo, hi)
    return [wrap(x, t) for x in a], [wrap(x, t) for x in b]


def int_arith():
    fam = "int_arith"
    clean_family(fam, GEN)
    for seed, t in enumerate(INT_TYPES):
        gt = INT_TYPES[t][0]
        lo, hi = int_range(t)
        signed = lo < 0
        a, b = operands(t, 100 + seed)
        ops = [("add", "a0 + a1", lambda x, y: x + y),
               ("sub", "a0 - a1", lambda x, y: x - y),
               ("mul", "a0 * a1", lambda x, y: x * y)]
        for op, expr, fn in ops:
            elementwise_case(fam, "%s_%s" % (t, op),
                             "%s %s over edge values and random operands; results wrap modulo 2^%d."
                             % (t, op, INT_TYPES[t][2] * 8),
                             [(t, a), (t, b)], t, expr, [wrap(fn(x, y), t) for x, y in zip(a, b)]).write(GEN)
        # Division: any signs (OpSDiv/OpUDiv truncate toward zero), never by zero or INT_MIN / -1.
        d = [y if y != 0 else 3 for y in b]
        d = [7 if (x == lo and y == -1) else y for x, y in zip(a, d)]
        elementwise_case(fam, "%s_div" % t,
                         "%s division truncating toward zero, mixed signs; divisors are never 0 and "
                         "INT_MIN / -1 is avoided (both are vksim_defined cases)." % t,
                         [(t, a), (t, d)], t, "a0 / a1",
                         [wrap(trunc_div(x, y), t) for x, y in zip(a, d)]).write(GEN)
        # Remainder: GLSL defines % only for non-negative operands.
        na = [abs(x) if x != lo else hi for x in a]
        nd = [abs(y) if y != lo else hi for y in d]
        nd = [y if y != 0 else 5 for y in nd]
        elementwise_case(fam, "%s_rem" % t, "%s remainder with non-negative operands." % t,
                         [(t, na), (t, nd)], t, "a0 % a1", [x % y for x, y in zip(na, nd)]).write(GEN)
        if signed:
            elementwise_case(fam, "%s_negate" % t, "%s unary minus (INT_MIN negates to itself)." % t,
                             [(t, a)], t, "-a0", [wrap(-x, t) for x in a]).write(GEN)
        # Mixed-width arithmetic: widen to 32 bits, operate, narrow back (sign/zero extension).
        if INT_TYPES[t][2] < 4:
            wide = "int" if signed else "uint"
            elementwise_case(fam, "%s_widen_mul_narrow" % t,
                             "%s operands widened to %s, multiplied and narrowed again: checks sign or "
                             "zero extension and truncation." % (t, wide),
                             [(t, a), (t, b)], t, "%s(%s(a0) * %s(a1) + %s(3))" % (gt, wide, wide, wide),
                             [wrap(x * y + 3, t) for x, y in zip(a, b)]).write(GEN)


def bitwise():
    fam = "bitwise"
    clean_family(fam, GEN)
    for seed, t in enumerate(INT_TYPES):
        gt = INT_TYPES[t][0]
        width = INT_TYPES[t][2] * 8
        a, b = operands(t, 200 + seed)
        for op, sym, fn in (("and", "&", lambda x, y: x & y), ("or", "|", lambda x, y: x | y),
                            ("xor", "^", lambda x, y: x ^ y)):
            if t not in ("int32", "uint32", "int64", "uint8", "int16"):
                continue  # one representative width per op family keeps the count useful
            elementwise_case(fam, "%s_%s" % (t, op), "%s bitwise %s." % (t, op),
                             [(t, a), (t, b)], t, "a0 %s a1" % sym,
                             [wrap(fn(x, y), t) for x, y in zip(a, b)]).write(GEN)
        elementwise_case(fam, "%s_not" % t, "%s bitwise complement." % t, [(t, a)], t, "~a0",
                         [wrap(~x, t) for x in a]).write(GEN)
        # Shifts by amounts 0..width-1; >> is arithmetic for signed types, logical for unsigned.
        amounts = [wrap(x % width, "uint32") for x in random_ints(N, 300 + seed, 0, width - 1)]
        amounts[:4] = [0, 1, width - 1, width // 2]
        shift_t = "uint32"
        elementwise_case(fam, "%s_shift_left" % t, "%s << amount, amounts 0..%d." % (t, width - 1),
                         [(t, a), (shift_t, amounts)], t, "a0 << a1",
                         [wrap(x << s, t) for x, s in zip(a, amounts)]).write(GEN)
        elementwise_case(fam, "%s_shift_right" % t,
                         "%s >> amount (%s), amounts 0..%d." % (t, "arithmetic" if int_range(t)[0] < 0 else "logical", width - 1),
                         [(t, a), (shift_t, amounts)], t, "a0 >> a1",
                         [wrap(x >> s, t) for x, s in zip(a, amounts)]).write(GEN)


def compare():
    fam = "compare"
    clean_family(fam, GEN)
    # Each result word packs the six relations: bit0 <, bit1 <=, bit2 >, bit3 >=, bit4 ==, bit5 !=.
    expr = ("(a0 < a1 ? 1u : 0u) | (a0 <= a1 ? 2u : 0u) | (a0 > a1 ? 4u : 0u) | "
            "(a0 >= a1 ? 8u : 0u) | (a0 == a1 ? 16u : 0u) | (a0 != a1 ? 32u : 0u)")

    def rel(x, y):
        if isinstance(x, float) and (math.isnan(x) or math.isnan(y)):
            return 32  # ordered compares are false with NaN; GLSL != is unordered (true)
        return (x < y) | (x <= y) << 1 | (x > y) << 2 | (x >= y) << 3 | (x == y) << 4 | (x != y) << 5

    for seed, t in enumerate(("int8", "uint16", "int32", "uint32", "int64", "uint64")):
        lo, hi = int_range(t)
        a, b = operands(t, 400 + seed)
        # Force many equal pairs and sign-boundary pairs.
        for i in range(0, N, 5):
            b[i] = a[i]
        b[1], a[1] = lo, hi
        elementwise_case(fam, t, "%s relational operators packed as a 6-bit mask; signed/unsigned "
                         "ordering at the type's limits and many equal pairs." % t,
                         [(t, a), (t, b)], "uint32", expr, [rel(x, y) for x, y in zip(a, b)]).write(GEN)
    for seed, t in enumerate(("half", "float", "double")):
        special = [0.0, -0.0, math.inf, -math.inf, math.nan, 1.0, -1.0, 2.0 ** -20]
        a = special + [round_to(t, v) for v in random_floats(N - 8, 500 + seed, -4, 4, t)]
        b = list(reversed(special)) + [round_to(t, v) for v in random_floats(N - 8, 600 + seed, -4, 4, t)]
        for i in range(8, N, 4):
            b[i] = a[i]
        a[3], b[3] = -0.0, 0.0
        a[5], b[5] = math.nan, math.nan
        elementwise_case(fam, t, "%s relational operators with NaN (ordered compares false, != "
                         "true), -0 == +0, and infinities." % t,
                         [(t, a), (t, b)], "uint32", expr, [rel(x, y) for x, y in zip(a, b)]).write(GEN)


if __name__ == "__main__":
    int_arith()
    bitwise()
    compare()
