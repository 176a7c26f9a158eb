#!/usr/bin/env bash
# Usage: sketch_test.sh SYLVA — run from the source root. The sketch tool in `sylva view` under Xvfb, as
# a person would use it: on a flat, empty canvas seen horizontally (sketch_canvas.json), press K, click
# the terrain to plant a sketched tree, draw a trunk and a branch with two outline strokes each, turn
# the view (right drag: the sketch spreads into 3D), cut the branch with a stroke across it, double-click
# the trunk (predicted branches), lasso the predictions, Ctrl+drag a diamond (the leaf shape), save
# (Ctrl+S), quit. Check that the saved document holds one sketched tree with the trunk, the branch (cut:
# shorter than drawn), the picked predictions and a triangle-shaped leaf blade; that replaying the command log on the scene gives the saved file byte for byte; that the
# outline strokes in the log are the mouse paths (within 2 px); and that there were no validation errors.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool jq awk cmp
scene=tests/window/sketch_canvas.json
# The window is 640x360 with the scene's camera (fovY 50, level): the ground point below the camera's
# target, (0, 0, 0), is pixel (320, 276). The outlines, window pixels "x0 y0 x1 y1":
export TRUNK_L="312 276 316 130" TRUNK_R="328 276 324 130" BRANCH_L="330 196 420 150" BRANCH_R="330 206 420 158"
export LOOK_DX=25 # the right drag turns the view by 25 * 0.004 rad (FlyCamera's look rate)
# A pixel of the first view where it appears after the view turned right by LOOK_DX (a turn about the
# eye moves every point by the same homography, whatever its depth, so the spread sketch is there).
turned() {
  awk -v x="$1" -v y="$2" -v a="$(awk -v d=$LOOK_DX 'BEGIN { print d * 0.004 }')" 'BEGIN {
    f = 180 / (sin(25 * 3.14159265358979 / 180) / cos(25 * 3.14159265358979 / 180)); t = sin(a) / cos(a)
    X = (x - 320) / f; Y = (180 - y) / f; d = 1 + X * t
    printf "%d %d\n", 320 + f * (X - t) / d + 0.5, 180 - f * Y / (cos(a) * d) + 0.5 }'
}
# The cut: across the branch's middle, 60 px long, in the turned view.
export CUT="$(turned 361 151) $(turned 389 204)" TRUNK_CLICK="$(turned 320 240)"
# Presses BUTTON (1 draws, 3 turns the view), moves along the polyline X0 Y0 X1 Y1 ... in steps of at
# most STEP pixels, a frame or two each, and releases.
drag() {
  local button=$1 step=$2
  shift 2
  local moves
  moves=$(polyline_moves "$step" 0.03 "$@")
  xdotool mousemove $1 $2 sleep 0.3 mousedown $button sleep 0.2 $moves sleep 0.3 mouseup $button sleep 0.4
}
in_xvfb "$(declare -f drag)"'
  start_view '"$scene"' --hide-ui --validate --width 640 --height 360 --save "$tmp/saved.json" \
    --command-log "$tmp/log.json"
  xdotool key k; sleep 0.3
  xdotool mousemove 320 276 sleep 0.3 click 1 sleep 0.5          # plant the tree
  drag 1 5 $TRUNK_L; drag 1 5 $TRUNK_R                          # the trunk
  drag 1 5 $BRANCH_L; drag 1 5 $BRANCH_R                        # a branch to the right
  shot drawn
  drag 3 5 500 300 $((500 + LOOK_DX)) 300; sleep 0.5            # turn the view: the sketch spreads
  drag 1 5 $CUT                                                 # cut the branch at its middle
  xdotool mousemove $TRUNK_CLICK sleep 0.3 click --repeat 2 --delay 120 1 sleep 0.8   # predict on the trunk
  shot predicted
  drag 1 40 100 40 560 40 560 320 100 320 100 58                # a loop around the tree picks the predictions
  shot picked
  xdotool keydown ctrl; sleep 0.2                               # Ctrl+drag: a leaf shape, from the stalk
  drag 1 5 600 350 616 320 600 290 584 320 600 348
  xdotool keyup ctrl; sleep 0.5
  xdotool key ctrl+s; sleep 0.5
  quit_view
'
expect_clean_exit
expect saved jq -e '.saved != null' "$tmp/out.json"
"$sylva" inspect "$tmp/saved.json" --json >"$tmp/inspect.json" 2>"$tmp/inspect.err"
expect inspect-loads test -s "$tmp/inspect.json"
expect one-sketched-tree jq -e '.trees | length == 1 and .[0].kind == "sketched"' "$tmp/inspect.json"
expect spread jq -e '.trees[0].spread == true' "$tmp/inspect.json"
expect trunk-and-branch jq -e '[.trees[0].branches[] | select(.kind == "sketched")] |
  length == 2 and .[0].parent == -1 and .[1].parent == 0' "$tmp/inspect.json"
expect picked-predictions jq -e '[.trees[0].branches[] | .kind] | (map(select(. == "picked")) | length) >= 1 and
  (map(select(. == "predicted")) | length) == 0' "$tmp/inspect.json"
# The branch was drawn about 101 px long at 12 m: 3.1 m; cut at its middle it is about half that.
expect branch-cut jq -e '[.trees[0].branches[] | select(.kind == "sketched")][1].drawnLength < 2.2' "$tmp/inspect.json"
# The log replays to the saved document, byte for byte.
"$sylva" replay "$scene" "$tmp/log.json" -o "$tmp/replayed.json" >"$tmp/replay.log" 2>&1
expect replay-equals-saved cmp "$tmp/saved.json" "$tmp/replayed.json"
expect log-ops jq -e '[.commands[] | .op] | index("addTree") == 0 and (map(select(. == "sketchBranch")) | length) == 2
  and index("spread") and index("stroke") and index("predict") and index("pick")' "$tmp/log.json"
expect leaf-shape-op jq -e '[.commands[] | select(.op == "sketchLeafShape")] | length == 1 and (.[0].points | length >= 3)
  and (.[0] | has("camera") | not)' "$tmp/log.json"
# The diamond (60 px long, 32 wide) gives a triangle: widest in the middle, 16/60 * 0.85 * 0.94 there.
expect leaf-blade-a-triangle jq -e '.trees[0].sketch.leaves.blade as $b | ($b | length) == 16 and
  $b[0] < $b[3] and $b[3] < $b[7] and $b[15] < $b[12] and $b[12] < $b[8] and
  ($b[7] - 0.2125 | fabs) < 0.03' "$tmp/saved.json"
expect lasso-pick jq -e '[.commands[] | select(.op == "pick")][0].lasso | length >= 3' "$tmp/log.json"
# Every outline point in the log lies on the mouse path it was drawn along, and its ends at the path's.
on_path() { # on_path JQ_POINTS "x0 y0 x1 y1": the worst distance of the points to the segment, <= 2 px
  jq -r "$1 | .[] | map(tostring) | join(\" \")" "$tmp/log.json" | awk -v s="$2" '
    { split(s, p, " "); dx = p[3] - p[1]; dy = p[4] - p[2]; u = (($1 - p[1]) * dx + ($2 - p[2]) * dy) / (dx*dx + dy*dy)
      u = u < 0 ? 0 : u > 1 ? 1 : u; e = sqrt(($1 - p[1] - u*dx)^2 + ($2 - p[2] - u*dy)^2); if (e > worst) worst = e
      if (NR == 1) first = sqrt(($1 - p[1])^2 + ($2 - p[2])^2); last = sqrt(($1 - p[3])^2 + ($2 - p[4])^2); n++ }
    END { print "worst " worst " px, ends " first " " last " px, " n " points" > "/dev/stderr"
          exit !(n >= 3 && worst <= 2 && first <= 2 && last <= 2) }'
}
branches='[.commands[] | select(.op == "sketchBranch")]'
expect trunk-left-is-the-mouse-path on_path "$branches[0].left" "$TRUNK_L"
expect trunk-right-is-the-mouse-path on_path "$branches[0].right" "$TRUNK_R"
expect branch-left-is-the-mouse-path on_path "$branches[1].left" "$BRANCH_L"
expect branch-right-is-the-mouse-path on_path "$branches[1].right" "$BRANCH_R"
expect camera-is-the-window jq -e "$branches[0].camera | .width == 640 and .height == 360 and .fovY == 50" "$tmp/log.json"
if [ "$failures" -ne 0 ]; then
  show_view_output
  cat "$tmp/replay.log" "$tmp/inspect.err"
  jq -c '[.commands[] | {op} + (if .points then {points: (.points | length)} else {} end)]' "$tmp/log.json"
  keep_screenshots sketch
fi
report sketch
