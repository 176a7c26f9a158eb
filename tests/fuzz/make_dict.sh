#!/usr/bin/env bash
# Regenerates sylva.dict, the libFuzzer dictionary of the formats' keys and names: every string literal
# of the scene library that reads like a key (an identifier), plus JSON's own tokens.
set -euo pipefail
cd "$(dirname "$0")/../.."
{
  echo "# libFuzzer dictionary: keys, ops and names of the sylva-scene, sylva-species and sylva-script"
  echo "# formats, from growth/scene's string literals (tests/fuzz/make_dict.sh regenerates it)."
  for t in true false null 1e999 -0 0.5 4294967295 18446744073709551616 '{' '}' '[' ']' ':' ','; do
    printf '"%s"\n' "$t"
  done
  grep -ohE '"[A-Za-z][A-Za-z0-9_-]{0,40}"' growth/scene/*.cpp growth/scene/*.h | sort -u |
    sed -E 's/^"(.*)"$/"\\"\1\\""/'
} > tests/fuzz/sylva.dict
