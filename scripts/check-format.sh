#!/usr/bin/env bash
# Checks that C++ sources match the committed .clang-format (clang-format --dry-run -Werror).
#   scripts/check-format.sh            every tracked C++ file (git ls-files), or every C++ file
#                                      outside build directories when not in a git checkout
#   scripts/check-format.sh FILE...    just those files
#   scripts/check-format.sh --fix ...  rewrite the files in place instead of checking
# Not part of run-tests.sh yet: the tree has not been formatted as a whole.
set -euo pipefail

root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
cd "$root"
clang_format=${CLANG_FORMAT:-clang-format}
mode=(--dry-run -Werror)
if [ "${1:-}" = "--fix" ]; then
  mode=(-i)
  shift
fi

files=()
if [ $# -gt 0 ]; then
  files=("$@")
elif git -C "$root" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files -- '*.cpp' '*.cc' '*.h' '*.hpp' '*.inc')
else
  mapfile -t files < <(find . -path './build*' -prune -o -path './.git' -prune -o \
    -type f \( -name '*.cpp' -o -name '*.cc' -o -name '*.h' -o -name '*.hpp' \) -print | sort)
fi
if [ ${#files[@]} -eq 0 ]; then
  echo "check-format: no files"
  exit 0
fi
"$clang_format" --style=file "${mode[@]}" "${files[@]}"
echo "check-format: ${#files[@]} files ok"
