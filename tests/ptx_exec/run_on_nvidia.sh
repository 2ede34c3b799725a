#!/bin/bash
# Runs the CUDA kernels' committed PTX (shaders/cuda/ptx/*.ptx, nvcc's and clang's) on a real
# NVIDIA GPU through the CUDA driver API, on the inputs of tests/ptx_exec/kernel_workloads.h, and
# checks every output against the CPU reference there: the same data and expectations vksim's
# PTX path is tested on, so a kernel that passes both agrees with the hardware (issue 15, item 7).
#
#   tests/ptx_exec/run_on_nvidia.sh [OUT_DIR]     on the GPU machine, from the repository root
#   tests/ptx_exec/run_on_nvidia.sh --suite RECORD_DIR [OUT_DIR]
#       replays the translator's kernels for the dual-path suite instead: RECORD_DIR holds the
#       launch records vksim wrote while the suite ran with VKSIM_EXECUTOR=both
#       VKSIM_PTX_RECORD_DIR=RECORD_DIR (make them on any machine: tests/ptx_exec/record_suite.sh
#       BUILD_DIR RECORD_DIR), and every buffer the GPU leaves must equal the SPIR-V path's.
#
# Needs g++ and the NVIDIA driver (libcuda.so.1); no CUDA toolkit (cuda_driver_runner.cpp loads
# the driver with dlopen). Writes OUT_DIR/results.txt (default: $OUT or .), with the device,
# driver version and date; exits non-zero when any kernel disagrees.
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
suite=()
if [ "${1:-}" = "--suite" ]; then
  suite=(--suite "$(cd "$2" && pwd)")
  shift 2
fi
out="${1:-${OUT:-.}}"
mkdir -p "$out"
work=$(mktemp -d)
g++ -std=c++17 -O2 -ffp-contract=off -o "$work/ptx-cuda-runner" "$here/cuda_driver_runner.cpp" -ldl
{
  echo "date $(date -u +%Y-%m-%dT%H:%MZ)"
  nvidia-smi --query-gpu=name,driver_version --format=csv,noheader 2>/dev/null | sed 's/^/nvidia-smi /' || true
  status=0
  if [ ${#suite[@]} -gt 0 ]; then
    "$work/ptx-cuda-runner" "${suite[@]}" || status=$?
  else
    "$work/ptx-cuda-runner" "$root/shaders/cuda/ptx" || status=$?
  fi
  echo "exit $status"
} | tee "$out/results.txt"
grep -q '^exit 0$' "$out/results.txt"
