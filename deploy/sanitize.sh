#!/usr/bin/env bash
# Builds fourlegs with the sanitizers and runs the tests that exercise what each one sees:
#   asan            build-asan, AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer
#                   on): every unit and multiprocess test, and the processes those start;
#   tsan            build-tsan, ThreadSanitizer over the threaded code whose synchronisation it
#                   can see: the simulator's frame barrier, the match video's encoder thread, the
#                   console reader (runtime's InputReader, used by the controller and the
#                   launcher) and team_comms' fault rules and validation. Not the tests that run
#                   live Fast DDS participants: Debian's Fast DDS 2.9 takes its timed mutexes with
#                   pthread_mutex_clocklock, which GCC 12's ThreadSanitizer does not intercept
#                   (libfastrtps imports it, libtsan.so.2 has no interceptor for it), so TSan
#                   misses those locks, reports "unlock of an unlocked mutex" in Fast DDS's
#                   receive threads and a race at every sample and listener handed over through
#                   the library. Run them with `tsan-dds` to see that.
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
# usage: deploy/sanitize.sh [asan|tsan|tsan-dds]...   (default: asan tsan, as in CI)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${FOURLEGS_JOBS:-2}"
supp="$root/deploy/sanitizers"

# The threaded libraries' tests (see the top), without those that run live Fast DDS participants.
readonly tsan_targets=(team_comms_test world_sim_test monitor_test runtime_test)
readonly tsan_tests='^(team_comms\.|world_sim\.FrameBarrier\.|monitor\.MatchVideo\.|runtime\.(InputReader|LineReader)\.)'
readonly tsan_dds_tests='^team_comms\.(Validation\.(Reader|Writer)|Qos\.|Peers\.|Domain\.|FaultLayer(Dds|Off|On)\.)'

# Configures and builds one sanitizer folder: -O1 keeps the tests' timing close to the normal
# build's, -g1 gives the reports file and line at a fraction of -g's compile time.
# With no targets it builds everything.
build() {
  local dir=$1 sanitize=$2 flags="-O1 -g1"
  shift 2
  [ "${FOURLEGS_DEBUG_INFO:-1}" = 0 ] && flags="-O1"
  cmake -S "$root" -B "$dir" -DFOURLEGS_SANITIZE="$sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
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

# Runs the ThreadSanitizer tests of one selection in build-tsan (ctest arguments after the first).
tsan_run() {
  local dir="$root/build-tsan" reports="$root/build-tsan/sanitizer-reports"
  build "$dir" thread "${tsan_targets[@]}" || return 1
  fresh_reports "$reports"
  TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:halt_on_error=1:exitcode=66:second_deadlock_stack=1:print_suppressions=0" \
    run_tests "$dir" "$reports" "$@"
}

tsan() { tsan_run -R "$tsan_tests" -E "$tsan_dds_tests"; }
tsan-dds() { tsan_run -R "$tsan_dds_tests"; }

stages=("$@")
[ ${#stages[@]} -eq 0 ] && stages=(asan tsan)
status=0
for stage in "${stages[@]}"; do
  case $stage in
    asan | tsan | tsan-dds) "$stage" || status=1 ;;
    *)
      echo "usage: $0 [asan|tsan|tsan-dds]..." >&2
      exit 2
      ;;
  esac
done
exit $status
