"""Generates the whole-program families, each case a small shader with a Python reference:
  control_flow  heavy divergence: per-lane trip counts, break inside switch inside loops,
                continue, early return, function calls, collatz and mandelbrot
  workgroup     barriers and shared memory: tiled matrix multiply, tree reduction, prefix scan
  atomics       every atomic op on buffers and shared memory, 32- and 64-bit, histogram
  builtins      the invocation-id builtins over 3-D dispatches and workgroup shapes
  large_grid    2-D grids of a million workgroups and the 65535 dispatch limit
All results are independent of scheduling (atomics are checked through order-free totals).
"""

import math
import os
import struct
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import (Case, clean_family, header, random_ints, random_floats, values_lines, f32,
                     LINEAR_INDEX, wrap)

GEN = os.path.basename(__file__)
U32 = 0xFFFFFFFF
SHAPE_DECL = "layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;\n"


def simple(fam, name, desc, src, n, inputs, outputs, shapes="64x1x1 4x4x4 32x2x1", reqs=(), extra=None):
    """inputs/outputs: lists of (binding, type, values); outputs' values are expectations."""
    c = Case(fam, name, desc).shader(src)
    c.require(*reqs)
    if shapes:
        c.line("shapes " + shapes).line("invocations %d" % n)
    for b, t, v in inputs:
        c.buffer(b, values_lines(t, v))
    for b, t, v in outputs:
        c.buffer(b, ["  %s fill(%d, 0)" % (t, len(v))])
    for b, t, v in outputs:
        c.expect(b, values_lines(t, v))
    if extra:
        extra(c)
    c.write(GEN)


def control_flow():
    fam = "control_flow"
    clean_family(fam, GEN)
    n = 256
    x = random_ints(n, 8000, 0, 1000)

    # Per-lane trip counts with break and continue.
    def loops(v):
        acc = 0
        for k in range(v % 37):
            if k % 5 == 3:
                continue
            if acc > 400 + v:
                break
            acc += k * (v % 7 + 1)
        return acc
    simple(fam, "loop_trip_counts", "Each lane loops x % 37 times, skipping with continue and "
           "leaving early with break: lanes of one warp run different trip counts.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer Out { uint outv[]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  uint v = inv[i], acc = 0u;\n  for (uint k = 0u; k < v % 37u; ++k) {\n    if (k % 5u == 3u) continue;\n"
           "    if (acc > 400u + v) break;\n    acc += k * (v % 7u + 1u);\n  }\n  outv[i] = acc;\n}\n",
           n, [(0, "uint32", x)], [(1, "uint32", [loops(v) for v in x])])

    # switch inside nested loops, breaking out of the switch, the inner loop, and via flag the outer.
    def sw(v):
        total, done = 0, False
        for a in range(8):
            for b in range(v % 9 + 1):
                s = (a * 3 + b + v) % 6
                if s == 0:
                    total = (total + 1) & U32
                elif s in (1, 2):
                    total = (total + 10 * s) & U32
                    if total > 2000:
                        done = True
                elif s == 3:
                    total = (total + (a ^ b)) & U32
                    break_inner = (b > 3)
                    if break_inner:
                        break
                    continue
                elif s == 4:
                    total = (total * 3) & U32
                else:
                    total = (total + 7) & U32
                    if v % 11 == 0:
                        done = True
                if done:
                    break
            if done:
                break
        return total & U32
    simple(fam, "switch_in_loops", "A switch inside two nested loops: cases that fall through, "
           "break the switch, break the inner loop (from inside the switch, via continue/break), "
           "and leave the outer loop through a flag; every lane takes a different path.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer Out { uint outv[]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  uint v = inv[i], total = 0u;\n  bool done = false;\n  for (uint a = 0u; a < 8u; ++a) {\n"
           "    for (uint b = 0u; b < v % 9u + 1u; ++b) {\n      uint s = (a * 3u + b + v) % 6u;\n"
           "      switch (s) {\n        case 0u: total += 1u; break;\n        case 1u:\n        case 2u:\n"
           "          total += 10u * s;\n          if (total > 2000u) done = true;\n          break;\n"
           "        case 3u:\n          total += a ^ b;\n"
           "          if (b > 3u) break;\n          continue;\n        case 4u: total *= 3u; break;\n"
           "        default:\n          total += 7u;\n          if (v % 11u == 0u) done = true;\n          break;\n"
           "      }\n      if (s == 3u) break;\n      if (done) break;\n    }\n    if (done) break;\n  }\n"
           "  outv[i] = total;\n}\n",
           n, [(0, "uint32", x)], [(1, "uint32", [sw(v) for v in x])])

    # Early return and function calls with inout parameters.
    def fn(v):
        if v % 4 == 0:
            return 12345
        a, b = v, v * 2 + 1
        for _ in range(v % 5):
            a, b = (a + b) & U32, (a ^ b) & U32
        return (a * 3 + b) & U32 if v % 3 else b
    simple(fam, "early_return_and_calls", "Invocations with x % 4 == 0 return early after writing; "
           "the rest call a function with inout parameters inside a loop and another with an early "
           "return of its own.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer Out { uint outv[]; };\n"
           "void step_pair(inout uint a, inout uint b) { uint t = a + b; b = a ^ b; a = t; }\n"
           "uint combine(uint a, uint b, uint v) { if (v % 3u == 0u) return b; return a * 3u + b; }\n"
           "void main() {\n  uint i = " + LINEAR_INDEX + ";\n  uint v = inv[i];\n"
           "  if (v % 4u == 0u) { outv[i] = 12345u; return; }\n  uint a = v, b = v * 2u + 1u;\n"
           "  for (uint k = 0u; k < v % 5u; ++k) step_pair(a, b);\n  outv[i] = combine(a, b, v);\n}\n",
           n, [(0, "uint32", x)], [(1, "uint32", [fn(v) for v in x])])

    def collatz(v):
        steps = 0
        v = v + 1
        while v != 1 and steps < 500:
            v = v // 2 if v % 2 == 0 else 3 * v + 1
            steps += 1
        return steps
    simple(fam, "collatz", "Collatz step counts: a while loop whose trip count varies wildly per lane.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer Out { uint outv[]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  uint v = inv[i] + 1u, steps = 0u;\n  while (v != 1u && steps < 500u) {\n"
           "    v = (v % 2u == 0u) ? v / 2u : 3u * v + 1u;\n    steps++;\n  }\n  outv[i] = steps;\n}\n",
           n, [(0, "uint32", x)], [(1, "uint32", [collatz(v) for v in x])])

    # do-while and a loop whose condition sits at the bottom, with nested ifs (phi-heavy).
    def dowhile(v):
        r, k = 0, 0
        while True:
            if k & 1:
                r += k if v & 2 else 2 * k
            else:
                r ^= v + k
            k += 1
            if not (k < (v & 15) + 1):
                break
        return r & U32
    simple(fam, "do_while_phi", "do-while with nested selects; values flow through phis across iterations.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer Out { uint outv[]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  uint v = inv[i], r = 0u, k = 0u;\n  do {\n    if ((k & 1u) != 0u) r += ((v & 2u) != 0u) ? k : 2u * k;\n"
           "    else r ^= v + k;\n    k++;\n  } while (k < (v & 15u) + 1u);\n  outv[i] = r;\n}\n",
           n, [(0, "uint32", x)], [(1, "uint32", [dowhile(v) for v in x])])

    # Mandelbrot on a 32x16 grid: float loops with divergent exits. Escape counts are checked
    # with a coarse grid chosen away from the boundary-sensitive points.
    w, h, iters = 32, 16, 64
    out = []
    for py in range(h):
        for px in range(w):
            cx = f32(-2.0 + f32(px * f32(2.5 / w)))
            cy = f32(-1.0 + f32(py * f32(2.0 / h)))
            zx = zy = 0.0
            k = 0
            while k < iters:
                nx = f32(f32(f32(zx * zx) - f32(zy * zy)) + cx)
                zy = f32(f32(f32(2.0 * zx) * zy) + cy)
                zx = nx
                if f32(f32(zx * zx) + f32(zy * zy)) > 4.0:
                    break
                k += 1
            out.append(k)
    c = Case(fam, "mandelbrot", "Mandelbrot escape counts on a 32x16 grid (one invocation per "
             "pixel, 8x8 workgroups): float loops with per-lane exits. Compared within 2 "
             "iterations, since fused multiply-adds may move points near the set's boundary.")
    c.shader(header() + "layout(local_size_x = 8, local_size_y = 8) in;\n"
             "layout(std430, binding = 0) buffer Out { float outv[]; };\nvoid main() {\n"
             "  uvec2 p = gl_GlobalInvocationID.xy;\n  float cx = -2.0 + float(p.x) * (2.5 / 32.0);\n"
             "  float cy = -1.0 + float(p.y) * (2.0 / 16.0);\n  float zx = 0.0, zy = 0.0;\n  uint k = 0u;\n"
             "  for (; k < 64u; ++k) {\n    float nx = zx * zx - zy * zy + cx;\n    zy = 2.0 * zx * zy + cy;\n"
             "    zx = nx;\n    if (zx * zx + zy * zy > 4.0) break;\n  }\n  outv[p.y * 32u + p.x] = float(k);\n}\n")
    c.line("dispatch 4 2 1")
    c.buffer(0, ["  float fill(%d, 0)" % (w * h)])
    c.expect(0, values_lines("float", [float(v) for v in out], prefix="abs=2 "))
    c.write(GEN)


def workgroup():
    fam = "workgroup"
    clean_family(fam, GEN)
    # Tiled matrix multiply: C (32x32) = A (32x48) * B (48x32), 16x16 tiles through shared memory.
    M, K, N_, T = 32, 48, 32, 16
    a = [float(v % 7 - 3) for v in random_ints(M * K, 8100, 0, 1000)]
    b = [float(v % 5 - 2) for v in random_ints(K * N_, 8101, 0, 1000)]
    cm = [sum(a[r * K + k] * b[k * N_ + col] for k in range(K)) for r in range(M) for col in range(N_)]
    c = Case(fam, "tiled_matmul", "C = A * B (32x48 by 48x32, int-valued floats so the result is exact) "
             "with 16x16 tiles staged through shared memory and two barriers per tile.")
    c.shader(header() + "layout(local_size_x = 16, local_size_y = 16) in;\n"
             "layout(std430, binding = 0) readonly buffer A { float a[]; };\n"
             "layout(std430, binding = 1) readonly buffer B { float b[]; };\n"
             "layout(std430, binding = 2) writeonly buffer C { float c[]; };\n"
             "shared float tile_a[16][16];\nshared float tile_b[16][16];\n"
             "void main() {\n  uint row = gl_GlobalInvocationID.y, col = gl_GlobalInvocationID.x;\n"
             "  uint ty = gl_LocalInvocationID.y, tx = gl_LocalInvocationID.x;\n  float acc = 0.0;\n"
             "  for (uint t = 0u; t < 48u; t += 16u) {\n    tile_a[ty][tx] = a[row * 48u + t + tx];\n"
             "    tile_b[ty][tx] = b[(t + ty) * 32u + col];\n    barrier();\n"
             "    for (uint k = 0u; k < 16u; ++k) acc += tile_a[ty][k] * tile_b[k][tx];\n    barrier();\n  }\n"
             "  c[row * 32u + col] = acc;\n}\n")
    c.line("dispatch 2 2 1")
    c.buffer(0, values_lines("float", a)).buffer(1, values_lines("float", b))
    c.buffer(2, ["  float fill(%d, 0)" % (M * N_)])
    c.expect(2, values_lines("float", cm))
    c.write(GEN)

    # Tree reduction, workgroup size from the shape spec constants (sizes are powers of two).
    n = 1024
    v = random_ints(n, 8102, 0, 1 << 20)
    c = Case(fam, "tree_reduction", "Per-workgroup sum by halving strides in shared memory with a "
             "barrier per level; the workgroup size comes from specialization constants, so each "
             "shape checks its own partial sums.")
    c.shader(header() + SHAPE_DECL + "layout(std430, binding = 0) readonly buffer In { uint inv[]; };\n"
             "layout(std430, binding = 1) writeonly buffer Out { uint sums[]; };\nshared uint partial[1024];\n"
             "void main() {\n  uint size = gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z;\n"
             "  uint l = gl_LocalInvocationIndex;\n  partial[l] = inv[gl_WorkGroupID.x * size + l];\n  barrier();\n"
             "  for (uint stride = size / 2u; stride > 0u; stride /= 2u) {\n"
             "    if (l < stride) partial[l] += partial[l + stride];\n    barrier();\n  }\n"
             "  if (l == 0u) sums[gl_WorkGroupID.x] = partial[0];\n}\n")
    shapes = [("256x1x1", 256), ("64x1x1", 64), ("16x4x4", 256), ("8x8x1", 64), ("1024x1x1", 1024), ("4x2x1", 8)]
    c.line("shapes " + " ".join(s for s, _ in shapes)).line("invocations %d" % n)
    c.buffer(0, values_lines("uint32", v)).buffer(1, ["  uint32 fill(128, 0)"])
    for s, size in shapes:
        sums = [sum(v[g * size:(g + 1) * size]) & U32 for g in range(n // size)]
        c.expect(1, values_lines("uint32", sums), shape=s)
    c.write(GEN)

    # Hillis-Steele inclusive scan over 512 elements per workgroup, double-buffered.
    v = random_ints(1024, 8103, 0, 1000)
    scan = []
    for g in range(2):
        run = 0
        for x in v[g * 512:(g + 1) * 512]:
            run += x
            scan.append(run & U32)
    simple(fam, "prefix_scan", "Inclusive prefix sum of 512 elements per workgroup (Hillis-Steele, "
           "ping-pong shared buffers, a barrier per step).",
           header() + "layout(local_size_x = 512) in;\nlayout(std430, binding = 0) readonly buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Out { uint outv[]; };\nshared uint buf[2][512];\n"
           "void main() {\n  uint l = gl_LocalInvocationIndex;\n  uint g = gl_WorkGroupID.x * 512u + l;\n"
           "  buf[0][l] = inv[g];\n  barrier();\n  uint src = 0u;\n  for (uint off = 1u; off < 512u; off *= 2u) {\n"
           "    uint val = buf[src][l];\n    if (l >= off) val += buf[src][l - off];\n    buf[1u - src][l] = val;\n"
           "    src = 1u - src;\n    barrier();\n  }\n  outv[g] = buf[src][l];\n}\n",
           0, [(0, "uint32", v)], [(1, "uint32", scan)], shapes=None,
           extra=lambda c: c.line("dispatch 2"))

    # Transpose through shared memory in a 3-D workgroup, reading a neighbour's write.
    v = random_ints(512, 8104, 0, U32)
    out = [0] * 512
    for g in range(8):
        for l in range(64):
            x, y, z = l % 4, (l // 4) % 4, l // 16
            src_l = ((3 - z) * 16 + (3 - y) * 4 + (3 - x))
            out[g * 64 + l] = v[g * 64 + src_l]
    simple(fam, "shared_reverse_3d", "4x4x4 workgroups write shared memory, barrier, then read the "
           "element written by the mirrored invocation (3-x, 3-y, 3-z).",
           header() + "layout(local_size_x = 4, local_size_y = 4, local_size_z = 4) in;\n"
           "layout(std430, binding = 0) readonly buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Out { uint outv[]; };\nshared uint cube[4][4][4];\n"
           "void main() {\n  uvec3 l = gl_LocalInvocationID;\n  uint base = gl_WorkGroupID.x * 64u;\n"
           "  cube[l.z][l.y][l.x] = inv[base + gl_LocalInvocationIndex];\n  barrier();\n"
           "  outv[base + gl_LocalInvocationIndex] = cube[3u - l.z][3u - l.y][3u - l.x];\n}\n",
           0, [(0, "uint32", v)], [(1, "uint32", out)], shapes=None, extra=lambda c: c.line("dispatch 8"))

    # Barrier inside a uniform loop with divergent work between barriers.
    v = random_ints(256, 8105, 0, 100)
    out = []
    for g in range(2):
        cur = v[g * 128:(g + 1) * 128]
        for r in range(4):
            cur = [(cur[(l + 1) % 128] + (l % (r + 2))) for l in range(128)]
        out += cur
    simple(fam, "barrier_in_loop", "Four rounds of: every invocation reads its right neighbour from "
           "shared memory, does divergent work, barrier, writes back, barrier.",
           header() + "layout(local_size_x = 128) in;\nlayout(std430, binding = 0) readonly buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) writeonly buffer Out { uint outv[]; };\nshared uint s[128];\n"
           "void main() {\n  uint l = gl_LocalInvocationIndex;\n  s[l] = inv[gl_WorkGroupID.x * 128u + l];\n  barrier();\n"
           "  for (uint r = 0u; r < 4u; ++r) {\n    uint val = s[(l + 1u) % 128u];\n"
           "    uint extra = 0u;\n    for (uint k = 0u; k < l % (r + 2u); ++k) extra++;\n    barrier();\n"
           "    s[l] = val + extra;\n    barrier();\n  }\n  outv[gl_WorkGroupID.x * 128u + l] = s[l];\n}\n",
           0, [(0, "uint32", v)], [(1, "uint32", out)], shapes=None, extra=lambda c: c.line("dispatch 2"))

    # Null-initialized shared variables (shaderZeroInitializeWorkgroupMemory): every workgroup
    # starts from zero although the previous one left other values behind.
    groups = 16
    out = []
    for g in range(groups):
        out += [sum(l + 1 for l in range(64) if l % 8 == k) for k in range(8)] + [0] * 8
    simple(fam, "zero_initialized_shared", "Shared variables with a null initializer (an array "
           "counted into with atomics, a struct, a vector) read zero in each of 16 workgroups, "
           "although every workgroup overwrites them before it ends.",
           header(("GL_EXT_null_initializer",)) + "layout(local_size_x = 64) in;\n"
           "layout(std430, binding = 0) writeonly buffer Out { uint outv[]; };\n"
           "struct S { int a; float b; uvec3 c; };\nshared uint counters[8] = {};\nshared S s = {};\n"
           "shared vec4 v = {};\nvoid main() {\n  uint l = gl_LocalInvocationIndex, base = gl_WorkGroupID.x * 16u;\n"
           "  atomicAdd(counters[l % 8u], l + 1u);\n  barrier();\n  if (l < 8u) outv[base + l] = counters[l];\n"
           "  if (l == 8u) outv[base + 8u] = uint(s.a);\n  if (l == 9u) outv[base + 9u] = floatBitsToUint(s.b);\n"
           "  if (l == 10u) outv[base + 10u] = s.c.x | s.c.y | s.c.z;\n"
           "  if (l == 11u) outv[base + 11u] = floatBitsToUint(v.x) | floatBitsToUint(v.y) | floatBitsToUint(v.z) | floatBitsToUint(v.w);\n"
           "  barrier();\n  if (l == 0u) { s.a = -1; s.b = 2.0; s.c = uvec3(3u); v = vec4(4.0); }\n"
           "  counters[l % 8u] = 0xdeadu;\n}\n",
           0, [], [(0, "uint32", out)], shapes=None, reqs=("zero_initialize_workgroup_memory",),
           extra=lambda c: c.line("target vulkan1.3").line("dispatch %d" % groups))

    # VK_KHR_workgroup_memory_explicit_layout: Block-decorated shared variables alias one region.
    explicit = "explicit layout: lavapipe (Mesa 22.3) lacks VK_KHR_workgroup_memory_explicit_layout"
    mem = bytearray(256)
    for l in range(64):
        mem[4 * l:4 * l + 4] = ((l * 0x01010101 + 0x03020100) & U32).to_bytes(4, "little")
    u16 = lambda off: int.from_bytes(mem[off:off + 2], "little")
    u32 = lambda off: int.from_bytes(mem[off:off + 4], "little")
    out = [mem[4 * l + 1] | (u16(2 * (2 * l + 1)) << 8)
           for l in range(64)]
    out += [u32(16 * l + 4) for l in range(16)]
    simple(fam, "explicit_layout_aliased_views", "Four Block shared variables (uint[64], uint8_t[256], "
           "uint16_t[128], uvec4[16]) alias one region: words written through the first view are read "
           "back as bytes, halves and vector components through the others.",
           header(("GL_EXT_shared_memory_block", "GL_EXT_shader_explicit_arithmetic_types_int8",
                   "GL_EXT_shader_explicit_arithmetic_types_int16")) + "layout(local_size_x = 64) in;\n"
           "layout(std430, binding = 0) writeonly buffer Out { uint outv[]; };\n"
           "shared Words { uint w[64]; } words;\nshared Bytes { uint8_t b[256]; } bytes;\n"
           "shared Halves { uint16_t h[128]; } halves;\nshared Vecs { uvec4 v[16]; } vecs;\n"
           "void main() {\n  uint l = gl_LocalInvocationIndex;\n  words.w[l] = l * 0x01010101u + 0x03020100u;\n"
           "  barrier();\n  outv[l] = uint(bytes.b[l * 4u + 1u]) | (uint(halves.h[l * 2u + 1u]) << 8);\n"
           "  if (l < 16u) outv[64u + l] = vecs.v[l].y;\n}\n",
           0, [], [(0, "uint32", out)], shapes=None,
           reqs=("workgroup_explicit_layout", "workgroup_explicit_layout_8bit", "workgroup_explicit_layout_16bit",
                 "int8", "int16"),
           extra=lambda c: c.line("skip_on lavapipe " + explicit).line("dispatch 1"))

    # Scalar layout: vec3 members packed at 12 bytes, seen through a flat word view; the bytes
    # view writes the last word, the word view reads it.
    mem = bytearray(128)
    for l in range(8):
        for k, v in enumerate((float(l), l + 0.5, -float(l))):
            mem[12 * l + 4 * k:12 * l + 4 * k + 4] = struct.pack("<f", f32(v))
    mem[96:100] = bytes([0x11, 0x22, 0x33, 0x44])
    out = [int.from_bytes(mem[4 * k:4 * k + 4], "little") for k in range(25)]
    simple(fam, "explicit_layout_scalar_alias", "A scalar-layout Block shared variable (vec3[8] at a "
           "12-byte stride, then a uint) written member by member, a uint8_t view writing the uint's "
           "bytes, and a uint[25] view reading all of it back.",
           header(("GL_EXT_shared_memory_block", "GL_EXT_scalar_block_layout",
                   "GL_EXT_shader_explicit_arithmetic_types_int8")) + "layout(local_size_x = 32) in;\n"
           "layout(std430, binding = 0) writeonly buffer Out { uint outv[]; };\n"
           "layout(scalar) shared Packed { vec3 p[8]; uint tail; } packed;\n"
           "layout(scalar) shared Bytes { uint8_t b[100]; } bytes;\nlayout(scalar) shared Words { uint f[25]; } words;\n"
           "void main() {\n  uint l = gl_LocalInvocationIndex;\n"
           "  if (l < 8u) packed.p[l] = vec3(float(l), float(l) + 0.5, -float(l));\n"
           "  if (l >= 8u && l < 12u) bytes.b[96u + l - 8u] = uint8_t(0x11u * (l - 7u));\n  barrier();\n"
           "  if (l < 25u) outv[l] = words.f[l];\n}\n",
           0, [], [(0, "uint32", out)], shapes=None,
           reqs=("workgroup_explicit_layout", "workgroup_explicit_layout_scalar", "workgroup_explicit_layout_8bit",
                 "int8"),
           extra=lambda c: c.line("skip_on lavapipe " + explicit).line("dispatch 1"))


def atomics():
    fam = "atomics"
    clean_family(fam, GEN)
    n = 1024
    groups = 8
    ops = {
        "add": ("atomicAdd", lambda a, b: a + b, 0),
        "min": ("atomicMin", min, None),
        "max": ("atomicMax", max, None),
        "and": ("atomicAnd", lambda a, b: a & b, None),
        "or": ("atomicOr", lambda a, b: a | b, 0),
        "xor": ("atomicXor", lambda a, b: a ^ b, 0),
    }
    for t, gt, ext, reqs, bits in (("uint32", "uint", [], [], 32), ("int32", "int", [], [], 32),
                                   ("uint64", "uint64_t", ["GL_EXT_shader_explicit_arithmetic_types_int64",
                                                           "GL_EXT_shader_atomic_int64"], ["int64", "atomic_int64"], 64),
                                   ("int64", "int64_t", ["GL_EXT_shader_explicit_arithmetic_types_int64",
                                                         "GL_EXT_shader_atomic_int64"], ["int64", "atomic_int64"], 64)):
        signed = t.startswith("int")
        lo, hi = (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)
        v = [wrap(x, t) for x in random_ints(n, 8200 + bits + signed, lo, hi)]
        slots = 16
        init = {"add": 5, "min": hi, "max": lo, "and": wrap(-1, t), "or": 0, "xor": 0}
        body = "".join("  %s(r_%s[i %% %du], x);\n" % (fn, op, slots) for op, (fn, _, _) in ops.items())
        src = header(ext) + SHAPE_DECL + "layout(std430, binding = 0) readonly buffer In { %s inv[]; };\n" % gt
        src += "layout(std430, binding = 1) buffer R { %s };\n" % " ".join("%s r_%s[%d];" % (gt, op, slots) for op in ops)
        src += "void main() {\n  uint i = %s;\n  %s x = inv[i];\n" % (LINEAR_INDEX, gt) + body + "}\n"
        expected = []
        for op, (_, fn, _) in ops.items():
            for s in range(slots):
                acc = init[op]
                for x in v[s::slots]:
                    acc = wrap(fn(acc, x), t)
                expected.append(acc)
        c = Case(fam, "buffer_ops_" + t, "atomicAdd/Min/Max/And/Or/Xor on %s storage-buffer words, %d "
                 "invocations folding into 16 slots per op: the totals do not depend on order." % (t, n))
        c.shader(src).require(*reqs).line("shapes 64x1x1 128x1x1 8x8x2").line("invocations %d" % n)
        c.buffer(0, values_lines(t, v))
        c.buffer(1, ["  %s fill(%d, %d)" % (t, slots, init[op]) for op in ops])
        c.expect(1, values_lines(t, expected))
        c.write(GEN)

        # The same through shared memory, then one invocation per workgroup copies out.
        src = header(ext) + "layout(local_size_x = 128) in;\n"
        src += "layout(std430, binding = 0) readonly buffer In { %s inv[]; };\n" % gt
        src += "layout(std430, binding = 1) buffer R { %s res[]; };\n" % gt
        def lit(value):
            # GLSL has no literal for INT_MIN; 64-bit literals need their suffix.
            suffix = {"uint32": "u", "int32": "", "uint64": "ul", "int64": "l"}[t]
            if value == lo and signed:
                return "%s(%d%s - 1%s)" % (gt, lo + 1, suffix, suffix)
            return "%s(%d%s)" % (gt, value, suffix)
        src += "shared %s s[6][16];\nconst %s kInit[6] = %s[6](%s);\n" % (
            gt, gt, gt, ", ".join(lit(init[op]) for op in ops))
        src += ("void main() {\n  uint l = gl_LocalInvocationIndex;\n  if (l < 96u) s[l / 16u][l %% 16u] = kInit[l / 16u];\n"
                "  barrier();\n  %s x = inv[gl_WorkGroupID.x * 128u + l];\n" % gt)
        src += "".join("  %s(s[%d][l %% 16u], x);\n" % (fn, k) for k, (op, (fn, _, _)) in enumerate(ops.items()))
        src += "  barrier();\n  if (l < 96u) res[gl_WorkGroupID.x * 96u + l] = s[l / 16u][l % 16u];\n}\n"
        exp = []
        for g in range(groups):
            chunk = v[g * 128:(g + 1) * 128]
            for op, (_, fn, _) in ops.items():
                for s in range(16):
                    acc = init[op]
                    for x in chunk[s::16]:
                        acc = wrap(fn(acc, x), t)
                    exp.append(acc)
        c = Case(fam, "shared_ops_" + t, "The six folding atomics on %s words in shared memory, per "
                 "workgroup, copied out after a barrier." % t)
        sreqs = reqs + (["shared_atomic_int64"] if bits == 64 else [])
        c.shader(src).require(*sreqs).line("dispatch %d" % groups)
        c.buffer(0, values_lines(t, v)).buffer(1, ["  %s fill(%d, 0)" % (t, groups * 96)])
        c.expect(1, values_lines(t, exp))
        c.write(GEN)

    # Exchange and compare-swap: order-free formulations.
    simple(fam, "exchange_own_slot", "atomicExchange on each invocation's own slot returns the old "
           "value and stores the new one.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer S { uint slot[]; };\n"
           "layout(std430, binding = 1) buffer O { uint old[]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  old[i] = atomicExchange(slot[i], i * 7u + 1u);\n}\n", 256, [],
           [(1, "uint32", [x * 3 for x in range(256)])],
           extra=lambda c: (c.sections.__setitem__(slice(0, 0), ["buffer 0 storage", "  uint32 iota(256, 0, 3)"]),
                            c.expect(0, ["  uint32 iota(256, 1, 7)"])))
    simple(fam, "compswap_one_winner", "Every invocation tries atomicCompSwap(flag[i % 16], 0, i + 1); "
           "exactly one per flag wins, counted with atomicAdd; the flag then holds a value congruent "
           "to its index.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer F { uint flag[16]; uint winners[16]; uint ok[16]; };\n"
           "void main() {\n  uint i = " + LINEAR_INDEX + ";\n  uint s = i % 16u;\n"
           "  if (atomicCompSwap(flag[s], 0u, i + 1u) == 0u) atomicAdd(winners[s], 1u);\n"
           "  memoryBarrierBuffer();\n}\n", 1024, [], [],
           extra=lambda c: (c.buffer(0, ["  uint32 fill(48, 0)"]), c.expect(0, ["  at 64", "  uint32 fill(16, 1)"])))
    v = random_ints(4096, 8300, 0, 1 << 30)
    hist = [0] * 64
    for x in v:
        hist[(x ^ (x >> 7)) % 64] += 1
    simple(fam, "histogram", "64-bin histogram of 4096 values: per-workgroup bins in shared memory "
           "with atomicAdd, merged into the global bins with atomicAdd.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) readonly buffer In { uint inv[]; };\n"
           "layout(std430, binding = 1) buffer H { uint bins[64]; };\nshared uint local_bins[64];\n"
           "void main() {\n  uint size = gl_WorkGroupSize.x * gl_WorkGroupSize.y * gl_WorkGroupSize.z;\n"
           "  uint l = gl_LocalInvocationIndex;\n  for (uint b = l; b < 64u; b += size) local_bins[b] = 0u;\n"
           "  barrier();\n  uint x = inv[" + LINEAR_INDEX + "];\n  atomicAdd(local_bins[(x ^ (x >> 7)) % 64u], 1u);\n"
           "  barrier();\n  for (uint b = l; b < 64u; b += size) atomicAdd(bins[b], local_bins[b]);\n}\n",
           4096, [(0, "uint32", v)], [(1, "uint32", hist)], shapes="64x1x1 256x1x1 16x16x1 8x2x2")
    simple(fam, "counter_unique_slots", "Each invocation takes a ticket with atomicAdd and marks "
           "that slot: every slot is marked exactly once and the counter ends at the total.",
           header() + SHAPE_DECL + "layout(std430, binding = 0) buffer C { uint counter; uint marks[]; };\n"
           "void main() {\n  uint t = atomicAdd(counter, 1u);\n  atomicAdd(marks[t], 1u);\n}\n", 512, [], [],
           extra=lambda c: (c.buffer(0, ["  uint32 fill(513, 0)"]), c.expect(0, ["  uint32 512", "  uint32 fill(512, 1)"])))

    # Float atomics (GL_EXT_shader_atomic_float / float2): integer-valued addends keep the
    # sum exact in any order; min/max are order-free anyway.
    v = [float(x % 201 - 100) for x in random_ints(1024, 8400, 0, 1 << 20)]
    sums = [sum(v[s::16]) for s in range(16)]
    simple(fam, "float_add_buffer", "atomicAdd on float storage-buffer words (16 slots, 1024 "
           "integer-valued addends, so any order is exact).",
           header(["GL_EXT_shader_atomic_float"]) + SHAPE_DECL +
           "layout(std430, binding = 0) readonly buffer In { float inv[]; };\n"
           "layout(std430, binding = 1) buffer R { float slots[16]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  atomicAdd(slots[i % 16u], inv[i]);\n}\n", 1024, [(0, "float", v)], [(1, "float", sums)],
           reqs=["atomic_float_add"])
    simple(fam, "float_add_shared", "atomicAdd on float shared memory per workgroup, then one "
           "atomicAdd per slot into the buffer.",
           header(["GL_EXT_shader_atomic_float"]) + "layout(local_size_x = 128) in;\n"
           "layout(std430, binding = 0) readonly buffer In { float inv[]; };\n"
           "layout(std430, binding = 1) buffer R { float slots[16]; };\nshared float s[16];\n"
           "void main() {\n  uint l = gl_LocalInvocationIndex;\n  if (l < 16u) s[l] = 0.0;\n  barrier();\n"
           "  atomicAdd(s[l % 16u], inv[gl_WorkGroupID.x * 128u + l]);\n  barrier();\n"
           "  if (l < 16u) atomicAdd(slots[l], s[l]);\n}\n", 0, [(0, "float", v)], [(1, "float", sums)],
           shapes=None, reqs=["atomic_float_add", "shared_atomic_float_add"], extra=lambda c: c.line("dispatch 8"))
    fv = random_floats(1024, 8401, -1000, 1000)
    simple(fam, "float_min_max_buffer", "atomicMin and atomicMax on float storage-buffer words "
           "(GL_EXT_shader_atomic_float2).",
           header(["GL_EXT_shader_atomic_float2"]) + SHAPE_DECL +
           "layout(std430, binding = 0) readonly buffer In { float inv[]; };\n"
           "layout(std430, binding = 1) buffer R { float lo[16]; float hi[16]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
           "  atomicMin(lo[i % 16u], inv[i]);\n  atomicMax(hi[i % 16u], inv[i]);\n}\n", 1024,
           [(0, "float", fv)], [], reqs=["atomic_float_minmax"],
           extra=lambda c: (c.buffer(1, ["  float fill(16, inf)", "  float fill(16, -inf)"]),
                            c.expect(1, values_lines("float", [min(fv[s::16]) for s in range(16)] +
                                                     [max(fv[s::16]) for s in range(16)]))))
    float_atomic_variants(fam, v, sums, fv)


def float_atomic_variants(fam, v, sums, fv):
    """The float atomics not covered above, one case per feature bit of VK_EXT_shader_atomic_float
    / _float2 that vksim advertises: 64-bit add (buffer, shared), min/max in shared memory and on
    doubles, and exchange (the Float32/64Atomics bits: load, store, exchange)."""
    shared_add = ("layout(local_size_x = 128) in;\n"
                  "layout(std430, binding = 0) readonly buffer In { T inv[]; };\n"
                  "layout(std430, binding = 1) buffer R { T slots[16]; };\nshared T s[16];\n"
                  "void main() {\n  uint l = gl_LocalInvocationIndex;\n  if (l < 16u) s[l] = T(0);\n  barrier();\n"
                  "  atomicAdd(s[l % 16u], inv[gl_WorkGroupID.x * 128u + l]);\n  barrier();\n"
                  "  if (l < 16u) atomicAdd(slots[l], s[l]);\n}\n")
    buffer_add = ("layout(std430, binding = 0) readonly buffer In { T inv[]; };\n"
                  "layout(std430, binding = 1) buffer R { T slots[16]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
                  "  atomicAdd(slots[i % 16u], inv[i]);\n}\n")
    simple(fam, "float64_add_buffer", "atomicAdd on double storage-buffer words (integer-valued "
           "addends: exact in any order).",
           header(["GL_EXT_shader_atomic_float"]) + SHAPE_DECL + buffer_add.replace("T ", "double "),
           1024, [(0, "double", v)], [(1, "double", sums)], reqs=["float64", "atomic_float64_add"])
    simple(fam, "float64_add_shared", "atomicAdd on double shared memory per workgroup, then one "
           "atomicAdd per slot into the buffer.",
           header(["GL_EXT_shader_atomic_float"]) + shared_add.replace("T ", "double ").replace("T(0)", "0.0lf"),
           0, [(0, "double", v)], [(1, "double", sums)], shapes=None,
           reqs=["float64", "atomic_float64_add", "shared_atomic_float64_add"],
           extra=lambda c: c.line("dispatch 8"))
    minmax_buffer = ("layout(std430, binding = 0) readonly buffer In { T inv[]; };\n"
                     "layout(std430, binding = 1) buffer R { T lo[16]; T hi[16]; };\nvoid main() {\n  uint i = " + LINEAR_INDEX + ";\n"
                     "  atomicMin(lo[i % 16u], inv[i]);\n  atomicMax(hi[i % 16u], inv[i]);\n}\n")
    minmax_shared = ("layout(local_size_x = 128) in;\n"
                     "layout(std430, binding = 0) readonly buffer In { T inv[]; };\n"
                     "layout(std430, binding = 1) buffer R { T lo[16]; T hi[16]; };\nshared T slo[16];\nshared T shi[16];\n"
                     "void main() {\n  uint l = gl_LocalInvocationIndex;\n"
                     "  if (l < 16u) { slo[l] = T(1e30); shi[l] = T(-1e30); }\n  barrier();\n"
                     "  T x = inv[gl_WorkGroupID.x * 128u + l];\n"
                     "  atomicMin(slo[l % 16u], x);\n  atomicMax(shi[l % 16u], x);\n  barrier();\n"
                     "  if (l < 16u) { atomicMin(lo[l], slo[l]); atomicMax(hi[l], shi[l]); }\n}\n")
    expected_minmax = [min(fv[s::16]) for s in range(16)] + [max(fv[s::16]) for s in range(16)]
    for t, prefix, reqs in (("float", "float", []), ("double", "float64", ["float64"])):
        buffer_req = "atomic_float64_minmax" if t == "double" else "atomic_float_minmax"
        shared_req = "shared_" + buffer_req
        init = lambda c, t=t: c.buffer(1, ["  %s fill(16, inf)" % t, "  %s fill(16, -inf)" % t])
        if t == "double":
            simple(fam, "float64_min_max_buffer", "atomicMin and atomicMax on double storage-buffer "
                   "words (GL_EXT_shader_atomic_float2).",
                   header(["GL_EXT_shader_atomic_float2"]) + SHAPE_DECL + minmax_buffer.replace("T ", "double "),
                   1024, [(0, "double", fv)], [], reqs=reqs + [buffer_req],
                   extra=lambda c: (init(c), c.expect(1, values_lines("double", expected_minmax))))
        simple(fam, prefix + "_min_max_shared", "atomicMin and atomicMax on %s shared memory per "
               "workgroup, then into the buffer (GL_EXT_shader_atomic_float2)." % t,
               header(["GL_EXT_shader_atomic_float2"]) +
               minmax_shared.replace("T ", t + " ").replace("T(", t + "("),
               0, [(0, t, fv)], [], shapes=None, reqs=reqs + [buffer_req, shared_req],
               extra=lambda c, t=t: (c.line("dispatch 8"), init(c),
                                     c.expect(1, values_lines(t, expected_minmax))))
    # Exchange: each invocation swaps its own buffer word and its own shared word, and writes
    # back what it found there, so the results do not depend on the order.
    exchange = ("layout(local_size_x = 64) in;\n"
                "layout(std430, binding = 0) buffer Words { T words[]; };\n"
                "layout(std430, binding = 1) buffer Found { T found[]; };\nshared T s[64];\n"
                "void main() {\n  uint l = gl_LocalInvocationIndex;\n  uint i = gl_GlobalInvocationID.x;\n"
                "  s[l] = T(l);\n  barrier();\n"
                "  T old = atomicExchange(words[i], words[i] * T(2));\n"
                "  T old_shared = atomicExchange(s[l], T(0));\n"
                "  found[2u * i] = old;\n  found[2u * i + 1u] = old_shared + s[l];\n}\n")
    for t, prefix, reqs in (("float", "float", []), ("double", "float64", ["float64"])):
        key = "atomic_float64_exchange" if t == "double" else "atomic_float_exchange"
        words = v[:256]
        found = []
        for i, w in enumerate(words):
            found += [w, float(i % 64)]
        simple(fam, prefix + "_exchange", "atomicExchange on %s storage-buffer and shared words "
               "(the Float%dAtomics bits of VK_EXT_shader_atomic_float)." % (t, 64 if t == "double" else 32),
               header(["GL_EXT_shader_atomic_float"]) + exchange.replace("T ", t + " ").replace("T(", t + "("),
               0, [(0, t, words)], [(1, t, found)], shapes=None,
               reqs=reqs + [key, "shared_" + key],
               extra=lambda c, t=t, words=words: (c.line("dispatch 4"),
                                                  c.expect(0, values_lines(t, [2 * w for w in words]))))


def builtins():
    fam = "builtins"
    clean_family(fam, GEN)
    shapes = [(4, 2, 2), (8, 1, 1), (1, 4, 2), (2, 2, 2)]
    dispatch = (3, 2, 2)
    c = Case(fam, "ids_3d", "gl_GlobalInvocationID, gl_LocalInvocationID, gl_LocalInvocationIndex, "
             "gl_WorkGroupID, gl_NumWorkGroups and gl_WorkGroupSize over a 3x2x2 dispatch, for "
             "several workgroup shapes (specialization constants). Each invocation writes 16 words "
             "at its global linear index.")
    c.shader(header() + SHAPE_DECL + "layout(std430, binding = 0) writeonly buffer Out { uint o[]; };\n"
             "void main() {\n  uvec3 size = gl_WorkGroupSize * gl_NumWorkGroups;\n  uvec3 g = gl_GlobalInvocationID;\n"
             "  uint idx = (g.z * size.y + g.y) * size.x + g.x;\n  uint b = idx * 16u;\n"
             "  o[b + 0u] = g.x; o[b + 1u] = g.y; o[b + 2u] = g.z;\n"
             "  o[b + 3u] = gl_LocalInvocationID.x; o[b + 4u] = gl_LocalInvocationID.y; o[b + 5u] = gl_LocalInvocationID.z;\n"
             "  o[b + 6u] = gl_LocalInvocationIndex;\n"
             "  o[b + 7u] = gl_WorkGroupID.x; o[b + 8u] = gl_WorkGroupID.y; o[b + 9u] = gl_WorkGroupID.z;\n"
             "  o[b + 10u] = gl_NumWorkGroups.x; o[b + 11u] = gl_NumWorkGroups.y; o[b + 12u] = gl_NumWorkGroups.z;\n"
             "  o[b + 13u] = gl_WorkGroupSize.x; o[b + 14u] = gl_WorkGroupSize.y; o[b + 15u] = gl_WorkGroupSize.z;\n}\n")
    # No `invocations`: the 3-D dispatch applies unchanged to every shape.
    c.line("shapes " + " ".join("%dx%dx%d" % s for s in shapes))
    c.line("dispatch %d %d %d" % dispatch)
    c.buffer(0, ["  uint32 fill(%d, 0)" % (16 * 16 * 12)])
    for s in shapes:
        sx, sy, sz = [s[k] * dispatch[k] for k in range(3)]
        words = [0] * (16 * sx * sy * sz)
        for gz in range(sz):
            for gy in range(sy):
                for gx in range(sx):
                    idx = (gz * sy + gy) * sx + gx
                    lx, ly, lz = gx % s[0], gy % s[1], gz % s[2]
                    words[idx * 16:idx * 16 + 16] = [gx, gy, gz, lx, ly, lz, (lz * s[1] + ly) * s[0] + lx,
                                                     gx // s[0], gy // s[1], gz // s[2], *dispatch, *s]
        c.expect(0, values_lines("uint32", words, per_line=16), shape="%dx%dx%d" % s)
    c.write(GEN)


def large_grid():
    fam = "large_grid"
    clean_family(fam, GEN)
    c = Case(fam, "grid_1024x1024", "A 1024x1024 grid of single-invocation workgroups (a million "
             "workgroups); each writes its linear id, so the result is iota.")
    c.shader(header() + "layout(local_size_x = 1) in;\nlayout(std430, binding = 0) writeonly buffer Out { uint o[]; };\n"
             "void main() {\n  o[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = "
             "gl_WorkGroupID.y * 1024u + gl_WorkGroupID.x;\n}\n")
    c.line("dispatch 1024 1024 1")
    c.buffer(0, ["  uint32 fill(1048576, 4294967295)"]).expect(0, ["  uint32 iota(1048576)"])
    c.write(GEN)
    c = Case(fam, "dispatch_65535_x", "The largest guaranteed x group count, 65535, with 1-wide "
             "workgroups: every id is written once (o[id] = 3 * id + 1).")
    c.shader(header() + "layout(local_size_x = 1) in;\nlayout(std430, binding = 0) writeonly buffer Out { uint o[]; };\n"
             "void main() { o[gl_WorkGroupID.x] = 3u * gl_WorkGroupID.x + 1u; }\n")
    c.line("dispatch 65535 1 1").buffer(0, ["  uint32 fill(65535, 0)"]).expect(0, ["  uint32 iota(65535, 1, 3)"])
    c.write(GEN)
    c = Case(fam, "grid_3d", "An 8x2048x8 dispatch of 2x2x1 workgroups (131072 groups, 524288 "
             "invocations); each writes its linearized global id.")
    c.shader(header() + "layout(local_size_x = 2, local_size_y = 2) in;\nlayout(std430, binding = 0) buffer Out { uint o[]; };\n"
             "void main() {\n  uvec3 g = gl_GlobalInvocationID;\n  uint idx = (g.z * 4096u + g.y) * 16u + g.x;\n"
             "  o[idx] = idx;\n}\n")
    c.line("dispatch 8 2048 8").buffer(0, ["  uint32 fill(%d, 0)" % (16 * 4096 * 8)])
    c.expect(0, ["  uint32 iota(%d)" % (16 * 4096 * 8)])
    c.write(GEN)


if __name__ == "__main__":
    control_flow()
    workgroup()
    atomics()
    builtins()
    large_grid()
