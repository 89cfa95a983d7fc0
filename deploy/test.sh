#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, checks the code's format, builds fourlegs and runs the whole
# test suite: unit, multi-process, interoperability and scenario tests. Each stage prints its
# time; the first failing stage ends the run. `ctest -L unit` in build/ runs the fast tests alone.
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
stage build env FOURLEGS_DEBUG_INFO=0 bash "$root/deploy/build.sh"
stage tests ctest --test-dir "$root/build" --output-on-failure
echo "== every stage passed in $SECONDS s"
