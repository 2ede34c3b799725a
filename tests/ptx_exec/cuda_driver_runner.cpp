// ptx-cuda-runner: runs the committed PTX of shaders/cuda/ptx/ on a real NVIDIA GPU through the
// CUDA driver API, on the inputs of kernel_workloads.h, and checks every output buffer against
// the CPU reference there - the same data vksim's PTX path is tested on (issue 15, item 7). It
// is standalone C++17 that loads libcuda.so.1 with dlopen and declares the dozen driver entry
// points it uses itself, so run_on_nvidia.sh can build it with g++ on a machine that has the
// NVIDIA driver but no CUDA toolkit headers.
//
//   ptx-cuda-runner PTX_DIR         prints one line per PTX file: "<file> OK" or "<file> FAIL ..."
//                                   and exits non-zero when any file fails
#include <dlfcn.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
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

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::fprintf(stderr, "usage: %s PTX_DIR\n", argv[0]);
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
