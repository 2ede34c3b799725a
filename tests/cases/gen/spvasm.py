"""A small builder of SPIR-V assembly for generated cases (pure Python 3 standard library).

The folding families (gen_folding.py, gen_spec_ops.py) need exact control over which operands
are constants, specialization constants or values loaded at run time, which GLSL cannot give
(glslang folds constant expressions itself). A `Module` declares types, constants and buffers on
demand and writes a GLSLCompute module with LocalSize 1 1 1; scalar and vector types are named
by (kind, width, count) with kind 'u' (unsigned), 'i' (signed), 'f' (float), 'b' (bool).
Values are passed around as raw bit patterns (Python ints) so nothing is rounded on the way.
"""

import math
import struct

KIND_NAMES = {"u": "uint", "i": "int", "f": "float", "b": "bool"}


def case_type(kind, width):
    """The case-format chunk type that compares a value of this kind bit for bit."""
    return "uint%d" % width if kind != "b" else "uint32"


def float_of_bits(bits, width):
    fmt = {16: "<e", 32: "<f", 64: "<d"}[width]
    size = width // 8
    return struct.unpack(fmt, (bits & ((1 << width) - 1)).to_bytes(size, "little"))[0]


def bits_of_float(value, width):
    fmt = {16: "<e", 32: "<f", 64: "<d"}[width]
    return int.from_bytes(struct.pack(fmt, value), "little")


def signed(bits, width):
    bits &= (1 << width) - 1
    return bits - (1 << width) if bits >> (width - 1) else bits


class Module:
    def __init__(self):
        self.capabilities = {"Shader"}
        self.requirements = []
        self.decorations = []
        self.globals = []
        self.body = []
        self.interface = []
        self.types = {}
        self.constants = {}
        self.counter = 0
        self.glsl = False
        self.buffers = 0

    def require(self, *features):
        for f in features:
            if f not in self.requirements:
                self.requirements.append(f)

    def fresh(self, prefix="v"):
        self.counter += 1
        return "%%%s%d" % (prefix, self.counter)

    # --- types ------------------------------------------------------------------------------
    def type(self, kind, width=32, count=1):
        key = (kind, width, count)
        if key in self.types:
            return self.types[key]
        if count > 1:
            element = self.type(kind, width)
            name = "%%v%d%s%d" % (count, kind, width)
            self.globals.append("%s = OpTypeVector %s %d" % (name, element, count))
        elif kind == "b":
            name = "%bool"
            self.globals.append("%bool = OpTypeBool")
        elif kind == "f":
            name = "%%f%d" % width
            if width == 16:
                self.capabilities.add("Float16")
                self.require("float16")
            if width == 64:
                self.capabilities.add("Float64")
                self.require("float64")
            self.globals.append("%s = OpTypeFloat %d" % (name, width))
        else:
            name = "%%%s%d" % (kind, width)
            cap, req = {8: ("Int8", "int8"), 16: ("Int16", "int16"), 64: ("Int64", "int64")}.get(width, (None, None))
            if cap:
                self.capabilities.add(cap)
                self.require(req)
            self.globals.append("%s = OpTypeInt %d %d" % (name, width, 1 if kind == "i" else 0))
        self.types[key] = name
        return name

    # --- constants --------------------------------------------------------------------------
    @staticmethod
    def literal(kind, width, bits):
        bits &= (1 << width) - 1
        if kind == "i":
            return str(signed(bits, width))
        if kind == "u":
            return str(bits)
        value = float_of_bits(bits, width)
        assert math.isfinite(value), "float constants must be finite"
        return value.hex() if value != 0 else ("-0x0p+0" if bits >> (width - 1) else "0x0p+0")

    def const(self, kind, width, bits):
        if kind == "b":
            key = ("b", bool(bits))
            if key not in self.constants:
                name = "%true" if bits else "%false"
                self.globals.append("%s = OpConstant%s %s" % (name, "True" if bits else "False", self.type("b")))
                self.constants[key] = name
            return self.constants[key]
        bits &= (1 << width) - 1
        key = (kind, width, bits)
        if key not in self.constants:
            name = self.fresh("c")
            self.globals.append("%s = OpConstant %s %s" % (name, self.type(kind, width), self.literal(kind, width, bits)))
            self.constants[key] = name
        return self.constants[key]

    def const_value(self, kind, width, components):
        """A scalar or vector constant from component bit patterns."""
        parts = [self.const(kind, width, b) for b in components]
        if len(parts) == 1:
            return parts[0]
        name = self.fresh("cv")
        self.globals.append("%s = OpConstantComposite %s %s" % (name, self.type(kind, width, len(parts)), " ".join(parts)))
        return name

    def spec(self, kind, width, default_bits, spec_id):
        name = self.fresh("s")
        if kind == "b":
            self.globals.append("%s = OpSpecConstant%s %s" % (name, "True" if default_bits else "False", self.type("b")))
        else:
            self.globals.append("%s = OpSpecConstant %s %s" % (name, self.type(kind, width),
                                                              self.literal(kind, width, default_bits)))
        self.decorations.append("OpDecorate %s SpecId %d" % (name, spec_id))
        return name

    def spec_composite(self, kind, width, parts):
        name = self.fresh("sc")
        self.globals.append("%s = OpSpecConstantComposite %s %s" % (name, self.type(kind, width, len(parts)), " ".join(parts)))
        return name

    def spec_op(self, result_type, opcode, *operands):
        name = self.fresh("so")
        self.globals.append("%s = OpSpecConstantOp %s %s %s" % (name, result_type, opcode, " ".join(str(o) for o in operands)))
        return name

    def undef(self, type_name):
        name = self.fresh("u")
        self.globals.append("%s = OpUndef %s" % (name, type_name))
        return name

    # --- buffers ----------------------------------------------------------------------------
    def buffer(self, kind, width):
        """A storage buffer (the next binding) holding a runtime array of one scalar type."""
        binding = self.buffers
        self.buffers += 1
        element = self.type(kind, width)
        if width == 8:
            self.capabilities.add("StorageBuffer8BitAccess")
            self.require("storage8")
        if width == 16:
            self.capabilities.add("StorageBuffer16BitAccess")
            self.require("storage16")
        array, block, var = "%%rt%d" % binding, "%%blk%d" % binding, "%%buf%d" % binding
        self.decorations += ["OpDecorate %s ArrayStride %d" % (array, width // 8),
                             "OpMemberDecorate %s 0 Offset 0" % block, "OpDecorate %s Block" % block,
                             "OpDecorate %s DescriptorSet 0" % var, "OpDecorate %s Binding %d" % (var, binding)]
        self.globals += ["%s = OpTypeRuntimeArray %s" % (array, element),
                         "%s = OpTypeStruct %s" % (block, array),
                         "%%pblk%d = OpTypePointer StorageBuffer %s" % (binding, block),
                         "%%pel%d = OpTypePointer StorageBuffer %s" % (binding, element),
                         "%s = OpVariable %%pblk%d StorageBuffer" % (var, binding)]
        self.interface.append(var)
        return binding

    def element_pointer(self, binding, index):
        ptr = self.fresh("p")
        self.body.append("%s = OpAccessChain %%pel%d %%buf%d %s %s" % (
            ptr, binding, binding, self.const("u", 32, 0), self.const("u", 32, index)))
        return ptr

    def load(self, binding, kind, width, index, count=1):
        """Loads `count` consecutive scalars from index on; a vector when count > 1."""
        parts = []
        for k in range(count):
            value = self.fresh("l")
            self.body.append("%s = OpLoad %s %s" % (value, self.type(kind, width), self.element_pointer(binding, index + k)))
            parts.append(value)
        if count == 1:
            return parts[0]
        return self.op(self.type(kind, width, count), "OpCompositeConstruct", *parts)

    def store(self, binding, kind, width, index, value, count=1):
        """Stores a scalar, or each component of a vector, from index on."""
        for k in range(count):
            part = value
            if count > 1:
                part = self.op(self.type(kind, width), "OpCompositeExtract", value, k)
            self.body.append("OpStore %s %s" % (self.element_pointer(binding, index + k), part))

    def op(self, result_type, opcode, *operands):
        name = self.fresh("r")
        self.body.append("%s = %s %s %s" % (name, opcode, result_type, " ".join(str(o) for o in operands)))
        return name

    def ext(self, result_type, instruction, *operands):
        self.glsl = True
        return self.op(result_type, "OpExtInst", "%glsl", instruction, *operands)

    def text(self):
        out = ["OpCapability %s" % c for c in sorted(self.capabilities)]
        if self.glsl:
            out.append('%glsl = OpExtInstImport "GLSL.std.450"')
        out.append("OpMemoryModel Logical GLSL450")
        out.append('OpEntryPoint GLCompute %%main "main" %s' % " ".join(self.interface))
        out.append("OpExecutionMode %main LocalSize 1 1 1")
        out += self.decorations
        out += ["%void = OpTypeVoid", "%fn_void = OpTypeFunction %void"]
        out += self.globals
        out += ["%main = OpFunction %void None %fn_void", "%entry = OpLabel"]
        out += self.body
        out += ["OpReturn", "OpFunctionEnd"]
        return "\n".join(out) + "\n"
