#!/usr/bin/env bash
# Usage: cli_test.sh SYLVA — run from the source root. Checks exit codes and the output contracts
# other tools read (`sylva grow --json`, `sylva bench grow --json`).
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

check help 0 "$sylva" --help
expect help-lists-grow grep -q "grow SCENE" "$tmp/out"
check version 0 "$sylva" --version
expect version-text grep -Eq '^sylva [0-9]+\.[0-9]+\.[0-9]+$' "$tmp/out"
check unknown-command 2 "$sylva" frobnicate
check grow-help 0 "$sylva" grow --help
check grow-no-scene 2 "$sylva" grow
check grow-bad-option 2 "$sylva" grow scenes/paper/fig3_two_line.json --threads zero
check grow-missing-file 2 "$sylva" grow "$tmp/none.json"
expect grow-missing-file-names-it grep -q "$tmp/none.json" "$tmp/err"
check bench-no-name 2 "$sylva" bench
check bench-unknown 2 "$sylva" bench frobnicate
expect bench-unknown-lists-benchmarks grep -q "forest" "$tmp/err"
check bench-help 0 "$sylva" bench --help
# Every command of the command table is in the usage, and each answers --help.
for command in validate view grow render export replay inspect fit bench; do
  expect "usage-lists-$command" grep -q "^  $command " <("$sylva" --help)
done
check view-help 0 "$sylva" view --help
expect view-help-lists-keys grep -q "F1, ?" "$tmp/out"
expect view-help-lists-undo grep -q "Ctrl+Z" "$tmp/out"

# grow --json: the contract's keys, for every tree.
check grow-json 0 "$sylva" grow scenes/paper/fig7_tropisms.json --json
expect grow-json-keys jq -e '(.seconds | type == "number") and (.trees | length > 0) and
  (.trees | all(has("id") and has("branches") and has("internodes") and has("leaves") and has("vertices")
  and has("triangles") and has("hash")))' "$tmp/out"
expect grow-json-counts jq -e '.trees | all(.branches > 10 and .triangles > 1000 and .leaves > 100)' "$tmp/out"

# The same scene gives the same hashes with 1 and 2 threads.
"$sylva" grow scenes/forest.json --json --threads 1 | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/h1"
"$sylva" grow scenes/forest.json --json --threads 2 | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/h2"
expect grow-threads-identical cmp -s "$tmp/h1" "$tmp/h2"
expect grow-forest-has-trees jq -e 'length >= 100' "$tmp/h1"

# --tree and --steps.
check grow-one-tree 0 "$sylva" grow scenes/paper/fig4_independent.json --json --tree 0
expect grow-one-tree-count jq -e '.trees | length == 1 and .[0].id == 0' "$tmp/out"
check grow-unknown-tree 2 "$sylva" grow scenes/paper/fig4_independent.json --tree 999999
"$sylva" grow scenes/paper/fig4_independent.json --json --steps 5 >"$tmp/partial"
"$sylva" grow scenes/paper/fig4_independent.json --json >"$tmp/full"
expect grow-steps-grow-less jq -e --slurpfile full "$tmp/full" '.trees[0].internodes < $full[0].trees[0].internodes' "$tmp/partial"

# validate: one line per problem as FILE: /pointer: reason, exit 2; silence on success.
check validate-good 0 "$sylva" validate scenes/forest.json
expect validate-good-silent test ! -s "$tmp/out"
printf '{"format": "sylva-scene", "version": 1, "seed": 1, "bogus": 2}' >"$tmp/bad.json"
check validate-bad 2 "$sylva" validate "$tmp/bad.json"
expect validate-bad-line grep -q "^$tmp/bad.json: /bogus: " "$tmp/out"

# bench grow --json: the contract's keys.
check bench-grow-json 0 "$sylva" bench grow --trees 4 --runs 1 --json
expect bench-grow-keys jq -e 'has("trees_per_second") and has("median_ms") and has("p95_ms") and
  has("triangles_per_second") and has("meshing_triangles_per_second") and has("first_tree_ms") and
  .trees_per_second > 0' "$tmp/out"

# replay: an edit script applied headlessly; the printed hash is the one `sylva grow --json` gives the
# written scene, the input is never overwritten without --in-place, script errors name file and pointer.
check replay-help 0 "$sylva" replay --help
check replay-json 0 "$sylva" replay scenes/paper/fig3_two_line.json scenes/scripts/resize_and_branch.json \
  -o "$tmp/edited.json" --json
expect replay-json-keys jq -e '(.commands == 4) and (.trees | length == 1) and (.trees[0].id == 0) and
  (.trees[0].hash | type == "string") and (.file | type == "string")' "$tmp/out"
jq -c '[.trees[] | [.id, .hash]]' "$tmp/out" >"$tmp/replay-hash"
"$sylva" grow "$tmp/edited.json" --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/edited-hash"
expect replay-hash-is-grow-hash cmp -s "$tmp/replay-hash" "$tmp/edited-hash"
"$sylva" grow scenes/paper/fig3_two_line.json --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/orig-hash"
expect replay-changed-the-tree test "$(cat "$tmp/orig-hash")" != "$(cat "$tmp/edited-hash")"
check replay-edited-validates 0 "$sylva" validate "$tmp/edited.json"
expect replay-edited-has-three-volumes jq -e '.trees[0].volumes | length == 3' "$tmp/edited.json"
cp scenes/paper/fig3_two_line.json "$tmp/inplace.json"
check replay-refuses-input 2 "$sylva" replay "$tmp/inplace.json" scenes/scripts/resize_and_branch.json -o "$tmp/inplace.json"
expect replay-input-untouched cmp -s scenes/paper/fig3_two_line.json "$tmp/inplace.json"
check replay-in-place 0 "$sylva" replay "$tmp/inplace.json" scenes/scripts/resize_and_branch.json -o "$tmp/inplace.json" --in-place
expect replay-in-place-wrote cmp -s "$tmp/edited.json" "$tmp/inplace.json"
printf '{"format": "sylva-script", "version": 1, "commands": [{"op": "undo"}, {"op": "deleteTree", "tree": -4}]}' >"$tmp/bad-script.json"
check replay-bad-script 2 "$sylva" replay scenes/paper/fig3_two_line.json "$tmp/bad-script.json"
expect replay-bad-script-pointer grep -q "^$tmp/bad-script.json: /commands/1/tree: " "$tmp/err"
printf '{"format": "sylva-script", "version": 1, "commands": [{"op": "moveVolume", "tree": 0, "volume": 7, "delta": [1, 0, 0]}]}' >"$tmp/bad-index.json"
check replay-bad-index 2 "$sylva" replay scenes/paper/fig3_two_line.json "$tmp/bad-index.json"
expect replay-bad-index-pointer grep -q "^$tmp/bad-index.json: /commands/0/volume: tree 0 has no volume 7" "$tmp/err"

# replay --timings: the paper's Fig. 3 edits from an empty scene give the hand-written scene's hash, and
# each edit's growth and modeling time.
check replay-timings 0 "$sylva" replay scenes/scripts/fig3_empty.json scenes/scripts/fig3_edits.json --timings --json
expect replay-timings-keys jq -e '((.edits | length) == .commands) and (.edits | all(.ms >= 0 and .trees == 1)) and
  (.edit_ms.median > 0) and (.edit_ms.p95 >= .edit_ms.median)' "$tmp/out"
jq -c '[.trees[] | [.id, .hash]]' "$tmp/out" >"$tmp/fig3-replayed"
"$sylva" grow scenes/paper/fig3_two_line.json --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/fig3-paper"
expect replay-fig3-is-the-paper-scene cmp -s "$tmp/fig3-replayed" "$tmp/fig3-paper"
check replay-timings-text 0 "$sylva" replay scenes/scripts/fig4_empty.json scenes/scripts/fig4_edits.json --timings
expect replay-timings-text-median grep -Eq '^  median [0-9.]+ ms, p95 [0-9.]+ ms over 5 edits$' "$tmp/out"

# fit: volumes from a silhouette (tests/fit checks the accuracy); here the command's contract.
check fit-help 0 "$sylva" fit --help
check fit-json 0 "$sylva" fit tests/golden/fig7_tropisms.png --height 9.5 --volumes 2 -o "$tmp/fit.json" --json
expect fit-json-keys jq -e '(.volumes | length == 2) and (.mask == "background") and (.fit_error.rms_m >= 0) and
  (.volumes[1].ct[1] == 9.5) and (.file | type == "string")' "$tmp/out"
check fit-scene-validates 0 "$sylva" validate "$tmp/fit.json"
expect fit-scene-stacked jq -e '.trees[0].volumes | length == 2 and .[1].parent == 0' "$tmp/fit.json"
check fit-missing 2 "$sylva" fit "$tmp/none.png"
expect fit-missing-names-it grep -q "$tmp/none.png" "$tmp/err"
echo "not an image" >"$tmp/text.png"
check fit-not-an-image 2 "$sylva" fit "$tmp/text.png"
check fit-bad-height 2 "$sylva" fit tests/golden/fig7_tropisms.png --height -1
check fit-bad-volumes 2 "$sylva" fit tests/golden/fig7_tropisms.png --volumes 0


# Sketched trees: replay a figure of the thesis, read it back through inspect (scenes/README.md,
# "Sketch commands"), and the inspect contract for grown trees.
sk=scenes/scripts/sketch
check sketch-replay 0 "$sylva" replay $sk/canvas.json $sk/fig3_8.json -o "$tmp/sketched.json"
expect sketch-saved-as-version-2 jq -e '.version == 2 and (.trees[0].sketch.branches | length == 21)' "$tmp/sketched.json"
check sketch-validate 0 "$sylva" validate "$tmp/sketched.json"
check sketch-inspect 0 "$sylva" inspect "$tmp/sketched.json" --json
expect sketch-inspect-keys jq -e '.trees[0].kind == "sketched" and .trees[0].branchCount == 21 and .trees[0].spread and
  (.trees[0].branches | all(has("id") and has("parent") and has("kind") and has("position") and has("length") and
  has("baseRadius") and has("baseDirection") and has("azimuth")))' "$tmp/out"
expect sketch-inspect-propagated jq -e '[.trees[0].branches[] | select(.parent == 2)] | length == 3' "$tmp/out"
check sketch-grow 0 "$sylva" grow "$tmp/sketched.json" --json
expect sketch-grow-leaves jq -e '.trees[0].leaves > 0 and .trees[0].triangles > 1000' "$tmp/out"
check sketch-replay-again 0 "$sylva" replay $sk/canvas.json $sk/fig3_8.json -o "$tmp/sketched2.json"
expect sketch-replay-deterministic cmp -s "$tmp/sketched.json" "$tmp/sketched2.json"
check sketch-inspect-no-json 2 "$sylva" inspect "$tmp/sketched.json"
check sketch-inspect-missing 2 "$sylva" inspect "$tmp/none.json"
check sketch-inspect-unknown-tree 2 "$sylva" inspect "$tmp/sketched.json" --json --tree 77
check inspect-grown 0 "$sylva" inspect scenes/paper/fig3_two_line.json --json
expect inspect-grown-kind jq -e '.trees[0].kind == "grown" and .trees[0].branchCount > 10 and
  (.trees[0].branches | all(.kind == "grown"))' "$tmp/out"
printf '{"format": "sylva-script", "version": 1, "commands": [{"op": "predict", "tree": 1, "branch": 0}]}' >"$tmp/bad.json"
check sketch-command-on-grown-tree 2 "$sylva" replay scenes/paper/fig3_two_line.json "$tmp/bad.json"
# Both methods on one tree: a growth volume on a sketched tree grows branches from its limbs.
check both-replay 0 "$sylva" replay $sk/canvas.json $sk/both_methods.json -o "$tmp/both.json"
expect both-saved jq -e '.version == 2 and (.trees[0].sketch.branches | length == 6) and (.trees[0].volumes | length == 1)' "$tmp/both.json"
check both-validate 0 "$sylva" validate "$tmp/both.json"
check both-inspect 0 "$sylva" inspect "$tmp/both.json" --json
expect both-inspect-grown jq -e '.trees[0].kind == "sketched" and .trees[0].branchCount == 6 and .trees[0].grownBranches > 200' "$tmp/out"
check both-grow 0 "$sylva" grow "$tmp/both.json" --json
expect both-grow-more jq -e '.trees[0].branches > 200 and .trees[0].leaves > 1000' "$tmp/out"

finish cli
