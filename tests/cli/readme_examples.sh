#!/usr/bin/env bash
# Usage: readme_examples.sh SYLVA — run from the source root. Runs every example command of README.md
# (the lines of its ```sh blocks that start with "sylva "), with SYLVA standing in for "sylva", and
# fails if any exits non-zero. Keeps the README true.
set -uo pipefail
sylva=$1
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
passes=0
failures=0
in_block=0
while IFS= read -r line; do
  case "$line" in
    '```sh') in_block=1; continue ;;
    '```') in_block=0; continue ;;
  esac
  [ "$in_block" -eq 1 ] || continue
  case "$line" in
    "sylva "*) ;;
    *) continue ;;
  esac
  cmd="${line#sylva }"
  cmd="${cmd//\/tmp\//$tmp/}"
  if (cd "$PWD" && eval "\"$sylva\" $cmd" >"$tmp/out" 2>&1); then
    passes=$((passes + 1))
  else
    echo "FAIL: sylva $cmd"; sed 's/^/  | /' "$tmp/out" | tail -20
    failures=$((failures + 1))
  fi
done <README.md
echo "readme: $passes passed, $failures failed"
[ "$passes" -gt 0 ] && [ "$failures" -eq 0 ]
