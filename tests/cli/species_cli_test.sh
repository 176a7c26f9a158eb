#!/usr/bin/env bash
# Usage: species_cli_test.sh SYLVA — run from the source root. `sylva species`: the list and its JSON
# contract, a species printed and saved as a preset file that grows the same trees, and bad paths.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

check species-help 0 "$sylva" species --help
expect species-in-usage grep -q "^  species " <("$sylva" --help)
check species-no-scene 2 "$sylva" species
check species-bad-scene 2 "$sylva" species "$tmp/none.json"

# The list: every species with its trees, which add up to the forest's.
check species-list 0 "$sylva" species scenes/forest.json
expect species-list-broadleaf grep -Eq '^broadleaf +[0-9]+ trees' "$tmp/out"
check species-json 0 "$sylva" species scenes/forest.json --json
expect species-json-keys jq -e '.species | length == 4 and all(has("name") and has("trees") and has("variants")
  and has("templates") and has("preset") and has("seedName"))' "$tmp/out"
total=$("$sylva" grow scenes/forest.json --json | jq '.trees | length')
expect species-json-counts jq -e --argjson total "$total" '[.species[].trees] | add == $total' "$tmp/out"

# One species as preset text, and saved: the saved file is a valid preset, and a scene referring to it
# grows exactly the trees the original preset grows.
check species-print 0 "$sylva" species scenes/forest.json birch
expect species-print-format jq -e '.format == "sylva-species" and .species.name == "birch"' "$tmp/out"
mkdir -p "$tmp/scene/species"
cp scenes/forest.json "$tmp/scene/forest.json"
cp scenes/species/*.json "$tmp/scene/species/"
check species-save 0 "$sylva" species scenes/forest.json birch --save "$tmp/birch.json"
expect species-save-says grep -q "wrote $tmp/birch.json" "$tmp/out"
check species-saved-validates 0 "$sylva" validate "$tmp/birch.json"
cp "$tmp/birch.json" "$tmp/scene/species/birch.json"
"$sylva" grow scenes/forest.json --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/h1"
"$sylva" grow "$tmp/scene/forest.json" --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/h2"
expect species-saved-grows-the-same cmp -s "$tmp/h1" "$tmp/h2"
check species-save-over-file 0 "$sylva" species scenes/forest.json conifer --save "$tmp/birch.json"
expect species-save-replaced jq -e '.species.name == "conifer"' "$tmp/birch.json"

# Bad input: exit 2 and nothing written.
check species-unknown 2 "$sylva" species scenes/forest.json larch
expect species-unknown-lists grep -q 'no species named "larch" (the scene has broadleaf, conifer, birch, poplar)' "$tmp/err"
check species-save-no-name 2 "$sylva" species scenes/forest.json --save "$tmp/x.json"
check species-save-device 2 "$sylva" species scenes/forest.json birch --save /dev/null
expect species-save-device-says grep -q "/dev/null: not a regular file" "$tmp/err"
mkfifo "$tmp/fifo"
check species-save-fifo 2 timeout 10 "$sylva" species scenes/forest.json birch --save "$tmp/fifo"
check species-save-folder 2 "$sylva" species scenes/forest.json birch --save "$tmp/scene"
check species-save-no-folder 2 "$sylva" species scenes/forest.json birch --save "$tmp/missing/birch.json"
expect species-save-no-folder-says grep -q "folder $tmp/missing does not exist" "$tmp/err"
expect species-nothing-left-behind test -z "$(find "$tmp" -name '.*.tmp-*')"
# A folder that cannot be written is refused up front, also for root (its mode says read-only).
mkdir "$tmp/locked" && chmod a-w "$tmp/locked"
check species-save-unwritable 2 "$sylva" species scenes/forest.json birch --save "$tmp/locked/birch.json"
expect species-save-unwritable-says grep -q "folder $tmp/locked is not writable" "$tmp/err"
chmod u+w "$tmp/locked"

# The species commands through sylva replay (the script of scenes/README.md, Species commands): a
# derived species, a rename, an undone edit, a delete; every tree reported keeps its hash.
cat >"$tmp/scene/species_edits.json" <<'JSON'
{"format": "sylva-script", "version": 1, "commands": [
  {"op": "deriveSpecies", "tree": 1, "name": "myOak", "spread": 0.2},
  {"op": "renameSpecies", "name": "broadleaf", "to": "oak"},
  {"op": "setSpecies", "species": {"name": "poplar", "volumes": [
    {"height": [9, 12], "bottomWidth": [2, 3], "topWidth": [0.8, 1.2], "gravitropism": 0.3}]}},
  {"op": "undo"},
  {"op": "deleteSpecies", "name": "myOak"}
]}
JSON
cp scenes/species/birch.json "$tmp/scene/species/birch.json"
check species-replay 0 "$sylva" replay "$tmp/scene/forest.json" "$tmp/scene/species_edits.json" --json -o "$tmp/scene/edited.json"
expect species-replay-keeps-hashes jq -e --slurpfile grown <("$sylva" grow scenes/forest.json --json) '
  ($grown[0].trees | map({(.id | tostring): .hash}) | add) as $before
  | (.trees | length) > 100 and (.trees | all(.hash == $before[.id | tostring]))
  and ([.trees[].species] | unique == ["oak", "poplar"])' "$tmp/out"
check species-replayed-lists 0 "$sylva" species "$tmp/scene/edited.json" --json
expect species-replayed-seed-name jq -e '.species[0] | .name == "oak" and .seedName == "broadleaf" and .preset == null' "$tmp/out"
"$sylva" grow "$tmp/scene/edited.json" --json | jq -c '[.trees[] | [.id, .hash]]' >"$tmp/h3"
expect species-replayed-grows-the-same cmp -s "$tmp/h1" "$tmp/h3"
# Deriving from a tree with an independent volume: the note says what was left out.
# (Scripts are files: the reader takes regular files only, not a pipe from <(...).)
echo '{"format": "sylva-script", "version": 1, "commands": [{"op": "deriveSpecies", "tree": 0, "name": "fig4"}]}' \
  >"$tmp/derive.json"
check species-derive-note 0 "$sylva" replay scenes/paper/fig4_independent.json "$tmp/derive.json"
expect species-derive-note-says grep -q '/commands/0: note: left out 2 volumes off the stacked chain' "$tmp/err"
echo '{"format": "sylva-script", "version": 1, "commands": [{"op": "deleteSpecies", "name": "birch"}]}' >"$tmp/delete.json"
check species-replay-refused 2 "$sylva" replay scenes/forest.json "$tmp/delete.json"
expect species-replay-refused-says grep -q '/commands/0/name: species "birch" is still used by scatter 0 and tree 2' "$tmp/err"

finish "species cli"
