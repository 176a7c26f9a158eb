#!/usr/bin/env bash
# Usage: edit_test.sh SYLVA — run from the source root. Live editing in `sylva view` under Xvfb: click
# the Fig. 3 tree to select it, widen its lower volume's top three times with ], save with Ctrl+S,
# quit; then check the saved document holds the new width, the tree's hash changed, the screenshot
# changed where the tree stands, and there were no validation errors.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool import compare jq
cp scenes/paper/fig3_two_line.json "$tmp/scene.json"
in_xvfb '
  start_view "$tmp/scene.json" --hide-ui --validate --width 640 --height 360 --save "$tmp/saved.json"
  xdotool mousemove 330 120 sleep 0.3 click 1 sleep 0.5
  shot before
  for i in 1 2 3; do xdotool key bracketright; sleep 0.4; done
  sleep 2.5
  shot after
  xdotool key ctrl+s
  sleep 0.5
  quit_view
'
top_width() { # length of volume 0's top line
  jq '.trees[0].volumes[0].lines.top | ((.[1][0] - .[0][0]) * (.[1][0] - .[0][0]) + (.[1][1] - .[0][1]) * (.[1][1] - .[0][1]) + (.[1][2] - .[0][2]) * (.[1][2] - .[0][2])) | sqrt' "$1"
}
expect_clean_exit
expect selected jq -e '.selected == 0' "$tmp/out.json"
expect regrown jq -e '.regrown >= 1' "$tmp/out.json"
expect saved jq -e '.saved | type == "string"' "$tmp/out.json"
expect saved-file-validates "$sylva" validate "$tmp/saved.json"
old=$(top_width "$tmp/scene.json"); new=$(top_width "$tmp/saved.json" 2>/dev/null || echo 0)
expect width-widened-by-1.331 awk -v a="$old" -v b="$new" 'BEGIN { r = b / a; exit !(r > 1.32 && r < 1.34) }'
h0=$(tree_hash "$tmp/scene.json"); h1=$(tree_hash "$tmp/saved.json")
expect hash-changed test "$h0" != "$h1"
# The crown around the edited volume's top (the middle band of the image) changed.
changed=$(compare -metric AE -extract 640x160+0+60 "$tmp/before.png" "$tmp/after.png" null: 2>&1)
expect screenshot-changed-where-the-tree-stands test "${changed%%.*}" -gt 500
if [ "$failures" -ne 0 ]; then
  show_view_output
  echo "widths: $old -> $new; hashes $h0 -> $h1; changed pixels $changed"
  keep_screenshots sylva-edit-test
fi
report edit
