#!/usr/bin/env bash
# Builds fourlegs with the sanitizers and runs the tests that exercise what each one sees:
#   build-asan  AddressSanitizer + UndefinedBehaviorSanitizer (LeakSanitizer on): the unit and
#               multiprocess tests;
#   build-tsan  ThreadSanitizer: team_comms' tests and the tests of the threaded parts of the
#               processes (DDS callbacks into process state, the frame barrier, the video
#               encoder, the controller's console reader, the launcher's threads, shutdown).
# The multiprocess tests start the processes of the same build folder, which inherit the
# sanitizer options below. Every ASan, LSan and TSan report, from a test or from a process it
# started, is written to <build>/sanitizer-reports/ and fails this script, which prints it.
# UBSan's runtime (GCC 12, with ASan) writes its report to stderr whatever log_path says; as
# every check is fatal (-fno-sanitize-recover=all), the process ends with exit code 1 at once:
# the test fails, or the launcher names the crashed process. Suppressions for the uninstrumented
# Debian libraries: deploy/sanitizers/.
#
# usage: deploy/sanitize.sh [asan|tsan]...   (default: both)
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
jobs="${FOURLEGS_JOBS:-2}"
supp="$root/deploy/sanitizers"

# The processes the multiprocess tests start.
readonly processes=(fourlegs world_sim game_controller robot_agent)
# The threaded code and the tests that run it: DDS listeners and the fault layer's scheduler
# (team_comms), the frame barrier the simulator's DDS thread answers (world_sim), the match
# video's encoder thread (monitor), and in whole processes: robot and simulator state filled
# from DDS callbacks, the peer watch and the SIGTERM/SIGINT shutdown (runtime), the controller's
# console reader and the launcher's console forwarding thread.
readonly tsan_targets=(team_comms_test world_sim_test monitor_test runtime_test integration_test "${processes[@]}")
readonly tsan_tests='^(team_comms\.|world_sim\.FrameBarrier\.|monitor\.MatchVideo\.|runtime\.(InputReader|LineReader)\.|integration\.(Match\.(EveryAgentHearsTheControllerAndEveryTeammate|InterruptStopsEverythingAndLeavesNothingBehind)|ProcessShell\.EachProcessExitsWithinASecondOfSigterm|Console\.|ScriptedMatch\.AKilledRobotIsRestartedByTheLauncher))'

# Configures and builds one sanitizer folder: -O1 keeps the tests' timing close to the normal
# build's, -g1 gives the reports file and line at a fraction of -g's compile time.
# With no targets it builds everything.
build() {
  local dir=$1 sanitize=$2
  shift 2
  cmake -S "$root" -B "$dir" -DFOURLEGS_SANITIZE="$sanitize" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O1 -g1" >/dev/null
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
  build "$dir" address,undefined fourlegs_tests_unit fourlegs_tests_multiprocess
  fresh_reports "$reports"
  # new_delete_type_mismatch=0: Debian's Fast DDS 2.9 deletes its StatisticsWriterImpl (88
  # bytes) through a 56-byte base in RTPSWriter::~RTPSWriter, so every process aborted when it
  # deleted its first DataWriter (the whole stack inside libfastrtps.so.2.9). ASan cannot
  # suppress that report by library; switching it off loses this one check for our code too.
  ASAN_OPTIONS="log_path=$reports/asan:detect_leaks=1:exitcode=1:new_delete_type_mismatch=0" \
  LSAN_OPTIONS="suppressions=$supp/lsan.supp:print_suppressions=0" \
  UBSAN_OPTIONS="print_stacktrace=1:halt_on_error=1" \
    run_tests "$dir" "$reports" -L "unit|multiprocess"
}

tsan() {
  local dir="$root/build-tsan" reports="$root/build-tsan/sanitizer-reports"
  build "$dir" thread "${tsan_targets[@]}"
  fresh_reports "$reports"
  TSAN_OPTIONS="log_path=$reports/tsan:suppressions=$supp/tsan.supp:halt_on_error=1:exitcode=66:second_deadlock_stack=1:print_suppressions=0" \
    run_tests "$dir" "$reports" -R "$tsan_tests"
}

stages=("$@")
[ ${#stages[@]} -eq 0 ] && stages=(asan tsan)
status=0
for stage in "${stages[@]}"; do
  case $stage in
    asan | tsan) "$stage" || status=1 ;;
    *)
      echo "usage: $0 [asan|tsan]..." >&2
      exit 2
      ;;
  esac
done
exit $status
