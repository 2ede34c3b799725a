// Lets the kernels in this folder compile unchanged with nvcc and with clang's NVPTX backend
// run without any CUDA headers (clang -x cuda --cuda-device-only -nocudainc -nocudalib, as
// shaders/cuda/CMakeLists.txt does; it defines VKSIM_CLANG_NO_CUDA_HEADERS). Under nvcc the
// CUDA runtime header that nvcc includes by itself provides everything used here. Under clang
// the few names the kernels use are spelled with clang's own NVPTX builtins: threadIdx & co.
// from clang's __clang_cuda_builtin_vars.h, __syncthreads, __fadd_rn, __fmul_rn, shuffles and atomics.
// Without CUDA headers clang assumes an old PTX ISA; the build asks for +ptx70 (shfl.sync).
#pragma once

#ifdef VKSIM_CLANG_NO_CUDA_HEADERS
#include <__clang_cuda_builtin_vars.h>

#define __global__ __attribute__((global))
#define __device__ __attribute__((device))
#define __shared__ __attribute__((shared))
#define __forceinline__ __inline__ __attribute__((always_inline))

// __syncthreads is a clang builtin for NVPTX.
__device__ __forceinline__ float __fadd_rn(float a, float b) { return __nvvm_add_rn_f(a, b); }
__device__ __forceinline__ float __fmul_rn(float a, float b) { return __nvvm_mul_rn_f(a, b); }
__device__ __forceinline__ unsigned __shfl_down_sync(unsigned mask, unsigned value,
                                                     unsigned delta) {
  // c = ((32 - width) << 8) | 0x1f with width 32: the clamp of shfl.sync.down.
  return static_cast<unsigned>(
      __nvvm_shfl_sync_down_i32(mask, static_cast<int>(value), static_cast<int>(delta), 0x1f));
}
__device__ __forceinline__ unsigned atomicAdd(unsigned* address, unsigned value) {
  return static_cast<unsigned>(
      __nvvm_atom_add_gen_i(reinterpret_cast<int*>(address), static_cast<int>(value)));
}
__device__ __forceinline__ int atomicMin(int* address, int value) {
  return __nvvm_atom_min_gen_i(address, value);
}
__device__ __forceinline__ int atomicMax(int* address, int value) {
  return __nvvm_atom_max_gen_i(address, value);
}
#endif
