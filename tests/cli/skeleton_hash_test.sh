#!/usr/bin/env bash
# Usage: skeleton_hash_test.sh SYLVA — run from the source root. The skeleton hashes that `sylva grow
# --json` reports for the shipped scenes equal tests/scenes/skeleton_hashes.txt, on one thread and on
# two. A skeleton hash covers branches and nodes only, so a new mesh or leaf format (which moves the
# tree hashes) must leave every line of that file as it is; only a deliberate change of growth
# rewrites it (docs/growth_model.md, "Two hashes").
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"
pinned=tests/scenes/skeleton_hashes.txt

for threads in 1 2; do
  grep -v '^#' "$pinned" | awk '{ print $1 }' | uniq | while read -r scene; do
    "$sylva" grow "$scene" --threads "$threads" --json | jq -r --arg s "$scene" '.trees[] | "\($s) \(.id) \(.skeleton_hash)"'
  done >"$tmp/now.txt"
  expect "skeleton-hashes-$threads-threads" cmp -s <(grep -v '^#' "$pinned") "$tmp/now.txt"
  diff <(grep -v '^#' "$pinned") "$tmp/now.txt" | head -5
done
finish "skeleton hashes"
