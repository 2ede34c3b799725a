#!/usr/bin/env bash
# Regenerates the committed PTX in shaders/cuda/ptx/ from the CUDA kernels in this folder, with
# the same two compilers and flags the build uses (shaders/cuda/CMakeLists.txt):
#   nvcc  (CUDA 13):  nvcc -ptx -arch=sm_90 KERNEL.cu -o ptx/KERNEL.nvcc.ptx
#   clang (NVPTX):    clang -x cuda --cuda-device-only -nocudainc -nocudalib -S -O2
#                       --cuda-gpu-arch=sm_80 -Xclang -target-feature -Xclang +ptx70
#                       -DVKSIM_CLANG_NO_CUDA_HEADERS -ffp-contract=off KERNEL.cu -o ptx/KERNEL.clang.ptx
# Each file gets a first line naming the command. The committed copies let machines without
# either compiler run the kernels (tests/ptx_exec, samples/ptx_vecadd.cpp).
#   shaders/cuda/regenerate.sh            NVCC=... CLANG=... override the compilers
set -euo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
nvcc=${NVCC:-/usr/local/cuda/bin/nvcc}
clang=${CLANG:-clang}
mkdir -p "$here/ptx"
cd "$here"
for source in *.cu; do
  kernel=${source%.cu}
  nvcc_args=(-ptx -arch=sm_90 "$source" -o "ptx/$kernel.nvcc.ptx")
  "$nvcc" "${nvcc_args[@]}"
  sed -i "1i // Made by shaders/cuda/regenerate.sh: nvcc ${nvcc_args[*]} ($("$nvcc" --version | grep -o 'release [0-9.]*'))" \
    "ptx/$kernel.nvcc.ptx"
  clang_args=(-x cuda --cuda-device-only -nocudainc -nocudalib -S -O2 --cuda-gpu-arch=sm_80
              -Xclang -target-feature -Xclang +ptx70 -DVKSIM_CLANG_NO_CUDA_HEADERS
              -ffp-contract=off -Wno-unknown-cuda-version "$source" -o "ptx/$kernel.clang.ptx")
  "$clang" "${clang_args[@]}"
  sed -i "1i // Made by shaders/cuda/regenerate.sh: clang ${clang_args[*]} ($("$clang" --version | head -1))" \
    "ptx/$kernel.clang.ptx"
done
echo "regenerated: $(ls ptx)"
