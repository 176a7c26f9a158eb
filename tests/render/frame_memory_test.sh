#!/usr/bin/env bash
# Usage: frame_memory_test.sh SYLVA — run from the source root. Frames cost no memory: a headless render
# of the windy scene (wind, the sky model, shadows) holds as much after 400 frames as after 2, and under
# the validation layer. This is the test for the shader rule in shaders/common.glsl: Mesa 22.3's
# lavapipe recompiled a shader at every bind whose branch hung on uniform-buffer or push-constant values
# alone and never freed the copy, about 340 KB and a compile a frame (docs/renderer.md, "Shader variants
# on lavapipe"). 400 frames of that would be some 130 MB; the limit is 24 MiB.
set -uo pipefail
sylva=$1
. "$(dirname "$0")/../lib/checks.sh"
scene=tests/scenes/render_windy.json

peak() { # FRAMES: the render's peak resident memory, KiB
  "$sylva" render "$scene" -o "$tmp/frame.png" --width 160 --height 90 --frames "$1" --time-step 0.05 \
    --validate --json >"$tmp/render.json" 2>"$tmp/err" || { sed 's/^/  | /' "$tmp/err" >&2; echo 0; return; }
  jq -r '.peak_rss_kib' "$tmp/render.json"
}

short=$(peak 2)
long=$(peak 400)
echo "peak resident memory: 2 frames $short KiB, 400 frames $long KiB"
expect rendered test "$short" -gt 0 -a "$long" -gt 0
expect no-growth-per-frame test "$long" -le $((short + 24 * 1024))
finish "frame memory"
