"""Generates the spirv_asm family: instructions GLSL cannot reach (or reaches only in one form),
written as SPIR-V assembly: OpSRem/OpSMod with negative operands, OpFRem, NMin/NMax/NClamp,
OpCopyMemory, an OpSwitch with many targets merging through OpPhi, OpVectorShuffle with
OpCompositeInsert, OpUnreachable behind a branch no data takes, and OpAny/OpAll on booleans.

Every module shares one scaffold: 64-wide workgroups, bindings 0..k-1 are std430 runtime
arrays of the inputs (uint, int or float), the next bindings are the outputs, and the body
reads %a0, %a1.. at %idx and must store to %o0_ptr, %o1_ptr.. (target SPIR-V 1.5, so every
global is listed on OpEntryPoint).
"""

import math
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import Case, clean_family, random_ints, random_floats, values_lines, pad_to, f32, wrap

GEN = os.path.basename(__file__)
FAM = "spirv_asm"
SPV_TYPE = {"uint32": "%uint", "int32": "%int", "float": "%float"}


def module(inputs, outputs, body, extra_types=""):
    names = ["%%in%d" % k for k in range(len(inputs))] + ["%%out%d" % k for k in range(len(outputs))]
    types = list(inputs) + list(outputs)
    lines = [
        "OpCapability Shader",
        "%glsl = OpExtInstImport \"GLSL.std.450\"",
        "OpMemoryModel Logical GLSL450",
        "OpEntryPoint GLCompute %main \"main\" %gid " + " ".join(names),
        "OpExecutionMode %main LocalSize 64 1 1",
        "OpDecorate %gid BuiltIn GlobalInvocationId",
    ]
    for t in ("uint32", "int32", "float"):
        lines += ["OpDecorate %%rt_%s ArrayStride 4" % t[:1], "OpMemberDecorate %%blk_%s 0 Offset 0" % t[:1],
                  "OpDecorate %%blk_%s Block" % t[:1]]
    for b, name in enumerate(names):
        lines += ["OpDecorate %s DescriptorSet 0" % name, "OpDecorate %s Binding %d" % (name, b)]
    lines += [
        "%void = OpTypeVoid", "%fn_void = OpTypeFunction %void",
        "%uint = OpTypeInt 32 0", "%int = OpTypeInt 32 1", "%float = OpTypeFloat 32", "%bool = OpTypeBool",
        "%v3uint = OpTypeVector %uint 3", "%v4float = OpTypeVector %float 4", "%v4bool = OpTypeVector %bool 4",
        "%ptr_in_v3uint = OpTypePointer Input %v3uint", "%gid = OpVariable %ptr_in_v3uint Input",
        "%uint_0 = OpConstant %uint 0", "%int_0 = OpConstant %int 0",
    ]
    for t in ("uint32", "int32", "float"):
        s = t[:1]
        lines += ["%%rt_%s = OpTypeRuntimeArray %s" % (s, SPV_TYPE[t]),
                  "%%blk_%s = OpTypeStruct %%rt_%s" % (s, s),
                  "%%ptr_blk_%s = OpTypePointer StorageBuffer %%blk_%s" % (s, s),
                  "%%ptr_%s = OpTypePointer StorageBuffer %s" % (s, SPV_TYPE[t])]
    lines += [l.strip() for l in extra_types.strip().split("\n") if l.strip()]
    for name, t in zip(names, types):
        lines.append("%s = OpVariable %%ptr_blk_%s StorageBuffer" % (name, t[:1]))
    lines += ["%main = OpFunction %void None %fn_void", "%entry = OpLabel",
              "%gid_v = OpLoad %v3uint %gid", "%idx = OpCompositeExtract %uint %gid_v 0"]
    for k, t in enumerate(inputs):
        lines += ["%%a%d_ptr = OpAccessChain %%ptr_%s %%in%d %%int_0 %%idx" % (k, t[:1], k),
                  "%%a%d = OpLoad %s %%a%d_ptr" % (k, SPV_TYPE[t], k)]
    for k, t in enumerate(outputs):
        lines.append("%%o%d_ptr = OpAccessChain %%ptr_%s %%out%d %%int_0 %%idx" % (k, t[:1], k))
    lines += [l.strip() for l in body.strip().split("\n")]
    lines += ["OpReturn", "OpFunctionEnd"]
    return "\n".join(lines) + "\n"


def case(name, desc, inputs, outputs, body, extra_types="", skip_lavapipe=None):
    """inputs: [(type, values)], outputs: [(type, expected, tolerance)]."""
    count = len(outputs[0][1])
    c = Case(FAM, name, desc).shader(module([t for t, _ in inputs], [t for t, _, _ in outputs], body, extra_types),
                                     language="spvasm")
    c.line("dispatch %d" % (count // 64))
    if skip_lavapipe:
        c.line("skip_on lavapipe " + skip_lavapipe)
    for b, (t, v) in enumerate(inputs):
        c.buffer(b, values_lines(t, v))
    for k, (t, _, _) in enumerate(outputs):
        c.buffer(len(inputs) + k, ["  %s fill(%d, 0)" % (t, count)])
    for k, (t, e, tol) in enumerate(outputs):
        c.expect(len(inputs) + k, values_lines(t, e, prefix=(tol + " ") if tol else ""))
    c.write(GEN)


def main():
    clean_family(FAM, GEN)
    a = pad_to([7, -7, 7, -7, 0, 13, -13, 2147483647, -2147483647, 5, -1, 100] + [x - 1000 for x in random_ints(52, 9600, 0, 2000)])
    b = pad_to([3, 3, -3, -3, 5, -4, 4, 2, 3, 7, 9, -6] + [x - 50 if x != 50 else 7 for x in random_ints(52, 9601, 0, 100)])
    b = [y if y not in (0, -1) else 11 for y in b]

    def srem(x, y):
        r = abs(x) % abs(y)
        return r if x >= 0 else -r

    def smod(x, y):
        r = srem(x, y)
        return r + y if r != 0 and (r < 0) != (y < 0) else r
    case("srem_signs", "OpSRem takes the dividend's sign, for every sign combination (non-zero "
         "divisors; GLSL's % leaves negative operands undefined).",
         [("int32", a), ("int32", b)], [("int32", [srem(x, y) for x, y in zip(a, b)], "")],
         "%r0 = OpSRem %int %a0 %a1\nOpStore %o0_ptr %r0")
    case("smod_signs", "OpSMod takes the divisor's sign, for every sign combination (non-zero divisors).",
         [("int32", a), ("int32", b)], [("int32", [smod(x, y) for x, y in zip(a, b)], "")],
         "%r0 = OpSMod %int %a0 %a1\nOpStore %o0_ptr %r0",
         skip_lavapipe="llvmpipe (Mesa 22.3) returns OpSRem's result for OpSMod when the signs differ")
    fa = [float(max(min(x, 1000), -1000)) for x in a]  # small, so x / y is never misrounded
    fb = [float(y) for y in b]
    case("frem_fmod_signs", "OpFRem (sign of x) and OpFMod (sign of y) on integer-valued floats, "
         "where both are exact.", [("float", fa), ("float", fb)],
         [("float", [f32(math.fmod(x, y)) for x, y in zip(fa, fb)], ""),
          ("float", [f32(x - y * math.floor(x / y)) for x, y in zip(fa, fb)], "")],
         "%r0 = OpFRem %float %a0 %a1\nOpStore %o0_ptr %r0\n%r1 = OpFMod %float %a0 %a1\nOpStore %o1_ptr %r1")
    nan = math.nan
    x = pad_to([nan, 1.0, nan, -3.0, 2.0, nan, 0.5, 5.0])
    y = pad_to([4.0, nan, nan, 2.0, nan, -1.0, 0.25, 6.0])

    def nmin(p, q):
        return q if math.isnan(p) else p if math.isnan(q) else min(p, q)

    def nmax(p, q):
        return q if math.isnan(p) else p if math.isnan(q) else max(p, q)
    case("nmin_nmax_nclamp", "GLSL.std.450 NMin/NMax/NClamp define NaN handling portably: one NaN "
         "operand yields the other; NClamp(NaN, 0, 1) is 0.", [("float", x), ("float", y)],
         [("float", [nmin(p, q) for p, q in zip(x, y)], ""), ("float", [nmax(p, q) for p, q in zip(x, y)], ""),
          ("float", [nmin(nmax(p, 0.0), 1.0) for p in x], "")],
         "%r0 = OpExtInst %float %glsl NMin %a0 %a1\nOpStore %o0_ptr %r0\n%r1 = OpExtInst %float %glsl NMax %a0 %a1\n"
         "OpStore %o1_ptr %r1\n%r2 = OpExtInst %float %glsl NClamp %a0 %float_0 %float_1\nOpStore %o2_ptr %r2",
         extra_types="%float_0 = OpConstant %float 0\n%float_1 = OpConstant %float 1")
    u = random_ints(128, 9602, 0, 0xFFFFFFFF)
    case("copy_memory", "OpCopyMemory from one storage-buffer element to another, and through a "
         "Function variable.", [("uint32", u)], [("uint32", u, ""), ("uint32", u, "")],
         "OpCopyMemory %o0_ptr %a0_ptr\nOpCopyMemory %tmp %a0_ptr\nOpCopyMemory %o1_ptr %tmp",
         extra_types="%ptr_fn_uint = OpTypePointer Function %uint")
    # OpCopyMemory through a Function variable needs the variable at the top of the entry block;
    # the scaffold places the body after the loads, so patch the variable in below.
    path = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), FAM, "copy_memory.case")
    text = open(path).read().replace("%entry = OpLabel\n", "%entry = OpLabel\n%tmp = OpVariable %ptr_fn_uint Function\n")
    open(path, "w").write(text)

    sel = [v % 9 for v in random_ints(128, 9603, 0, 1000)]

    def switch(v):
        return {0: 100, 1: 101, 2: 101, 3: 130, 5: 150, 7: 170}.get(v, 999) + v
    case("switch_phi", "OpSwitch with six literal targets (two sharing a block) and a default, "
         "merged by one OpPhi; lanes of a workgroup take all of them.", [("uint32", sel)],
         [("uint32", [switch(v) for v in sel], "")],
         "OpSelectionMerge %merge None\nOpSwitch %a0 %dflt 0 %c0 1 %c1 2 %c1 3 %c3 5 %c5 7 %c7\n"
         "%c0 = OpLabel\nOpBranch %merge\n%c1 = OpLabel\nOpBranch %merge\n%c3 = OpLabel\nOpBranch %merge\n"
         "%c5 = OpLabel\nOpBranch %merge\n%c7 = OpLabel\nOpBranch %merge\n%dflt = OpLabel\nOpBranch %merge\n"
         "%merge = OpLabel\n%base = OpPhi %uint %k100 %c0 %k101 %c1 %k130 %c3 %k150 %c5 %k170 %c7 %k999 %dflt\n"
         "%r = OpIAdd %uint %base %a0\nOpStore %o0_ptr %r",
         extra_types="%k100 = OpConstant %uint 100\n%k101 = OpConstant %uint 101\n%k130 = OpConstant %uint 130\n"
                     "%k150 = OpConstant %uint 150\n%k170 = OpConstant %uint 170\n%k999 = OpConstant %uint 999")
    f = [float(v % 100) for v in random_ints(128, 9604, 0, 1000)]
    case("vector_shuffle_insert", "OpCompositeConstruct, OpVectorShuffle mixing two vectors, "
         "OpCompositeInsert and OpCompositeExtract on vec4.", [("float", f)],
         [("float", [(v + 1) * 1 + 2 * 10 + v * 100 + 7 * 1000 for v in f], "")],
         "%p = OpCompositeConstruct %v4float %a0 %float_1 %float_2 %float_3\n"
         "%q = OpCompositeConstruct %v4float %float_7 %a0 %float_2 %float_1\n"
         "%s = OpVectorShuffle %v4float %p %q 0 2 5 4\n"  # (a0, 2, a0, 7)
         "%s2 = OpCompositeInsert %v4float %a0p1 %s 0\n"
         "%e0 = OpCompositeExtract %float %s2 0\n%e1 = OpCompositeExtract %float %s2 1\n"
         "%e2 = OpCompositeExtract %float %s2 2\n%e3 = OpCompositeExtract %float %s2 3\n"
         "%t1 = OpFMul %float %e1 %float_10\n%t2 = OpFMul %float %e2 %float_100\n%t3 = OpFMul %float %e3 %float_1000\n"
         "%u1 = OpFAdd %float %e0 %t1\n%u2 = OpFAdd %float %u1 %t2\n%u3 = OpFAdd %float %u2 %t3\nOpStore %o0_ptr %u3",
         extra_types="%float_1 = OpConstant %float 1\n%float_2 = OpConstant %float 2\n%float_3 = OpConstant %float 3\n"
                     "%float_7 = OpConstant %float 7\n%float_10 = OpConstant %float 10\n%float_100 = OpConstant %float 100\n"
                     "%float_1000 = OpConstant %float 1000")
    # a0p1 must be computed in the body; patch it in before its use.
    path = os.path.join(os.path.dirname(os.path.dirname(os.path.abspath(__file__))), FAM, "vector_shuffle_insert.case")
    text = open(path).read().replace("%s2 = OpCompositeInsert", "%a0p1 = OpFAdd %float %a0 %float_1\n%s2 = OpCompositeInsert")
    open(path, "w").write(text)

    small = [v % 1000 for v in random_ints(128, 9605, 0, 1 << 30)]
    case("unreachable_branch", "OpUnreachable in a branch no input takes (every a0 < 2^31); the "
         "reachable side doubles the value.", [("uint32", small)], [("uint32", [v * 2 for v in small], "")],
         "%ok = OpULessThan %bool %a0 %k_half\nOpSelectionMerge %m None\nOpBranchConditional %ok %yes %no\n"
         "%no = OpLabel\nOpUnreachable\n%yes = OpLabel\n%d = OpIAdd %uint %a0 %a0\nOpStore %o0_ptr %d\nOpBranch %m\n%m = OpLabel",
         extra_types="%k_half = OpConstant %uint 2147483648")
    bits = [v % 16 for v in random_ints(128, 9606, 0, 1000)]

    def anyall(v):
        bs = [(v >> k) & 1 for k in range(4)]
        return int(any(bs)) | int(all(bs)) << 1 | int(bs[0] != bs[1]) << 2 | int(bs[2] == bs[3] and bs[0]) << 3
    case("bool_vector_any_all", "Booleans as values: a bvec4 from bit tests, OpAny, OpAll, "
         "OpLogicalNotEqual, OpLogicalEqual and OpLogicalAnd, selected into bits.", [("uint32", bits)],
         [("uint32", [anyall(v) for v in bits], "")],
         "%b0 = OpBitwiseAnd %uint %a0 %k1\n%b1 = OpBitwiseAnd %uint %a0 %k2\n%b2 = OpBitwiseAnd %uint %a0 %k4\n"
         "%b3 = OpBitwiseAnd %uint %a0 %k8\n%t0 = OpINotEqual %bool %b0 %uint_0\n%t1 = OpINotEqual %bool %b1 %uint_0\n"
         "%t2 = OpINotEqual %bool %b2 %uint_0\n%t3 = OpINotEqual %bool %b3 %uint_0\n"
         "%bv = OpCompositeConstruct %v4bool %t0 %t1 %t2 %t3\n%any = OpAny %bool %bv\n%all = OpAll %bool %bv\n"
         "%ne = OpLogicalNotEqual %bool %t0 %t1\n%eq = OpLogicalEqual %bool %t2 %t3\n%and = OpLogicalAnd %bool %eq %t0\n"
         "%s0 = OpSelect %uint %any %k1 %uint_0\n%s1 = OpSelect %uint %all %k2 %uint_0\n"
         "%s2 = OpSelect %uint %ne %k4 %uint_0\n%s3 = OpSelect %uint %and %k8 %uint_0\n"
         "%o01 = OpBitwiseOr %uint %s0 %s1\n%o23 = OpBitwiseOr %uint %s2 %s3\n%r = OpBitwiseOr %uint %o01 %o23\nOpStore %o0_ptr %r",
         extra_types="%k1 = OpConstant %uint 1\n%k2 = OpConstant %uint 2\n%k4 = OpConstant %uint 4\n%k8 = OpConstant %uint 8")


if __name__ == "__main__":
    main()
