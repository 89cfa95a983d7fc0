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
)

missing=()
for package in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$package")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: every package is installed"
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
