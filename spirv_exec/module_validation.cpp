// Validation of SPIR-V modules with the packaged SPIRV-Tools (see module_validation.h).
//
// Debug and non-semantic content a newer compiler writes can be unknown to the packaged
// validator, which then refuses a valid module: Slang's OpSource language 11 fails the binary
// parser ("Invalid source language operand: 11"), and newer NonSemantic.Shader.DebugInfo
// instructions fail the older rules for that set. Such content has no effect on what the module
// computes (the program builder ignores it), so when the module fails, a copy with it set aside
// is validated: OpSource's language becomes Unknown, and every OpExtInst of a "NonSemantic.*"
// set is removed (non-semantic results may only be used by other non-semantic instructions).
// If the copy passes, the module is accepted with a note, and the copy is what programs are
// built from (SPIRV-Tools' optimizer, which pipeline creation runs, would stumble on the same
// words; what was set aside is never executed); if it fails too, the copy's message is the one
// that counts (the parser stops at its first error, so the original's message may only name
// the debug operand). Everything that affects execution is therefore validated in full either
// way.
#include "spirv_exec/module_validation.h"

#include <cstddef>
#include <cstring>
#include <map>
#include <vector>

#include <spirv-tools/libspirv.hpp>
#include <spirv/unified1/spirv.hpp11>

namespace vksim::spirv_exec {
namespace {

constexpr size_t kHeaderWords = 5;

std::string Validate(std::span<const uint32_t> words) {
  spvtools::SpirvTools tools(SPV_ENV_VULKAN_1_3);
  std::string messages;
  tools.SetMessageConsumer([&messages](spv_message_level_t, const char*,
                                       const spv_position_t& position, const char* message) {
    if (!messages.empty()) messages += '\n';
    messages += "word " + std::to_string(position.index) + ": " + message;
  });
  spvtools::ValidatorOptions options;
  options.SetScalarBlockLayout(true);  // advertised via VK_EXT_scalar_block_layout / 1.2 core
  options.SetWorkgroupScalarBlockLayout(true);  // workgroupMemoryExplicitLayoutScalarBlockLayout
  if (!tools.Validate(words.data(), words.size(), options)) {
    return messages.empty() ? std::string("the module is not valid SPIR-V") : messages;
  }
  return {};
}

// The literal string starting at `words[0]` (nul-terminated, packed little-endian per word on
// a host of the module's byte order).
std::string LiteralString(std::span<const uint32_t> words) {
  std::string text;
  for (uint32_t word : words) {
    char chars[4];
    std::memcpy(chars, &word, 4);
    for (char c : chars) {
      if (c == '\0') return text;
      text += c;
    }
  }
  return text;
}

// The module with debug and non-semantic content set aside (see the top of the file), or an
// empty vector when there is none. From a malformed instruction on (a word count of 0 or past
// the end), the words are copied as they are, for the validator to name that problem.
std::vector<uint32_t> SetAsideDebugInfo(std::span<const uint32_t> words) {
  if (words.size() < kHeaderWords || words[0] != spv::MagicNumber) return {};
  std::vector<uint32_t> copy(words.begin(), words.begin() + kHeaderWords);
  std::map<uint32_t, bool> non_semantic_sets;  // OpExtInstImport result -> NonSemantic.*
  bool changed = false;
  for (size_t at = kHeaderWords; at < words.size();) {
    const uint32_t count = words[at] >> 16;
    const auto opcode = static_cast<spv::Op>(words[at] & 0xffffu);
    if (count == 0 || at + count > words.size()) {
      copy.insert(copy.end(), words.begin() + static_cast<std::ptrdiff_t>(at), words.end());
      break;
    }
    std::span<const uint32_t> inst = words.subspan(at, count);
    at += count;
    if (opcode == spv::Op::OpExtInstImport && count >= 3) {
      non_semantic_sets[inst[1]] = LiteralString(inst.subspan(2)).rfind("NonSemantic.", 0) == 0;
    }
    if (opcode == spv::Op::OpExtInst && count >= 5) {
      auto set = non_semantic_sets.find(inst[3]);
      if (set != non_semantic_sets.end() && set->second) {
        changed = true;
        continue;  // removed
      }
    }
    const size_t first = copy.size();
    copy.insert(copy.end(), inst.begin(), inst.end());
    if (opcode == spv::Op::OpSource && count >= 2 &&
        copy[first + 1] != static_cast<uint32_t>(spv::SourceLanguage::Unknown)) {
      copy[first + 1] = static_cast<uint32_t>(spv::SourceLanguage::Unknown);
      changed = true;
    }
  }
  return changed ? copy : std::vector<uint32_t>{};
}

}  // namespace

ValidatedModule ValidateForExecution(std::span<const uint32_t> words) {
  ValidatedModule result;
  if (words.empty()) {
    result.error = "the module is empty";
    return result;
  }
  std::string error = Validate(words);
  if (error.empty()) {
    result.words.assign(words.begin(), words.end());
    return result;
  }
  std::vector<uint32_t> copy = SetAsideDebugInfo(words);
  if (copy.empty()) {
    result.error = std::move(error);
    return result;
  }
  result.error = Validate(copy);
  if (!result.error.empty()) return result;
  result.note = "the module passes validation only with its debug and non-semantic instructions "
                "set aside (OpSource language, NonSemantic.* extended instructions), which this "
                "validator does not know and vksim does not execute; the validator said:\n" +
                error;
  result.words = std::move(copy);
  return result;
}

std::string ValidateModule(std::span<const uint32_t> words) {
  return ValidateForExecution(words).error;
}

}  // namespace vksim::spirv_exec
