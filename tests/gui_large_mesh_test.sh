#!/usr/bin/env bash
# The real `replan` window never aborts on a frame with more than 65,536
# vertices (ImGui's 16-bit indices): a finished run with an 80,400-cell plan
# and trail on a 401x401 serpentine map, and den520d at 1920x1080, each zoomed
# in through every wheel step where cell numbers switch on and out again.
# usage: gui_large_mesh_test.sh PATH/TO/replan OUTPUT_DIR ASSETS_DIR
set -u
bin=${1:?replan binary}
out=${2:?output folder}
assets=${3:?assets folder}
name=gui_large_mesh
source "$(dirname "$0")/support/xvfb_app.sh"
rm -rf "$out" && mkdir -p "$out"

# 401 rows: even rows open, odd rows walls with one gap at alternating ends,
# so the only path from the top-left corner walks every open row.
serpentine() {  # N FILE
  awk -v n="$1" 'BEGIN {
    printf "type octile\nheight %d\nwidth %d\nmap\n", n, n
    open = ""; wall = ""
    for (x = 0; x < n - 1; x++) { open = open "."; wall = wall "@" }
    for (y = 0; y < n; y++) {
      if (y % 2 == 0) print open "."
      else if ((y - 1) / 2 % 2 == 0) print wall "."
      else print "." wall
    }
  }' >"$2"
}
serpentine 401 "$out/serp401.map"
printf 'version 1\n0\tserp401.map\t401\t401\t0\t0\t0\t400\t80400\n' >"$out/serp401.map.start.scen"

xvfb_start "$out" 1920x1080
zoom_through() {  # what: wheel in 30 steps (x1.15 each: past where numbers switch on, 16 px cells) and out again
  step mousemove 960 540
  local i
  for i in $(seq 30); do
    timeout 5 xdotool click 4 || fail "xdotool click failed"
    sleep 0.05
    [ $((i % 5)) -eq 0 ] && app_alive "zooming in ($1, wheel step $i)"
  done
  for i in $(seq 30); do
    timeout 5 xdotool click 5 || fail "xdotool click failed"
    sleep 0.05
    [ $((i % 5)) -eq 0 ] && app_alive "zooming out ($1, wheel step $i)"
  done
  sleep 0.5
  app_alive "after zooming ($1)"
}
run_case() {  # what, wait seconds, replan args...
  local what=$1 wait_s=$2
  shift 2
  local config="$out/config-$what"
  mkdir -p "$config"
  printf 'window_width=1920\nwindow_height=1080\n' >"$config/settings.ini"
  app_start "$out" "$config" "$@"
  app_window
  step mousemove 960 540
  step key End
  sleep "$wait_s"
  app_alive "running to the end ($what)"
  zoom_through "$what"
  shot "$out/$what.png"
  app_stop
  [ "$app_rc" -eq 0 ] || fail "replan exited with code $app_rc ($what)"
  if grep -q "Too many vertices" "$app_log"; then fail "ImGui's vertex assertion in the log ($what)"; fi
  echo "$name: $what: alive through every zoom step"
}
run_case serpentine 6 --planner astar --known "$out/serp401.map"
run_case den520d 4 --planner astar --known "$assets/maps/den520d.map"
echo "$name: OK"
