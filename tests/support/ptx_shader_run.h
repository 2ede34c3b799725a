// The PTX path for the executor tests' harness (shader_runner.h): the same ShaderRun (its
// buffers bound as set 0, binding = position, its push constants, specialization constants,
// grid, machine limits and device addresses) translated from SPIR-V to PTX (spirv_to_ptx/) and
// run on the PTX executor (ptx_exec/), so that a test written for the SPIR-V path checks the
// other path with the same expectations (issue 15: every test shader runs both ways). The PTX
// path's warp is 32 lanes wide.
#pragma once

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include "ptx_exec/program.h"
#include "spirv_to_ptx/translate.h"
#include "tests/support/shader_runner.h"

namespace vksim::testing {

// Translates and runs `shader` as `run` describes; false (with run.build_error saying why)
// when it cannot be translated, built or launched. run.result receives the fault and the warp
// instruction count.
inline bool RunOnPtx(ShaderRun& run, const std::string& shader) {
  const std::vector<uint32_t> words = LoadSpirv(run.shader_dir, shader);
  std::vector<spirv_to_ptx::SpecializationValue> constants;
  for (const spirv_exec::SpecializationConstant& c : run.specialization) constants.push_back({c.constant_id, c.bytes});
  spirv_to_ptx::TranslateOptions translate;
  translate.warp_width = run.warp_width;
  const spirv_to_ptx::Translation translated = spirv_to_ptx::TranslateCompute(words, "main", constants, translate);
  if (translated.ptx.empty()) {
    run.build_error = "translation: " + translated.error;
    return false;
  }
  ptx_exec::PtxProgramOptions options;
  options.warp_width = run.warp_width;
  options.name = shader;
  options.block_size = simt::Dim3{translated.block_size[0], translated.block_size[1], translated.block_size[2]};
  const ptx_exec::PtxBuildResult built = ptx_exec::BuildPtxProgram(translated.ptx, translated.kernel_name, options);
  if (built.program == nullptr) {
    run.build_error = "PTX executor: " + built.error + "\n" + translated.ptx;
    return false;
  }
  ptx_exec::PtxLaunch launch;
  for (const spirv_to_ptx::KernelParameter& p : translated.parameters) {
    const bool bound = p.set == 0 && p.element == 0 && p.binding < run.buffers.size();
    const std::span<std::byte> buffer = bound ? run.buffers[p.binding] : std::span<std::byte>{};
    switch (p.kind) {
      case spirv_to_ptx::KernelParameter::Kind::kBuffer:
        launch.arguments.push_back(ptx_exec::PtxArgument::Buffer(buffer.data(), buffer.size()));
        break;
      case spirv_to_ptx::KernelParameter::Kind::kBufferBytes:
        launch.arguments.push_back(ptx_exec::PtxArgument::U64(buffer.size()));
        break;
      case spirv_to_ptx::KernelParameter::Kind::kSampledImage:
      case spirv_to_ptx::KernelParameter::Kind::kImage:
      case spirv_to_ptx::KernelParameter::Kind::kSampler:
      case spirv_to_ptx::KernelParameter::Kind::kStorageImage:
        run.build_error = "the PTX harness binds buffers only: " + p.name + " is an image or sampler";
        return false;
      case spirv_to_ptx::KernelParameter::Kind::kPushConstants: {
        ptx_exec::PtxArgument value;
        value.value.assign(p.bytes, std::byte{0});
        std::memcpy(value.value.data(), run.push_constants.data(), std::min<size_t>(p.bytes, run.push_constants.size()));
        launch.arguments.push_back(std::move(value));
        break;
      }
    }
  }
  simt::MachineConfig machine = run.Machine();
  machine.precision = run.precision;  // the SPIR-V path takes it through ProgramOptions
  launch.program = built.program.get();
  launch.grid = run.groups;
  launch.observer = run.observer;
  launch.machine = &machine;
  launch.addresses = run.addresses;
  const ptx_exec::PtxLaunchResult launched = ptx_exec::RunPtxKernel(launch);
  if (!launched.error.empty()) {
    run.build_error = "launch: " + launched.error;
    return false;
  }
  run.result = {};
  run.result.fault = launched.fault;
  run.result.stats.warp_instructions = launched.warp_instructions;
  return true;
}

}  // namespace vksim::testing
