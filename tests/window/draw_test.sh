#!/usr/bin/env bash
# Usage: draw_test.sh SYLVA — run from the source root. The volume tool in `sylva view` under Xvfb:
# select the Fig. 3 tree, press V, drag a bottom line and a top line with the mouse; then with B click
# the trunk and drag an independent-branch volume's two lines; save, quit. Check that the saved
# document holds a third, stacked volume in the drawn form whose end points are where the mouse went
# (projected back to within a pixel), a fourth, independent volume attached on the trunk where it was
# clicked, that the tree's hash changed, and that there were no validation errors.
set -uo pipefail
. "$(dirname "$0")/harness.sh"
window_test_setup "$1" xdotool jq awk
cp scenes/paper/fig3_two_line.json "$tmp/scene.json"
# The mouse strokes (window pixels): bottom line, then top line, above the tree's crown.
export B0="240 70" B1="420 64" T0="300 22" T1="380 16"
in_xvfb '
  start_view "$tmp/scene.json" --hide-ui --validate --width 640 --height 360 --save "$tmp/saved.json"
  xdotool mousemove 330 120 sleep 0.3 click 1 sleep 0.5
  xdotool key v; sleep 0.4
  stroke() { xdotool mousemove $1 sleep 0.3 mousedown 1 sleep 0.3 mousemove $2 sleep 0.3 mousemove $3 sleep 0.3 mouseup 1 sleep 0.5; }
  stroke "$B0" "$(echo $B0 $B1 | awk "{print int((\$1+\$3)/2), int((\$2+\$4)/2)}")" "$B1"
  stroke "$T0" "$(echo $T0 $T1 | awk "{print int((\$1+\$3)/2), int((\$2+\$4)/2)}")" "$T1"
  sleep 1.5
  xdotool key v; sleep 0.3
  xdotool key b; sleep 0.3
  xdotool mousemove 307 244 sleep 0.3 click 1 sleep 0.5   # the trunk at (0.3, 2.0, 0)
  stroke "400 250" "425 240" "450 230"
  stroke "480 200" "510 195" "540 190"
  sleep 2
  xdotool key ctrl+s; sleep 0.5
  quit_view
'
expect_clean_exit
expect two-volumes-drawn jq -e '.drawn_volumes == 2' "$tmp/out.json"
expect four-volumes jq -e '.trees[0].volumes | length == 4' "$tmp/saved.json"
expect independent-on-the-trunk jq -e '.trees[0].volumes[3] | .kind == "independent" and
  ((.attach[0] - 0.3) | fabs) < 0.35 and ((.attach[1] - 2.0) | fabs) < 0.35 and (.attach[2] | fabs) < 0.35' "$tmp/saved.json"
expect stacked-on-the-top jq -e '.trees[0].volumes[2].parent == 1 and (.trees[0].volumes[2].kind // "stacked") == "stacked"' "$tmp/saved.json"
# The saved end points are the drawn ones (the tree stands at the origin, unrotated).
expect saved-equals-drawn jq -e --slurpfile o "$tmp/out.json" '
  [.trees[0].volumes[3].lines.bottom[], .trees[0].volumes[3].lines.top[]] as $s | $o[0].last_drawn as $d |
  [range(0; 4) | [range(0; 3) as $k | ($s[.][$k] - $d[.][$k]) | fabs] | max] | max < 1e-3' "$tmp/saved.json"
expect stacked-volume-drawn-form jq -e '
  .trees[0].volumes[2].lines | (.bottom | length == 2) and (.top | length == 2)' "$tmp/saved.json"
# Each end point projects back onto the pixel the mouse was at, within 1.5 pixels (the scene's camera:
# the view did not move).
cam=$(jq -c '.cameras[0]' "$tmp/scene.json")
points=$(jq -r '.trees[0].volumes[2].lines | (.bottom + .top)[] | map(tostring) | join(" ")' "$tmp/saved.json")
expect end-points-where-the-mouse-went awk -v cam="$cam" -v px="$B0 $B1 $T0 $T1" -v pts="$points" '
  BEGIN {
    gsub(/[^-0-9.,]/, " ", cam); split(cam, c, /[ ,]+/)
    n = 0; for (i = 1; i <= length(c); ++i) if (c[i] != "") v[++n] = c[i]
    px0 = v[1]; py0 = v[2]; pz0 = v[3]; tx = v[4]; ty = v[5]; tz = v[6]; fov = v[7] * 3.14159265358979 / 180
    fx = tx - px0; fy = ty - py0; fz = tz - pz0; l = sqrt(fx*fx + fy*fy + fz*fz); fx /= l; fy /= l; fz /= l
    rx = -fz; ry = 0; rz = fx; l = sqrt(rx*rx + rz*rz); rx /= l; rz /= l       # right = forward x up
    ux = ry*fz - rz*fy; uy = rz*fx - rx*fz; uz = rx*fy - ry*fx               # up = right x forward
    split(px, m, " "); split(pts, p, "\n")
    t = sin(fov / 2) / cos(fov / 2); aspect = 640 / 360; worst = 0  # awk has no tan
    for (k = 1; k <= 4; ++k) {
      split(p[k], q, " "); dx = q[1] - px0; dy = q[2] - py0; dz = q[3] - pz0
      xc = dx*rx + dy*ry + dz*rz; yc = dx*ux + dy*uy + dz*uz; zc = dx*fx + dy*fy + dz*fz
      sx = (xc / (zc * t * aspect) + 1) / 2 * 640; sy = (1 - yc / (zc * t)) / 2 * 360
      e = sqrt((sx - m[2*k-1])^2 + (sy - m[2*k])^2); if (e > worst) worst = e
    }
    print "worst end-point error " worst " px" > "/dev/stderr"
    exit !(worst <= 1.5)
  }'
expect hash-changed test "$(tree_hash "$tmp/scene.json")" != "$(tree_hash "$tmp/saved.json")"
if [ "$failures" -ne 0 ]; then
  show_view_output
  jq -c '.trees[0].volumes[2]' "$tmp/saved.json" 2>/dev/null
fi
report draw
