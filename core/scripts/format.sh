#!/usr/bin/env bash
# The tree's C++ files (core/, plugins/, tests/) against .clang-format.
#   format.sh          rewrites them in place (make format)
#   format.sh --check  changes nothing, lists every file that differs and exits 1 if one does
set -euo pipefail
root="$(cd "$(dirname "$0")/../.." && pwd)"
cd "$root"
mapfile -t files < <(find core plugins tests -type f \( -name '*.cpp' -o -name '*.hpp' -o -name '*.h' \) | sort)
if [ "${1:-}" = "--check" ]; then
  if clang-format --dry-run -Werror "${files[@]}"; then
    echo "format: ${#files[@]} files follow .clang-format"
  else
    echo "format: the files above differ from .clang-format; 'make format' rewrites them" >&2
    exit 1
  fi
else
  clang-format -i "${files[@]}"
  echo "format: ${#files[@]} files formatted"
fi
