#!/usr/bin/env bash
# Usage: recovery_test.sh SYLVA — run from the source root. The window's autosave and recovery under
# Xvfb, with the recovery files in $tmp/state (XDG_STATE_HOME, set by the harness):
#   1. a control window makes four key edits of the Fig. 3 tree and saves them (the expected document);
#      its clean exit after the save leaves no recovery file;
#   2. window A makes the same edits and keeps running: its recovery file appears;
#   3. window B opens the same scene meanwhile: it says it autosaves to a file of its own, its edit goes
#      there and A's file is left byte for byte; A is killed (kill -9), B quits with its edit unsaved and
#      says the file is kept;
#   4. with the scene changed so that A's edits no longer apply, `--recover yes` exits 2 and says why;
#   5. on the scene as it was, `--recover yes` replays A's four edits (found in A's slot, free again),
#      undo and redo work on them, the saved document equals the control's byte for byte, and the clean
#      exit after the save removes the file;
#   6. `--recover no` discards B's file; nothing is left;
#   7. an edit the document refuses (a bottom width over 200 m) is reported by the window;
#   8. window E makes the edits and is killed; window F, opened without --recover, asks (a modal that
#      keys do not get past), and its Restore button replays the edits: F saves the control's document.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool import jq cmp
cp scenes/paper/fig3_two_line.json "$tmp/scene.json"
# One volume 195 m wide at the bottom: widening it by 10% (.) goes past the 200 m the format allows.
cat >"$tmp/wide.json" <<'JSON'
{"format": "sylva-scene", "version": 1, "seed": 3,
 "terrain": {"size": [400, 400], "height": 0, "featureSize": 40},
 "cameras": [{"name": "front", "position": [0, 4.5, 17], "target": [0, 4.5, 0], "fovY": 45}],
 "trees": [{"id": 0, "position": [0, 0], "volumes": [{"cb": [0, 0, 0], "ct": [0, 8, 0], "wb": 195, "wt": 2}]}]}
JSON
# Opens a window (stdout $tmp/NAME.json, stderr $tmp/NAME.log), waits for it, focuses it and sets
# VIEW_PID; works with another window already open.
open_view() {
  local name=$1 before wid=""
  shift
  before=$(xdotool search --name "^Sylva" 2>/dev/null | sort)
  "$SYLVA_BIN" view "$@" --hide-ui --width 640 --height 360 >"$tmp/$name.json" 2>"$tmp/$name.log" &
  VIEW_PID=$!
  for _ in $(seq 1 150); do
    wid=$(comm -13 <(echo "$before") <(xdotool search --name "^Sylva" 2>/dev/null | sort) | head -1)
    [ -n "$wid" ] && break
    sleep 0.2
  done
  xdotool windowfocus "$wid"
  sleep 2
}
# Ctrl+KEY with Ctrl released last (S alone flies the camera).
chord() { xdotool keydown ctrl sleep 0.2 key "$1" sleep 0.2 keyup ctrl; }
# Selects the Fig. 3 tree and reshapes its lower volume: four edits.
edits() {
  xdotool mousemove 330 120 sleep 0.3 click 1 sleep 0.5
  for k in bracketright bracketright period bracketleft; do xdotool key "$k"; sleep 0.4; done
  sleep 1
}
recovery_files() { ls "$tmp/state/sylva/" 2>/dev/null | grep '\.recovery\.json$'; }
# The modal's Restore button, centred in the 640x360 view (found on a screenshot).
export RESTORE="162 197"
in_xvfb "$(declare -f open_view chord edits recovery_files)"'
  open_view control "$tmp/scene.json" --save "$tmp/expected.json" --command-log "$tmp/control_log.json"
  edits; chord s; sleep 0.5
  quit_view; cp "$tmp/rc" "$tmp/control.rc"
  recovery_files >"$tmp/after_control.txt"

  open_view a "$tmp/scene.json" --save "$tmp/never.json"; A_PID=$VIEW_PID
  edits
  recovery_files >"$tmp/after_a.txt"
  cp "$tmp/state/sylva/$(head -1 "$tmp/after_a.txt")" "$tmp/a_recovery.json"

  open_view b "$tmp/scene.json" --save "$tmp/never.json"
  xdotool mousemove 330 120 sleep 0.3 click 1 sleep 0.5 key comma sleep 1.5
  recovery_files >"$tmp/after_b.txt"
  cp "$tmp/state/sylva/$(head -1 "$tmp/after_a.txt")" "$tmp/a_after_b.json"
  kill -9 "$A_PID"; wait "$A_PID" 2>/dev/null; sleep 0.5
  quit_view; cp "$tmp/rc" "$tmp/b.rc"

  cp "$tmp/scene.json" "$tmp/scene.orig.json"
  jq ".trees[0].id = 5" "$tmp/scene.orig.json" >"$tmp/scene.json"
  "$SYLVA_BIN" view "$tmp/scene.json" --recover yes >"$tmp/changed.json" 2>"$tmp/changed.log"
  echo $? >"$tmp/changed.rc"
  cp "$tmp/scene.orig.json" "$tmp/scene.json"

  open_view c "$tmp/scene.json" --recover yes --save "$tmp/recovered.json" --command-log "$tmp/c_log.json"
  sleep 1; chord z; sleep 0.5; chord y; sleep 0.5; chord s; sleep 0.5
  quit_view; cp "$tmp/rc" "$tmp/c.rc"
  recovery_files >"$tmp/after_c.txt"

  open_view d "$tmp/scene.json" --recover no
  quit_view; cp "$tmp/rc" "$tmp/d.rc"
  recovery_files >"$tmp/after_d.txt"

  open_view refused "$tmp/wide.json"
  xdotool mousemove 320 250 sleep 0.3 click 1 sleep 0.5 key period sleep 1
  quit_view; cp "$tmp/rc" "$tmp/refused.rc"

  open_view e "$tmp/scene.json" --save "$tmp/never.json"; E_PID=$VIEW_PID
  edits
  kill -9 "$E_PID"; wait "$E_PID" 2>/dev/null
  open_view f "$tmp/scene.json" --save "$tmp/asked.json"
  shot asked
  xdotool key bracketright sleep 0.5
  xdotool mousemove $RESTORE sleep 0.3 click 1 sleep 1.5
  chord s; sleep 0.5
  quit_view; cp "$tmp/rc" "$tmp/f.rc"
  recovery_files >"$tmp/after_f.txt"
'
expect control-exit test "$(cat "$tmp/control.rc" 2>/dev/null)" = 0
expect control-saved jq -e '.saved | type == "string"' "$tmp/control.json"
expect control-made-four-edits jq -e '[.commands[] | select(.op == "setVolume")] | length == 4' "$tmp/control_log.json"
expect clean-exit-after-save-leaves-no-file test ! -s "$tmp/after_control.txt"
expect a-autosaved test "$(wc -l <"$tmp/after_a.txt")" = 1
expect a-file-holds-four-edits jq -e '.format == "sylva-recovery" and .edits == 4 and (.script.commands | length == 4)' \
  "$tmp/a_recovery.json"
expect b-says-it-has-its-own-file grep -q "another window has this scene open: this one autosaves to .*-2.recovery.json" "$tmp/b.log"
expect b-wrote-its-own-file test "$(wc -l <"$tmp/after_b.txt")" = 2
expect b-left-a-file-alone cmp "$tmp/a_after_b.json" "$tmp/a_recovery.json"
expect b-exit test "$(cat "$tmp/b.rc" 2>/dev/null)" = 0
expect b-kept-its-unsaved-edit grep -q "unsaved edits kept in .*-2.recovery.json" "$tmp/b.log"
expect changed-scene-exits-2 test "$(cat "$tmp/changed.rc")" = 2
expect changed-scene-says-why grep -q "cannot restore: the scene file changed since it was written (.*) and edit 1 no longer applies" \
  "$tmp/changed.log"
expect c-exit test "$(cat "$tmp/c.rc" 2>/dev/null)" = 0
expect c-restored-four jq -e '.recovered == 4 and .validation_errors == 0' "$tmp/c.json"
expect c-says-restored grep -q "restored 4 of 4 recovered steps from .*$(head -1 "$tmp/after_a.txt")" "$tmp/c.log"
expect recovered-equals-control cmp "$tmp/recovered.json" "$tmp/expected.json"
# The log holds only the steps that applied: the undo and redo of a replayed edit did.
expect undo-works-after-recovery jq -e '[.commands[] | .op] == ["setVolume", "setVolume", "setVolume", "setVolume", "undo", "redo"]' \
  "$tmp/c_log.json"
expect c-removed-its-file test "$(cat "$tmp/after_c.txt")" = "$(grep -e -2.recovery.json "$tmp/after_b.txt")"
# D finds B's file (the only one left) and discards it.
expect d-exit test "$(cat "$tmp/d.rc" 2>/dev/null)" = 0
expect d-discarded grep -q "discarded the recovery file" "$tmp/d.log"
expect nothing-left test ! -s "$tmp/after_d.txt"
expect refused-exit test "$(cat "$tmp/refused.rc" 2>/dev/null)" = 0
expect refused-in-the-log grep -q "edit refused: tree 0 would be invalid: /trees/0/volumes/0/wb: must be in \[0, 200\], got 214.5" \
  "$tmp/refused.log"
expect refused-in-the-report jq -e '.refused_edits == 1 and (.last_refused | test("must be in \\[0, 200\\]"))' "$tmp/refused.json"
expect f-exit test "$(cat "$tmp/f.rc" 2>/dev/null)" = 0
expect f-restored-from-the-modal jq -e '.recovered == 4' "$tmp/f.json"
expect modal-kept-keys-from-the-tools-and-restore-replayed cmp "$tmp/asked.json" "$tmp/expected.json"
expect f-left-nothing test ! -s "$tmp/after_f.txt"
if [ "$failures" -ne 0 ]; then
  keep_screenshots sylva-recovery-test
  for n in control a b c d refused changed e f; do
    echo "== $n: $(cat "$tmp/$n.json" 2>/dev/null)"; sed 's/^/  | /' "$tmp/$n.log" 2>/dev/null | tail -8
  done
  for f in after_control after_a after_b after_c after_d; do echo "$f: $(cat "$tmp/$f.txt" 2>/dev/null | tr '\n' ' ')"; done
fi
report recovery
