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

xvfb_pid=""
app_pid=""
cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
}
trap cleanup EXIT
fail() { echo "gui_smoke: FAIL: $*" >&2; [ -f "$out/replan.log" ] && sed 's/^/  replan: /' "$out/replan.log" >&2; exit 1; }

# Xvfb picks a free display itself and writes its number to fd 3.
exec 3>"$out/display"
Xvfb -displayfd 3 -screen 0 1280x800x24 -nolisten tcp >"$out/xvfb.log" 2>&1 &
xvfb_pid=$!
exec 3>&-
for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
[ -s "$out/display" ] || fail "Xvfb did not start ($(cat "$out/xvfb.log"))"
export DISPLAY=":$(head -n1 "$out/display")"
echo "gui_smoke: Xvfb on $DISPLAY"

mkdir -p "$config"
printf 'screenshot_dir=%s\n' "$out" >"$config/settings.ini"
REPLAN_CONFIG_DIR="$config" "$bin" ${map:+"$map"} >"$out/replan.log" 2>&1 &
app_pid=$!
wid=""
for _ in $(seq 150); do
  wid=$(timeout 5 xdotool search --name '^replan' 2>/dev/null | head -n1)
  [ -n "$wid" ] && break
  kill -0 "$app_pid" 2>/dev/null || fail "replan exited before opening its window"
  sleep 0.1
done
[ -n "$wid" ] || fail "no replan window after 15 s"
echo "gui_smoke: window $wid"
sleep 1
if [ -n "$map" ]; then
  name=$(timeout 5 xdotool getwindowname "$wid")
  echo "gui_smoke: window title '$name'"
  case "$name" in *"$(basename "$map")"*) ;; *) fail "the map from the command line is not open (title '$name')" ;; esac
fi

step() { timeout 10 xdotool "$@" || fail "xdotool $* failed"; sleep 0.25; }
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
kill -TERM "$app_pid"
for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
kill -0 "$app_pid" 2>/dev/null && fail "replan did not quit within 10 s of SIGTERM"
wait "$app_pid"
rc=$?
app_pid=""
[ "$rc" -eq 0 ] || fail "replan exited with code $rc"
[ -f "$config/settings.ini" ] || fail "settings.ini was not written"
[ -f "$config/autosave.map" ] || fail "the unsaved map was not autosaved on quit"
echo "gui_smoke: OK"
