#!/usr/bin/env bash
# The whole test suite, from nothing (README command (b); .ci/run calls it): installs the
# dependencies, configures a build with warnings as errors, builds everything, runs ctest.
#   scripts/run-tests.sh [BUILD_DIR]        (default: build-tests)
# Extra CMake options may be passed in VKSIM_CMAKE_ARGS, e.g. VKSIM_CMAKE_ARGS=
# "-DVKSIM_SANITIZE=address,undefined" or "-DVKSIM_E2E_DRIVER=<other manifest>".
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
build_dir=${1:-$root/build-tests}
jobs=${VKSIM_JOBS:-$(nproc)}

"$root/scripts/install-deps.sh"
# shellcheck disable=SC2086 # VKSIM_CMAKE_ARGS is a list of words on purpose
cmake -S "$root" -B "$build_dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DVKSIM_WERROR=ON \
  ${VKSIM_CMAKE_ARGS:-}
cmake --build "$build_dir" -j "$jobs"
ctest --test-dir "$build_dir" --output-on-failure -j "$jobs"
