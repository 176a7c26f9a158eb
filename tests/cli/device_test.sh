#!/usr/bin/env bash
# Usage: device_test.sh SYLVA — run from the source root. --device picks a Vulkan device by index
# (digits only) or by name; a choice that names no device is bad input (exit 2) and the message lists
# the devices there are.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"

scene=scenes/paper/fig3_two_line.json
check device-index-0 0 "$sylva" render "$scene" -o "$tmp/index.png" --width 64 --height 64 --device 0
check device-lavapipe 0 "$sylva" render "$scene" -o "$tmp/lavapipe.png" --width 64 --height 64 --device lavapipe
expect device-index-and-name-agree cmp -s "$tmp/index.png" "$tmp/lavapipe.png"
check device-name-any-case 0 "$sylva" render "$scene" -o "$tmp/name.png" --width 64 --height 64 --device LLVMPIPE
check device-unknown-index 2 "$sylva" render "$scene" -o "$tmp/none.png" --width 64 --height 64 --device 99
expect device-unknown-lists-devices grep -q "0: " "$tmp/err"
expect device-unknown-writes-nothing test ! -e "$tmp/none.png"
check device-unknown-name 2 "$sylva" bench render --scene "$scene" --frames 1 --device no-such-gpu
expect device-unknown-names-choice grep -q "no-such-gpu" "$tmp/err"

finish device
