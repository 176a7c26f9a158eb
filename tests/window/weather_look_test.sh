#!/usr/bin/env bash
# Usage: weather_look_test.sh SYLVA — run from the source root. The ecosystem panel's look combo and
# its "wind and sky" section in `sylva view` under Xvfb, used as a person would on a small forest
# (render_forest.json): press T, pick broadleaf, choose the "birch" look; fold the species and brush
# sections, open "wind and sky", turn the wind on and click its strength to about 2.5, turn the sky on
# and click its time of day to about 18 h; save with Ctrl+S and quit. Then check: no validation errors;
# the saved document holds broadleaf's birch look, the wind and the sky; no tree regrew (a look and the
# weather are drawn, not grown: the trees' hashes are the scene's); and each step changed the picture.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool import compare jq awk
cp -r scenes/species "$tmp/species"
jq '.species |= map(.preset |= sub("^.*/species/"; "species/"))' tests/scenes/render_forest.json >"$tmp/scene.json"
# The Ecosystem panel opens at (10, 300) (view_app.cpp). Window pixels "x y" of the 1024x768 window,
# found on screenshots; ImGui's sliders jump to a click, so a click sets a value.
export PANEL_X=10 PANEL_Y=300
at() { echo "$((PANEL_X + $1)) $((PANEL_Y + $2))"; } # a pixel of the panel, from its top-left corner
export BROADLEAF="$(at 50 74)"        # the first row of the species list
export LOOK="$(at 90 223)"            # the chosen species' "look" combo
export BIRCH="$(at 30 264)"           # its second entry, once open
export SPECIES_HEADER="$(at 50 53)" BRUSH_HEADER="$(at 50 76)"
export WEATHER_HEADER="$(at 50 122)"  # "wind and sky", once species and brush are folded
export WIND="$(at 14 145)"            # the wind's checkbox
export STRENGTH="$(at 240 168)"       # its strength slider (0 to 3 over 278 pixels from x 8): about 2.5
export SKY="$(at 14 264)"             # the sky's checkbox, below the wind's four sliders
export TIME_OF_DAY="$(at 216 287)"    # its time-of-day slider (0 to 24 h): about 18 h
export SCENE_CROP=574x480+450+180     # the scene right of the panels
scene_shot() { import -window root -crop "$SCENE_CROP" +repage "$tmp/$1.png"; }
chord() { xdotool keydown ctrl sleep 0.2 key "$1" sleep 0.2 keyup ctrl; }
in_xvfb "$(declare -f scene_shot chord)"'
  start_view "$tmp/scene.json" --validate --width 1024 --height 768 --save "$tmp/saved.json"
  xdotool key t; sleep 1
  scene_shot before
  xdotool mousemove $BROADLEAF sleep 0.3 click 1 sleep 0.8
  xdotool mousemove $LOOK sleep 0.3 click 1 sleep 0.8
  xdotool mousemove $BIRCH sleep 0.3 click 1 sleep 3
  scene_shot look
  xdotool mousemove $SPECIES_HEADER sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $BRUSH_HEADER sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $WEATHER_HEADER sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $WIND sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $STRENGTH sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $SKY sleep 0.3 click 1 sleep 0.5
  xdotool mousemove $TIME_OF_DAY sleep 0.3 click 1 sleep 0.5
  xdotool mousemove 1000 200 sleep 3
  scene_shot weather
  chord s; sleep 1
  quit_view
'
expect_clean_exit
expect saved jq -e '.saved | type == "string"' "$tmp/out.json"
expect saved-file-validates "$sylva" validate "$tmp/saved.json"
expect no-tree-regrew jq -e '.regrown == 0' "$tmp/out.json"
expect broadleaf-birch-look jq -e '.species[] | select(.name == "broadleaf") | .look == "birch"' "$tmp/saved.json"
expect others-still-presets jq -e '.species[1:] == [{"preset": "species/conifer.json"}, {"preset": "species/birch.json"}]' \
  "$tmp/saved.json"
expect wind-strength jq -e '.wind.strength > 2.2 and .wind.strength < 2.8' "$tmp/saved.json"
expect sky-time-of-day jq -e '.sky.timeOfDay > 16.5 and .sky.timeOfDay < 19.5' "$tmp/saved.json"
hashes() { "$sylva" grow "$1" --json 2>/dev/null | jq -c '[.trees[] | [.id, .hash]]'; }
expect same-trees test "$(hashes "$tmp/saved.json")" = "$(hashes "$tmp/scene.json")"
diff_px() { compare -metric AE "$tmp/$1.png" "$tmp/$2.png" null: 2>&1 | cut -d' ' -f1 | cut -d. -f1; }
looked=$(diff_px before look); weathered=$(diff_px look weather)
expect look-changed-the-picture test "${looked:-0}" -gt 2000
expect weather-changed-the-picture test "${weathered:-0}" -gt 20000
echo "changed pixels: look $looked, wind and sky $weathered"
echo "saved: $(jq -c '{wind, sky, look: [.species[] | .look?]}' "$tmp/saved.json" 2>/dev/null)"
if [ "$failures" -ne 0 ]; then
  show_view_output
  keep_screenshots sylva-weather-look-test
fi
report weather-look
