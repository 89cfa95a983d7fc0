#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine and checks everything CI checks, each stage with its time;
# the first failing stage ends the run:
#   format     clang-format over every tracked C++ file (deploy/check_format.sh)
#   build      the optimised folder build/ with warnings as errors: the processes, the scenario
#              tests and the benchmarks
#   scenarios  the matches played out (ctest -L scenario), which need the optimised processes
#   asan       the unit and multi-process tests, built and run with AddressSanitizer and
#              UndefinedBehaviorSanitizer (deploy/sanitize.sh)
#   tsan       the threaded code under ThreadSanitizer (what it covers: deploy/sanitize.sh)
#   tidy       clang-tidy over the production code (.clang-tidy, deploy/check_tidy.sh), which
#              starts beside the scenarios at nice 19 and runs on through the sanitizer stages:
#              the real-time matches and the multi-process tests leave most of two cores idle,
#              and the tests come first; this stage waits for it and prints what it found
# Every test runs in one of these folders. For everything in the optimised build alone:
# `deploy/build.sh && ctest --test-dir build`.
set -euo pipefail
# A signal ends the run through its EXIT trap (bash runs none on a signal it does not catch).
trap 'exit 130' INT
trap 'exit 143' TERM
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
# clang-tidy runs in a process group of its own, which the EXIT trap stops as a whole when a
# stage fails or the run is interrupted (a signal to this script reaches neither a background
# job nor its clang-tidy processes). setsid also gives it a session, and with the kernel's
# autogroup scheduling each session gets an equal share of the CPU whatever its processes'
# nice value: so the session itself is made nice 19 (/proc/self/autogroup), or clang-tidy would
# take half of two cores from the sanitizer builds.
tidy_log=$(mktemp)
tidy_pid=
# shellcheck disable=SC2317  # run by the trap
stop_tidy() {
  if [ -n "$tidy_pid" ]; then kill -- "-$tidy_pid" 2>/dev/null || true; fi
  rm -f "$tidy_log"
}
trap stop_tidy EXIT
# shellcheck disable=SC2016
setsid bash -c 'begin=$SECONDS result=0
  echo 19 2>/dev/null >/proc/self/autogroup || true
  nice -n 19 bash "$1" || result=$?
  echo "== clang-tidy ran $((SECONDS - begin)) s"
  exit $result' tidy "$root/deploy/check_tidy.sh" >"$tidy_log" 2>&1 &
tidy_pid=$!
wait_for_tidy() {
  local status=0
  wait "$tidy_pid" || status=$?
  tidy_pid=
  cat "$tidy_log"
  return $status
}

stage scenarios ctest --test-dir "$root/build" -L scenario --output-on-failure
# Without -g1 here too: a report then names functions; deploy/sanitize.sh alone adds the lines.
stage asan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" asan
stage tsan env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/sanitize.sh" tsan
stage tidy wait_for_tidy
echo "== every stage passed in $SECONDS s"
