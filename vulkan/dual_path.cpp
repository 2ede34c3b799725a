// VKSIM_EXECUTOR=both (vulkan/ptx_pipeline.h): each dispatch of a SPIR-V compute pipeline runs
// on the SPIR-V executor and, from the same starting memory, on the PTX path (the translator's
// kernel on the PTX executor), and every byte of every buffer the kernel can reach must come
// out the same. The first difference - set, binding, element, byte offset, the word each path
// left there, the shader - goes to the debug messengers and stderr and loses the device, so
// the application's next wait fails with VK_ERROR_DEVICE_LOST. The application sees the SPIR-V
// path's results. VKSIM_PTX_RECORD_DIR=<dir> also writes each dispatch as a launch record (the
// kernel, grid, block, every argument, each buffer's bytes before and after the SPIR-V path),
// which tests/ptx_exec/run_on_nvidia.sh --suite replays on a real GPU. Floats are compared bit for bit: both executors round basic operations
// correctly, so only functions with approximate PTX instructions (sin, exp ...) can differ.
#include <cstdio>
#include <atomic>
#include <cstdlib>
#include <cstring>
#include <fstream>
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
  const PtxPipelineProgram::Parameter* parameter = nullptr;  // null: a whole allocation
  std::vector<std::byte> before, spirv;
};

void TakeSnapshot(std::vector<Snapshot>& snapshots, const simt::BufferView& view,
                  const PtxPipelineProgram::Parameter* parameter) {
  Snapshot s;
  s.data = view.data;
  s.size = view.size;
  s.parameter = parameter;
  s.before.assign(s.data, s.data + s.size);
  snapshots.push_back(std::move(s));
}

// Above this many bytes of device memory a kernel that reaches device addresses is not run
// twice (its memory would be copied three times per dispatch): the SPIR-V path runs alone.
constexpr uint64_t kMaxSnapshotBytes = uint64_t{256} << 20;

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

void WriteBytes(const std::string& path, const std::byte* data, uint64_t size) {
  std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
}

// One launch record: <n>.ptx, <n>.launch (one line per fact, arguments in parameter order) and
// <n>.<i>.in / <n>.<i>.spirv for buffer argument i. Dispatches reaching more than 64 MiB or
// device addresses are not recorded (a line on stderr says so).
void Record(const char* dir, const PtxPipelineProgram& ptx, const ComputeBinding& binding, simt::Dim3 base,
            simt::Dim3 count, const std::vector<ptx_exec::PtxArgument>& arguments,
            const std::vector<Snapshot>& snapshots) {
  static std::atomic<uint32_t> next{0};
  uint64_t total = 0;
  for (const Snapshot& s : snapshots) total += s.size;
  bool has_textures = false;
  for (const ptx_exec::PtxArgument& a : arguments) has_textures = has_textures || a.is_texture;
  if (total > (uint64_t{64} << 20) || base.x != 0 || base.y != 0 || base.z != 0 || ptx.reaches_device_addresses ||
      has_textures) {
    std::fprintf(stderr,
                 "vksim: VKSIM_PTX_RECORD_DIR: %s not recorded (over 64 MiB of buffers, a base group, buffer device "
                 "addresses, which are host addresses a replay cannot reproduce, or images, which the replay runner "
                 "does not create texture objects for)\n",
                 binding.pipeline_name.c_str());
    return;
  }
  const std::string stem = std::string(dir) + "/" + std::to_string(next.fetch_add(1));
  std::ofstream(stem + ".ptx") << ptx.ptx_text;
  std::ofstream launch(stem + ".launch");
  const ptx_exec::PtxProgramInfo& info = ptx_exec::GetPtxProgramInfo(*ptx.program);
  launch << "pipeline " << binding.pipeline_name << "\n";
  launch << "kernel " << info.entry_point << "\n";
  launch << "grid " << count.x << " " << count.y << " " << count.z << "\n";
  launch << "block " << info.block_size.x << " " << info.block_size.y << " " << info.block_size.z << "\n";
  for (size_t i = 0; i < arguments.size(); ++i) {
    const ptx_exec::PtxArgument& a = arguments[i];
    if (!a.is_buffer) {
      launch << "value";
      char hex[4];
      for (std::byte b : a.value) {
        std::snprintf(hex, sizeof(hex), " %02x", static_cast<unsigned>(b));
        launch << hex;
      }
      launch << "\n";
      continue;
    }
    const Snapshot* snapshot = nullptr;
    for (const Snapshot& s : snapshots) {
      if (s.data == a.buffer.data && s.size == a.buffer.size) snapshot = &s;
    }
    const std::string name = stem + "." + std::to_string(i);
    if (snapshot == nullptr) {
      launch << "buffer 0\n";  // unbound: an empty buffer
      continue;
    }
    WriteBytes(name + ".in", snapshot->before.data(), snapshot->size);
    WriteBytes(name + ".spirv", snapshot->spirv.data(), snapshot->size);
    launch << "buffer " << snapshot->size << " " << name.substr(name.rfind('/') + 1) << "\n";
  }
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
    TakeSnapshot(snapshots, a.buffer, &ptx.parameters[i]);
  }
  // Memory reached through device addresses or written through storage images is in no buffer
  // argument: snapshot every allocation, so that the PTX path starts from the same memory and
  // its results there are compared too.
  if (ptx.reaches_device_addresses || ptx.writes_images) {
    const std::vector<simt::BufferView> allocations = context.device->allocations().All();
    uint64_t total = 0;
    for (const simt::BufferView& a : allocations) total += a.size;
    if (total > kMaxSnapshotBytes) {
      std::fprintf(stderr,
                   "vksim: VKSIM_EXECUTOR=both: %s reaches device addresses or storage images and the device holds %llu MiB "
                   "(over %llu MiB): this dispatch runs on the SPIR-V path only, not compared\n",
                   binding.pipeline_name.c_str(), static_cast<unsigned long long>(total >> 20),
                   static_cast<unsigned long long>(kMaxSnapshotBytes >> 20));
      run_spirv();
      return;
    }
    for (const simt::BufferView& a : allocations) TakeSnapshot(snapshots, a, nullptr);
  }
  run_spirv();
  if (context.device->lost()) return;
  for (Snapshot& s : snapshots) s.spirv.assign(s.data, s.data + s.size);
  for (Snapshot& s : snapshots) std::memcpy(s.data, s.before.data(), s.size);
  if (const char* dir = std::getenv("VKSIM_PTX_RECORD_DIR"); dir != nullptr && *dir != '\0') {
    Record(dir, ptx, binding, base, count, arguments, snapshots);
  }

  ptx_exec::PtxLaunch launch;
  launch.program = ptx.program.get();
  launch.grid = count;
  launch.base_block = base;
  launch.arguments = std::move(arguments);
  launch.addresses = &context.device->allocations();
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
    std::string where;
    if (s.parameter != nullptr) {
      const PtxPipelineProgram::Parameter& p = *s.parameter;
      where = "set " + std::to_string(p.set) + " binding " + std::to_string(p.binding) +
              (p.element != 0 ? " element " + std::to_string(p.element) : "");
    } else {
      char address[80];
      std::snprintf(address, sizeof(address), "the allocation at device address 0x%llx (%llu bytes)",
                    static_cast<unsigned long long>(reinterpret_cast<uintptr_t>(s.data)),
                    static_cast<unsigned long long>(s.size));
      where = address;
    }
    difference = where + " differs at byte " + std::to_string(offset) + ": SPIR-V wrote " +
                 Word(s.spirv.data(), s.size, offset) + ", PTX wrote " + Word(s.data, s.size, offset);
  }
  for (Snapshot& s : snapshots) std::memcpy(s.data, s.spirv.data(), s.size);
  if (!difference.empty()) {
    context.device->Lose("VKSIM_EXECUTOR=both: vkCmdDispatch " + std::to_string(count.x) + "x" +
                         std::to_string(count.y) + "x" + std::to_string(count.z) + " of " + binding.pipeline_name +
                         ": the SPIR-V and PTX paths disagree: " + difference);
  }
}

}  // namespace vksim::icd
