// BuildComputeProgram: specialization and optional optimization with SPIRV-Tools, then
// parsing and decoding into a Program (program_builder.cpp).
#include "spirv_exec/program.h"

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <unordered_map>

#include <spirv-tools/optimizer.hpp>
#include <spirv/unified1/spirv.hpp11>

#include "simt/register_allocation.h"
#include "spirv_exec/fragment_traits.h"
#include "spirv_exec/module.h"
#include "spirv_exec/optimizer_guards.h"
#include "spirv_exec/program_builder.h"
#include "spirv_exec/spec_constants.h"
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
  spvtools::OptimizerOptions options;
  options.set_run_validator(false);
  // SPIRV-Tools gives the specialization constants their values; vksim folds the expressions
  // over them itself (spec_constants.h says why), then constants are unified.
  spvtools::Optimizer set_values(SPV_ENV_VULKAN_1_3);
  set_values.SetMessageConsumer(consumer);
  set_values.RegisterPass(spvtools::CreateSetSpecConstantDefaultValuePass(values));
  set_values.RegisterPass(spvtools::CreateFreezeSpecConstantValuePass());
  std::vector<uint32_t> out;
  if (!set_values.Run(words.data(), words.size(), &out, options)) {
    return "specialization failed: " + messages;
  }
  if (std::string error = FoldSpecConstants(out); !error.empty()) return error;
  spvtools::Optimizer unify(SPV_ENV_VULKAN_1_3);
  unify.SetMessageConsumer(consumer);
  unify.RegisterPass(spvtools::CreateUnifyConstantPass());
  unify.RegisterPass(spvtools::CreateFlattenDecorationPass());
  words.clear();
  if (!unify.Run(out.data(), out.size(), &words, options)) {
    return "specialization failed: " + messages;
  }
  if (optimize) {
    GuardFolding(words);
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

// VKSIM_SUPERINSTRUCTIONS: "on" (the default) or "off", read at each build.
bool SuperinstructionsByDefault() {
  const char* text = std::getenv("VKSIM_SUPERINSTRUCTIONS");
  if (text == nullptr || *text == '\0' || std::strcmp(text, "on") == 0) return true;
  if (std::strcmp(text, "off") == 0) return false;
  std::fprintf(stderr, "vksim: ignoring VKSIM_SUPERINSTRUCTIONS=%s (use on or off)\n", text);
  return true;
}

}  // namespace

BuildResult BuildComputeProgram(std::span<const uint32_t> words, std::string_view entry_point,
                                std::span<const SpecializationConstant> specialization,
                                const ProgramOptions& options) {
  return BuildProgram(words, entry_point, ShaderStage::kCompute, specialization, options);
}

BuildResult BuildProgram(std::span<const uint32_t> words, std::string_view entry_point, ShaderStage stage,
                         std::span<const SpecializationConstant> specialization, const ProgramOptions& options) {
  BuildResult result;
  std::vector<uint32_t> code(words.begin(), words.end());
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
  const spv::ExecutionModel model = stage == ShaderStage::kCompute  ? spv::ExecutionModel::GLCompute
                                    : stage == ShaderStage::kVertex ? spv::ExecutionModel::Vertex
                                                                    : spv::ExecutionModel::Fragment;
  const char* model_name = stage == ShaderStage::kCompute  ? "GLCompute"
                           : stage == ShaderStage::kVertex ? "Vertex"
                                                           : "Fragment";
  const EntryPoint* entry = nullptr;
  for (const EntryPoint& e : module.entry_points) {
    if (e.name == entry_point && e.execution_model == static_cast<uint32_t>(model)) entry = &e;
  }
  if (entry == nullptr) {
    result.error = std::string("the module has no ") + model_name + " entry point named '" + std::string(entry_point) + "'";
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
  program->info.stage = stage;
  ProgramBuilder builder(module, types, *program, simt::ReuseRegistersByDefault());
  builder.SetSuperinstructions(options.superinstructions && SuperinstructionsByDefault());
  if (!builder.Build(*entry)) {
    result.error = builder.error();
    return result;
  }
  if (stage == ShaderStage::kFragment) program->info.fragment = ReadFragmentTraits(module, *entry);
  program->entry_point = program->info.entry_point;
  program->workgroup_size = program->info.workgroup_size;
  program->words = module.words;
  result.program = std::move(program);
  return result;
}

const ProgramInfo& GetProgramInfo(const Program& program) { return program.info; }

}  // namespace vksim::spirv_exec
