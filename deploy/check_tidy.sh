#!/usr/bin/env bash
# Runs clang-tidy (the checks of .clang-tidy) over fourlegs' own sources with the compile
# commands of build/ (deploy/build.sh writes them), prints every finding and fails on one.
# Not checked: the IDL code fastddsgen generates (not ours) and tests/ (they run under the
# sanitizers instead; clang-tidy over them would double this check's CI time).
#
# usage: deploy/check_tidy.sh [build folder]   (default: build)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$(cd "${1:-$root/build}" && pwd)"
jobs="${FOURLEGS_JOBS:-2}"
tidy=clang-tidy-14

if [ ! -f "$build/compile_commands.json" ]; then
  echo "clang-tidy: $build/compile_commands.json is missing: run deploy/build.sh first" >&2
  exit 1
fi

# The production components; their files under the build folder (generated code) do not match.
sources="^$root/(league|ers7|team_comms|runtime|world_sim|game_controller|robot_agent|experiments|deploy)/.*\.cpp$"
count=$(grep -cE "\"file\": \"$root/(league|ers7|team_comms|runtime|world_sim|game_controller|robot_agent|experiments|deploy)/.*\.cpp\"" \
  "$build/compile_commands.json" || true)

log=$(mktemp)
trap 'rm -f "$log"' EXIT
trap 'exit 130' INT
trap 'exit 143' TERM
if run-clang-tidy-14 -clang-tidy-binary "$(command -v $tidy)" -p "$build" -j "$jobs" -quiet "$sources" >"$log" 2>&1; then
  echo "clang-tidy: $count files, no findings"
  exit 0
fi
# Findings (and compiler errors) as clang-tidy prints them, without the progress lines.
grep -vE '^(clang-tidy-14 |Running clang-tidy|[0-9]+ warnings? (and [0-9]+ errors? )?generated|Suppressed [0-9]+ warnings|Use -header-filter)' "$log" >&2 || true
first=$(grep -oE "^$root/[^:]+\.(cpp|hpp)" "$log" | head -1 || true)
echo "clang-tidy: findings above (every check is an error, .clang-tidy); reproduce one with:" >&2
echo "  $tidy -p $build ${first:-<file>}" >&2
exit 1
