// Composite instructions: construct, extract, insert, shuffle, dynamic vector access and
// plain copies. A composite's leaves are contiguous in its register slot (program_internal.h),
// so each of these is a copy of leaf ranges whose offsets are fixed at decode time.
#include <cstring>

#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/program_builder.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {
namespace {

// r <- a, a whole value of RegLayout aux.
bool CopyHandler(const Instr& in, Warp& w) {
  CopyValue(w, in.r, in.a, w.program->reg_layouts[in.aux], w.active);
  return true;
}

// Leaf copies listed in Program::extra at aux: count, leaf size, then (dst, src) offset pairs.
bool GatherHandler(const Instr& in, Warp& w) {
  const uint32_t* list = &w.program->extra[in.aux];
  const uint32_t count = list[0], size = list[1], width = w.width;
  const bool all = w.AllActive();
  for (uint32_t i = 0; i < count; ++i) {
    std::byte* dst = w.regs + list[2 + 2 * i];
    const std::byte* src = w.regs + list[3 + 2 * i];
    if (all) {
      std::memcpy(dst, src, size_t{size} * width);
    } else {
      simt::ForEachLane(w.active, [&](uint32_t l) { std::memcpy(dst + l * size, src + l * size, size); });
    }
  }
  return true;
}

template <typename I>
uint32_t LaneIndex(const Warp& w, uint32_t reg, uint32_t lane) {
  I v;
  std::memcpy(&v, w.regs + reg + size_t{lane} * sizeof(I), sizeof(I));
  return static_cast<uint32_t>(std::min<uint64_t>(static_cast<uint64_t>(v), 0xffffffffu));
}

// r (scalar) <- a[b], n components of size c; b an index register of aux bytes.
// An index past the end reads zero (vksim's definition of an undefined result).
bool ExtractDynamicHandler(const Instr& in, Warp& w) {
  const uint32_t size = in.c, width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const uint32_t index = in.aux == 8 ? LaneIndex<uint64_t>(w, in.b, l)
                           : in.aux == 4 ? LaneIndex<uint32_t>(w, in.b, l)
                           : in.aux == 2 ? LaneIndex<uint16_t>(w, in.b, l)
                                         : LaneIndex<uint8_t>(w, in.b, l);
    std::byte* dst = w.regs + in.r + l * size;
    if (index >= in.n) {
      std::memset(dst, 0, size);
    } else {
      std::memcpy(dst, w.regs + in.a + (index * width + l) * size, size);
    }
  });
  return true;
}

// r (vector) already holds a copy of the vector; writes component b[lane] := value at a.
bool InsertDynamicHandler(const Instr& in, Warp& w) {
  const uint32_t size = in.c, width = w.width;
  simt::ForEachLane(w.active, [&](uint32_t l) {
    const uint32_t index = in.aux == 8 ? LaneIndex<uint64_t>(w, in.b, l)
                           : in.aux == 4 ? LaneIndex<uint32_t>(w, in.b, l)
                           : in.aux == 2 ? LaneIndex<uint16_t>(w, in.b, l)
                                         : LaneIndex<uint8_t>(w, in.b, l);
    if (index < in.n) std::memcpy(w.regs + in.r + (index * width + l) * size, w.regs + in.a + l * size, size);
  });
  return true;
}

// Byte offset (per lane unit: multiply by width) of the sub-object at `path` in `type`.
bool SubObject(const TypeTable& types, uint32_t type, std::span<const uint32_t> path, uint32_t& prefix,
               uint32_t& sub_type) {
  prefix = 0;
  for (uint32_t index : path) {
    const Type& t = types.Get(type);
    switch (t.cls) {
      case TypeClass::kStruct:
        if (index >= t.members.size()) return false;
        for (uint32_t i = 0; i < index; ++i) prefix += types.Get(t.members[i]).regs.lane_bytes();
        type = t.members[index];
        break;
      case TypeClass::kVector: case TypeClass::kMatrix: case TypeClass::kArray:
        if (index >= t.count) return false;
        prefix += index * types.Get(t.element).regs.lane_bytes();
        type = t.element;
        break;
      default:
        return false;
    }
  }
  sub_type = type;
  return true;
}

}  // namespace

bool SelectComposite(ProgramBuilder& b, const Inst& inst, bool& handled) {
  handled = true;
  const TypeTable& types = b.types();
  const uint32_t width = b.width();
  const auto op = static_cast<spv::Op>(inst.opcode());
  auto copy = [&](uint32_t dst, uint32_t src, uint32_t type) {
    Instr& in = b.Emit(CopyHandler, inst);
    in.r = dst;
    in.a = src;
    in.aux = b.RegLayoutIndex(type);
  };
  switch (op) {
    case spv::Op::OpCopyObject:
    case spv::Op::OpCopyLogical:
      if (const PointerInfo* p = b.Pointer(inst.word(3))) b.SetPointer(inst.word(2), *p);
      copy(b.Reg(inst.word(2)), b.Reg(inst.word(3)), inst.word(1));
      return true;
    case spv::Op::OpExtInst:
      // A folding guard (optimizer_guards.h) is the value it wraps: read in place when its
      // register aliases the operand's (ProgramBuilder::Build), else copied once.
      if (!b.IsFoldingGuard(inst)) {
        handled = false;
        return true;
      }
      if (!b.IsAlias(inst.word(2))) copy(b.Reg(inst.word(2)), b.Reg(inst.word(5)), inst.word(1));
      return true;
    case spv::Op::OpUndef:
      return true;  // its register holds whatever it holds: any value is a valid undef
    case spv::Op::OpCompositeExtract: {
      if (b.IsAlias(inst.word(2))) return true;  // reads the source's register in place
      uint32_t prefix = 0, sub = 0;
      if (!SubObject(types, b.ValueType(inst.word(3)), inst.in.from(4), prefix, sub)) {
        return b.Fail(inst, "bad composite index");
      }
      copy(b.Reg(inst.word(2)), b.Reg(inst.word(3)) + prefix * width, sub);
      return true;
    }
    case spv::Op::OpCompositeInsert: {
      uint32_t prefix = 0, sub = 0;
      if (!SubObject(types, inst.word(1), inst.in.from(5), prefix, sub)) return b.Fail(inst, "bad composite index");
      const uint32_t r = b.Reg(inst.word(2));
      copy(r, b.Reg(inst.word(4)), inst.word(1));
      copy(r + prefix * width, b.Reg(inst.word(3)), sub);
      return true;
    }
    case spv::Op::OpCompositeConstruct: {
      uint32_t prefix = 0;
      const uint32_t r = b.Reg(inst.word(2));
      for (uint32_t i = 3; i < inst.in.count; ++i) {
        const uint32_t part_type = b.ValueType(inst.word(i));
        copy(r + prefix * width, b.Reg(inst.word(i)), part_type);
        prefix += types.Get(part_type).regs.lane_bytes();
      }
      return true;
    }
    case spv::Op::OpVectorShuffle: {
      const Type& v1 = types.Get(b.ValueType(inst.word(3)));
      const uint32_t size = types.Get(v1.element).regs.leaf_sizes[0];
      std::vector<uint32_t>& extra = b.program().extra;
      const auto at = static_cast<uint32_t>(extra.size());
      extra.push_back(0);
      extra.push_back(size);
      const uint32_t r = b.Reg(inst.word(2));
      // Sources are read before any destination is written only if they do not alias r (SSA).
      uint32_t count = 0;
      for (uint32_t i = 5; i < inst.in.count; ++i) {
        const uint32_t c = inst.word(i);
        if (c == 0xffffffffu) continue;
        const uint32_t src = c < v1.count ? b.Reg(inst.word(3)) + c * size * width
                                          : b.Reg(inst.word(4)) + (c - v1.count) * size * width;
        extra.push_back(r + (i - 5) * size * width);
        extra.push_back(src);
        ++count;
      }
      extra[at] = count;
      b.Emit(GatherHandler, inst).aux = at;
      return true;
    }
    case spv::Op::OpVectorExtractDynamic: {
      const Type& v = types.Get(b.ValueType(inst.word(3)));
      Instr& in = b.Emit(ExtractDynamicHandler, inst);
      in.r = b.Reg(inst.word(2));
      in.a = b.Reg(inst.word(3));
      in.b = b.Reg(inst.word(4));
      in.n = v.count;
      in.c = types.Get(v.element).regs.leaf_sizes[0];
      in.aux = types.Get(b.ValueType(inst.word(4))).width / 8;
      return true;
    }
    case spv::Op::OpVectorInsertDynamic: {
      const Type& v = types.Get(inst.word(1));
      const uint32_t r = b.Reg(inst.word(2));
      copy(r, b.Reg(inst.word(3)), inst.word(1));
      Instr& in = b.Emit(InsertDynamicHandler, inst);
      in.r = r;
      in.a = b.Reg(inst.word(4));
      in.b = b.Reg(inst.word(5));
      in.n = v.count;
      in.c = types.Get(v.element).regs.leaf_sizes[0];
      in.aux = types.Get(b.ValueType(inst.word(5))).width / 8;
      return true;
    }
    default:
      handled = false;
      return true;
  }
}

}  // namespace vksim::spirv_exec
