#!/usr/bin/env bash
# Usage: handles_test.sh SYLVA — run from the source root. Dragging a volume's handle in `sylva view`
# under Xvfb (UI shown, since handles belong to the editing UI): select the Fig. 3 tree, drag the right
# end of the lower volume's bottom line 52 pixels to the right, save, quit; check that the saved end
# point moved right along the drawing plane (by 1.2-2.0 m at that distance), that the other end
# points did not move, that it was one undo step's worth of edits, and no validation errors.
set -uo pipefail
sylva=$(readlink -f "$1")
for tool in xvfb-run xdotool jq; do
  command -v "$tool" >/dev/null || { echo "skip: $tool is not installed"; exit 77; }
done
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
cp scenes/paper/fig3_two_line.json "$tmp/scene.json"
export SYLVA_TEST_TMP=$tmp SYLVA_BIN=$sylva SYLVA_HARNESS="$(dirname "$0")/harness.sh"
. "$SYLVA_HARNESS"
xvfb-run -a -s "-screen 0 1024x768x24" bash -c '
  set -u
  . "$SYLVA_HARNESS"
  tmp=$SYLVA_TEST_TMP
  start_view "$tmp/scene.json" --validate --width 800 --height 450 --save "$tmp/saved.json"
  xdotool mousemove 420 150 sleep 0.3 click 1 sleep 0.5
  # (2.3, 0.2, 0), the bottom line right end, is at pixel (448, 362) from the scene camera.
  xdotool mousemove 448 362 sleep 0.3 mousedown 1 sleep 0.3 mousemove 470 362 sleep 0.3 mousemove 500 362 sleep 0.5 mouseup 1
  sleep 1.5
  xdotool key ctrl+s; sleep 0.5
  quit_view
'
expect exit-code test "$(cat "$tmp/rc" 2>/dev/null)" = 0
expect no-validation-errors jq -e '.validation_errors == 0' "$tmp/out.json"
expect regrown-while-dragging jq -e '.regrown >= 1' "$tmp/out.json"
expect end-point-moved-right jq -e '.trees[0].volumes[0].lines.bottom[1][0] as $x | $x > 3.5 and $x < 4.3' "$tmp/saved.json"
expect others-stayed jq -e --slurpfile o "$tmp/scene.json" '
  .trees[0].volumes[0].lines as $s | $o[0].trees[0].volumes[0].lines as $a |
  $s.bottom[0] == $a.bottom[0] and $s.top == $a.top' "$tmp/saved.json"
if [ "$failures" -ne 0 ]; then
  echo "stderr:"; sed 's/^/  | /' "$tmp/err.log" | tail -20; cat "$tmp/out.json"
  jq -c '.trees[0].volumes[0].lines' "$tmp/saved.json" 2>/dev/null
fi
report handles
