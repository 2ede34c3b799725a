// The parsers of vksim-run's argument languages (run_spec.h).
#include "tools/run/run_spec.h"

#include <charconv>
#include <cinttypes>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <limits>
#include <random>

namespace vksim::run {
namespace {

constexpr ElementType kAllTypes[] = {ElementType::kU8,  ElementType::kU16, ElementType::kU32, ElementType::kU64,
                                     ElementType::kI8,  ElementType::kI16, ElementType::kI32, ElementType::kI64,
                                     ElementType::kF32, ElementType::kF64};

bool IsFloat(ElementType t) { return t == ElementType::kF32 || t == ElementType::kF64; }
bool IsSigned(ElementType t) {
  return t == ElementType::kI8 || t == ElementType::kI16 || t == ElementType::kI32 || t == ElementType::kI64;
}

std::vector<std::string_view> Split(std::string_view text, char separator) {
  std::vector<std::string_view> parts;
  size_t start = 0;
  for (;;) {
    const size_t end = text.find(separator, start);
    parts.push_back(text.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (end == std::string_view::npos) return parts;
    start = end + 1;
  }
}

std::optional<uint64_t> ParseUnsigned(std::string_view text) {
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    text.remove_prefix(2);
    base = 16;
  }
  uint64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v, base);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

std::optional<int64_t> ParseSigned(std::string_view text) {
  int64_t v = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (text.empty() || ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
  return v;
}

// Appends `text` as one element of `type`; false (with `error`) when it is not one.
bool AppendValue(std::string_view text, ElementType type, std::vector<std::byte>& out, std::string& error) {
  const uint32_t bytes = ElementBytes(type);
  uint64_t bits = 0;
  if (IsFloat(type)) {
    const std::string s(text);
    char* end = nullptr;
    const double d = std::strtod(s.c_str(), &end);
    if (s.empty() || end != s.c_str() + s.size()) {
      error = "'" + s + "' is not a number (" + std::string(ElementTypeName(type)) + ")";
      return false;
    }
    if (type == ElementType::kF32) {
      const float f = static_cast<float>(d);
      uint32_t b = 0;
      std::memcpy(&b, &f, 4);
      bits = b;
    } else {
      std::memcpy(&bits, &d, 8);
    }
  } else if (IsSigned(type)) {
    const std::optional<int64_t> v = ParseSigned(text);
    const int64_t lo = bytes == 8 ? std::numeric_limits<int64_t>::min() : -(int64_t{1} << (8 * bytes - 1));
    const int64_t hi = bytes == 8 ? std::numeric_limits<int64_t>::max() : (int64_t{1} << (8 * bytes - 1)) - 1;
    if (!v || *v < lo || *v > hi) {
      error = "'" + std::string(text) + "' is not a " + std::string(ElementTypeName(type)) + " value";
      return false;
    }
    bits = static_cast<uint64_t>(*v);
  } else {
    const std::optional<uint64_t> v = ParseUnsigned(text);
    if (!v || (bytes < 8 && *v >> (8 * bytes) != 0)) {
      error = "'" + std::string(text) + "' is not a " + std::string(ElementTypeName(type)) + " value";
      return false;
    }
    bits = *v;
  }
  for (uint32_t b = 0; b < bytes; ++b) out.push_back(static_cast<std::byte>((bits >> (8 * b)) & 0xff));
  return true;
}

}  // namespace

std::optional<ElementType> ParseElementType(std::string_view name) {
  for (ElementType t : kAllTypes) {
    if (ElementTypeName(t) == name) return t;
  }
  return std::nullopt;
}

uint32_t ElementBytes(ElementType type) {
  switch (type) {
    case ElementType::kU8: case ElementType::kI8: return 1;
    case ElementType::kU16: case ElementType::kI16: return 2;
    case ElementType::kU32: case ElementType::kI32: case ElementType::kF32: return 4;
    case ElementType::kU64: case ElementType::kI64: case ElementType::kF64: return 8;
  }
  return 4;
}

std::string_view ElementTypeName(ElementType type) {
  switch (type) {
    case ElementType::kU8: return "u8";
    case ElementType::kU16: return "u16";
    case ElementType::kU32: return "u32";
    case ElementType::kU64: return "u64";
    case ElementType::kI8: return "i8";
    case ElementType::kI16: return "i16";
    case ElementType::kI32: return "i32";
    case ElementType::kI64: return "i64";
    case ElementType::kF32: return "f32";
    case ElementType::kF64: return "f64";
  }
  return "?";
}

std::optional<BufferSpec> ParseBufferSpec(std::string_view text, std::string& error) {
  BufferSpec spec;
  bool has_binding = false, has_pattern = false;
  const std::string where = "--buffer '" + std::string(text) + "': ";
  for (std::string_view item : Split(text, ',')) {
    if (item == "uniform") { spec.kind = BufferKind::kUniform; continue; }
    if (item == "print") { spec.print = true; continue; }
    const size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      error = where + "'" + std::string(item) + "' is not key=value (keys: set, binding, pattern, type, count, " +
              "value, seed, file, out; flags: uniform, print)";
      return std::nullopt;
    }
    const std::string_view key = item.substr(0, eq), value = item.substr(eq + 1);
    auto number = [&](uint64_t limit) -> std::optional<uint64_t> {
      const std::optional<uint64_t> v = ParseUnsigned(value);
      if (!v || *v > limit) {
        error = where + std::string(key) + " must be an integer up to " + std::to_string(limit) + ", not '" +
                std::string(value) + "'";
        return std::nullopt;
      }
      return v;
    };
    if (key == "set") {
      const auto v = number(7);
      if (!v) return std::nullopt;
      spec.set = static_cast<uint32_t>(*v);
    } else if (key == "binding") {
      const auto v = number(std::numeric_limits<uint32_t>::max());
      if (!v) return std::nullopt;
      spec.binding = static_cast<uint32_t>(*v);
      has_binding = true;
    } else if (key == "count") {
      const auto v = number(uint64_t{1} << 31);
      if (!v) return std::nullopt;
      spec.count = *v;
    } else if (key == "seed") {
      const auto v = number(std::numeric_limits<uint64_t>::max());
      if (!v) return std::nullopt;
      spec.seed = *v;
    } else if (key == "type") {
      const std::optional<ElementType> t = ParseElementType(value);
      if (!t) {
        error = where + "unknown type '" + std::string(value) + "' (u8, u16, u32, u64, i8, i16, i32, i64, f32, f64)";
        return std::nullopt;
      }
      spec.type = *t;
    } else if (key == "pattern") {
      has_pattern = true;
      if (value == "zero") spec.pattern = BufferPattern::kZero;
      else if (value == "iota") spec.pattern = BufferPattern::kIota;
      else if (value == "fill") spec.pattern = BufferPattern::kFill;
      else if (value == "random") spec.pattern = BufferPattern::kRandom;
      else {
        error = where + "unknown pattern '" + std::string(value) + "' (zero, iota, fill, random; or file=PATH)";
        return std::nullopt;
      }
    } else if (key == "value") {
      spec.value = std::string(value);
    } else if (key == "file") {
      spec.file = std::string(value);
      spec.pattern = BufferPattern::kFile;
      if (has_pattern) {
        error = where + "give either pattern= or file=, not both";
        return std::nullopt;
      }
      has_pattern = true;
    } else if (key == "out") {
      spec.out = std::string(value);
    } else {
      error = where + "unknown key '" + std::string(key) + "'";
      return std::nullopt;
    }
  }
  if (!has_binding) {
    error = where + "binding= is missing";
    return std::nullopt;
  }
  if (spec.pattern != BufferPattern::kFile && !spec.count) {
    error = where + "count= (elements) is missing";
    return std::nullopt;
  }
  if (spec.count && *spec.count == 0) {
    error = where + "count must be at least 1 (Vulkan buffers are never empty)";
    return std::nullopt;
  }
  std::vector<std::byte> probe;
  if (spec.pattern == BufferPattern::kFill && !AppendValue(spec.value, spec.type, probe, error)) {
    error = where + "value " + error;
    return std::nullopt;
  }
  return spec;
}

std::optional<std::vector<std::byte>> ParseTypedValues(std::string_view text, std::string& error) {
  const size_t colon = text.find(':');
  if (colon == std::string_view::npos) {
    error = "'" + std::string(text) + "' is not TYPE:V1,V2,... (e.g. u32:1,2,3)";
    return std::nullopt;
  }
  const std::optional<ElementType> type = ParseElementType(text.substr(0, colon));
  if (!type) {
    error = "unknown type '" + std::string(text.substr(0, colon)) + "' in '" + std::string(text) + "'";
    return std::nullopt;
  }
  std::vector<std::byte> bytes;
  for (std::string_view v : Split(text.substr(colon + 1), ',')) {
    if (!AppendValue(v, *type, bytes, error)) return std::nullopt;
  }
  return bytes;
}

std::optional<SpecializationSpec> ParseSpecialization(std::string_view text, std::string& error) {
  const size_t eq = text.find('=');
  const std::optional<uint64_t> id = eq == std::string_view::npos ? std::nullopt : ParseUnsigned(text.substr(0, eq));
  if (!id || *id > std::numeric_limits<uint32_t>::max()) {
    error = "--spec '" + std::string(text) + "' is not ID=VALUE or ID=TYPE:VALUE";
    return std::nullopt;
  }
  std::string_view value = text.substr(eq + 1);
  SpecializationSpec spec;
  spec.id = static_cast<uint32_t>(*id);
  std::string typed = value.find(':') == std::string_view::npos ? "u32:" + std::string(value) : std::string(value);
  std::optional<std::vector<std::byte>> bytes = ParseTypedValues(typed, error);
  if (!bytes) {
    error = "--spec '" + std::string(text) + "': " + error;
    return std::nullopt;
  }
  spec.bytes = std::move(*bytes);
  return spec;
}

std::optional<simt::Dim3> ParseDim3(std::string_view text, std::string& error) {
  const std::vector<std::string_view> parts = Split(text, ',');
  uint32_t v[3] = {1, 1, 1};
  if (parts.size() > 3) {
    error = "'" + std::string(text) + "' has more than three sizes";
    return std::nullopt;
  }
  for (size_t i = 0; i < parts.size(); ++i) {
    const std::optional<uint64_t> n = ParseUnsigned(parts[i]);
    if (!n || *n == 0 || *n > std::numeric_limits<uint32_t>::max()) {
      error = "'" + std::string(text) + "': sizes are positive integers, X[,Y[,Z]]";
      return std::nullopt;
    }
    v[i] = static_cast<uint32_t>(*n);
  }
  return simt::Dim3{v[0], v[1], v[2]};
}

std::optional<std::vector<std::byte>> MakeBufferContents(const BufferSpec& spec, std::string& error) {
  const uint32_t size = ElementBytes(spec.type);
  std::vector<std::byte> bytes;
  if (spec.pattern == BufferPattern::kFile) {
    std::ifstream file(spec.file, std::ios::binary);
    if (!file) {
      error = "binding " + std::to_string(spec.binding) + ": cannot read '" + spec.file + "': " + std::strerror(errno);
      return std::nullopt;
    }
    std::vector<char> data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
    bytes.resize(data.size());
    std::memcpy(bytes.data(), data.data(), data.size());
    if (spec.count) bytes.resize(*spec.count * size);
    if (bytes.empty()) {
      error = "binding " + std::to_string(spec.binding) + ": '" + spec.file + "' is empty (Vulkan buffers are never empty)";
      return std::nullopt;
    }
    return bytes;
  }
  const uint64_t count = *spec.count;
  bytes.reserve(count * size);
  std::mt19937_64 random(spec.seed);
  for (uint64_t i = 0; i < count; ++i) {
    std::string value;
    switch (spec.pattern) {
      case BufferPattern::kZero: value = "0"; break;
      case BufferPattern::kIota: value = std::to_string(i); break;
      case BufferPattern::kFill: value = spec.value; break;
      case BufferPattern::kRandom: {
        const uint64_t r = random();
        if (IsFloat(spec.type)) {
          char text[64];
          std::snprintf(text, sizeof text, "%.17g", static_cast<double>(r >> 11) * 0x1.0p-53);
          value = text;
        } else {
          for (uint32_t b = 0; b < size; ++b) bytes.push_back(static_cast<std::byte>((r >> (8 * b)) & 0xff));
          continue;
        }
        break;
      }
      case BufferPattern::kFile: break;
    }
    if (!AppendValue(value, spec.type, bytes, error)) {
      error = "binding " + std::to_string(spec.binding) + ": element " + std::to_string(i) + ": " + error;
      return std::nullopt;
    }
  }
  return bytes;
}

std::string FormatElements(const std::vector<std::byte>& bytes, ElementType type) {
  const uint32_t size = ElementBytes(type);
  std::string out;
  const size_t count = bytes.size() / size;
  for (size_t i = 0; i < count; ++i) {
    if (i % 8 == 0) out += (i == 0 ? "" : "\n") + std::to_string(i) + ":";
    uint64_t bits = 0;
    std::memcpy(&bits, bytes.data() + i * size, size);
    char text[64];
    switch (type) {
      case ElementType::kU8: case ElementType::kU16: case ElementType::kU32: case ElementType::kU64:
        std::snprintf(text, sizeof text, " %" PRIu64, bits);
        break;
      case ElementType::kI8: std::snprintf(text, sizeof text, " %d", static_cast<int8_t>(bits)); break;
      case ElementType::kI16: std::snprintf(text, sizeof text, " %d", static_cast<int16_t>(bits)); break;
      case ElementType::kI32: std::snprintf(text, sizeof text, " %d", static_cast<int32_t>(bits)); break;
      case ElementType::kI64: std::snprintf(text, sizeof text, " %" PRId64, static_cast<int64_t>(bits)); break;
      case ElementType::kF32: {
        float f = 0;
        std::memcpy(&f, &bits, 4);
        std::snprintf(text, sizeof text, " %.9g", static_cast<double>(f));
        break;
      }
      case ElementType::kF64: {
        double d = 0;
        std::memcpy(&d, &bits, 8);
        std::snprintf(text, sizeof text, " %.17g", d);
        break;
      }
    }
    out += text;
  }
  return out + "\n";
}

}  // namespace vksim::run
