#!/usr/bin/env bash
# The sanitizer configurations of CI (issue 7, item 6), each over a subset of the suite chosen
# to keep CI inside its time (the plain configuration, scripts/run-tests.sh, runs everything):
#   tests/robustness/run-sanitizers.sh asan   AddressSanitizer + LeakSanitizer + UBSan (no
#       recovery: any report fails): unit, interpreter and ICD tests, robustness tests, a few
#       case families and samples through the loader, in build-asan/
#   tests/robustness/run-sanitizers.sh tsan   ThreadSanitizer over the multi-threaded tests
#       (queues, semaphores, device loss, the soak) with one worker per dispatch, in build-tsan/
# VKSIM_JOBS sets build and ctest jobs (default: nproc).
#
# The ICD is dlopen'ed by the system loader. Our test and sample executables are linked with
# -fsanitize (VKSIM_SANITIZE applies to every vksim target), so the runtime is loaded before
# the ICD and nothing else is needed. A foreign executable (vulkaninfo, an application) must
# load the runtime first: LD_PRELOAD="$(gcc -print-file-name=libasan.so)" (or libtsan.so).
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)
config=${1:?usage: run-sanitizers.sh asan|tsan}
extra=()
jobs=${VKSIM_JOBS:-$(nproc)}
# -O1: a third less compile time than -O2 for the same findings; -g1 keeps line numbers.
flags="-O1 -g1 -fno-sanitize-recover=all"

case $config in
  asan)
    build=$root/build-asan
    sanitize=address,undefined
    targets=(vksim_simt_test vksim_spirv_exec_tests vksim_vulkan_unit_test vksim_vulkan_loader_test
             vksim_vulkan_compute_test vksim_robustness_exec_test vksim_robustness_icd_test
             vksim_robustness_soak_test vksim_case_runner vecadd reduction)
    # Everything of those executables but the validation-layer variants (the layer is slow
    # under ASan and is not what is being checked), plus samples and a few case families.
    include='^(LaneMaskTest\.|ScalarSemanticsTest\.|WarpWidths/Interpreter\.|Decoder\.|Grammar\.|Validation\.|vulkan_unit\.|vulkan_loader\.|vulkan_compute\.|robustness\.|e2e\.sample\.(vecadd|reduction)$|cases\.(smoke|control_flow|memory|atomics)\.warp32)'
    export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1
    export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
    export VKSIM_SOAK_SCALE=0.05
    ;;
  tsan)
    build=$root/build-tsan
    sanitize=thread
    targets=(vksim_vulkan_loader_test vksim_vulkan_compute_test vksim_robustness_exec_test
             vksim_robustness_icd_test vksim_robustness_soak_test)
    include='^(vulkan_loader\.|vulkan_compute\.|robustness\.(DeviceLoss|soak))'
    # oneTBB is not instrumented: TSan cannot see its synchronization and reports races inside
    # parallel_for (its task pool) and on everything its workers touch. One worker thread per
    # dispatch runs workgroups inline without TBB (simt/grid_scheduler.cpp), which leaves what
    # TSan can judge: queue threads, fences, semaphores, events, pipeline and object creation
    # from several application threads at once.
    export VKSIM_THREADS=1
    extra=(-DVKSIM_ROBUSTNESS_BUDGET=2000000)
    export TSAN_OPTIONS="halt_on_error=1:second_deadlock_stack=1:suppressions=$root/tests/robustness/tsan.supp"
    export VKSIM_SOAK_SCALE=0.05
    ;;
  *)
    echo "run-sanitizers.sh: unknown configuration $config (asan or tsan)" >&2
    exit 2
    ;;
esac

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVKSIM_BUILD_BENCH=OFF \
  -DVKSIM_SANITIZE=$sanitize -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" "${extra[@]}" >/dev/null
cmake --build "$build" -j "$jobs" --target "${targets[@]}"
# Only tests whose executables were built: the rest of the suite is not configured to be here.
ctest --test-dir "$build" --output-on-failure -j "$jobs" -R "$include" -E '_validation\.|\.validation$'
