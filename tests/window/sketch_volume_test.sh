#!/usr/bin/env bash
# Usage: sketch_volume_test.sh SYLVA — run from the source root. Both methods on one tree in `sylva view`
# under Xvfb: select a sketched tree (tests/scenes/sketch_spread.json, seen from its front camera), press
# V and drag a bottom and a top line around its upper limbs; save, quit. Check that the saved tree keeps
# its sketch, holds the drawn volume as its root, and grows a crown from the sketched limbs in it.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool jq
cp tests/scenes/sketch_spread.json "$tmp/scene.json"
in_xvfb '
  start_view "$tmp/scene.json" --camera front --hide-ui --validate --width 640 --height 360 --save "$tmp/saved.json"
  xdotool mousemove 320 200 sleep 0.3 click 1 sleep 0.5   # the trunk
  xdotool key v; sleep 0.4
  stroke() { xdotool mousemove $1 sleep 0.3 mousedown 1 sleep 0.3 mousemove $2 sleep 0.3 mousemove $3 sleep 0.3 mouseup 1 sleep 0.5; }
  stroke "240 160" "320 160" "400 160"
  stroke "290 95" "320 95" "350 95"
  sleep 2
  xdotool key ctrl+s; sleep 0.5
  quit_view
'
expect_clean_exit
expect one-volume-drawn jq -e '.drawn_volumes == 1' "$tmp/out.json"
expect sketch-kept jq -e '.version == 2 and (.trees[0].sketch.branches | length == 6)' "$tmp/saved.json"
expect volume-is-the-root jq -e '.trees[0].volumes | length == 1 and (.[0].parent // -1) == -1' "$tmp/saved.json"
"$sylva" inspect "$tmp/saved.json" --json >"$tmp/inspect.json" 2>"$tmp/inspect.err"
expect crown-grown jq -e '.trees[0].grownBranches > 20' "$tmp/inspect.json"
if [ "$failures" -ne 0 ]; then
  show_view_output
  jq -c '.trees[0].volumes' "$tmp/saved.json" 2>/dev/null
  cat "$tmp/inspect.err"
fi
report sketch-volume
