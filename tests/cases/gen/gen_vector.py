"""Generates composite, matrix, geometric, select_phi and memory families.

composite   construct / extract / insert / shuffle on vectors, arrays, structs, matrices,
            with constant and dynamic indices, in function-local storage
matrix      matrix*vector, vector*matrix, matrix*matrix (square and not), transpose,
            outerProduct, matrixCompMult, determinant, inverse, in float and double; inputs are
            small integers so every product and sum is exact in any order
geometric   length, distance, dot, cross, normalize, faceforward, reflect, refract
select_phi  OpSelect on scalars and vectors, values merged through phis
memory      std430 / std140 / scalar layouts with structs, arrays and (row-major) matrices
            at explicit byte offsets, push constants, runtime arrays and .length(),
            private and function variables with dynamic indexing, specialization constants
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (Case, clean_family, header, random_ints, random_floats, values_lines, f32,
                     kernel_case, LINEAR_INDEX, wrap, ELEMENTWISE_SHAPES)

GEN = os.path.basename(__file__)
U32 = 0xFFFFFFFF
SHAPE_DECL = "layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;\n"
N = 64


def small_ints(count, seed, span=5):
    return [float(v % (2 * span + 1) - span) for v in random_ints(count, seed, 0, 1 << 30)]


def flat_case(fam, name, desc, in_floats, out_count, body, expected, tol="", t="float", decl="",
              reqs=(), exts=()):
    """Each invocation reads its slice of in0 (in_floats values per invocation) and writes
    out_count values to its slice of out0; the body sees `base_in`, `base_out`."""
    gt = {"float": "float", "double": "double", "uint32": "uint", "int32": "int"}[t]
    src = header(exts) + SHAPE_DECL
    src += "layout(std430, binding = 0) readonly buffer In { %s in0[]; };\n" % gt
    src += "layout(std430, binding = 1) writeonly buffer Out { %s out0[]; };\n" % gt
    src += decl
    src += "void main() {\n  uint i = %s;\n  uint base_in = i * %du;\n  uint base_out = i * %du;\n" % (
        LINEAR_INDEX, in_floats, out_count)
    src += "".join("  " + l + "\n" for l in body.strip().split("\n")) + "}\n"
    c = Case(fam, name, desc).shader(src).require(*reqs)
    c.line("shapes " + ELEMENTWISE_SHAPES).line("invocations %d" % N)
    data = in_floats and in_floats * N
    c.buffer(0, values_lines(t, expected[0]))
    c.buffer(1, ["  %s fill(%d, 0)" % (t, out_count * N)])
    c.expect(1, values_lines(t, expected[1], prefix=(tol + " ") if tol else ""))
    return c


# --- matrices as column-major lists of columns ----------------------------------------------

def mat(vals, cols, rows):
    return [vals[c * rows:(c + 1) * rows] for c in range(cols)]


def flat(m):
    return [x for col in m for x in col]


def mul(a, b):  # a: ca x ra (cols, rows); b: cb x rb with ca == rb
    return [[sum(a[k][r] * b[c][k] for k in range(len(a))) for r in range(len(a[0]))] for c in range(len(b))]


def mat_vec(m, v):
    return [sum(m[c][r] * v[c] for c in range(len(m))) for r in range(len(m[0]))]


def vec_mat(v, m):
    return [sum(v[r] * m[c][r] for r in range(len(v))) for c in range(len(m))]


def transpose(m):
    return [[m[c][r] for c in range(len(m))] for r in range(len(m[0]))]


def det(m):
    n = len(m)
    if n == 1:
        return m[0][0]
    total = 0
    for c in range(n):
        minor = [col[1:] for k, col in enumerate(m) if k != c]
        total += (-1) ** c * m[c][0] * det(minor)
    return total


def inverse(m):
    n = len(m)
    d = det(m)
    # adjugate: inv[c][r] = cofactor(r, c) / det, with cofactor(i, j) of column i row j
    inv = [[0.0] * n for _ in range(n)]
    for c in range(n):
        for r in range(n):
            minor = [[m[k][j] for j in range(n) if j != c] for k in range(n) if k != r]
            inv[c][r] = (-1) ** (r + c) * det(minor) / d
    return inv


def load_fn(t, cols, rows):
    gt = "d" if t == "double" else ""
    name = "%smat%dx%d" % (gt, cols, rows)
    base = "double" if t == "double" else "float"
    args = ", ".join("in0[b + %du]" % k for k in range(cols * rows))
    return name, "%s load_%s(uint b) { return %s(%s); }\n" % (name, name, name, args)


def matrix():
    fam = "matrix"
    clean_family(fam, GEN)
    for t in ("float", "double"):
        reqs = ["float64"] if t == "double" else []
        sfx = "" if t == "float" else "_double"
        vt = "dvec" if t == "double" else "vec"
        specs = []
        # (name, desc, per-invocation input layout [(cols, rows)], out count, glsl expr, python fn)
        specs.append(("mat4_times_vec4", "mat4 * vec4 (OpMatrixTimesVector).", [(4, 4), (1, 4)], 4,
                      "%s4 r = A * B[0];" % vt, lambda A, B: mat_vec(A, B[0])))
        specs.append(("vec3_times_mat3", "vec3 * mat3 (OpVectorTimesMatrix).", [(1, 3), (3, 3)], 3,
                      "%s3 r = A[0] * B;" % vt, lambda A, B: vec_mat(A[0], B)))
        specs.append(("mat4_times_mat4", "mat4 * mat4 (OpMatrixTimesMatrix).", [(4, 4), (4, 4)], 16,
                      "%smat4 r = A * B;" % ("d" if t == "double" else ""), lambda A, B: flat(mul(A, B))))
        specs.append(("mat2x3_times_mat4x2", "Non-square: mat2x3 * mat4x2 = mat4x3.", [(2, 3), (4, 2)], 12,
                      "%smat4x3 r = A * B;" % ("d" if t == "double" else ""), lambda A, B: flat(mul(A, B))))
        specs.append(("transpose_mat3x4", "transpose(mat3x4) = mat4x3 (OpTranspose).", [(3, 4)], 12,
                      "%smat4x3 r = transpose(A);" % ("d" if t == "double" else ""), lambda A: flat(transpose(A))))
        specs.append(("outer_product", "outerProduct(vec3, vec4) = mat4x3 (OpOuterProduct).", [(1, 3), (1, 4)], 12,
                      "%smat4x3 r = outerProduct(A[0], B[0]);" % ("d" if t == "double" else ""),
                      lambda A, B: flat([[A[0][r] * B[0][c] for r in range(3)] for c in range(4)])))
        specs.append(("matrix_comp_mult", "matrixCompMult(mat3, mat3), component-wise.", [(3, 3), (3, 3)], 9,
                      "%smat3 r = matrixCompMult(A, B);" % ("d" if t == "double" else ""),
                      lambda A, B: [x * y for x, y in zip(flat(A), flat(B))]))
        specs.append(("mat_times_scalar_plus", "mat3 * scalar + mat3, and -mat3 (OpMatrixTimesScalar, "
                      "component-wise add and negate).", [(3, 3), (3, 3)], 9,
                      "%smat3 r = A * 3.0 + B - (-A);" % ("d" if t == "double" else ""),
                      lambda A, B: [3 * x + y + x for x, y in zip(flat(A), flat(B))]))
        for n in (2, 3, 4):
            specs.append(("determinant_%d" % n, "determinant(mat%d) of small-integer matrices (exact)." % n,
                          [(n, n)], 1, "%s r = determinant(A);" % t, lambda A: [float(det(A))]))
        for seed, (name, desc, layout, out_count, stmt, fn) in enumerate(specs):
            in_count = sum(c * r for c, r in layout)
            data = small_ints(in_count * N, 9000 + seed + (50 if t == "double" else 0), 3)
            expected = []
            for inv in range(N):
                chunk = data[inv * in_count:(inv + 1) * in_count]
                mats, off = [], 0
                for c_, r_ in layout:
                    mats.append(mat(chunk[off:off + c_ * r_], c_, r_))
                    off += c_ * r_
                expected += [float(x) for x in fn(*mats)]
            decl, loads, off = "", [], 0
            for k, (c_, r_) in enumerate(layout):
                nm = "AB"[k]
                if c_ == 1:
                    typ = "%s%d" % (vt, r_)
                    loads.append("%s %s[1] = %s[1](%s(%s));" % (typ, nm, typ, typ, ", ".join(
                        "in0[base_in + %du]" % (off + j) for j in range(r_))))
                else:
                    mname, fn_src = load_fn(t, c_, r_)
                    if fn_src not in decl:
                        decl += fn_src
                    loads.append("%s %s = load_%s(base_in + %du);" % (mname, nm, mname, off))
                off += c_ * r_
            if out_count == 1:
                store = "out0[base_out] = r;"
            elif name in ("mat4_times_vec4", "vec3_times_mat3"):
                store = "for (int k = 0; k < %d; ++k) out0[base_out + uint(k)] = r[k];" % out_count
            else:
                rows = {16: 4, 12: 3, 9: 3}[out_count]
                cols = out_count // rows
                store = ("for (int c = 0; c < %d; ++c)\n  for (int k = 0; k < %d; ++k) out0[base_out + uint(c * %d + k)] = r[c][k];"
                         % (cols, rows, rows))
            body = "\n".join(loads) + "\n" + stmt + "\n" + store
            flat_case(fam, name + sfx, desc + " %s; columns loaded from a flat array." % t, in_count, out_count,
                      body, (data, expected), t=t, decl=decl, reqs=reqs).write(GEN)
        # inverse: diagonally dominant matrices keep the result well conditioned.
        for n in (2, 3, 4):
            data, expected = [], []
            vals = small_ints(n * n * N, 9100 + n + (50 if t == "double" else 0), 2)
            for inv in range(N):
                m = mat(vals[inv * n * n:(inv + 1) * n * n], n, n)
                for k in range(n):
                    m[k][k] = 8.0 + k
                data += flat(m)
                expected += flat(inverse(m))
            mname, fn_src = load_fn(t, n, n)
            body = ("%s A = load_%s(base_in);\n%s r = inverse(A);\n" % (mname, mname, mname) +
                    "for (int c = 0; c < %d; ++c)\n  for (int k = 0; k < %d; ++k) out0[base_out + uint(c * %d + k)] = r[c][k];"
                    % (n, n, n))
            expected = [f32(x) if t == "float" else x for x in expected]
            flat_case(fam, "inverse_%d%s" % (n, sfx), "inverse(mat%d) of diagonally dominant matrices, "
                      "within 1e-5 absolute (the formula is not specified)." % n, n * n, n * n, body,
                      (data, expected), tol="abs=1e-5", t=t, decl=fn_src, reqs=reqs).write(GEN)


def geometric():
    fam = "geometric"
    clean_family(fam, GEN)
    v = random_floats(8 * N, 9200, -10, 10)
    tol = "ulp=16 abs=1e-4"

    def vec(k, n, off=0):
        return [v[k * 8 + off + j] for j in range(n)]

    def dot(a, b):
        return sum(x * y for x, y in zip(a, b))

    def norm(a):
        ln = math.sqrt(dot(a, a))
        return [x / ln for x in a]
    ops = [
        ("length", "length(vec4(in0[base_in], in0[base_in + 1u], in0[base_in + 2u], in0[base_in + 3u]))",
         1, lambda k: [math.sqrt(dot(vec(k, 4), vec(k, 4)))]),
        ("distance", "distance(vec3(in0[base_in], in0[base_in + 1u], in0[base_in + 2u]), vec3(in0[base_in + 4u], in0[base_in + 5u], in0[base_in + 6u]))",
         1, lambda k: [math.sqrt(sum((x - y) ** 2 for x, y in zip(vec(k, 3), vec(k, 3, 4))))]),
        ("dot", "dot(vec4(in0[base_in], in0[base_in + 1u], in0[base_in + 2u], in0[base_in + 3u]), vec4(in0[base_in + 4u], in0[base_in + 5u], in0[base_in + 6u], in0[base_in + 7u]))",
         1, lambda k: [dot(vec(k, 4), vec(k, 4, 4))]),
        ("cross", "cross(A, B)", 3, lambda k: (lambda a, b: [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2],
                                                               a[0] * b[1] - a[1] * b[0]])(vec(k, 3), vec(k, 3, 4))),
        ("normalize", "normalize(A)", 3, lambda k: norm(vec(k, 3))),
        ("faceforward", "faceforward(A, B, C)", 3,
         lambda k: [x if dot(vec(k, 3, 4), [v[k * 8 + 7], 1.0, -1.0]) < 0 else -x for x in vec(k, 3)]),
        ("reflect", "reflect(A, normalize(B))", 3,
         lambda k: (lambda i, nn: [x - 2 * dot(nn, i) * y for x, y in zip(i, nn)])(vec(k, 3), norm(vec(k, 3, 4)))),
        ("refract", "refract(normalize(A), normalize(B), 0.66)", 3, None),
    ]

    def refract(k):
        i, nn, eta = norm(vec(k, 3)), norm(vec(k, 3, 4)), f32(0.66)
        d = dot(nn, i)
        kk = 1 - eta * eta * (1 - d * d)
        if kk < 0:
            return [0.0, 0.0, 0.0]
        return [eta * x - (eta * d + math.sqrt(kk)) * y for x, y in zip(i, nn)]
    decl = ("#define A vec3(in0[base_in], in0[base_in + 1u], in0[base_in + 2u])\n"
            "#define B vec3(in0[base_in + 4u], in0[base_in + 5u], in0[base_in + 6u])\n"
            "#define C vec3(in0[base_in + 7u], 1.0, -1.0)\n")
    for name, expr, outs, fn in ops:
        fn = fn or refract
        expected = [f32(x) for k in range(N) for x in fn(k)]
        if outs == 1:
            body = "out0[base_out] = %s;" % expr
        else:
            body = "vec3 r = %s;\nout0[base_out] = r.x; out0[base_out + 1u] = r.y; out0[base_out + 2u] = r.z;" % expr
        flat_case(fam, name, "GLSL.std.450 %s on random vectors in [-10, 10], within %s." % (name, tol), 8, outs,
                  body, (v, expected), tol=tol, decl=decl).write(GEN)


def composite():
    fam = "composite"
    clean_family(fam, GEN)
    x = random_ints(N, 9300, 0, 1000)

    def run(name, desc, body, fn, decl=""):
        kernel_case(fam, name, desc, [("uint32", x)], [("uint32", [fn(v) & U32 for v in x], "")],
                    body, helpers=decl).write(GEN)

    run("vector_construct_swizzle", "Vectors built from scalars and smaller vectors, then swizzled "
        "(OpCompositeConstruct, OpVectorShuffle, OpCompositeExtract).",
        "uvec2 p = uvec2(a0, a0 + 1u);\nuvec4 v = uvec4(p, p.yx * 2u);\nuvec4 s = v.wzyx + v.xxyy;\n"
        "uvec3 t = uvec3(s.xy, 7u).zyx;\nout0[i] = s.x * 1000u + s.w * 10u + t.x + t.z;",
        lambda v: (lambda vv: (lambda s: s[0] * 1000 + s[3] * 10 + 7 + s[0])(
            [vv[3] + vv[0], vv[2] + vv[0], vv[1] + vv[1], vv[0] + vv[1]]))([v, v + 1, (v + 1) * 2, v * 2]))
    run("vector_dynamic_index", "Read and write vector components at run-time indices "
        "(OpVectorExtractDynamic / OpVectorInsertDynamic or access chains).",
        "uvec4 v = uvec4(a0, a0 * 3u, a0 + 5u, 11u);\nuint k = a0 % 4u;\nv[k] = v[(k + 1u) % 4u] + 100u;\n"
        "out0[i] = v.x + 2u * v.y + 3u * v.z + 4u * v.w;",
        lambda v: (lambda vv, k: (vv.__setitem__(k, vv[(k + 1) % 4] + 100),
                                  vv[0] + 2 * vv[1] + 3 * vv[2] + 4 * vv[3])[1])([v, v * 3, v + 5, 11], v % 4))

    def structs(v):
        items = [(v + k, [(v * k) & U32, k, 3]) for k in range(4)]
        k = v % 4
        a, arr = items[k]
        arr = list(arr)
        arr[v % 3] += 9
        other = items[(k + 1) % 4]
        return a + arr[0] * 3 + arr[1] * 5 + arr[2] * 7 + other[1][2]
    run("struct_array_local", "A function-local array of structs holding arrays: construct, copy a "
        "struct out by dynamic index, modify a copy's array element dynamically (OpCompositeInsert / "
        "access chains on Function storage), and read a neighbour.",
        "Item items[4];\nfor (uint k = 0u; k < 4u; ++k) items[k] = Item(a0 + k, uint[3](a0 * k, k, 3u));\n"
        "Item it = items[a0 % 4u];\nit.arr[a0 % 3u] += 9u;\nItem other = items[(a0 % 4u + 1u) % 4u];\n"
        "out0[i] = it.a + it.arr[0] * 3u + it.arr[1] * 5u + it.arr[2] * 7u + other.arr[2];",
        structs, decl="struct Item { uint a; uint arr[3]; };\n")

    def matcols(v):
        m = [[float(v % 7 + c * 3 + r) for r in range(3)] for c in range(3)]
        m[1] = [float(v % 5)] * 3
        m[2][v % 3] = 42.0
        return int(sum(m[c][r] * (c * 3 + r + 1) for c in range(3) for r in range(3)))
    run("matrix_columns", "Matrix columns and elements as composites: replace a column, write an "
        "element at a dynamic row, extract everything.",
        "mat3 m;\nfor (int c = 0; c < 3; ++c) m[c] = vec3(float(a0 % 7u) + float(c * 3)) + vec3(0.0, 1.0, 2.0);\n"
        "m[1] = vec3(float(a0 % 5u));\nm[2][a0 % 3u] = 42.0;\nfloat s = 0.0;\n"
        "for (int c = 0; c < 3; ++c) for (int r = 0; r < 3; ++r) s += m[c][r] * float(c * 3 + r + 1);\n"
        "out0[i] = uint(s);", matcols)

    def private_table(v):
        table = [(k * k + v) & U32 for k in range(16)]
        acc = 0
        for k in range(v % 16 + 1):
            acc += table[(k * 7 + v) % 16]
            table[k % 16] ^= acc & U32
        return acc
    run("private_and_function_arrays", "A Private-storage (global) array filled per invocation and "
        "a loop reading and writing it at data-dependent indices.",
        "for (uint k = 0u; k < 16u; ++k) g_table[k] = k * k + a0;\nuint acc = 0u;\n"
        "for (uint k = 0u; k < a0 % 16u + 1u; ++k) {\n  acc += g_table[(k * 7u + a0) % 16u];\n  g_table[k % 16u] ^= acc;\n}\n"
        "out0[i] = acc;", private_table, decl="uint g_table[16];\n")


def select_phi():
    fam = "select_phi"
    clean_family(fam, GEN)
    x = random_ints(N, 9400, 0, 1 << 20)
    y = random_ints(N, 9401, 0, 1 << 20)
    kernel_case(fam, "select_scalar_vector", "The ternary operator on scalars and on uvec4 (OpSelect "
                "with a vector condition via mix(bvec)), per-lane conditions.",
                [("uint32", x), ("uint32", y)],
                [("uint32", [(a if a > b else b) + ((a & 7) if (a & 1) else (b & 7)) * 3 for a, b in zip(x, y)], "")],
                "uint m = a0 > a1 ? a0 : a1;\nuvec4 p = uvec4(a0 & 7u, 1u, 2u, 3u), q = uvec4(a1 & 7u, 4u, 5u, 6u);\n"
                "uvec4 s = mix(q, p, bvec4((a0 & 1u) == 1u));\nout0[i] = m + s.x * 3u;").write(GEN)
    fx = random_floats(N, 9402, -5, 5)
    kernel_case(fam, "select_float_bvec", "mix(x, y, bvec) picks per component; step-free clamp via selects.",
                [("float", fx)],
                [("float", [f32((x if x < 0 else 2.0) + (min(max(x, -1.0), 1.0))) for x in fx], "")],
                "vec2 a = vec2(a0, a0), b = vec2(2.0, a0 < -1.0 ? -1.0 : (a0 > 1.0 ? 1.0 : a0));\n"
                "vec2 r = mix(b, a, bvec2(a0 < 0.0, false));\nout0[i] = r.x + r.y;").write(GEN)

    def phis(a):
        r, s = a, 1
        if a % 3 == 0:
            r = r * 2
        elif a % 3 == 1:
            r = r + 7
            s = 2
        else:
            s = 3
        for k in range(a % 4):
            r, s = s, (r + s) & U32
        return (r * 10 + s) & U32
    kernel_case(fam, "phi_chain", "Values assigned in if/else-if/else arms and swapped across loop "
                "iterations: phis at every merge and loop header.", [("uint32", x)],
                [("uint32", [phis(a) for a in x], "")],
                "uint r = a0, s = 1u;\nif (a0 % 3u == 0u) r *= 2u;\nelse if (a0 % 3u == 1u) { r += 7u; s = 2u; }\n"
                "else s = 3u;\nfor (uint k = 0u; k < a0 % 4u; ++k) { uint t = r; r = s; s = t + s; }\n"
                "out0[i] = r * 10u + s;").write(GEN)


def memory():
    fam = "memory"
    clean_family(fam, GEN)
    n = 8
    # std430 struct: vec3 a @0, float b @12, ivec2 c @16, mat2 m @24 (columns 8 apart), float arr[3] @40,
    # size 64 (rounded to the vec3's 16-byte alignment).
    c = Case(fam, "std430_struct_array", "An std430 array of structs {vec3, float, ivec2, mat2, "
             "float[3]} at the offsets std430 gives (0, 12, 16, 24, 40; stride 64), read member by "
             "member and written back reordered into a second struct array.")
    c.shader(header() + "layout(local_size_x = 8) in;\n"
             "struct S { vec3 a; float b; ivec2 c; mat2 m; float arr[3]; };\n"
             "layout(std430, binding = 0) readonly buffer In { S s_in[]; };\n"
             "layout(std430, binding = 1) writeonly buffer Out { S s_out[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  S s = s_in[i];\n  S r;\n"
             "  r.a = s.a.zxy + vec3(s.b);\n  r.b = s.arr[2] + float(s.c.y);\n  r.c = s.c.yx * 2;\n"
             "  r.m = transpose(s.m);\n  r.arr = float[3](s.m[0][1], s.m[1][0], s.arr[0] + s.arr[1]);\n"
             "  s_out[i] = r;\n}\n")
    c.line("dispatch 1")
    vals = small_ints(n * 13, 9500, 9)
    ins, outs = [], []
    for k in range(n):
        a = vals[k * 13:k * 13 + 3]
        b = vals[k * 13 + 3]
        ci = [int(vals[k * 13 + 4]), int(vals[k * 13 + 5])]
        m = vals[k * 13 + 6:k * 13 + 10]  # m[0][0], m[0][1], m[1][0], m[1][1]
        arr = vals[k * 13 + 10:k * 13 + 13]
        base = k * 64
        ins += ["  at %d" % base, "  float %s" % " ".join(map(repr, a + [b])), "  int32 %d %d" % tuple(ci),
                "  float %s" % " ".join(map(repr, m + arr))]
        ra = [a[2] + b, a[0] + b, a[1] + b]
        rb = arr[2] + ci[1]
        rc = [ci[1] * 2, ci[0] * 2]
        rm = [m[0], m[2], m[1], m[3]]
        rarr = [m[1], m[2], arr[0] + arr[1]]
        outs += ["  at %d" % base, "  float %s" % " ".join(map(repr, ra + [rb])), "  int32 %d %d" % tuple(rc),
                 "  float %s" % " ".join(map(repr, rm + rarr))]
    c.buffer(0, ins, size=64 * n).buffer(1, ["  uint32 fill(%d, 0)" % (16 * n)])
    c.expect(1, outs)
    c.write(GEN)

    # std140 uniform block: float arr[4] (stride 16), vec3 @64, mat3 @80 (column stride 16),
    # struct { float f; vec2 g; } @128 (g at +8), uint count @144.
    c = Case(fam, "std140_uniform", "A std140 uniform block: float[4] with 16-byte stride, vec3, "
             "mat3 with 16-byte column stride, a nested struct and a trailing uint, all read from "
             "every invocation.")
    c.shader(header() + "layout(local_size_x = 16) in;\nstruct Inner { float f; vec2 g; };\n"
             "layout(std140, binding = 0) uniform U { float arr[4]; vec3 v; mat3 m; Inner inner; uint count; };\n"
             "layout(std430, binding = 1) writeonly buffer Out { float o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  vec3 mv = m * v;\n"
             "  o[i] = arr[i % 4u] * mv[i % 3u] + inner.f * inner.g[i % 2u] + float(count);\n}\n")
    c.line("dispatch 1")
    arr = [1.0, -2.0, 3.0, 0.5]
    v = [1.0, 2.0, -1.0]
    m = [[1.0, 0.0, 2.0], [3.0, 1.0, -1.0], [0.0, 4.0, 1.0]]
    f, g, count = 2.0, [3.0, -0.5], 7
    ub = []
    for k, a in enumerate(arr):
        ub += ["  at %d" % (16 * k), "  float %r" % a]
    ub += ["  at 64", "  float %s" % " ".join(map(repr, v))]
    for col in range(3):
        ub += ["  at %d" % (80 + 16 * col), "  float %s" % " ".join(map(repr, m[col]))]
    ub += ["  at 128", "  float %r" % f, "  at 136", "  float %s" % " ".join(map(repr, g)), "  at 144", "  uint32 %d" % count]
    mv = mat_vec(m, v)
    exp = [arr[i % 4] * mv[i % 3] + f * g[i % 2] + count for i in range(16)]
    c.buffer(0, ub, kind="uniform", size=160).buffer(1, ["  float fill(16, 0)"])
    c.expect(1, values_lines("float", exp))
    c.write(GEN)

    # row_major matrices in a storage buffer.
    c = Case(fam, "row_major_matrix", "layout(row_major) mat3x4 and mat4 members: the same numbers "
             "stored row by row (std430), multiplied by vectors.")
    c.shader(header() + "layout(local_size_x = 4) in;\n"
             "layout(std430, row_major, binding = 0) readonly buffer M { mat3x4 a; mat4 b; };\n"
             "layout(std430, binding = 1) writeonly buffer Out { float o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  vec4 r = a * vec3(1.0, 2.0, 3.0);\n"
             "  vec4 s = b * vec4(1.0, -1.0, 2.0, 0.5);\n  o[i] = r[i];\n  o[i + 4u] = s[i];\n  o[i + 8u] = a[i % 3u][i];\n}\n")
    c.line("dispatch 1")
    A = [[float(c_ * 4 + r + 1) for r in range(4)] for c_ in range(3)]  # 3 columns x 4 rows
    Bm = [[float((c_ * 3 + r * 5) % 7 - 3) for r in range(4)] for c_ in range(4)]
    rows_a = [A[c_][r] for r in range(4) for c_ in range(3)]  # row-major: row r holds 3 values
    rows_b = [Bm[c_][r] for r in range(4) for c_ in range(4)]
    # mat3x4 row_major: 4 rows of vec3, each row 16-byte aligned in std430 -> stride 16.
    mb = []
    for r in range(4):
        mb += ["  at %d" % (16 * r), "  float %s" % " ".join(map(repr, rows_a[r * 3:r * 3 + 3]))]
    mb += ["  at 64", "  float %s" % " ".join(map(repr, rows_b))]
    ra = mat_vec(A, [1.0, 2.0, 3.0])
    sb = mat_vec(Bm, [1.0, -1.0, 2.0, 0.5])
    exp = ra + sb + [A[i % 3][i] for i in range(4)]
    c.buffer(0, mb, size=128).buffer(1, ["  float fill(12, 0)"])
    c.expect(1, values_lines("float", exp))
    c.write(GEN)

    # scalar block layout: vec3 members packed at 12-byte stride.
    c = Case(fam, "scalar_layout_vec3", "GL_EXT_scalar_block_layout: struct {vec3 p; float w; vec3 q;} "
             "is 28 bytes with no padding, and vec3 arrays have a 12-byte stride.")
    c.shader(header(["GL_EXT_scalar_block_layout"]) + "layout(local_size_x = 8) in;\n"
             "struct P { vec3 p; float w; vec3 q; };\n"
             "layout(scalar, binding = 0) readonly buffer In { P items[8]; vec3 extra[8]; };\n"
             "layout(scalar, binding = 1) writeonly buffer Out { vec3 o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  P it = items[i];\n"
             "  o[i] = it.p * it.w + it.q + extra[7u - i];\n}\n")
    c.require("scalar_layout").line("dispatch 1")
    vals = small_ints(8 * 7 + 24, 9501, 6)
    c.buffer(0, values_lines("float", vals))
    exp = []
    for k in range(8):
        p, w, q = vals[k * 7:k * 7 + 3], vals[k * 7 + 3], vals[k * 7 + 4:k * 7 + 7]
        e = vals[56 + (7 - k) * 3:56 + (7 - k) * 3 + 3]
        exp += [p[j] * w + q[j] + e[j] for j in range(3)]
    c.buffer(1, ["  float fill(24, 0)"]).expect(1, values_lines("float", exp))
    c.write(GEN)

    # push constants: std430 offsets uint @0, float @4, vec2 @8, ivec4 @16, vec3 @32, uint @44.
    c = Case(fam, "push_constants", "A push-constant block {uint, float, vec2, ivec4, vec3, uint} at "
             "std430 offsets 0, 4, 8, 16, 32, 44, combined per invocation.")
    c.shader(header() + "layout(local_size_x = 8) in;\n"
             "layout(push_constant) uniform PC { uint a; float b; vec2 c; ivec4 d; vec3 e; uint f; } pc;\n"
             "layout(std430, binding = 0) writeonly buffer Out { float o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n"
             "  o[i] = float(pc.a + i) * pc.b + pc.c[i % 2u] + float(pc.d[i % 4u]) + pc.e[i % 3u] + float(pc.f);\n}\n")
    c.line("dispatch 1")
    pa, pb, pcv, pd, pe, pf = 3, 0.5, [10.0, -4.0], [1, -2, 3, -4], [0.25, 8.0, -1.0], 100
    c.push(["  uint32 %d" % pa, "  float %r" % pb, "  float %r %r" % tuple(pcv), "  at 16",
            "  int32 %d %d %d %d" % tuple(pd), "  float %r %r %r" % tuple(pe), "  uint32 %d" % pf])
    exp = [(pa + i) * pb + pcv[i % 2] + pd[i % 4] + pe[i % 3] + pf for i in range(8)]
    c.buffer(0, ["  float fill(8, 0)"]).expect(0, values_lines("float", exp))
    c.write(GEN)

    # runtime arrays and .length() (OpArrayLength): sizes chosen by the buffer, not the shader.
    c = Case(fam, "runtime_array_length", ".length() of runtime arrays after a fixed header: the "
             "element count comes from the bound buffer's size (OpArrayLength), for scalar and "
             "struct elements.")
    c.shader(header() + "layout(local_size_x = 1) in;\nstruct E { vec4 v; uint k; };\n"
             "layout(std430, binding = 0) buffer A { uint header; uint data[]; };\n"
             "layout(std430, binding = 1) buffer B { vec4 h; E items[]; };\n"
             "layout(std430, binding = 2) writeonly buffer Out { uint o[]; };\n"
             "void main() {\n  o[0] = uint(data.length());\n  o[1] = uint(items.length());\n"
             "  uint s = 0u;\n  for (int k = 0; k < data.length(); ++k) s += data[k];\n  o[2] = s;\n}\n")
    c.line("dispatch 1")
    c.buffer(0, ["  uint32 99", "  uint32 iota(37, 1)"]).buffer(1, ["  float fill(4, 0)"], size=16 + 32 * 5)
    c.buffer(2, ["  uint32 fill(3, 0)"]).expect(2, ["  uint32 37 5 %d" % sum(range(1, 38))])
    c.write(GEN)

    # specialization constants: a scalar, a bool, and a spec-sized shared array.
    c = Case(fam, "spec_constants", "Specialization constants: a uint, an int, a bool and a shared "
             "array sized by a spec constant; the case's spec values replace the defaults.")
    c.shader(header() + "layout(local_size_x = 32) in;\n"
             "layout(constant_id = 3) const uint kScale = 1u;\nlayout(constant_id = 4) const int kBias = 0;\n"
             "layout(constant_id = 5) const bool kNegate = false;\nlayout(constant_id = 6) const uint kSlots = 4u;\n"
             "shared uint slots[kSlots];\nlayout(std430, binding = 0) writeonly buffer Out { int o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  if (i < kSlots) slots[i] = i * kScale;\n  barrier();\n"
             "  int v = int(slots[i % kSlots]) + kBias;\n  o[i] = kNegate ? -v : v;\n}\n")
    c.line("dispatch 1").line("spec 3 uint32 5").line("spec 4 int32 -3").line("spec 5 uint32 1").line("spec 6 uint32 12")
    c.buffer(0, ["  int32 fill(32, 0)"]).expect(0, values_lines("int32", [-((i % 12) * 5 - 3) for i in range(32)]))
    c.write(GEN)

    # Dynamic indexing into storage buffers: gather/scatter through index buffers.
    idx = [(k * 37 + 11) % 256 for k in range(256)]
    src_vals = random_ints(256, 9502, 0, U32)
    out = [0] * 256
    for k in range(256):
        out[idx[k]] = src_vals[(idx[k] * 3) % 256]
    kernel_case(fam, "gather_scatter", "Storage-buffer gather and scatter through a permutation "
                "(dynamic indices in access chains).", [("uint32", idx)], [("uint32", out, "")],
                "out0[a0] = src_vals[(a0 * 3u) % 256u];", helpers="layout(std430, binding = 2) readonly buffer Src { uint src_vals[]; };\n").buffer(
                    2, values_lines("uint32", src_vals)).write(GEN)

    # 8- and 16-bit storage read as structs mixed with 32-bit members.
    c = Case(fam, "small_types_struct", "A struct of uint8, int16, uint8, float16 and uint members "
             "(std430 offsets 0, 2, 4, 6, 8; stride 12), updated in place.")
    c.shader(header(["GL_EXT_shader_explicit_arithmetic_types_int8", "GL_EXT_shader_explicit_arithmetic_types_int16",
                     "GL_EXT_shader_explicit_arithmetic_types_float16", "GL_EXT_shader_8bit_storage",
                     "GL_EXT_shader_16bit_storage"]) +
             "layout(local_size_x = 16) in;\nstruct T { uint8_t a; int16_t b; uint8_t c; float16_t h; uint d; };\n"
             "layout(std430, binding = 0) buffer B { T t[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  T v = t[i];\n"
             "  v.d = uint(v.a) * 1000u + uint(v.c) + uint(int(v.b) + 40000);\n  v.a = v.a + uint8_t(200);\n"
             "  v.b = -v.b;\n  v.h = v.h * float16_t(2.0);\n  t[i] = v;\n}\n")
    c.require("int8", "int16", "float16", "storage8", "storage16").line("dispatch 1")
    ins, outs = [], []
    a = random_ints(16, 9503, 0, 255)
    b = [x - 20000 for x in random_ints(16, 9504, 0, 40000)]
    cc = random_ints(16, 9505, 0, 255)
    h = [float(x % 64) / 4 for x in random_ints(16, 9506, 0, 999)]
    for k in range(16):
        base = 12 * k
        ins += ["  at %d" % base, "  uint8 %d" % a[k], "  int16 %d" % b[k], "  uint8 %d" % cc[k], "  half %r" % h[k]]
        outs += ["  at %d" % base, "  uint8 %d" % ((a[k] + 200) & 255), "  int16 %d" % -b[k], "  uint8 %d" % cc[k],
                 "  half %r" % (h[k] * 2), "  uint32 %d" % (a[k] * 1000 + cc[k] + b[k] + 40000)]
    c.buffer(0, ins, size=12 * 16).expect(0, outs)
    c.write(GEN)


def buffer_reference():
    """Physical storage buffers (GL_EXT_buffer_reference): pointers in push constants and in
    buffers, including a linked list whose next pointers the runner patches with real device
    addresses (`address <binding> <offset>` chunk lines)."""
    fam = "memory"
    c = Case(fam, "buffer_reference_push", "Buffer references passed in push constants: read through "
             "one pointer, write through another (OpConvertUToPtr-free PhysicalStorageBuffer access).")
    c.shader(header(["GL_EXT_buffer_reference"]) + "layout(local_size_x = 64) in;\n"
             "layout(buffer_reference, std430, buffer_reference_align = 4) buffer UintArray { uint v[]; };\n"
             "layout(push_constant) uniform PC { UintArray src; UintArray dst; uint scale; } pc;\n"
             "void main() {\n  uint i = gl_GlobalInvocationID.x;\n  pc.dst.v[i] = pc.src.v[i] * pc.scale + i;\n}\n")
    c.require("buffer_device_address").line("dispatch 2")
    src = random_ints(128, 9700, 0, 1 << 20)
    c.push(["  address 0", "  address 1", "  uint32 7"])
    c.buffer(0, values_lines("uint32", src)).buffer(1, ["  uint32 fill(128, 0)"])
    c.expect(1, values_lines("uint32", [(v * 7 + i) & U32 for i, v in enumerate(src)]))
    c.write(GEN)

    nodes = 16
    perm = list(range(1, nodes)) + [0]
    order = random_ints(nodes, 9701, 0, 1000)
    nxt = [0] * nodes
    # A single cycle through all nodes in a shuffled order.
    cyc = sorted(range(nodes), key=lambda k: order[k])
    for k in range(nodes):
        nxt[cyc[k]] = cyc[(k + 1) % nodes]
    values = random_ints(nodes, 9702, 0, 1000)
    c = Case(fam, "buffer_reference_linked_list", "A cyclic linked list of 16 nodes {uint value; "
             "Node next;} whose next fields hold device addresses; each invocation starts at its "
             "own head pointer and sums 5 + (i % 7) values along the list.")
    c.shader(header(["GL_EXT_buffer_reference"]) + "layout(local_size_x = 32) in;\n"
             "layout(buffer_reference) buffer Node;\n"
             "layout(buffer_reference, std430, buffer_reference_align = 16) buffer Node { uint value; Node next; };\n"
             "layout(std430, binding = 1) readonly buffer Heads { Node heads[]; };\n"
             "layout(std430, binding = 2) writeonly buffer Out { uint o[]; };\n"
             "void main() {\n  uint i = gl_LocalInvocationIndex;\n  Node n = heads[i % 16u];\n  uint s = 0u;\n"
             "  for (uint k = 0u; k < 5u + i % 7u; ++k) { s += n.value; n = n.next; }\n  o[i] = s;\n}\n")
    c.require("buffer_device_address").line("dispatch 1")
    chunks = []
    for k in range(nodes):
        chunks += ["  at %d" % (16 * k), "  uint32 %d" % values[k], "  address 0 %d" % (16 * nxt[k])]
    c.buffer(0, chunks, size=16 * nodes)
    c.buffer(1, ["  address 0 %d" % (16 * k) for k in range(nodes)])
    c.buffer(2, ["  uint32 fill(32, 0)"])
    exp = []
    for i in range(32):
        n, s = i % 16, 0
        for _ in range(5 + i % 7):
            s += values[n]
            n = nxt[n]
        exp.append(s)
    c.expect(2, values_lines("uint32", exp))
    c.write(GEN)


if __name__ == "__main__":
    matrix()
    geometric()
    composite()
    select_phi()
    memory()
    buffer_reference()
