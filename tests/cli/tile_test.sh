#!/usr/bin/env bash
# Usage: tile_test.sh SYLVA — run from the source root. A scene baked as tiles (docs/tiles.md): the
# trees that `sylva grow --tile I/N` reports over all N tiles are exactly the whole scene's, each once
# and with the same hash, for grid tiles and for a rectangle holding everything; `sylva export --tile`
# writes each tile's trees (and its part of the terrain), an empty tile writes nothing and exits 0,
# and a malformed --tile is refused with its reason and exit 2.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"
forest=scenes/forest.json
small=tests/export/scenes/small_forest.json

trees() { # SCENE [ARGS...]: "id hash" per tree grown, sorted
  "$sylva" grow "$@" --json | jq -r '.trees[] | "\(.id) \(.hash)"' | sort
}

trees "$forest" >"$tmp/whole.txt"
expect whole-has-trees [ "$(wc -l <"$tmp/whole.txt")" -gt 100 ]
for n in 4 7; do
  : >"$tmp/tiles-$n.txt"
  for ((i = 0; i < n; i++)); do
    trees "$forest" --tile "$i/$n" >"$tmp/tile.txt"
    expect "tile-$i-of-$n-not-empty" [ -s "$tmp/tile.txt" ]
    cat "$tmp/tile.txt" >>"$tmp/tiles-$n.txt"
  done
  sort -o "$tmp/tiles-$n.txt" "$tmp/tiles-$n.txt"
  expect "$n-tiles-are-the-whole" cmp -s "$tmp/whole.txt" "$tmp/tiles-$n.txt"
done
trees "$forest" --tile -1000,-1000,1000,1000 >"$tmp/rect.txt"
expect rectangle-holding-all cmp -s "$tmp/whole.txt" "$tmp/rect.txt"

# Refused before anything grows.
check tile-out-of-range 2 "$sylva" grow "$forest" --tile 4/4
expect tile-out-of-range-says grep -q -- "--tile 4/4: tile 4 of 4: tiles are numbered 0 to 3" "$tmp/err"
check tile-empty-rectangle 2 "$sylva" export "$small" -o "$tmp/never.glb" --tile 0,0,0,10
expect tile-empty-rectangle-says grep -q -- "--tile 0,0,0,10: the rectangle X0,Z0,X1,Z1 needs X0 < X1 and Z0 < Z1" "$tmp/err"
expect nothing-written [ ! -e "$tmp/never.glb" ]

# Export: the tiles' trees add up to the whole scene's, and their parts of the terrain (triangles with
# --terrain less those without) to the whole terrain.
exported() { # NAME FIELD ARGS...: FIELD of `sylva export SMALL -o NAME.glb ARGS... --json`
  local name=$1 field=$2
  shift 2
  "$sylva" export "$small" -o "$tmp/tiles/$name.glb" "$@" --json 2>/dev/null | jq -r ".$field"
}
mkdir -p "$tmp/tiles"
whole=$(exported whole trees)
whole_terrain=$(($(exported whole-terrain triangles --terrain) - $(exported whole triangles)))
expect whole-terrain-drawn [ "$whole_terrain" -gt 0 ]
sum=0
sum_terrain=0
for ((i = 0; i < 4; i++)); do
  sum=$((sum + $(exported "tile$i" trees --tile "$i/4")))
  terrain=$(($(exported "tile$i-terrain" triangles --tile "$i/4" --terrain) - $(exported "tile$i" triangles --tile "$i/4")))
  expect "export-tile-$i-has-terrain" [ "$terrain" -gt 0 ]
  sum_terrain=$((sum_terrain + terrain))
done
expect export-tiles-add-up [ "$sum" = "$whole" ]
expect export-tiles-terrain-adds-up [ "$sum_terrain" = "$whole_terrain" ]
check export-empty-tile 0 "$sylva" export "$small" -o "$tmp/empty.glb" --tile 5000,5000,5001,5001
expect export-empty-tile-says grep -q "holds no trees: nothing written" "$tmp/err"
expect export-empty-tile-no-file [ ! -e "$tmp/empty.glb" ]
if command -v node >/dev/null 2>&1; then
  check tiles-valid-gltf 0 bash tests/export/gltf-validator/run_validator.sh "$tmp/tiles"
fi
finish "tiles"
