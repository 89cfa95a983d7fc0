#!/usr/bin/env bash
# Builds fourlegs with the sanitizers and runs the tests that exercise what each one sees:
#   asan            build-asan, AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer
#                   on): every unit and multiprocess test, and the processes those start;
#   tsan            build-tsan, ThreadSanitizer over the threaded code: team_comms with live
#                   Fast DDS participants (every listener and sample handed over by the library's
#                   threads), the simulator's frame barrier, the match video's encoder thread and
#                   the console reader (runtime's InputReader, used by the controller and the
#                   launcher), the match log's recorder (DDS callbacks into its writer thread):
#                   the threads every process runs, in the libraries they live in;
#   tsan-matches    the same folder, with whole matches of instrumented processes: the launcher,
#                   the controller with its console, the simulator and the robots with their DDS
#                   callbacks, a robot that dies, the match video. Not in CI: the processes under
#                   TSan are five more minutes of build on two cores (see README, "Tests").
# Debian's Fast DDS takes its timed locks with pthread_mutex_clocklock, which GCC 12's TSan does
# not intercept: deploy/sanitizers/tsan_clocklock.cpp, linked into every program of the TSan
# build, tells TSan of them (without it every DDS test reported races that were not there).
# The multiprocess tests start the processes of the same build folder, which inherit the
# sanitizer options below. Every ASan, LSan and TSan report, from a test or from a process it
# started, is written to <build>/sanitizer-reports/ and fails this script, which prints it.
# UBSan's runtime (GCC 12, with ASan) writes its report to stderr whatever log_path says; as
# every check is fatal (-fno-sanitize-recover=all), the process ends with exit code 1 at once:
# the test fails, or the launcher names the crashed process. Suppressions for the uninstrumented
# Debian libraries: deploy/sanitizers/.
#
# FOURLEGS_DEBUG_INFO=0 builds without -g1 (the reports then name functions, not lines).
#
# usage: deploy/sanitize.sh [asan|tsan|tsan-matches]...   (default: asan tsan, as in CI)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${FOURLEGS_JOBS:-2}"
supp="$root/deploy/sanitizers"

# The threaded code's tests and the matches (see the top); integration_test brings the processes.
readonly tsan_targets=(team_comms_test world_sim_test monitor_test runtime_test record_test)
readonly tsan_tests='^(team_comms\.|world_sim\.FrameBarrier\.|monitor\.(MatchVideo|LiveServer)\.|runtime\.(InputReader|LineReader)\.|record\.Recorder\.)'
readonly tsan_match_tests='^integration\.(Match\.(OneTeamWithFewerRobotsFromTheCommandLine|WritesAMatchVideoInGameTimeAndAFinalPicture)|WorldSim\.ARobotThatDiesNeverStopsTheSimulator|Console\.CommandsTypedIntoARunningMatchTakeEffect)$'

# Configures and builds one sanitizer folder: -O1 keeps the tests' timing close to the normal
# build's, -g1 gives the reports file and line at a fraction of -g's compile time, and the
# unity build (FOURLEGS_UNITY, the top-level CMakeLists.txt) parses each heavy header once per
# batch of files.
# With no targets it builds everything.
build() {
  local dir=$1 sanitize=$2 flags="-O1 -g1"
  shift 2
  [ "${FOURLEGS_DEBUG_INFO:-1}" = 0 ] && flags="-O1"
  cmake -S "$root" -B "$dir" -DFOURLEGS_SANITIZE="$sanitize" -DFOURLEGS_UNITY=ON -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
  local targets=()
  [ $# -gt 0 ] && targets=(--target "$@")
  cmake --build "$dir" -j "$jobs" "${targets[@]}"
}

# Runs ctest with the given selection; fails when a test fails or any process left a report.
run_tests() {
  local dir=$1 reports=$2
  shift 2
  local status=0
  ctest --test-dir "$dir" --output-on-failure "$@" || status=1
  if compgen -G "$reports/*" >/dev/null; then
    for report in "$reports"/*; do
      echo "---- $report"
      cat "$report"
    done
    echo "sanitize: the reports above were written by the tests in $dir or the processes they started" >&2
    status=1
  fi
  return $status
}

# Fresh report folder per run, so an old report never fails a new run.
fresh_reports() {
  rm -rf "$1"
  mkdir -p "$1"
}

asan() {
  local dir="$root/build-asan" reports="$root/build-asan/sanitizer-reports"
  build "$dir" address,undefined fourlegs_tests_unit fourlegs_tests_multiprocess || return 1
  fresh_reports "$reports"
  # new_delete_type_mismatch=0: Debian's Fast DDS 2.9 deletes its StatisticsWriterImpl (88
  # bytes) through a 56-byte base in RTPSWriter::~RTPSWriter, so every process aborted when it
  # deleted its first DataWriter (the whole stack inside libfastrtps.so.2.9). ASan cannot
  # suppress that report by library; switching it off loses this one check for our code too.
  local -x ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:exitcode=1:new_delete_type_mismatch=0"
  local -x LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0"
  local -x UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1"
  # The unit tests are independent programs: two at a time. The multiprocess tests each start a
  # match's processes and run one after the other, as in the optimised build. Instrumented, the
  # processes run two to three times slower, and a timed check can miss: a failed test runs once
  # more, and a sanitizer report from either run still fails the stage (run_tests reads them
  # all). Whether the lock-step simulator ever went on without a robot's answer is checked in
  # the optimised build (Scenario.LockStepWaitsForEveryRobot): ten instrumented processes on two
  # cores missed its barrier five times in each of three runs.
  run_tests "$dir" "$reports" -L unit -j "$jobs" &&
    run_tests "$dir" "$reports" -L multiprocess --repeat until-pass:2
}

# Builds build-tsan with the given targets and runs the tests of one selection (ctest arguments
# after the targets' "--").
tsan_run() {
  local dir="$root/build-tsan" reports="$root/build-tsan/sanitizer-reports" targets=()
  while [ "$1" != -- ]; do
    targets+=("$1")
    shift
  done
  shift
  build "$dir" thread "${targets[@]}" || return 1
  fresh_reports "$reports"
  local -x TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:halt_on_error=1:exitcode=66:second_deadlock_stack=1:print_suppressions=0"
  run_tests "$dir" "$reports" "$@"
}

tsan() { tsan_run "${tsan_targets[@]}" -- -R "$tsan_tests" -j "$jobs"; }
# The matches one after the other, as in asan.
tsan-matches() { tsan_run integration_test -- -R "$tsan_match_tests" --repeat until-pass:2; }

stages=("$@")
[ ${#stages[@]} -eq 0 ] && stages=(asan tsan)
status=0
for stage in "${stages[@]}"; do
  case $stage in
    asan | tsan | tsan-matches) "$stage" || status=1 ;;
    *)
      echo "usage: $0 [asan|tsan|tsan-matches]..." >&2
      exit 2
      ;;
  esac
done
exit $status
