#!/usr/bin/env bash
# ptxas must accept every PTX the translator writes (issue 15, item 7):
#   ptxas_check.sh TRANSLATOR PTXAS OUT_DIR FILE...
# Each FILE is a directory (its *.spv and *.ptx files), a SPIR-V module (its entry point `main` is translated into OUT_DIR/<name>.ptx and
# assembled for sm_90) or a .ptx file the ICD wrote (VKSIM_PTX_DUMP_DIR), assembled as it is.
# A module the translator refuses is listed with the reason and does not fail the check (the
# dual-path suite lists those); a PTX file ptxas rejects does. Exits 1 when none was assembled.
set -uo pipefail
translator=$1 ptxas=$2 out=$3
shift 3
mkdir -p "$out"
assembled=0 refused=0 failed=0
files=()
for arg in "$@"; do
  if [ -d "$arg" ]; then
    files+=("$arg"/*.spv "$arg"/*.ptx)
  else
    files+=("$arg")
  fi
done
for file in "${files[@]}"; do
  [ -e "$file" ] || continue
  name=$(basename "$file")
  if [[ $file == *.ptx ]]; then
    ptx=$file
  else
    ptx=$out/${name%.spv}.ptx
    if ! reason=$("$translator" "$file" main "$ptx" 2>&1 >/dev/null); then
      echo "refused: $name: $(echo "$reason" | tail -1)"
      refused=$((refused + 1))
      continue
    fi
  fi
  if ! "$ptxas" --gpu-name sm_90 "$ptx" -o /dev/null; then
    echo "ptxas rejects $ptx (from $file)"
    failed=$((failed + 1))
    continue
  fi
  assembled=$((assembled + 1))
done
echo "ptxas accepted $assembled translated kernels; $refused modules refused by the translator; $failed rejected"
[ "$failed" -eq 0 ] && [ "$assembled" -gt 0 ]
