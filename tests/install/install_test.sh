#!/usr/bin/env bash
# Install throwkit into a temporary prefix, then build and run a consumer that uses find_package(throwkit).
set -euo pipefail
build_dir="$1"; src_dir="$2"; sanitize="${3:-}"
# A sanitizer build installs instrumented libraries: the consumer must link the same runtime.
flags=()
case "$sanitize" in
  address) flags=(-DCMAKE_CXX_FLAGS="-fsanitize=address,undefined" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=address,undefined") ;;
  thread) flags=(-DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread") ;;
esac
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build_dir" --prefix "$prefix" >/dev/null
cmake -S "$src_dir/tests/install/consumer" -B "$prefix/consumer-build" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release "${flags[@]}" >/dev/null
cmake --build "$prefix/consumer-build" >/dev/null
"$prefix/consumer-build/consumer" "$src_dir/tests/install/consumer/../../data/two_link.urdf"
test -x "$prefix/bin/throwkit"
test -f "$prefix/share/throwkit/robots/hubo_khr4/hubo_khr4.urdf"
echo "install + find_package(throwkit) OK"
