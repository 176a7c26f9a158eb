#!/usr/bin/env bash
# Usage: write_destination_test.sh SYLVA [--render] — run from the source root. Where every writer
# (replay -o, fit -o, export -o, species --save, render -o, view's --save/--export/--command-log) puts
# its file: a device, a FIFO, a folder or a read-only file refused with exit 2 before any work and left
# as it was, a symbolic link written through, stale temporary files of killed runs removed, and a scene
# saved into another folder still finding its species presets. With --render only render's write through a
# link, which needs a Vulkan device.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

paper=scenes/paper/fig3_two_line.json
photo=tests/golden/fig7_tropisms.png
cat >"$tmp/edits.json" <<'JSON'
{"format": "sylva-script", "version": 1, "commands": [{"op": "renameSpecies", "name": "birch", "to": "silverBirch"}]}
JSON

if [ "${2:-}" = "--render" ]; then
  mkdir "$tmp/real"
  echo old >"$tmp/real/shot.png"
  ln -s real/shot.png "$tmp/shot.png"
  check render-through-link 0 "$sylva" render "$paper" -o "$tmp/shot.png" --width 64 --height 48
  expect render-link-kept test -L "$tmp/shot.png"
  expect render-target-is-a-png grep -q PNG "$tmp/real/shot.png"
  expect render-no-temp-left test -z "$(find "$tmp" -name '.*.tmp-*')"
  finish write_destination_render
  exit
fi

# A device node of our own, so a broken check cannot damage the real /dev/null (we may run as root).
dev="$tmp/null"
if ! mknod "$dev" c 1 3 2>/dev/null; then dev=/dev/null; fi
writers=(
  "replay|$sylva replay scenes/forest.json $tmp/edits.json -o"
  "fit|$sylva fit $photo -o"
  "export|$sylva export $paper -o"
  "species|$sylva species scenes/forest.json birch --save"
  "render|$sylva render $paper --width 64 --height 48 -o"
)
mkfifo "$tmp/fifo"
mkdir "$tmp/folder.glb"
for w in "${writers[@]}"; do
  name=${w%%|*}
  read -r -a cmd <<<"${w#*|}"
  check "$name-device" 2 timeout 60 "${cmd[@]}" "$dev"
  expect "$name-device-says" grep -qx "sylva $name: cannot write $dev: not a regular file (a character device)" "$tmp/err"
  expect "$name-device-still-a-device" test -c "$dev"
  check "$name-fifo" 2 timeout 60 "${cmd[@]}" "$tmp/fifo"
  expect "$name-fifo-says" grep -qx "sylva $name: cannot write $tmp/fifo: not a regular file (a FIFO)" "$tmp/err"
  expect "$name-fifo-still-a-fifo" test -p "$tmp/fifo"
  check "$name-folder" 2 timeout 60 "${cmd[@]}" "$tmp/folder.glb"
  expect "$name-folder-says" grep -qx "sylva $name: cannot write $tmp/folder.glb: not a regular file (a folder)" "$tmp/err"
  # Read-only, also for root: refused, and the file keeps its bytes.
  echo old >"$tmp/ro.glb" && chmod a-w "$tmp/ro.glb"
  check "$name-read-only" 2 timeout 60 "${cmd[@]}" "$tmp/ro.glb"
  expect "$name-read-only-says" grep -qx "sylva $name: cannot write $tmp/ro.glb: the file is read-only" "$tmp/err"
  expect "$name-read-only-kept" grep -qx old "$tmp/ro.glb"
  rm -f "$tmp/ro.glb"
  ln -sf missing/x.glb "$tmp/dangling.glb"
  check "$name-dangling-link" 2 timeout 60 "${cmd[@]}" "$tmp/dangling.glb"
  expect "$name-dangling-says" grep -qx "sylva $name: cannot write $tmp/dangling.glb: it is a symbolic link to $tmp/missing/x.glb, which does not exist" "$tmp/err"
  expect "$name-dangling-creates-nothing" test ! -e "$tmp/missing"
done

# The window refuses its destinations before it opens one (no display is needed to be told).
check view-save-device 2 "$sylva" view "$paper" --save "$dev"
expect view-save-says grep -qx "sylva view: --save: cannot write $dev: not a regular file (a character device)" "$tmp/err"
check view-command-log-fifo 2 "$sylva" view "$paper" --command-log "$tmp/fifo"
expect view-command-log-says grep -qx "sylva view: --command-log: cannot write $tmp/fifo: not a regular file (a FIFO)" "$tmp/err"
check view-export-folder 2 "$sylva" view "$paper" --export "$tmp/folder.glb"

# Through a symbolic link: the target is replaced, the link stays a link (each writer but render,
# which needs a device: see --render).
mkdir "$tmp/real"
for out in scene.json fit.json tree.glb birch.json; do echo old >"$tmp/real/$out"; ln -s "real/$out" "$tmp/$out"; done
check replay-through-link 0 "$sylva" replay scenes/forest.json "$tmp/edits.json" -o "$tmp/scene.json"
check fit-through-link 0 "$sylva" fit "$photo" -o "$tmp/fit.json"
check export-through-link 0 "$sylva" export "$paper" -o "$tmp/tree.glb"
check species-through-link 0 "$sylva" species scenes/forest.json birch --save "$tmp/birch.json"
for out in scene.json fit.json tree.glb birch.json; do
  expect "link-kept-$out" test -L "$tmp/$out"
  expect "target-replaced-$out" test "$(cat "$tmp/real/$out" | head -c 3)" != old
done
expect replay-through-link-validates "$sylva" validate "$tmp/scene.json"
expect fit-through-link-validates "$sylva" validate "$tmp/fit.json"
expect species-through-link-validates "$sylva" validate "$tmp/birch.json"

# Saved into another folder, the scene's preset paths are rewritten: the saved file loads.
mkdir -p "$tmp/other/dir"
check replay-elsewhere 0 "$sylva" replay scenes/forest.json "$tmp/edits.json" -o "$tmp/other/dir/f.json"
check replay-elsewhere-validates 0 "$sylva" validate "$tmp/other/dir/f.json"
expect replay-elsewhere-relative jq -e '[.species[] | select(.preset) | .preset | startswith("../")] | length == 3 and all' "$tmp/other/dir/f.json"
expect replay-elsewhere-renamed-inline jq -e '.species | map(select(.name == "silverBirch")) | length == 1' "$tmp/other/dir/f.json"
"$sylva" grow scenes/forest.json --json | jq -c '[.trees[] | .hash]' >"$tmp/h1"
"$sylva" grow "$tmp/other/dir/f.json" --json | jq -c '[.trees[] | .hash]' >"$tmp/h2"
expect replay-elsewhere-grows-the-same cmp -s "$tmp/h1" "$tmp/h2"
# Beside the scene, the paths are written as they were read.
cp -r scenes "$tmp/copy"
check replay-beside 0 "$sylva" replay "$tmp/copy/forest.json" "$tmp/edits.json" -o "$tmp/copy/f.json"
expect replay-beside-as-read jq -e '.species[0].preset == "species/broadleaf.json"' "$tmp/copy/f.json"

# A temporary file a killed run left (an hour old, nobody holding it) goes with the next write of
# the same output; another output's stays.
head -c 100000 /dev/zero >"$tmp/other/dir/.f.json.tmp-Killed"
head -c 100 /dev/zero >"$tmp/other/dir/.g.json.tmp-Killed"
touch -d '1 hour ago' "$tmp/other/dir/.f.json.tmp-Killed" "$tmp/other/dir/.g.json.tmp-Killed"
check replay-again 0 "$sylva" replay scenes/forest.json "$tmp/edits.json" -o "$tmp/other/dir/f.json"
expect stale-temp-removed test ! -e "$tmp/other/dir/.f.json.tmp-Killed"
expect other-temp-kept test -e "$tmp/other/dir/.g.json.tmp-Killed"
rm "$tmp/other/dir/.g.json.tmp-Killed"
expect nothing-left-behind test -z "$(find "$tmp" -name '.*.tmp-*')"

finish write_destination
