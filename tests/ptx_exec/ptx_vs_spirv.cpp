// e2e.ptx_matches_spirv: a Vulkan program, through the loader, that runs the CUDA kernels'
// PTX (shaders/cuda/ptx/, nvcc's and clang's) as PTX shader modules and their GLSL twins as
// SPIR-V on the same data, and requires the same results from both paths (issue 15, item 6):
//   matmul       PTX matmul vs shaders/matmul.comp            C bit for bit (and the CPU's)
//   reduction    PTX warp_reduce vs shaders/subgroup_reduction.comp    the total
//   histogram    PTX histogram vs tests/spirv_exec/shaders/histogram.comp  bins, min, max
// Inputs and CPU references come from kernel_workloads.h. vksim only (other drivers do not
// run PTX modules). Usage: ptx_vs_spirv --shader-dir <build>/shaders (the default), with the
// histogram's SPIR-V path compiled in.
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "common/sample_app.h"
#include "kernel_workloads.h"

namespace {

using vksim::ptx_workloads::Workload;

std::vector<uint32_t> ReadPtxAsWords(const std::string& path) {
  std::ifstream file(path, std::ios::binary);
  if (!file) throw samples::SampleError("cannot open " + path);
  std::stringstream text;
  text << file.rdbuf();
  const std::string bytes = text.str();
  std::vector<uint32_t> words((bytes.size() + 4) / 4, 0);
  std::memcpy(words.data(), bytes.data(), bytes.size());
  return words;
}

struct Buffers {
  std::vector<samples::HostBuffer> buffers;
  std::vector<const samples::HostBuffer*> pointers() const {
    std::vector<const samples::HostBuffer*> out;
    for (const auto& b : buffers) out.push_back(&b);
    return out;
  }
};

// Creates buffers holding `initial` words each (at least one word).
Buffers MakeBuffers(samples::Context& context, const std::vector<std::vector<uint32_t>>& initial) {
  Buffers result;
  for (const auto& words : initial) {
    const VkDeviceSize bytes = std::max<size_t>(1, words.size()) * 4;
    samples::HostBuffer buffer = context.CreateHostBuffer(bytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT);
    std::memcpy(buffer.mapped, words.data(), words.size() * 4);
    context.FlushToDevice(buffer);
    result.buffers.push_back(buffer);
  }
  return result;
}

std::vector<uint32_t> Words(samples::Context& context, const samples::HostBuffer& buffer, size_t count) {
  context.InvalidateFromDevice(buffer);
  std::vector<uint32_t> words(count);
  std::memcpy(words.data(), buffer.mapped, count * 4);
  return words;
}

// Runs a workload's PTX (compiler: nvcc or clang) as a PTX shader module; returns its buffers.
std::vector<std::vector<uint32_t>> RunPtx(samples::Context& context, const samples::Options& options,
                                          const Workload& w, const char* compiler) {
  const std::vector<uint32_t> ptx =
      ReadPtxAsWords(options.shader_dir + "/ptx/" + w.kernel + "." + compiler + ".ptx");
  const std::vector<VkDescriptorType> types(w.buffers.size(), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const uint32_t push_bytes = static_cast<uint32_t>(w.values.size() * 4);
  const samples::ComputePipeline pipeline = context.CreateComputePipeline(
      ptx, types, push_bytes, {w.block[0], w.block[1], w.block[2]}, w.entry.c_str());
  std::vector<std::vector<uint32_t>> initial;
  for (const auto& b : w.buffers) initial.push_back(b.initial);
  Buffers buffers = MakeBuffers(context, initial);
  context.BindBuffers(pipeline, types, buffers.pointers());
  context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, w.values.empty() ? nullptr : w.values.data(),
                         w.grid[0], w.grid[1], w.grid[2]);
    samples::CmdComputeToHost(commands);
  });
  std::vector<std::vector<uint32_t>> out;
  for (size_t i = 0; i < w.buffers.size(); ++i) {
    out.push_back(Words(context, buffers.buffers[i], w.buffers[i].initial.size()));
  }
  return out;
}

// Runs a SPIR-V module over `initial` buffers with push constants `push`.
std::vector<std::vector<uint32_t>> RunSpirv(samples::Context& context, const std::string& path,
                                            const std::vector<std::vector<uint32_t>>& initial,
                                            const std::vector<uint32_t>& push, uint32_t groups_x,
                                            uint32_t groups_y) {
  const std::vector<uint32_t> spirv = samples::ReadSpirv(path);
  const std::vector<VkDescriptorType> types(initial.size(), VK_DESCRIPTOR_TYPE_STORAGE_BUFFER);
  const samples::ComputePipeline pipeline =
      context.CreateComputePipeline(spirv, types, static_cast<uint32_t>(push.size() * 4));
  Buffers buffers = MakeBuffers(context, initial);
  context.BindBuffers(pipeline, types, buffers.pointers());
  context.SubmitAndWait([&](VkCommandBuffer commands) {
    samples::CmdDispatch(commands, pipeline, push.empty() ? nullptr : push.data(), groups_x, groups_y);
    samples::CmdComputeToHost(commands);
  });
  std::vector<std::vector<uint32_t>> out;
  for (size_t i = 0; i < initial.size(); ++i) out.push_back(Words(context, buffers.buffers[i], initial[i].size()));
  return out;
}

bool Same(const char* what, const std::vector<uint32_t>& ptx, const std::vector<uint32_t>& spirv,
          const std::vector<uint32_t>& cpu) {
  samples::MismatchReport paths(what);
  for (size_t i = 0; i < cpu.size(); ++i) {
    paths.Expect(i, ptx[i], spirv[i]);
    paths.Expect(i, ptx[i], cpu[i]);
  }
  const bool ok = paths.Summarize(cpu.size());
  std::printf("%s: %s (%zu words)\n", what, ok ? "PTX == SPIR-V == CPU" : "DIFFERENT", cpu.size());
  return ok;
}

samples::Outcome Compare(samples::Context& context, const samples::Options& options) {
  samples::Outcome outcome;
  outcome.setup_ms = context.SinceStartMs();
  bool ok = true;
  for (const char* compiler : {"nvcc", "clang"}) {
    const std::string tag = compiler;
    {  // matmul: C (buffer 2) bit for bit.
      const Workload w = vksim::ptx_workloads::Matmul();
      const auto ptx = RunPtx(context, options, w, compiler);
      std::vector<std::vector<uint32_t>> initial;
      for (const auto& b : w.buffers) initial.push_back(b.initial);
      const auto spirv = RunSpirv(context, options.shader_dir + "/matmul.comp.spv", initial, w.values,
                                  w.grid[0], w.grid[1]);
      ok &= Same(("matmul " + tag).c_str(), ptx[2], spirv[2], w.buffers[2].expected);
    }
    {  // reduction: PTX total[0] vs subgroup_reduction's result.total (word 0).
      const Workload w = vksim::ptx_workloads::WarpReduce();
      const auto ptx = RunPtx(context, options, w, compiler);
      const std::vector<std::vector<uint32_t>> initial = {w.buffers[0].initial, {0, 0, ~0u, 0}};
      const auto spirv = RunSpirv(context, options.shader_dir + "/subgroup_reduction.comp.spv",
                                  initial, w.values, w.grid[0], 1);
      ok &= Same(("reduction " + tag).c_str(), ptx[1], {spirv[1][0]}, w.buffers[1].expected);
    }
    {  // histogram: bins, smallest, largest (the SPIR-V twin keeps them in one buffer).
      const Workload w = vksim::ptx_workloads::Histogram();
      const auto ptx = RunPtx(context, options, w, compiler);
      std::vector<uint32_t> bins(w.buffers[1].initial);
      bins.push_back(w.buffers[2].initial[0]);
      bins.push_back(w.buffers[3].initial[0]);
      const auto spirv = RunSpirv(context, VKSIM_HISTOGRAM_SPV, {w.buffers[0].initial, bins}, {},
                                  w.grid[0], 1);
      std::vector<uint32_t> ptx_all = ptx[1];
      ptx_all.push_back(ptx[2][0]);
      ptx_all.push_back(ptx[3][0]);
      std::vector<uint32_t> cpu = w.buffers[1].expected;
      cpu.push_back(w.buffers[2].expected[0]);
      cpu.push_back(w.buffers[3].expected[0]);
      ok &= Same(("histogram " + tag).c_str(), ptx_all, spirv[1], cpu);
    }
  }
  outcome.correct = ok;
  return outcome;
}

}  // namespace

int main(int argc, char** argv) { return samples::RunSample(argc, argv, "ptx_vs_spirv", Compare); }
