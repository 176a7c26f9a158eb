#!/usr/bin/env bash
# Usage: ecosystem_tutorial_test.sh SYLVA — run from the source root. The shipped tutorial
# (scenes/scripts/ecosystem_build.json on scenes/scripts/ecosystem_empty.json) replays, saves a scene
# that loads on its own, gives the same bytes and tree hashes every time, and builds what the README
# says it builds: four species with placement rules, a reshaped ground, paint strokes, understory.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"
empty=scenes/scripts/ecosystem_empty.json
script=scenes/scripts/ecosystem_build.json

check empty-validates 0 "$sylva" validate "$empty"
expect empty-has-no-trees jq -e '(has("species") or has("trees") or has("scatter") or has("paint")) | not' "$empty"
check replay 0 "$sylva" replay "$empty" "$script" -o "$tmp/a.json" --json
expect replay-touched-trees jq -e '.trees | length >= 300' "$tmp/out"
check replay-again 0 "$sylva" replay "$empty" "$script" -o "$tmp/b.json"
expect replay-same-bytes cmp -s "$tmp/a.json" "$tmp/b.json"
# The result is saved outside the scenes folder: every species must be held inline (the species edits
# do that), or its preset path would not resolve from there.
check result-validates 0 "$sylva" validate "$tmp/a.json"
expect four-species-inline jq -e '[.species[] | select(has("preset") | not) | .name] | sort ==
  ["birch", "broadleaf", "conifer", "poplar"]' "$tmp/a.json"
expect species-have-rules-and-ages jq -e '.species | all(has("placement") and has("age"))' "$tmp/a.json"
expect terrain-strokes jq -e '[.terrain.edits[].kind] == ["raise", "lower"]' "$tmp/a.json"
expect paint-strokes jq -e '[.paint[] | select(.kind == "paint")] | length == 4' "$tmp/a.json"
expect erase-and-thin jq -e '[.paint[].kind] | (index("erase") != null) and (index("thin") != null)' "$tmp/a.json"
expect understory jq -e '[.understory[] | .kind] == ["grass", "shrub"] and
  (.understory | all(.strokes | length > 0))' "$tmp/a.json"

"$sylva" grow "$tmp/a.json" --json --threads 2 >"$tmp/grow-a"
"$sylva" grow "$tmp/b.json" --json --threads 1 >"$tmp/grow-b"
jq -c '[.trees[] | [.id, .hash]]' "$tmp/grow-a" >"$tmp/ha"
jq -c '[.trees[] | [.id, .hash]]' "$tmp/grow-b" >"$tmp/hb"
expect grow-same-hashes cmp -s "$tmp/ha" "$tmp/hb"
expect grow-at-least-300-trees jq -e '.trees | length >= 300' "$tmp/grow-a"
expect every-species-stands jq -e '[.trees[].species] | unique == ["birch", "broadleaf", "conifer", "poplar"]' "$tmp/grow-a"
expect every-species-has-20-trees jq -e '[.trees[].species] | group_by(.) | all(length >= 20)' "$tmp/grow-a"

finish ecosystem-tutorial
