// Source lines (source_lines.h): one pass of SPIRV-Tools' parser over the module, following the
// line instructions the way the SPIR-V spec scopes them, then SPIRV-Tools' disassembler for the
// text of each instruction.
#include "spirv_exec/source_lines.h"

#include <spirv-tools/libspirv.h>
#include <spirv/unified1/spirv.hpp11>

#include <cstring>
#include <unordered_map>

namespace vksim::spirv_exec {
namespace {

// NonSemantic.Shader.DebugInfo.100 instruction numbers (its grammar file).
constexpr uint32_t kDebugSource = 35;
constexpr uint32_t kDebugSourceContinued = 102;
constexpr uint32_t kDebugLine = 103;
constexpr uint32_t kDebugNoLine = 104;

std::string LiteralString(const uint32_t* words, size_t count) {
  std::string s;
  for (size_t i = 0; i < count; ++i) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((words[i] >> (8 * b)) & 0xff);
      if (c == '\0') return s;
      s.push_back(c);
    }
  }
  return s;
}

bool EndsBlock(uint32_t opcode) {
  switch (static_cast<spv::Op>(opcode)) {
    case spv::Op::OpBranch:
    case spv::Op::OpBranchConditional:
    case spv::Op::OpSwitch:
    case spv::Op::OpReturn:
    case spv::Op::OpReturnValue:
    case spv::Op::OpKill:
    case spv::Op::OpUnreachable:
    case spv::Op::OpTerminateInvocation:
    case spv::Op::OpFunctionEnd:
      return true;
    default:
      return false;
  }
}

std::vector<std::string> SplitLines(const std::string& text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    if (end == std::string::npos) {
      if (start < text.size()) lines.push_back(text.substr(start));
      break;
    }
    std::string line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(std::move(line));
    start = end + 1;
  }
  return lines;
}

// Everything the parse callback gathers before the files are put in order.
struct ParseState {
  std::vector<ModuleInstruction> instructions;
  uint32_t next_offset = 5;  // the header is 5 words
  std::unordered_map<uint32_t, std::string> strings;     // OpString id -> text
  std::unordered_map<uint32_t, uint32_t> constants;      // 32-bit OpConstant id -> value
  std::unordered_map<uint32_t, uint32_t> debug_sources;  // DebugSource id -> file name string id
  std::unordered_map<uint32_t, bool> float_types;        // type id -> whether its scalars are floats
  uint32_t debug_info_set = 0;                           // OpExtInstImport id of DebugInfo.100
  // File name string id -> its text (OpSource or DebugSource); 0 names a module's nameless source.
  std::map<uint32_t, std::string> texts;
  uint32_t last_text_file = 0;
  bool last_text_open = false;
  // File name string id of the line in force, and the line.
  uint32_t line_file = 0;
  uint32_t line = 0;
  bool in_line = false;
  std::vector<std::pair<uint32_t, uint32_t>> locations;  // per instruction: (file string id, line)
};

spv_result_t OnInstruction(void* user, const spv_parsed_instruction_t* inst) {
  auto& s = *static_cast<ParseState*>(user);
  const uint32_t* w = inst->words;
  const uint32_t n = inst->num_words;
  ModuleInstruction mi;
  mi.word_offset = s.next_offset;
  mi.word_count = n;
  mi.opcode = inst->opcode;
  mi.result_id = inst->result_id;
  mi.type_id = inst->type_id;
  if (inst->type_id != 0) {
    auto t = s.float_types.find(inst->type_id);
    mi.float_result = t != s.float_types.end() && t->second;
  }
  s.next_offset += n;
  switch (static_cast<spv::Op>(inst->opcode)) {
    case spv::Op::OpTypeFloat:
      s.float_types[w[1]] = true;
      break;
    case spv::Op::OpTypeVector:
    case spv::Op::OpTypeMatrix:
      s.float_types[w[1]] = s.float_types[w[2]];
      break;
    case spv::Op::OpString:
      s.strings[w[1]] = LiteralString(w + 2, n - 2);
      break;
    case spv::Op::OpExtInstImport:
      if (LiteralString(w + 2, n - 2) == "NonSemantic.Shader.DebugInfo.100") s.debug_info_set = w[1];
      break;
    case spv::Op::OpConstant:
      if (n == 4) s.constants[w[2]] = w[3];
      break;
    case spv::Op::OpSource: {
      const uint32_t file = n > 3 ? w[3] : 0;
      std::string& text = s.texts[file];
      if (n > 4) text += LiteralString(w + 4, n - 4);
      s.last_text_file = file;
      s.last_text_open = true;
      break;
    }
    case spv::Op::OpSourceContinued:
      if (s.last_text_open) s.texts[s.last_text_file] += LiteralString(w + 1, n - 1);
      break;
    case spv::Op::OpLine:
      s.line_file = w[1];
      s.line = w[2];
      s.in_line = true;
      break;
    case spv::Op::OpNoLine:
      s.in_line = false;
      break;
    case spv::Op::OpExtInst:
      if (s.debug_info_set != 0 && n >= 5 && w[3] == s.debug_info_set) {
        const uint32_t ext = w[4];
        if (ext == kDebugSource && n >= 6) {
          s.debug_sources[w[2]] = w[5];
          if (n >= 7) {
            auto text = s.strings.find(w[6]);
            // An OpSource may already hold the same text: the DebugSource's wins only when longer.
            if (text != s.strings.end() && text->second.size() >= s.texts[w[5]].size()) {
              s.texts[w[5]] = text->second;
            }
          }
          s.last_text_file = w[5];
          s.last_text_open = n >= 7;
        } else if (ext == kDebugSourceContinued && n >= 6 && s.last_text_open) {
          auto text = s.strings.find(w[5]);
          if (text != s.strings.end()) s.texts[s.last_text_file] += text->second;
        } else if (ext == kDebugLine && n >= 7) {
          auto source = s.debug_sources.find(w[5]);
          auto line = s.constants.find(w[6]);
          if (source != s.debug_sources.end() && line != s.constants.end()) {
            s.line_file = source->second;
            s.line = line->second;
            s.in_line = true;
          }
        } else if (ext == kDebugNoLine) {
          s.in_line = false;
        }
      }
      break;
    default:
      break;
  }
  s.locations.emplace_back(s.in_line ? s.line_file : 0, s.in_line ? s.line : 0);
  if (EndsBlock(inst->opcode)) s.in_line = false;
  s.instructions.push_back(std::move(mi));
  return SPV_SUCCESS;
}

}  // namespace

SourceMap SourceMap::FromSpirv(std::span<const uint32_t> words) {
  SourceMap map;
  ParseState state;
  spv_context context = spvContextCreate(SPV_ENV_UNIVERSAL_1_6);
  spv_diagnostic diagnostic = nullptr;
  const spv_result_t parsed = spvBinaryParse(context, &state, words.data(), words.size(), nullptr,
                                             OnInstruction, &diagnostic);
  if (parsed != SPV_SUCCESS) {
    map.error_ = std::string("the SPIR-V module does not parse: ") +
                 (diagnostic != nullptr && diagnostic->error != nullptr ? diagnostic->error : "unknown error");
    spvDiagnosticDestroy(diagnostic);
    spvContextDestroy(context);
    return map;
  }
  // The disassembly with each instruction's byte offset as a trailing comment: an instruction
  // ends at the line that carries it (a string literal, such as OpSource's text, may span lines).
  spv_text text = nullptr;
  const uint32_t options = SPV_BINARY_TO_TEXT_OPTION_NO_HEADER | SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES |
                           SPV_BINARY_TO_TEXT_OPTION_SHOW_BYTE_OFFSET;
  std::unordered_map<uint32_t, std::string> disassembly;  // by word offset
  if (spvBinaryToText(context, words.data(), words.size(), options, &text, nullptr) == SPV_SUCCESS) {
    std::string pending;
    for (const std::string& line : SplitLines(std::string(text->str, text->length))) {
      const size_t mark = line.rfind(" ; 0x");
      const bool ends = mark != std::string::npos && line.size() - mark == 13 &&
                        line.find_first_not_of("0123456789abcdef", mark + 5) == std::string::npos;
      if (!ends) {
        pending += line + "\\n";
        continue;
      }
      std::string body = pending + line.substr(0, mark);
      pending.clear();
      const size_t first = body.find_first_not_of(' ');
      body = first == std::string::npos ? std::string() : body.substr(first);
      if (body.size() > 160) body = body.substr(0, 157) + "...";
      disassembly[static_cast<uint32_t>(std::stoul(line.substr(mark + 5), nullptr, 16) / 4)] = std::move(body);
    }
  }
  spvTextDestroy(text);
  spvContextDestroy(context);

  // Files: every name a line or a text refers to, in the order of their string ids.
  std::map<uint32_t, uint32_t> file_index;
  auto file_of = [&](uint32_t name_id) {
    auto [it, added] = file_index.emplace(name_id, static_cast<uint32_t>(map.files_.size()));
    if (added) {
      SourceFile f;
      auto name = state.strings.find(name_id);
      if (name != state.strings.end()) f.name = name->second;
      auto body = state.texts.find(name_id);
      if (body != state.texts.end()) f.lines = SplitLines(body->second);
      map.files_.push_back(std::move(f));
    }
    return it->second;
  };
  for (const auto& [name_id, body] : state.texts) {
    if (!body.empty()) file_of(name_id);
  }
  map.instructions_ = std::move(state.instructions);
  for (size_t i = 0; i < map.instructions_.size(); ++i) {
    ModuleInstruction& mi = map.instructions_[i];
    auto text_of = disassembly.find(mi.word_offset);
    mi.disassembly = text_of != disassembly.end() ? std::move(text_of->second) : "Op" + std::to_string(mi.opcode);
    const auto [file, line] = state.locations[i];
    if (line != 0) {
      mi.location = SourceLocation{file_of(file), line};
      map.has_lines_ = true;
    }
    map.by_offset_.emplace(mi.word_offset, i);
  }
  return map;
}

const ModuleInstruction* SourceMap::AtWordOffset(uint32_t word_offset) const {
  auto it = by_offset_.find(word_offset);
  return it == by_offset_.end() ? nullptr : &instructions_[it->second];
}

SourceMap SourceMap::FromText(std::string name, std::string_view text) {
  SourceMap map;
  SourceFile file;
  file.name = std::move(name);
  size_t start = 0;
  while (start <= text.size()) {
    const size_t end = text.find('\n', start);
    file.lines.emplace_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) break;
    start = end + 1;
  }
  map.files_.push_back(std::move(file));
  map.has_lines_ = true;
  return map;
}

std::string_view SourceMap::LineText(const SourceLocation& location) const {
  if (!location.known() || location.file >= files_.size()) return {};
  const SourceFile& f = files_[location.file];
  return location.line <= f.lines.size() ? std::string_view(f.lines[location.line - 1]) : std::string_view();
}

std::string Disassemble(std::span<const uint32_t> words) {
  spv_context context = spvContextCreate(SPV_ENV_UNIVERSAL_1_6);
  spv_text text = nullptr;
  std::string out;
  if (spvBinaryToText(context, words.data(), words.size(),
                      SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES | SPV_BINARY_TO_TEXT_OPTION_INDENT, &text,
                      nullptr) == SPV_SUCCESS) {
    out.assign(text->str, text->length);
  }
  spvTextDestroy(text);
  spvContextDestroy(context);
  return out;
}

}  // namespace vksim::spirv_exec
