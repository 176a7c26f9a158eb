# Sourced by the window tests: starting `sylva view` under Xvfb, quitting it, and counting checks.
# Inside the Xvfb shell: start_view ARGS... launches $SYLVA_BIN view ARGS with stdout in
# $SYLVA_TEST_TMP/out.json and stderr in err.log, waits for its window and focuses it; quit_view
# presses Esc, waits up to 20 s for the process and writes its exit code to rc.
# Outside: expect NAME CMD... runs a check quietly; report NAME prints the tally and fails if any did.

start_view() {
  "$SYLVA_BIN" view "$@" >"$SYLVA_TEST_TMP/out.json" 2>"$SYLVA_TEST_TMP/err.log" &
  VIEW_PID=$!
  local wid
  wid=$(xdotool search --sync --name "^Sylva" | head -1)
  xdotool windowfocus "$wid"
  VIEW_WINDOW=$wid
  sleep 2
}

quit_view() {
  xdotool key Escape
  for _ in $(seq 1 100); do kill -0 "$VIEW_PID" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$VIEW_PID" 2>/dev/null; then
    echo "sylva view did not exit on Esc"
    kill "$VIEW_PID"
    return 1
  fi
  wait "$VIEW_PID"
  echo $? >"$SYLVA_TEST_TMP/rc"
}

passes=0
failures=0
expect() {
  local name=$1
  shift
  if "$@" >/dev/null 2>&1; then passes=$((passes + 1)); else echo "FAIL $name"; failures=$((failures + 1)); fi
}

report() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
