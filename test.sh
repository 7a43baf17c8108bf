#!/usr/bin/env bash
# Install what is missing, build Release into build/, and run every test with ctest.
#   ./test.sh                      the whole suite (the label 'long' is excluded; add --long to include it)
#   ./test.sh --sanitize address   ASan+UBSan build in build-asan/ and the whole suite under it
#   ./test.sh --sanitize thread    TSan build in build-tsan/ (threaded tests)
set -euo pipefail
cd "$(dirname "$0")"
sanitize=""
long=0
ctest_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) sanitize="$2"; shift 2 ;;
    --long) long=1; shift ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done
THROWKIT_SANITIZE="$sanitize" ./scripts/install_deps.sh
build=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
if [[ -n "$sanitize" ]]; then
  build="build-${sanitize/address/asan}"
  build="${build/thread/tsan}"
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DTHROWKIT_SANITIZE="$sanitize" -DBUILD_BENCHMARK=OFF)
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build" "${cmake_args[@]}"
cmake --build "$build" -j "$jobs"
label_args=()
if [[ $long -eq 0 ]]; then
  label_args=(-LE long)
fi
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${label_args[@]}" "${ctest_args[@]}"
