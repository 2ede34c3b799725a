"""Generates the integer_dot family: the six integer dot-product instructions of SPIR-V 1.6
(SPV_KHR_integer_dot_product) - OpSDot, OpUDot, OpSUDot and the accumulating, saturating
OpSDotAccSat, OpUDotAccSat, OpSUDotAccSat - for every component width (8, 16, 32, 64) with every
result width at least as wide, on 2-, 3- and 4-component vectors, and on 32-bit integers holding
four packed 8-bit components (PackedVectorFormat4x8Bit), written as SPIR-V assembly.

The reference restates the specification: each component is sign-extended (signed operand:
both for SDot, the first for SUDot) or zero-extended to the result width, the products are
summed, and the AccSat forms add the accumulator saturating to the result's signed range (SDot,
SUDot) or unsigned range (UDot). A product or partial sum outside the result's range is
undefined, so the inputs are drawn (deterministically) until no lane has one; the accumulators
sit at and around the saturation limits and at random values.

One case per opcode and width pair: lane i reads components a[4i..4i+3], b[4i..4i+3] and writes
out[3i + N - 2] for N = 2, 3, 4 (packed: out[i]); AccSat cases read acc at the same slot.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import Case, clean_family, splitmix64, values_lines

GEN = os.path.basename(__file__)
FAM = "integer_dot"
LANES = 64
WIDTHS = (8, 16, 32, 64)
# opcode: (first operand signed, second operand signed, accumulator saturation or None)
OPS = {
    "OpSDot": (True, True, None),
    "OpUDot": (False, False, None),
    "OpSUDot": (True, False, None),
    "OpSDotAccSat": (True, True, "signed"),
    "OpUDotAccSat": (False, False, "unsigned"),
    "OpSUDotAccSat": (True, False, "signed"),
}


def as_signed(v, bits):
    v &= (1 << bits) - 1
    return v - (1 << bits) if v >> (bits - 1) else v


def extend(v, bits, signed):
    return as_signed(v, bits) if signed else v & ((1 << bits) - 1)


def result_range(bits, signed):
    return (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)


def partial_sums(a, b, w, sa, sb):
    """Every product and running sum of the 4-component dot product (exact integers)."""
    total, out = 0, []
    for x, y in zip(a, b):
        p = extend(x, w, sa) * extend(y, w, sb)
        total += p
        out += [p, total]
    return out


class Random:
    def __init__(self, seed):
        self.state = seed

    def next(self):
        self.state, value = splitmix64(self.state)
        return value

    def below(self, n):
        return self.next() % n


def draw_inputs(rng, w, result_bits, sa, sb, result_signed):
    """LANES x 4 components each of a and b: limits first, then random values of shrinking
    magnitude until every product and partial sum fits the result."""
    lo, hi = result_range(result_bits, result_signed)
    mask = (1 << w) - 1
    smin, smax, umax = 1 << (w - 1), (1 << (w - 1)) - 1, mask
    fixed = [
        ([0] * 4, [0] * 4),
        ([umax] * 4, [umax] * 4),      # -1 signed, the maximum unsigned
        ([smin] * 4, [smin] * 4),      # the most negative signed value
        ([smin] * 4, [smax] * 4),
        ([smax, 1, umax, 2], [umax, smin, 3, smax]),
        ([1, 2, 3, 4], [5, 6, 7, 8]),
    ]

    def fits(a, b):
        return all(lo <= s <= hi for s in partial_sums(a, b, w, sa, sb))

    a_all, b_all = [], []
    for lane in range(LANES):
        bits = w
        while True:
            if lane < len(fixed) and bits == w:
                a, b = fixed[lane]
            else:
                # Random bit patterns of `bits` bits, sign-extended half of the time.
                def one():
                    v = rng.next() & ((1 << bits) - 1)
                    if bits < w and rng.below(2):
                        v = (-v) & mask
                    return v
                a, b = [one() for _ in range(4)], [one() for _ in range(4)]
            if fits(a, b):
                break
            bits = max(1, bits - 1 if bits == w else bits - max(1, bits // 4))
        a_all += a
        b_all += b
    return a_all, b_all


def dot(a, b, n, w, sa, sb):
    return sum(extend(x, w, sa) * extend(y, w, sb) for x, y in zip(a[:n], b[:n]))


def accumulators(rng, dots, result_bits, signed):
    """An accumulator per dot product: at, just past and below the saturation limits, and random."""
    lo, hi = result_range(result_bits, signed)
    out = []
    for k, d in enumerate(dots):
        choice = k % 7
        if choice == 0:
            acc = hi - d          # reaches the maximum exactly
        elif choice == 1:
            acc = hi - d + 1      # one past: saturates
        elif choice == 2:
            acc = hi              # far past (unless d <= 0)
        elif choice == 3:
            acc = lo - d          # reaches the minimum exactly (0 for unsigned)
        elif choice == 4:
            acc = lo - d - 1      # one below: saturates at the minimum
        elif choice == 5:
            acc = lo
        else:
            acc = lo + rng.next() % (hi - lo + 1)
        out.append(min(max(acc, lo), hi))
    return out


def saturate(v, bits, signed):
    lo, hi = result_range(bits, signed)
    return min(max(v, lo), hi)


def module(op, w, result_bits, packed, accumulate):
    comp = "%%u%d" % w
    res = "%%u%d" % result_bits
    widths = sorted({32, result_bits} | (set() if packed else {w}))
    caps = ["Shader", "DotProduct", "DotProductInputAll", "DotProductInput4x8Bit", "DotProductInput4x8BitPacked"]
    for bits in widths:
        caps += {8: ["Int8", "StorageBuffer8BitAccess"], 16: ["Int16", "StorageBuffer16BitAccess"],
                 64: ["Int64"]}.get(bits, [])
    lines = ["OpCapability " + c for c in dict.fromkeys(caps)]
    buffers = [("in_a", w if not packed else 32), ("in_b", w if not packed else 32)]
    if accumulate:
        buffers.append(("in_acc", result_bits))
    buffers.append(("out", result_bits))
    lines += ["OpMemoryModel Logical GLSL450",
              "OpEntryPoint GLCompute %main \"main\" %gid " + " ".join("%" + n for n, _ in buffers),
              "OpExecutionMode %main LocalSize 64 1 1",
              "OpDecorate %gid BuiltIn GlobalInvocationId"]
    for bits in widths:
        lines += ["OpDecorate %%rt%d ArrayStride %d" % (bits, bits // 8), "OpMemberDecorate %%blk%d 0 Offset 0" % bits,
                  "OpDecorate %%blk%d Block" % bits]
    for k, (name, _) in enumerate(buffers):
        lines += ["OpDecorate %%%s DescriptorSet 0" % name, "OpDecorate %%%s Binding %d" % (name, k)]
    lines += ["%void = OpTypeVoid", "%fn_void = OpTypeFunction %void"]
    for bits in widths:
        lines += ["%%u%d = OpTypeInt %d 0" % (bits, bits)]
    lines += ["%v3u32 = OpTypeVector %u32 3", "%ptr_in_v3u32 = OpTypePointer Input %v3u32",
              "%gid = OpVariable %ptr_in_v3u32 Input"]
    for n in () if packed else (2, 3, 4):
        if (n, w) != (3, 32):  # %v3u32 is the invocation id's type, declared above
            lines.append("%%v%du%d = OpTypeVector %s %d" % (n, w, comp, n))
    for bits in widths:
        lines += ["%%rt%d = OpTypeRuntimeArray %%u%d" % (bits, bits), "%%blk%d = OpTypeStruct %%rt%d" % (bits, bits),
                  "%%ptr_blk%d = OpTypePointer StorageBuffer %%blk%d" % (bits, bits),
                  "%%ptr%d = OpTypePointer StorageBuffer %%u%d" % (bits, bits)]
    lines += ["%%c%d = OpConstant %%u32 %d" % (k, k) for k in range(5)]
    for name, bits in buffers:
        lines.append("%%%s = OpVariable %%ptr_blk%d StorageBuffer" % (name, bits))
    lines += ["%main = OpFunction %void None %fn_void", "%entry = OpLabel",
              "%gid_v = OpLoad %v3u32 %gid", "%idx = OpCompositeExtract %u32 %gid_v 0"]
    fmt = " PackedVectorFormat4x8Bit"
    if packed:
        lines += ["%pa_ptr = OpAccessChain %ptr32 %in_a %c0 %idx", "%pa = OpLoad %u32 %pa_ptr",
                  "%pb_ptr = OpAccessChain %ptr32 %in_b %c0 %idx", "%pb = OpLoad %u32 %pb_ptr"]
        acc = ""
        if accumulate:
            lines += ["%%acc_ptr = OpAccessChain %%ptr%d %%in_acc %%c0 %%idx" % result_bits,
                      "%%acc = OpLoad %s %%acc_ptr" % res]
            acc = " %acc"
        lines += ["%%r = %s %s %%pa %%pb%s%s" % (op, res, acc, fmt),
                  "%%o_ptr = OpAccessChain %%ptr%d %%out %%c0 %%idx" % result_bits, "OpStore %o_ptr %r"]
    else:
        lines += ["%base4 = OpIMul %u32 %idx %c4", "%base3 = OpIMul %u32 %idx %c3"]
        for k in range(4):
            lines += ["%%i%d = OpIAdd %%u32 %%base4 %%c%d" % (k, k)]
            for v in ("a", "b"):
                lines += ["%%%s%d_ptr = OpAccessChain %%ptr%d %%in_%s %%c0 %%i%d" % (v, k, w, v, k),
                          "%%%s%d = OpLoad %s %%%s%d_ptr" % (v, k, comp, v, k)]
        for n in (2, 3, 4):
            for v in ("a", "b"):
                lines.append("%%%s_v%d = OpCompositeConstruct %%v%du%d %s" % (
                    v, n, n, w, " ".join("%%%s%d" % (v, k) for k in range(n))))
            lines.append("%%slot%d = OpIAdd %%u32 %%base3 %%c%d" % (n, n - 2))
            acc = ""
            if accumulate:
                lines += ["%%acc%d_ptr = OpAccessChain %%ptr%d %%in_acc %%c0 %%slot%d" % (n, result_bits, n),
                          "%%acc%d = OpLoad %s %%acc%d_ptr" % (n, res, n)]
                acc = " %%acc%d" % n
            lines += ["%%r%d = %s %s %%a_v%d %%b_v%d%s" % (n, op, res, n, n, acc),
                      "%%o%d_ptr = OpAccessChain %%ptr%d %%out %%c0 %%slot%d" % (n, result_bits, n),
                      "OpStore %%o%d_ptr %%r%d" % (n, n)]
    lines += ["OpReturn", "OpFunctionEnd"]
    return "\n".join(lines) + "\n", [bits for _, bits in buffers]


def requirements(bits_list):
    reqs = ["integer_dot_product"]
    for bits in bits_list:
        reqs += {8: ["int8", "storage8"], 16: ["int16", "storage16"], 64: ["int64"]}.get(bits, [])
    return reqs


def write_case(op, w, result_bits, packed, seed):
    sa, sb, accumulate = OPS[op]
    result_signed = accumulate == "signed" or (accumulate is None and (sa or sb))
    rng = Random(seed)
    a, b = draw_inputs(rng, 8 if packed else w, result_bits, sa, sb, result_signed)
    cw = 8 if packed else w
    if packed:
        pack = lambda v, i: sum((v[4 * i + k] & 0xFF) << (8 * k) for k in range(4))
        in_a = [pack(a, i) for i in range(LANES)]
        in_b = [pack(b, i) for i in range(LANES)]
        dots = [dot(a[4 * i:4 * i + 4], b[4 * i:4 * i + 4], 4, 8, sa, sb) for i in range(LANES)]
    else:
        in_a, in_b = a, b
        dots = [dot(a[4 * i:4 * i + 4], b[4 * i:4 * i + 4], n, w, sa, sb) for i in range(LANES) for n in (2, 3, 4)]
    mask = (1 << result_bits) - 1
    if accumulate:
        accs = accumulators(rng, dots, result_bits, accumulate == "signed")
        expected = [saturate(d + c, result_bits, accumulate == "signed") & mask for d, c in zip(dots, accs)]
    else:
        expected = [d & mask for d in dots]
    source, bits_list = module(op, w, result_bits, packed, accumulate)
    form = "packed 4x8-bit integers" if packed else "vectors of %d-bit components (2, 3 and 4 wide)" % w
    name = "%s_%s_to_%d" % (op[2:].lower(), "packed4x8" if packed else "%dbit" % w, result_bits)
    desc = ("%s on %s with a %d-bit result: components %s-extended%s." % (
        op, form, result_bits,
        "sign" if sa and sb else "zero" if not sa else "sign- (first) and zero- (second)",
        "; the accumulator adds with %s saturation, at and around both limits" % accumulate if accumulate else ""))
    c = Case(FAM, name, desc).shader(source, language="spvasm")
    c.require(*requirements(bits_list))
    c.line("target vulkan1.3").line("dispatch 1")
    type_name = lambda bits: "uint%d" % bits
    c.buffer(0, values_lines(type_name(32 if packed else cw), in_a))
    c.buffer(1, values_lines(type_name(32 if packed else cw), in_b))
    binding = 2
    if accumulate:
        c.buffer(binding, values_lines(type_name(result_bits), [v & mask for v in accs]))
        binding += 1
    c.buffer(binding, ["  %s fill(%d, 0)" % (type_name(result_bits), len(expected))])
    c.expect(binding, values_lines(type_name(result_bits), expected))
    c.write(GEN)


def main():
    clean_family(FAM, GEN)
    seed = 12000
    for op in OPS:
        for w in WIDTHS:
            for result_bits in WIDTHS:
                if result_bits >= w:
                    write_case(op, w, result_bits, False, seed)
                    seed += 1
        for result_bits in WIDTHS:
            write_case(op, 8, result_bits, True, seed)
            seed += 1


if __name__ == "__main__":
    main()
