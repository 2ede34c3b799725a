// The translator's internal state (translate.h is the public face): one Translator writes one
// kernel. Every SPIR-V value becomes a list of PTX registers, one per scalar of its flattened
// type (vectors, matrices, structs and arrays held in registers are their scalars in order);
// a pointer is a state space, a base (register or symbol) and a constant byte offset, with
// the layout facts (matrix stride, row-major) that reading through it needs. Functions are
// inlined at each call, so the kernel is one PTX function; structured control flow becomes
// labels and branches (the executor and the hardware reconverge at immediate post-dominators),
// and OpPhi becomes copies on each incoming edge. The instruction families live in
// translate_*.cpp; each handler returns the value it defined.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "spirv_to_ptx/spirv_module.h"
#include "spirv_to_ptx/translate.h"

namespace vksim::spirv_to_ptx {

// Thrown where something cannot be translated; TranslateCompute turns it into an error.
struct Untranslatable : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class RegClass : uint8_t { kPred, kB16, kB32, kB64, kF32, kF64 };

enum class Space : uint8_t { kGlobal, kShared, kLocal, kParam };

struct Pointer {
  Space space = Space::kGlobal;
  std::string base;      // a .u64 register, or a variable's symbol
  uint64_t offset = 0;   // bytes past base
  uint32_t pointee = 0;  // type id
  bool explicit_layout = false;  // Offset/ArrayStride/MatrixStride decorations apply
  uint32_t matrix_stride = 0;    // a matrix pointee: bytes between columns (rows if row_major)
  bool row_major = false;
  uint32_t component_stride = 0;  // a vector pointee inside a row-major matrix: between components
  int descriptor_resource = -1;   // an array of descriptors not indexed yet (index in resources_)
  int resource = -1;              // the buffer it points into (index in resources_), if known
  uint32_t element = 0;           // which descriptor of that binding
  int builtin = -1;               // an Input builtin variable (spv::BuiltIn)
  std::string handle;             // an image or sampler descriptor variable: its loaded .u64 handle
  int component = -1;             // ... and the component chosen from it
};

struct Value {
  std::vector<std::string> scalars;  // registers, one per flattened scalar
  std::optional<Pointer> pointer;
};

class Translator {
 public:
  Translator(const SpirvModule& module, std::string_view entry,
             std::span<const SpecializationValue> specialization, const TranslateOptions& options);
  Translation Run();

 private:
  friend struct AluTranslator;
  // --- registers and text (translate.cpp) ---
  std::string NewReg(RegClass c);
  void Emit(const std::string& line);
  void Comment(const std::string& text);
  std::string NewLabel(const std::string& what);
  [[noreturn]] void Refuse(const SpirvInstruction& inst, const std::string& why) const;
  [[noreturn]] void Refuse(const std::string& why) const;

  // --- types ---
  // Types the translator made itself (translate_f16.cpp) have ids from kFirstSyntheticId up.
  static constexpr uint32_t kFirstSyntheticId = 0x80000000u;
  const SpirvType& Type(uint32_t id) const {
    return id >= kFirstSyntheticId ? synthetic_types_.at(id) : module_.Type(id);
  }
  uint32_t ResultType(uint32_t id) const;  // the type of a value (module or synthetic)
  void Flatten(uint32_t type, std::vector<uint32_t>* scalars) const;  // scalar type ids
  std::vector<uint32_t> ScalarTypes(uint32_t type) const;
  RegClass ClassOf(uint32_t scalar_type) const;
  static const char* RegType(RegClass c);  // ".b32"
  static const char* MovType(RegClass c);  // for mov
  std::string IntType(uint32_t scalar_type, bool is_signed) const;  // ".s32" / ".u64"
  std::string BitType(uint32_t scalar_type) const;                   // ".b32"
  std::string FloatType(uint32_t scalar_type) const;                 // ".f32"
  uint32_t ScalarWidth(uint32_t scalar_type) const;
  // 8- and 16-bit integers live zero-extended in 32-bit registers: arithmetic runs at 32 bits,
  // Wrap truncates a result back to the type's width, SignExtend widens an operand for signed
  // operations (comparisons, division, shifts right, conversions).
  bool IsNarrowInt(uint32_t scalar_type) const;
  uint32_t RegisterWidth(uint32_t scalar_type) const;  // 32 for narrow integers
  std::string Wrap(uint32_t scalar_type, const std::string& reg);
  std::string SignExtend(uint32_t scalar_type, const std::string& reg);
  std::string MemoryType(uint32_t scalar_type) const;  // ".u8", ".u32", ".f32" for ld/st
  void CheckScalar(const SpirvInstruction& inst, uint32_t scalar_type) const;

  // --- 16-bit floats (translate_f16.cpp) ---
  // A half lives in a .b16 register (RegClass::kB16), as nvcc keeps it. add/sub/mul/fma/neg/
  // abs/min/max/setp/cvt are PTX's own .f16 instructions; what PTX has no .f16 form of (div,
  // the GLSL.std.450 functions) runs on the 32-bit float type and is rounded back to half once.
  bool IsHalf(uint32_t scalar_type) const;
  bool ContainsHalf(uint32_t type) const;
  uint32_t WideType(uint32_t type);  // the type with every 16-bit float made 32-bit
  std::vector<std::string> ConvertFloats(const std::vector<std::string>& regs, uint32_t from_type, uint32_t to_type);
  // Runs `translate` on a copy of `inst` whose value operands from `first_operand` on and whose
  // result are widened (WideType), then rounds the result back to inst's type.
  void TranslateWidened(const SpirvInstruction& inst, size_t first_operand,
                        void (Translator::*translate)(const SpirvInstruction&));
  // One scalar operation on halves through 32-bit floats: fn(f32 type, a, b) on the widened operands.
  std::string ThroughFloat(uint32_t half_type, const std::vector<std::string>& operands,
                           const std::function<std::string(uint32_t, const std::vector<std::string>&)>& fn);
  std::string QuantizeToF16(const std::string& f32_reg);
  std::string HalfBits(const std::string& half_reg);  // the half's bits zero-extended to .b32
  std::string HalfFromBits(const std::string& b32_reg);  // the low 16 bits as a half

  // --- values ---
  const Value& Get(uint32_t id);
  void Set(uint32_t id, Value value);
  Value MaterializeConstant(uint32_t id);
  std::string ImmediateBits(uint32_t scalar_type, uint64_t bits) const;
  std::string ConstantReg(uint32_t scalar_type, uint64_t bits);  // a register holding it
  std::string Copy(RegClass c, const std::string& reg);
  std::string Mov(RegClass c, const std::string& source);  // a fresh register = source
  uint64_t SpecValue(const SpirvConstant& c, uint32_t id) const;
  std::optional<uint64_t> EvaluateConstantInteger(uint32_t id) const;
  uint64_t ArrayLength(const SpirvType& array) const;
  std::string Special(const std::string& name);  // a register holding %tid.x etc.
  std::string ArrayLengthOf(const SpirvInstruction& inst);

  // --- layout (explicit decorations, or the natural layout of the translator's own) ---
  struct Layout {
    uint64_t size = 0, alignment = 1;
  };
  Layout NaturalLayout(uint32_t type) const;
  uint64_t MemberOffset(uint32_t struct_type, uint32_t member, bool explicit_layout) const;
  uint64_t ArrayStride(uint32_t array_type, bool explicit_layout) const;
  Pointer Step(const Pointer& base, uint32_t member_type_in, uint64_t index) const;

  // --- memory (translate.cpp) ---
  const char* SpaceName(Space s) const;
  std::string Address(const Pointer& p, uint64_t extra) const;
  void LoadInto(const Pointer& p, uint32_t type, uint64_t extra, std::vector<std::string>* out);
  void StoreFrom(const Pointer& p, uint32_t type, uint64_t extra, const std::vector<std::string>& in,
                 size_t* next);
  std::string Materialize(const Pointer& p);  // a .u64 register with the pointer's address
  Value AccessChain(const SpirvInstruction& inst, bool ptr_access_chain);
  Pointer ResolveDescriptor(const SpirvInstruction& inst, const Pointer& p, uint32_t index_id);
  std::string GenericAddress(const Pointer& p);  // for atomics: address and space

  // --- pointers as values (translate_pointers.cpp) ---
  Pointer PointerOfType(uint32_t pointer_type, const std::string& base) const;
  Value NullPointer(uint32_t pointer_type);
  std::string ConstantRegOf64(uint64_t bits);
  std::vector<std::string> StoredScalars(const Value& value);  // a pointer: its address
  uint64_t ElementStride(uint32_t pointer_type, const Pointer& p) const;
  Pointer StepElements(const SpirvInstruction& inst, const Pointer& p, uint32_t element_id);
  std::string PointerDifference(const SpirvInstruction& inst);
  void ZeroSharedVariables();

  // --- the kernel (translate.cpp) ---
  void DeclareInterface();
  Value VariablePointer(const SpirvVariable& v);
  Value LoadBuiltin(const SpirvInstruction& inst, spv::BuiltIn builtin);
  void TranslateFunction(const SpirvFunction& function, const std::vector<Value>& arguments,
                         std::vector<std::string>* result_regs, uint32_t result_type);
  void TranslateBlockBody(const SpirvBlock& block);
  void TranslateTerminator(const SpirvBlock& block, const SpirvInstruction& inst);
  void EdgeCopies(uint32_t from_label, uint32_t to_label);
  std::string BlockLabel(uint32_t label);
  void TranslateInstruction(const SpirvInstruction& inst);

  // --- instruction families ---
  bool TranslateArithmetic(const SpirvInstruction& inst);  // translate_alu.cpp
  bool TranslateComposite(const SpirvInstruction& inst);   // translate_alu.cpp
  bool TranslateConversion(const SpirvInstruction& inst);  // translate_alu.cpp
  void TranslateGlsl(const SpirvInstruction& inst);        // translate_glsl.cpp
  bool GlslRunsWidened(const SpirvInstruction& inst) const;
  struct FloatFields {
    std::string value;     // the float widened to .f64
    std::string bits;      // its .b64 bits, a denormal scaled by 2^54
    std::string exponent;  // the biased exponent field, less 54 for a scaled denormal (.s32)
    std::string special;   // zero, infinity or NaN
  };
  FloatFields Fields(uint32_t float_type, const std::string& x);
  std::string Ldexp(uint32_t float_type, const std::string& x, uint32_t exponent_type, const std::string& e);
  std::pair<std::string, std::string> Frexp(uint32_t float_type, const std::string& x, uint32_t exponent_type);
  bool TranslateAtomic(const SpirvInstruction& inst);      // translate_sync.cpp
  void AtomicFloatMinMax(const SpirvInstruction& inst);
  bool TranslateBarrier(const SpirvInstruction& inst);     // translate_sync.cpp
  bool TranslateSubgroup(const SpirvInstruction& inst);    // translate_sync.cpp
  // --- images (translate_image.cpp) ---
  void DeclareImageResource(const ReflectedResource& reflected, const SpirvVariable& variable);
  bool TranslateImage(const SpirvInstruction& inst);
  const SpirvType& ImageTypeOf(uint32_t value_id) const;
  std::string GeometryOf(const SpirvInstruction& inst, const SpirvType& image, bool surface) const;
  std::string CoordinateVector(const std::string& geometry, const std::vector<std::string>& coords, uint32_t dims,
                               bool has_layer, const std::string& layer);
  void TranslateTextureRead(const SpirvInstruction& inst);
  void TranslateSurfaceAccess(const SpirvInstruction& inst);
  void TranslateImageQuery(const SpirvInstruction& inst);

  // shared helpers of the families
  std::vector<std::string> Unary(const SpirvInstruction& inst, uint32_t operand,
                                 const std::function<std::string(uint32_t, const std::string&)>& op);
  std::vector<std::string> Binary(const SpirvInstruction& inst, uint32_t lhs, uint32_t rhs,
                                  const std::function<std::string(uint32_t, const std::string&, const std::string&)>& op);
  std::string Op2(RegClass c, const std::string& opcode, const std::string& a, const std::string& b);
  std::string Op1(RegClass c, const std::string& opcode, const std::string& a);
  std::string Op3(RegClass c, const std::string& opcode, const std::string& a, const std::string& b,
                  const std::string& d);
  std::string Select(RegClass c, const std::string& cond, const std::string& if_true,
                     const std::string& if_false);
  std::string FloatConst(uint32_t scalar_type, double value);
  std::string BoolToInt(const std::string& pred, uint32_t int_type);
  std::string SplitLow(const std::string& reg64);
  std::string SplitHigh(const std::string& reg64);
  std::string Join64(const std::string& low, const std::string& high);
  std::string LinearLocalId();
  std::string ActiveMask();

  struct Frame {
    std::unordered_map<uint32_t, Value> values;
    std::string prefix;                 // label prefix of this inline instance
    std::string return_label;           // empty for the kernel itself
    std::vector<std::string> return_regs;
    uint32_t return_type = 0;
    const SpirvFunction* function = nullptr;
    std::unordered_map<uint32_t, const SpirvBlock*> blocks;
    std::unordered_map<uint32_t, std::vector<std::string>> phi_regs;
    std::unordered_map<uint32_t, std::string> edge_labels;
  };

  struct Resource {
    ReflectedResource reflected;
    uint32_t array_count = 1;              // descriptors in the binding
    std::vector<std::string> pointer_regs;  // per element: the loaded .u64 address
    std::string bytes_reg;                 // the range's size, when asked for
    std::vector<size_t> parameter_index;   // per element
    int bytes_parameter = -1;
    uint32_t block_type = 0;
  };

  const SpirvModule& module_;
  std::string entry_;
  std::unordered_map<uint32_t, std::vector<std::byte>> specialization_;
  TranslateOptions options_;
  const SpirvModule::EntryPoint* entry_point_ = nullptr;

  std::unordered_map<uint32_t, Value> globals_;
  std::vector<Frame> frames_;
  std::vector<Resource> resources_;
  std::unordered_map<uint32_t, int> resource_of_variable_;
  std::deque<SpirvInstruction> synthesized_;  // OpSpecConstantOp bodies, widened instructions
  std::unordered_map<uint32_t, SpirvType> synthetic_types_;
  std::unordered_map<uint32_t, uint32_t> synthetic_result_types_;
  std::unordered_map<uint32_t, uint32_t> wide_types_;  // type -> its widened type
  uint32_t next_synthetic_id_ = kFirstSyntheticId;

  std::string* out_ = nullptr;   // where Emit writes (body_ or prologue_)
  std::string body_, prologue_, declarations_;
  std::vector<std::string> parameter_text_;
  Translation result_;
  uint32_t reg_count_[6] = {};
  uint32_t label_count_ = 0, inline_count_ = 0, local_count_ = 0;
  uint64_t shared_bytes_ = 0;
  std::vector<std::pair<std::string, uint64_t>> zeroed_shared_;  // symbol, bytes
  std::unordered_map<std::string, std::string> constant_regs_;
  std::string linear_local_id_, lane_id_;
  const SpirvInstruction* current_ = nullptr;
};

}  // namespace vksim::spirv_to_ptx
