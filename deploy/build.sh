#!/usr/bin/env bash
# Configures and builds fourlegs into build/ (2 parallel jobs: the reference machine has 2 cores).
# usage: deploy/build.sh [target...]   (default: everything; the groups are in
# cmake/FourlegsTargets.cmake, e.g. fourlegs_processes, fourlegs_tests_unit)
# FOURLEGS_DEBUG_INFO=0 (deploy/test.sh) builds the default RelWithDebInfo without -g: the same
# -O2 code in less compile time.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
flags=(-DCMAKE_BUILD_TYPE="${FOURLEGS_BUILD_TYPE:-RelWithDebInfo}")
if [ "${FOURLEGS_DEBUG_INFO:-1}" = 0 ]; then
  flags+=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG")
else
  flags+=(-DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG" -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -g -DNDEBUG")
fi
cmake -S "$root" -B "$root/build" "${flags[@]}"
targets=()
[ $# -gt 0 ] && targets=(--target "$@")
cmake --build "$root/build" -j "${FOURLEGS_JOBS:-2}" "${targets[@]}"
