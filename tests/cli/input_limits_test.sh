#!/usr/bin/env bash
# Usage: input_limits_test.sh SYLVA — run from the source root. Every input goes through one bounded
# reader (growth/scene/bounded_read.h): devices, FIFOs and folders are refused by name, each kind of file
# has a size cap, a file under its cap parses in bounded memory, running out of memory is a message
# (never an abort), and messages name the file and the value exactly (scenes/README.md, "Limits").
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

scene=scenes/paper/fig3_two_line.json

# Exactly this one line on stdout (validate) or stderr (the other commands).
says() { [ "$(cat "$tmp/$1")" = "$2" ]; }

# Devices, FIFOs and folders: refused without reading (a FIFO would block, /dev/zero never ends).
check validate-dev-zero 2 timeout 20 "$sylva" validate /dev/zero
expect validate-dev-zero-says says out "/dev/zero: not a regular file (a character device)"
mkfifo "$tmp/fifo"
check validate-fifo 2 timeout 20 "$sylva" validate "$tmp/fifo"
expect validate-fifo-says says out "$tmp/fifo: not a regular file (a FIFO)"
check validate-folder 2 "$sylva" validate "$tmp"
expect validate-folder-says says out "$tmp: not a regular file (a folder)"
check grow-dev-zero 2 timeout 20 "$sylva" grow /dev/zero --json
expect grow-dev-zero-says says err "/dev/zero: not a regular file (a character device)"
check grow-fifo 2 timeout 20 "$sylva" grow "$tmp/fifo"
check inspect-dev-zero 2 timeout 20 "$sylva" inspect /dev/urandom --json
expect inspect-dev-zero-says grep -qx "/dev/urandom: not a regular file (a character device)" "$tmp/err"
# render refuses the scene before it looks for a device.
check render-dev-zero 2 timeout 20 "$sylva" render /dev/zero -o "$tmp/r.png" --width 64 --height 64
expect render-dev-zero-says grep -qx "/dev/zero: not a regular file (a character device)" "$tmp/err"
expect render-dev-zero-no-device bash -c "! grep -q '^device:' '$tmp/err'"
expect render-dev-zero-no-png test ! -e "$tmp/r.png"
check replay-script-dev-zero 2 timeout 20 "$sylva" replay "$scene" /dev/zero
expect replay-script-dev-zero-says grep -qx "/dev/zero: not a regular file (a character device)" "$tmp/err"
check replay-script-fifo 2 timeout 20 "$sylva" replay "$scene" "$tmp/fifo"
expect replay-script-fifo-says grep -qx "$tmp/fifo: not a regular file (a FIFO)" "$tmp/err"
printf '{"format": "sylva-scene", "version": 1, "species": [{"preset": "/dev/urandom"}]}' >"$tmp/preset.json"
check species-preset-urandom 2 timeout 20 "$sylva" species "$tmp/preset.json"
expect species-preset-urandom-says grep -qx \
  "$tmp/preset.json: /species/0/preset: preset /dev/urandom: not a regular file (a character device)" "$tmp/err"
check validate-preset-urandom 2 timeout 20 "$sylva" validate "$tmp/preset.json"
expect validate-preset-urandom-says says out \
  "$tmp/preset.json: /species/0/preset: preset /dev/urandom: not a regular file (a character device)"

# Size caps, from the file's size before reading (a sparse file: no disk, no memory).
truncate -s $((128 * 1024 * 1024 + 1)) "$tmp/huge.json"
check validate-over-cap 2 "$sylva" validate "$tmp/huge.json"
expect validate-over-cap-says says out "$tmp/huge.json: too large: 134217729 bytes (a scene is at most 128 MiB)"
check replay-script-over-cap 2 "$sylva" replay "$scene" "$tmp/huge.json"
expect replay-script-over-cap-says grep -qx \
  "$tmp/huge.json: too large: 134217729 bytes (an edit script is at most 128 MiB)" "$tmp/err"
printf '{"format": "sylva-scene", "version": 1, "species": [{"preset": "huge.json"}]}' >"$tmp/big_preset.json"
check preset-over-cap 2 "$sylva" validate "$tmp/big_preset.json"
expect preset-over-cap-says says out \
  "$tmp/big_preset.json: /species/0/preset: preset $tmp/huge.json: too large: 134217729 bytes (a species preset is at most 4 MiB)"

# A hostile file just under the scene cap: 33 million empty objects would take 3 GB as parsed; the
# parser's tally stops it at 1536 MiB, so it fails cleanly within 2.5 GB of address space. Not under
# AddressSanitizer (tools/test.sh sets ASAN_OPTIONS): its shadow memory does not fit an address-space limit.
if [ -z "${ASAN_OPTIONS:-}" ]; then
  { printf '['; yes '{},' | head -c $((128 * 1024 * 1024 - 8)); printf '{}]'; } >"$tmp/objects.json"
  check validate-hostile-objects 2 bash -c "ulimit -v 2500000; exec '$sylva' validate '$tmp/objects.json'"
  expect validate-hostile-objects-says grep -qx \
    "$tmp/objects.json: too large to load: its [0-9]* JSON values so far would take more than 1536 MiB of memory" "$tmp/out"
  # With less memory than that, running out is a message and exit 2, never an abort (exit 134).
  check validate-out-of-memory 2 bash -c "ulimit -v 700000; exec '$sylva' validate '$tmp/objects.json'"
  expect validate-out-of-memory-says says out "$tmp/objects.json: out of memory while parsing 134217724 bytes"
  check grow-out-of-memory 2 bash -c "ulimit -v 700000; exec '$sylva' grow '$tmp/objects.json'"
  expect grow-out-of-memory-says says err "$tmp/objects.json: out of memory while parsing 134217724 bytes"
  rm -f "$tmp/objects.json"
fi

# Images: a PNG header declaring 20000 x 20000 grey pixels (which stb_image would decode: 400 MB) is
# refused before decoding.
printf '\x89PNG\r\n\x1a\n\x00\x00\x00\x0dIHDR\x00\x00\x4e\x20\x00\x00\x4e\x20\x08\x00\x00\x00\x00\x00\x00\x00\x00' \
  >"$tmp/huge.png"
check fit-huge-png 2 timeout 20 "$sylva" fit "$tmp/huge.png"
expect fit-huge-png-says says err \
  "$tmp/huge.png: the image is 20000 x 20000 pixels: at most 16384 on a side and 67108864 pixels in all"
check fit-dev-zero 2 timeout 20 "$sylva" fit /dev/zero
expect fit-dev-zero-says says err "/dev/zero: not a regular file (a character device)"
check fit-folder 2 "$sylva" fit "$tmp"
expect fit-folder-says says err "$tmp: not a regular file (a folder)"

# Messages: a syntax error between members names no pointer (no "/:"), only where it is.
printf '{' >"$tmp/open.json"
check syntax-open 2 "$sylva" validate "$tmp/open.json"
expect syntax-open-says says out \
  "$tmp/open.json: invalid JSON at byte 2, line 1, column 2: syntax error while parsing object key - unexpected end of input; expected string literal"
printf '{"format": "sylva-scene", "version": 1,, }' >"$tmp/comma.json"
check syntax-comma 2 "$sylva" validate "$tmp/comma.json"
expect syntax-comma-no-pointer grep -q "^$tmp/comma.json: invalid JSON at byte 40, line 1, column 40: " "$tmp/out"
# Control characters in a key are escaped: one line, no escape sequence reaches the terminal.
printf '{"format": "sylva-scene", "version": 1, "a\\n\\u001b[31mred": 1}' >"$tmp/control.json"
check control-key 2 "$sylva" validate "$tmp/control.json"
expect control-key-says says out "$tmp/control.json: /a\\n\\u001b[31mred: unknown key \"a\\n\\u001b[31mred\""
expect control-key-one-line test "$(wc -l <"$tmp/out")" -eq 1
expect control-key-no-escape bash -c "! grep -q $'\\x1b' '$tmp/out'"
# -0 is 0 for every integer field: a seed and an id alike.
printf '{"format": "sylva-scene", "version": 1, "seed": -0, "trees": [{"id": -0, "seed": -0, "position": [0, 0],
  "volumes": [{"cb": [0, 0, 0], "ct": [0, 5, 0], "wb": 2, "wt": 1}]}]}' >"$tmp/minus_zero.json"
check minus-zero 0 "$sylva" validate "$tmp/minus_zero.json"
check minus-zero-grow 0 "$sylva" grow "$tmp/minus_zero.json" --json
expect minus-zero-id jq -e '.trees[0].id == 0' "$tmp/out"
printf '{"format": "sylva-scene", "version": 1, "seed": -1}' >"$tmp/minus_one.json"
check minus-one 2 "$sylva" validate "$tmp/minus_one.json"
expect minus-one-says grep -qx "$tmp/minus_one.json: /seed: must be a non-negative integer, got -1" "$tmp/out"
# A volume the grower cannot take is reported at the volume, not the tree.
printf '{"format": "sylva-scene", "version": 1, "trees": [{"id": 1, "position": [0, 0], "volumes": [
  {"cb": [0, 0, 0], "ct": [0, 1e-300, 0], "wb": 2, "wt": 1}]}]}' >"$tmp/flat_volume.json"
check flat-volume 2 "$sylva" validate "$tmp/flat_volume.json"
expect flat-volume-says says out \
  "$tmp/flat_volume.json: /trees/0/volumes/0: the grower cannot take this volume: a volume has a negative width or no height"

finish input_limits
