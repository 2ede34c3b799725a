// ptx-cuda-runner: runs the committed PTX of shaders/cuda/ptx/ on a real NVIDIA GPU through the
// CUDA driver API, on the inputs of kernel_workloads.h, and checks every output buffer against
// the CPU reference there - the same data vksim's PTX path is tested on (issue 15, item 7). It
// is standalone C++17 that loads libcuda.so.1 with dlopen and declares the dozen driver entry
// points it uses itself, so run_on_nvidia.sh can build it with g++ on a machine that has the
// NVIDIA driver but no CUDA toolkit headers.
//
//   ptx-cuda-runner PTX_DIR         prints one line per PTX file: "<file> OK" or "<file> FAIL ..."
//                                   and exits non-zero when any file fails
//   ptx-cuda-runner --suite DIR     replays the launch records vksim wrote under
//                                   VKSIM_EXECUTOR=both VKSIM_PTX_RECORD_DIR=DIR (the translator's
//                                   kernel, its grid and arguments, each buffer before and after
//                                   the SPIR-V path) and compares the GPU's buffers with the
//                                   SPIR-V path's: "<n> <pipeline> agree" or "... DIFFERS ..."
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iterator>
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "kernel_workloads.h"

namespace {

using CUresult = int;
using CUdevice = int;
using CUcontext = void*;
using CUmodule = void*;
using CUfunction = void*;
using CUdeviceptr = unsigned long long;

struct Driver {
  CUresult (*cuInit)(unsigned);
  CUresult (*cuDriverGetVersion)(int*);
  CUresult (*cuDeviceGet)(CUdevice*, int);
  CUresult (*cuDeviceGetName)(char*, int, CUdevice);
  CUresult (*cuDevicePrimaryCtxRetain)(CUcontext*, CUdevice);
  CUresult (*cuCtxSetCurrent)(CUcontext);
  CUresult (*cuModuleLoadDataEx)(CUmodule*, const void*, unsigned, void*, void**);
  CUresult (*cuModuleUnload)(CUmodule);
  CUresult (*cuModuleGetFunction)(CUfunction*, CUmodule, const char*);
  CUresult (*cuMemAlloc)(CUdeviceptr*, size_t);
  CUresult (*cuMemFree)(CUdeviceptr);
  CUresult (*cuMemcpyHtoD)(CUdeviceptr, const void*, size_t);
  CUresult (*cuMemcpyDtoH)(void*, CUdeviceptr, size_t);
  CUresult (*cuLaunchKernel)(CUfunction, unsigned, unsigned, unsigned, unsigned, unsigned,
                             unsigned, unsigned, void*, void**, void**);
  CUresult (*cuCtxSynchronize)();
  CUresult (*cuGetErrorString)(CUresult, const char**);
};

template <typename F>
void Load(void* library, const char* name, F& function) {
  function = reinterpret_cast<F>(dlsym(library, name));
  if (function == nullptr) {
    std::fprintf(stderr, "libcuda.so.1 has no %s\n", name);
    std::exit(2);
  }
}

Driver LoadDriver() {
  void* library = dlopen("libcuda.so.1", RTLD_NOW);
  if (library == nullptr) {
    std::fprintf(stderr, "cannot load libcuda.so.1: %s\n", dlerror());
    std::exit(2);
  }
  Driver d{};
  Load(library, "cuInit", d.cuInit);
  Load(library, "cuDriverGetVersion", d.cuDriverGetVersion);
  Load(library, "cuDeviceGet", d.cuDeviceGet);
  Load(library, "cuDeviceGetName", d.cuDeviceGetName);
  Load(library, "cuDevicePrimaryCtxRetain", d.cuDevicePrimaryCtxRetain);
  Load(library, "cuCtxSetCurrent", d.cuCtxSetCurrent);
  Load(library, "cuModuleLoadDataEx", d.cuModuleLoadDataEx);
  Load(library, "cuModuleUnload", d.cuModuleUnload);
  Load(library, "cuModuleGetFunction", d.cuModuleGetFunction);
  Load(library, "cuMemAlloc_v2", d.cuMemAlloc);
  Load(library, "cuMemFree_v2", d.cuMemFree);
  Load(library, "cuMemcpyHtoD_v2", d.cuMemcpyHtoD);
  Load(library, "cuMemcpyDtoH_v2", d.cuMemcpyDtoH);
  Load(library, "cuLaunchKernel", d.cuLaunchKernel);
  Load(library, "cuCtxSynchronize", d.cuCtxSynchronize);
  Load(library, "cuGetErrorString", d.cuGetErrorString);
  return d;
}

Driver driver;

std::string ErrorText(CUresult r) {
  const char* text = nullptr;
  driver.cuGetErrorString(r, &text);
  return text != nullptr ? text : "error " + std::to_string(r);
}

// Runs one workload's PTX; returns "" or what went wrong.
std::string Run(const std::string& ptx, const vksim::ptx_workloads::Workload& w) {
  CUmodule module = nullptr;
  CUresult r = driver.cuModuleLoadDataEx(&module, ptx.c_str(), 0, nullptr, nullptr);
  if (r != 0) return "cuModuleLoadDataEx: " + ErrorText(r);
  CUfunction function = nullptr;
  r = driver.cuModuleGetFunction(&function, module, w.entry.c_str());
  if (r != 0) return "cuModuleGetFunction(" + w.entry + "): " + ErrorText(r);
  std::vector<CUdeviceptr> pointers(w.buffers.size());
  for (size_t i = 0; i < w.buffers.size(); ++i) {
    const auto& words = w.buffers[i].initial;
    driver.cuMemAlloc(&pointers[i], words.size() * 4);
    driver.cuMemcpyHtoD(pointers[i], words.data(), words.size() * 4);
  }
  std::vector<uint32_t> values = w.values;
  std::vector<void*> parameters;
  for (auto& pointer : pointers) parameters.push_back(&pointer);
  for (auto& value : values) parameters.push_back(&value);
  r = driver.cuLaunchKernel(function, w.grid[0], w.grid[1], w.grid[2], w.block[0], w.block[1],
                            w.block[2], 0, nullptr, parameters.data(), nullptr);
  if (r == 0) r = driver.cuCtxSynchronize();
  if (r != 0) return "launch: " + ErrorText(r);
  std::string problem;
  for (size_t i = 0; i < w.buffers.size() && problem.empty(); ++i) {
    const auto& expected = w.buffers[i].expected;
    std::vector<uint32_t> got(w.buffers[i].initial.size());
    driver.cuMemcpyDtoH(got.data(), pointers[i], got.size() * 4);
    for (size_t j = 0; j < expected.size(); ++j) {
      if (got[j] != expected[j]) {
        problem = "buffer " + std::to_string(i) + " word " + std::to_string(j) + ": got " +
                  std::to_string(got[j]) + ", expected " + std::to_string(expected[j]);
        break;
      }
    }
  }
  for (auto pointer : pointers) driver.cuMemFree(pointer);
  driver.cuModuleUnload(module);
  return problem;
}

std::vector<char> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

// Replays one launch record (vulkan/dual_path.cpp writes them); "" when the GPU agrees.
std::string Replay(const std::filesystem::path& launch_path, std::string* pipeline) {
  const std::string dir = launch_path.parent_path().string();
  std::ifstream launch(launch_path);
  std::string line, kernel;
  unsigned grid[3] = {1, 1, 1}, block[3] = {1, 1, 1};
  struct Argument {
    bool is_buffer = false;
    std::vector<char> bytes, spirv;
    CUdeviceptr pointer = 0;
  };
  std::vector<Argument> arguments;
  while (std::getline(launch, line)) {
    std::istringstream words(line);
    std::string what;
    words >> what;
    if (what == "pipeline") std::getline(words >> std::ws, *pipeline);
    if (what == "kernel") words >> kernel;
    if (what == "grid") words >> grid[0] >> grid[1] >> grid[2];
    if (what == "block") words >> block[0] >> block[1] >> block[2];
    if (what == "value") {
      Argument a;
      unsigned byte = 0;
      while (words >> std::hex >> byte) a.bytes.push_back(static_cast<char>(byte));
      arguments.push_back(a);
    }
    if (what == "buffer") {
      Argument a;
      a.is_buffer = true;
      size_t size = 0;
      std::string name;
      words >> size >> name;
      if (size != 0) {
        a.bytes = ReadBytes(dir + "/" + name + ".in");
        a.spirv = ReadBytes(dir + "/" + name + ".spirv");
      }
      arguments.push_back(a);
    }
  }
  const std::vector<char> ptx = [&] {
    std::vector<char> text = ReadBytes(launch_path.parent_path() / (launch_path.stem().string() + ".ptx"));
    text.push_back('\0');
    return text;
  }();
  CUmodule module = nullptr;
  CUresult r = driver.cuModuleLoadDataEx(&module, ptx.data(), 0, nullptr, nullptr);
  if (r != 0) return "cuModuleLoadDataEx: " + ErrorText(r);
  CUfunction function = nullptr;
  r = driver.cuModuleGetFunction(&function, module, kernel.c_str());
  if (r != 0) return "cuModuleGetFunction(" + kernel + "): " + ErrorText(r);
  std::vector<void*> parameters;
  for (Argument& a : arguments) {
    if (a.is_buffer) {
      if (!a.bytes.empty()) {
        driver.cuMemAlloc(&a.pointer, a.bytes.size());
        driver.cuMemcpyHtoD(a.pointer, a.bytes.data(), a.bytes.size());
      }
      parameters.push_back(&a.pointer);
    } else {
      parameters.push_back(a.bytes.data());
    }
  }
  r = driver.cuLaunchKernel(function, grid[0], grid[1], grid[2], block[0], block[1], block[2], 0, nullptr,
                            parameters.data(), nullptr);
  if (r == 0) r = driver.cuCtxSynchronize();
  std::string problem = r != 0 ? "launch: " + ErrorText(r) : "";
  size_t differing = 0;
  for (size_t i = 0; i < arguments.size() && r == 0; ++i) {
    Argument& a = arguments[i];
    if (!a.is_buffer || a.bytes.empty()) continue;
    std::vector<char> got(a.bytes.size());
    driver.cuMemcpyDtoH(got.data(), a.pointer, got.size());
    for (size_t w = 0; w + 4 <= got.size(); w += 4) {
      uint32_t gpu = 0, spirv = 0;
      std::memcpy(&gpu, got.data() + w, 4);
      std::memcpy(&spirv, a.spirv.data() + w, 4);
      if (gpu == spirv) continue;
      if (differing++ == 0) {
        char text[160];
        std::snprintf(text, sizeof(text), "first: argument %zu byte %zu: GPU 0x%08x, SPIR-V path 0x%08x", i, w,
                      gpu, spirv);
        problem = text;
      }
    }
  }
  if (differing != 0) problem = "DIFFERS in " + std::to_string(differing) + " words; " + problem;
  for (Argument& a : arguments) {
    if (a.pointer != 0) driver.cuMemFree(a.pointer);
  }
  driver.cuModuleUnload(module);
  return problem;
}

}  // namespace

int main(int argc, char** argv) {
  const bool suite = argc == 3 && std::string(argv[1]) == "--suite";
  if (argc != 2 && !suite) {
    std::fprintf(stderr, "usage: %s PTX_DIR | --suite RECORD_DIR\n", argv[0]);
    return 2;
  }
  driver = LoadDriver();
  if (CUresult r = driver.cuInit(0); r != 0) {
    std::fprintf(stderr, "cuInit: %s\n", ErrorText(r).c_str());
    return 2;
  }
  CUdevice device = 0;
  driver.cuDeviceGet(&device, 0);
  char name[256] = {};
  driver.cuDeviceGetName(name, sizeof(name), device);
  int version = 0;
  driver.cuDriverGetVersion(&version);
  std::printf("device %s, CUDA driver API %d.%d\n", name, version / 1000, version % 1000 / 10);
  CUcontext context = nullptr;
  driver.cuDevicePrimaryCtxRetain(&context, device);
  driver.cuCtxSetCurrent(context);

  int failures = 0;
  if (suite) {
    std::vector<std::filesystem::path> launches;
    for (const auto& entry : std::filesystem::directory_iterator(argv[2])) {
      if (entry.path().extension() == ".launch") launches.push_back(entry.path());
    }
    std::sort(launches.begin(), launches.end());
    for (const auto& launch : launches) {
      std::string pipeline;
      const std::string problem = Replay(launch, &pipeline);
      std::printf("%s %s %s\n", launch.stem().c_str(), pipeline.c_str(), problem.empty() ? "agree" : problem.c_str());
      failures += problem.empty() ? 0 : 1;
    }
    std::printf("%zu launches, %d disagree or fail\n", launches.size(), failures);
    return failures == 0 ? 0 : 1;
  }
  for (const auto& workload : vksim::ptx_workloads::AllWorkloads()) {
    for (const char* compiler : {"nvcc", "clang"}) {
      const std::string file = workload.kernel + "." + compiler + ".ptx";
      std::ifstream in(std::string(argv[1]) + "/" + file);
      if (!in) {
        std::printf("%s MISSING\n", file.c_str());
        ++failures;
        continue;
      }
      std::stringstream text;
      text << in.rdbuf();
      const std::string problem = Run(text.str(), workload);
      std::printf("%s %s%s\n", file.c_str(), problem.empty() ? "OK" : "FAIL ", problem.c_str());
      failures += problem.empty() ? 0 : 1;
    }
  }
  return failures == 0 ? 0 : 1;
}
