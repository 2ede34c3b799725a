"""Shared helpers for the .case generators (pure Python 3 standard library).

What lives here: IEEE rounding to half/float/double (expected values are computed in double
and rounded once to the result type; for + - * / sqrt that double rounding is exact because
53 >= 2*p + 2 for p = 11 and 24), integer wrapping, the splitmix64 sequence behind the
case format's random() generator (identical arithmetic to case_file.cpp), value formatting,
and a `Case` builder that writes one .case file. Every generator imports this module and is
run from anywhere: `python3 tests/cases/gen/<name>.py` rewrites its family folder.
"""

import math
import os
import struct

CASES_DIR = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))

SUBGROUP_SIZES = (4, 8, 16, 32, 64)
MASK64 = (1 << 64) - 1

# GLSL spelling, case-format type, byte size, signedness, requirement keywords, extensions.
INT_TYPES = {
    "int8": ("int8_t", "int8", 1, True),
    "uint8": ("uint8_t", "uint8", 1, False),
    "int16": ("int16_t", "int16", 2, True),
    "uint16": ("uint16_t", "uint16", 2, False),
    "int32": ("int", "int32", 4, True),
    "uint32": ("uint", "uint32", 4, False),
    "int64": ("int64_t", "int64", 8, True),
    "uint64": ("uint64_t", "uint64", 8, False),
}
FLOAT_TYPES = {
    "half": ("float16_t", "half", 2),
    "float": ("float", "float", 4),
    "double": ("double", "double", 8),
}


def requirements(type_name):
    """Device features (runner keywords) a buffer of this type needs."""
    return {
        "int8": ["int8", "storage8"], "uint8": ["int8", "storage8"],
        "int16": ["int16", "storage16"], "uint16": ["int16", "storage16"],
        "int64": ["int64"], "uint64": ["int64"],
        "half": ["float16", "storage16"], "double": ["float64"],
    }.get(type_name, [])


def extensions(type_name):
    """GLSL #extension lines a buffer of this type needs."""
    return {
        "int8": ["GL_EXT_shader_explicit_arithmetic_types_int8", "GL_EXT_shader_8bit_storage"],
        "uint8": ["GL_EXT_shader_explicit_arithmetic_types_int8", "GL_EXT_shader_8bit_storage"],
        "int16": ["GL_EXT_shader_explicit_arithmetic_types_int16", "GL_EXT_shader_16bit_storage"],
        "uint16": ["GL_EXT_shader_explicit_arithmetic_types_int16", "GL_EXT_shader_16bit_storage"],
        "int64": ["GL_EXT_shader_explicit_arithmetic_types_int64"],
        "uint64": ["GL_EXT_shader_explicit_arithmetic_types_int64"],
        "half": ["GL_EXT_shader_explicit_arithmetic_types_float16", "GL_EXT_shader_16bit_storage"],
    }.get(type_name, [])


def glsl_type(type_name):
    if type_name in INT_TYPES:
        return INT_TYPES[type_name][0]
    return FLOAT_TYPES[type_name][0]


# --- numbers ---------------------------------------------------------------------------------

def wrap(value, type_name):
    """Two's-complement wrap of a Python int into the integer type."""
    _, _, size, signed = INT_TYPES[type_name]
    bits = size * 8
    value &= (1 << bits) - 1
    if signed and value >> (bits - 1):
        value -= 1 << bits
    return value


def int_range(type_name):
    _, _, size, signed = INT_TYPES[type_name]
    bits = size * 8
    return (-(1 << (bits - 1)), (1 << (bits - 1)) - 1) if signed else (0, (1 << bits) - 1)


def f32(x):
    """Round a double to the nearest float32 (ties to even); overflow gives infinity."""
    if math.isnan(x) or math.isinf(x):
        return x
    try:
        return struct.unpack("<f", struct.pack("<f", x))[0]
    except OverflowError:
        # struct refuses values past FLT_MAX; decide between FLT_MAX and inf by the midpoint.
        limit = struct.unpack("<f", struct.pack("<I", 0x7F7FFFFF))[0]
        midpoint = limit + 2.0 ** 103
        return math.copysign(math.inf if abs(x) >= midpoint else limit, x)


def f16(x):
    if math.isnan(x) or math.isinf(x):
        return x
    try:
        return struct.unpack("<e", struct.pack("<e", x))[0]
    except OverflowError:
        return math.copysign(math.inf if abs(x) >= 65520.0 else 65504.0, x)


def round_to(type_name, x):
    return {"half": f16, "float": f32, "double": lambda v: v}[type_name](x)


def float_bits(x):
    return struct.unpack("<I", struct.pack("<f", x))[0]


def bits_float(b):
    return struct.unpack("<f", struct.pack("<I", b & 0xFFFFFFFF))[0]


def splitmix64(state):
    """One step of splitmix64: returns (new_state, output)."""
    state = (state + 0x9E3779B97F4A7C15) & MASK64
    z = state
    z = ((z ^ (z >> 30)) * 0xBF58476D1CE4E5B9) & MASK64
    z = ((z ^ (z >> 27)) * 0x94D049BB133111EB) & MASK64
    return state, z ^ (z >> 31)


def random_ints(count, seed, lo, hi):
    """The values the case format's random(count, seed, lo, hi) yields for an integer type."""
    out, state = [], seed & MASK64
    span = (hi - lo + 1) & MASK64
    for _ in range(count):
        state, z = splitmix64(state)
        out.append(z if span == 0 else lo + z % span)
    return out


def random_floats(count, seed, lo, hi, type_name="float"):
    out, state = [], seed & MASK64
    for _ in range(count):
        state, z = splitmix64(state)
        out.append(round_to(type_name, lo + (hi - lo) * ((z >> 11) * 2.0 ** -53)))
    return out


def fmt(value):
    """A literal the case parser reads back exactly."""
    if isinstance(value, bool):
        return "1" if value else "0"
    if isinstance(value, int):
        return str(value)
    if math.isnan(value):
        return "nan"
    if math.isinf(value):
        return "inf" if value > 0 else "-inf"
    return repr(float(value))


def values_lines(type_name, values, per_line=16, prefix=""):
    """Chunk lines `  <type> v v v ...`, wrapped for readability."""
    lines = []
    for i in range(0, len(values), per_line):
        lines.append("  %s %s%s" % (type_name, prefix, " ".join(fmt(v) for v in values[i:i + per_line])))
    return lines


# --- the case file ----------------------------------------------------------------------------

class Case:
    def __init__(self, family, name, description):
        self.family, self.name, self.description = family, name, description
        self.source = ""
        self.language = "glsl"
        self.directives = []  # lines before buffers (require, dispatch, shapes...)
        self.sections = []    # lines of push/buffer/expect sections

    def shader(self, source, language="glsl"):
        self.source, self.language = source.strip("\n") + "\n", language
        return self

    def line(self, text):
        self.directives.append(text)
        return self

    def require(self, *features):
        features = [f for f in dict.fromkeys(features) if f]
        if features:
            self.line("require " + " ".join(features))
        return self

    def buffer(self, binding, chunks, kind="storage", size=None):
        head = "buffer %d %s" % (binding, kind) + ("" if size is None else " size=%d" % size)
        self.sections.append(head)
        self.sections.extend(chunks)
        return self

    def push(self, chunks):
        self.sections.append("push")
        self.sections.extend(chunks)
        return self

    def expect(self, binding, chunks, subgroup_size=None, shape=None):
        head = "expect %d" % binding
        if subgroup_size is not None:
            head += " subgroup_size=%d" % subgroup_size
        if shape is not None:
            head += " shape=%s" % shape
        self.sections.append(head)
        self.sections.extend(chunks)
        return self

    def text(self, generator):
        out = []
        for line in wrap_comment(self.description):
            out.append("# " + line)
        out.append("# Generated by gen/%s; edit the generator, not this file." % generator)
        out.append("shader " + self.language)
        out.append(self.source.rstrip("\n"))
        out.append("end shader")
        out.extend(self.directives)
        out.extend(self.sections)
        return "\n".join(out) + "\n"

    def write(self, generator):
        folder = os.path.join(CASES_DIR, self.family)
        os.makedirs(folder, exist_ok=True)
        with open(os.path.join(folder, self.name + ".case"), "w") as f:
            f.write(self.text(generator))


def wrap_comment(text, width=94):
    words, lines, current = text.split(), [], ""
    for word in words:
        if current and len(current) + 1 + len(word) > width:
            lines.append(current)
            current = word
        else:
            current = (current + " " + word).strip()
    if current:
        lines.append(current)
    return lines


def clean_family(family, generator):
    """Remove the generated .case files of a family so renamed cases leave no stale files."""
    folder = os.path.join(CASES_DIR, family)
    if not os.path.isdir(folder):
        return
    marker = "# Generated by gen/%s;" % generator
    for name in os.listdir(folder):
        path = os.path.join(folder, name)
        if name.endswith(".case"):
            with open(path) as f:
                if marker in f.read():
                    os.remove(path)


# --- shader scaffolding -----------------------------------------------------------------------

# Elementwise cases run at these workgroup shapes (spec ids 0-2); invocation counts are
# multiples of 64 so every shape divides them.
ELEMENTWISE_SHAPES = "64x1x1 4x4x4 1x1x1"
LINEAR_INDEX = ("uint(gl_WorkGroupID.x * (gl_WorkGroupSize.x * gl_WorkGroupSize.y * "
                "gl_WorkGroupSize.z) + gl_LocalInvocationIndex)")


def header(exts=(), version=450):
    lines = ["#version %d" % version]
    for e in dict.fromkeys(exts):
        lines.append("#extension %s : require" % e)
    return "\n".join(lines) + "\n"


def pad_to(values, multiple=64):
    """Repeat values cyclically up to a multiple of `multiple` (so every shape divides them)."""
    n = max(multiple, (len(values) + multiple - 1) // multiple * multiple)
    return [values[i % len(values)] for i in range(n)]


def kernel_case(family, name, description, inputs, outputs, body, exts=(), reqs=(), helpers="",
                shapes=ELEMENTWISE_SHAPES):
    """One invocation per element: inputs in0[]/a0.. (bindings 0..), outputs out0[].. after them.

    inputs: list of (type_name, values); outputs: list of (type_name, expected, tolerance);
    body: GLSL statements using i, a0, a1.. and writing out0[i], out1[i]...
    """
    count = len(outputs[0][1])
    all_types = [t for t, _ in inputs] + [t for t, _, _ in outputs]
    ext = [e for t in all_types for e in extensions(t)] + list(exts)
    src = header(ext)
    src += "layout(local_size_x_id = 0, local_size_y_id = 1, local_size_z_id = 2) in;\n"
    for b, (t, _) in enumerate(inputs):
        src += "layout(std430, binding = %d) readonly buffer In%d { %s in%d[]; };\n" % (b, b, glsl_type(t), b)
    for k, (t, _, _) in enumerate(outputs):
        src += "layout(std430, binding = %d) writeonly buffer Out%d { %s out%d[]; };\n" % (
            len(inputs) + k, k, glsl_type(t), k)
    src += helpers
    src += "void main() {\n  uint i = %s;\n" % LINEAR_INDEX
    for b, (t, _) in enumerate(inputs):
        src += "  %s a%d = in%d[i];\n" % (glsl_type(t), b, b)
    src += "".join("  " + line.strip() + "\n" for line in body.strip().split("\n"))
    src += "}\n"
    c = Case(family, name, description).shader(src)
    c.require(*([r for t in all_types for r in requirements(t)] + list(reqs)))
    c.line("shapes " + shapes).line("invocations %d" % count)
    for b, (t, values) in enumerate(inputs):
        assert len(values) == count, name
        c.buffer(b, values_lines(t, values))
    for k, (t, expected, tolerance) in enumerate(outputs):
        assert len(expected) == count, name
        c.buffer(len(inputs) + k, ["  %s fill(%d, 0)" % (t, count)])
    for k, (t, expected, tolerance) in enumerate(outputs):
        c.expect(len(inputs) + k, values_lines(t, expected, prefix=(tolerance + " ") if tolerance else ""))
    return c


def elementwise_case(family, name, description, inputs, out_type, expr, expected,
                     tolerance="", exts=(), reqs=(), helpers="", shapes=ELEMENTWISE_SHAPES):
    """out0[i] = expr(a0, a1, ...): the common one-output form of kernel_case."""
    return kernel_case(family, name, description, inputs, [(out_type, expected, tolerance)],
                       "out0[i] = %s;" % expr, exts, reqs, helpers, shapes)
