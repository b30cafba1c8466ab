#!/usr/bin/env bash
# Remakes the README screenshots from the real `replan` binary under Xvfb:
# a window filling a screen of the given size (no window manager), keys sent
# with xdotool, the screen grabbed with ImageMagick's import.
# usage: scripts/screenshots.sh [build/app/replan] [assets/screenshots]
set -eu
bin=${1:-build/app/replan}
out=${2:-assets/screenshots}
maps=$(cd "$(dirname "$0")/../assets/maps" && pwd)
mkdir -p "$out"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

# shot WIDTH HEIGHT OUTPUT.png "KEYS..." REPLAN-ARGS...
shot() {
  local w=$1 h=$2 png=$3 keys=$4
  shift 4
  local dir="$tmp/$w-$h" xvfb app
  mkdir -p "$dir/config"
  printf 'window_width=%s\nwindow_height=%s\ntheme=dark\n' "$w" "$h" >"$dir/config/settings.ini"
  exec 3>"$dir/display"
  Xvfb -displayfd 3 -screen 0 "${w}x${h}x24" -nolisten tcp >"$dir/xvfb.log" 2>&1 &
  xvfb=$!
  exec 3>&-
  for _ in $(seq 100); do [ -s "$dir/display" ] && break; sleep 0.1; done
  export DISPLAY=":$(head -n1 "$dir/display")"
  REPLAN_CONFIG_DIR="$dir/config" "$bin" --config "$dir/config" "$@" >"$dir/replan.log" 2>&1 &
  app=$!
  for _ in $(seq 150); do xdotool search --name '^replan' >/dev/null 2>&1 && break; sleep 0.1; done
  sleep 1
  xdotool mousemove $((w / 2)) $((h / 2))  # keyboard focus follows the pointer
  for k in $keys; do
    case "$k" in
      wait*) sleep "${k#wait}" ;;
      *) xdotool key "$k"; sleep 0.2 ;;
    esac
  done
  xdotool mousemove "$w" "$h"  # no hover tooltip in the picture
  sleep 1
  import -window root "$png"
  kill "$app" 2>/dev/null || true
  wait "$app" 2>/dev/null || true
  kill "$xvfb" 2>/dev/null || true
  wait "$xvfb" 2>/dev/null || true
  echo "wrote $png"
}

# Compare mode, two panes side by side, the run finished: the summary below them.
shot 1600 900 "$out/compare-1600x900.png" "End wait2" --planner astar,dstar-lite --unknown "$maps/demo.map"
# Presentation mode (light theme, larger numbers and markers): A* ten moves into its run, two zoom steps in.
shot 1280 720 "$out/presentation-1280x720.png" "p m m m m m m m m m m equal equal" --planner astar --known "$maps/demo.map"
# A lesson in presentation mode: lesson 2 played to its second pause (the agents have just sensed the wall).
lessons=$(cd "$(dirname "$0")/../assets/lessons" && pwd)
shot 1280 720 "$out/lesson-presentation-1280x720.png" "p wait4 space wait3" "$lessons/02-replan-vs-repair.lesson"
