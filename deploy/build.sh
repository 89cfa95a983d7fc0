#!/usr/bin/env bash
# Configures and builds fourlegs into build/ (2 parallel jobs: the reference machine has 2 cores).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE="${FOURLEGS_BUILD_TYPE:-RelWithDebInfo}"
cmake --build "$root/build" -j "${FOURLEGS_JOBS:-2}"
