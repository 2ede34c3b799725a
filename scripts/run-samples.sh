#!/usr/bin/env bash
# Runs every sample through the system Vulkan loader on vksim (README command (a)): each prints
# the device it ran on, what it computed, whether it is correct, and how long setup and the
# dispatch took. Exits non-zero if any sample fails.
#   scripts/run-samples.sh [BUILD_DIR] [MANIFEST]
# BUILD_DIR defaults to build; MANIFEST to BUILD_DIR/vksim_icd.json (pass another driver's
# manifest, e.g. /usr/share/vulkan/icd.d/lvp_icd.x86_64.json, to compare).
set -euo pipefail

build_dir=$(cd "${1:-build}" && pwd)
manifest=${2:-$build_dir/vksim_icd.json}
if [ ! -f "$manifest" ]; then
  echo "run-samples: no driver manifest at $manifest (build first)" >&2
  exit 1
fi
if [ ! -f "$build_dir/samples/samples.txt" ]; then
  echo "run-samples: $build_dir has no samples/samples.txt (configure and build first)" >&2
  exit 1
fi

failed=()
while read -r sample; do
  [ -n "$sample" ] || continue
  echo "=== $sample (VK_DRIVER_FILES=$manifest)"
  start_ns=$(date +%s%N)
  if VK_DRIVER_FILES="$manifest" "$build_dir/samples/$sample" </dev/null; then
    status=ok
  else
    status=FAILED
    failed+=("$sample")
  fi
  wall_ms=$((($(date +%s%N) - start_ns) / 1000000))
  echo "=== $sample: $status, ${wall_ms} ms wall (whole process)"
  echo
done < "$build_dir/samples/samples.txt"

if [ ${#failed[@]} -ne 0 ]; then
  echo "run-samples: FAILED: ${failed[*]}" >&2
  exit 1
fi
echo "run-samples: all samples correct"
