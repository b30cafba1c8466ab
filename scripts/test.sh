#!/usr/bin/env bash
# Installs what is missing, builds, and runs the whole test suite:
#   1. the Release build's ctest suite (core, CLI, render snapshots, GUI under Xvfb)
#   2. the core/CLI tests built with AddressSanitizer + UndefinedBehaviorSanitizer
#      (fewer random cases: REPLAN_TEST_SCALE, see scripts/test-sanitize.sh)
#   3. a short libFuzzer run of each file reader (FUZZ_SECONDS, default 15; all four at once),
#      the fuzz targets built in step 2's build on the same sanitized core
# and closes with one "N passed, N failed" line over all of them.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
logs=$(mktemp -d)
asan_dir=${ASAN_BUILD_DIR:-build-asan}

# The sanitizer build (clang: core/CLI tests and the fuzz targets) needs nothing
# from the Release build: it starts beside it at low priority and takes the
# cycles the Release build and its tests leave idle (links, the last files,
# tests waiting on fsync, child processes or Xvfb); its step then finds it done
# or nearly.
SANITIZE_BUILD_ONLY=1 BUILD_DIR=$asan_dir setsid nice -n 10 scripts/test-sanitize.sh >"$logs/sanitize-build.log" 2>&1 &
asan_build=$!
trap '[ -z "$asan_build" ] || kill -- -"$asan_build" 2>/dev/null; rm -rf "$logs"' EXIT

failed_steps=()
run_step() {  # name, command...
  local name=$1 start=$SECONDS
  shift
  echo "== $name" >&2
  if ! "$@" 2>&1 | tee "$logs/$name.log"; then failed_steps+=("$name"); fi
  echo "== $name: $((SECONDS - start)) s" >&2
}

release_tests() {
  scripts/build.sh || return 1
  cd "${BUILD_DIR:-build}" || return 1
  ctest --output-on-failure -j"$(nproc)" --timeout 600
}
run_step release release_tests
# A failed background build is built again, and reported, by the step itself.
start=$SECONDS
wait "$asan_build" || true
asan_build=""
echo "== (waited $((SECONDS - start)) s for the sanitizer build)" >&2
# BUILD_DIR names the Release build only; the sanitizer build has its own.
BUILD_DIR=$asan_dir run_step sanitize scripts/test-sanitize.sh
BUILD_DIR=$asan_dir FUZZ_PREBUILT=1 FUZZ_SECONDS=${FUZZ_SECONDS:-15} run_step fuzz scripts/fuzz-smoke.sh

# ctest prints "N% tests passed, F tests failed out of T"; each clean fuzz target counts as one test.
passed=0
failed=0
for log in "$logs/release.log" "$logs/sanitize.log"; do
  line=$(grep -E "tests failed out of [0-9]+" "$log" | tail -n1 || true)
  if [ -z "$line" ]; then failed=$((failed + 1)); continue; fi
  f=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\1/' <<<"$line")
  t=$(sed -E 's/.* ([0-9]+) tests failed out of ([0-9]+).*/\2/' <<<"$line")
  passed=$((passed + t - f))
  failed=$((failed + f))
done
# One "NAME: ... exit status S" line per fuzz target (scripts/fuzz-smoke.sh); none is a failure.
fuzz_ran=$(grep -cE "^fuzz_[a-z_]+: .*exit status [0-9]+$" "$logs/fuzz.log" || true)
fuzz_clean=$(grep -cE "^fuzz_[a-z_]+: .*exit status 0$" "$logs/fuzz.log" || true)
[ "$fuzz_ran" -gt 0 ] || fuzz_ran=1
passed=$((passed + fuzz_clean))
failed=$((failed + fuzz_ran - fuzz_clean))

if [ ${#failed_steps[@]} -ne 0 ]; then
  echo "failed steps: ${failed_steps[*]}" >&2
  [ "$failed" -gt 0 ] || failed=${#failed_steps[@]}
fi
echo "$passed passed, $failed failed"
[ ${#failed_steps[@]} -eq 0 ] && [ "$failed" -eq 0 ]
