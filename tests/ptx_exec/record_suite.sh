#!/bin/bash
# Records the dual-path suite's launches for a real GPU (issue 15, item 7): runs the samples
# (at the e2e tests' small sizes) and every shader case on vksim with VKSIM_EXECUTOR=both and
# VKSIM_PTX_RECORD_DIR, so RECORD_DIR receives each dispatch's translated kernel, arguments and
# buffers before and after the SPIR-V path. Copy RECORD_DIR to the GPU machine and run
# tests/ptx_exec/run_on_nvidia.sh --suite RECORD_DIR there. Runs on the machine that built vksim.
#   tests/ptx_exec/record_suite.sh BUILD_DIR RECORD_DIR
set -uo pipefail
build="$(cd "${1:?BUILD_DIR}" && pwd)"
record="${2:?RECORD_DIR}"
mkdir -p "$record"
record="$(cd "$record" && pwd)"
export VK_DRIVER_FILES="$build/vksim_icd.json" VKSIM_EXECUTOR=both VKSIM_PTX_RECORD_DIR="$record" VKSIM_WARP_SIZE=32
declare -A size=([matmul]="--size 100" [mandelbrot]="--size 200" [reduction]="--size 300001"
                 [subgroup_reduction]="--size 300001" [prefix_sum]="--size 1100001" [large_grid]="--size 16")
while read -r sample; do
  [ -n "$sample" ] || continue
  # shellcheck disable=SC2086
  "$build/samples/$sample" ${size[$sample]:-} >/dev/null 2>&1 || echo "record_suite: $sample failed on vksim (recorded anyway)"
done < "$build/samples/samples.txt"
"$build/tests/cases/vksim_case_runner" --gtest_brief=1 >/dev/null 2>&1 || true
echo "record_suite: $(ls "$record"/*.launch 2>/dev/null | wc -l) launches in $record"
