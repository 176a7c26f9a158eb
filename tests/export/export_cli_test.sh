#!/usr/bin/env bash
# Usage: export_cli_test.sh SYLVA — run from the source root. `sylva export` as a user runs it: files
# written, the --json contract, exit codes, and no file left behind by any failure.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"
forest=tests/export/scenes/small_forest.json
paper=scenes/paper/fig3_two_line.json

json_field() { # json_field FILE KEY: the value of a top-level number or string field
  jq -er ".$2" "$1"
}
jq_true() { # jq_true FILTER FILE
  jq -e "$1" "$2" >/dev/null
}
only_entries() { # only_entries DIR NAME...: DIR holds exactly these names (no temporary files)
  local dir=$1
  shift
  [ "$(ls -A "$dir" | sort | tr '\n' ' ')" = "$(printf '%s\n' "$@" | sed '/^$/d' | sort | tr '\n' ' ')" ]
}

mkdir -p "$tmp/out.d"
check help 0 "$sylva" export --help
expect help-lists-options grep -q -- "--no-instancing" "$tmp/out"
check listed-in-main-help 0 "$sylva" --help
expect main-help-lists-export grep -q "export SCENE" "$tmp/out"

check glb 0 "$sylva" export "$forest" -o "$tmp/out.d/forest.glb" --json
cp "$tmp/out" "$tmp/forest.json"
expect glb-magic bash -c "head -c 4 '$tmp/out.d/forest.glb' | grep -q glTF"
expect json-file [ "$(json_field "$tmp/forest.json" file)" = "$tmp/out.d/forest.glb" ]
expect json-bytes [ "$(json_field "$tmp/forest.json" bytes)" = "$(stat -c %s "$tmp/out.d/forest.glb")" ]
for key in meshes nodes trees vertices triangles seconds; do
  expect "json-has-$key" json_field "$tmp/forest.json" "$key" >/dev/null
done
expect json-trees-8 [ "$(json_field "$tmp/forest.json" trees)" = 8 ]
expect json-instanced [ "$(json_field "$tmp/forest.json" instancedGroups)" -ge 1 ]
expect only-the-file only_entries "$tmp/out.d" forest.glb

check gltf-terrain 0 "$sylva" export "$forest" -o "$tmp/out.d/forest.gltf" --terrain --no-instancing --json
expect gltf-is-json jq_true '.asset.version == "2.0"' "$tmp/out.d/forest.gltf"
expect gltf-has-terrain jq_true '[.nodes[].name] | index("terrain") != null' "$tmp/out.d/forest.gltf"
expect gltf-no-instancing jq_true '(.extensionsUsed // []) | index("EXT_mesh_gpu_instancing") == null' "$tmp/out.d/forest.gltf"
expect gltf-png-in-buffer-views jq_true '[.images[] | (.bufferView != null and .mimeType == "image/png" and .uri == null)] | all' "$tmp/out.d/forest.gltf"

check one-tree 0 "$sylva" export "$paper" --tree 0 -o "$tmp/out.d/tree.glb" --no-leaves --json
expect one-tree-count [ "$(json_field "$tmp/out" trees)" = 1 ]
expect one-tree-bark-only [ "$(json_field "$tmp/out" meshes)" = 1 ]
check replace 0 "$sylva" export "$paper" -o "$tmp/out.d/tree.glb"
expect replace-text grep -q "tree.glb" "$tmp/out"

# Bad input: exit 2, nothing written.
mkdir -p "$tmp/bad"
check no-output 2 "$sylva" export "$forest"
check no-scene 2 "$sylva" export -o "$tmp/bad/x.glb"
check bad-extension 2 "$sylva" export "$forest" -o "$tmp/bad/x.obj"
check lod-1 2 "$sylva" export "$forest" -o "$tmp/bad/x.glb" --lod 1
expect lod-message grep -q "only level 0" "$tmp/err"
check lod-0 0 "$sylva" export "$paper" -o "$tmp/out.d/lod0.glb" --lod 0
check missing-scene 2 "$sylva" export "$tmp/none.json" -o "$tmp/bad/x.glb"
check missing-tree 2 "$sylva" export "$forest" --tree 999 -o "$tmp/bad/x.glb"
expect missing-tree-message grep -q "no tree with id 999" "$tmp/err"
cat >"$tmp/empty.json" <<'EOF'
{"format": "sylva-scene", "version": 1, "seed": 1}
EOF
check empty-forest 2 "$sylva" export "$tmp/empty.json" -o "$tmp/bad/x.glb"
expect empty-forest-message grep -q "no trees" "$tmp/err"
check missing-folder 2 "$sylva" export "$forest" -o "$tmp/bad/no/such/x.glb"
expect missing-folder-message grep -q "does not exist" "$tmp/err"
mkdir -p "$tmp/bad/dir.glb"
check folder-destination 2 "$sylva" export "$forest" -o "$tmp/bad/dir.glb"
expect folder-destination-message grep -q "not a regular file" "$tmp/err"
expect bad-left-alone only_entries "$tmp/bad" dir.glb
if [ -c /dev/full ]; then
  check dev-full 2 "$sylva" export "$paper" -o /dev/full
  expect dev-full-untouched test -c /dev/full
fi
mkdir -p "$tmp/ro"
chmod a-w "$tmp/ro"
check read-only-folder 2 "$sylva" export "$paper" -o "$tmp/ro/x.glb"
expect read-only-empty only_entries "$tmp/ro"
# A full disk: a small tmpfs when this machine lets us mount one (root in a privileged container).
if [ "$(id -u)" -eq 0 ] && mkdir -p "$tmp/small" && mount -t tmpfs -o size=64k tmpfs "$tmp/small" 2>/dev/null; then
  check disk-full 1 "$sylva" export "$forest" -o "$tmp/small/x.glb"
  expect disk-full-message grep -q "No space left on device" "$tmp/err"
  expect disk-full-no-file only_entries "$tmp/small"
  umount "$tmp/small"
fi
expect outputs-intact only_entries "$tmp/out.d" forest.glb forest.gltf tree.glb lod0.glb

finish "export cli"
