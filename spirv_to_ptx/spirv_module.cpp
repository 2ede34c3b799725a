// Reading a SPIR-V module for the translator (spirv_module.h): one pass of spvBinaryParse
// files each instruction by what it declares; SPIRV-Cross then reflects the entry point's
// buffer and push-constant interface.
#include "spirv_to_ptx/spirv_module.h"

#include <spirv-tools/libspirv.h>

#include <memory>
#include <spirv_cross/spirv_cross.hpp>

namespace vksim::spirv_to_ptx {

std::string SpirvInstruction::StringOperand(size_t i) const {
  std::string out;
  for (size_t w = first_operand + i; w < words.size(); ++w) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((words[w] >> (8 * b)) & 0xff);
      if (c == 0) return out;
      out.push_back(c);
    }
  }
  return out;
}

std::optional<uint32_t> SpirvDecorations::Get(spv::Decoration d) const {
  auto it = values.find(d);
  if (it == values.end()) return std::nullopt;
  return it->second.empty() ? 0u : it->second[0];
}

const SpirvType& SpirvModule::Type(uint32_t id) const {
  static const SpirvType kUnknown;
  auto it = types.find(id);
  return it == types.end() ? kUnknown : it->second;
}

std::string SpirvModule::Name(uint32_t id) const {
  auto it = names.find(id);
  if (it != names.end() && !it->second.empty()) return it->second;
  return "%" + std::to_string(id);
}

const SpirvDecorations* SpirvModule::DecorationsOf(uint32_t id) const {
  auto it = decorations.find(id);
  return it == decorations.end() ? nullptr : &it->second;
}

const SpirvDecorations* SpirvModule::MemberDecorationsOf(uint32_t struct_id, uint32_t member) const {
  auto it = member_decorations.find({struct_id, member});
  return it == member_decorations.end() ? nullptr : &it->second;
}

const char* OpcodeName(spv::Op opcode) { return spvOpcodeString(static_cast<uint32_t>(opcode)); }

namespace {

struct ParseState {
  std::vector<SpirvInstruction>* out;
};

spv_result_t OnInstruction(void* user, const spv_parsed_instruction_t* parsed) {
  auto* state = static_cast<ParseState*>(user);
  SpirvInstruction inst;
  inst.opcode = static_cast<spv::Op>(parsed->opcode);
  inst.type_id = parsed->type_id;
  inst.result_id = parsed->result_id;
  inst.words.assign(parsed->words, parsed->words + parsed->num_words);
  inst.first_operand = 1 + (parsed->type_id != 0 ? 1 : 0) + (parsed->result_id != 0 ? 1 : 0);
  state->out->push_back(std::move(inst));
  return SPV_SUCCESS;
}

// Files the parsed instructions (the module's logical layout, SPIR-V spec 2.4).
std::string FileInstructions(SpirvModule& m) {
  SpirvFunction* function = nullptr;
  SpirvBlock* block = nullptr;
  for (const SpirvInstruction& inst : m.instructions) {
    const uint32_t id = inst.result_id;
    if (id != 0 && inst.type_id != 0) m.result_types[id] = inst.type_id;
    using T = SpirvType::Kind;
    auto add_type = [&](T kind) -> SpirvType& {
      SpirvType& t = m.types[id];
      t.kind = kind;
      t.opcode = inst.opcode;
      return t;
    };
    switch (inst.opcode) {
      case spv::OpName:
        m.names[inst.Operand(0)] = inst.StringOperand(1);
        break;
      case spv::OpExtInstImport:
        m.ext_inst_sets[id] = inst.StringOperand(0);
        break;
      case spv::OpEntryPoint: {
        SpirvModule::EntryPoint& e = m.entry_points[inst.StringOperand(2)];
        e.model = static_cast<spv::ExecutionModel>(inst.Operand(0));
        e.function = inst.Operand(1);
        const std::string name = inst.StringOperand(2);
        const size_t name_words = (name.size() + 4) / 4;
        for (size_t i = 2 + name_words; i < inst.OperandCount(); ++i) e.interface.push_back(inst.Operand(i));
        break;
      }
      case spv::OpExecutionMode:
      case spv::OpExecutionModeId: {
        for (auto& [name, e] : m.entry_points) {
          if (e.function != inst.Operand(0)) continue;
          const auto mode = static_cast<spv::ExecutionMode>(inst.Operand(1));
          if (mode == spv::ExecutionModeLocalSize) {
            for (int i = 0; i < 3; ++i) e.local_size[i] = inst.Operand(2 + i);
          } else if (mode == spv::ExecutionModeLocalSizeId) {
            for (int i = 0; i < 3; ++i) e.local_size_ids[i] = inst.Operand(2 + i);
          } else {
            e.other_modes.push_back(mode);
          }
        }
        break;
      }
      case spv::OpDecorate: {
        std::vector<uint32_t> literals;
        for (size_t i = 2; i < inst.OperandCount(); ++i) literals.push_back(inst.Operand(i));
        m.decorations[inst.Operand(0)].values[static_cast<spv::Decoration>(inst.Operand(1))] = literals;
        break;
      }
      case spv::OpMemberDecorate: {
        std::vector<uint32_t> literals;
        for (size_t i = 3; i < inst.OperandCount(); ++i) literals.push_back(inst.Operand(i));
        m.member_decorations[{inst.Operand(0), inst.Operand(1)}]
            .values[static_cast<spv::Decoration>(inst.Operand(2))] = literals;
        break;
      }
      case spv::OpDecorationGroup:
      case spv::OpGroupDecorate:
      case spv::OpGroupMemberDecorate:
        return "decoration groups (" + std::string(OpcodeName(inst.opcode)) + ") are not translated";
      case spv::OpTypeVoid: add_type(T::kVoid); break;
      case spv::OpTypeBool: add_type(T::kBool); break;
      case spv::OpTypeInt: {
        SpirvType& t = add_type(T::kInt);
        t.width = inst.Operand(0);
        t.is_signed = inst.Operand(1) != 0;
        break;
      }
      case spv::OpTypeFloat: add_type(T::kFloat).width = inst.Operand(0); break;
      case spv::OpTypeVector:
      case spv::OpTypeMatrix: {
        SpirvType& t = add_type(inst.opcode == spv::OpTypeVector ? T::kVector : T::kMatrix);
        t.element = inst.Operand(0);
        t.count = inst.Operand(1);
        break;
      }
      case spv::OpTypeArray: {
        SpirvType& t = add_type(T::kArray);
        t.element = inst.Operand(0);
        t.length_id = inst.Operand(1);
        break;
      }
      case spv::OpTypeRuntimeArray: add_type(T::kRuntimeArray).element = inst.Operand(0); break;
      case spv::OpTypeStruct: {
        SpirvType& t = add_type(T::kStruct);
        for (size_t i = 0; i < inst.OperandCount(); ++i) t.members.push_back(inst.Operand(i));
        break;
      }
      case spv::OpTypePointer: {
        SpirvType& t = add_type(T::kPointer);
        t.storage = static_cast<spv::StorageClass>(inst.Operand(0));
        t.element = inst.Operand(1);
        break;
      }
      case spv::OpTypeForwardPointer:
        break;
      case spv::OpTypeFunction: {
        SpirvType& t = add_type(T::kFunction);
        for (size_t i = 0; i < inst.OperandCount(); ++i) t.members.push_back(inst.Operand(i));
        break;
      }
      case spv::OpTypeImage: {
        SpirvType& t = add_type(T::kOther);
        t.element = inst.Operand(0);
        t.image = {inst.Operand(1), inst.Operand(2), inst.Operand(3), inst.Operand(4), inst.Operand(5), inst.Operand(6)};
        break;
      }
      case spv::OpTypeSampledImage: add_type(T::kOther).element = inst.Operand(0); break;
      case spv::OpTypeSampler:
      case spv::OpTypeOpaque: case spv::OpTypeEvent: case spv::OpTypeDeviceEvent:
      case spv::OpTypeReserveId: case spv::OpTypeQueue: case spv::OpTypePipe:
      case spv::OpTypeAccelerationStructureKHR: case spv::OpTypeRayQueryKHR:
        add_type(T::kOther);
        break;
      case spv::OpConstant:
      case spv::OpSpecConstant:
      case spv::OpConstantTrue:
      case spv::OpConstantFalse:
      case spv::OpSpecConstantTrue:
      case spv::OpSpecConstantFalse:
      case spv::OpConstantNull: {
        SpirvConstant& c = m.constants[id];
        c.type = inst.type_id;
        c.opcode = inst.opcode;
        for (size_t i = 0; i < inst.OperandCount(); ++i) c.value.push_back(inst.Operand(i));
        break;
      }
      case spv::OpConstantComposite:
      case spv::OpSpecConstantComposite: {
        SpirvConstant& c = m.constants[id];
        c.type = inst.type_id;
        c.opcode = inst.opcode;
        for (size_t i = 0; i < inst.OperandCount(); ++i) c.constituents.push_back(inst.Operand(i));
        break;
      }
      case spv::OpSpecConstantOp: {
        SpirvConstant& c = m.constants[id];
        c.type = inst.type_id;
        c.opcode = inst.opcode;
        c.spec_op = &inst;
        break;
      }
      case spv::OpUndef:
        if (function == nullptr) m.undefs[id] = &inst;
        break;
      case spv::OpVariable:
        if (function == nullptr) {
          SpirvVariable& v = m.variables[id];
          v.id = id;
          v.pointer_type = inst.type_id;
          v.storage = static_cast<spv::StorageClass>(inst.Operand(0));
          v.initializer = inst.OperandCount() > 1 ? inst.Operand(1) : 0;
        } else if (block != nullptr) {
          block->instructions.push_back(&inst);
        }
        break;
      case spv::OpFunction:
        function = &m.functions[id];
        function->id = id;
        function->result_type = inst.type_id;
        block = nullptr;
        break;
      case spv::OpFunctionParameter:
        if (function != nullptr) function->parameters.push_back(id);
        break;
      case spv::OpFunctionEnd:
        function = nullptr;
        block = nullptr;
        break;
      case spv::OpLabel:
        if (function == nullptr) return "OpLabel outside a function";
        function->blocks.push_back(SpirvBlock{id, {}});
        block = &function->blocks.back();
        break;
      case spv::OpLine: case spv::OpNoLine: case spv::OpSource: case spv::OpSourceContinued:
      case spv::OpSourceExtension: case spv::OpString: case spv::OpMemberName:
      case spv::OpModuleProcessed: case spv::OpCapability: case spv::OpExtension:
      case spv::OpMemoryModel: case spv::OpDecorateString: case spv::OpMemberDecorateString:
        break;
      default:
        if (block != nullptr) {
          block->instructions.push_back(&inst);
        } else if (inst.opcode == spv::OpExtInst && function == nullptr) {
          break;  // module-scope non-semantic debug information
        }
        break;
    }
    if (inst.opcode == spv::OpCapability) {
      const auto capability = static_cast<spv::Capability>(inst.Operand(0));
      if (capability == spv::CapabilityDenormFlushToZero || capability == spv::CapabilityRoundingModeRTZ ||
          capability == spv::CapabilityRoundingModeRTE) {
        m.capabilities_refused.push_back("float controls (capability " + std::to_string(capability) + ")");
      }
    }
  }
  for (auto& [id, constant] : m.constants) {
    if (const SpirvDecorations* d = m.DecorationsOf(id)) constant.spec_id = d->Get(spv::DecorationSpecId);
  }
  for (auto& [id, type] : m.types) {
    if (type.kind == SpirvType::Kind::kArray) {
      auto it = m.constants.find(type.length_id);
      if (it != m.constants.end() && !it->second.value.empty()) type.count = it->second.value[0];
    }
  }
  return {};
}

// SPIRV-Cross' view of the entry point's buffers and push constants.
std::string Reflect(SpirvModule& m, std::span<const uint32_t> words, std::string_view entry) {
  try {
    spirv_cross::Compiler compiler(std::vector<uint32_t>(words.begin(), words.end()));
    compiler.set_entry_point(std::string(entry), spv::ExecutionModelGLCompute);
    const spirv_cross::ShaderResources resources = compiler.get_shader_resources();
    auto add = [&](const spirv_cross::Resource& r, bool push) {
      ReflectedResource out;
      out.variable = r.id;
      out.is_push_constant = push;
      if (!push) {
        out.set = compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
        out.binding = compiler.get_decoration(r.id, spv::DecorationBinding);
      }
      out.declared_bytes = compiler.get_declared_struct_size(compiler.get_type(r.base_type_id));
      m.resources.push_back(out);
    };
    for (const auto& r : resources.storage_buffers) add(r, false);
    for (const auto& r : resources.uniform_buffers) add(r, false);
    for (const auto& r : resources.push_constant_buffers) add(r, true);
    auto add_opaque = [&](const auto& list, ReflectedResource::Kind kind) {
      for (const spirv_cross::Resource& r : list) {
        ReflectedResource out;
        out.kind = kind;
        out.variable = r.id;
        out.set = compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
        out.binding = compiler.get_decoration(r.id, spv::DecorationBinding);
        m.resources.push_back(out);
      }
    };
    add_opaque(resources.sampled_images, ReflectedResource::Kind::kSampledImage);
    add_opaque(resources.separate_images, ReflectedResource::Kind::kImage);
    add_opaque(resources.separate_samplers, ReflectedResource::Kind::kSampler);
    add_opaque(resources.storage_images, ReflectedResource::Kind::kStorageImage);
    if (!resources.acceleration_structures.empty()) {
      return "acceleration structures (" + m.Name(resources.acceleration_structures[0].id) + ") are not translated";
    }
  } catch (const std::exception& e) {
    return std::string("SPIRV-Cross cannot reflect the module: ") + e.what();
  }
  return {};
}

}  // namespace

ReadResult ReadSpirvModule(std::span<const uint32_t> words, std::string_view entry) {
  ReadResult result;
  auto module = std::make_unique<SpirvModule>();
  std::unique_ptr<spv_context_t, void (*)(spv_context)> context(
      spvContextCreate(SPV_ENV_UNIVERSAL_1_6), spvContextDestroy);
  ParseState state{&module->instructions};
  module->instructions.reserve(words.size() / 3);
  spv_diagnostic diagnostic = nullptr;
  // Instructions are stored as they come; reserve keeps earlier ones in place (their blocks
  // point at them), so the file pass runs after the parse.
  if (spvBinaryParse(context.get(), &state, words.data(), words.size(), nullptr, OnInstruction,
                     &diagnostic) != SPV_SUCCESS) {
    result.error = std::string("the SPIR-V cannot be parsed: ") +
                   (diagnostic != nullptr ? diagnostic->error : "unknown error");
    spvDiagnosticDestroy(diagnostic);
    return result;
  }
  if (std::string why = FileInstructions(*module); !why.empty()) {
    result.error = why;
    return result;
  }
  auto it = module->entry_points.find(entry);
  if (it == module->entry_points.end() || it->second.model != spv::ExecutionModelGLCompute) {
    result.error = "the module has no GLCompute entry point " + std::string(entry);
    return result;
  }
  if (std::string why = Reflect(*module, words, entry); !why.empty()) {
    result.error = why;
    return result;
  }
  result.module = std::move(module);
  return result;
}

}  // namespace vksim::spirv_to_ptx
