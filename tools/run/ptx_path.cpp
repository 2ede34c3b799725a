// vksim-run's PTX path (ptx_path.h).
#include "tools/run/ptx_path.h"

#include <cstdio>
#include <cstring>

#include "trace/memory_spaces.h"

namespace vksim::run {

PtxKernel BuildPtxKernel(std::span<const uint32_t> words, const RunOptions& options) {
  PtxKernel kernel;
  std::vector<spirv_to_ptx::SpecializationValue> specialization;
  for (const SpecializationSpec& s : options.specialization) specialization.push_back({s.id, s.bytes});
  spirv_to_ptx::TranslateOptions translate_options;
  translate_options.warp_width = options.warp_width;  // what SubgroupSize reads and shuffles span
  kernel.translation = spirv_to_ptx::TranslateCompute(words, options.entry_point, specialization, translate_options);
  if (!kernel.translation.error.empty()) {
    kernel.error = "the translator refuses it: " + kernel.translation.error;
    return kernel;
  }
  ptx_exec::PtxProgramOptions program_options;
  program_options.warp_width = options.warp_width;
  program_options.block_size = simt::Dim3{kernel.translation.block_size[0], kernel.translation.block_size[1],
                                          kernel.translation.block_size[2]};
  program_options.name = options.shader;
  ptx_exec::PtxBuildResult built =
      ptx_exec::BuildPtxProgram(kernel.translation.ptx, kernel.translation.kernel_name, program_options);
  if (!built.program) {
    kernel.error = "the PTX executor refuses its translation: " + built.error;
    return kernel;
  }
  kernel.program = std::move(built.program);
  return kernel;
}

std::string RunPtxKernelOn(const PtxKernel& kernel, const RunOptions& options,
                           std::vector<std::vector<std::byte>>& contents, simt::Observer* observer) {
  ptx_exec::PtxLaunch launch;
  launch.program = kernel.program.get();
  launch.grid = options.groups;
  launch.observer = observer;
  simt::MachineConfig machine = simt::DefaultMachineConfig();
  machine.warp_width = options.warp_width;
  if (options.threads != 0) machine.worker_threads = options.threads;
  launch.machine = &machine;
  auto find = [&](uint32_t set, uint32_t binding) -> std::vector<std::byte>* {
    for (size_t i = 0; i < options.buffers.size(); ++i) {
      if (options.buffers[i].set == set && options.buffers[i].binding == binding) return &contents[i];
    }
    return nullptr;
  };
  for (const spirv_to_ptx::KernelParameter& p : kernel.translation.parameters) {
    std::vector<std::byte>* buffer = find(p.set, p.binding);
    switch (p.kind) {
      case spirv_to_ptx::KernelParameter::Kind::kBuffer:
        launch.arguments.push_back(buffer != nullptr ? ptx_exec::PtxArgument::Buffer(buffer->data(), buffer->size())
                                                     : ptx_exec::PtxArgument::Buffer(nullptr, 0));
        break;
      case spirv_to_ptx::KernelParameter::Kind::kBufferBytes:
        launch.arguments.push_back(ptx_exec::PtxArgument::U64(buffer != nullptr ? buffer->size() : 0));
        break;
      case spirv_to_ptx::KernelParameter::Kind::kSampledImage:
      case spirv_to_ptx::KernelParameter::Kind::kImage:
      case spirv_to_ptx::KernelParameter::Kind::kSampler:
      case spirv_to_ptx::KernelParameter::Kind::kStorageImage:
        return "vksim-run binds buffers only: " + p.name + " is an image or sampler";
      case spirv_to_ptx::KernelParameter::Kind::kPushConstants: {
        ptx_exec::PtxArgument value;
        value.value.assign(p.bytes, std::byte{0});
        std::memcpy(value.value.data(), options.push_constants.data(), std::min<size_t>(p.bytes, options.push_constants.size()));
        launch.arguments.push_back(std::move(value));
        break;
      }
    }
  }
  const ptx_exec::PtxLaunchResult result = ptx_exec::RunPtxKernel(launch);
  if (!result.error.empty()) return result.error;
  if (result.fault) return "the shader faulted: " + result.fault.Describe();
  return "";
}

namespace {

std::string Row(const std::string& name, double spirv, double ptx, const char* format) {
  char a[32], b[32], ratio[32];
  std::snprintf(a, sizeof a, format, spirv);
  std::snprintf(b, sizeof b, format, ptx);
  if (spirv != 0) {
    std::snprintf(ratio, sizeof ratio, "%.2fx", ptx / spirv);
  } else {
    std::snprintf(ratio, sizeof ratio, "%s", ptx == 0 ? "=" : "-");
  }
  char line[160];
  std::snprintf(line, sizeof line, "%-34s %14s %14s %8s\n", name.c_str(), a, b, ratio);
  return line;
}

}  // namespace

std::string FormatPathComparison(const trace::DispatchStatistics& spirv, const trace::DispatchStatistics& ptx,
                                 const std::vector<std::string>& buffer_results) {
  std::string out = "the same dispatch on both paths (SPIR-V executor | SPIR-V -> PTX -> PTX executor)\n";
  char header[160];
  std::snprintf(header, sizeof header, "%-34s %14s %14s %8s\n", "", "SPIR-V", "PTX", "PTX/SPIR-V");
  out += header;
  const trace::InstructionCounters& s = spirv.totals;
  const trace::InstructionCounters& p = ptx.totals;
  out += Row("warp instructions", double(s.executions), double(p.executions), "%.0f");
  out += Row("SIMD efficiency", spirv.SimdEfficiency(), ptx.SimdEfficiency(), "%.3f");
  out += Row("divergent branches", double(s.divergences), double(p.divergences), "%.0f");
  out += Row("reconvergences", double(s.reconvergences), double(p.reconvergences), "%.0f");
  out += Row("barrier arrivals", double(s.barrier_arrivals), double(p.barrier_arrivals), "%.0f");
  out += Row("warps", double(spirv.warps.size()), double(ptx.warps.size()), "%.0f");
  for (size_t i = 0; i < trace::kMemorySpaceCount; ++i) {
    const trace::MemoryCounters& a = spirv.spaces[i];
    const trace::MemoryCounters& b = ptx.spaces[i];
    if (a.warp_accesses == 0 && b.warp_accesses == 0) continue;
    const std::string space(trace::SpaceName(trace::kMemorySpaces[i]));
    out += Row(space + " warp accesses", double(a.warp_accesses), double(b.warp_accesses), "%.0f");
    out += Row(space + " bytes", double(a.bytes), double(b.bytes), "%.0f");
    if (trace::IsSectored(trace::kMemorySpaces[i])) {
      out += Row(space + " sectors", double(a.sectors), double(b.sectors), "%.0f");
    }
    if (trace::kMemorySpaces[i] == simt::MemorySpace::kWorkgroup) {
      out += Row(space + " bank conflicts", double(a.bank_conflicts), double(b.bank_conflicts), "%.0f");
    }
    if (a.atomics != 0 || b.atomics != 0) out += Row(space + " atomics", double(a.atomics), double(b.atomics), "%.0f");
  }
  for (const std::string& r : buffer_results) out += r + "\n";
  return out;
}

}  // namespace vksim::run
