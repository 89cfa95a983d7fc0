#!/usr/bin/env bash
# Sets up a fresh Debian 12 machine, builds fourlegs and plays the default 4 v 4 match.
# Extra arguments go to `fourlegs match` (for example a config file or --half-secs 60).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
bash "$root/deploy/setup.sh"
bash "$root/deploy/build.sh"
cd "$root"
exec ./build/bin/fourlegs match "${@:-deploy/config/default_match.yaml}"
