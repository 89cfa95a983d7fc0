#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and checks everything CI checks, each stage with its time;
# the first failing stage ends the run:
#   format     clang-format over every tracked C++ file (deploy/check_format.sh)
#   build      the optimised folder build/ with warnings as errors: the processes, the scenario
#              tests and the benchmarks
#   scenarios  the matches played out (ctest -L scenario), which need the optimised processes,
#   + tidy     and beside them clang-tidy over the production code (.clang-tidy,
#              deploy/check_tidy.sh) at nice 19: the real-time matches leave 70 % of two cores
#              idle, and the processes of a match come first
#   asan       the unit and multi-process tests, built and run with AddressSanitizer and
#              UndefinedBehaviorSanitizer (deploy/sanitize.sh)
#   tsan       the threaded code under ThreadSanitizer (what it covers: deploy/sanitize.sh)
# Every test runs in one of these folders. For everything in the optimised build alone:
# `deploy/build.sh && ctest --test-dir build`.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"

stage() {
  local name=$1 start=$SECONDS
  shift
  echo "== $name"
  "$@"
  echo "== $name: $((SECONDS - start)) s"
}

stage setup bash "$root/deploy/setup.sh"
stage format bash "$root/deploy/check_format.sh"
# The tests need no debug information, and -g costs compile time; the code is the same -O2.
stage build env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/build.sh" fourlegs_processes fourlegs_tests_scenario \
  fourlegs_benches colour_calibrate
scenarios_and_tidy() {
  local tidy_log status=0
  tidy_log=$(mktemp)
  (
    begin=$SECONDS result=0
    nice -n 19 bash "$root/deploy/check_tidy.sh" || result=$?
    echo "== tidy: $((SECONDS - begin)) s"
    exit $result
  ) >"$tidy_log" 2>&1 &
  local tidy_pid=$! start=$SECONDS
  ctest --test-dir "$root/build" -L scenario --output-on-failure || status=1
  echo "== scenarios: $((SECONDS - start)) s"
  wait "$tidy_pid" || status=1
  cat "$tidy_log"
  rm -f "$tidy_log"
  return $status
}
stage scenarios+tidy scenarios_and_tidy
# Without -g1 here too: a report then names functions; deploy/sanitize.sh alone adds the lines.
stage asan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" asan
stage tsan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" tsan
echo "== every stage passed in $SECONDS s"
