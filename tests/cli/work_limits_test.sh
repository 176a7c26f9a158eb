#!/usr/bin/env bash
# Usage: work_limits_test.sh SYLVA — run from the source root. The work budget (scenes/README.md,
# "Limits"): scenes the loader accepts but that imply too much work are refused before expansion with
# exit 2 and the pointer of what makes them too big; `validate --verbose` prints the estimate; `grow`
# streams, holding one tree per thread.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

# N scatters of COUNT trees of one small species, on the largest terrain.
scatters() {
  local n=$1 count=$2 i list=""
  for ((i = 0; i < n; i++)); do
    list+="${list:+,}{\"count\": $count, \"firstId\": $((i * count)), \"minDistance\": 1, \"species\": {\"a\": 1}}"
  done
  printf '{"format": "sylva-scene", "version": 1, "terrain": {"size": [100000, 100000]},
  "species": [{"name": "a", "volumes": [{"height": 5, "bottomWidth": 3, "topWidth": 1}]}], "scatter": [%s]}\n' "$list"
}

# Three scatters of the largest count a scatter may have: validate refuses before placing any tree.
scatters 3 1000000 >"$tmp/three.json"
check three-scatters 2 "$sylva" validate "$tmp/three.json"
expect three-scatters-message cmp -s "$tmp/out" <(echo "$tmp/three.json: /scatter/0/count: this scatter implies 1000000 trees; a scene may hold at most 2000000 trees (the whole scene implies 3000000)")

# Twenty scatters of a million trees each: refused by validate and grow alike, in well under a second
# of work (before, validate ran out of memory expanding them).
scatters 20 1000000 >"$tmp/twenty.json"
check twenty-scatters 2 "$sylva" validate "$tmp/twenty.json"
expect twenty-scatters-message cmp -s "$tmp/out" <(echo "$tmp/twenty.json: /scatter/0/count: this scatter implies 1000000 trees; a scene may hold at most 2000000 trees (the whole scene implies 20000000)")
check twenty-scatters-grow 2 "$sylva" grow "$tmp/twenty.json" --summary
expect twenty-scatters-grow-message grep -qx "$tmp/twenty.json: /scatter/0/count: this scatter implies 1000000 trees; a scene may hold at most 2000000 trees (the whole scene implies 20000000)" "$tmp/err"
check twenty-scatters-render 2 "$sylva" render "$tmp/twenty.json" -o "$tmp/twenty.png"
expect twenty-scatters-render-no-image test ! -e "$tmp/twenty.png"

# A million trees of sixteen stacked volumes each (before the work budget: validate took 3.5 GB and 40 s to expand them; a volume now holds the form fields, so the estimate is 3.9 GiB).
templates=$(printf '{"height": 2, "bottomWidth": 3, "topWidth": 2},%.0s' {1..16})
printf '{"format": "sylva-scene", "version": 1, "terrain": {"size": [100000, 100000]},
  "species": [{"name": "tall", "stackCount": 16, "volumes": [%s]}],
  "scatter": [{"count": 1000000, "firstId": 0, "minDistance": 1, "species": {"tall": 1}}]}\n' "${templates%,}" >"$tmp/tall.json"
check tall-validate 2 "$sylva" validate "$tmp/tall.json"
expect tall-validate-message cmp -s "$tmp/out" <(echo "$tmp/tall.json: /scatter/0: this scatter takes up to 3.9 GiB to expand; a scene may take at most 2.0 GiB (the whole scene takes up to 3.9 GiB)")

# One tree with the largest branch budget and bud counts (before: 4 GB and half a minute).
bushy() {
  printf '{"format": "sylva-scene", "version": 1, "branchBudget": %s,
  "trees": [{"id": 0, "position": [0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 10, 0], "wb": 8, "wt": 4,
             "firstBuds": 4095, "secondBuds": 1000, "maxLevel": 4}]}]}\n' "$1"
}
bushy 1000000 >"$tmp/bushy.json"
check bushy-validate 2 "$sylva" validate "$tmp/bushy.json"
expect bushy-validate-message grep -Eqx "$tmp/bushy.json: /trees/0: this tree may grow up to 1000000 branches and take [0-9.]+ GiB while it grows; one tree may take at most 2.0 GiB \(lower branchBudget or the bud counts\)" "$tmp/out"
cp "$tmp/out" "$tmp/bushy_validate"
check bushy-grow 2 "$sylva" grow "$tmp/bushy.json"
expect bushy-grow-same-message cmp -s "$tmp/err" "$tmp/bushy_validate"
check bushy-grow-tree 2 "$sylva" grow "$tmp/bushy.json" --tree 0 --summary
expect bushy-grow-tree-message grep -q "^$tmp/bushy.json: /trees/0: this tree may grow up to 1000000 branches" "$tmp/err"
# At the default budget the same tree is within budget.
bushy 20000 >"$tmp/bushy_default.json"
check bushy-default-validates 0 "$sylva" validate "$tmp/bushy_default.json"

# Many unique trees: sylva grow streams them, but render, view and export would hold them all.
scatters 1 200000 >"$tmp/many.json"
check many-validates 0 "$sylva" validate "$tmp/many.json"
check many-render 2 "$sylva" render "$tmp/many.json" -o "$tmp/many.png"
expect many-render-message grep -Eqx "$tmp/many.json: /scatter/0: this scatter may hold up to [0-9.]+ GiB of grown trees; a scene may hold at most 64.0 GiB to render, view or export \(the whole scene may hold [0-9.]+ GiB; sylva grow streams it\)" "$tmp/err"

# validate --verbose: the summary line as before, then the estimate; without it, nothing.
check verbose 0 "$sylva" validate --verbose scenes/paper/fig3_two_line.json
expect verbose-summary grep -qx "scenes/paper/fig3_two_line.json: ok: scene: 0 species, 1 trees (1 explicit, 0 scattered)" "$tmp/out"
expect verbose-estimate grep -Eqx "scenes/paper/fig3_two_line.json: estimate: 1 trees \(1 grown\), at most [0-9]+ branches, [0-9]+ triangles, [0-9.]+ MiB of grown trees held, [0-9.]+ MiB to grow the largest" "$tmp/out"
expect verbose-two-lines test "$(wc -l <"$tmp/out")" -eq 2
check quiet 0 "$sylva" validate scenes/paper/fig3_two_line.json
expect quiet-silent test ! -s "$tmp/out"
check verbose-preset 0 "$sylva" validate --verbose scenes/species/conifer.json
expect verbose-preset-one-line test "$(wc -l <"$tmp/out")" -eq 1

# Streaming: 2,000 unique trees grown under a memory cap far below what holding them takes (about
# 1.3 GB); grow holds one tree per thread. The cap is on address space (ulimit -v), so this check
# stays out of the sanitizer pass.
scatters 1 2000 | sed 's/"size": \[100000, 100000\]/"size": [400, 400]/' >"$tmp/stream.json"
check stream-grow 0 bash -c "ulimit -v 600000 && exec \"$sylva\" grow \"$tmp/stream.json\" --summary --threads 2"
expect stream-grow-counts grep -q "^2000 trees: " "$tmp/out"

finish "work limits"
