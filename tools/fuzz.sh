#!/usr/bin/env bash
# Runs one libFuzzer target of tests/fuzz for SECONDS (docs/fuzzing.md):
#   tools/fuzz.sh TARGET SECONDS [LIBFUZZER ARGS...]      TARGET: scene_fuzz species_fuzz script_fuzz edit_fuzz
# Builds it (build/fuzz) when needed, seeds it from the shipped scenes, presets and scripts and from the
# committed inputs of earlier findings (tests/fuzz/regressions/TARGET), keeps the inputs it finds
# interesting in build/fuzz/corpus/TARGET for the next run, and writes a finding to build/fuzz/findings/.
# Exits non-zero on any finding: a crash or sanitizer report, a broken loader promise (fuzz_support.h),
# a leak, an input taking over 10 s or a run over 2 GB resident.
set -euo pipefail
cd "$(dirname "$0")/.."

usage="usage: tools/fuzz.sh scene_fuzz|species_fuzz|script_fuzz|edit_fuzz SECONDS [libFuzzer args]"
target=${1:?$usage}
seconds=${2:?$usage}
shift 2
case "$target" in
  scene_fuzz | species_fuzz | script_fuzz | edit_fuzz) ;;
  *) echo "fuzz.sh: unknown target '$target'; $usage" >&2; exit 2 ;;
esac

tools/build.sh fuzz --target "$target" >/dev/null

# The seeds, made again on every run from what the repository ships.
seeds=build/fuzz/seeds/$target
rm -rf "$seeds"
mkdir -p "$seeds" "build/fuzz/corpus/$target" build/fuzz/findings build/fuzz/logs
copy() { for f in "$@"; do cp "$f" "$seeds/$(echo "${f%.json}" | tr / _)"; done; }
# edit_fuzz reads one byte naming its start scene ('0' + index in kScenes, edit_fuzz.cpp), then the
# inside of a "commands" array: a script's commands together, and each command alone.
edit_seeds() { # SCENE_INDEX SCRIPT
  local name
  name=$(echo "${2%.json}" | tr / _)
  { printf '%s' "$1"; jq -r '.commands | map(tojson) | join(",")' "$2"; } > "$seeds/${name}_$1"
  local i=0
  while IFS= read -r command; do
    printf '%s%s' "$1" "$command" > "$seeds/${name}_$1_$i"
    i=$((i + 1))
  done < <(jq -c '.commands[]' "$2")
}
case "$target" in
  scene_fuzz) copy scenes/*.json scenes/paper/*.json scenes/scripts/*_empty.json scenes/scripts/sketch/canvas.json \
                   tests/scenes/*.json tests/scenes/bad/*.json ;;
  species_fuzz) copy scenes/species/*.json tests/scenes/bad/*.json ;;
  script_fuzz) copy scenes/scripts/*.json scenes/scripts/sketch/*.json ;;
  edit_fuzz)
    edit_seeds 0 scenes/scripts/fig3_edits.json
    edit_seeds 1 scenes/scripts/fig4_edits.json
    edit_seeds 2 scenes/scripts/ecosystem_build.json
    # large_tree.json (29 steps on a benchmark-sized tree) alone takes 10 s under the sanitizers.
    for s in scenes/scripts/sketch/*.json; do
      [ "$(jq -r .format "$s")" = sylva-script ] && [ "${s##*/}" != large_tree.json ] && edit_seeds 3 "$s"
    done
    edit_seeds 4 scenes/scripts/resize_and_branch.json
    for s in scenes/scripts/fig3_edits.json scenes/scripts/fig4_edits.json scenes/scripts/resize_and_branch.json \
             scenes/scripts/ecosystem_build.json; do
      for k in 5 6 7; do edit_seeds "$k" "$s"; done
    done ;;
esac
dirs=("build/fuzz/corpus/$target" "$seeds")
[ -d "tests/fuzz/regressions/$target" ] && dirs+=("tests/fuzz/regressions/$target")

log=build/fuzz/logs/$target.log
status=0
ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1} UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1} \
  nice "build/fuzz/tests/fuzz/$target" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 \
  -dict=tests/fuzz/sylva.dict -artifact_prefix="build/fuzz/findings/$target-" -print_final_stats=1 \
  "$@" "${dirs[@]}" > "$log" 2>&1 || status=$?
runs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
if [ "$status" -ne 0 ]; then
  tail -n 60 "$log" >&2
  echo "fuzz.sh: $target FOUND A PROBLEM after ${runs:-?} runs (exit $status); the input is in build/fuzz/findings/, the log in $log" >&2
  exit 1
fi
echo "fuzz.sh: $target: ${runs:-?} runs in $seconds s, no finding ($(grep -c . <(ls "build/fuzz/corpus/$target")) inputs kept)"
