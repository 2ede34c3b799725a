#!/usr/bin/env bash
# Builds the libFuzzer targets (fuzz/CMakeLists.txt) with ASan+UBSan and runs each for a while.
#   fuzz/run.sh [SECONDS_PER_TARGET [TARGET...]]     default: 60 s, every target
# Targets: spirv_module, pipeline_cache, ptx_module (PTX text through ptx_exec's parser), draw
# (hostile draw parameters and vertex data through graphics/), image (images, transfer regions
# and texel coordinates: fuzz/image_inputs.cpp).
# CI runs the bounded default; run longer on demand, e.g. `fuzz/run.sh 3600`. Environment:
#   VKSIM_FUZZ_BUILD  build folder (default: build-fuzz)   VKSIM_JOBS  build jobs (default: nproc)
#   VKSIM_FUZZ_SEEDS  extra folders whose *.spv seed the SPIR-V corpus (default: build-*/)
# Corpora grow in <build>/corpus/<target>/ and are kept between runs. A crash, leak, UB report,
# timeout or out-of-memory input is written to <build>/crashes/<target>/ and fails the run;
# make each one a regression test: copy it to tests/robustness/fuzz_inputs/<target>/.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
seconds=${1:-60}
shift || true
[[ $seconds -gt 0 ]] || exit 0  # 0: skip (libFuzzer would take it as "forever")
targets=("$@")
[[ ${#targets[@]} -gt 0 ]] || targets=(spirv_module pipeline_cache ptx_module draw image)
build=${VKSIM_FUZZ_BUILD:-$root/build-fuzz}
jobs=${VKSIM_JOBS:-$(nproc)}

# spirv_exec uses _Float16, which clang supports on x86-64 from version 15 on.
cxx=""
for candidate in clang++-16 clang++-15 clang++; do
  if command -v "$candidate" >/dev/null && "$candidate" --version | grep -qE "version (1[5-9]|[2-9][0-9])"; then
    cxx=$candidate
    break
  fi
done
if [[ -z $cxx ]]; then
  if [[ $(id -u) -eq 0 ]] && command -v apt-get >/dev/null; then
    DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends clang-15 >/dev/null
    cxx=clang++-15
  else
    echo "fuzz/run.sh: needs clang 15 or newer (apt-get install clang-15)" >&2
    exit 1
  fi
fi
cc=${cxx/clang++/clang}
# Checks switched off for findings not fixed yet (tests/robustness/FINDINGS.md); empty now that
# F4-F6 are fixed. Add one back only with its finding.
known=""

CC=$cc CXX=$cxx cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DVKSIM_BUILD_FUZZERS=ON -DVKSIM_SANITIZE=address,undefined -DVKSIM_BUILD_TESTS=OFF \
  -DVKSIM_BUILD_BENCH=OFF -DCMAKE_CXX_FLAGS="-fno-sanitize-recover=all $known" >/dev/null
cmake --build "$build" -j "$jobs" --target vksim_fuzzers

status=0
for target in "${targets[@]}"; do
  corpus=$build/corpus/$target
  crashes=$build/crashes/$target
  mkdir -p "$corpus" "$crashes"
  seed_env=()
  if [[ $target == spirv_module ]]; then
    # Seeds: every compiled shader of the repository's build folders, and the regression inputs.
    # shellcheck disable=SC2086 # VKSIM_FUZZ_SEEDS is a list of folders
    find ${VKSIM_FUZZ_SEEDS:-"$root"/build*/} -name '*.spv' -size -64k 2>/dev/null |
      while read -r spv; do cp -n "$spv" "$corpus/seed_$(cksum <"$spv" | cut -d' ' -f1).spv"; done ||
      true
  elif [[ $target == ptx_module ]]; then
    # Seeds: the committed nvcc and clang PTX of the CUDA kernels.
    cp -n "$root"/shaders/cuda/ptx/*.ptx "$corpus/" 2>/dev/null || true
  else
    seed_env=(VKSIM_FUZZ_SEED_DIR="$corpus")
  fi
  # Regression inputs of fixed findings seed it too (not open/: those still fail).
  cp -n "$root/tests/robustness/fuzz_inputs/$target"/*.bin "$corpus/" 2>/dev/null || true
  echo "fuzz/run.sh: $target for ${seconds}s ($(find "$corpus" -type f | wc -l) corpus inputs)"
  # Leaks are checked at exit by the regression tests; here a leaking input would stop the run.
  if ! env "${seed_env[@]}" ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
      UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$build/fuzz/vksim_fuzz_$target" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=4096 \
      -max_len=65536 -print_final_stats=1 -artifact_prefix="$crashes/" "$corpus" \
      2>"$build/$target.log"; then
    status=1
    tail -60 "$build/$target.log" >&2
    echo "fuzz/run.sh: $target failed; inputs in $crashes (log: $build/$target.log)" >&2
  else
    grep -E "^stat::(number_of_executed_units|new_units_added|peak_rss_mb)" "$build/$target.log" || true
  fi
done
exit $status
