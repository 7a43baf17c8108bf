#!/usr/bin/env bash
# Install what is missing, build Release into build/, and run every test with ctest.
#   ./test.sh                      the whole suite (the label 'long' is excluded; add --long to include it)
#   ./test.sh --sanitize address   ASan+UBSan build in build-asan/ and the whole suite under it
#   ./test.sh --sanitize thread    TSan build in build-tsan/: the tests that run threads (label 'threaded')
#   ./test.sh --fuzz [SECONDS]     clang libFuzzer build in build-fuzz/: each fuzz target for SECONDS (default 30)
# Extra arguments go to ctest (e.g. -R Srm, -j 1).
set -euo pipefail
cd "$(dirname "$0")"
sanitize=""
long=0
fuzz=0
fuzz_seconds=30
ctest_args=()
while [[ $# -gt 0 ]]; do
  case "$1" in
    --sanitize) sanitize="$2"; shift 2 ;;
    --long) long=1; shift ;;
    --fuzz)
      fuzz=1; shift
      if [[ $# -gt 0 && "$1" =~ ^[0-9]+$ ]]; then fuzz_seconds="$1"; shift; fi ;;
    *) ctest_args+=("$1"); shift ;;
  esac
done
if [[ -n "$sanitize" && "$sanitize" != address && "$sanitize" != thread ]]; then
  echo "test.sh: --sanitize takes address or thread (got '$sanitize')" >&2
  exit 2
fi
THROWKIT_SANITIZE="$sanitize" THROWKIT_FUZZ="$([[ $fuzz -eq 1 ]] && echo 1 || true)" ./scripts/install_deps.sh
build=build
cmake_args=(-DCMAKE_BUILD_TYPE=Release)
targets=()
label_args=()
if command -v ccache >/dev/null; then
  cmake_args+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
  # Clones at different paths share the cache: ccache rewrites absolute paths under the checkout to relative
  # ones before hashing (so __FILE__ and include paths match), and does not hash the build directory for -g
  # builds (the debug info then names the directory of whichever clone compiled the object first).
  export CCACHE_BASEDIR="${CCACHE_BASEDIR:-$PWD}"
  export CCACHE_NOHASHDIR="${CCACHE_NOHASHDIR:-true}"
fi
if [[ $fuzz -eq 1 ]]; then
  build=build-fuzz
  cmake_args=(-DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTHROWKIT_FUZZ=ON -DBUILD_TESTS=OFF
              -DBUILD_BENCHMARK=OFF -DTHROWKIT_FUZZ_SECONDS="$fuzz_seconds" "${cmake_args[@]:1}")
  targets=(fuzz_srm fuzz_urdf fuzz_joints fuzz_collision_cases fuzz_walk_plan)
  label_args=(-L fuzz)
elif [[ -n "$sanitize" ]]; then
  build="build-${sanitize/address/asan}"
  build="${build/thread/tsan}"
  cmake_args=(-DCMAKE_BUILD_TYPE=RelWithDebInfo -DTHROWKIT_SANITIZE="$sanitize" -DBUILD_BENCHMARK=OFF "${cmake_args[@]:1}")
  # Sanitizer reports end the test with a non-zero status and a stack trace.
  export ASAN_OPTIONS="${ASAN_OPTIONS:-abort_on_error=1:detect_leaks=1:strict_string_checks=1:check_initialization_order=1}"
  # Third-party leaks only (FCL on a libccd exception path): see the file for why.
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}"
  export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
  export TSAN_OPTIONS="${TSAN_OPTIONS:-halt_on_error=1:second_deadlock_stack=1}"
  if [[ "$sanitize" == thread ]]; then
    targets=(throwkit_cli test_srm_map test_cli_srm test_srm_faults test_collision test_stance_map)
    label_args=(-L threaded)
  fi
fi
jobs=$(nproc 2>/dev/null || echo 2)
cmake -S . -B "$build" "${cmake_args[@]}"
if [[ ${#targets[@]} -gt 0 ]]; then
  cmake --build "$build" -j "$jobs" --target "${targets[@]}"
else
  cmake --build "$build" -j "$jobs"
fi
if [[ ${#label_args[@]} -eq 0 ]]; then
  if [[ $long -eq 0 ]]; then
    label_args=(-LE 'long|fuzz')
  else
    label_args=(-LE fuzz)
  fi
fi
ctest --test-dir "$build" --output-on-failure -j "$jobs" "${label_args[@]}" "${ctest_args[@]}"
