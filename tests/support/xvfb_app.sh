# Shared by the tests that drive the real `replan` window under Xvfb with
# xdotool (source it; set -u friendly). No window manager runs under bare
# Xvfb, so keyboard focus follows the pointer: move it onto the window first.
#   xvfb_start OUT WxH       own Xvfb on a free display; exports DISPLAY
#   app_start OUT CONFIG ARGS...   replan with REPLAN_CONFIG_DIR=CONFIG, log in OUT/replan.log
#   app_window               waits for the window (sets wid); fails after 15 s
#   step ARGS...             one xdotool command, then a short pause
#   app_alive WHAT           fails (with the log) if replan is gone
#   shot FILE                a screenshot of the whole screen
#   app_stop                 SIGTERM, waits; sets app_rc
# Needs: bin (the replan binary), name (the test's name, for messages).
xvfb_pid=""
app_pid=""
app_rc=""
xvfb_cleanup() {
  [ -n "$app_pid" ] && kill "$app_pid" 2>/dev/null
  [ -n "$xvfb_pid" ] && kill "$xvfb_pid" 2>/dev/null
  wait 2>/dev/null
}
trap xvfb_cleanup EXIT
fail() {
  echo "$name: FAIL: $*" >&2
  [ -n "${app_log:-}" ] && [ -f "$app_log" ] && sed 's/^/  replan: /' "$app_log" | tail -n 40 >&2
  exit 1
}
xvfb_start() {  # OUT WxH
  local out=$1 size=$2
  exec 3>"$out/display"
  Xvfb -displayfd 3 -screen 0 "${size}x24" -nolisten tcp >"$out/xvfb.log" 2>&1 &
  xvfb_pid=$!
  exec 3>&-
  for _ in $(seq 100); do [ -s "$out/display" ] && break; sleep 0.1; done
  [ -s "$out/display" ] || fail "Xvfb did not start ($(cat "$out/xvfb.log"))"
  export DISPLAY=":$(head -n1 "$out/display")"
}
app_start() {  # OUT CONFIG ARGS...
  local out=$1 config=$2
  shift 2
  app_log="$out/replan.log"
  REPLAN_CONFIG_DIR="$config" "$bin" "$@" >"$app_log" 2>&1 &
  app_pid=$!
}
app_window() {
  wid=""
  for _ in $(seq 150); do
    wid=$(timeout 5 xdotool search --name '^replan' 2>/dev/null | head -n1)
    [ -n "$wid" ] && return 0
    kill -0 "$app_pid" 2>/dev/null || fail "replan exited before opening its window"
    sleep 0.1
  done
  fail "no replan window after 15 s"
}
step() { timeout 10 xdotool "$@" || fail "xdotool $* failed"; sleep "${step_pause:-0.25}"; }
app_alive() {
  kill -0 "$app_pid" 2>/dev/null && return 0
  wait "$app_pid"
  local rc=$?
  app_pid=""
  fail "replan died $1 (exit $rc)"
}
shot() { timeout 30 import -window root "$1" || fail "import could not capture the screen"; }
app_stop() {
  kill -TERM "$app_pid"
  for _ in $(seq 100); do kill -0 "$app_pid" 2>/dev/null || break; sleep 0.1; done
  kill -0 "$app_pid" 2>/dev/null && fail "replan did not quit within 10 s of SIGTERM"
  wait "$app_pid"
  app_rc=$?
  app_pid=""
}
