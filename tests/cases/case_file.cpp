// Parser for the .case text format (see tests/cases/README.md). Line oriented: directives
// outside the shader block, raw source between `shader <language>` and `end shader`, and
// typed chunk lines that append to the most recent `push`, `buffer` or `expect` section.
// Generators are expanded here, with the same arithmetic as gen/caselib.py, so a case file
// and its Python generator always agree on every input value.
#include "case_file.h"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <sstream>

namespace vksim::cases {
namespace {

struct ParseError {
  std::string message;
};

[[noreturn]] void Fail(const std::string& message) { throw ParseError{message}; }

std::optional<ScalarType> TypeFromName(const std::string& name) {
  static const struct {
    const char* name;
    ScalarType type;
  } kNames[] = {
      {"int8", ScalarType::kInt8},       {"uint8", ScalarType::kUint8},
      {"int16", ScalarType::kInt16},     {"uint16", ScalarType::kUint16},
      {"int32", ScalarType::kInt32},     {"uint32", ScalarType::kUint32},
      {"int64", ScalarType::kInt64},     {"uint64", ScalarType::kUint64},
      {"half", ScalarType::kFloat16},    {"float16", ScalarType::kFloat16},
      {"float", ScalarType::kFloat32},   {"float32", ScalarType::kFloat32},
      {"double", ScalarType::kFloat64},  {"float64", ScalarType::kFloat64},
  };
  for (const auto& entry : kNames) {
    if (name == entry.name) return entry.type;
  }
  return std::nullopt;
}

// Splits on whitespace, keeping a parenthesized generator such as `random(8, 1, -2, 2)` as one
// token even when it contains spaces.
std::vector<std::string> Tokenize(const std::string& line) {
  std::vector<std::string> tokens;
  std::string current;
  int depth = 0;
  for (char c : line) {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (depth == 0 && (c == ' ' || c == '\t' || c == '\r')) {
      if (!current.empty()) tokens.push_back(std::move(current));
      current.clear();
      continue;
    }
    current.push_back(c);
  }
  if (depth != 0) Fail("unbalanced parentheses");
  if (!current.empty()) tokens.push_back(std::move(current));
  return tokens;
}

std::string Trim(const std::string& s) {
  size_t begin = s.find_first_not_of(" \t\r");
  if (begin == std::string::npos) return "";
  size_t end = s.find_last_not_of(" \t\r");
  return s.substr(begin, end - begin + 1);
}

std::string JoinFrom(const std::vector<std::string>& tokens, size_t first) {
  std::string out;
  for (size_t i = first; i < tokens.size(); ++i) {
    if (!out.empty()) out += ' ';
    out += tokens[i];
  }
  return out;
}

uint64_t ParseU64(const std::string& token) {
  errno = 0;
  char* end = nullptr;
  uint64_t value = 0;
  if (!token.empty() && token[0] == '-') {
    value = static_cast<uint64_t>(std::strtoll(token.c_str(), &end, 0));
  } else {
    value = std::strtoull(token.c_str(), &end, 0);
  }
  if (token.empty() || *end != '\0' || errno == ERANGE) Fail("bad integer '" + token + "'");
  return value;
}

// An integer literal for an N-bit type: accepted from -2^(N-1) up to 2^N - 1, so both signed
// values and unsigned bit patterns can be written.
uint64_t ParseIntegerFor(ScalarType type, const std::string& token) {
  const uint64_t value = ParseU64(token);
  const size_t bits = SizeOf(type) * 8;
  if (bits < 64) {
    const bool negative = !token.empty() && token[0] == '-';
    const int64_t as_signed = static_cast<int64_t>(value);
    if (negative ? as_signed < -(int64_t{1} << (bits - 1)) : value > (uint64_t{1} << bits) - 1) {
      Fail("integer '" + token + "' does not fit " + NameOf(type));
    }
  }
  return value;
}

double ParseDouble(const std::string& token) {
  char* end = nullptr;
  double value = std::strtod(token.c_str(), &end);
  if (token.empty() || *end != '\0') Fail("bad number '" + token + "'");
  return value;
}

void AppendRaw(std::vector<uint8_t>& out, uint64_t bits, size_t size) {
  for (size_t i = 0; i < size; ++i) out.push_back(static_cast<uint8_t>(bits >> (8 * i)));
}

void AppendFloat(std::vector<uint8_t>& out, ScalarType type, double value) {
  switch (type) {
    case ScalarType::kFloat16:
      AppendRaw(out, DoubleToHalf(value), 2);
      return;
    case ScalarType::kFloat32: {
      const float f = static_cast<float>(value);
      uint32_t bits;
      std::memcpy(&bits, &f, 4);
      AppendRaw(out, bits, 4);
      return;
    }
    case ScalarType::kFloat64: {
      uint64_t bits;
      std::memcpy(&bits, &value, 8);
      AppendRaw(out, bits, 8);
      return;
    }
    default:
      Fail("internal: AppendFloat on an integer type");
  }
}

// `bits(0x3f800000)` writes a raw bit pattern; anything else is a number for the type.
void AppendLiteral(std::vector<uint8_t>& out, ScalarType type, const std::string& token) {
  if (token.rfind("bits(", 0) == 0 && token.back() == ')') {
    AppendRaw(out, ParseU64(Trim(token.substr(5, token.size() - 6))), SizeOf(type));
  } else if (IsFloat(type)) {
    AppendFloat(out, type, ParseDouble(token));
  } else {
    AppendRaw(out, ParseIntegerFor(type, token), SizeOf(type));
  }
}

std::vector<std::string> GeneratorArgs(const std::string& token, size_t name_length) {
  std::string inner = token.substr(name_length + 1, token.size() - name_length - 2);
  std::vector<std::string> args;
  std::stringstream stream(inner);
  std::string arg;
  while (std::getline(stream, arg, ',')) args.push_back(Trim(arg));
  return args;
}

// Expands one value token (literal or generator) and returns how many values it produced.
size_t AppendValues(std::vector<uint8_t>& out, ScalarType type, const std::string& token) {
  auto is_call = [&](const char* name) {
    const size_t n = std::strlen(name);
    return token.size() > n + 1 && token.compare(0, n, name) == 0 && token[n] == '(' &&
           token.back() == ')';
  };
  if (is_call("iota")) {
    const auto args = GeneratorArgs(token, 4);
    if (args.empty() || args.size() > 3) Fail("iota(count[, start[, step]])");
    const uint64_t count = ParseU64(args[0]);
    if (IsFloat(type)) {
      const double start = args.size() > 1 ? ParseDouble(args[1]) : 0.0;
      const double step = args.size() > 2 ? ParseDouble(args[2]) : 1.0;
      for (uint64_t i = 0; i < count; ++i) {
        AppendFloat(out, type, start + static_cast<double>(i) * step);
      }
    } else {
      const uint64_t start = args.size() > 1 ? ParseU64(args[1]) : 0;
      const uint64_t step = args.size() > 2 ? ParseU64(args[2]) : 1;
      for (uint64_t i = 0; i < count; ++i) AppendRaw(out, start + i * step, SizeOf(type));
    }
    return count;
  }
  if (is_call("fill")) {
    const auto args = GeneratorArgs(token, 4);
    if (args.size() != 2) Fail("fill(count, value)");
    const uint64_t count = ParseU64(args[0]);
    for (uint64_t i = 0; i < count; ++i) AppendLiteral(out, type, args[1]);
    return count;
  }
  if (is_call("random")) {
    const auto args = GeneratorArgs(token, 6);
    if (args.size() != 4) Fail("random(count, seed, lo, hi)");
    const uint64_t count = ParseU64(args[0]);
    uint64_t state = ParseU64(args[1]);
    if (IsFloat(type)) {
      const double lo = ParseDouble(args[2]);
      const double hi = ParseDouble(args[3]);
      for (uint64_t i = 0; i < count; ++i) {
        const double unit = static_cast<double>(SplitMix64(state) >> 11) * 0x1.0p-53;
        AppendFloat(out, type, lo + (hi - lo) * unit);
      }
    } else {
      const uint64_t lo = ParseU64(args[2]);
      const uint64_t range = ParseU64(args[3]) - lo + 1;  // 0 means the full 64-bit range
      for (uint64_t i = 0; i < count; ++i) {
        const uint64_t next = SplitMix64(state);
        AppendRaw(out, range == 0 ? next : lo + next % range, SizeOf(type));
      }
    }
    return count;
  }
  AppendLiteral(out, type, token);
  return 1;
}

Dim3 ParseDim3(const std::string& token) {
  Dim3 dim;
  uint32_t* fields[3] = {&dim.x, &dim.y, &dim.z};
  std::stringstream stream(token);
  std::string part;
  int i = 0;
  while (std::getline(stream, part, 'x')) {
    if (i == 3) Fail("shape '" + token + "' has more than 3 dimensions");
    *fields[i++] = static_cast<uint32_t>(ParseU64(part));
  }
  if (i == 0) Fail("bad shape '" + token + "'");
  return dim;
}

// The byte image being written by chunk lines: a buffer, the push constants, or an expectation.
struct Section {
  enum Kind { kNone, kPush, kBuffer, kExpect } kind = kNone;
  size_t cursor = 0;
};

size_t AlignUp(size_t value, size_t alignment) { return (value + alignment - 1) / alignment * alignment; }

void WriteAt(std::vector<uint8_t>& image, size_t offset, const std::vector<uint8_t>& bytes) {
  if (image.size() < offset + bytes.size()) image.resize(offset + bytes.size());
  std::memcpy(image.data() + offset, bytes.data(), bytes.size());
}

}  // namespace

size_t SizeOf(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8:
    case ScalarType::kUint8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUint16:
    case ScalarType::kFloat16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUint32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kInt64:
    case ScalarType::kUint64:
    case ScalarType::kFloat64:
      return 8;
  }
  return 0;
}

bool IsFloat(ScalarType type) {
  return type == ScalarType::kFloat16 || type == ScalarType::kFloat32 ||
         type == ScalarType::kFloat64;
}

const char* NameOf(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8: return "int8";
    case ScalarType::kUint8: return "uint8";
    case ScalarType::kInt16: return "int16";
    case ScalarType::kUint16: return "uint16";
    case ScalarType::kInt32: return "int32";
    case ScalarType::kUint32: return "uint32";
    case ScalarType::kInt64: return "int64";
    case ScalarType::kUint64: return "uint64";
    case ScalarType::kFloat16: return "half";
    case ScalarType::kFloat32: return "float";
    case ScalarType::kFloat64: return "double";
  }
  return "?";
}

uint64_t SplitMix64(uint64_t& state) {
  state += 0x9e3779b97f4a7c15ull;
  uint64_t z = state;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
  return z ^ (z >> 31);
}

// Round to nearest even; every step below is exact in double, so there is a single rounding.
uint16_t DoubleToHalf(double value) {
  const uint16_t sign = std::signbit(value) ? 0x8000 : 0;
  if (std::isnan(value)) return sign | 0x7e00;
  const double magnitude = std::fabs(value);
  if (magnitude >= 65520.0) return sign | 0x7c00;  // 65520 is the midpoint that rounds to inf
  if (magnitude < 0x1.0p-14) {
    return static_cast<uint16_t>(sign | static_cast<uint16_t>(std::nearbyint(magnitude * 0x1.0p24)));
  }
  int exponent = 0;
  const double mantissa = std::frexp(magnitude, &exponent);  // magnitude = mantissa * 2^exponent
  --exponent;                                                  // now 1 <= significand < 2
  double fraction = std::nearbyint((mantissa * 2.0 - 1.0) * 1024.0);
  if (fraction == 1024.0) {
    fraction = 0;
    ++exponent;
  }
  return static_cast<uint16_t>(sign | ((exponent + 15) << 10) | static_cast<uint16_t>(fraction));
}

double HalfToDouble(uint16_t bits) {
  const double sign = (bits & 0x8000) ? -1.0 : 1.0;
  const int exponent = (bits >> 10) & 0x1f;
  const int fraction = bits & 0x3ff;
  if (exponent == 0x1f) {
    return fraction ? std::numeric_limits<double>::quiet_NaN()
                    : sign * std::numeric_limits<double>::infinity();
  }
  if (exponent == 0) return sign * std::ldexp(fraction, -24);
  return sign * std::ldexp(1024 + fraction, exponent - 25);
}

std::optional<Case> ParseCase(const std::string& path, const std::string& text,
                              std::string& error) {
  Case result;
  result.path = path;
  std::vector<std::string> lines;
  {
    std::stringstream stream(text);
    std::string line;
    while (std::getline(stream, line)) lines.push_back(line);
  }
  Section section;
  bool in_description = true;
  bool has_dispatch = false;
  size_t line_index = 0;
  try {
    for (; line_index < lines.size(); ++line_index) {
      const std::string line = Trim(lines[line_index]);
      if (line.empty()) {
        if (!result.description.empty()) in_description = false;
        continue;
      }
      if (line[0] == '#') {
        if (in_description) {
          if (!result.description.empty()) result.description += ' ';
          result.description += Trim(line.substr(1));
        }
        continue;
      }
      in_description = false;
      const std::vector<std::string> tokens = Tokenize(line);
      const std::string& word = tokens[0];
      auto need = [&](size_t n) {
        if (tokens.size() < n) Fail("'" + word + "' needs " + std::to_string(n - 1) + " argument(s)");
      };

      if (word == "shader") {
        need(2);
        if (tokens[1] == "glsl") {
          result.language = ShaderLanguage::kGlsl;
        } else if (tokens[1] == "spvasm") {
          result.language = ShaderLanguage::kSpirvAssembly;
        } else {
          Fail("shader language must be glsl or spvasm");
        }
        bool closed = false;
        for (++line_index; line_index < lines.size(); ++line_index) {
          if (Trim(lines[line_index]) == "end shader") {
            closed = true;
            break;
          }
          result.source += lines[line_index];
          result.source += '\n';
        }
        if (!closed) Fail("shader block without 'end shader'");
        section = {};
        continue;
      }
      if (word == "require") {
        for (size_t i = 1; i < tokens.size(); ++i) result.requires_features.push_back(tokens[i]);
        section = {};
        continue;
      }
      if (word == "vksim_only") {
        need(2);
        result.vksim_only_reason = JoinFrom(tokens, 1);
        continue;
      }
      if (word == "skip_on") {
        need(3);
        result.skips.push_back({tokens[1], JoinFrom(tokens, 2)});
        continue;
      }
      if (word == "target") {
        need(2);
        result.target_env = tokens[1];
        continue;
      }
      if (word == "entry") {
        need(2);
        result.entry_point = tokens[1];
        continue;
      }
      if (word == "dispatch") {
        need(2);
        result.dispatch.x = static_cast<uint32_t>(ParseU64(tokens[1]));
        if (tokens.size() > 2) result.dispatch.y = static_cast<uint32_t>(ParseU64(tokens[2]));
        if (tokens.size() > 3) result.dispatch.z = static_cast<uint32_t>(ParseU64(tokens[3]));
        has_dispatch = true;
        continue;
      }
      if (word == "shapes") {
        need(2);
        for (size_t i = 1; i < tokens.size(); ++i) result.shapes.push_back(ParseDim3(tokens[i]));
        continue;
      }
      if (word == "invocations") {
        need(2);
        result.invocations = static_cast<uint32_t>(ParseU64(tokens[1]));
        continue;
      }
      if (word == "spec") {
        need(4);
        const auto type = TypeFromName(tokens[2]);
        if (!type) Fail("unknown type '" + tokens[2] + "'");
        SpecConstant spec;
        spec.id = static_cast<uint32_t>(ParseU64(tokens[1]));
        AppendLiteral(spec.bytes, *type, tokens[3]);
        result.spec_constants.push_back(std::move(spec));
        continue;
      }
      if (word == "push") {
        section = {Section::kPush, result.push_constants.size()};
        continue;
      }
      if (word == "buffer") {
        need(3);
        BufferSpec buffer;
        buffer.binding = static_cast<uint32_t>(ParseU64(tokens[1]));
        if (tokens[2] == "storage") {
          buffer.kind = BufferKind::kStorage;
        } else if (tokens[2] == "uniform") {
          buffer.kind = BufferKind::kUniform;
        } else {
          Fail("buffer kind must be storage or uniform");
        }
        for (size_t i = 3; i < tokens.size(); ++i) {
          if (tokens[i].rfind("size=", 0) == 0) {
            buffer.size = ParseU64(tokens[i].substr(5));
          } else {
            Fail("unknown buffer option '" + tokens[i] + "'");
          }
        }
        for (const auto& other : result.buffers) {
          if (other.binding == buffer.binding) Fail("binding declared twice");
        }
        result.buffers.push_back(std::move(buffer));
        section = {Section::kBuffer, 0};
        continue;
      }
      if (word == "expect") {
        need(2);
        ExpectBlock block;
        block.binding = static_cast<uint32_t>(ParseU64(tokens[1]));
        for (size_t i = 2; i < tokens.size(); ++i) {
          if (tokens[i].rfind("subgroup_size=", 0) == 0) {
            block.subgroup_size = static_cast<uint32_t>(ParseU64(tokens[i].substr(14)));
          } else if (tokens[i].rfind("shape=", 0) == 0) {
            block.shape = ParseDim3(tokens[i].substr(6));
          } else {
            Fail("unknown expect option '" + tokens[i] + "'");
          }
        }
        result.expects.push_back(std::move(block));
        section = {Section::kExpect, 0};
        continue;
      }

      // Chunk lines.
      if (section.kind == Section::kNone) Fail("unknown directive '" + word + "'");
      if (word == "pad" || word == "skip" || word == "at") {
        need(2);
        const size_t amount = ParseU64(tokens[1]);
        section.cursor = word == "at" ? amount : section.cursor + amount;
        if (section.kind == Section::kPush && result.push_constants.size() < section.cursor) {
          result.push_constants.resize(section.cursor);
        }
        if (section.kind == Section::kBuffer && result.buffers.back().initial.size() < section.cursor) {
          result.buffers.back().initial.resize(section.cursor);
        }
        continue;
      }
      if (word == "address") {
        need(2);
        if (section.kind == Section::kExpect) Fail("'address' belongs in push or buffer data");
        AddressPatch patch;
        section.cursor = AlignUp(section.cursor, 8);
        patch.offset = section.cursor;
        patch.target_binding = static_cast<uint32_t>(ParseU64(tokens[1]));
        patch.target_offset = tokens.size() > 2 ? ParseU64(tokens[2]) : 0;
        const std::vector<uint8_t> placeholder(8, 0);
        if (section.kind == Section::kPush) {
          WriteAt(result.push_constants, section.cursor, placeholder);
        } else {
          patch.in_buffer = result.buffers.back().binding;
          WriteAt(result.buffers.back().initial, section.cursor, placeholder);
        }
        result.address_patches.push_back(patch);
        section.cursor += 8;
        continue;
      }
      const auto type = TypeFromName(word);
      if (!type) Fail("unknown directive or type '" + word + "'");
      Tolerance tolerance;
      std::vector<uint8_t> bytes;
      size_t count = 0;
      for (size_t i = 1; i < tokens.size(); ++i) {
        const std::string& token = tokens[i];
        if (token.rfind("ulp=", 0) == 0) {
          tolerance.ulp = ParseDouble(token.substr(4));
        } else if (token.rfind("abs=", 0) == 0) {
          tolerance.abs = ParseDouble(token.substr(4));
        } else {
          count += AppendValues(bytes, *type, token);
        }
      }
      if ((tolerance.ulp != 0 || tolerance.abs != 0) &&
          (section.kind != Section::kExpect || !IsFloat(*type))) {
        Fail("tolerances apply only to float expectations");
      }
      section.cursor = AlignUp(section.cursor, SizeOf(*type));
      switch (section.kind) {
        case Section::kPush:
          WriteAt(result.push_constants, section.cursor, bytes);
          break;
        case Section::kBuffer:
          WriteAt(result.buffers.back().initial, section.cursor, bytes);
          break;
        case Section::kExpect:
          result.expects.back().chunks.push_back({section.cursor, *type, count, bytes, tolerance});
          break;
        case Section::kNone:
          break;
      }
      section.cursor += bytes.size();
    }
    if (result.source.empty()) Fail("no shader block");
    if (!result.shapes.empty() && !result.invocations && !has_dispatch) {
      Fail("'shapes' needs 'invocations' or 'dispatch'");
    }
    if (result.shapes.empty() && !has_dispatch) Fail("no 'dispatch'");
    if (result.expects.empty()) Fail("a case without expectations cannot fail");
    for (auto& buffer : result.buffers) {
      if (buffer.size < buffer.initial.size()) {
        if (buffer.size != 0) Fail("buffer data exceeds its size=");
        buffer.size = buffer.initial.size();
      }
      buffer.initial.resize(buffer.size);
    }
    for (const auto& patch : result.address_patches) {
      bool found = false;
      for (const auto& buffer : result.buffers) found |= buffer.binding == patch.target_binding;
      if (!found) Fail("address of binding " + std::to_string(patch.target_binding) + ", which has no buffer");
    }
    for (const auto& block : result.expects) {
      bool found = false;
      for (const auto& buffer : result.buffers) found |= buffer.binding == block.binding;
      if (!found) Fail("expect names binding " + std::to_string(block.binding) + " with no buffer");
    }
  } catch (const ParseError& e) {
    error = path + ":" + std::to_string(line_index + 1) + ": " + e.message;
    return std::nullopt;
  }
  return result;
}

}  // namespace vksim::cases
