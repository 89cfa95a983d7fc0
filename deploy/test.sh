#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, checks the code's format, builds fourlegs and runs the whole
# test suite: unit tests and the multi-process and interoperability tests. `ctest -L unit` in
# build/ runs the fast ones alone.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/deploy/setup.sh"
bash "$root/deploy/check_format.sh"
bash "$root/deploy/build.sh"
ctest --test-dir "$root/build" --output-on-failure
