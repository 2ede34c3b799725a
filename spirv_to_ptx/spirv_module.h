// The translator's own reading of a SPIR-V module (spirv_to_ptx/translate.h says why it is its
// own): SPIRV-Tools' spvBinaryParse splits the words into instructions, and this file files
// them by what they declare - types, constants, decorations, names, global variables, functions
// with their blocks - so the code generator can ask "what is id 42". SPIRV-Cross' reflection
// lists the entry point's buffers and push constants with their set, binding and declared size.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include <spirv/unified1/spirv.hpp>

namespace vksim::spirv_to_ptx {

struct SpirvInstruction {
  spv::Op opcode = spv::OpNop;
  uint32_t type_id = 0, result_id = 0;
  uint32_t first_operand = 1;  // index in `words` of the first operand after type and result
  uint32_t word_offset = 0;    // in the module, for messages
  std::vector<uint32_t> words;
  size_t OperandCount() const { return words.size() - first_operand; }
  uint32_t Operand(size_t i) const { return words[first_operand + i]; }
  std::string StringOperand(size_t i) const;  // a literal string starting at operand i
};

struct SpirvType {
  enum class Kind : uint8_t {
    kVoid, kBool, kInt, kFloat, kVector, kMatrix, kArray, kRuntimeArray, kStruct, kPointer,
    kFunction, kOther,
  };
  Kind kind = Kind::kOther;
  uint32_t width = 0;          // kInt, kFloat
  bool is_signed = false;      // kInt
  uint32_t element = 0;        // kVector/kMatrix/kArray/kRuntimeArray: element (column) type;
                               // kPointer: pointee
  uint32_t count = 0;          // kVector/kMatrix: components/columns; kArray: length
  uint32_t length_id = 0;      // kArray: the length constant's id
  spv::StorageClass storage = spv::StorageClassMax;  // kPointer
  std::vector<uint32_t> members;                     // kStruct; kFunction: return, parameters
  spv::Op opcode = spv::OpNop;                       // for messages about kOther
  // kOther of OpTypeImage (element: the sampled type) and OpTypeSampledImage (element: the image type).
  struct Image {
    uint32_t dim = 0, depth = 0, arrayed = 0, multisampled = 0, sampled = 0, format = 0;
  } image;
};

struct SpirvConstant {
  uint32_t type = 0;
  spv::Op opcode = spv::OpNop;          // OpConstant, OpConstantTrue ..., OpSpecConstant...
  std::vector<uint32_t> value;          // scalar words (low first)
  std::vector<uint32_t> constituents;   // composites
  std::optional<uint32_t> spec_id;      // SpecId decoration
  const SpirvInstruction* spec_op = nullptr;  // OpSpecConstantOp
};

struct SpirvDecorations {
  std::map<spv::Decoration, std::vector<uint32_t>> values;  // decoration -> its literals
  bool Has(spv::Decoration d) const { return values.count(d) != 0; }
  std::optional<uint32_t> Get(spv::Decoration d) const;
};

struct SpirvBlock {
  uint32_t label = 0;
  std::vector<const SpirvInstruction*> instructions;  // OpPhi ... terminator (no OpLabel)
};

struct SpirvFunction {
  uint32_t id = 0, result_type = 0;
  std::vector<uint32_t> parameters;
  std::vector<SpirvBlock> blocks;
};

struct SpirvVariable {
  uint32_t id = 0, pointer_type = 0;
  spv::StorageClass storage = spv::StorageClassMax;
  uint32_t initializer = 0;
};

// One buffer or push-constant block as SPIRV-Cross reflects it.
struct ReflectedResource {
  // Buffers and push constants, or the opaque descriptors of images (translate_image.cpp).
  enum class Kind : uint8_t { kBuffer, kSampledImage, kImage, kSampler, kStorageImage };
  Kind kind = Kind::kBuffer;
  uint32_t variable = 0;
  uint32_t set = 0, binding = 0;
  uint64_t declared_bytes = 0;  // SPIRV-Cross' declared struct size (a runtime array counts 0)
  bool is_push_constant = false;
};

struct SpirvModule {
  std::vector<SpirvInstruction> instructions;
  std::unordered_map<uint32_t, SpirvType> types;
  std::unordered_map<uint32_t, SpirvConstant> constants;
  std::unordered_map<uint32_t, SpirvDecorations> decorations;
  std::map<std::pair<uint32_t, uint32_t>, SpirvDecorations> member_decorations;
  std::unordered_map<uint32_t, std::string> names;
  std::unordered_map<uint32_t, SpirvVariable> variables;  // module scope
  std::unordered_map<uint32_t, SpirvFunction> functions;
  std::unordered_map<uint32_t, std::string> ext_inst_sets;
  std::unordered_map<uint32_t, const SpirvInstruction*> undefs;
  std::unordered_map<uint32_t, uint32_t> result_types;  // every result id -> its type id
  struct EntryPoint {
    uint32_t function = 0;
    spv::ExecutionModel model = spv::ExecutionModelMax;
    std::vector<uint32_t> interface;
    uint32_t local_size[3] = {1, 1, 1};
    uint32_t local_size_ids[3] = {0, 0, 0};  // LocalSizeId
    std::vector<spv::ExecutionMode> other_modes;
  };
  std::map<std::string, EntryPoint, std::less<>> entry_points;
  std::vector<std::string> capabilities_refused;  // capabilities the translator cannot honour
  std::vector<ReflectedResource> resources;        // of the chosen entry point

  const SpirvType& Type(uint32_t id) const;
  std::string Name(uint32_t id) const;  // OpName or "%<id>"
  const SpirvDecorations* DecorationsOf(uint32_t id) const;
  const SpirvDecorations* MemberDecorationsOf(uint32_t struct_id, uint32_t member) const;
};

struct ReadResult {
  std::unique_ptr<SpirvModule> module;
  std::string error;
};

// Reads the module and reflects the resources of `entry` (GLCompute).
ReadResult ReadSpirvModule(std::span<const uint32_t> words, std::string_view entry);

const char* OpcodeName(spv::Op opcode);

}  // namespace vksim::spirv_to_ptx
