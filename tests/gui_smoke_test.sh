#!/usr/bin/env bash
# Smoke test of the real `replan` binary: starts it under its own Xvfb, waits
# for the window, sends keys and clicks with xdotool, takes a screenshot and
# checks it is not blank, checks that Ctrl+Q asks about the unsaved map,
# quits with SIGTERM and checks the exit code, the saved settings and the
# autosave of the unsaved map.
# usage: gui_smoke_test.sh PATH/TO/replan OUTPUT_DIR [MAP_TO_OPEN]
set -u
bin=${1:?replan binary}
out=${2:?output folder}
map=${3:-}
mkdir -p "$out"
rm -rf "$out/config" "$out"/*.png
config="$out/config"

name=gui_smoke
source "$(dirname "$0")/support/xvfb_app.sh"

xvfb_start "$out" 1280x800
echo "gui_smoke: Xvfb on $DISPLAY"

mkdir -p "$config"
printf 'screenshot_dir=%s\n' "$out" >"$config/settings.ini"
app_start "$out" "$config" ${map:+"$map"}
app_window
echo "gui_smoke: window $wid"
sleep 1
if [ -n "$map" ]; then
  title=$(timeout 5 xdotool getwindowname "$wid")
  echo "gui_smoke: window title '$title'"
  case "$title" in *"$(basename "$map")"*) ;; *) fail "the map from the command line is not open (title '$title')" ;; esac
fi

# No window manager: keyboard focus follows the pointer.
step mousemove 640 420
# Paint a short wall in the middle of the grid with a slow drag.
step mousemove 600 300
step mousedown 1
for x in 610 620 630 640 650 660; do step mousemove "$x" 300; done
step mouseup 1
step key c          # compare mode, two panes
step key n          # start the runs
step key n
step key space      # play
sleep 1.5
step key space      # pause
step key F12        # screenshot of the panes, drawn by render::drawFrame into the GLX back buffer
step key F1         # help window
sleep 0.5
timeout 30 import -window root "$out/shot.png" || fail "import could not capture the screen"
sd=$(timeout 30 identify -format '%[fx:standard_deviation]' "$out/shot.png") || fail "identify failed"
echo "gui_smoke: screenshot standard deviation $sd"
awk -v sd="$sd" 'BEGIN { exit !(sd > 0.05) }' || fail "the screenshot looks blank (sd $sd)"
colours=$(timeout 30 identify -format '%k' "$out/shot.png")
echo "gui_smoke: $colours colours"
[ "$colours" -gt 50 ] || fail "the screenshot has only $colours colours"

shots=("$out"/replan-*.png)
[ -f "${shots[0]}" ] || fail "F12 wrote no screenshot into $out"
shot_sd=$(timeout 30 identify -format '%[fx:standard_deviation]' "${shots[0]}") || fail "identify failed on ${shots[0]}"
echo "gui_smoke: F12 screenshot $(identify -format '%wx%h' "${shots[0]}"), standard deviation $shot_sd"
awk -v sd="$shot_sd" 'BEGIN { exit !(sd > 0.05) }' || fail "the F12 screenshot looks blank (sd $shot_sd)"

step key F1
# The painted wall is unsaved: Ctrl+Q asks (Save / Discard / Cancel) instead of quitting.
step key ctrl+q
sleep 1
kill -0 "$app_pid" 2>/dev/null || fail "replan quit on Ctrl+Q without asking about the unsaved changes"
step key Escape     # Cancel
sleep 0.5
kill -0 "$app_pid" 2>/dev/null || fail "replan quit after Cancel"
# SIGTERM (logout) quits without asking, through the autosave.
app_stop
[ "$app_rc" -eq 0 ] || fail "replan exited with code $app_rc"
[ -f "$config/settings.ini" ] || fail "settings.ini was not written"
[ -f "$config/autosave.map" ] || fail "the unsaved map was not autosaved on quit"
echo "gui_smoke: OK"
