"""Generates the vksim_defined family: results that SPIR-V/GLSL leave undefined and vksim defines
in simt/scalar_semantics.h (one definition for both executors). Every case is marked
`vksim_only`, because other drivers may legitimately return anything here:
  - integer division by zero: all ones; remainder/modulo by zero: the dividend
  - INT_MIN / -1 = INT_MIN, INT_MIN % -1 = 0
  - shifts by >= the width: 0 for << and logical >>, the sign fill for arithmetic >>
  - float -> int: NaN gives 0, out-of-range values saturate to the type's limits
  - min/max with exactly one NaN operand return the other operand (clamp follows as
    min(max(x, lo), hi))
  - workgroup memory without an initializer holds the byte 0xa5 everywhere when each
    workgroup starts (spirv_exec/program_internal.h), never a previous workgroup's values
The references below restate those rules in Python, independently of the C++ header.
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (INT_TYPES, Case, clean_family, header, values_lines, elementwise_case, int_range, random_ints, wrap, pad_to,
                     round_to)

GEN = os.path.basename(__file__)
FAM = "vksim_defined"
REASON = "scalar_semantics.h defines what SPIR-V leaves undefined"


def write(case):
    case.line("vksim_only " + REASON).write(GEN)


def trunc_div(a, b):
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def main():
    clean_family(FAM, GEN)
    for t in ("int32", "uint32", "int64", "uint64", "int16", "uint8"):
        lo, hi = int_range(t)
        signed = lo < 0
        a = pad_to([0, 1, -1, lo, hi, 7, -7, 12345] if signed else [0, 1, hi, 7, 12345, hi - 1])
        a = [wrap(x, t) for x in a]
        zeros = [0] * len(a)
        write(elementwise_case(FAM, "div_by_zero_" + t, "%s x / 0 is all ones (%s)." % (t, wrap(-1, t)),
                               [(t, a), (t, zeros)], t, "a0 / a1", [wrap(-1, t)] * len(a)))
        write(elementwise_case(FAM, "rem_by_zero_" + t, "%s x %% 0 is x (OpSMod/OpUMod)." % t,
                               [(t, a), (t, zeros)], t, "a0 % a1", a))
        if signed:
            a2 = pad_to([lo, lo, lo + 1, 5, -5, lo])
            b2 = pad_to([-1, 1, -1, -1, -1, 2])
            write(elementwise_case(FAM, "int_min_div_minus_one_" + t, "%s INT_MIN / -1 wraps to INT_MIN; "
                                   "other quotients by -1 negate." % t, [(t, a2), (t, b2)], t, "a0 / a1",
                                   [wrap(trunc_div(x, y), t) for x, y in zip(a2, b2)]))
            write(elementwise_case(FAM, "int_min_mod_minus_one_" + t, "%s INT_MIN %% -1 is 0." % t,
                                   [(t, pad_to([lo])), (t, pad_to([-1]))], t, "a0 % a1", [0] * 64))
        # Over-wide shifts: amounts from the width up to 255.
        width = INT_TYPES[t][2] * 8
        amounts = pad_to([width, width + 1, 2 * width, 255, width + 7, 100 % 256, 64 + width if width < 64 else 200, 128])
        vals = pad_to([wrap(x, t) for x in ([1, -1, lo, hi, 5, -5, 0, 3] if signed else [1, hi, 5, 0, 3, 7, 9, 11])])
        write(elementwise_case(FAM, "shift_left_wide_" + t, "%s << n for n >= %d is 0." % (t, width),
                               [(t, vals), ("uint32", amounts)], t, "a0 << a1", [0] * 64))
        write(elementwise_case(FAM, "shift_right_wide_" + t, "%s >> n for n >= %d is %s." % (
            t, width, "the sign fill" if signed else "0"), [(t, vals), ("uint32", amounts)], t, "a0 >> a1",
            [(-1 if x < 0 else 0) for x in vals]))

    # Float to integer saturation and NaN.
    specials = [math.nan, math.inf, -math.inf, 3e9, -3e9, 1e30, -1e30, 2.5, -2.5, 0.0, 4294967296.0,
                2147483648.0, -2147483649.0, 255.9, 256.0, -1.0]

    def sat(x, t):
        lo, hi = int_range(t)
        if math.isnan(x):
            return 0
        if x <= lo:
            return lo
        if x >= hi + 1:
            return hi
        return int(x)
    for src in ("float", "double"):
        xs = pad_to([round_to(src, x) for x in specials])
        for dst in ("int32", "uint32", "int64", "uint64", "int16", "uint8"):
            if src == "float" and dst in ("int16", "uint8", "uint64"):
                continue
            gt = INT_TYPES[dst][0]
            write(elementwise_case(FAM, "%s_to_%s_saturate" % (src, dst), "%s -> %s: NaN gives 0, "
                                   "out-of-range values saturate, in-range values truncate." % (src, dst),
                                   [(src, xs)], dst, "%s(a0)" % gt, [sat(x, dst) for x in xs]))

    # min/max/clamp with NaN.
    nan = math.nan
    for t in ("float", "double", "half"):
        a = pad_to([nan, 1.0, nan, -3.0, 2.0, nan, -0.0, 5.0])
        b = pad_to([4.0, nan, nan, 2.0, nan, -1.0, 0.0, 6.0])

        def fmin(x, y):
            if math.isnan(x):
                return y
            if math.isnan(y):
                return x
            return min(x, y)

        def fmax(x, y):
            if math.isnan(x):
                return y
            if math.isnan(y):
                return x
            return max(x, y)
        sfx = "" if t == "float" else "_" + t
        write(elementwise_case(FAM, "fmin_nan" + sfx, "min(%s) with one NaN operand returns the other; "
                               "both NaN gives NaN." % t, [(t, a), (t, b)], t, "min(a0, a1)",
                               [fmin(x, y) for x, y in zip(a, b)]))
        write(elementwise_case(FAM, "fmax_nan" + sfx, "max(%s) with one NaN operand returns the other." % t,
                               [(t, a), (t, b)], t, "max(a0, a1)", [fmax(x, y) for x, y in zip(a, b)]))
        one = "float16_t(1.0)" if t == "half" else "1.0"
        zero = "float16_t(0.0)" if t == "half" else "0.0"
        write(elementwise_case(FAM, "fclamp_nan" + sfx, "clamp(NaN, 0, 1) is 0: min(max(x, lo), hi) with "
                               "NaN-ignoring min/max.", [(t, a)], t, "clamp(a0, %s, %s)" % (zero, one),
                               [fmin(fmax(x, 0.0), 1.0) for x in a]))

    # Uninitialized shared memory: the fill byte in every workgroup, whatever the last one wrote.
    groups = 8
    c = Case(FAM, "uninitialized_shared_memory", "Shared variables without an initializer read "
             "0xa5 in every byte when a workgroup starts (undefined in Vulkan; vksim fills it so that "
             "shaders relying on zeroed shared memory fail visibly), although each of the 8 "
             "workgroups overwrites them before it ends.")
    c.shader(header() + "layout(local_size_x = 32) in;\n"
             "layout(std430, binding = 0) writeonly buffer Out { uint outv[]; };\n"
             "shared uint words[32];\nshared uint tail;\n" +
             "void main() {\n  uint l = gl_LocalInvocationIndex;\n"
             "  outv[gl_WorkGroupID.x * 33u + l] = words[l];\n"
             "  if (l == 0u) outv[gl_WorkGroupID.x * 33u + 32u] = tail;\n  barrier();\n"
             "  words[l] = l;\n  tail = 7u;\n}\n")
    c.line("dispatch %d" % groups)
    c.buffer(0, ["  uint32 fill(%d, 0)" % (33 * groups)])
    c.expect(0, values_lines("uint32", [0xa5a5a5a5] * (33 * groups)))
    write(c)


if __name__ == "__main__":
    main()
