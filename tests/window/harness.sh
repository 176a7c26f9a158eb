# Sourced by the window tests: starting `sylva view` under Xvfb, quitting it, and counting checks.
#
# Outside Xvfb:
#   window_test_setup SYLVA TOOL...  skips the test (exit 77) unless every TOOL is installed; sets
#                                    $sylva (absolute) and $tmp (removed on exit) and exports what the
#                                    shell under Xvfb needs, and XDG_STATE_HOME=$tmp/state (where the
#                                    windows autosave)
#   in_xvfb SCRIPT                   runs SCRIPT under Xvfb with this file sourced and $tmp set
#   expect NAME CMD...               runs a check quietly; report NAME prints the tally and fails if any did
#   expect_clean_exit                the view exited with 0 and reported no validation errors
#   tree_hash SCENE                  the hash `sylva grow` gives the scene's first tree
#   show_view_output                 prints the view's stderr (tail) and stdout, for a failed test
#   keep_screenshots NAME            copies the screenshots to ${SYLVA_TEST_KEEP:-/tmp}/NAME
# Inside Xvfb:
#   start_view ARGS...               launches $SYLVA_BIN view ARGS with stdout in $SYLVA_TEST_TMP/out.json
#                                    and stderr in err.log, waits for its window and focuses it
#   quit_view                        presses Esc, waits up to 20 s for the process and writes its exit
#                                    code to rc
#   shot NAME                        saves the 640x360 view at the screen's corner as $tmp/NAME.png
#   polyline_moves STEP PAUSE X0 Y0 X1 Y1 ...
#                                    the xdotool moves along the polyline, in steps of at most STEP
#                                    pixels, PAUSE seconds each (for a drag: between its press and release)

window_test_setup() {
  sylva=$(readlink -f "$1")
  shift
  local tool
  for tool in xvfb-run "$@"; do
    command -v "$tool" >/dev/null || { echo "skip: $tool is not installed"; exit 77; }
  done
  tmp=$(mktemp -d)
  trap 'rm -rf "$tmp"' EXIT
  # The windows' recovery files (sylva view's autosave) go under $tmp, not the user's home.
  export XDG_STATE_HOME=$tmp/state
  export SYLVA_TEST_TMP=$tmp SYLVA_BIN=$sylva SYLVA_HARNESS="${BASH_SOURCE[0]}"
}

in_xvfb() {
  xvfb-run -a -s "-screen 0 1024x768x24" bash -c "set -u; . \"\$SYLVA_HARNESS\"; tmp=\$SYLVA_TEST_TMP; $1"
}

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

shot() { import -window root -crop 640x360+0+0 "$SYLVA_TEST_TMP/$1.png"; }

polyline_moves() {
  local step=$1 pause=$2
  shift 2
  echo "$@" | awk -v step="$step" -v pause="$pause" '{
    for (k = 3; k < NF; k += 2) {
      x0 = $(k - 2); y0 = $(k - 1); x1 = $k; y1 = $(k + 1)
      n = int(sqrt((x1 - x0)^2 + (y1 - y0)^2) / step) + 1
      for (i = 1; i <= n; ++i)
        printf " mousemove %d %d sleep %s", x0 + (x1 - x0) * i / n + 0.5, y0 + (y1 - y0) * i / n + 0.5, pause
    } }'
}

passes=0
failures=0
expect() {
  local name=$1
  shift
  if "$@" >/dev/null 2>&1; then passes=$((passes + 1)); else echo "FAIL $name"; failures=$((failures + 1)); fi
}

expect_clean_exit() {
  expect exit-code test "$(cat "$tmp/rc" 2>/dev/null)" = 0
  expect no-validation-errors jq -e '.validation_errors == 0' "$tmp/out.json"
}

tree_hash() { "$sylva" grow "$1" --json 2>/dev/null | jq -r '.trees[0].hash'; }

show_view_output() {
  echo "stderr of sylva view:"; sed 's/^/  | /' "$tmp/err.log" | tail -20
  echo "stdout:"; cat "$tmp/out.json"
}

keep_screenshots() {
  local dir="${SYLVA_TEST_KEEP:-/tmp}/$1"
  mkdir -p "$dir" && cp "$tmp"/*.png "$dir/"
}

report() {
  echo "$1: $passes passed, $failures failed"
  [ "$failures" -eq 0 ]
}
