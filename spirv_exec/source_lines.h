// Source lines of a SPIR-V module, for introspection (introspection.h) and the trace tool:
// which GLSL (or other source) line each SPIR-V instruction came from. Lines come from
// `OpLine` (glslang -g) and from NonSemantic.Shader.DebugInfo.100's `DebugLine` (glslang -gV,
// -gVS); both stay in force until the next line instruction, `OpNoLine`/`DebugNoLine`, or the
// end of the block (SPIR-V 2.4, "Debug Instructions"; DebugInfo.100, "DebugLine"). Source text
// comes from `OpSource`/`OpSourceContinued` or `DebugSource`/`DebugSourceContinued`. Every
// instruction also gets its SPIRV-Tools disassembly, so a module without debug information
// still reads as SPIR-V.
#pragma once

#include <cstdint>
#include <map>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace vksim::spirv_exec {

inline constexpr uint32_t kNoSourceFile = ~uint32_t{0};

struct SourceLocation {
  uint32_t file = kNoSourceFile;  // index into SourceMap::files
  uint32_t line = 0;              // 1-based; 0 when unknown
  bool known() const { return file != kNoSourceFile && line != 0; }
  friend bool operator<(const SourceLocation& a, const SourceLocation& b) {
    return a.file != b.file ? a.file < b.file : a.line < b.line;
  }
  friend bool operator==(const SourceLocation& a, const SourceLocation& b) = default;
};

struct SourceFile {
  std::string name;                // as the module names it (may be empty)
  std::vector<std::string> lines;  // its text split into lines; empty when the module has none
};

// One instruction of the module, in module order.
struct ModuleInstruction {
  uint32_t word_offset = 0;  // of its first word, from the start of the module
  uint32_t word_count = 0;
  uint32_t opcode = 0;
  uint32_t result_id = 0;    // 0 when it has none
  uint32_t type_id = 0;      // its result type, 0 when it has none
  bool float_result = false;  // the result type is a float scalar, vector or matrix
  std::string disassembly;   // one line of SPIRV-Tools' disassembly, with friendly names
  SourceLocation location;   // the source line in force for it
};

class SourceMap {
 public:
  // Parses `words`; on failure error() says why and the map is empty.
  static SourceMap FromSpirv(std::span<const uint32_t> words);
  // One file of text whose lines instructions name directly (the PTX path's kernel text).
  static SourceMap FromText(std::string name, std::string_view text);

  const std::string& error() const { return error_; }
  const std::vector<SourceFile>& files() const { return files_; }
  const std::vector<ModuleInstruction>& instructions() const { return instructions_; }
  // The instruction that starts at `word_offset`, or null.
  const ModuleInstruction* AtWordOffset(uint32_t word_offset) const;
  // Whether any instruction has a known line.
  bool has_lines() const { return has_lines_; }
  // The text of `location`'s line, or "" when the module does not carry it.
  std::string_view LineText(const SourceLocation& location) const;

 private:
  std::string error_;
  std::vector<SourceFile> files_;
  std::vector<ModuleInstruction> instructions_;
  std::map<uint32_t, size_t> by_offset_;
  bool has_lines_ = false;
};

// The whole module as SPIRV-Tools' disassembly (with friendly names and the header).
std::string Disassemble(std::span<const uint32_t> words);

}  // namespace vksim::spirv_exec
