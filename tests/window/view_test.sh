#!/usr/bin/env bash
# Usage: view_test.sh SYLVA — run from the source root. Opens `sylva view` on the Fig. 3 scene under
# Xvfb with the UI hidden, flies forward with W, clicks the tree to select it, looks right with a
# right-button drag, resizes the window to 0x0 and back, quits with Esc, and checks what happened.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool import convert jq
in_xvfb '
  start_view scenes/paper/fig3_two_line.json --hide-ui --validate --width 640 --height 360
  shot before
  xdotool keydown w; sleep 1.5; xdotool keyup w; sleep 0.5
  shot forward
  xdotool mousemove 330 120 sleep 0.2 click 1 sleep 0.5
  xdotool mousemove 320 180 sleep 0.2 mousedown 3 sleep 0.2 mousemove 360 180 sleep 0.3 mousemove 400 180 sleep 0.3 mouseup 3
  sleep 0.5
  shot turned
  xdotool windowsize "$VIEW_WINDOW" 0 0; sleep 1
  xdotool windowsize "$VIEW_WINDOW" 640 360; sleep 1
  quit_view
'
sky_fraction() { # the share of sky-blue pixels in the image's upper half
  convert "$1" -crop 640x180+0+0 -fx '(b > r + 0.06) ? 1 : 0' -format '%[fx:mean]' info:
}
expect_clean_exit
expect pose-printed jq -e '.camera.position | length == 3' "$tmp/out.json"
expect frames-drawn jq -e '.frames > 10' "$tmp/out.json"
# The time to a finished picture (every tree at its final level of detail), printed and reported.
expect ready-printed grep -Eq '^ready in [0-9]+[.][0-9]{2} s: every tree at its final level of detail' "$tmp/err.log"
expect ready-reported jq -e '.ready_seconds > 0 and .ready_seconds < 600' "$tmp/out.json"
expect click-selects-the-tree jq -e '.selected == 0' "$tmp/out.json"
# The scene's camera: moving forward is along (target - position); turning right is toward its right.
cam=$(jq -c '.cameras[0]' scenes/paper/fig3_two_line.json)
expect w-flies-forward jq -e --argjson c "$cam" '
  ($c.target | .[0] - $c.position[0]) as $fx | ($c.target | .[2] - $c.position[2]) as $fz |
  (($fx * $fx + $fz * $fz) | sqrt) as $n |
  ((.camera.position[0] - $c.position[0]) * $fx + (.camera.position[2] - $c.position[2]) * $fz) / $n > 2' "$tmp/out.json"
expect drag-turns-right jq -e --argjson c "$cam" '
  ($c.target | .[0] - $c.position[0]) as $fx | ($c.target | .[2] - $c.position[2]) as $fz |
  (.camera.forward[0] * (-$fz) + .camera.forward[2] * $fx) / (($fx * $fx + $fz * $fz) | sqrt) > 0.05' "$tmp/out.json"
# Flying toward the tree makes it fill more of the view: less sky above the horizon.
before=$(sky_fraction "$tmp/before.png"); forward=$(sky_fraction "$tmp/forward.png")
expect tree-grows-in-view awk -v a="$before" -v b="$forward" 'BEGIN { exit !(b < a - 0.02) }'
expect turned-view-changed test "$(compare -metric AE "$tmp/forward.png" "$tmp/turned.png" null: 2>&1)" -gt 1000
if [ "$failures" -ne 0 ]; then
  show_view_output
  echo "sky fraction before $before, after flying forward $forward"
  keep_screenshots sylva-view-test
fi
report window
