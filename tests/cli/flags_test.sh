#!/usr/bin/env bash
# Usage: flags_test.sh SYLVA — run from the source root. Options that used to be taken quietly or to
# fail as internal errors: an empty value for any option is bad input (2) naming the option, in every
# command; `fit --height` works across its documented range and refuses values outside it (2, the range
# in the message); with no Vulkan driver, render and view end with one clear message and exit 1.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

scene=scenes/paper/fig3_two_line.json
png=tests/golden/fig7_tropisms.png

# empty NAME SPELLED CMD...: CMD exits 2 saying that option SPELLED needs a non-empty value.
empty() {
  local name=$1 spelled=$2
  shift 2
  check "empty-$name" 2 "$@"
  expect "empty-$name-message" grep -qF "option $spelled needs a value, not an empty one" "$tmp/err"
}
empty render-camera --camera "$sylva" render "$scene" -o "$tmp/a.png" --width 64 --height 64 --camera ""
empty render-camera-inline --camera "$sylva" render "$scene" -o "$tmp/a.png" --width 64 --height 64 --camera=
empty render-device --device "$sylva" render "$scene" -o "$tmp/a.png" --width 64 --height 64 --device ""
empty render-width --width "$sylva" render "$scene" -o "$tmp/a.png" --width ""
empty render-output -o "$sylva" render "$scene" -o ""
empty render-output-long --output "$sylva" render "$scene" --output ""
empty render-time-step --time-step "$sylva" render "$scene" -o "$tmp/a.png" --time-step ""
expect empty-render-writes-nothing test ! -e "$tmp/a.png"
empty grow-threads --threads "$sylva" grow "$scene" --threads ""
empty grow-tree --tree "$sylva" grow "$scene" --tree ""
empty inspect-tree --tree "$sylva" inspect "$scene" --json --tree ""
empty export-output --output "$sylva" export "$scene" -o ""
empty replay-output -o "$sylva" replay scenes/scripts/fig3_empty.json scenes/scripts/fig3_edits.json -o ""
empty species-save --save "$sylva" species scenes/forest.json broadleaf --save ""
empty fit-height --height "$sylva" fit "$png" --height ""
empty fit-output -o "$sylva" fit "$png" -o ""
empty view-camera --camera "$sylva" view "$scene" --camera ""
empty view-device --device "$sylva" view "$scene" --device ""
empty bench-render-camera --camera "$sylva" bench render --scene "$scene" --frames 1 --camera ""
empty bench-grow-scene --scene "$sylva" bench grow --scene ""
# A flag given a value is refused too (it was reported as an unknown option).
check flag-with-value 2 "$sylva" grow "$scene" --json=yes
expect flag-with-value-message grep -qF "option --json takes no value" "$tmp/err"

# fit --height: [0.01, 200] m. Inside it, tiny trees used to lose their volumes to millimetre rounding
# (cb == ct) and exit 1 with an internal error.
check fit-height-smallest 0 "$sylva" fit "$png" --height 0.01 -o "$tmp/small.json"
check fit-height-smallest-validates 0 "$sylva" validate "$tmp/small.json"
check fit-height-smallest-grows 0 "$sylva" grow "$tmp/small.json" --summary
check fit-height-small-many 0 "$sylva" fit tests/golden/sketch_predicted.png --height 0.01 --volumes 8 -o "$tmp/many.json"
check fit-height-small-many-validates 0 "$sylva" validate "$tmp/many.json"
expect fit-height-small-many-stacked jq -e '.trees[0].volumes | length == 8 and all(.cb != .ct)' "$tmp/many.json"
check fit-height-largest 0 "$sylva" fit "$png" --height 200 -o "$tmp/large.json"
check fit-height-largest-validates 0 "$sylva" validate "$tmp/large.json"
for h in 0.001 0.0099 0 -1 200.5 1e9 nan inf abc; do
  check "fit-height-out-of-range-$h" 2 "$sylva" fit "$png" --height "$h" -o "$tmp/never.json"
  expect "fit-height-out-of-range-$h-message" \
    grep -qxF "sylva fit: --height must be a number of metres in [0.01, 200], got '$h'" "$tmp/err"
done
expect fit-height-out-of-range-writes-nothing test ! -e "$tmp/never.json"
expect fit-help-states-the-range grep -qF "[0.01, 200]" <("$sylva" fit --help)

# No Vulkan driver: the loader pointed at a missing and at an empty driver manifest.
no_driver_message="sylva: Vulkan error: no Vulkan driver found ("
: >"$tmp/empty.json"
for manifest in "$tmp/none.json" "$tmp/empty.json"; do
  kind=$(basename "$manifest" .json)
  nodriver=(env VK_ICD_FILENAMES="$manifest" VK_DRIVER_FILES="$manifest")
  check "no-driver-$kind-render" 1 "${nodriver[@]}" "$sylva" render "$scene" -o "$tmp/b.png" --width 64 --height 64
  expect "no-driver-$kind-render-message" grep -qF "$no_driver_message" "$tmp/err"
  expect "no-driver-$kind-render-writes-nothing" test ! -e "$tmp/b.png"
  # A --device choice is not what is wrong: still the missing driver, not "no such device" (2).
  check "no-driver-$kind-render-device" 1 "${nodriver[@]}" "$sylva" render "$scene" -o "$tmp/b.png" --device lavapipe
  expect "no-driver-$kind-render-device-message" grep -qF "$no_driver_message" "$tmp/err"
  check "no-driver-$kind-bench" 1 "${nodriver[@]}" "$sylva" bench render --scene "$scene" --frames 1
  expect "no-driver-$kind-bench-message" grep -qF "$no_driver_message" "$tmp/err"
  if command -v xvfb-run >/dev/null; then
    check "no-driver-$kind-view" 1 "${nodriver[@]}" xvfb-run -a -s "-screen 0 640x480x24" "$sylva" view "$scene"
    expect "no-driver-$kind-view-message" grep -qF "$no_driver_message" "$tmp/err"
  else
    echo "note: xvfb-run is not installed; sylva view without a driver not checked"
  fi
done

finish flags
