// VKSIM_EXECUTOR=both (vulkan/ptx_pipeline.h): each dispatch of a SPIR-V compute pipeline runs
// on the SPIR-V executor and, from the same starting memory, on the PTX path (the translator's
// kernel on the PTX executor), and every byte of every buffer the kernel can reach must come
// out the same. The first difference - set, binding, element, byte offset, the word each path
// left there, the shader - goes to the debug messengers and stderr and loses the device, so
// the application's next wait fails with VK_ERROR_DEVICE_LOST. The application sees the SPIR-V
// path's results. Floats are compared bit for bit: both executors round basic operations
// correctly, so only functions with approximate PTX instructions (sin, exp ...) can differ.
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

#include "vulkan/commands.h"
#include "vulkan/device.h"
#include "vulkan/ptx_pipeline.h"

namespace vksim::icd {

namespace {

struct Snapshot {
  std::byte* data = nullptr;
  uint64_t size = 0;
  const PtxPipelineProgram::Parameter* parameter = nullptr;
  std::vector<std::byte> before, spirv;
};

std::string Word(const std::byte* bytes, uint64_t size, uint64_t offset) {
  const uint64_t start = offset & ~uint64_t{3};
  uint32_t word = 0;
  std::memcpy(&word, bytes + start, std::min<uint64_t>(4, size - start));
  float as_float = 0;
  std::memcpy(&as_float, &word, 4);
  char text[96];
  std::snprintf(text, sizeof(text), "0x%08x (u32 %u, i32 %d, f32 %.9g)", word, word, static_cast<int32_t>(word),
                static_cast<double>(as_float));
  return text;
}

}  // namespace

void RunDispatchBothWays(ExecutionContext& context, const ComputeBinding& binding, simt::Dim3 base,
                         simt::Dim3 count, const std::function<void()>& run_spirv) {
  const PtxPipelineProgram& ptx = *binding.ptx;
  std::vector<ptx_exec::PtxArgument> arguments = PtxArguments(ptx, binding);
  std::vector<Snapshot> snapshots;
  for (size_t i = 0; i < arguments.size(); ++i) {
    const ptx_exec::PtxArgument& a = arguments[i];
    if (!a.is_buffer || a.buffer.data == nullptr || a.buffer.size == 0) continue;
    bool seen = false;
    for (const Snapshot& s : snapshots) seen = seen || (s.data == a.buffer.data && s.size == a.buffer.size);
    if (seen) continue;
    Snapshot s;
    s.data = a.buffer.data;
    s.size = a.buffer.size;
    s.parameter = &ptx.parameters[i];
    s.before.assign(s.data, s.data + s.size);
    snapshots.push_back(std::move(s));
  }
  run_spirv();
  if (context.device->lost()) return;
  for (Snapshot& s : snapshots) s.spirv.assign(s.data, s.data + s.size);
  for (Snapshot& s : snapshots) std::memcpy(s.data, s.before.data(), s.size);

  ptx_exec::PtxLaunch launch;
  launch.program = ptx.program.get();
  launch.grid = count;
  launch.base_block = base;
  launch.arguments = std::move(arguments);
  const ptx_exec::PtxLaunchResult result = ptx_exec::RunPtxKernel(launch);
  std::string difference;
  if (!result.error.empty() || result.fault) {
    difference = "the PTX path failed: " + (result.error.empty() ? result.fault.Describe() : result.error);
  }
  for (Snapshot& s : snapshots) {
    if (!difference.empty()) break;
    if (std::memcmp(s.data, s.spirv.data(), s.size) == 0) continue;
    uint64_t offset = 0;
    while (offset < s.size && s.data[offset] == s.spirv[offset]) ++offset;
    const PtxPipelineProgram::Parameter& p = *s.parameter;
    difference = "set " + std::to_string(p.set) + " binding " + std::to_string(p.binding) +
                 (p.element != 0 ? " element " + std::to_string(p.element) : "") + " differs at byte " +
                 std::to_string(offset) + ": SPIR-V wrote " + Word(s.spirv.data(), s.size, offset) +
                 ", PTX wrote " + Word(s.data, s.size, offset);
  }
  for (Snapshot& s : snapshots) std::memcpy(s.data, s.spirv.data(), s.size);
  if (!difference.empty()) {
    context.device->Lose("VKSIM_EXECUTOR=both: vkCmdDispatch " + std::to_string(count.x) + "x" +
                         std::to_string(count.y) + "x" + std::to_string(count.z) + " of " + binding.pipeline_name +
                         ": the SPIR-V and PTX paths disagree: " + difference);
  }
}

}  // namespace vksim::icd
