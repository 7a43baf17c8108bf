#!/usr/bin/env bash
# Install the Debian packages throwkit needs. As root: apt-get (update once, only when something is missing).
# Otherwise: print the apt-get line to run.
set -euo pipefail
PACKAGES=(
  build-essential cmake pkg-config ccache
  libompl-dev libfcl-dev libccd-dev libeigen3-dev liburdfdom-dev liburdfdom-headers-dev
  libcli11-dev nlohmann-json3-dev libgtest-dev libbenchmark-dev liborocos-kdl-dev libtinyxml2-dev
  libassimp-dev python3-matplotlib python3-numpy
  libboost-serialization-dev libboost-filesystem-dev libboost-system-dev libode-dev
)
# Sanitizers and libFuzzer: clang 14 (Debian 12's clang) with its compiler-rt (libclang_rt.fuzzer, asan, ubsan).
if [[ "${THROWKIT_SANITIZE:-}" != "" || "${THROWKIT_FUZZ:-}" != "" ]]; then
  PACKAGES+=(clang libclang-rt-14-dev llvm)
fi
missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg -s "$p" 2>/dev/null | grep -q "^Status: install ok installed"; then
    missing+=("$p")
  fi
done
if [[ ${#missing[@]} -eq 0 ]]; then
  exit 0
fi
if [[ $(id -u) -ne 0 ]]; then
  echo "throwkit needs these Debian packages; run as root:" >&2
  echo "  apt-get update && DEBIAN_FRONTEND=noninteractive apt-get install -y ${missing[*]}" >&2
  exit 1
fi
echo "installing: ${missing[*]}" >&2
DEBIAN_FRONTEND=noninteractive apt-get update </dev/null
DEBIAN_FRONTEND=noninteractive apt-get install -y "${missing[@]}" </dev/null
