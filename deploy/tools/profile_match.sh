#!/usr/bin/env bash
# profile_match.sh: plays one 4 v 4 match under `perf record` (every CPU, sampled) and prints
# where the match's CPU time went: per process, per library within each process (the kernel,
# Fast DDS, ODE, OpenCV, the video codec, fourlegs' own code), the hottest symbols, and how much
# of the two cores the match kept busy (the rest is waiting: the lock-step barrier, sleeps).
# docs/performance.md explains the figures and holds the profile of the reference machine.
#
# usage: deploy/tools/profile_match.sh [HALF_SECS=60] [OUT_DIR=runs/profile] [-- MATCH_ARGS...]
#   HALF_SECS  game seconds of the one half played (lock-step, the default match otherwise)
#   OUT_DIR    where perf.data, the match's run folder and the reports go (made, overwritten)
#   MATCH_ARGS more arguments for `fourlegs match` (for example --no-video)
# Needs Debian's linux-perf (deploy/setup.sh installs it) and either root or
# kernel.perf_event_paranoid <= 1 (sampling every CPU).
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
half_secs=60
out_dir=runs/profile
if [[ $# -gt 0 && $1 != -- ]]; then half_secs=$1; shift; fi
if [[ $# -gt 0 && $1 != -- ]]; then out_dir=$1; shift; fi
if [[ $# -gt 0 && $1 == -- ]]; then shift; fi
if ! [[ $half_secs =~ ^[0-9]+$ ]] || ((half_secs < 5)); then
  echo "profile_match: HALF_SECS must be a whole number of seconds, at least 5 (not '$half_secs')" >&2
  exit 2
fi
if ! command -v perf >/dev/null; then
  echo "profile_match: perf is missing: sudo apt-get install linux-perf (deploy/setup.sh installs it)" >&2
  exit 1
fi
launcher=$root/build/bin/fourlegs
if [[ ! -x $launcher ]]; then
  echo "profile_match: $launcher is missing: build first (deploy/build.sh)" >&2
  exit 1
fi

mkdir -p "$out_dir"
rm -rf "$out_dir/run" "$out_dir/perf.data"
processes=robot_agent,world_sim,game_controller,fourlegs

# 999 Hz on every CPU; the match's own processes are picked out in the report.
start=$(date +%s.%N)
perf record -F 999 -a -o "$out_dir/perf.data" -- \
  "$launcher" match --half-secs "$half_secs" --halves 1 --run-dir "$out_dir/run" "$@" \
  >"$out_dir/match.log" 2>&1
end=$(date +%s.%N)

# Shares are of the match's own samples (--percentage relative), not of everything the machine ran.
report() {
  perf report -i "$out_dir/perf.data" --stdio --no-children --comms "$processes" --percentage relative "$@" 2>/dev/null
}
report -F overhead,sample,comm >"$out_dir/by_process.txt"
report --sort comm,dso >"$out_dir/by_library.txt"
report --sort comm,dso,sym --percent-limit 0.4 >"$out_dir/by_symbol.txt"

# Each process's sample count is the second column of by_process.txt; at 999 Hz per busy core,
# their sum's share of 999 x wall x cores is how busy the match kept the machine.
samples=$(awk '$1 ~ /%$/ { n += $2 } END { print n + 0 }' "$out_dir/by_process.txt")
awk -v start="$start" -v end="$end" -v half="$half_secs" -v samples="$samples" -v cores="$(nproc)" 'BEGIN {
  wall = end - start
  n = samples + 0
  printf "match: one half of %d s, wall %.1f s (%.1f x real time)\n", half, wall, half / wall
  printf "the match kept %.0f %% of %d cores busy (%s samples at 999 Hz); the rest is waiting\n",
         100 * n / (999 * wall * cores), cores, samples
}'
echo "--- by process (share of the match's samples)"
grep -E '^ +[0-9.]+%' "$out_dir/by_process.txt" | head -10
echo "--- by process and cause (share of the match's samples)"
# Libraries grouped by what they do; anything else is "other".
awk '$1 ~ /%$/ {
  share = $1; sub(/%/, "", share); comm = $2; dso = $3
  cause = "other"
  if (dso ~ /kernel/) cause = "kernel"
  else if (dso ~ /fastrtps|fastcdr|foonathan/) cause = "fast_dds"
  else if (dso ~ /libode/) cause = "ode"
  else if (dso ~ /libav|libsw|libx26|libvpx|libxvid|libjpeg|libpng/) cause = "video_codec"
  else if (dso ~ /opencv/) cause = "opencv"
  else if (dso ~ /^libc\.|libstdc|libm\.|ld-linux|libgcc/) cause = "libc_cxx"
  else if (dso == comm || dso ~ /^(robot_agent|world_sim|game_controller|fourlegs)$/) cause = "own_code"
  total[comm] += share; part[comm, cause] += share; all[cause] += share
} END {
  n = split("kernel fast_dds libc_cxx own_code ode opencv video_codec other", causes, " ")
  printf "%-16s %6s", "process", "all"
  for (i = 1; i <= n; ++i) printf " %12s", causes[i]
  printf "\n"
  for (comm in total) {
    printf "%-16s %5.1f%%", comm, total[comm]
    for (i = 1; i <= n; ++i) printf " %11.1f%%", part[comm, causes[i]]
    printf "\n"
  }
  printf "%-16s %5.1f%%", "all", 100
  for (i = 1; i <= n; ++i) printf " %11.1f%%", all[causes[i]]
  printf "\n"
}' "$out_dir/by_library.txt" | tee "$out_dir/by_cause.txt"
echo "--- hottest symbols"
grep -E '^ +[0-9.]+%' "$out_dir/by_symbol.txt" | head -25
echo "reports: $out_dir/by_process.txt, by_cause.txt, by_library.txt, by_symbol.txt; perf report -i $out_dir/perf.data"
