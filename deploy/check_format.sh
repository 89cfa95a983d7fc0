#!/usr/bin/env bash
# Fails if a tracked C++ file differs from what clang-format (the repo's .clang-format) makes
# of it, and names the files. Fix with: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
mapfile -t files < <(git ls-files '*.cpp' '*.hpp')
if ! out=$(clang-format --dry-run --Werror "${files[@]}" 2>&1); then
  echo "clang-format: these files are not formatted:" >&2
  grep -o '^[^:]*\.[ch]pp' <<<"$out" | sort -u >&2
  echo "fix: git ls-files '*.cpp' '*.hpp' | xargs clang-format -i" >&2
  exit 1
fi
echo "clang-format: ${#files[@]} files formatted"
