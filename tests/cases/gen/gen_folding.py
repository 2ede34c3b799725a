"""Generates the bitcast and folding families: the same operation evaluated from constant
operands (which the driver's compiler may fold at pipeline creation) and from operands loaded at
run time must give the same bits.

bitcast  every OpBitcast between scalar and vector types of equal size (8-, 16-, 32- and
         64-bit components, 1 to 4 of them, unsigned, signed and float), each from a constant, a
         specialization-constant composite (set to a non-default value) and a run-time operand.
folding  every elementwise operation vksim's optimizer (SPIRV-Tools) folds, and every other
         arithmetic, conversion, composite and GLSL.std.450 operation, at every width it takes:
         once with OpConstant operands, once with the same operands loaded from a buffer.
         Exact operations are checked against the Python reference in both halves; operations
         the spec lets a driver round (transcendentals, division) are checked within the
         Vulkan bound, and on vksim additionally bit for bit between the halves (vksim folds
         nothing it would compute differently at run time). ldexp at every exponent width,
         with negative and positive exponents, is part of it.
Operands stay where SPIR-V defines the result; vksim's own definitions of the undefined cases
(division by zero, shifts past the width, float-to-int overflow) are checked the same way in
the vksim_only cases fold_vksim_defined_*.
"""

import math
import os
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import Case, clean_family, random_ints
from gen_spec_ops import BINARY, COMPARE, UNARY, mask
from spvasm import Module, signed, float_of_bits, bits_of_float

GEN = os.path.basename(__file__)
MANTISSA = {16: 10, 32: 23, 64: 52}
EXPONENT = {16: 5, 32: 8, 64: 11}


def round_fraction(q, width):
    """The float of `width` nearest to the exact rational q (ties to even), as bits."""
    if q == 0:
        return 0
    d = float(q)  # correctly rounded to double
    if width == 64:
        return bits_of_float(d, 64)
    candidates = []
    b = bits_of_float(d, width) if abs(d) < 65504 * 2 or width == 32 else None
    if b is None:
        return bits_of_float(math.copysign(math.inf, d), width)
    for c in (b - 1, b, b + 1):
        v = float_of_bits(c, width)
        if math.isfinite(v):
            candidates.append((abs(Fraction(v) - q), c & 1, c))
    candidates.sort()
    return candidates[0][2]


# ---- bitcast --------------------------------------------------------------------------------

def bitcast_types():
    types = []
    for w in (8, 16, 32, 64):
        for n in (1, 2, 3, 4):
            for k in ("u", "i", "f"):
                if k == "f" and w == 8:
                    continue
                types.append((k, w, n))
    return types


def type_name(t):
    k, w, n = t
    base = {"u": "u", "i": "i", "f": "f"}[k] + str(w)
    return base if n == 1 else "v%d%s" % (n, base)


def float_safe(bits, total):
    """Every aligned 16/32/64-bit chunk reads as a normal, finite float."""
    for w in (16, 32, 64):
        if w > total:
            continue
        for off in range(0, total - w + 1, w):
            e = (bits >> (off + MANTISSA[w])) & ((1 << EXPONENT[w]) - 1)
            if e == 0 or e == (1 << EXPONENT[w]) - 1:
                return False
    return True


def safe_patterns(total, seed, count):
    out, s = [], seed
    while len(out) < count:
        words = random_ints(16 * 4, s, 0, (1 << 64) - 1)
        for i in range(16):
            bits = sum(words[4 * i + k] << (64 * k) for k in range(4)) & ((1 << total) - 1)
            if float_safe(bits, total) and len(out) < count:
                out.append(bits)
        s += 1
    return out


def components(bits, w, n):
    return [(bits >> (w * k)) & mask(w) for k in range(n)]


def bitcast_family():
    fam = "bitcast"
    clean_family(fam, GEN)
    types = bitcast_types()
    for src in types:
        k, w, n = src
        total = w * n
        dests = [t for t in types if t[1] * t[2] == total and t != src]
        if not dests:
            continue
        m = Module()
        values = safe_patterns(total, 4000 + total * 7 + n * 3 + "uif".index(k), 3)
        if src == ("f", 16, 2):
            values[0] = 0xBC000000  # f16vec2(0.0, -1.0): packFloat2x16's constant case
        src_type = m.type(k, w, n)
        const = m.const_value(k, w, components(values[0], w, n))
        specs = []
        for c, bits in enumerate(components(values[1], w, n)):
            specs.append((10 + c, bits))
        spec_parts = [m.spec(k, w, 0, sid) for sid, _ in specs]
        spec = spec_parts[0] if n == 1 else m.spec_composite(k, w, spec_parts)
        inp = m.buffer(k, w)
        runtime = m.load(inp, k, w, 0, n)
        c = Case(fam, "from_" + type_name(src),
                 "OpBitcast from %s to every other type of %d bits, from a constant, a "
                 "specialization-constant composite and a run-time operand." % (type_name(src), total))
        outputs = []
        for d in dests:
            dk, dw, dn = d
            out = m.buffer(dk, dw)
            for mode, operand in enumerate((const, spec, runtime)):
                r = m.op(m.type(dk, dw, dn), "OpBitcast", operand)
                m.store(out, dk, dw, mode * dn, r, dn)
            expected = []
            for v in values:
                expected += components(v, dw, dn)
            outputs.append((out, dw, expected))
        c.shader(m.text(), "spvasm")
        c.require(*m.requirements)
        if w == 64 and n == 1:
            c.line("skip_on lavapipe llvmpipe (Mesa 22.3) folds a constant 64-bit scalar bitcast to a "
                   "4 x 16-bit vector with its last component 0 (the run-time bitcast is right)")
        c.line("dispatch 1 1 1")
        for sid, bits in specs:
            c.line("spec %d uint%d %d" % (sid, w, bits))
        c.buffer(inp, ["  uint%d %s" % (w, " ".join(str(b) for b in components(values[2], w, n)))])
        for out, dw, expected in outputs:
            c.buffer(out, ["  uint%d fill(%d, 0)" % (dw, len(expected))])
            c.expect(out, ["  uint%d %s" % (dw, " ".join(str(e) for e in expected))])
        c.write(GEN)


# ---- folding ------------------------------------------------------------------------------

class FoldCase:
    """Operations each evaluated twice: from OpConstant operands and from loaded operands.

    Results of one type share an output buffer: first every constant-operand result, then
    every run-time result, so both halves must equal the same expectation.
    """

    def __init__(self, name, description):
        self.name, self.description = name, description
        self.m = Module()
        self.inputs = {}   # (kind, width) -> [binding, [bits]]
        self.results = {}  # (kind, width) -> [[(value ids const, runtime)], expected, tolerance]
        self.identity = []  # (const id, runtime id, width): bit identity (vksim only)
        self.lines = []

    def operand(self, kind, width, bits, runtime):
        if not runtime:
            return self.m.const(kind, width, bits)
        key = (kind, width)
        if key not in self.inputs:
            self.inputs[key] = [self.m.buffer(kind, width), []]
        slot = len(self.inputs[key][1])
        self.inputs[key][1].append(bits & mask(width))
        return self.m.load(self.inputs[key][0], kind, width, slot)

    def add(self, kind, width, build, operands, expected, exact=True):
        """build(operand ids) -> result id of (kind, width); operands: [(kind, width, bits)]."""
        results = []
        for runtime in (False, True):
            ids = [self.operand(k, w, b, runtime) for k, w, b in operands]
            results.append(build(ids))
        key = ("u", 32) if kind == "b" else (kind, width)
        entry = self.results.setdefault(key, [[], []])
        entry[0].append((kind, results))
        entry[1].append(expected)
        if not exact:
            self.identity.append((kind, width, results))

    def write(self, family, tolerance=""):
        m = self.m
        buffers = {}
        for key in sorted(self.results):
            buffers[key] = m.buffer(*key)
        for key, (values, expected) in sorted(self.results.items()):
            count = len(values)
            for half in (0, 1):
                for i, (kind, ids) in enumerate(values):
                    v = ids[half]
                    if kind == "b":
                        v = m.op(m.type("u", 32), "OpSelect", v, m.const("u", 32, 1), m.const("u", 32, 0))
                    m.store(buffers[key], key[0], key[1], half * count + i, v)
        diff = None
        if self.identity:
            diff = m.buffer("u", 32)
            for i, (kind, width, (a, b)) in enumerate(self.identity):
                ut = m.type("u", width)
                x = m.op(ut, "OpBitwiseXor", m.op(ut, "OpBitcast", a), m.op(ut, "OpBitcast", b))
                nonzero = m.op(m.type("b"), "OpINotEqual", x, m.const("u", width, 0))
                m.store(diff, "u", 32, i, m.op(m.type("u", 32), "OpSelect", nonzero, m.const("u", 32, 1), m.const("u", 32, 0)))
        c = Case(family, self.name, self.description).shader(m.text(), "spvasm")
        c.require(*m.requirements)
        for line in self.lines:
            c.line(line)
        if self.identity:
            reason = ("bit identity of folded and run-time results is vksim's guarantee; Vulkan lets a "
                      "driver's folding differ within the precision bounds (llvmpipe's fp32 transcendentals do)")
            c.line("skip_on lavapipe " + reason).line("skip_on other " + reason)
        c.line("dispatch 1 1 1")
        for key, (binding, bits) in sorted(self.inputs.items()):
            c.buffer(binding, ["  uint%d %s" % (key[1], " ".join(str(b) for b in bits))])
        for key in sorted(self.results):
            _, expected = self.results[key]
            width = key[1]
            c.buffer(buffers[key], ["  uint%d fill(%d, 0)" % (width, 2 * len(expected))])
            if key[0] == "f" and tolerance:
                vals = [float_of_bits(e, width) for e in expected] * 2
                c.expect(buffers[key], ["  %s %s %s" % ({16: "half", 32: "float", 64: "double"}[width], tolerance,
                                                        " ".join(repr(v) for v in vals))])
            else:
                c.expect(buffers[key], ["  uint%d %s" % (width, " ".join(str(e) for e in expected * 2))])
        if diff is not None:
            c.buffer(diff, ["  uint32 fill(%d, 0)" % len(self.identity)])
            c.expect(diff, ["  uint32 fill(%d, 0)" % len(self.identity)])
        c.write(GEN)


def int_operands(name, w, seed, count=6):
    a = [x & mask(w) for x in random_ints(count, seed, 0, mask(w))]
    b = [x & mask(w) for x in random_ints(count, seed + 1, 0, mask(w))]
    a[:3] = [mask(w), 1 << (w - 1), 3]
    b[:3] = [1, mask(w), 5]
    for i in range(count):
        if name.startswith("Shift"):
            b[i] %= w
        if name in ("UDiv", "UMod", "SDiv", "SRem", "SMod"):
            if b[i] == 0:
                b[i] = 7
            if signed(a[i], w) == -(1 << (w - 1)) and signed(b[i], w) == -1:
                b[i] = 3
    return list(zip(a, b))


def integer_folding(fam):
    seed = 7000
    for w in (8, 16, 32, 64):
        for name, fn in list(BINARY.items()) + list(COMPARE.items()):
            seed += 10
            is_bool = name in COMPARE
            fc = FoldCase("%s_%d" % (name.lower(), w), "Op%s on %d-bit integers: constant operands "
                          "(folded) and loaded operands give the same bits." % (name, w))
            kind = "i" if name.startswith("S") else "u"
            if name == "SMod":
                fc.lines.append("skip_on lavapipe llvmpipe (Mesa 22.3) returns OpSRem's result for OpSMod when the "
                                "operand signs differ (see spirv_asm/smod_signs)")
            for a, b in int_operands(name, w, seed):
                rt = fc.m.type("b") if is_bool else fc.m.type(kind, w)
                fc.add("b" if is_bool else kind, w, lambda ids, rt=rt, name=name: fc.m.op(rt, "Op" + name, *ids),
                       [(kind, w, a), (kind, w, b)], int(fn(a, b, w)))
            fc.write(fam)
        fc = FoldCase("unary_%d" % w, "OpSNegate and OpNot on %d-bit integers, folded and at run time." % w)
        for name, fn in UNARY.items():
            for v in (mask(w), 1 << (w - 1), 0, 1, 0x5A & mask(w)):
                fc.add("i", w, lambda ids, name=name: fc.m.op(fc.m.type("i", w), "Op" + name, *ids), [("i", w, v)], fn(v, w))
        fc.write(fam)
        # Width conversions from this width.
        fc = FoldCase("convert_from_%d" % w, "OpUConvert and OpSConvert from %d-bit integers to every "
                      "other width, folded and at run time." % w)
        for dst in (8, 16, 32, 64):
            if dst == w:
                continue
            for v in (mask(w), 1 << (w - 1), (1 << (w - 1)) - 1, 0x1234567890ABCDEF & mask(w)):
                fc.add("u", dst, lambda ids, dst=dst: fc.m.op(fc.m.type("u", dst), "OpUConvert", *ids), [("u", w, v)], v & mask(dst))
                fc.add("i", dst, lambda ids, dst=dst: fc.m.op(fc.m.type("i", dst), "OpSConvert", *ids), [("i", w, v)],
                       signed(v, w) & mask(dst))
        fc.write(fam)
        # GLSL.std.450 integer functions.
        fc = FoldCase("std450_int_%d" % w, "GLSL.std.450 SAbs, SSign, UMin, SMin, UMax, SMax, UClamp, SClamp "
                      "and FindILsb on %d-bit integers, folded and at run time." % w)
        if w == 64:
            fc.lines.append("skip_on lavapipe llvmpipe (Mesa 22.3) returns FindILsb(0) of a 64-bit operand as "
                            "0xFFFFFFFF instead of -1")
        vals = [mask(w), 1 << (w - 1), 3, 0, 0x5A & mask(w), (1 << (w - 1)) - 1]
        for v in vals:
            sv = signed(v, w)
            fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "SAbs", *ids), [("i", w, v)], abs(sv) & mask(w))
            fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "SSign", *ids), [("i", w, v)],
                   (1 if sv > 0 else -1 if sv < 0 else 0) & mask(w))
            if w >= 16:
                fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "FindILsb", *ids), [("i", w, v)],
                       ((v & -v).bit_length() - 1) & mask(w) if v else mask(w))
            for u in vals[:3]:
                su = signed(u, w)
                fc.add("u", w, lambda ids: fc.m.ext(fc.m.type("u", w), "UMin", *ids), [("u", w, v), ("u", w, u)], min(v, u))
                fc.add("u", w, lambda ids: fc.m.ext(fc.m.type("u", w), "UMax", *ids), [("u", w, v), ("u", w, u)], max(v, u))
                fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "SMin", *ids), [("i", w, v), ("i", w, u)], min(sv, su) & mask(w))
                fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "SMax", *ids), [("i", w, v), ("i", w, u)], max(sv, su) & mask(w))
            fc.add("u", w, lambda ids: fc.m.ext(fc.m.type("u", w), "UClamp", *ids), [("u", w, v), ("u", w, 2), ("u", w, 9)],
                   min(max(v, 2), 9))
            fc.add("i", w, lambda ids: fc.m.ext(fc.m.type("i", w), "SClamp", *ids),
                   [("i", w, v), ("i", w, -2 & mask(w)), ("i", w, 9)], min(max(sv, -2), 9) & mask(w))
        fc.write(fam)
    # 32-bit only (the validator limits these to 32-bit operands).
    fc = FoldCase("bits_32", "OpBitCount, OpBitReverse, FindSMsb and FindUMsb on 32-bit integers, folded and at run time.")
    for v in (0xFFFFFFFF, 0x80000000, 0, 1, 0x12345678, 0x7FFFFFFF, 0xFFFF0000):
        fc.add("u", 32, lambda ids: fc.m.op(fc.m.type("u", 32), "OpBitCount", *ids), [("u", 32, v)], bin(v).count("1"))
        fc.add("u", 32, lambda ids: fc.m.op(fc.m.type("u", 32), "OpBitReverse", *ids), [("u", 32, v)],
               int("{:032b}".format(v)[::-1], 2))
        sv = signed(v, 32)
        smsb = (sv.bit_length() - 1 if sv >= 0 else (~sv).bit_length() - 1)
        fc.add("i", 32, lambda ids: fc.m.ext(fc.m.type("i", 32), "FindSMsb", *ids), [("i", 32, v)],
               (smsb if sv not in (0, -1) else -1) & mask(32))
        fc.add("u", 32, lambda ids: fc.m.ext(fc.m.type("u", 32), "FindUMsb", *ids), [("u", 32, v)],
               (v.bit_length() - 1) & mask(32) if v else mask(32))
    fc.write(fam)


FLOAT_VALUES = [1.5, -2.25, 0.1, 3.0, -0.0, 100.5, 0.7, -7.125]


def fbits(v, w):
    return round_fraction(Fraction(v), w)


def float_folding(fam):
    exact_binary = {
        "FAdd": lambda a, b: a + b, "FSub": lambda a, b: a - b, "FMul": lambda a, b: a * b,
    }
    for w in (16, 32, 64):
        vals = [float_of_bits(fbits(v, w), w) for v in FLOAT_VALUES]
        fc = FoldCase("float_arith_%d" % w, "OpFAdd, OpFSub, OpFMul and OpFNegate on %d-bit floats: folded and run-time "
                      "results are both the correctly rounded value." % w)
        for name, fn in exact_binary.items():
            for a, b in zip(vals, vals[1:] + vals[:1]):
                fc.add("f", w, lambda ids, name=name: fc.m.op(fc.m.type("f", w), "Op" + name, *ids),
                       [("f", w, bits_of_float(a, w)), ("f", w, bits_of_float(b, w))],
                       round_fraction(fn(Fraction(a), Fraction(b)), w))
        for a in vals:
            fc.add("f", w, lambda ids: fc.m.op(fc.m.type("f", w), "OpFNegate", *ids), [("f", w, bits_of_float(a, w))],
                   bits_of_float(-a, w))
        fc.write(fam)
        # Exactly rounded GLSL.std.450 functions and comparisons.
        fc = FoldCase("float_exact_std450_%d" % w, "GLSL.std.450 FAbs, FSign, Floor, Ceil, Trunc, RoundEven, Fract, "
                      "FMin, FMax, FClamp, Step, NMin, NMax and the ordered comparisons on %d-bit floats, folded and "
                      "at run time." % w)
        exact_unary = {
            "FAbs": abs, "FSign": lambda x: math.copysign(1.0, x) if x != 0 else x, "Floor": math.floor,
            "Ceil": math.ceil, "Trunc": math.trunc, "RoundEven": round,
        }
        for a in vals:
            ab = bits_of_float(a, w)
            for name, fn in exact_unary.items():
                r = float(fn(a))
                if r == 0:
                    r = math.copysign(0.0, a)
                fc.add("f", w, lambda ids, name=name: fc.m.ext(fc.m.type("f", w), name, *ids), [("f", w, ab)], bits_of_float(r, w))
            fc.add("f", w, lambda ids: fc.m.ext(fc.m.type("f", w), "Fract", *ids), [("f", w, ab)],
                   round_fraction(Fraction(a) - math.floor(a), w))
            for b in vals[:3]:
                bb = bits_of_float(b, w)
                for name in ("FMin", "FMax", "NMin", "NMax"):
                    r = min(a, b) if "Min" in name else max(a, b)
                    fc.add("f", w, lambda ids, name=name: fc.m.ext(fc.m.type("f", w), name, *ids), [("f", w, ab), ("f", w, bb)],
                           bits_of_float(r, w))
                fc.add("f", w, lambda ids: fc.m.ext(fc.m.type("f", w), "Step", *ids), [("f", w, bb), ("f", w, ab)],
                       bits_of_float(0.0 if a < b else 1.0, w))
                for name, fn in (("FOrdLessThan", lambda x, y: x < y), ("FOrdEqual", lambda x, y: x == y),
                                 ("FOrdGreaterThanEqual", lambda x, y: x >= y), ("FUnordNotEqual", lambda x, y: x != y)):
                    fc.add("b", w, lambda ids, name=name: fc.m.op(fc.m.type("b"), "Op" + name, *ids),
                           [("f", w, ab), ("f", w, bb)], int(fn(a, b)))
            fc.add("f", w, lambda ids: fc.m.ext(fc.m.type("f", w), "FClamp", *ids),
                   [("f", w, ab), ("f", w, bits_of_float(-1.0, w)), ("f", w, bits_of_float(2.0, w))],
                   bits_of_float(min(max(a, -1.0), 2.0), w))
        fc.write(fam)
        # Conversions to and from integers and between float widths.
        fc = FoldCase("float_convert_%d" % w, "OpConvertFToS, OpConvertFToU, OpConvertSToF, OpConvertUToF and OpFConvert "
                      "with %d-bit floats, inside the ranges SPIR-V defines, folded and at run time." % w)
        for a in vals:
            ab = bits_of_float(a, w)
            fc.add("i", 32, lambda ids: fc.m.op(fc.m.type("i", 32), "OpConvertFToS", *ids), [("f", w, ab)], int(a) & mask(32))
            if a >= 0:
                fc.add("u", 32, lambda ids: fc.m.op(fc.m.type("u", 32), "OpConvertFToU", *ids), [("f", w, ab)], int(a))
            for dst in (16, 32, 64):
                if dst != w:
                    fc.add("f", dst, lambda ids, dst=dst: fc.m.op(fc.m.type("f", dst), "OpFConvert", *ids), [("f", w, ab)],
                           round_fraction(Fraction(a), dst))
        for v in (7, 1 << 24 | 1, 0xFFFFFFFF, 0x80000001, 12345):
            fc.add("f", w, lambda ids: fc.m.op(fc.m.type("f", w), "OpConvertUToF", *ids), [("u", 32, v)],
                   round_fraction(Fraction(v), w))
            fc.add("f", w, lambda ids: fc.m.op(fc.m.type("f", w), "OpConvertSToF", *ids), [("i", 32, v)],
                   round_fraction(Fraction(signed(v, 32)), w))
        fc.write(fam)
        # ldexp with every exponent width, exponents of both signs.
        fc = FoldCase("ldexp_f%d" % w, "GLSL.std.450 Ldexp on %d-bit floats with 8-, 16-, 32- and 64-bit exponents, "
                      "negative and positive, folded and at run time (exact: results stay normal)." % w)
        for ew in (8, 16, 32, 64):
            for a, e in zip(vals, (-3, 4, -1, 7, 2, -5, 1, -8)):
                fc.add("f", w, lambda ids, ew=ew: fc.m.ext(fc.m.type("f", w), "Ldexp", *ids),
                       [("f", w, bits_of_float(a, w)), ("i", ew, e & mask(ew))], bits_of_float(math.ldexp(a, e), w))
        fc.lines.append("skip_on lavapipe llvmpipe (Mesa 22.3) crashes (SIGSEGV) creating a pipeline with "
                        "Ldexp whose exponent is not 32-bit (std450_float/ldexp covers 32-bit exponents there)")
        fc.write(fam)
        # Operations a driver may round: checked within the Vulkan bound, and bit for bit between
        # folded and run-time results on vksim.
        inexact_unary = {"Sqrt": math.sqrt, "Exp": math.exp, "Exp2": lambda x: 2.0 ** x, "Log": math.log,
                         "Log2": math.log2, "InverseSqrt": lambda x: 1 / math.sqrt(x)}
        if w != 64:
            inexact_unary.update({"Sin": math.sin, "Cos": math.cos, "Tan": math.tan, "Atan": math.atan,
                                  "Sinh": math.sinh, "Cosh": math.cosh, "Tanh": math.tanh, "Asinh": math.asinh,
                                  "Radians": math.radians, "Degrees": math.degrees})
        if w == 64:
            inexact_unary = {"Sqrt": math.sqrt, "InverseSqrt": lambda x: 1 / math.sqrt(x)}
        fc = FoldCase("inexact_%d" % w, "GLSL.std.450 %s, Pow, Atan2, FMix, Fma and OpFDiv on %d-bit floats: within "
                      "the Vulkan bounds, and on vksim folded and run-time results are the same bits."
                      % (", ".join(sorted(inexact_unary)), w))
        pos = [0.5, 1.5, 2.25, 0.75]
        for name, fn in sorted(inexact_unary.items()):
            for a in pos:
                a = float_of_bits(bits_of_float(a, w), w)
                fc.add("f", w, lambda ids, name=name: fc.m.ext(fc.m.type("f", w), name, *ids), [("f", w, bits_of_float(a, w))],
                       fbits(fn(a), w), exact=False)
        for a, b in zip(pos, pos[1:] + pos[:1]):
            ops = [("OpFDiv", None, lambda x, y: x / y)]
            if w != 64:
                ops += [("Pow", "ext", lambda x, y: x ** y), ("Atan2", "ext", math.atan2)]
            for name, kind, fn in ops:
                if kind:
                    build = lambda ids, name=name: fc.m.ext(fc.m.type("f", w), name, *ids)
                else:
                    build = lambda ids, name=name: fc.m.op(fc.m.type("f", w), name, *ids)
                fc.add("f", w, build, [("f", w, bits_of_float(a, w)), ("f", w, bits_of_float(b, w))], fbits(fn(a, b), w), exact=False)
            fc.add("f", w, lambda ids: fc.m.ext(fc.m.type("f", w), "FMix", *ids),
                   [("f", w, bits_of_float(a, w)), ("f", w, bits_of_float(b, w)), ("f", w, bits_of_float(0.25, w))],
                   fbits(a * 0.75 + b * 0.25, w), exact=False)
            fc.add("f", w, lambda ids: fc.m.ext(fc.m.type("f", w), "Fma", *ids),
                   [("f", w, bits_of_float(a, w)), ("f", w, bits_of_float(b, w)), ("f", w, bits_of_float(0.1, w))],
                   fbits(a * b + float_of_bits(bits_of_float(0.1, w), w), w), exact=False)
        fc.write(fam, tolerance={16: "ulp=4 abs=0.0078125", 32: "ulp=8 abs=0.0005", 64: "ulp=8"}[w])
    fc = FoldCase("quantize_to_f16", "OpQuantizeToF16 on floats inside half's normal range, folded and at run time.")
    for v in (1.0 / 3.0, 1000.1, -2.5, 0.1, 65504.0):
        b = bits_of_float(v, 32)
        q = float_of_bits(bits_of_float(float_of_bits(b, 32), 16), 16)
        fc.add("f", 32, lambda ids: fc.m.op(fc.m.type("f", 32), "OpQuantizeToF16", *ids), [("f", 32, b)], bits_of_float(q, 32))
    fc.write(fam)


def composite_folding(fam):
    for w in (16, 32, 64):
        fc = FoldCase("composite_u%d" % w, "OpVectorShuffle, OpCompositeExtract, OpCompositeInsert, OpSelect, OpDot and "
                      "OpVectorTimesScalar on %d-bit vectors, folded and at run time." % w)
        m = fc.m
        v4 = m.type("u", w, 4)
        a = [0x11 * (k + 1) for k in range(4)]
        b = [mask(w) - k for k in range(4)]

        def vec(ids):
            return m.op(v4, "OpCompositeConstruct", *ids)

        for k in range(4):
            fc.add("u", w, lambda ids, k=k: m.op(m.type("u", w), "OpCompositeExtract",
                                                m.op(v4, "OpVectorShuffle", vec(ids[:4]), vec(ids[4:]), 7, 0, 5, 2), k),
                   [("u", w, x) for x in a + b], [b[3], a[0], b[1], a[2]][k])
            fc.add("u", w, lambda ids, k=k: m.op(m.type("u", w), "OpCompositeExtract",
                                                m.op(v4, "OpCompositeInsert", ids[4], vec(ids[:4]), 1), k),
                   [("u", w, x) for x in a] + [("u", w, 0x5A)], [a[0], 0x5A, a[2], a[3]][k])
        ft = m.type("f", w, 3)
        fa, fb = [1.5, -2.0, 0.25], [4.0, 0.5, -8.0]
        fc.add("f", w, lambda ids: m.op(m.type("f", w), "OpDot", m.op(ft, "OpCompositeConstruct", *ids[:3]),
                                        m.op(ft, "OpCompositeConstruct", *ids[3:])),
               [("f", w, bits_of_float(x, w)) for x in fa + fb], bits_of_float(sum(x * y for x, y in zip(fa, fb)), w))
        for k in range(3):
            fc.add("f", w, lambda ids, k=k: m.op(m.type("f", w), "OpCompositeExtract",
                                                m.op(ft, "OpVectorTimesScalar", m.op(ft, "OpCompositeConstruct", *ids[:3]), ids[3]), k),
                   [("f", w, bits_of_float(x, w)) for x in fa + [3.0]], bits_of_float(fa[k] * 3.0, w))
        fc.write(fam)


def vksim_defined(fam):
    """vksim's definitions of what SPIR-V leaves undefined, folded and at run time alike."""
    for w in (32, 64, 16):
        fc = FoldCase("fold_vksim_defined_%d" % w, "vksim's results for %d-bit division by zero, INT_MIN / -1, "
                      "shifts by the width or more and float-to-int overflow are the same folded and at run time "
                      "(simt/scalar_semantics.h)." % w)
        fc.lines.append("vksim_only SPIR-V leaves these results undefined; vksim defines them")
        top = 1 << (w - 1)
        for a in (7, top, mask(w)):
            fc.add("u", w, lambda ids: fc.m.op(fc.m.type("u", w), "OpUDiv", *ids), [("u", w, a), ("u", w, 0)], mask(w))
            fc.add("u", w, lambda ids: fc.m.op(fc.m.type("u", w), "OpUMod", *ids), [("u", w, a), ("u", w, 0)], a)
            fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpSDiv", *ids), [("i", w, a), ("i", w, 0)], mask(w))
            fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpSRem", *ids), [("i", w, a), ("i", w, 0)], a)
            fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpSMod", *ids), [("i", w, a), ("i", w, 0)], a)
        fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpSDiv", *ids), [("i", w, top), ("i", w, mask(w))], top)
        fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpSRem", *ids), [("i", w, top), ("i", w, mask(w))], 0)
        for s in (w, w + 1, 2 * w - 1):
            fc.add("u", w, lambda ids: fc.m.op(fc.m.type("u", w), "OpShiftLeftLogical", *ids), [("u", w, 7), ("u", w, s)], 0)
            fc.add("u", w, lambda ids: fc.m.op(fc.m.type("u", w), "OpShiftRightLogical", *ids), [("u", w, mask(w)), ("u", w, s)], 0)
            fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpShiftRightArithmetic", *ids), [("i", w, top | 5), ("u", w, s)],
                   mask(w))
            fc.add("i", w, lambda ids: fc.m.op(fc.m.type("i", w), "OpShiftRightArithmetic", *ids), [("i", w, 5), ("u", w, s)], 0)
        if w == 32:
            for v, s, u in ((3e9, (1 << 31) - 1, 3000000000), (-3e9, 1 << 31, 0), (-5.0, -5 & mask(32), 0),
                            (5e9, (1 << 31) - 1, (1 << 32) - 1)):
                b = bits_of_float(v, 32)
                fc.add("i", 32, lambda ids: fc.m.op(fc.m.type("i", 32), "OpConvertFToS", *ids), [("f", 32, b)], s)
                fc.add("u", 32, lambda ids: fc.m.op(fc.m.type("u", 32), "OpConvertFToU", *ids), [("f", 32, b)], u)
            fc.add("f", 32, lambda ids: fc.m.op(fc.m.type("f", 32), "OpQuantizeToF16", *ids), [("f", 32, bits_of_float(1e-6, 32))], 0)
            fc.add("f", 32, lambda ids: fc.m.op(fc.m.type("f", 32), "OpQuantizeToF16", *ids), [("f", 32, bits_of_float(-1e-6, 32))],
                   1 << 31)
        fc.write(fam)


if __name__ == "__main__":
    bitcast_family()
    clean_family("folding", GEN)
    integer_folding("folding")
    float_folding("folding")
    composite_folding("folding")
    vksim_defined("folding")
