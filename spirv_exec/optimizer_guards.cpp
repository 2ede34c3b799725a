// GuardFolding (optimizer_guards.h): one pass over the module's instructions. The types of all
// values are read as they are defined; in function bodies, each instruction in the list of
// optimizer_guards.h gets `%g = OpExtInst %T %opaque 0 %operand` just before it and reads %g
// instead. The import of kOpaqueSet goes after the existing imports.
#include "spirv_exec/optimizer_guards.h"

#include <cstring>
#include <string>
#include <unordered_map>

#include <spirv/unified1/GLSL.std.450.h>
#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/grammar_tables.h"

namespace vksim::spirv_exec {
namespace {

using Words = std::vector<uint32_t>;

struct TypeFacts {
  spv::Op op = spv::Op::OpNop;
  uint32_t width = 0;    // int, float
  uint32_t element = 0;  // vector
};

std::string ReadString(const Words& inst, size_t first) {
  std::string s;
  for (size_t i = first; i < inst.size(); ++i) {
    for (int b = 0; b < 4; ++b) {
      const char c = static_cast<char>((inst[i] >> (8 * b)) & 0xffu);
      if (c == '\0') return s;
      s.push_back(c);
    }
  }
  return s;
}

Words StringWords(const std::string& s) {
  Words w((s.size() + 4) / 4, 0);
  std::memcpy(w.data(), s.data(), s.size());
  return w;
}

class Guard {
 public:
  explicit Guard(Words& words) : words_(words) {}

  void Run() {
    if (words_.size() < 5) return;
    std::vector<Words> insts;
    for (size_t pos = 5; pos < words_.size();) {
      const uint32_t count = words_[pos] >> 16;
      if (count == 0 || pos + count > words_.size()) return;  // malformed: the parser reports it
      insts.emplace_back(words_.begin() + static_cast<std::ptrdiff_t>(pos),
                         words_.begin() + static_cast<std::ptrdiff_t>(pos + count));
      pos += count;
    }
    bound_ = words_[3];
    opaque_set_ = bound_++;
    bool in_function = false;
    size_t last_import = 0;  // index after which the new import goes (0: before the first)
    Words body;
    for (size_t i = 0; i < insts.size(); ++i) {
      const Words& inst = insts[i];
      const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
      if (op == spv::Op::OpExtInstImport) {
        last_import = i + 1;
        if (ReadString(inst, 2) == "GLSL.std.450") glsl_set_ = inst[1];
      }
      if (op == spv::Op::OpCapability || op == spv::Op::OpExtension) last_import = std::max(last_import, i + 1);
      if (op == spv::Op::OpFunction) in_function = true;
      if (!in_function) Record(inst);
      const grammar::InstructionInfo* info = grammar::FindInstruction(inst[0] & 0xffffu);
      if (info != nullptr && info->has_result_type && info->has_result && inst.size() > 2) value_types_[inst[2]] = inst[1];
    }
    std::vector<Words> out;
    out.reserve(insts.size());
    for (size_t i = 0; i < insts.size(); ++i) {
      if (i == last_import) out.push_back(Import());
      const Words& inst = insts[i];
      const size_t operand = GuardedOperand(inst);
      if (operand == 0) {
        out.push_back(inst);
        continue;
      }
      auto type = value_types_.find(inst[operand]);
      if (type == value_types_.end()) {
        out.push_back(inst);
        continue;
      }
      const uint32_t guarded = bound_++;
      out.push_back({(6u << 16) | static_cast<uint32_t>(spv::Op::OpExtInst), type->second, guarded, opaque_set_, 0,
                     inst[operand]});
      Words rewritten = inst;
      rewritten[operand] = guarded;
      out.push_back(std::move(rewritten));
      used_ = true;
    }
    if (last_import == insts.size()) out.push_back(Import());
    if (!used_) return;
    Words result(words_.begin(), words_.begin() + 5);
    for (const Words& inst : out) result.insert(result.end(), inst.begin(), inst.end());
    result[3] = bound_;
    words_ = std::move(result);
  }

 private:
  Words Import() const {
    const Words name = StringWords(kOpaqueSet);
    Words inst{static_cast<uint32_t>((2 + name.size()) << 16) | static_cast<uint32_t>(spv::Op::OpExtInstImport),
               opaque_set_};
    inst.insert(inst.end(), name.begin(), name.end());
    return inst;
  }

  void Record(const Words& inst) {
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    switch (op) {
      case spv::Op::OpTypeInt: case spv::Op::OpTypeFloat: types_[inst[1]] = TypeFacts{op, inst[2], 0}; break;
      case spv::Op::OpTypeVector: types_[inst[1]] = TypeFacts{op, 0, inst[2]}; break;
      default: break;
    }
  }

  const TypeFacts* Facts(uint32_t type) const {
    auto it = types_.find(type);
    return it == types_.end() ? nullptr : &it->second;
  }
  const TypeFacts* ValueFacts(uint32_t value) const {
    auto it = value_types_.find(value);
    return it == value_types_.end() ? nullptr : Facts(it->second);
  }

  // The word index of the operand to wrap, or 0 when the instruction needs no guard.
  size_t GuardedOperand(const Words& inst) const {
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    switch (op) {
      case spv::Op::OpBitcast: {
        if (inst.size() != 4) return 0;
        const TypeFacts* from = ValueFacts(inst[3]);
        const TypeFacts* to = Facts(inst[1]);
        if (from == nullptr || to == nullptr || from->op != spv::Op::OpTypeVector) return 0;
        if (to->op != spv::Op::OpTypeInt && to->op != spv::Op::OpTypeFloat) return 0;
        const TypeFacts* component = Facts(from->element);
        return component != nullptr && component->width < 32 ? 3 : 0;
      }
      case spv::Op::OpUDiv: case spv::Op::OpSDiv: case spv::Op::OpUMod: case spv::Op::OpSRem:
      case spv::Op::OpSMod: case spv::Op::OpShiftRightArithmetic:
        return inst.size() == 5 ? 4 : 0;  // the divisor, the shift amount
      case spv::Op::OpConvertFToS: case spv::Op::OpConvertFToU: case spv::Op::OpQuantizeToF16:
        return inst.size() == 4 ? 3 : 0;
      case spv::Op::OpExtInst:
        // Every GLSL.std.450 instruction: vksim evaluates the library itself.
        return glsl_set_ != 0 && inst.size() > 5 && inst[3] == glsl_set_ ? 5 : 0;
      default:
        return 0;
    }
  }

  Words& words_;
  uint32_t bound_ = 0;
  uint32_t opaque_set_ = 0;
  uint32_t glsl_set_ = 0;
  bool used_ = false;
  std::unordered_map<uint32_t, TypeFacts> types_;
  std::unordered_map<uint32_t, uint32_t> value_types_;
};

}  // namespace

void GuardFolding(std::vector<uint32_t>& words) { Guard(words).Run(); }

}  // namespace vksim::spirv_exec
