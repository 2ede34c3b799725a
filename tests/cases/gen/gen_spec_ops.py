"""Generates the spec_ops family: every opcode the SPIR-V specification allows in an
OpSpecConstantOp of a shader, at every integer width (8, 16, 32, 64) and every float width it
takes, on scalars and 2-component vectors, over specialization constants that the case sets to
values other than their defaults; plus OpSpecConstantComposite with an OpUndef member.

Each case's shader computes its expressions as specialization constants only (nothing is
evaluated at run time but the stores), so what it writes is what the driver folded at pipeline
creation. Expected values come from the Python references below, on the specialized values.
Operands stay inside what SPIR-V defines (no division by zero or INT_MIN / -1, shifts below the
width), so every conforming driver must agree.
"""

import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import Case, clean_family, random_ints
from spvasm import Module, signed, float_of_bits, bits_of_float

GEN = os.path.basename(__file__)
FAMILY = "spec_ops"
WIDTHS = (8, 16, 32, 64)


def mask(w):
    return (1 << w) - 1


def sdiv(a, b):
    q = abs(a) // abs(b)
    return q if (a < 0) == (b < 0) else -q


def srem(a, b):
    return a - sdiv(a, b) * b


def smod(a, b):
    r = srem(a, b)
    return r + b if r != 0 and (r < 0) != (b < 0) else r


# name: (arity, result is bool, reference on (a_bits, b_bits, width) -> bits, operand constraint)
BINARY = {
    "IAdd": lambda a, b, w: (a + b) & mask(w),
    "ISub": lambda a, b, w: (a - b) & mask(w),
    "IMul": lambda a, b, w: (a * b) & mask(w),
    "UDiv": lambda a, b, w: a // b,
    "SDiv": lambda a, b, w: sdiv(signed(a, w), signed(b, w)) & mask(w),
    "UMod": lambda a, b, w: a % b,
    "SRem": lambda a, b, w: srem(signed(a, w), signed(b, w)) & mask(w),
    "SMod": lambda a, b, w: smod(signed(a, w), signed(b, w)) & mask(w),
    "ShiftLeftLogical": lambda a, b, w: (a << b) & mask(w),
    "ShiftRightLogical": lambda a, b, w: a >> b,
    "ShiftRightArithmetic": lambda a, b, w: (signed(a, w) >> b) & mask(w),
    "BitwiseOr": lambda a, b, w: a | b,
    "BitwiseXor": lambda a, b, w: a ^ b,
    "BitwiseAnd": lambda a, b, w: a & b,
}
COMPARE = {
    "IEqual": lambda a, b, w: a == b,
    "INotEqual": lambda a, b, w: a != b,
    "ULessThan": lambda a, b, w: a < b,
    "SLessThan": lambda a, b, w: signed(a, w) < signed(b, w),
    "UGreaterThan": lambda a, b, w: a > b,
    "SGreaterThan": lambda a, b, w: signed(a, w) > signed(b, w),
    "ULessThanEqual": lambda a, b, w: a <= b,
    "SLessThanEqual": lambda a, b, w: signed(a, w) <= signed(b, w),
    "UGreaterThanEqual": lambda a, b, w: a >= b,
    "SGreaterThanEqual": lambda a, b, w: signed(a, w) >= signed(b, w),
}
UNARY = {
    "SNegate": lambda a, w: (-a) & mask(w),
    "Not": lambda a, w: (~a) & mask(w),
}
LOGICAL = {
    "LogicalOr": lambda a, b: a or b,
    "LogicalAnd": lambda a, b: a and b,
    "LogicalEqual": lambda a, b: a == b,
    "LogicalNotEqual": lambda a, b: a != b,
}


def operand_pairs(name, w, seed, count=6):
    """Specialized (a, b) values (bit patterns) inside what SPIR-V defines for the opcode."""
    a = [x & mask(w) for x in random_ints(count, seed, 0, mask(w))]
    b = [x & mask(w) for x in random_ints(count, seed + 1, 0, mask(w))]
    # Extremes and small values, so carries, signs and wrap-around show.
    a[:3] = [mask(w), 1 << (w - 1), 3]
    b[:3] = [1, mask(w), 5]
    for i in range(count):
        if name.startswith("Shift"):
            b[i] %= w
        if name in ("UDiv", "UMod", "SDiv", "SRem", "SMod"):
            if b[i] == 0:
                b[i] = 7
            if name in ("SDiv", "SRem", "SMod") and signed(a[i], w) == -(1 << (w - 1)) and signed(b[i], w) == -1:
                b[i] = 3
    if name in ("IEqual", "INotEqual", "ULessThanEqual", "SLessThanEqual", "UGreaterThanEqual", "SGreaterThanEqual"):
        b[count - 1] = a[count - 1]  # equal operands once
    return list(zip(a, b))


class SpecCase:
    """One case: specialization constants with ids from 10 on, results stored in order."""

    def __init__(self):
        self.m = Module()
        self.next_id = 10
        self.specs = []       # (id, case type, bits)
        self.stores = []      # (binding, kind, width, index)
        self.outputs = {}     # (kind, width) -> [binding, expected bits]

    def spec(self, kind, width, default, value):
        sid = self.next_id
        self.next_id += 1
        name = self.m.spec(kind, width, default, sid)
        self.specs.append((sid, "uint32" if kind == "b" else "uint%d" % width, int(value) if kind == "b" else value & mask(width)))
        return name

    def spec_vector(self, kind, width, defaults, values):
        parts = [self.spec(kind, width, d, v) for d, v in zip(defaults, values)]
        return parts[0] if len(parts) == 1 else self.m.spec_composite(kind, width, parts)

    def output(self, kind, width):
        store_kind, store_width = ("u", 32) if kind == "b" else (kind, width)
        key = (store_kind, store_width)
        if key not in self.outputs:
            self.outputs[key] = [None, []]
        return key

    def emit(self, kind, width, value, expected, count=1):
        """Stores a result (a bool becomes uint 0/1) and records its expected bits."""
        key = self.output(kind, width)
        self.stores.append((key, kind, width, value, count))
        self.outputs[key][1].extend(int(e) for e in expected)

    def write(self, name, description, lines=()):
        for key in sorted(self.outputs):
            self.outputs[key][0] = self.m.buffer(*key)
        offsets = {key: 0 for key in self.outputs}
        for key, kind, width, value, count in self.stores:
            binding = self.outputs[key][0]
            if kind == "b":
                one, zero = self.m.const("u", 32, 1), self.m.const("u", 32, 0)
                t = self.m.type("u", 32, count)
                if count > 1:
                    one = self.m.const_value("u", 32, [1] * count)
                    zero = self.m.const_value("u", 32, [0] * count)
                value = self.m.op(t, "OpSelect", value, one, zero)
            self.m.store(binding, key[0], key[1], offsets[key], value, count)
            offsets[key] += count
        c = Case(FAMILY, name, description).shader(self.m.text(), "spvasm")
        c.require(*self.m.requirements)
        for line in lines:
            c.line(line)
        c.line("dispatch 1 1 1")
        for sid, t, bits in self.specs:
            c.line("spec %d %s %d" % (sid, t, bits))
        for key in sorted(self.outputs):
            binding, expected = self.outputs[key]
            t = "uint%d" % key[1]
            c.buffer(binding, ["  %s fill(%d, 0)" % (t, len(expected))])
            c.expect(binding, ["  %s %s" % (t, " ".join(str(e) for e in expected))])
        c.write(GEN)


def integer_cases():
    seed = 100
    for w in WIDTHS:
        for kind in ("u", "i"):
            for name, fn in list(BINARY.items()) + list(COMPARE.items()):
                if kind == "i" and name not in ("IAdd", "SDiv", "SRem", "SMod", "ShiftRightArithmetic", "SLessThan"):
                    continue  # one signed spelling of the sign-sensitive opcodes is enough
                seed += 10
                sc = SpecCase()
                is_bool = name in COMPARE
                result_type = sc.m.type("b") if is_bool else sc.m.type(kind, w)
                pairs = operand_pairs(name, w, seed)
                for a, b in pairs:
                    x = sc.spec(kind, w, 0, a)
                    y = sc.spec(kind, w, 1, b)
                    sc.emit("b" if is_bool else kind, w, sc.m.spec_op(result_type, name, x, y), [fn(a, b, w)])
                # The same opcode on a 2-component vector.
                a2, b2 = pairs[3], pairs[4]
                vx = sc.spec_vector(kind, w, [0, 0], [a2[0], b2[0]])
                vy = sc.spec_vector(kind, w, [1, 1], [a2[1], b2[1]])
                vtype = sc.m.type("b", 32, 2) if is_bool else sc.m.type(kind, w, 2)
                sc.emit("b" if is_bool else kind, w, sc.m.spec_op(vtype, name, vx, vy),
                        [fn(a2[0], a2[1], w), fn(b2[0], b2[1], w)], 2)
                sc.write("%s_%s%d" % (name.lower(), kind, w),
                         "OpSpecConstantOp %s on %s%d specialization constants (scalars and a vector), "
                         "specialized to values other than their defaults." % (name, "uint" if kind == "u" else "int", w))
        for name, fn in UNARY.items():
            sc = SpecCase()
            values = [mask(w), 1 << (w - 1), 0, 1, 0x5A & mask(w)]
            for v in values:
                x = sc.spec("i", w, 7, v)
                sc.emit("i", w, sc.m.spec_op(sc.m.type("i", w), name, x), [fn(v, w)])
            sc.write("%s_i%d" % (name.lower(), w), "OpSpecConstantOp %s on int%d specialization constants "
                     "(all ones, the sign bit, 0, 1 and a pattern)." % (name, w))


def conversion_cases():
    values = {8: [0x80, 0x7F, 0xFF, 0x01], 16: [0x8000, 0x7FFF, 0xFFFF, 0x1234],
              32: [0x80000000, 0x7FFFFFFF, 0xFFFFFFFF, 0x12345678],
              64: [0x8000000000000000, 0x7FFFFFFFFFFFFFFF, 0xFFFFFFFFFFFFFFFF, 0x123456789ABCDEF0]}
    for src in WIDTHS:
        for dst in WIDTHS:
            if src == dst:
                continue
            for name in ("UConvert", "SConvert"):
                kind = "u" if name == "UConvert" else "i"
                sc = SpecCase()
                for v in values[src]:
                    x = sc.spec(kind, src, 0, v)
                    r = (v & mask(dst)) if name == "UConvert" else (signed(v, src) & mask(dst))
                    sc.emit(kind, dst, sc.m.spec_op(sc.m.type(kind, dst), name, x), [r])
                sc.write("%s_%d_to_%d" % (name.lower(), src, dst), "OpSpecConstantOp %s from %d-bit to %d-bit "
                         "specialization constants: sign bit, largest, all ones, a pattern." % (name, src, dst))
    floats = [1.5, -2.25, 65504.0, 1.0 / 3.0, 1e-3, -0.0]
    for src in (16, 32, 64):
        for dst in (16, 32, 64):
            if src == dst:
                continue
            sc = SpecCase()
            for v in floats:
                bits = bits_of_float(v, src)
                exact = float_of_bits(bits, src)
                x = sc.spec("f", src, bits_of_float(1.0, src), bits)
                sc.emit("f", dst, sc.m.spec_op(sc.m.type("f", dst), "FConvert", x), [bits_of_float(exact, dst)])
            sc.write("fconvert_%d_to_%d" % (src, dst), "OpSpecConstantOp FConvert from %d-bit to %d-bit floats "
                     "(rounded to nearest even when narrowing)." % (src, dst))
    sc = SpecCase()
    for v in (1.0 / 3.0, 70000.0, -1e-6, 2.0 ** -14, 0.1):
        bits = bits_of_float(v, 32)
        f = float_of_bits(bits, 32)
        try:
            q = float_of_bits(bits_of_float(f, 16), 16)
        except OverflowError:
            q = float("inf")
        if abs(q) < 2.0 ** -14:
            q = -0.0 if f < 0 else 0.0
        x = sc.spec("f", 32, bits_of_float(1.0, 32), bits)
        sc.emit("f", 32, sc.m.spec_op(sc.m.type("f", 32), "QuantizeToF16", x), [bits_of_float(q, 32)])
    sc.write("quantize_to_f16", "OpSpecConstantOp QuantizeToF16: rounding to half, overflow to infinity, "
             "values below half's normal range to a zero of their sign.")


def composite_cases():
    for w in WIDTHS:
        sc = SpecCase()
        a = [0x11 * (k + 1) & mask(w) for k in range(4)]
        b = [(mask(w) - k) for k in range(4)]
        va = sc.spec_vector("u", w, [0] * 4, a)
        vb = sc.spec_vector("u", w, [1] * 4, b)
        v4 = sc.m.type("u", w, 4)
        sc.emit("u", w, sc.m.spec_op(v4, "VectorShuffle", va, vb, 7, 0, 5, 2), [b[3], a[0], b[1], a[2]], 4)
        sc.emit("u", w, sc.m.spec_op(sc.m.type("u", w), "CompositeExtract", vb, 2), [b[2]])
        x = sc.spec("u", w, 9, 0x5A & mask(w))
        sc.emit("u", w, sc.m.spec_op(v4, "CompositeInsert", x, va, 1), [a[0], 0x5A & mask(w), a[2], a[3]], 4)
        cond = sc.spec("b", 32, 0, 1)
        sc.emit("u", w, sc.m.spec_op(v4, "Select", cond, vb, va), b, 4)
        sc.write("composite_u%d" % w, "OpSpecConstantOp VectorShuffle, CompositeExtract, CompositeInsert and "
                 "Select on 4-component %d-bit vectors built from specialization constants." % w,
                 ["skip_on lavapipe llvmpipe (Mesa 22.3) gives OpSpecConstantOp Select with a true scalar "
                  "condition and vector objects the second object"])
    sc = SpecCase()
    for name, fn in LOGICAL.items():
        for p, q in ((False, True), (True, True), (False, False), (True, False)):
            x = sc.spec("b", 32, not p, p)
            y = sc.spec("b", 32, not q, q)
            sc.emit("b", 32, sc.m.spec_op(sc.m.type("b"), name, x, y), [fn(p, q)])
    for p in (False, True):
        x = sc.spec("b", 32, not p, p)
        sc.emit("b", 32, sc.m.spec_op(sc.m.type("b"), "LogicalNot", x), [not p])
    sc.write("logical", "OpSpecConstantOp LogicalOr, LogicalAnd, LogicalEqual, LogicalNotEqual and LogicalNot "
             "on boolean specialization constants, each truth-table row.")
    # A composite with an OpUndef member: folding must not fail; the defined members are checked.
    for w in (16, 32, 64):
        sc = SpecCase()
        x = sc.spec("u", w, 3, 0x1234 & mask(w))
        undef = sc.m.undef(sc.m.type("u", w))
        v = sc.m.spec_composite("u", w, [x, undef, x])
        sc.emit("u", w, sc.m.spec_op(sc.m.type("u", w), "CompositeExtract", v, 2), [0x1234 & mask(w)])
        widened = sc.m.spec_op(sc.m.type("u", 64 if w != 64 else 32), "UConvert", x)
        sc.emit("u", 64 if w != 64 else 32, widened, [0x1234])
        sc.write("composite_with_undef_u%d" % w, "OpSpecConstantComposite with an OpUndef member (%d-bit), "
                 "and UConvert of the same specialization constant: both fold at pipeline creation." % w)


if __name__ == "__main__":
    clean_family(FAMILY, GEN)
    integer_cases()
    conversion_cases()
    composite_cases()
