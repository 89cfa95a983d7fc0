#!/usr/bin/env bash
# Installs exactly what fourlegs needs and this machine lacks, from Debian 12 packages.
# Non-interactive and idempotent: a second run installs nothing.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  default-jre-headless fastddsgen libfastrtps-dev libfastcdr-dev   # DDS and its IDL compiler
  cyclonedds-dev cyclonedds-tools                                  # the interoperability check
  libeigen3-dev libopencv-dev libode-dev                           # localisation, vision, physics
  libyaml-cpp-dev libcli11-dev libspdlog-dev nlohmann-json3-dev    # config, command line, logs, JSON
  libgtest-dev libgmock-dev libbenchmark-dev                       # tests and benchmarks
  clang-format clang-tidy
  iproute2 nftables                                                # match.hosts: netns (docs/faults.md)
  python3                                                          # deploy/tools (run-folder analysis)
  libzstd-dev zlib1g-dev                                           # the match log: zstd chunks, CRC-32
  libcpp-httplib-dev                                               # the live monitor's web server
  openssl libssl-dev                                               # match.security: certificates (docs/security.md)
  chromium                                                         # the monitor's browser test (headless)
  linux-perf                                                       # deploy/tools/profile_match.sh (docs/performance.md)
  # `fourlegs sweep --engine slurm` and its test's single-node cluster (deploy/tools/slurm_local.sh):
  # the daemons, clients and munge of slurm-wlm, without the metapackage's 30 other packages
  # (-dev headers, MPI and database plugins) that a sweep never uses.
  slurmctld slurmd slurm-client munge
)
# The checks that run in node (tests/js: the match log's independent reader, the monitor in
# headless Chromium) take their packages from npm. A node installed another way (with its own
# npm) is used as it is.
if ! command -v node >/dev/null; then packages+=(nodejs); fi
if ! command -v npm >/dev/null; then packages+=(npm); fi

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

# The npm packages, exactly as package-lock.json pins them, into tests/js/node_modules;
# again only when the lock file changed since.
install_node_packages() {
  local dir
  dir="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/tests/js"
  if [ -f "$dir/node_modules/.package-lock.json" ] && [ "$dir/node_modules/.package-lock.json" -nt "$dir/package-lock.json" ]; then
    echo "setup: the npm packages of tests/js are installed"
    return
  fi
  echo "setup: npm ci in tests/js"
  npm ci --prefix "$dir" --no-audit --no-fund --loglevel=error
}

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: every package is installed"
  install_node_packages
  exit 0
fi

sudo_cmd=()
if [ "$(id -u)" -ne 0 ]; then
  if ! command -v sudo >/dev/null; then
    echo "setup: need root (or sudo) to install: ${missing[*]}" >&2
    exit 1
  fi
  sudo_cmd=(sudo)
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
install_node_packages
