#!/usr/bin/env bash
# Builds the core/CLI tests with AddressSanitizer + UndefinedBehaviorSanitizer
# (-DREPLAN_SANITIZE=ON, no GUI) into ${BUILD_DIR:-build-asan} and runs ctest.
# Any sanitizer report aborts the test that made it, so the run fails.
# SANITIZE_BUILD_ONLY=1: build, do not run (scripts/test.sh builds it early).
#
# clang at -O1 with line tables only: a third of the build time of g++ -O2 -g
# and faster tests; reports still name file:line. Random-case tests run
# REPLAN_TEST_SCALE (default 0.25) of their cases (tests/support/test_scale.h);
# the Release suite runs them all.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=${BUILD_DIR:-build-asan}
jobs=${JOBS:-$(nproc)}

for tool in clang clang++; do
  command -v "$tool" >/dev/null || { echo "test-sanitize: $tool not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
done

# A build dir configured with another compiler (g++ before) cannot switch in
# place: CMake would drop the cache and with it the options below.
cache="$build_dir/CMakeCache.txt"
if [ -f "$cache" ] && ! grep -q '^CMAKE_CXX_COMPILER:[A-Z]*=.*clang++$' "$cache"; then
  rm -rf "$cache" "$build_dir/CMakeFiles"
fi
flags="-O1 -g1 -DNDEBUG"
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DREPLAN_SANITIZE=ON -DREPLAN_BUILD_GUI=OFF \
  -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
  -DCMAKE_C_FLAGS_RELWITHDEBINFO="$flags" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="$flags" >/dev/null
# The core, map-file, navigator and CLI tests (label "core", one target for all
# of them); the OSMesa render and GUI tests run in the Release suite only
# (llvmpipe under ASan is slow and its leaks are not ours).
# Then the libFuzzer targets on the same core (replan_fuzz_targets: scripts/test.sh
# runs them with FUZZ_PREBUILT=1 scripts/fuzz-smoke.sh); a second call, since make
# would build two --target goals one after the other anyway.
if ! { cmake --build "$build_dir" -j"$jobs" --target replan_core_tests &&
  cmake --build "$build_dir" -j"$jobs" --target replan_fuzz_targets; } >"$build_dir/sanitize-build.log" 2>&1; then
  tail -n 40 "$build_dir/sanitize-build.log" >&2
  echo "test-sanitize: build failed (full log: $build_dir/sanitize-build.log)" >&2
  exit 1
fi
[ -z "${SANITIZE_BUILD_ONLY:-}" ] || exit 0

export ASAN_OPTIONS="halt_on_error=1:abort_on_error=1:print_stacktrace=1:detect_leaks=1:check_initialization_order=1:strict_init_order=1:detect_stack_use_after_return=1"
export UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1"
# Leaks inside the OSMesa/llvmpipe driver are not ours; see the file for the scope.
export LSAN_OPTIONS="suppressions=$root/tests/sanitizers/lsan.supp:print_suppressions=0"
export REPLAN_TEST_SCALE=${REPLAN_TEST_SCALE:-0.25}
cd "$build_dir"
ctest --output-on-failure -j"$jobs" --timeout 1800 -L core
