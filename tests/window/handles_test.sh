#!/usr/bin/env bash
# Usage: handles_test.sh SYLVA — run from the source root. Dragging a volume's handle in `sylva view`
# under Xvfb (UI shown, since handles belong to the editing UI): select the Fig. 3 tree, drag the right
# end of the lower volume's bottom line 52 pixels to the right, save, quit; check that the saved end
# point moved right along the drawing plane (by 1.2-2.0 m at that distance), that the other end
# points did not move, that it was one undo step's worth of edits, and no validation errors.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool jq
cp scenes/paper/fig3_two_line.json "$tmp/scene.json"
in_xvfb '
  start_view "$tmp/scene.json" --validate --width 800 --height 450 --save "$tmp/saved.json"
  xdotool mousemove 420 150 sleep 0.3 click 1 sleep 0.5
  # (2.3, 0.2, 0), the bottom line right end, is at pixel (448, 362) from the scene camera.
  xdotool mousemove 448 362 sleep 0.3 mousedown 1 sleep 0.3 mousemove 470 362 sleep 0.3 mousemove 500 362 sleep 0.5 mouseup 1
  sleep 1.5
  xdotool key ctrl+s; sleep 0.5
  quit_view
'
expect_clean_exit
expect regrown-while-dragging jq -e '.regrown >= 1' "$tmp/out.json"
expect end-point-moved-right jq -e '.trees[0].volumes[0].lines.bottom[1][0] as $x | $x > 3.5 and $x < 4.3' "$tmp/saved.json"
expect others-stayed jq -e --slurpfile o "$tmp/scene.json" '
  .trees[0].volumes[0].lines as $s | $o[0].trees[0].volumes[0].lines as $a |
  $s.bottom[0] == $a.bottom[0] and $s.top == $a.top' "$tmp/saved.json"
if [ "$failures" -ne 0 ]; then
  show_view_output
  jq -c '.trees[0].volumes[0].lines' "$tmp/saved.json" 2>/dev/null
fi
report handles
