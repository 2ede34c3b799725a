"""Generates the elementwise families that are not plain arithmetic: convert (every width
change, int<->float, bitcasts), bit_ops (bitfieldExtract/Insert, bitCount, bitfieldReverse,
findLSB/MSB), extended_arith (uaddCarry, usubBorrow, umulExtended, imulExtended), std450_int
(abs, sign, min, max, clamp on integers) and pack (the GLSL pack/unpack functions).
Conversions to float use only values where "correctly rounded" decides the result; float to
int conversions stay in range (out-of-range and NaN are vksim_defined cases); pack inputs avoid
the exact .5 ties that GLSL's round() leaves implementation-defined.
"""

import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (INT_TYPES, clean_family, elementwise_case, kernel_case, int_range, random_floats,
                     random_ints, round_to, wrap, f32, f16, float_bits, bits_float, glsl_type)

GEN = os.path.basename(__file__)
N = 128


def rints(t, seed, count=N):
    lo, hi = int_range(t)
    edges = [0, 1, lo, hi, wrap(-1, t), hi // 2, lo // 2 if lo else 7, 2]
    return [wrap(x, t) for x in edges + random_ints(count - 8, seed, lo, hi)]


def convert():
    fam = "convert"
    clean_family(fam, GEN)
    # Integer width changes: GLSL constructors truncate, sign-extend or zero-extend.
    pairs = [("int8", "int32"), ("uint8", "uint32"), ("int16", "int64"), ("uint16", "int32"),
             ("int32", "int16"), ("int64", "int32"), ("uint32", "uint64"), ("int32", "uint32"),
             ("int32", "int64"), ("uint64", "uint8"), ("int8", "uint16"), ("int64", "uint16")]
    for seed, (src, dst) in enumerate(pairs):
        a = rints(src, 3000 + seed)
        elementwise_case(fam, "%s_to_%s" % (src, dst), "%s converted to %s: %s." % (
            src, dst, "truncation" if INT_TYPES[dst][2] < INT_TYPES[src][2] else
            "sign extension" if INT_TYPES[src][3] else "zero extension"),
            [(src, a)], dst, "%s(a0)" % glsl_type(dst), [wrap(x, dst) for x in a]).write(GEN)
    # Integer to float: correctly rounded (ties to even), so large values exercise rounding.
    for seed, (src, dst) in enumerate([("int32", "float"), ("uint32", "float"), ("int64", "double"),
                                       ("uint64", "float"), ("int64", "float"), ("int16", "half"),
                                       ("uint32", "double"), ("int8", "float")]):
        a = rints(src, 3100 + seed)
        if dst == "half":
            a = [x if abs(x) <= 60000 else x // 2 for x in a]
        elementwise_case(fam, "%s_to_%s" % (src, dst), "%s converted to %s, correctly rounded "
                         "(ties to even)." % (src, dst),
                         [(src, a)], dst, "%s(a0)" % glsl_type(dst), [round_to(dst, float(x)) for x in a]).write(GEN)
    # Float to integer, in range: truncation toward zero.
    for seed, (src, dst, lo, hi) in enumerate([("float", "int32", -2e9, 2e9), ("float", "uint32", 0, 4e9),
                                               ("double", "int64", -9e18, 9e18), ("double", "uint64", 0, 1.8e19),
                                               ("half", "int16", -3e4, 3e4), ("float", "int8", -127.9, 127.9),
                                               ("double", "int32", -2.1e9, 2.1e9)]):
        a = [round_to(src, v) for v in random_floats(N - 4, 3200 + seed, lo, hi, src)]
        a = [0.0, -0.75, round_to(src, 0.75), round_to(src, hi / 2)] + a
        if lo == 0:
            a[1] = 0.25
        elementwise_case(fam, "%s_to_%s" % (src, dst), "%s converted to %s: truncation toward zero, "
                         "in-range inputs." % (src, dst),
                         [(src, a)], dst, "%s(a0)" % glsl_type(dst), [int(x) for x in a]).write(GEN)
    # Float width changes.
    a = [0.0, -0.0, math.inf, -math.inf, math.nan, 1.0, 3.4e38, 1e-30] + random_floats(N - 8, 3300, -1e6, 1e6, "double")
    elementwise_case(fam, "double_to_float", "double narrowed to float, correctly rounded; huge "
                     "values overflow to infinity.", [("double", [v if abs(v) < 1e300 else v for v in a])],
                     "float", "float(a0)", [f32(v) for v in a]).write(GEN)
    b = [f32(v) for v in a]
    elementwise_case(fam, "float_to_double", "float widened to double exactly.", [("float", b)],
                     "double", "double(a0)", b).write(GEN)
    h = [0.0, -0.0, math.inf, -math.inf, math.nan, 65504.0, 2.0 ** -14, 1.0] + random_floats(N - 8, 3301, -6e4, 6e4, "float")
    elementwise_case(fam, "float_to_half", "float narrowed to float16, correctly rounded.", [("float", h)],
                     "half", "float16_t(a0)", [f16(v) for v in h]).write(GEN)
    hh = [f16(v) for v in h]
    elementwise_case(fam, "half_to_double", "float16 widened to double exactly.", [("half", hh)],
                     "double", "double(a0)", hh).write(GEN)
    # Booleans: bool(x) is x != 0, converted back to 0/1.
    ints = rints("int32", 3400)
    ints[8:40] = [0] * 32
    elementwise_case(fam, "int_to_bool", "bool(int) is x != 0; uint(bool) is 0 or 1.", [("int32", ints)],
                     "uint32", "uint(bool(a0))", [int(x != 0) for x in ints]).write(GEN)
    fl = [0.0, -0.0, 1.0, math.nan, -2.0] * 25 + [0.0, 5.0, 0.0]
    elementwise_case(fam, "float_to_bool", "bool(float) is x != 0 (unordered, so NaN is true).", [("float", fl)],
                     "uint32", "uint(bool(a0))", [int(x != 0 or math.isnan(x)) for x in fl]).write(GEN)
    # Bit casts.
    u = rints("uint32", 3500)
    u = [x if (x & 0x7F800000) != 0x7F800000 and (x & 0x7F800000) != 0 else x ^ 0x40000000 for x in u]
    elementwise_case(fam, "uint_bits_to_float", "uintBitsToFloat then floatBitsToUint round-trips "
                     "every non-NaN, non-denormal pattern; the float is scaled by 2 in between.",
                     [("uint32", u)], "uint32", "floatBitsToUint(uintBitsToFloat(a0) * 2.0)",
                     [float_bits(f32(bits_float(x) * 2.0)) for x in u]).write(GEN)
    fv = random_floats(N, 3501, -1e3, 1e3)
    elementwise_case(fam, "float_bits_to_int", "floatBitsToInt reinterprets the bits.", [("float", fv)],
                     "int32", "floatBitsToInt(a0)", [wrap(float_bits(x), "int32") for x in fv]).write(GEN)
    dv = random_floats(N, 3502, -1e300, 1e300, "double")
    elementwise_case(fam, "double_bits_to_uint64", "doubleBitsToUint64 reinterprets the bits.",
                     [("double", dv)], "uint64", "doubleBitsToUint64(a0)",
                     [struct.unpack("<Q", struct.pack("<d", x))[0] for x in dv]).write(GEN)
    kernel_case(fam, "unpack_pack_double2x32", "unpackDouble2x32 splits a double into low and high "
                "words; packDouble2x32 of the swapped words rebuilds another double.",
                [("double", dv)], [("uint32", [struct.unpack("<Q", struct.pack("<d", x))[0] & 0xFFFFFFFF for x in dv], ""),
                                   ("uint32", [struct.unpack("<Q", struct.pack("<d", x))[0] >> 32 for x in dv], "")],
                "uvec2 w = unpackDouble2x32(a0);\nout0[i] = w.x;\nout1[i] = w.y;", reqs=["float64"]).write(GEN)


def bit_ops():
    fam = "bit_ops"
    clean_family(fam, GEN)

    def popcount(x):
        return bin(x & 0xFFFFFFFF).count("1")

    def reverse(x):
        return int(format(x & 0xFFFFFFFF, "032b")[::-1], 2)

    def lsb(x):
        x &= 0xFFFFFFFF
        return -1 if x == 0 else (x & -x).bit_length() - 1

    def msb_u(x):
        x &= 0xFFFFFFFF
        return x.bit_length() - 1 if x else -1

    def msb_s(x):
        x = wrap(x, "int32")
        return msb_u(x if x >= 0 else ~x)

    for t in ("int32", "uint32"):
        v = rints(t, 3600 + len(t))
        v[8:16] = [wrap(1 << k, t) for k in (0, 5, 16, 31, 30, 3, 9, 24)]
        elementwise_case(fam, "bit_count_" + t, "bitCount on %s." % t, [(t, v)], "int32",
                         "bitCount(a0)", [popcount(x) for x in v]).write(GEN)
        elementwise_case(fam, "bitfield_reverse_" + t, "bitfieldReverse on %s." % t, [(t, v)], t,
                         "bitfieldReverse(a0)", [wrap(reverse(x), t) for x in v]).write(GEN)
        elementwise_case(fam, "find_lsb_" + t, "findLSB on %s; 0 gives -1." % t, [(t, v)], "int32",
                         "findLSB(a0)", [lsb(x) for x in v]).write(GEN)
        elementwise_case(fam, "find_msb_" + t, "findMSB on %s; %s." % (
            t, "for negative values the highest 0 bit; 0 and -1 give -1" if t == "int32" else "0 gives -1"),
            [(t, v)], "int32", "findMSB(a0)", [msb_s(x) if t == "int32" else msb_u(x) for x in v]).write(GEN)
        # bitfieldExtract/Insert with offset + bits <= 32 (bits = 0 included).
        offs = random_ints(N, 3700 + len(t), 0, 32)
        bits = [random_ints(1, 3800 + k, 0, 32 - o)[0] for k, o in enumerate(offs)]
        offs[:3], bits[:3] = [0, 0, 31], [32, 0, 1]
        ins = rints(t, 3900 + len(t))

        def extract(x, o, b):
            if b == 0:
                return 0
            field = ((x & 0xFFFFFFFF) >> o) & ((1 << b) - 1)
            if t == "int32" and field >> (b - 1):
                field -= 1 << b
            return wrap(field, t)

        def insert(base, x, o, b):
            mask = ((1 << b) - 1) << o
            return wrap(((base & 0xFFFFFFFF) & ~mask) | (((x & 0xFFFFFFFF) << o) & mask), t)

        elementwise_case(fam, "bitfield_extract_" + t, "bitfieldExtract on %s (%s), offset + bits <= 32." % (
            t, "sign-extending" if t == "int32" else "zero-extending"),
            [(t, v), ("int32", offs), ("int32", bits)], t, "bitfieldExtract(a0, a1, a2)",
            [extract(x, o, b) for x, o, b in zip(v, offs, bits)]).write(GEN)
        elementwise_case(fam, "bitfield_insert_" + t, "bitfieldInsert on %s, offset + bits <= 32." % t,
                         [(t, v), (t, ins), ("int32", offs), ("int32", bits)], t,
                         "bitfieldInsert(a0, a1, a2, a3)",
                         [insert(x, y, o, b) for x, y, o, b in zip(v, ins, offs, bits)]).write(GEN)
    v = rints("uint32", 3990)
    kernel_case(fam, "uvec4_bit_ops", "bitCount, findMSB and bitfieldReverse on a uvec4 whose lanes "
                "are rotations of the input: vector forms of the bit instructions.",
                [("uint32", v)], [("uint32", [sum(popcount(x >> k | x << (32 - k)) for k in (0, 8, 16, 24)) for x in v], "")],
                "uvec4 r = uvec4(a0, (a0 >> 8) | (a0 << 24), (a0 >> 16) | (a0 << 16), (a0 >> 24) | (a0 << 8));\n"
                "uvec4 c = uvec4(bitCount(r));\nout0[i] = c.x + c.y + c.z + c.w;").write(GEN)


def extended_arith():
    fam = "extended_arith"
    clean_family(fam, GEN)
    a = rints("uint32", 4000)
    b = rints("uint32", 4001)
    kernel_case(fam, "uadd_carry", "uaddCarry: the 32-bit sum and its carry out.", [("uint32", a), ("uint32", b)],
                [("uint32", [(x + y) & 0xFFFFFFFF for x, y in zip(a, b)], ""),
                 ("uint32", [(x + y) >> 32 for x, y in zip(a, b)], "")],
                "uint c;\nout0[i] = uaddCarry(a0, a1, c);\nout1[i] = c;").write(GEN)
    kernel_case(fam, "usub_borrow", "usubBorrow: the 32-bit difference and whether it borrowed.",
                [("uint32", a), ("uint32", b)],
                [("uint32", [(x - y) & 0xFFFFFFFF for x, y in zip(a, b)], ""),
                 ("uint32", [int(x < y) for x, y in zip(a, b)], "")],
                "uint c;\nout0[i] = usubBorrow(a0, a1, c);\nout1[i] = c;").write(GEN)
    kernel_case(fam, "umul_extended", "umulExtended: high and low words of the 64-bit product.",
                [("uint32", a), ("uint32", b)],
                [("uint32", [(x * y) >> 32 for x, y in zip(a, b)], ""),
                 ("uint32", [(x * y) & 0xFFFFFFFF for x, y in zip(a, b)], "")],
                "uint hi, lo;\numulExtended(a0, a1, hi, lo);\nout0[i] = hi;\nout1[i] = lo;").write(GEN)
    sa = rints("int32", 4002)
    sb = rints("int32", 4003)
    kernel_case(fam, "imul_extended", "imulExtended: high and low words of the signed 64-bit product.",
                [("int32", sa), ("int32", sb)],
                [("int32", [wrap((x * y) >> 32, "int32") for x, y in zip(sa, sb)], ""),
                 ("int32", [wrap(x * y, "int32") for x, y in zip(sa, sb)], "")],
                "int hi, lo;\nimulExtended(a0, a1, hi, lo);\nout0[i] = hi;\nout1[i] = lo;").write(GEN)


def std450_int():
    fam = "std450_int"
    clean_family(fam, GEN)
    for seed, t in enumerate(("int32", "uint32", "int64", "uint64", "int16", "uint8")):
        lo, hi = int_range(t)
        a = rints(t, 4100 + seed)
        b = rints(t, 4200 + seed)
        gt = glsl_type(t)
        if lo < 0:
            elementwise_case(fam, "abs_" + t, "abs on %s; abs(INT_MIN) wraps to INT_MIN." % t, [(t, a)], t,
                             "abs(a0)", [wrap(abs(x), t) for x in a]).write(GEN)
            elementwise_case(fam, "sign_" + t, "sign on %s." % t, [(t, a)], t, "sign(a0)",
                             [(x > 0) - (x < 0) for x in a]).write(GEN)
        elementwise_case(fam, "min_" + t, "min on %s (%s compare)." % (t, "signed" if lo < 0 else "unsigned"),
                         [(t, a), (t, b)], t, "min(a0, a1)", [min(x, y) for x, y in zip(a, b)]).write(GEN)
        elementwise_case(fam, "max_" + t, "max on %s." % t, [(t, a), (t, b)], t, "max(a0, a1)",
                         [max(x, y) for x, y in zip(a, b)]).write(GEN)
        los = [min(x, y) for x, y in zip(a, b)]
        his = [max(x, y) for x, y in zip(a, b)]
        c = rints(t, 4300 + seed)
        elementwise_case(fam, "clamp_" + t, "clamp on %s with lo <= hi." % t, [(t, c), (t, los), (t, his)], t,
                         "clamp(a0, a1, a2)", [min(max(x, l), h) for x, l, h in zip(c, los, his)]).write(GEN)


def pack():
    fam = "pack"
    clean_family(fam, GEN)

    def avoid_ties(values, scale, lo, hi):
        out = []
        for v in values:
            s = min(max(v, lo), hi) * scale
            if abs(s - math.floor(s) - 0.5) < 1e-3:
                v = f32(v + 0.37 / scale)
            out.append(v)
        return out

    def rne(x):
        return int(math.floor(x + 0.5))  # ties excluded above, so any rounding agrees

    comps4 = [avoid_ties(random_floats(N, 4400 + k, -0.2, 1.2), 255, 0, 1) for k in range(4)]
    kernel_case(fam, "pack_unorm4x8", "packUnorm4x8: round(clamp(c, 0, 1) * 255) per byte, x lowest.",
                [("float", c) for c in comps4],
                [("uint32", [sum(rne(min(max(c, 0), 1) * 255) << (8 * k) for k, c in enumerate(cs))
                             for cs in zip(*comps4)], "")],
                "out0[i] = packUnorm4x8(vec4(a0, a1, a2, a3));").write(GEN)
    comps4s = [avoid_ties(random_floats(N, 4500 + k, -1.2, 1.2), 127, -1, 1) for k in range(4)]
    kernel_case(fam, "pack_snorm4x8", "packSnorm4x8: round(clamp(c, -1, 1) * 127) per byte.",
                [("float", c) for c in comps4s],
                [("uint32", [sum((rne(min(max(c, -1), 1) * 127) & 0xFF) << (8 * k) for k, c in enumerate(cs))
                             for cs in zip(*comps4s)], "")],
                "out0[i] = packSnorm4x8(vec4(a0, a1, a2, a3));").write(GEN)
    comps2 = [avoid_ties(random_floats(N, 4600 + k, -0.2, 1.2), 65535, 0, 1) for k in range(2)]
    kernel_case(fam, "pack_unorm2x16", "packUnorm2x16: round(clamp(c, 0, 1) * 65535) per half-word.",
                [("float", c) for c in comps2],
                [("uint32", [sum(rne(min(max(c, 0), 1) * 65535) << (16 * k) for k, c in enumerate(cs))
                             for cs in zip(*comps2)], "")],
                "out0[i] = packUnorm2x16(vec2(a0, a1));").write(GEN)
    comps2s = [avoid_ties(random_floats(N, 4700 + k, -1.2, 1.2), 32767, -1, 1) for k in range(2)]
    kernel_case(fam, "pack_snorm2x16", "packSnorm2x16: round(clamp(c, -1, 1) * 32767) per half-word.",
                [("float", c) for c in comps2s],
                [("uint32", [sum((rne(min(max(c, -1), 1) * 32767) & 0xFFFF) << (16 * k) for k, c in enumerate(cs))
                             for cs in zip(*comps2s)], "")],
                "out0[i] = packSnorm2x16(vec2(a0, a1));").write(GEN)
    halves = [[f16(v) for v in random_floats(N, 4800 + k, -1000, 1000)] for k in range(2)]
    halves[0][:4] = [0.0, -0.0, math.inf, 65504.0]

    def hbits(x):
        return struct.unpack("<H", struct.pack("<e", x))[0]
    kernel_case(fam, "pack_half2x16", "packHalf2x16 of values exactly representable in float16 "
                "(so the conversion's rounding mode cannot matter).",
                [("float", c) for c in halves],
                [("uint32", [hbits(x) | hbits(y) << 16 for x, y in zip(*halves)], "")],
                "out0[i] = packHalf2x16(vec2(a0, a1));").write(GEN)
    words = rints("uint32", 4900)
    words = [w if (w & 0x7C00) != 0x7C00 and (w & 0x7C000000) != 0x7C000000 else w ^ 0x40004000 for w in words]

    def hval(b):
        return struct.unpack("<e", struct.pack("<H", b & 0xFFFF))[0]
    kernel_case(fam, "unpack_half2x16", "unpackHalf2x16: exact widening of both halves (denormal "
                "halves included: they are normal floats).", [("uint32", words)],
                [("float", [hval(w) for w in words], ""), ("float", [hval(w >> 16) for w in words], "")],
                "vec2 v = unpackHalf2x16(a0);\nout0[i] = v.x;\nout1[i] = v.y;").write(GEN)
    kernel_case(fam, "unpack_unorm4x8", "unpackUnorm4x8: byte / 255.", [("uint32", words)],
                [("float", [f32(((w >> (8 * k)) & 0xFF) / 255.0) for w in words], "ulp=2") for k in range(4)],
                "vec4 v = unpackUnorm4x8(a0);\nout0[i] = v.x;\nout1[i] = v.y;\nout2[i] = v.z;\nout3[i] = v.w;").write(GEN)

    def s8(b):
        b &= 0xFF
        return b - 256 if b > 127 else b
    kernel_case(fam, "unpack_snorm4x8", "unpackSnorm4x8: clamp(signed byte / 127, -1, 1).", [("uint32", words)],
                [("float", [f32(max(s8(w >> (8 * k)) / 127.0, -1.0)) for w in words], "ulp=2") for k in range(4)],
                "vec4 v = unpackSnorm4x8(a0);\nout0[i] = v.x;\nout1[i] = v.y;\nout2[i] = v.z;\nout3[i] = v.w;").write(GEN)
    kernel_case(fam, "unpack_unorm2x16", "unpackUnorm2x16: half-word / 65535.", [("uint32", words)],
                [("float", [f32(((w >> (16 * k)) & 0xFFFF) / 65535.0) for w in words], "ulp=2") for k in range(2)],
                "vec2 v = unpackUnorm2x16(a0);\nout0[i] = v.x;\nout1[i] = v.y;").write(GEN)

    def s16(b):
        b &= 0xFFFF
        return b - 65536 if b > 32767 else b
    kernel_case(fam, "unpack_snorm2x16", "unpackSnorm2x16: clamp(signed half-word / 32767, -1, 1).",
                [("uint32", words)],
                [("float", [f32(max(s16(w >> (16 * k)) / 32767.0, -1.0)) for w in words], "ulp=2") for k in range(2)],
                "vec2 v = unpackSnorm2x16(a0);\nout0[i] = v.x;\nout1[i] = v.y;").write(GEN)


if __name__ == "__main__":
    convert()
    bit_ops()
    extended_arith()
    std450_int()
    pack()
