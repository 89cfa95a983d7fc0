#!/usr/bin/env bash
# interop.cyclone_reads_match: the launcher runs a short match (Fast DDS) while the Cyclone DDS
# reader listens in on gc/state and team/message and checks what it reads. Passes when both
# the reader and the launcher exit 0.
# interop.cyclone_reads_secure_match (--secure): the same with match.security on; the reader
# joins with Cyclone's own security plugins and the match's tool/reader certificate.
#
# usage: run_interop.sh BIN_DIR INTEROP_READER [--secure]
#   BIN_DIR         folder of the built executables (the launcher `fourlegs` and its processes)
#   INTEROP_READER  the fourlegs_interop_reader executable
set -euo pipefail

if [[ $# -lt 2 || $# -gt 3 || ( $# -eq 3 && $3 != --secure ) ]]; then
  echo "usage: $0 BIN_DIR INTEROP_READER [--secure]" >&2
  exit 2
fi
bin_dir=$1
reader=$2
secure=false
[[ $# -eq 3 ]] && secure=true
launcher=$bin_dir/fourlegs

readonly half_secs=8
readonly players=4              # 2 per team, as in the config below
readonly reader_timeout_s=30
readonly launcher_timeout_s=60  # after the reader is done; the test's TIMEOUT is 120

for program in "$launcher" "$reader"; do
  if [[ ! -x $program ]]; then
    echo "interop: $program is missing or not executable: build it first" >&2
    exit 1
  fi
done

# A random domain per run, so parallel tests and matches never cross.
domain=$((100 + RANDOM % 101))
work_dir=$(mktemp -d "${TMPDIR:-/tmp}/fourlegs-interop.XXXXXX")
launcher_pid=
reader_pid=

# Stops the reader, then the launcher's process group (it and whatever it started), and
# removes the temp dir.
cleanup() {
  local status=$?
  if [[ -n $reader_pid ]]; then
    kill -TERM "$reader_pid" 2>/dev/null || true
  fi
  if [[ -n $launcher_pid ]]; then
    kill -TERM -- "-$launcher_pid" 2>/dev/null || true
    for _ in $(seq 50); do
      kill -0 -- "-$launcher_pid" 2>/dev/null || break
      sleep 0.1
    done
    kill -KILL -- "-$launcher_pid" 2>/dev/null || true
  fi
  if [[ -n $reader_pid ]]; then
    wait "$reader_pid" 2>/dev/null || true
  fi
  rm -rf "$work_dir"
  exit "$status"
}
trap cleanup EXIT
trap 'exit 143' TERM
trap 'exit 130' INT

show_logs() {
  echo "--- launcher output" >&2
  tail -n 40 "$work_dir/launcher.log" >&2 || true
  local log
  while IFS= read -r -d '' log; do
    echo "--- ${log#"$work_dir/"}" >&2
    tail -n 20 "$log" >&2 || true
  done < <(find "$work_dir/run" -type f -name '*.log' -print0 2>/dev/null)
}

# Real time, not lock-step: lock-step runs the simulator as fast as the machine allows, so
# this match would be over in well under a second of wall-clock time, and on a loaded CI
# machine before the reader has discovered every writer. In real time it lasts ~11 s.
cat >"$work_dir/match.yaml" <<EOF
match: {clock: realtime, security: $([[ $secure == true ]] && echo on || echo off)}
teams:
  blue: {robots: 2}
  red: {robots: 2}
game: {half_duration_s: $half_secs, halves: 1, initial_s: 1, ready_s: 1, set_s: 1}
EOF

echo "interop: domain $domain, work dir $work_dir"
# setsid: the launcher leads its own process group, so cleanup can stop all it started. It
# starts first: it refuses an explicit domain that any DDS program (this reader too) is on.
setsid "$launcher" match "$work_dir/match.yaml" --domain "$domain" --run-dir "$work_dir/run" \
  >"$work_dir/launcher.log" 2>&1 &
launcher_pid=$!

# The reader joins once the match's processes are up (the simulator's status file is there),
# within the initial and ready seconds: gc/state is transient-local, and the team messages go
# on for the whole half.
for _ in $(seq 300); do
  [[ -e $work_dir/run/world_sim.status.json ]] && break
  kill -0 "$launcher_pid" 2>/dev/null || break
  sleep 0.05
done
reader_args=(--domain "$domain" --expect-players "$players" --timeout-s "$reader_timeout_s"
  --half-secs "$half_secs" --expect-roles)
[[ $secure == true ]] && reader_args+=(--security-dir "$work_dir/run/security")
"$reader" "${reader_args[@]}" &
reader_pid=$!

# A launcher that ends (say, on a failed start) leaves nothing to read: the reader then gets
# a short grace and is stopped, and reports what it was still missing.
launcher_ended_at=
while kill -0 "$reader_pid" 2>/dev/null; do
  if [[ -z $launcher_ended_at ]] && ! kill -0 "$launcher_pid" 2>/dev/null; then
    launcher_ended_at=$SECONDS
  fi
  if [[ -n $launcher_ended_at ]] && ((SECONDS - launcher_ended_at >= 3)); then
    echo "interop: the launcher ended before the reader was done: stopping the reader" >&2
    kill -TERM "$reader_pid" 2>/dev/null || true
    break
  fi
  sleep 0.1
done
reader_status=0
wait "$reader_pid" || reader_status=$?
reader_pid=

launcher_status=0
for _ in $(seq $((launcher_timeout_s * 10))); do
  kill -0 "$launcher_pid" 2>/dev/null || break
  sleep 0.1
done
if kill -0 "$launcher_pid" 2>/dev/null; then
  echo "interop: the launcher did not finish the match within ${launcher_timeout_s} s" >&2
  launcher_status=124
else
  wait "$launcher_pid" || launcher_status=$?
fi

if [[ $reader_status -ne 0 || $launcher_status -ne 0 ]]; then
  echo "interop: FAILED: reader exit $reader_status, launcher exit $launcher_status" >&2
  show_logs
  exit 1
fi
echo "interop: passed: the Cyclone DDS reader read the $([[ $secure == true ]] && echo "secure ")match, the launcher finished it"
