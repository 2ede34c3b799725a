// BuildComputeProgram: specialization and optional optimization with SPIRV-Tools, then
// parsing and decoding into a Program (program_builder.cpp).
#include "spirv_exec/program.h"

#include <cstring>
#include <unordered_map>

#include <spirv-tools/optimizer.hpp>
#include <spirv/unified1/spirv.hpp11>

#include "spirv_exec/module.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/types.h"

namespace vksim::spirv_exec {
namespace {

// The optimizer's folding rules fuse a multiply feeding an add into Fma, which SPIR-V allows
// unless the multiply is NoContraction. vksim's precise mode keeps every operation rounded as
// the module wrote it, so each float multiply, add and subtract is marked NoContraction before
// the optimizer runs. (The annotation section sits just before the first type declaration.)
void PreventContraction(std::vector<uint32_t>& words) {
  std::vector<uint32_t> results;
  size_t insert_at = 0;
  for (size_t pos = 5; pos < words.size();) {
    const uint32_t count = words[pos] >> 16;
    const auto op = static_cast<spv::Op>(words[pos] & 0xffffu);
    if (count == 0 || pos + count > words.size()) return;  // malformed: leave it to the parser
    if (insert_at == 0 && op >= spv::Op::OpTypeVoid && op <= spv::Op::OpTypeForwardPointer) insert_at = pos;
    if ((op == spv::Op::OpFMul || op == spv::Op::OpFAdd || op == spv::Op::OpFSub ||
         op == spv::Op::OpVectorTimesScalar) && count > 2) {
      results.push_back(words[pos + 2]);
    }
    pos += count;
  }
  if (insert_at == 0 || results.empty()) return;
  std::vector<uint32_t> decorations;
  for (uint32_t id : results) {
    decorations.insert(decorations.end(), {(3u << 16) | static_cast<uint32_t>(spv::Op::OpDecorate), id,
                                           static_cast<uint32_t>(spv::Decoration::NoContraction)});
  }
  words.insert(words.begin() + static_cast<std::ptrdiff_t>(insert_at), decorations.begin(), decorations.end());
}

// OpSpecConstantOp CompositeExtract/CompositeInsert with an index past the composite passes
// the validator but crashes SPIRV-Tools' folding pass (2023.1); such modules are refused here.
std::string CheckSpecConstantOps(const std::vector<uint32_t>& words) {
  std::unordered_map<uint32_t, std::vector<uint32_t>> defs;  // result id -> instruction words
  auto result_of = [](const std::vector<uint32_t>& inst) -> uint32_t {
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    if (op >= spv::Op::OpTypeVoid && op <= spv::Op::OpTypeForwardPointer) return inst.size() > 1 ? inst[1] : 0;
    return inst.size() > 2 ? inst[2] : 0;
  };
  std::vector<std::vector<uint32_t>> spec_ops;
  for (size_t pos = 5; pos < words.size();) {
    const uint32_t count = words[pos] >> 16;
    if (count == 0 || pos + count > words.size()) return {};  // the parser reports it
    std::vector<uint32_t> inst(words.begin() + static_cast<std::ptrdiff_t>(pos),
                               words.begin() + static_cast<std::ptrdiff_t>(pos + count));
    const auto op = static_cast<spv::Op>(inst[0] & 0xffffu);
    if (op == spv::Op::OpFunction) break;  // constants and types come before any function
    if (op == spv::Op::OpSpecConstantOp) spec_ops.push_back(inst);
    defs[result_of(inst)] = std::move(inst);
    pos += count;
  }
  auto members = [&](uint32_t type) -> uint64_t {
    auto it = defs.find(type);
    if (it == defs.end()) return 0;
    const std::vector<uint32_t>& t = it->second;
    switch (static_cast<spv::Op>(t[0] & 0xffffu)) {
      case spv::Op::OpTypeVector: case spv::Op::OpTypeMatrix: return t.size() > 3 ? t[3] : 0;
      case spv::Op::OpTypeStruct: return t.size() - 2;
      case spv::Op::OpTypeArray: {
        auto length = defs.find(t.size() > 3 ? t[3] : 0);
        return length != defs.end() && length->second.size() > 3 ? length->second[3] : ~uint64_t{0};
      }
      default: return 0;
    }
  };
  auto element = [&](uint32_t type, uint32_t index) -> uint32_t {
    const std::vector<uint32_t>& t = defs[type];
    if (static_cast<spv::Op>(t[0] & 0xffffu) == spv::Op::OpTypeStruct) return t[2 + index];
    return t.size() > 2 ? t[2] : 0;
  };
  for (const std::vector<uint32_t>& inst : spec_ops) {
    if (inst.size() < 5) continue;
    const auto inner = static_cast<spv::Op>(inst[3]);
    size_t composite_word = 0, first_index = 0;
    if (inner == spv::Op::OpCompositeExtract) {
      composite_word = 4;
      first_index = 5;
    } else if (inner == spv::Op::OpCompositeInsert) {
      composite_word = 5;
      first_index = 6;
    } else {
      continue;
    }
    if (composite_word >= inst.size()) continue;
    auto composite = defs.find(inst[composite_word]);
    if (composite == defs.end() || composite->second.size() < 2) continue;
    uint32_t type = composite->second[1];
    for (size_t i = first_index; i < inst.size(); ++i) {
      if (inst[i] >= members(type)) {
        return "OpSpecConstantOp " + std::string(inner == spv::Op::OpCompositeExtract ? "CompositeExtract" : "CompositeInsert") +
               " indexes past the end of its composite (index " + std::to_string(inst[i]) + ")";
      }
      type = element(type, inst[i]);
    }
  }
  return {};
}

// Specialization constants are applied at the SPIR-V level, so the decoder only ever sees
// plain constants; then (optionally) the performance passes turn function variables into SSA
// values, inline calls and fold constants.
std::string Specialize(std::vector<uint32_t>& words, std::span<const SpecializationConstant> spec, bool optimize,
                       bool allow_contraction) {
  std::unordered_map<uint32_t, std::vector<uint32_t>> values;
  for (const SpecializationConstant& c : spec) {
    std::vector<uint32_t> v((c.bytes.size() + 3) / 4, 0);
    std::memcpy(v.data(), c.bytes.data(), c.bytes.size());
    values[c.constant_id] = std::move(v);
  }
  std::string messages;
  auto consumer = [&messages](spv_message_level_t level, const char*, const spv_position_t&, const char* m) {
    if (level <= SPV_MSG_ERROR) messages += std::string(m) + "\n";
  };
  spvtools::Optimizer opt(SPV_ENV_VULKAN_1_3);
  opt.SetMessageConsumer(consumer);
  opt.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
  opt.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
  opt.RegisterPass(spvtools::CreateFoldSpecConstantOpAndCompositePass());
  opt.RegisterPass(spvtools::CreateUnifyConstantPass());
  opt.RegisterPass(spvtools::CreateFlattenDecorationPass());
  std::vector<uint32_t> out;
  spvtools::ValidatorOptions val;
  val.SetScalarBlockLayout(true);
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  if (!opt.Run(words.data(), words.size(), &out, options)) {
    return "specialization failed: " + messages;
  }
  words = std::move(out);
  if (optimize) {
    if (!allow_contraction) PreventContraction(words);
    spvtools::Optimizer perf(SPV_ENV_VULKAN_1_3);
    perf.SetMessageConsumer(consumer);
    perf.RegisterPerformancePasses();
    std::vector<uint32_t> optimized;
    if (perf.Run(words.data(), words.size(), &optimized, options)) words = std::move(optimized);
    // On failure the unoptimized module still runs.
  }
  return {};
}

}  // namespace

BuildResult BuildComputeProgram(std::span<const uint32_t> words, std::string_view entry_point,
                                std::span<const SpecializationConstant> specialization,
                                const ProgramOptions& options) {
  BuildResult result;
  std::vector<uint32_t> code(words.begin(), words.end());
  if (std::string error = CheckSpecConstantOps(code); !error.empty()) {
    result.error = error;
    return result;
  }
  if (std::string error = Specialize(code, specialization, options.optimize,
                                     options.precision == simt::Precision::kFast);
      !error.empty()) {
    result.error = error;
    return result;
  }
  Module module;
  if (std::string error = ParseModule(std::move(code), module); !error.empty()) {
    result.error = error;
    return result;
  }
  const EntryPoint* entry = nullptr;
  for (const EntryPoint& e : module.entry_points) {
    if (e.name == entry_point && e.execution_model == static_cast<uint32_t>(spv::ExecutionModel::GLCompute)) entry = &e;
  }
  if (entry == nullptr) {
    result.error = "the module has no GLCompute entry point named '" + std::string(entry_point) + "'";
    return result;
  }
  // Float controls (SPV_KHR_float_controls): vksim always preserves denormals, signed zeros,
  // infinities and NaNs and rounds to nearest even, so those modes are honoured as they are;
  // flushing denormals and round-toward-zero are not implemented and are refused.
  if (auto modes = module.execution_modes.find(entry->function); modes != module.execution_modes.end()) {
    for (const ExecutionMode& mode : modes->second) {
      const auto m = static_cast<spv::ExecutionMode>(mode.mode);
      if (m == spv::ExecutionMode::DenormFlushToZero || m == spv::ExecutionMode::RoundingModeRTZ) {
        result.error = std::string("vksim does not support the execution mode ") +
                       (m == spv::ExecutionMode::DenormFlushToZero ? "DenormFlushToZero" : "RoundingModeRTZ") +
                       " yet (it preserves denormals and rounds to nearest even)";
        return result;
      }
    }
  }
  TypeTable types;
  if (std::string error = types.Build(module); !error.empty()) {
    result.error = error;
    return result;
  }
  auto program = std::make_shared<Program>();
  program->width = options.warp_width;
  program->precision = options.precision;
  program->name = options.name;
  ProgramBuilder builder(module, types, *program);
  if (!builder.Build(*entry)) {
    result.error = builder.error();
    return result;
  }
  program->entry_point = program->info.entry_point;
  program->workgroup_size = program->info.workgroup_size;
  result.program = std::move(program);
  return result;
}

const ProgramInfo& GetProgramInfo(const Program& program) { return program.info; }

}  // namespace vksim::spirv_exec
