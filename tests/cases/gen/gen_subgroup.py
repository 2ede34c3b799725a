"""Generates the subgroup family: GL_KHR_shader_subgroup_* basic, vote, ballot, arithmetic,
clustered, shuffle, shuffle_relative and quad, plus the subgroup builtins and masks.

Results depend on the subgroup size, so every case carries one expectation block per size in
SUBGROUP_SIZES, computed here by a small Python model of a subgroup; the runner compares the
block for the size the device reports. To stay independent of how a driver maps invocations
to subgroups, each invocation reads its input and writes its output at
    i = workgroup_base + gl_SubgroupID * gl_SubgroupSize + gl_SubgroupInvocationID,
so "lane L of subgroup K" always means the same buffer slot. Only the partial_* cases assume
the usual packing (subgroup K holds local indices K*S ..), because a partial subgroup's size
is otherwise unknown. Float data are small integers, so sums are exact in any order.
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (Case, SUBGROUP_SIZES, header, random_ints, values_lines, f32)

GEN = os.path.basename(__file__)
FAM = "subgroup"
W = 128        # local size: a multiple of every subgroup size, so subgroups are full
GROUPS = 2
U32 = 0xFFFFFFFF
I32_MIN, I32_MAX = -(1 << 31), (1 << 31) - 1

EXT = {
    "basic": "GL_KHR_shader_subgroup_basic", "vote": "GL_KHR_shader_subgroup_vote",
    "ballot": "GL_KHR_shader_subgroup_ballot", "arithmetic": "GL_KHR_shader_subgroup_arithmetic",
    "clustered": "GL_KHR_shader_subgroup_clustered", "shuffle": "GL_KHR_shader_subgroup_shuffle",
    "shuffle_relative": "GL_KHR_shader_subgroup_shuffle_relative", "quad": "GL_KHR_shader_subgroup_quad",
}


def subgroups(S, w=W):
    """(first slot, lane count) of every subgroup of every workgroup."""
    out = []
    for g in range(GROUPS):
        for k in range(0, w, S):
            out.append((g * w + k, min(S, w - k)))
    return out


def write_case(name, description, features, in_type, inputs, outputs, body, model, w=W,
               index=None, extra_decl=""):
    """outputs: list of (type, glsl name); model(S, lanes_values, lane_count) -> per-output lists."""
    gl_in = {"uint32": "uint", "int32": "int", "float": "float"}
    src = header([EXT["basic"]] + [EXT[f] for f in features])
    src += "layout(local_size_x = %d) in;\n" % w
    src += "layout(std430, binding = 0) readonly buffer In { %s inv[]; };\n" % gl_in[in_type]
    for k, (t, _) in enumerate(outputs):
        src += "layout(std430, binding = %d) writeonly buffer Out%d { %s out%d[]; };\n" % (k + 1, k, gl_in[t], k)
    src += extra_decl
    src += "void main() {\n"
    src += index or ("  uint i = gl_WorkGroupID.x * gl_WorkGroupSize.x + gl_SubgroupID * gl_SubgroupSize"
                     " + gl_SubgroupInvocationID;\n")
    src += "  uint lane = gl_SubgroupInvocationID;\n"
    src += "  %s x = inv[i];\n" % gl_in[in_type]
    src += "".join("  " + l.strip() + "\n" for l in body.strip().split("\n"))
    src += "}\n"
    c = Case(FAM, name, description).shader(src)
    c.require("subgroup_basic", *["subgroup_" + f for f in features])
    c.line("dispatch %d" % GROUPS)
    total = GROUPS * w
    c.buffer(0, values_lines(in_type, inputs))
    for k, (t, _) in enumerate(outputs):
        c.buffer(k + 1, ["  %s fill(%d, 0)" % (t, total)])
    for S in SUBGROUP_SIZES:
        results = [[0] * total for _ in outputs]
        for first, count in subgroups(S, w):
            per_output = model(S, inputs[first:first + count], count)
            for k, values in enumerate(per_output):
                results[k][first:first + count] = values
        for k, (t, _) in enumerate(outputs):
            c.expect(k + 1, values_lines(t, results[k]), subgroup_size=S)
    c.write(GEN)


def lanes(n):
    return list(range(n))


def basic_and_vote(u):
    write_case("builtins", "gl_SubgroupSize, gl_SubgroupInvocationID, gl_NumSubgroups and "
               "gl_SubgroupID, written at the slot they name (so the mapping cannot matter).",
               [], "uint32", u, [("uint32", "size"), ("uint32", "lane"), ("uint32", "count"), ("uint32", "id")],
               "out0[i] = gl_SubgroupSize;\nout1[i] = lane;\nout2[i] = gl_NumSubgroups;\n"
               "out3[i] = (i % gl_WorkGroupSize.x) / gl_SubgroupSize == gl_SubgroupID ? 1u : 0u;",
               lambda S, v, n: [[S] * n, lanes(n), [W // S] * n, [1] * n])
    write_case("elect", "subgroupElect is true in exactly the lowest active lane, in uniform and "
               "divergent (lane % 3 == 1) control flow.", [], "uint32", u, [("uint32", "e")],
               "uint r = subgroupElect() ? 1u : 0u;\nif (lane % 3u == 1u) { r |= subgroupElect() ? 2u : 0u; }\n"
               "out0[i] = r;", lambda S, v, n: [[(1 if l == 0 else 0) | (2 if l == 1 else 0) for l in lanes(n)]])

    # Vote inputs: subgroup-uniform stretches (so all/allEqual are true somewhere at every size).
    def vote(S, v, n):
        return [[int(all(x > 0 for x in v)) | int(any(x > 2 for x in v)) << 1 | int(len(set(v)) == 1) << 2] * n]
    write_case("vote", "subgroupAll, subgroupAny and subgroupAllEqual over data that is uniform in "
               "some subgroups and not in others, at every subgroup size.", ["vote"], "uint32", u,
               [("uint32", "v")],
               "out0[i] = (subgroupAll(x > 0u) ? 1u : 0u) | (subgroupAny(x > 2u) ? 2u : 0u) | "
               "(subgroupAllEqual(x) ? 4u : 0u);", vote)

    def vote_div(S, v, n):
        act = [l for l in range(n) if l % 2 == 0]
        vals = [v[l] for l in act]
        r = int(all(x > 0 for x in vals)) | int(len(set(vals)) == 1) << 2
        return [[r if l % 2 == 0 else 99 for l in lanes(n)]]
    write_case("vote_divergent", "subgroupAll and subgroupAllEqual see only the active (even) lanes.",
               ["vote"], "uint32", u, [("uint32", "v")],
               "uint r = 99u;\nif ((lane & 1u) == 0u) {\n  r = (subgroupAll(x > 0u) ? 1u : 0u) | "
               "(subgroupAllEqual(x) ? 4u : 0u);\n}\nout0[i] = r;", vote_div)


def ballot(u):
    def ballot_words(S, v, n, pred):
        b = sum(1 << l for l in range(n) if pred(v[l], l))
        return b & U32, b >> 32

    def ballot_model(S, v, n):
        lo, hi = ballot_words(S, v, n, lambda x, l: x & 1)
        return [[lo] * n, [hi] * n]
    write_case("ballot", "subgroupBallot of (x & 1): bit L set for lane L; bits past the subgroup are 0.",
               ["ballot"], "uint32", u, [("uint32", "lo"), ("uint32", "hi")],
               "uvec4 b = subgroupBallot((x & 1u) == 1u);\nout0[i] = b.x;\nout1[i] = b.y;", ballot_model)

    def counts(S, v, n):
        bits = [l for l in range(n) if v[l] & 1]
        total = len(bits)
        return [[total] * n, [len([b for b in bits if b <= l]) for l in lanes(n)],
                [len([b for b in bits if b < l]) for l in lanes(n)],
                [(min(bits) if bits else U32)] * n, [(max(bits) if bits else U32)] * n]
    write_case("ballot_counts", "subgroupBallotBitCount, Inclusive/ExclusiveBitCount, FindLSB and FindMSB.",
               ["ballot"], "uint32", u, [("uint32", c) for c in ("n", "inc", "exc", "lsb", "msb")],
               "uvec4 b = subgroupBallot((x & 1u) == 1u);\nout0[i] = subgroupBallotBitCount(b);\n"
               "out1[i] = subgroupBallotInclusiveBitCount(b);\nout2[i] = subgroupBallotExclusiveBitCount(b);\n"
               "out3[i] = b == uvec4(0) ? 0xFFFFFFFFu : subgroupBallotFindLSB(b);\n"
               "out4[i] = b == uvec4(0) ? 0xFFFFFFFFu : subgroupBallotFindMSB(b);", counts)

    def extract(S, v, n):
        lo, hi = ballot_words(S, v, n, lambda x, l: x & 1)
        b = lo | hi << 32
        inv = 0x0F0F0F0F5555AAAA
        return [[(b >> (l ^ 1)) & 1 for l in lanes(n)], [(inv >> l) & 1 for l in lanes(n)]]
    write_case("ballot_bit_extract", "subgroupBallotBitExtract of the neighbour's bit and "
               "subgroupInverseBallot of a constant mask.", ["ballot"], "uint32", u,
               [("uint32", "e"), ("uint32", "inv")],
               "uvec4 b = subgroupBallot((x & 1u) == 1u);\nout0[i] = subgroupBallotBitExtract(b, lane ^ 1u) ? 1u : 0u;\n"
               "out1[i] = subgroupInverseBallot(uvec4(0x5555AAAAu, 0x0F0F0F0Fu, 0u, 0u)) ? 1u : 0u;", extract)

    def bcast(S, v, n):
        act = [l for l in range(n) if v[l] % 3 != 0]
        first = v[act[0]] if act else 0
        return [[v[3]] * n, [first if v[l] % 3 != 0 else 7777 for l in lanes(n)]]
    write_case("broadcast", "subgroupBroadcast from lane 3, and subgroupBroadcastFirst inside a "
               "data-dependent branch (the lowest active lane's value).", ["ballot"], "uint32", u,
               [("uint32", "b"), ("uint32", "f")],
               "out0[i] = subgroupBroadcast(x, 3u);\nuint f = 7777u;\nif (x % 3u != 0u) { f = subgroupBroadcastFirst(x); }\n"
               "out1[i] = f;", bcast)

    def masks(S, v, n):
        full = lambda m: (m & U32, m >> 32)
        outs = [[], [], [], [], [], []]
        for l in lanes(n):
            allm = (1 << 64) - 1
            eq, ge, gt = 1 << l, allm & ~((1 << l) - 1), allm & ~((1 << (l + 1)) - 1)
            le, lt = (1 << (l + 1)) - 1, (1 << l) - 1
            # Ge/Gt masks set bits past the subgroup size too in some drivers: GLSL leaves them
            # unspecified, so the shader masks them with the subgroup's full ballot.
            sub = (1 << n) - 1
            for k, m in enumerate((eq, ge & sub, gt & sub, le, lt)):
                outs[k].append((full(m)[0] ^ (full(m)[1] * 3)) & U32)
        return outs[:5]
    write_case("masks", "gl_SubgroupEq/Ge/Gt/Le/LtMask for every lane (Ge and Gt restricted to the "
               "subgroup, as bits past it are unspecified); low word ^ 3 * high word.", ["ballot"], "uint32", u,
               [("uint32", m) for m in ("eq", "ge", "gt", "le", "lt")],
               "uvec4 all_lanes = subgroupBallot(true);\n"
               "out0[i] = gl_SubgroupEqMask.x ^ (gl_SubgroupEqMask.y * 3u);\n"
               "uvec4 ge = gl_SubgroupGeMask & all_lanes;\nout1[i] = ge.x ^ (ge.y * 3u);\n"
               "uvec4 gt = gl_SubgroupGtMask & all_lanes;\nout2[i] = gt.x ^ (gt.y * 3u);\n"
               "out3[i] = gl_SubgroupLeMask.x ^ (gl_SubgroupLeMask.y * 3u);\n"
               "out4[i] = gl_SubgroupLtMask.x ^ (gl_SubgroupLtMask.y * 3u);", masks)


ARITH = {
    # op: (glsl suffix, python combine, identity for uint/int/float)
    "add": ("Add", lambda a, b: a + b, {"uint32": 0, "int32": 0, "float": 0.0}),
    "mul": ("Mul", lambda a, b: a * b, {"uint32": 1, "int32": 1, "float": 1.0}),
    "min": ("Min", min, {"uint32": U32, "int32": I32_MAX, "float": float("inf")}),
    "max": ("Max", max, {"uint32": 0, "int32": I32_MIN, "float": float("-inf")}),
    "and": ("And", lambda a, b: a & b, {"uint32": U32, "int32": -1}),
    "or": ("Or", lambda a, b: a | b, {"uint32": 0, "int32": 0}),
    "xor": ("Xor", lambda a, b: a ^ b, {"uint32": 0, "int32": 0}),
}


def norm(t, v):
    if t == "uint32":
        return v & U32
    if t == "int32":
        v &= U32
        return v - (1 << 32) if v >> 31 else v
    return f32(v)


def arithmetic(data):
    for op, (suffix, fn, ident) in ARITH.items():
        for t in ("uint32", "int32", "float"):
            if t not in ident:
                continue
            if t == "int32" and op in ("mul", "and", "or", "xor"):
                continue
            v = data[t] if op != "mul" else data[t + "_small"]

            def model(S, vals, n, fn=fn, t=t, idt=ident[t]):
                red = idt
                inc, exc = [], []
                for x in vals:
                    exc.append(norm(t, red))
                    red = norm(t, fn(red, x))
                    inc.append(red)
                return [[red] * n, inc, exc]
            write_case("%s_%s" % (op, t), "subgroup%s, subgroupInclusive%s and subgroupExclusive%s on "
                       "%s (exclusive lane 0 gets the identity)." % (suffix, suffix, suffix, t),
                       ["arithmetic"], t, v, [(t, "r"), (t, "inc"), (t, "exc")],
                       "out0[i] = subgroup%s(x);\nout1[i] = subgroupInclusive%s(x);\nout2[i] = subgroupExclusive%s(x);"
                       % (suffix, suffix, suffix), model)

    def divergent(S, vals, n):
        act = [x for x in vals if x % 3 != 0]
        total = sum(act) & U32
        running, inc = 0, []
        for x in vals:
            if x % 3 != 0:
                running = (running + x) & U32
            inc.append(running if x % 3 != 0 else 1)
        return [[total if x % 3 != 0 else 1 for x in vals], inc]
    write_case("add_divergent", "subgroupAdd and subgroupInclusiveAdd inside a data-dependent branch: "
               "only the active lanes contribute.", ["arithmetic"], "uint32", data["uint32"],
               [("uint32", "r"), ("uint32", "inc")],
               "uint r = 1u, s = 1u;\nif (x % 3u != 0u) {\n  r = subgroupAdd(x);\n  s = subgroupInclusiveAdd(x);\n}\n"
               "out0[i] = r;\nout1[i] = s;", divergent)

    def nested(S, vals, n):
        out = []
        for l in range(n):
            if l % 2 == 1:
                out.append(0)
            else:
                grp = [vals[k] for k in range(n) if k % 2 == 0 and (k % 4 == 0) == (l % 4 == 0)]
                out.append(max(grp))
        return [out]
    write_case("max_nested_divergence", "subgroupMax in both sides of an if/else nested inside "
               "another branch: each side reduces over its own lanes only.", ["arithmetic"], "uint32",
               data["uint32"], [("uint32", "r")],
               "uint r = 0u;\nif ((lane & 1u) == 0u) {\n  if ((lane & 3u) == 0u) { r = subgroupMax(x); }\n"
               "  else { r = subgroupMax(x); }\n}\nout0[i] = r;", nested)


def clustered(data):
    for op, (suffix, fn, ident) in ARITH.items():
        t = "uint32"
        v = data[t] if op != "mul" else data[t + "_small"]

        def model(S, vals, n, fn=fn):
            outs = []
            for cl in (1, 2, 4):
                res = []
                for l in range(n):
                    base = l - l % cl
                    r = ident[t]
                    for x in vals[base:base + cl]:
                        r = fn(r, x) & U32
                    res.append(r)
                outs.append(res)
            return outs
        write_case("clustered_%s" % op, "subgroupClustered%s with cluster sizes 1, 2 and 4." % suffix,
                   ["clustered"], t, v, [(t, "c1"), (t, "c2"), (t, "c4")],
                   "out0[i] = subgroupClustered%s(x, 1u);\nout1[i] = subgroupClustered%s(x, 2u);\n"
                   "out2[i] = subgroupClustered%s(x, 4u);" % (suffix, suffix, suffix), model)


def shuffles(u):
    write_case("shuffle", "subgroupShuffle from lane (5 * lane + 3) % size, a permutation.", ["shuffle"],
               "uint32", u, [("uint32", "r")], "out0[i] = subgroupShuffle(x, (5u * lane + 3u) % gl_SubgroupSize);",
               lambda S, v, n: [[v[(5 * l + 3) % S] for l in lanes(n)]])
    write_case("shuffle_xor", "subgroupShuffleXor with masks 1, 2 and 3.", ["shuffle"], "uint32", u,
               [("uint32", "m1"), ("uint32", "m2"), ("uint32", "m3")],
               "out0[i] = subgroupShuffleXor(x, 1u);\nout1[i] = subgroupShuffleXor(x, 2u);\nout2[i] = subgroupShuffleXor(x, 3u);",
               lambda S, v, n: [[v[l ^ m] for l in lanes(n)] for m in (1, 2, 3)])
    write_case("shuffle_up_down", "subgroupShuffleUp by 1 and subgroupShuffleDown by 2; lanes whose "
               "source is outside the subgroup are undefined and masked.", ["shuffle_relative"], "uint32", u,
               [("uint32", "up"), ("uint32", "down")],
               "uint up = subgroupShuffleUp(x, 1u);\nuint down = subgroupShuffleDown(x, 2u);\n"
               "out0[i] = lane >= 1u ? up : 5u;\nout1[i] = lane + 2u < gl_SubgroupSize ? down : 6u;",
               lambda S, v, n: [[v[l - 1] if l >= 1 else 5 for l in lanes(n)],
                                [v[l + 2] if l + 2 < S else 6 for l in lanes(n)]])
    write_case("quad", "subgroupQuadBroadcast(x, 2) and the horizontal, vertical and diagonal quad swaps.",
               ["quad"], "uint32", u, [("uint32", q) for q in ("b", "h", "v", "d")],
               "out0[i] = subgroupQuadBroadcast(x, 2u);\nout1[i] = subgroupQuadSwapHorizontal(x);\n"
               "out2[i] = subgroupQuadSwapVertical(x);\nout3[i] = subgroupQuadSwapDiagonal(x);",
               lambda S, v, n: [[v[l - l % 4 + 2] for l in lanes(n)], [v[l ^ 1] for l in lanes(n)],
                                [v[l ^ 2] for l in lanes(n)], [v[l ^ 3] for l in lanes(n)]])


def partial(u):
    w = 48  # not a multiple of 32 or 64: the last subgroup is partial there
    write_case("partial_add_ballot", "A 48-invocation workgroup: at sizes 32 and 64 the last "
               "subgroup is partial, and subgroupAdd and the ballot count cover only its live lanes. "
               "Assumes subgroups pack consecutive local indices.", ["arithmetic", "ballot"], "uint32", u[:GROUPS * w],
               [("uint32", "sum"), ("uint32", "n"), ("uint32", "size")],
               "out0[i] = subgroupAdd(x);\nout1[i] = subgroupBallotBitCount(subgroupBallot(true));\n"
               "out2[i] = gl_NumSubgroups;",
               lambda S, v, n: [[sum(v) & U32] * n, [n] * n, [(w + S - 1) // S] * n], w=w,
               index="  uint i = gl_WorkGroupID.x * gl_WorkGroupSize.x + gl_LocalInvocationIndex;\n")


def main():
    import caselib
    caselib.clean_family(FAM, GEN)
    total = GROUPS * W
    u = [x % 5 for x in random_ints(total, 7000, 0, 1 << 30)]
    # Make some 64-lane stretches uniform so all/allEqual are true for every size.
    u[0:64] = [3] * 64
    u[128:192] = [1] * 64
    big = random_ints(total, 7001, 0, U32)
    data = {
        "uint32": big,
        "uint32_small": [x % 3 + 1 for x in random_ints(total, 7002, 0, 99)],
        "int32": [x - (1 << 31) for x in random_ints(total, 7003, 0, U32)],
        "float": [float(x % 201 - 100) for x in random_ints(total, 7004, 0, 1 << 20)],
        # Powers of two, so products are exact in any order.
        "float_small": [(0.5, 1.0, 2.0)[x % 3] * (1 if x & 8 else -1) for x in random_ints(total, 7005, 0, 99)],
    }
    data["int32_small"] = data["uint32_small"]
    basic_and_vote(u)
    ballot(big)
    arithmetic(data)
    clustered(data)
    shuffles(big)
    partial(big)


if __name__ == "__main__":
    main()
