// The in-memory form of one shader test case (tests/cases/<family>/<name>.case) and its parser.
// The text format is documented in tests/cases/README.md. Parsing expands every value
// generator (iota, fill, random) into bytes, so the runner only copies input images into
// buffers and compares typed expectation chunks against what the device wrote back.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace vksim::cases {

enum class ScalarType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat16,
  kFloat32,
  kFloat64,
};

size_t SizeOf(ScalarType type);
bool IsFloat(ScalarType type);
const char* NameOf(ScalarType type);

// Accepted distance between a float result and its expectation: a result passes when it is
// within `ulp` units in the last place OR within `abs` of the expected value. Both zero means
// bit-exact (any NaN still matches any NaN).
struct Tolerance {
  double ulp = 0;
  double abs = 0;
};

// One typed run of expected values, placed at a byte offset of a buffer.
struct ExpectChunk {
  size_t offset = 0;
  ScalarType type = ScalarType::kUint32;
  size_t count = 0;
  std::vector<uint8_t> bytes;  // count * SizeOf(type) encoded expected values
  Tolerance tolerance;
};

struct Dim3 {
  uint32_t x = 1, y = 1, z = 1;
  uint32_t Product() const { return x * y * z; }
};

// Expectations for one buffer; a block with `subgroup_size` (or `shape`) set applies only when
// the device runs that subgroup size (or the test instance uses that workgroup shape).
struct ExpectBlock {
  uint32_t binding = 0;
  std::optional<uint32_t> subgroup_size;
  std::optional<Dim3> shape;
  std::vector<ExpectChunk> chunks;
};

enum class BufferKind { kStorage, kUniform };

struct BufferSpec {
  uint32_t binding = 0;
  BufferKind kind = BufferKind::kStorage;
  std::vector<uint8_t> initial;  // zero-extended to `size`
  size_t size = 0;
};

// `address <binding> [offset]` chunk lines: the 64-bit device address of another buffer (plus
// an offset), written into the push constants or a buffer once the buffers exist.
struct AddressPatch {
  std::optional<uint32_t> in_buffer;  // binding holding the pointer; nullopt: push constants
  size_t offset = 0;                  // where the pointer goes
  uint32_t target_binding = 0;
  uint64_t target_offset = 0;
};

struct SpecConstant {
  uint32_t id = 0;
  std::vector<uint8_t> bytes;
};

enum class ShaderLanguage { kGlsl, kSpirvAssembly };

struct SkipRule {
  std::string driver;  // "lavapipe", "vksim" or "other"
  std::string reason;
};

struct Case {
  std::string family;  // folder name
  std::string name;    // file name without .case
  std::string path;
  std::string description;  // the opening comment paragraph
  ShaderLanguage language = ShaderLanguage::kGlsl;
  std::string source;
  std::string target_env = "vulkan1.2";
  std::string entry_point = "main";
  std::vector<std::string> requires_features;
  std::optional<std::string> vksim_only_reason;
  std::vector<SkipRule> skips;
  Dim3 dispatch;
  // When `shapes` is set the test runs once per shape, passing the shape as specialization
  // constants 0, 1, 2 (local_size_x_id/y_id/z_id) and dispatching `invocations / shape` groups
  // along x (or `dispatch` unchanged when `invocations` is absent).
  std::vector<Dim3> shapes;
  std::optional<uint32_t> invocations;
  std::vector<SpecConstant> spec_constants;
  std::vector<uint8_t> push_constants;
  std::vector<BufferSpec> buffers;
  std::vector<ExpectBlock> expects;
  std::vector<AddressPatch> address_patches;
};

// Parses `text` (the contents of `path`); on failure returns nullopt and sets `error` to a
// "path:line: message" diagnostic.
std::optional<Case> ParseCase(const std::string& path, const std::string& text, std::string& error);

// Half-precision helpers shared with the comparison code.
uint16_t DoubleToHalf(double value);
double HalfToDouble(uint16_t bits);

// The splitmix64 sequence behind random(); gen/caselib.py implements the same one.
uint64_t SplitMix64(uint64_t& state);

}  // namespace vksim::cases
