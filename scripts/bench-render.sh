#!/usr/bin/env bash
# Frames/s of `replan-cli render` for the demo at 800x800, one export per
# format (PNG frames, MP4, WebM, GIF), with the machine's load before and
# after: on a shared machine the CPU ms per frame is the steadier number.
#   scripts/bench-render.sh [build-dir] [extra render options...]
set -euo pipefail
build=${1:-build}
shift || true
cli="$build/app/replan-cli"
[ -x "$cli" ] || { echo "bench-render: no $cli (build replan-cli first)" >&2; exit 1; }
out=$(mktemp -d)
trap 'rm -rf "$out"' EXIT
echo "load before: $(uptime)"
for target in frames run.mp4 run.webm run.gif; do
  "$cli" render --size 800x800 "$@" --out "$out/$target" 2>&1 >/dev/null | grep 'frames/s'
done
echo "load after:  $(uptime)"
