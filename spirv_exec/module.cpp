#include "spirv_exec/module.h"

#include "spirv_exec/optimizer_guards.h"

#include <spirv/unified1/spirv.hpp11>

namespace vksim::spirv_exec {

const Decoration* Module::FindDecoration(uint32_t id, uint32_t kind) const {
  auto it = decorations.find(id);
  if (it == decorations.end()) return nullptr;
  for (const Decoration& d : it->second) {
    if (d.kind == kind) return &d;
  }
  return nullptr;
}

const Decoration* Module::FindMemberDecoration(uint32_t struct_id, uint32_t member, uint32_t kind) const {
  auto it = member_decorations.find(struct_id);
  if (it == member_decorations.end()) return nullptr;
  auto m = it->second.find(member);
  if (m == it->second.end()) return nullptr;
  for (const Decoration& d : m->second) {
    if (d.kind == kind) return &d;
  }
  return nullptr;
}

const Function* Module::FindFunction(uint32_t id) const {
  for (const Function& f : functions) {
    if (f.id == id) return &f;
  }
  return nullptr;
}

std::string Module::NameOf(uint32_t id) const {
  auto it = names.find(id);
  if (it != names.end() && !it->second.empty()) return "%" + it->second;
  return "%" + std::to_string(id);
}

namespace {

std::string ReadString(std::span<const uint32_t> words) {
  std::string s;
  for (uint32_t w : words) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((w >> (8 * b)) & 0xff);
      if (c == '\0') return s;
      s.push_back(c);
    }
  }
  return s;
}

bool IsTypeOrConstantOrGlobal(uint32_t op) {
  using spv::Op;
  switch (static_cast<Op>(op)) {
    case Op::OpTypeVoid: case Op::OpTypeBool: case Op::OpTypeInt: case Op::OpTypeFloat:
    case Op::OpTypeVector: case Op::OpTypeMatrix: case Op::OpTypeImage: case Op::OpTypeSampler:
    case Op::OpTypeSampledImage: case Op::OpTypeArray: case Op::OpTypeRuntimeArray:
    case Op::OpTypeStruct: case Op::OpTypeOpaque: case Op::OpTypePointer: case Op::OpTypeFunction:
    case Op::OpTypeForwardPointer: case Op::OpTypeAccelerationStructureKHR:
    case Op::OpConstantTrue: case Op::OpConstantFalse: case Op::OpConstant:
    case Op::OpConstantComposite: case Op::OpConstantNull: case Op::OpConstantSampler:
    case Op::OpSpecConstantTrue: case Op::OpSpecConstantFalse: case Op::OpSpecConstant:
    case Op::OpSpecConstantComposite: case Op::OpSpecConstantOp: case Op::OpVariable:
    case Op::OpUndef:
      return true;
    default:
      return false;
  }
}

}  // namespace

std::string ParseModule(std::vector<uint32_t> words, Module& m) {
  m.words = std::move(words);
  const std::vector<uint32_t>& w = m.words;
  if (w.size() < 5 || w[0] != spv::MagicNumber) return "not a SPIR-V module (bad magic number)";
  m.version = w[1];
  m.bound = w[3];
  m.global_defs.assign(m.bound, nullptr);
  // First pass: collect instructions (Inst views point into m.words, which no longer moves).
  Function* fn = nullptr;
  Block* block = nullptr;
  for (size_t pos = 5; pos < w.size();) {
    const uint32_t count = w[pos] >> 16;
    if (count == 0 || pos + count > w.size()) return "truncated instruction at word " + std::to_string(pos);
    Inst inst{{&w[pos], count}, static_cast<uint32_t>(pos)};
    const auto op = static_cast<spv::Op>(inst.opcode());
    pos += count;
    switch (op) {
      case spv::Op::OpCapability: m.capabilities.push_back(inst.word(1)); continue;
      case spv::Op::OpExtension: m.extensions.push_back(ReadString(inst.in.from(1))); continue;
      case spv::Op::OpExtInstImport: m.ext_inst_sets[inst.word(1)] = ReadString(inst.in.from(2)); continue;
      case spv::Op::OpEntryPoint: {
        EntryPoint e;
        e.execution_model = inst.word(1);
        e.function = inst.word(2);
        e.name = ReadString(inst.in.from(3));
        const uint32_t name_words = static_cast<uint32_t>(e.name.size() / 4 + 1);
        for (uint32_t i = 3 + name_words; i < count; ++i) e.interface.push_back(inst.word(i));
        m.entry_points.push_back(std::move(e));
        continue;
      }
      case spv::Op::OpExecutionMode:
      case spv::Op::OpExecutionModeId: {
        ExecutionMode mode{inst.word(2), {}, op == spv::Op::OpExecutionModeId};
        for (uint32_t i = 3; i < count; ++i) mode.args.push_back(inst.word(i));
        m.execution_modes[inst.word(1)].push_back(std::move(mode));
        continue;
      }
      case spv::Op::OpName: m.names[inst.word(1)] = ReadString(inst.in.from(2)); continue;
      case spv::Op::OpDecorate:
      case spv::Op::OpDecorateId:
      case spv::Op::OpDecorateString: {
        Decoration d{inst.word(2), {}};
        for (uint32_t i = 3; i < count; ++i) d.args.push_back(inst.word(i));
        m.decorations[inst.word(1)].push_back(std::move(d));
        continue;
      }
      case spv::Op::OpMemberDecorate:
      case spv::Op::OpMemberDecorateString: {
        Decoration d{inst.word(3), {}};
        for (uint32_t i = 4; i < count; ++i) d.args.push_back(inst.word(i));
        m.member_decorations[inst.word(1)][inst.word(2)].push_back(std::move(d));
        continue;
      }
      case spv::Op::OpDecorationGroup: case spv::Op::OpGroupDecorate:
      case spv::Op::OpGroupMemberDecorate:
        return "decoration groups are not supported (run spirv-opt --flatten-decorations)";
      case spv::Op::OpFunction: {
        m.functions.emplace_back();
        fn = &m.functions.back();
        fn->id = inst.word(2);
        fn->result_type = inst.word(1);
        continue;
      }
      case spv::Op::OpFunctionParameter:
        if (fn == nullptr) return "OpFunctionParameter outside a function";
        fn->params.push_back(inst.word(2));
        fn->param_types.push_back(inst.word(1));
        continue;
      case spv::Op::OpFunctionEnd: fn = nullptr; block = nullptr; continue;
      case spv::Op::OpLabel:
        if (fn == nullptr) return "OpLabel outside a function";
        fn->blocks.emplace_back();
        block = &fn->blocks.back();
        block->label = inst.word(1);
        continue;
      case spv::Op::OpLine: case spv::Op::OpNoLine: case spv::Op::OpSource:
      case spv::Op::OpSourceContinued: case spv::Op::OpSourceExtension: case spv::Op::OpString:
      case spv::Op::OpMemberName: case spv::Op::OpModuleProcessed: case spv::Op::OpMemoryModel:
      case spv::Op::OpNop:
        continue;
      default: break;
    }
    if (op == spv::Op::OpExtInst && count >= 5) {
      // Non-semantic instructions (NonSemantic.Shader.DebugInfo.100 and the like) never affect
      // execution, and may stand where no instruction of the block may (spirv-opt writes a
      // DebugNoScope after a block's terminator): they are dropped wherever they are.
      auto set = m.ext_inst_sets.find(inst.word(3));
      // vksim's own folding guards (optimizer_guards.h) are values and stay.
      if (set != m.ext_inst_sets.end() && set->second.rfind("NonSemantic.", 0) == 0 && set->second != kOpaqueSet) {
        continue;
      }
    }
    if (block != nullptr) {
      if (op == spv::Op::OpSelectionMerge) block->merge = inst.word(1);
      if (op == spv::Op::OpLoopMerge) {
        block->merge = inst.word(1);
        block->continue_target = inst.word(2);
        block->is_loop_header = true;
      }
      block->body.push_back(inst);
    } else if (fn == nullptr && IsTypeOrConstantOrGlobal(inst.opcode())) {
      m.globals.push_back(inst);
    } else if (fn == nullptr && op == spv::Op::OpExtInst) {
      continue;  // non-semantic debug info at module scope
    } else {
      return std::string("unexpected ") + grammar::OpcodeName(inst.opcode()) + " at word " +
             std::to_string(inst.word_offset);
    }
  }
  for (const Inst& g : m.globals) {
    const grammar::InstructionInfo* info = grammar::FindInstruction(g.opcode());
    const uint32_t result = (info && info->has_result_type) ? g.word(2) : g.word(1);
    if (result < m.bound) m.global_defs[result] = &g;
  }
  return {};
}

std::string DescribeInst(const Module& m, const Inst& inst) {
  const grammar::InstructionInfo* info = grammar::FindInstruction(inst.opcode());
  std::string s;
  uint32_t i = 1;
  if (info && info->has_result_type && info->has_result) {
    s = m.NameOf(inst.word(2)) + " = " + info->name + " " + m.NameOf(inst.word(1));
    i = 3;
  } else if (info && info->has_result) {
    s = m.NameOf(inst.word(1)) + " = " + info->name;
    i = 2;
  } else {
    s = info ? info->name : ("Op" + std::to_string(inst.opcode()));
  }
  for (; i < inst.in.count && i < 10; ++i) s += " " + std::to_string(inst.word(i));
  return s;
}

}  // namespace vksim::spirv_exec
