#!/usr/bin/env bash
# Usage: soak_test.sh SYLVA — run from the source root. A long scripted session in `sylva view` under
# Xvfb, with the validation layer on and a command log, to catch what only shows over time: memory
# that grows with every edit, upload or frame, validation errors, a history that drifts from the
# document. It loops rounds of what a person does (tests/window/soak_round.sh: fly, frame and click
# a tree, reshape and drag its volumes, undo and redo, edit a species in the ecosystem panel, sketch
# a tree and lasso its predictions then undo it all, save, export) for SOAK_SECONDS (default 120;
# docs/build.md has the half-hour run), sampling the view's resident memory (VmRSS) every
# SOAK_SAMPLE seconds (default 10, or 60 for runs of 10 minutes and more). Then it checks:
#   - after the warm-up (SOAK_WARMUP seconds: 40% of a short run, the first 5 minutes of a long one)
#     memory grows little: in a long run the least-squares line through the samples by at most
#     SOAK_GROWTH_PERCENT (default 5%); in a short run the peak of the later half of the samples by at
#     most SOAK_GROWTH_MIB (default 96 MiB) above the highest before it (a check for gross leaks only,
#     see below);
#   - the view exits 0 on Esc with no validation error;
#   - replaying the command log on the scene gives the last Ctrl+S save byte for byte, and the log
#     holds the edits of every round;
#   - the last export (X) is a glTF binary the Khronos validator accepts (its header is checked
#     where node is not installed).
# The scene is render_forest.json (14 trees of three species): the default forest (322 trees) draws
# about one frame in several seconds on lavapipe, too slow for a scripted session.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/harness.sh"
window_test_setup "$1" xdotool jq awk cmp
export SOAK_SECONDS=${SOAK_SECONDS:-120}
long=$((SOAK_SECONDS >= 600))
export SOAK_SAMPLE=${SOAK_SAMPLE:-$((long ? 60 : 10))}
export SOAK_WARMUP=${SOAK_WARMUP:-$((long ? 300 : SOAK_SECONDS * 2 / 5))}
warmup=$SOAK_WARMUP
growth=${SOAK_GROWTH_PERCENT:-5} # the long run's trend line, percent
growth_mib=${SOAK_GROWTH_MIB:-96} # the short run's later peak over the earlier one, MiB
export SOAK_ROUND="$here/soak_round.sh"
# The scene beside its species presets, so that the saved copies in $tmp load too.
mkdir -p "$tmp/species"
cp scenes/species/*.json "$tmp/species/"
jq '.species |= map(.preset |= sub("^.*/species/"; "species/"))' tests/scenes/render_forest.json >"$tmp/scene.json"
in_xvfb '
  . "$SOAK_ROUND"
  start_view "$tmp/scene.json" --validate --width 1024 --height 768 --save "$tmp/saved.json" \
    --export "$tmp/forest.glb" --command-log "$tmp/log.json"
  soak_session
  quit_view
'
expect_clean_exit
# The memory. The renderer's mesh arenas keep headroom for regrown trees, touched only as it fills, and
# are compacted into new ones when it runs out (docs/renderer.md): resident memory is a sawtooth whose
# teeth differ in height by more than 5% from compaction to compaction while the floor stays put. A long
# run spans many teeth: the least-squares line through the samples after the warm-up may rise by at most
# growth% (5) from the warm-up's end to the last sample. A short run spans about one tooth and cannot
# tell a slow leak from the next tooth (a CI run saw the later peak 13% above the earlier half's and
# 4.8% above the warm-up's; with the heavier trees of the tree looks, four runs here saw the later
# peak 45, 47, 56 and 60 MiB above the earlier one): there the peak of the later half of the samples after
# the warm-up may be at most growth_mib (96) MiB above the highest sample before it. A tooth is bounded
# in MB (the arenas' headroom), not in percent. That catches a leak per frame or per regrown tree:
# lavapipe's shader copies (docs/renderer.md) grew the view by 5 MB a second: the binary before the fix
# fails here at +180 MiB (+29.6%, which a percent limit that lets the teeth through would miss). The half-hour run is the one that catches a slow leak.
echo "RSS (seconds, KiB):"
awk '{ printf "  %5d s  %7d KiB\n", $1, $2 }' "$tmp/rss.txt"
awk -v w="$warmup" '$1 >= w' "$tmp/rss.txt" >"$tmp/rss.after"
samples=$(wc -l <"$tmp/rss.after")
half=$(((samples + 1) / 2))
before=$(($(wc -l <"$tmp/rss.txt") - samples + half))
early=$(head -n "$before" "$tmp/rss.txt" | awk '$2 > m { m = $2 } END { print m + 0 }')
late=$(tail -n +"$((half + 1))" "$tmp/rss.after" | awk '$2 > m { m = $2 } END { print m + 0 }')
expect rss-sampled-after-warm-up test "$samples" -ge 4
if [ "$long" = 1 ]; then
  # The fitted line's value at the warm-up's end and at the last sample.
  read -r early late < <(awk '{ n++; sx += $1; sy += $2; sxx += $1 * $1; sxy += $1 * $2; last = $1 }
    NR == 1 { first = $1 }
    END { b = (n * sxy - sx * sy) / (n * sxx - sx * sx); a = (sy - b * sx) / n
          printf "%d %d\n", a + b * first, a + b * last }' "$tmp/rss.after")
fi
if [ "$long" = 1 ]; then
  expect "rss-trend-grows-at-most-${growth}%-after-${warmup}s" awk -v a="$early" -v b="$late" -v g="$growth" \
    'BEGIN { exit !(a > 0 && b <= a * (1 + g / 100)) }'
else
  expect "rss-later-peak-at-most-${growth_mib}MiB-above-after-${warmup}s" awk -v a="$early" -v b="$late" \
    -v m="$growth_mib" 'BEGIN { exit !(a > 0 && b <= a + m * 1024) }'
fi
if [ "$long" = 1 ]; then
  echo -n "after the warm-up (${warmup} s): trend line from $early KiB to $late KiB ("
  awk -v a="$early" -v b="$late" 'BEGIN { if (a > 0) printf "%+.1f%%)\n", 100 * (b - a) / a }'
else echo "after the warm-up (${warmup} s): peak $early KiB up to its sample $half, $late KiB in the" \
  "$((samples - half)) after ($(awk -v a="$early" -v b="$late" 'BEGIN { if (a > 0) printf "%+.0f MiB, %+.1f%%", (b - a) / 1024, 100 * (b - a) / a }'))"
fi
# The edits: every round's in the log, and the log replayed gives the last save.
rounds=$(cat "$tmp/rounds" 2>/dev/null || echo 0)
expect rounds-ran test "$rounds" -ge 2
expect log-written test -s "$tmp/log.json"
edits=$(jq '[.commands[] | select(.op != "undo" and .op != "redo")] | length' "$tmp/log.json" 2>/dev/null || echo 0)
echo "rounds $rounds; log: $(jq -c '[.commands[] | .op] | group_by(.) | map({(.[0]): length}) | add' "$tmp/log.json" 2>/dev/null)"
echo "edits $edits ($(jq '.commands | length' "$tmp/log.json" 2>/dev/null) steps with the undos and redos)"
# Every kind of edit in three rounds of four at least (a stroke or a chord can be lost on a loaded
# machine; the replay below checks that whatever was done is in the document).
for op in setVolume setSpecies addTree sketchBranch predict pick undo redo; do
  expect "log-has-$op-in-most-rounds" test "$(jq --arg o "$op" '[.commands[] | select(.op == $o)] | length' \
    "$tmp/log.json" 2>/dev/null || echo 0)" -ge "$(((3 * rounds + 3) / 4))"
done
expect saved jq -e '.saved | type == "string"' "$tmp/out.json"
"$sylva" replay "$tmp/scene.json" "$tmp/log.json" -o "$tmp/replayed.json" >"$tmp/replay.log" 2>&1
expect replay-equals-last-save cmp "$tmp/saved.json" "$tmp/replayed.json"
expect saved-differs-from-scene bash -c "! cmp -s '$tmp/scene.json' '$tmp/saved.json'"
# The export: as many as were asked for, the last a valid glb.
exports=$(cat "$tmp/exports" 2>/dev/null || echo 0)
expect exported-every-time test "$(grep -c '^exported ' "$tmp/err.log")" -eq "$exports"
expect exported jq -e '.exported | type == "string"' "$tmp/out.json"
glb_header() { # magic "glTF", version 2, and the declared length is the file's
  local f=$1
  [ "$(head -c 4 "$f")" = glTF ] &&
    [ "$(od -An -tu4 -j4 -N8 "$f" | awk '{ print $1, $2 }')" = "2 $(stat -c %s "$f")" ]
}
expect glb-header glb_header "$tmp/forest.glb"
bash tests/export/gltf-validator/run_validator.sh "$tmp/forest.glb" >"$tmp/validator.log" 2>&1
validator=$?
[ "$validator" -eq 77 ] || expect khronos-validator-accepts-the-export test "$validator" -eq 0
echo "exports $exports; $(tail -1 "$tmp/validator.log")"
if [ "$failures" -ne 0 ]; then
  show_view_output
  cat "$tmp/replay.log"
  cmp "$tmp/saved.json" "$tmp/replayed.json"
  tail -5 "$tmp/validator.log"
  keep_screenshots sylva-soak-test 2>/dev/null
fi
report soak
