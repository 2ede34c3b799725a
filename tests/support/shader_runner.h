// Harness for running the SPIR-V executor without Vulkan (tests and microbenchmarks): loads a
// module compiled at build time, builds a Program for a warp width, binds plain host vectors as
// storage buffers (set 0, binding = position) and runs a dispatch.
#pragma once

#include <cstring>
#include <fstream>
#include <memory>
#include <iterator>
#include <span>
#include <string>
#include <vector>

#include "spirv_exec/compute_runner.h"
#include "spirv_exec/module_validation.h"

namespace vksim::testing {

// `name` is a module compiled into `directory` as <name>.spv.
inline std::vector<uint32_t> LoadSpirv(const std::string& directory, const std::string& name) {
  std::ifstream file(directory + "/" + name + ".spv", std::ios::binary);
  std::vector<char> bytes((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
  std::vector<uint32_t> words(bytes.size() / 4);
  std::memcpy(words.data(), bytes.data(), words.size() * 4);
  return words;
}

struct ShaderRun {
  uint32_t warp_width = 32;
  bool optimize = true;
  bool superinstructions = true;  // ProgramOptions::superinstructions
  // Passed to ProgramOptions; the default is the process's (VKSIM_PRECISION).
  simt::Precision precision = simt::DefaultMachineConfig().precision;
  std::vector<spirv_exec::SpecializationConstant> specialization;
  std::vector<std::span<std::byte>> buffers;
  std::vector<std::byte> push_constants;
  const simt::DeviceAddressMap* addresses = nullptr;
  simt::Observer* observer = nullptr;
  simt::Dim3 groups{1, 1, 1};
  uint32_t threads = 2;
  uint64_t budget = uint64_t{1} << 32;  // warp instructions per dispatch (MachineConfig)
  uint64_t workgroup_budget_per_warp = simt::MachineConfig{}.workgroup_budget_per_warp;
  bool fault_on_out_of_bounds = false;

  std::string build_error;
  spirv_exec::DispatchResult result;

  template <typename T>
  void Bind(std::vector<T>& v) {
    buffers.emplace_back(reinterpret_cast<std::byte*>(v.data()), v.size() * sizeof(T));
  }
  template <typename T>
  void Push(const T& value) {
    push_constants.resize(sizeof(T));
    std::memcpy(push_constants.data(), &value, sizeof(T));
  }
  void SpecializeU32(uint32_t id, uint32_t value) {
    spirv_exec::SpecializationConstant c;
    c.constant_id = id;
    c.bytes.resize(4);
    std::memcpy(c.bytes.data(), &value, 4);
    specialization.push_back(c);
  }

  // Returns false if the program did not build (build_error says why).
  std::string shader_dir;
  std::shared_ptr<const spirv_exec::Program> program;  // kept between runs of the same shader

  bool Run(const std::string& shader) {
    if (!Build(shader)) return false;
    return Dispatch();
  }

  bool Build(const std::string& shader) {
    const std::vector<uint32_t> words = LoadSpirv(shader_dir, shader);
    spirv_exec::ProgramOptions options;
    options.warp_width = warp_width;
    options.optimize = optimize;
    options.superinstructions = superinstructions;
    options.precision = precision;
    options.name = shader;
    spirv_exec::BuildResult built = spirv_exec::BuildComputeProgram(words, "main", specialization, options);
    if (!built.program) {
      build_error = built.error;
      return false;
    }
    program = built.program;
    return true;
  }

  // The machine this run asks for (also the PTX path's: ptx_shader_run.h).
  simt::MachineConfig Machine() const {
    simt::MachineConfig machine;
    machine.warp_width = warp_width;
    machine.worker_threads = threads;
    machine.instruction_budget = budget;
    machine.workgroup_budget_per_warp = workgroup_budget_per_warp;
    machine.fault_on_out_of_bounds = fault_on_out_of_bounds;
    return machine;
  }

  bool Dispatch() {
    spirv_exec::DescriptorSetContents set;
    for (std::span<std::byte> b : buffers) {
      set.bindings.push_back({spirv_exec::Descriptor{spirv_exec::DescriptorKind::kStorageBuffer, {b.data(), b.size()}}});
    }
    const simt::MachineConfig machine = Machine();
    spirv_exec::DispatchRequest request;
    request.program = program.get();
    request.resources.sets[0] = &set;
    request.resources.push_constants = push_constants;
    request.resources.addresses = addresses;
    request.observer = observer;
    request.group_count = groups;
    request.machine = &machine;
    result = spirv_exec::RunCompute(request);
    return true;
  }
};

}  // namespace vksim::testing
