#!/usr/bin/env bash
# Usage: ecosystem_test.sh SYLVA — run from the source root. The ecosystem editor (T) in `sylva view`
# under Xvfb, with the UI shown, as a person would use it on a small forest (render_forest.json: 14
# trees of broadleaf, conifer and birch): press T, pick broadleaf in the species list, drag the upper
# end of its "bottom width (m)" slider to the right (every frame of the drag is a setSpecies that
# replaces the last: one undo step) and watch its trees regrow until the picture settles; undo, save a
# copy (one undo must restore the preset), redo; fold the species section, pick the "place" then the
# "paint" brush, drag a paint stroke across the open ground in front of the camera, let it settle, save
# with Ctrl+S and quit. Then check: no validation errors; the report's frame and regrowth counts; the
# saved document validates, holds broadleaf inline with the dragged bottomWidth and one paint stroke
# that added trees; replaying the command log on the scene gives the saved forest, tree hash for tree
# hash; and the picture changed where the trees stand.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool import compare jq awk
# The scene beside its species presets, so that the saved copies in $tmp load too.
mkdir -p "$tmp/species"
cp scenes/species/*.json "$tmp/species/"
jq '.species |= map(.preset |= sub("^.*/species/"; "species/"))' tests/scenes/render_forest.json >"$tmp/scene.json"
# The Ecosystem panel opens at (10, 300) (view_app.cpp); ImGui's default font gives every row below
# its own y. Window pixels "x y", found on screenshots of the 1024x768 window:
export PANEL_X=10 PANEL_Y=300
at() { echo "$((PANEL_X + $1)) $((PANEL_Y + $2))"; } # a pixel of the panel, from its top-left corner
export BROADLEAF="$(at 50 74)"        # the first row of the species list
export WIDTH_MAX="$(at 186 292)"      # "bottom width (m)": the slider of the range's upper end, at 7 m
export SPECIES_HEADER="$(at 50 53)"   # the "species" section's header (folds it)
export PLACE="$(at 18 99)" PAINT="$(at 84 99)" # the brush's radio buttons, once species is folded
export DENSITY="$(at 30 191)"         # the grab of "density (trees/ha)" (1 to 2000), at 120
export STROKE="520 640 900 640"       # across the open ground in front of the camera
# The scene right of the panels and below the tool prompt: what the forest looks like.
export SCENE_CROP=574x480+450+180
# Takes screenshots of the scene a second apart until two are alike (the regrowth has settled, or
# 30 s passed) and keeps the last as $tmp/NAME.png; writes the seconds it waited to $tmp/NAME.settle.
settle() {
  local name=$1 i
  import -window root -crop "$SCENE_CROP" +repage "$tmp/$name.png"
  for i in $(seq 1 30); do
    sleep 1
    import -window root -crop "$SCENE_CROP" +repage "$tmp/$name.next.png"
    mv "$tmp/$name.next.png" "$tmp/$name.new.png"
    if [ "$(compare -metric AE "$tmp/$name.png" "$tmp/$name.new.png" null: 2>&1)" = 0 ]; then break; fi
    mv "$tmp/$name.new.png" "$tmp/$name.png"
  done
  rm -f "$tmp/$name.new.png"
  echo "$i" >"$tmp/$name.settle"
}
# Presses the left button at X0 Y0, moves to X1 Y1 in steps of STEP pixels, a frame or two each, and
# releases.
drag() {
  local step=$1 x0=$2 y0=$3 x1=$4 y1=$5 moves
  moves=$(awk -v s="$step" -v a="$x0" -v b="$y0" -v c="$x1" -v d="$y1" 'BEGIN {
    n = int(sqrt((c - a)^2 + (d - b)^2) / s) + 1
    for (i = 1; i <= n; ++i) printf " mousemove %d %d sleep 0.15", a + (c - a) * i / n + 0.5, b + (d - b) * i / n + 0.5 }')
  xdotool mousemove "$x0" "$y0" sleep 0.3 mousedown 1 sleep 0.3 $moves sleep 0.3 mouseup 1 sleep 0.3
}
# Ctrl+KEY, Ctrl released last: "xdotool key ctrl+s" can let a frame see S held without Ctrl, and
# S alone flies the camera back (a known flaw of the key table's held keys).
chord() { xdotool keydown ctrl sleep 0.2 key "$1" sleep 0.2 keyup ctrl; }
start=$(date +%s)
in_xvfb "$(declare -f settle drag chord)"'
  start_view "$tmp/scene.json" --validate --width 1024 --height 768 --save "$tmp/saved.json" \
    --command-log "$tmp/log.json"
  xdotool key t; sleep 1
  xdotool mousemove $BROADLEAF sleep 0.3 click 1 sleep 1     # pick broadleaf
  settle before
  drag 8 $WIDTH_MAX $(( ${WIDTH_MAX% *} + 56 )) ${WIDTH_MAX#* }   # widen the bottom: 7 m to about 21 m
  settle edited
  chord z; sleep 0.5; chord s; sleep 1   # one undo takes the whole drag back
  cp "$tmp/saved.json" "$tmp/undone.json"
  chord y; sleep 0.5
  settle redone
  xdotool mousemove $SPECIES_HEADER sleep 0.3 click 1 sleep 0.5   # fold species: the brush moves up
  xdotool mousemove $PLACE sleep 0.3 click 1 sleep 0.3
  xdotool mousemove $PAINT sleep 0.3 click 1 sleep 0.3
  drag 10 $DENSITY $(( ${DENSITY% *} + 110 )) ${DENSITY#* }  # about 900 trees/ha
  drag 10 $STROKE
  xdotool mousemove 1000 200 sleep 0.3                       # the brush ring out of the way
  settle painted
  chord s; sleep 1
  quit_view
'
elapsed=$(($(date +%s) - start))
expect_clean_exit
expect camera-did-not-move jq -e '.camera.position == [0, 6, -34]' "$tmp/out.json"
expect frames-counted jq -e '.frames > 0' "$tmp/out.json"
# Broadleaf has 5 trees: every one regrew at least once.
expect regrown jq -e '.regrown >= 5' "$tmp/out.json"
expect saved jq -e '.saved | type == "string"' "$tmp/out.json"
expect saved-file-validates "$sylva" validate "$tmp/saved.json"
expect undone-file-validates "$sylva" validate "$tmp/undone.json"
# The drag: several setSpecies, each replacing the last (an undo between them in the log), then the
# test's undo and redo, then one paint stroke.
ops=$(jq -c '[.commands[] | .op]' "$tmp/log.json" 2>/dev/null)
expect drag-is-several-set-species jq -e '[.commands[] | select(.op == "setSpecies")] | length >= 3' "$tmp/log.json"
expect drag-is-one-undo-step jq -e '[.commands[] | .op] | . as $o | ($o | index("brushStroke")) as $b |
  $o[:$b] | (map(select(. == "setSpecies")) | length) == (map(select(. == "undo")) | length) and .[-1] == "redo"' \
  "$tmp/log.json"
expect one-brush-stroke jq -e '[.commands[] | select(.op == "brushStroke")] | length == 1 and .[0].stroke.kind == "paint"' \
  "$tmp/log.json"
# One undo restored the species as it was: the preset reference.
expect undo-restores-the-preset test "$(jq -c .species "$tmp/undone.json")" = "$(jq -c .species "$tmp/scene.json")"
# The saved document: broadleaf inline, its bottom width's upper end dragged from 7 m to far more.
bw=$(jq -c '.species[] | select(.name == "broadleaf") | .volumes[0].bottomWidth' "$tmp/saved.json" 2>/dev/null)
expect broadleaf-inline jq -e '.species[0] | has("preset") | not' "$tmp/saved.json"
expect bottom-width-dragged jq -e '.species[] | select(.name == "broadleaf") | .volumes[0].bottomWidth |
  .[0] == 5 and .[1] > 15' "$tmp/saved.json"
expect others-still-presets jq -e '.species[1:] == [{"preset": "species/conifer.json"}, {"preset": "species/birch.json"}]' \
  "$tmp/saved.json"
expect paint-stroke-saved jq -e '.paint | length == 1 and .[0].kind == "paint" and (.[0].path | length >= 2) and
  .[0].species == {"broadleaf": 1} and .[0].density > 500' "$tmp/saved.json"
"$sylva" grow "$tmp/saved.json" --json >"$tmp/saved.grow.json" 2>/dev/null
n=$(jq '.trees | length' "$tmp/saved.grow.json" 2>/dev/null || echo 0)
expect paint-added-trees test "$n" -gt 20
# The saved document reloads to the forest the window built: the log replayed on the scene gives the
# same trees, hash for hash.
"$sylva" replay "$tmp/scene.json" "$tmp/log.json" -o "$tmp/replayed.json" >"$tmp/replay.log" 2>&1
hashes() { "$sylva" grow "$1" --json 2>/dev/null | jq -c '[.trees[] | [.id, .hash]]'; }
expect replay-has-trees test "$(hashes "$tmp/replayed.json" | jq length)" -gt 20
expect replayed-forest-equals-saved test "$(hashes "$tmp/replayed.json")" = "$(jq -c '[.trees[] | [.id, .hash]]' "$tmp/saved.grow.json")"
# The picture: the widened broadleafs changed it; the painted trees changed it where they stand (the
# lower half, in front of the camera), and the redo brought back the edited forest.
diff_px() { compare -metric AE ${3:+-extract "$3"} "$tmp/$1.png" "$tmp/$2.png" null: 2>&1 | cut -d' ' -f1 | cut -d. -f1; }
edited=$(diff_px before edited); painted=$(diff_px redone painted 574x240+0+240); redone=$(diff_px edited redone)
expect species-edit-changed-the-picture test "${edited:-0}" -gt 5000
expect paint-changed-the-foreground test "${painted:-0}" -gt 5000
expect redo-gives-the-edited-picture test "${redone:-1}" -lt 500
for s in before edited redone painted; do expect "$s-settled" test "$(cat "$tmp/$s.settle")" -lt 30; done
echo "run ${elapsed} s in Xvfb; settled after $(for s in before edited redone painted; do printf '%s %ss ' $s "$(cat "$tmp/$s.settle")"; done)"
echo "report: $(jq -c '{frames, regrown, command_log_steps}' "$tmp/out.json" 2>/dev/null); trees $n; bottomWidth $bw"
echo "changed pixels: species edit $edited, paint $painted, redo vs edit $redone"
if [ "$failures" -ne 0 ]; then
  show_view_output
  echo "log ops: $ops"
  cat "$tmp/replay.log"
  keep_screenshots sylva-ecosystem-test
fi
report ecosystem
