"""Generates the variable_pointers family (VK_KHR_variable_pointers), in SPIR-V assembly because
GLSL cannot write these forms: pointers chosen with OpSelect and OpPhi, passed to and returned
from functions, stepped with OpPtrAccessChain (forwards and backwards), compared with
OpPtrEqual/OpPtrNotEqual/OpPtrDiff, null pointers (OpConstantNull), pointers held in Function
and Private variables, in the StorageBuffer and Workgroup storage classes. The last cases are
vksim_only: loads through null and out-of-range pointers read zero and stores through them are
dropped (robustBufferAccess2 rules, which vksim applies to every access; other drivers need not).

Every module shares one scaffold: 64-wide workgroups, bindings 0 (A) and 1 (B) are std430
runtime arrays of uint holding inputs, binding 2 (Out) the results; the body reads %idx (the
global invocation index), %out_ptr points at Out[idx] and %out_hi at Out[64 + idx].
"""

import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from caselib import Case, clean_family, random_ints, values_lines

GEN = os.path.basename(__file__)
FAM = "variable_pointers"
U32 = 0xFFFFFFFF
N = 64


def module(body, capabilities=("VariablePointersStorageBuffer",), extra_types="", functions="", locals_="",
           interface="", decorations=""):
    lines = ["OpCapability Shader"] + ["OpCapability " + c for c in capabilities] + [
        "OpMemoryModel Logical GLSL450",
        "OpEntryPoint GLCompute %main \"main\" %gid %buf_a %buf_b %buf_out" + (" " + interface if interface else ""),
        "OpExecutionMode %main LocalSize 64 1 1",
        "OpDecorate %gid BuiltIn GlobalInvocationId",
        "OpDecorate %rt ArrayStride 4", "OpMemberDecorate %blk 0 Offset 0", "OpDecorate %blk Block",
        "OpDecorate %ptr_sb_uint ArrayStride 4",
    ]
    for b, name in enumerate(("buf_a", "buf_b", "buf_out")):
        lines += ["OpDecorate %%%s DescriptorSet 0" % name, "OpDecorate %%%s Binding %d" % (name, b)]
    lines += [l.strip() for l in decorations.strip().split("\n") if l.strip()]
    lines += [
        "%void = OpTypeVoid", "%fn_void = OpTypeFunction %void",
        "%uint = OpTypeInt 32 0", "%int = OpTypeInt 32 1", "%bool = OpTypeBool", "%v3uint = OpTypeVector %uint 3",
        "%ptr_in_v3uint = OpTypePointer Input %v3uint", "%gid = OpVariable %ptr_in_v3uint Input",
        "%rt = OpTypeRuntimeArray %uint", "%blk = OpTypeStruct %rt",
        "%ptr_sb_blk = OpTypePointer StorageBuffer %blk", "%ptr_sb_uint = OpTypePointer StorageBuffer %uint",
        "%ptr_fn_uint = OpTypePointer Function %uint",
        "%c0 = OpConstant %uint 0", "%c1 = OpConstant %uint 1", "%c2 = OpConstant %uint 2", "%c3 = OpConstant %uint 3",
        "%c4 = OpConstant %uint 4", "%c63 = OpConstant %uint 63", "%c64 = OpConstant %uint 64",
        "%c100 = OpConstant %uint 100", "%c1000 = OpConstant %uint 1000",
        "%i1 = OpConstant %int 1", "%im1 = OpConstant %int -1",
    ]
    lines += [l.strip() for l in extra_types.strip().split("\n") if l.strip()]
    lines += ["%buf_a = OpVariable %ptr_sb_blk StorageBuffer", "%buf_b = OpVariable %ptr_sb_blk StorageBuffer",
              "%buf_out = OpVariable %ptr_sb_blk StorageBuffer"]
    lines += [l.strip() for l in functions.strip().split("\n") if l.strip()]
    lines += ["%main = OpFunction %void None %fn_void", "%entry = OpLabel"]
    lines += [l.strip() for l in locals_.strip().split("\n") if l.strip()]
    lines += ["%gid_v = OpLoad %v3uint %gid", "%idx = OpCompositeExtract %uint %gid_v 0",
              "%out_ptr = OpAccessChain %ptr_sb_uint %buf_out %c0 %idx",
              "%idx_hi = OpIAdd %uint %idx %c64", "%out_hi = OpAccessChain %ptr_sb_uint %buf_out %c0 %idx_hi",
              "%pa = OpAccessChain %ptr_sb_uint %buf_a %c0 %idx", "%pb = OpAccessChain %ptr_sb_uint %buf_b %c0 %idx",
              "%parity = OpBitwiseAnd %uint %idx %c1", "%odd = OpIEqual %bool %parity %c1"]
    lines += [l.strip() for l in body.strip().split("\n") if l.strip()]
    lines += ["OpReturn", "OpFunctionEnd"]
    return "\n".join(lines) + "\n"


def case(name, desc, source, a, b, out, a_after=None, b_after=None, reqs=("variable_pointers_storage_buffer",),
         vksim_only=None, out_size=2 * N):
    c = Case(FAM, name, desc).shader(source, language="spvasm")
    c.require(*reqs)
    if vksim_only:
        c.line("vksim_only " + vksim_only)
    c.line("dispatch 1")
    c.buffer(0, values_lines("uint32", a)).buffer(1, values_lines("uint32", b))
    c.buffer(2, ["  uint32 fill(%d, 0)" % out_size])
    c.expect(2, values_lines("uint32", out))
    if a_after is not None:
        c.expect(0, values_lines("uint32", a_after))
    if b_after is not None:
        c.expect(1, values_lines("uint32", b_after))
    c.write(GEN)


def main():
    clean_family(FAM, GEN)
    a = random_ints(N, 13000, 0, 100000)
    b = random_ints(N, 13001, 0, 100000)
    odd = [i % 2 == 1 for i in range(N)]

    # OpSelect of element pointers and of whole-block pointers; a store through the choice.
    out = [a[i] if odd[i] else b[i] for i in range(N)]
    out += [(a if odd[i] else b)[63 - i] for i in range(N)]
    case("select_storage_buffer", "OpSelect between pointers into two storage buffers (odd lanes "
         "take A) for a load and a store through the chosen pointer, and between the two buffer "
         "variables themselves before an access chain.",
         module("""
            %p = OpSelect %ptr_sb_uint %odd %pa %pb
            %v = OpLoad %uint %p
            OpStore %out_ptr %v
            %v1 = OpIAdd %uint %v %c1
            OpStore %p %v1
            %blkp = OpSelect %ptr_sb_blk %odd %buf_a %buf_b
            %mirror = OpISub %uint %c63 %idx
            %q = OpAccessChain %ptr_sb_uint %blkp %c0 %mirror
            %w = OpLoad %uint %q
            OpStore %out_hi %w"""),
         a, b, out, [a[i] + (1 if odd[i] else 0) for i in range(N)], [b[i] + (0 if odd[i] else 1) for i in range(N)])

    # OpPhi of pointers stepped with OpPtrAccessChain, forwards through A and backwards through B,
    # with a trip count per lane.
    a4 = random_ints(4 * N, 13002, 0, 1000)
    b4 = random_ints(4 * N, 13003, 0, 1000)
    out, out_hi = [], []
    for i in range(N):
        trips = 1 + i % 4
        out.append(sum(a4[(i * 4 + k) % (4 * N)] * (k + 1) for k in range(trips)) & U32)
        out_hi.append(sum(b4[i * 4 + 3 - k] for k in range(trips)) & U32)
    case("phi_pointer_walk", "Loop-carried OpPhi pointers: one walks forwards through A with "
         "OpPtrAccessChain +1, one backwards through B with element -1; lanes run 1 to 4 trips.",
         module("""
            %base = OpIMul %uint %idx %c4
            %start_a = OpAccessChain %ptr_sb_uint %buf_a %c0 %base
            %last = OpIAdd %uint %base %c3
            %start_b = OpAccessChain %ptr_sb_uint %buf_b %c0 %last
            %trips0 = OpBitwiseAnd %uint %idx %c3
            %trips = OpIAdd %uint %trips0 %c1
            OpBranch %loop
            %loop = OpLabel
            %p = OpPhi %ptr_sb_uint %start_a %entry %p_next %cont
            %q = OpPhi %ptr_sb_uint %start_b %entry %q_next %cont
            %k = OpPhi %uint %c0 %entry %k_next %cont
            %sum = OpPhi %uint %c0 %entry %sum_next %cont
            %sum_b = OpPhi %uint %c0 %entry %sum_b_next %cont
            %done = OpUGreaterThanEqual %bool %k %trips
            OpLoopMerge %merge %cont None
            OpBranchConditional %done %merge %body
            %body = OpLabel
            %k_next = OpIAdd %uint %k %c1
            %va = OpLoad %uint %p
            %weighted = OpIMul %uint %va %k_next
            %sum_next = OpIAdd %uint %sum %weighted
            %vb = OpLoad %uint %q
            %sum_b_next = OpIAdd %uint %sum_b %vb
            %p_next = OpPtrAccessChain %ptr_sb_uint %p %i1
            %q_next = OpPtrAccessChain %ptr_sb_uint %q %im1
            OpBranch %cont
            %cont = OpLabel
            OpBranch %loop
            %merge = OpLabel
            OpStore %out_ptr %sum
            OpStore %out_hi %sum_b"""),
         a4, b4, out + out_hi)

    # Pointers passed to and returned from functions, including a Function-variable pointer.
    out = [a[i] if odd[i] else b[i] for i in range(N)] + [2 * i + 7 for i in range(N)]
    case("function_pointers", "A function returns one of two storage-buffer pointers it is passed "
         "(OpSelect inside), another adds through a pointer parameter (called with that returned "
         "pointer), a third through a pointer to a Function variable, called twice.",
         module("""
            %p = OpFunctionCall %ptr_sb_uint %pick %odd %pa %pb
            %v = OpLoad %uint %p
            OpStore %out_ptr %v
            %unused = OpFunctionCall %void %add_sb %p %c100
            OpStore %local %c7
            %unused2 = OpFunctionCall %void %add_fn %local %idx
            %unused3 = OpFunctionCall %void %add_fn %local %idx
            %l = OpLoad %uint %local
            OpStore %out_hi %l""",
                extra_types="""
            %fn_pick = OpTypeFunction %ptr_sb_uint %bool %ptr_sb_uint %ptr_sb_uint
            %fn_add_sb = OpTypeFunction %void %ptr_sb_uint %uint
            %fn_add_fn = OpTypeFunction %void %ptr_fn_uint %uint
            %c7 = OpConstant %uint 7""",
                functions="""
            %pick = OpFunction %ptr_sb_uint None %fn_pick
            %cond = OpFunctionParameter %bool
            %x = OpFunctionParameter %ptr_sb_uint
            %y = OpFunctionParameter %ptr_sb_uint
            %pick_entry = OpLabel
            %chosen = OpSelect %ptr_sb_uint %cond %x %y
            OpReturnValue %chosen
            OpFunctionEnd
            %add_sb = OpFunction %void None %fn_add_sb
            %target = OpFunctionParameter %ptr_sb_uint
            %amount = OpFunctionParameter %uint
            %add_sb_entry = OpLabel
            %old = OpLoad %uint %target
            %new = OpIAdd %uint %old %amount
            OpStore %target %new
            OpReturn
            OpFunctionEnd
            %add_fn = OpFunction %void None %fn_add_fn
            %ftarget = OpFunctionParameter %ptr_fn_uint
            %famount = OpFunctionParameter %uint
            %add_fn_entry = OpLabel
            %fold = OpLoad %uint %ftarget
            %fnew = OpIAdd %uint %fold %famount
            OpStore %ftarget %fnew
            OpReturn
            OpFunctionEnd""",
                locals_="%local = OpVariable %ptr_fn_uint Function"),
         a, b, out, [a[i] + (100 if odd[i] else 0) for i in range(N)], [b[i] + (0 if odd[i] else 100) for i in range(N)])

    # OpPtrEqual, OpPtrNotEqual, OpPtrDiff.
    other = [(i * 7) % N for i in range(N)]
    out = [(1 if i == other[i] else 0) | (0 if i == other[i] else 2) | 4 * 0 for i in range(N)]
    out += [(i - other[i]) & U32 for i in range(N)]
    out += [0] * N  # A[idx] and B[idx] are never the same pointer
    case("pointer_compare_diff", "OpPtrEqual/OpPtrNotEqual between A[i] and A[7i % 64] (equal "
         "where 7i = i mod 64), OpPtrDiff of the two in elements (negative too), and A[i] against "
         "B[i], which never compare equal.",
         module("""
            %j = OpIMul %uint %idx %c7b
            %jm = OpUMod %uint %j %c64
            %q = OpAccessChain %ptr_sb_uint %buf_a %c0 %jm
            %eq = OpPtrEqual %bool %pa %q
            %ne = OpPtrNotEqual %bool %pa %q
            %eq_bit = OpSelect %uint %eq %c1 %c0
            %ne_bit = OpSelect %uint %ne %c2 %c0
            %bits = OpBitwiseOr %uint %eq_bit %ne_bit
            OpStore %out_ptr %bits
            %diff = OpPtrDiff %int %pa %q
            %diff_u = OpBitcast %uint %diff
            OpStore %out_hi %diff_u
            %ab = OpPtrEqual %bool %pa %pb
            %ab_bit = OpSelect %uint %ab %c1 %c0
            %idx_top = OpIAdd %uint %idx_hi %c64
            %out_top = OpAccessChain %ptr_sb_uint %buf_out %c0 %idx_top
            OpStore %out_top %ab_bit""", capabilities=("VariablePointers",),
                extra_types="%c7b = OpConstant %uint 7"),
         a, b, out, reqs=("variable_pointers",), out_size=3 * N)

    # Null pointers: compared, and skipped by a branch (portable).
    out = [0 if odd[i] else 1 for i in range(N)] + [a[i] if odd[i] else 0 for i in range(N)]
    case("null_pointer_compare", "OpConstantNull of a storage-buffer pointer type, chosen by OpSelect "
         "for even lanes: OpPtrEqual against null tells them apart, and only non-null lanes load.",
         module("""
            %p = OpSelect %ptr_sb_uint %odd %pa %null
            %is_null = OpPtrEqual %bool %p %null
            %flag = OpSelect %uint %is_null %c1 %c0
            OpStore %out_ptr %flag
            OpSelectionMerge %join None
            OpBranchConditional %is_null %join %deref
            %deref = OpLabel
            %v = OpLoad %uint %p
            OpStore %out_hi %v
            OpBranch %join
            %join = OpLabel""", capabilities=("VariablePointers",),
                extra_types="%null = OpConstantNull %ptr_sb_uint"),
         a, b, out, reqs=("variable_pointers",))

    # Pointers kept in Function and Private variables.
    out = [a[i] if odd[i] else b[i] for i in range(N)] + [b[i] if odd[i] else a[i] for i in range(N)]
    case("pointer_in_variables", "A storage-buffer pointer chosen per lane is stored in a Function "
         "variable and the other one in a Private variable, loaded back and dereferenced; a store "
         "through the reloaded pointer reaches the buffer.",
         module("""
            %p = OpSelect %ptr_sb_uint %odd %pa %pb
            %q = OpSelect %ptr_sb_uint %odd %pb %pa
            OpStore %slot %p
            OpStore %private_slot %q
            %p2 = OpLoad %ptr_sb_uint %slot
            %q2 = OpLoad %ptr_sb_uint %private_slot
            %v = OpLoad %uint %p2
            %w = OpLoad %uint %q2
            OpStore %out_ptr %v
            OpStore %out_hi %w
            %v1 = OpIAdd %uint %v %c1000
            OpStore %p2 %v1""", capabilities=("VariablePointers",),
                extra_types="""
            %ptr_fn_ptr = OpTypePointer Function %ptr_sb_uint
            %ptr_priv_ptr = OpTypePointer Private %ptr_sb_uint
            %private_slot = OpVariable %ptr_priv_ptr Private""",
                locals_="%slot = OpVariable %ptr_fn_ptr Function", interface="%private_slot"),
         a, b, out, [a[i] + (1000 if odd[i] else 0) for i in range(N)], [b[i] + (0 if odd[i] else 1000) for i in range(N)],
         reqs=("variable_pointers",))

    # Workgroup pointers: select, OpPtrAccessChain with the natural stride, OpPtrDiff.
    out, out_hi = [], []
    for i in range(N):
        src = a if odd[i] else b
        step = 1 if i < 63 else -1
        out.append((src[i] + 3 * src[i + step]) & U32)
        out_hi.append(step & U32)
    case("workgroup_pointers", "Two shared arrays filled from A and B; each lane selects a pointer "
         "into one, steps to a neighbour with OpPtrAccessChain (element +1, or -1 for the last lane; "
         "Workgroup pointers have no ArrayStride, so the step is the element's size) and takes "
         "OpPtrDiff of the two.",
         module("""
            %wa_ptr = OpAccessChain %ptr_wg_uint %wa %idx
            %wb_ptr = OpAccessChain %ptr_wg_uint %wb %idx
            %va = OpLoad %uint %pa
            %vb = OpLoad %uint %pb
            OpStore %wa_ptr %va
            OpStore %wb_ptr %vb
            OpControlBarrier %c2 %c2 %c264
            %p = OpSelect %ptr_wg_uint %odd %wa_ptr %wb_ptr
            %not_last = OpULessThan %bool %idx %c63
            %step = OpSelect %int %not_last %i1 %im1
            %q = OpPtrAccessChain %ptr_wg_uint %p %step
            %x = OpLoad %uint %p
            %y = OpLoad %uint %q
            %y3 = OpIMul %uint %y %c3
            %sum = OpIAdd %uint %x %y3
            OpStore %out_ptr %sum
            %diff = OpPtrDiff %int %q %p
            %diff_u = OpBitcast %uint %diff
            OpStore %out_hi %diff_u""", capabilities=("VariablePointers",),
                extra_types="""
            %c264 = OpConstant %uint 264
            %arr64 = OpTypeArray %uint %c64
            %ptr_wg_arr = OpTypePointer Workgroup %arr64
            %ptr_wg_uint = OpTypePointer Workgroup %uint
            %wa = OpVariable %ptr_wg_arr Workgroup
            %wb = OpVariable %ptr_wg_arr Workgroup""", interface="%wa %wb"),
         a, b, out + out_hi, reqs=("variable_pointers",))

    # A Private pointer variable initialized to null, then given a pointer copied by OpCopyObject.
    out = [1] * N + [(a[i] if odd[i] else b[i]) * 2 & U32 for i in range(N)]
    case("null_initialized_pointer_variable", "A Private variable of pointer type starts as "
         "OpConstantNull (compared equal to null), then holds a pointer chosen by OpSelect and "
         "copied with OpCopyObject; loading it back and dereferencing reads the chosen buffer.",
         module("""
            %initial = OpLoad %ptr_sb_uint %private_slot
            %was_null = OpPtrEqual %bool %initial %null
            %flag = OpSelect %uint %was_null %c1 %c0
            OpStore %out_ptr %flag
            %p = OpSelect %ptr_sb_uint %odd %pa %pb
            %copy = OpCopyObject %ptr_sb_uint %p
            OpStore %private_slot %copy
            %reloaded = OpLoad %ptr_sb_uint %private_slot
            %v = OpLoad %uint %reloaded
            %v2 = OpIMul %uint %v %c2
            OpStore %out_hi %v2""", capabilities=("VariablePointers",),
                extra_types="""
            %null = OpConstantNull %ptr_sb_uint
            %ptr_priv_ptr = OpTypePointer Private %ptr_sb_uint
            %private_slot = OpVariable %ptr_priv_ptr Private %null""", interface="%private_slot"),
         a, b, out, reqs=("variable_pointers",))

    # vksim_only: loads through null and out-of-range pointers read zero, stores are dropped.
    reason = "robustBufferAccess2 rules for null and out-of-range pointers (vksim applies them everywhere)"
    out = [a[i] if odd[i] else 0 for i in range(N)] + [0] * N
    case("null_and_out_of_range_access", "Even lanes load and store through a null pointer (OpConstantNull "
         "chosen by OpSelect), and every lane through OpPtrAccessChain 64 elements past its A element "
         "and (idx + 1) elements before it: the loads give 0, the stores change nothing.",
         module("""
            %p = OpSelect %ptr_sb_uint %odd %pa %null
            %v = OpLoad %uint %p
            OpStore %out_ptr %v
            OpStore %null %c1000
            OpStore %p %v
            %past = OpPtrAccessChain %ptr_sb_uint %pa %i64
            %idx_s = OpBitcast %int %idx
            %back0 = OpSNegate %int %idx_s
            %back = OpISub %int %back0 %i1
            %before = OpPtrAccessChain %ptr_sb_uint %pa %back
            %x = OpLoad %uint %past
            %y = OpLoad %uint %before
            %xy = OpBitwiseOr %uint %x %y
            OpStore %out_hi %xy
            OpStore %past %c1000
            OpStore %before %c1000""", capabilities=("VariablePointers",),
                extra_types="%null = OpConstantNull %ptr_sb_uint\n%i64 = OpConstant %int 64"),
         a, b, out, a, b, reqs=("variable_pointers",), vksim_only=reason)


if __name__ == "__main__":
    main()
