#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and checks everything CI checks, each stage with its time;
# the first failing stage ends the run:
#   format     clang-format over every tracked C++ file (deploy/check_format.sh)
#   build      the optimised folder build/ with warnings as errors: the processes, the scenario
#              tests and the benchmarks
#   scenarios  the matches played out (ctest -L scenario), which need the optimised processes,
#   + tidy     and clang-tidy over the production code (.clang-tidy, deploy/check_tidy.sh)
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

# The five scripted scenarios are real-time matches that keep about 30 % of two cores busy;
# clang-tidy takes the rest. It runs beside them at the lowest priority, so the matches' processes
# get the CPU the moment they want it, and the stage waits for both.
scenarios_and_tidy() {
  local tidy_log status=0 tidy_start=$SECONDS
  tidy_log=$(mktemp)
  nice -n 19 bash "$root/deploy/check_tidy.sh" >"$tidy_log" 2>&1 &
  local tidy_pid=$!
  trap 'kill "$tidy_pid" 2>/dev/null; rm -f "$tidy_log"' EXIT
  ctest --test-dir "$root/build" -L scenario --output-on-failure || status=1
  wait "$tidy_pid" || status=1
  cat "$tidy_log"
  echo "(clang-tidy finished $((SECONDS - tidy_start)) s after the stage began)"
  rm -f "$tidy_log"
  trap - EXIT
  return $status
}

stage setup bash "$root/deploy/setup.sh"
stage format bash "$root/deploy/check_format.sh"
# The tests need no debug information, and -g costs compile time; the code is the same -O2.
stage build env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/build.sh" fourlegs_processes fourlegs_tests_scenario \
  fourlegs_benches colour_calibrate
stage "scenarios + tidy" scenarios_and_tidy
# Without -g1 here too: a report then names functions; deploy/sanitize.sh alone adds the lines.
stage asan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" asan
stage tsan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" tsan
echo "== every stage passed in $SECONDS s"
