#!/usr/bin/env bash
# Builds the libFuzzer targets with clang into ${BUILD_DIR:-build-fuzz} and runs
# each for ${FUZZ_SECONDS:-30} s, all four at once, on a copy of its seed
# corpus (tests/fuzz/corpus stays untouched). Fails on any crash, leak, timeout
# or out-of-memory input; the reproducer is left in <build>/fuzz-artifacts/<target>/.
# FUZZ_BUILD_ONLY=1: build, do not run. FUZZ_PREBUILT=1: run the targets already
# built in BUILD_DIR (scripts/test.sh: the sanitizer build, scripts/test-sanitize.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
build_dir=${BUILD_DIR:-build-fuzz}
seconds=${FUZZ_SECONDS:-30}
jobs=${JOBS:-$(nproc)}

for tool in clang clang++; do
  command -v "$tool" >/dev/null || { echo "fuzz-smoke: $tool not found (apt-get install clang libclang-rt-14-dev)" >&2; exit 1; }
done

if [ -n "${FUZZ_PREBUILT:-}" ]; then
  for name in map scen changes lesson; do
    [ -x "$build_dir/fuzz_$name" ] || { echo "fuzz-smoke: $build_dir/fuzz_$name not built" >&2; exit 1; }
  done
else
  cmake -S . -B "$build_dir" -DREPLAN_FUZZ=ON -DCMAKE_BUILD_TYPE=Release \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ >/dev/null
  if ! cmake --build "$build_dir" -j"$jobs" --target fuzz_map fuzz_scen fuzz_changes fuzz_lesson >"$build_dir/fuzz-build.log" 2>&1; then
    tail -n 40 "$build_dir/fuzz-build.log" >&2
    echo "fuzz-smoke: build failed (full log: $build_dir/fuzz-build.log)" >&2
    exit 1
  fi
fi
[ -z "${FUZZ_BUILD_ONLY:-}" ] || exit 0

# All four run at the same time (each is one process bounded by wall time), so
# the step takes FUZZ_SECONDS however many cores there are.
pids=()
trap 'kill "${pids[@]}" 2>/dev/null' INT TERM
for name in map scen changes lesson; do
  corpus="$build_dir/fuzz-corpus/$name"
  artifacts="$build_dir/fuzz-artifacts/$name"
  rm -rf "$corpus" "$artifacts"
  mkdir -p "$corpus" "$artifacts"
  cp -r "$root/tests/fuzz/corpus/$name/." "$corpus/"
  "$build_dir/fuzz_$name" "$corpus" -max_total_time="$seconds" -print_final_stats=1 -timeout=10 \
    -rss_limit_mb=2048 -artifact_prefix="$artifacts/" >"$build_dir/fuzz-$name.log" 2>&1 &
  pids+=($!)
done
echo "fuzz-smoke: fuzz_map, fuzz_scen, fuzz_changes, fuzz_lesson for ${seconds} s each, side by side" >&2

failed=()
i=0
for name in map scen changes lesson; do
  artifacts="$build_dir/fuzz-artifacts/$name"
  log="$build_dir/fuzz-$name.log"
  status=0
  wait "${pids[$i]}" || status=$?
  i=$((i + 1))
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n1)
  echo "fuzz_$name: ${execs:-?} executions in ${seconds} s, exit status $status" >&2
  if [ "$status" -ne 0 ] || [ -n "$(ls -A "$artifacts")" ]; then
    echo "fuzz-smoke: fuzz_$name FAILED; tail of $log:" >&2
    tail -n 40 "$log" >&2
    failed+=("fuzz_$name")
  fi
done
trap - INT TERM

if [ ${#failed[@]} -ne 0 ]; then
  echo "fuzz-smoke: failures in ${failed[*]}" >&2
  exit 1
fi
echo "fuzz-smoke: all targets clean" >&2
