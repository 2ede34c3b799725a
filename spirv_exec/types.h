// The module's types as the decoder needs them: what each type is, how its values sit in
// registers (a list of scalar leaves), and how they sit in memory. Memory layouts come from
// the decorations (Offset, ArrayStride, MatrixStride, RowMajor) where the module gives them
// (buffers: std140, std430, scalar), and from a natural packing otherwise (function,
// private and workgroup variables, which the application never sees).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "spirv_exec/module.h"
#include "spirv_exec/program_internal.h"

namespace vksim::spirv_exec {

// The most scalars one value may hold in registers (a whole array or struct loaded at once):
// each lane keeps its own copy, so a value past this would take megabytes per warp. Arrays of
// any length live in memory (buffers, workgroup, private and function variables) and are
// reached element by element through access chains; only a value of such a type in a register
// (a load or store of the whole array, a composite, a phi, a call argument) is refused, naming
// this limit.
constexpr uint64_t kMaxRegisterLeaves = uint64_t{1} << 16;

enum class TypeClass : uint8_t {
  kVoid, kBool, kInt, kFloat, kVector, kMatrix, kArray, kRuntimeArray, kStruct, kPointer,
  kFunction, kOpaque,
};

// What an opaque type is: images, samplers and sampled images have register values (the
// texture unit's objects, select_image.cpp); other opaque types have none.
enum class OpaqueKind : uint8_t { kOther, kImage, kSampler, kSampledImage };

// OpTypeImage's operands (SPIR-V 3.38.6); `dim` is a spv::Dim.
struct ImageTypeInfo {
  uint32_t dim = 0;
  uint32_t depth = 0;    // 0 no depth, 1 depth, 2 unknown
  bool arrayed = false;
  bool multisampled = false;
  uint32_t sampled = 0;  // 1: used with a sampler, 2: storage (read/write)
  uint32_t format = 0;   // spv::ImageFormat
  uint32_t sampled_type = 0;
};

struct Type {
  TypeClass cls = TypeClass::kOpaque;
  OpaqueKind opaque = OpaqueKind::kOther;
  ImageTypeInfo image;       // kImage (kSampledImage: `element` is the image type)
  uint32_t width = 0;        // bits: int, float
  bool is_signed = false;
  uint32_t element = 0;      // vector/matrix/array element, pointer pointee
  uint32_t count = 0;        // vector components, matrix columns, array length
  std::vector<uint32_t> members;
  uint32_t storage = 0;      // pointer storage class
  uint32_t array_stride = 0; // ArrayStride decoration (arrays, runtime arrays, pointers)
  bool is_block = false;     // Block or BufferBlock
  bool is_buffer_block = false;
  RegLayout regs;            // register leaves
  // Scalars a value of this type holds in registers; past kMaxRegisterLeaves the type has no
  // register form (regs stays empty) and may live only in memory (see types.cpp).
  uint64_t register_leaves = 0;
  bool HasRegisterForm() const { return register_leaves <= kMaxRegisterLeaves; }
};

// Memory layout context inherited from a struct member (matrices) or a matrix (its columns).
struct LayoutContext {
  uint32_t matrix_stride = 0;
  bool row_major = false;
  uint32_t component_stride = 0;  // a column of a row-major matrix: bytes between components
};

class TypeTable {
 public:
  // Builds every type of `module`; returns an error (empty on success).
  std::string Build(const Module& module);

  const Type& Get(uint32_t id) const { return types_[id]; }
  bool IsType(uint32_t id) const { return id < types_.size() && is_type_[id]; }

  // The scalar type at the bottom of vectors/matrices (bool, int or float).
  const Type& Scalar(uint32_t id) const;
  uint32_t ScalarId(uint32_t id) const;
  // Components of a scalar or vector (1 for scalars).
  uint32_t Components(uint32_t id) const;

  // Size and alignment of `id` in memory under `ctx`; natural when undecorated.
  uint64_t MemSize(uint32_t id, const LayoutContext& ctx = {}) const;
  uint32_t MemAlign(uint32_t id) const;
  uint64_t ElementStride(uint32_t array_id) const;  // arrays and runtime arrays
  uint64_t MemberOffset(uint32_t struct_id, uint32_t member) const;
  LayoutContext MemberContext(uint32_t struct_id, uint32_t member) const;

  // Leaves of a value of type `id` placed at memory offset `base`, appended to `out` with
  // register prefixes starting at `reg_base`.
  void AppendMemLeaves(uint32_t id, const LayoutContext& ctx, uint64_t base, uint32_t reg_base,
                       std::vector<MemLeaf>& out) const;

  std::string Describe(uint32_t id) const;
  // Why a value of type `id` cannot be held in registers (the type and the limit).
  std::string RegisterLimitMessage(uint32_t id) const;

 private:
  const Module* module_ = nullptr;
  std::vector<Type> types_;
  std::vector<bool> is_type_;
};

}  // namespace vksim::spirv_exec
