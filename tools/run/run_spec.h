// What vksim-run is asked to do, parsed from its command line's small languages: buffers
// (`--buffer binding=0,pattern=iota,type=u32,count=1024,out=result.bin`), push constants
// (`--push u32:1,2,3`), specialization constants (`--spec 0=64`) and sizes (`--groups 4,2`).
// Each parser returns an error naming the offending text and what was expected, so a typo never
// runs a shader on wrong inputs.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "simt/dim3.h"

namespace vksim::run {

enum class ElementType : uint8_t { kU8, kU16, kU32, kU64, kI8, kI16, kI32, kI64, kF32, kF64 };

std::optional<ElementType> ParseElementType(std::string_view name);
uint32_t ElementBytes(ElementType type);
std::string_view ElementTypeName(ElementType type);

enum class BufferPattern : uint8_t {
  kZero,    // every byte 0
  kIota,    // element i holds i
  kFill,    // every element holds `value`
  kRandom,  // a fixed pseudo-random sequence from `seed` (integers: any bits; floats: [0, 1))
  kFile,    // the bytes of `file` (padded with zeros, or cut, to `count` elements when given)
};

enum class BufferKind : uint8_t { kStorage, kUniform };

struct BufferSpec {
  uint32_t set = 0;
  uint32_t binding = 0;
  BufferKind kind = BufferKind::kStorage;
  BufferPattern pattern = BufferPattern::kZero;
  ElementType type = ElementType::kU32;
  std::optional<uint64_t> count;  // elements; required unless pattern is kFile
  std::string value = "0";        // kFill
  uint64_t seed = 1;              // kRandom
  std::string file;               // kFile
  std::string out;                // write the buffer here after the dispatch
  bool print = false;             // print the buffer's elements after the dispatch
};

// Parses one --buffer argument; on error returns nullopt and sets `error`.
std::optional<BufferSpec> ParseBufferSpec(std::string_view text, std::string& error);

// Parses "TYPE:V1,V2,..." into little-endian bytes (push constants).
std::optional<std::vector<std::byte>> ParseTypedValues(std::string_view text, std::string& error);

// Parses "ID=VALUE" or "ID=TYPE:VALUE" (default type u32; bool as u32) for a specialization constant.
struct SpecializationSpec {
  uint32_t id = 0;
  std::vector<std::byte> bytes;
};
std::optional<SpecializationSpec> ParseSpecialization(std::string_view text, std::string& error);

// Parses "X[,Y[,Z]]" of positive integers.
std::optional<simt::Dim3> ParseDim3(std::string_view text, std::string& error);

// The initial bytes of a buffer (reads its file for kFile).
std::optional<std::vector<std::byte>> MakeBufferContents(const BufferSpec& spec, std::string& error);

// The elements of `bytes` as text, one line of up to 8 per row, prefixed with their index.
std::string FormatElements(const std::vector<std::byte>& bytes, ElementType type);

}  // namespace vksim::run
