# Sourced by soak_test.sh under Xvfb, after start_view: soak_session runs rounds of edits for
# $SOAK_SECONDS (those that start in the first $SOAK_WARMUP seconds edit the species three times)
# while a background sampler writes "SECONDS RSS_KIB" lines to $tmp/rss.txt; it writes the rounds run
# to $tmp/rounds and the exports asked for to $tmp/exports.
#
# Window pixels (1024x768, UI shown), found on screenshots of render_forest.json:
START_TREE="575 380"   # a birch from the scene camera; F frames it, and then it is at the centre
CENTRE="512 384"
# After F, with the sketch tool: open ground right of the birch, clear of the panels on the left.
PLANT="800 700"
TRUNK_L="794 700 798 600" TRUNK_R="808 700 804 600"
TRUNK_CLICK="801 650"
LASSO="740 560 880 560 880 740 740 740 740 575"
# The Ecosystem panel's rows (see ecosystem_test.sh): broadleaf in the species list, the grab of the
# upper end of its "bottom width (m)" range.
BROADLEAF="60 374" WIDTH_MAX="196 592"
# The centre handle of the birch's lowest volume once framed (the select tool drags it).
HANDLE="503 481"

# Ctrl+KEY with Ctrl released last (S alone would fly the camera back).
chord() { xdotool keydown ctrl sleep 0.2 key "$1" sleep 0.2 keyup ctrl sleep 0.3; }

# drag BUTTON STEP X0 Y0 X1 Y1 ...: press, move along the polyline in steps of at most STEP pixels
# (a frame or two each), release.
drag() {
  local button=$1 step=$2
  shift 2
  local moves
  moves=$(polyline_moves "$step" 0.05 "$@")
  xdotool mousemove $1 $2 sleep $PAUSE mousedown $button sleep 0.3 $moves sleep 0.3 mouseup $button sleep $PAUSE
}
# Around a press and a release: a frame that saw the pointer move and the button go down at once
# would count the move as a look (a drag there and back would not turn the view back).
PAUSE=${SOAK_PAUSE:-0.3}
look() { PAUSE=${SOAK_PAUSE:-0.8} drag 3 20 "$@"; }

click() { xdotool mousemove $1 $2 sleep 0.3 click 1 sleep 0.4; }
hold() { xdotool keydown "$1" sleep "$2" keyup "$1" sleep 0.1; }

# The steps the log gained since it held $1 commands that are still in the history (undos taken off).
log_net_since() {
  jq --argjson n "$1" '.commands[$n:] | map(if .op == "undo" then -1 elif .op == "redo" then 1 else 1 end) | add // 0' \
    "$tmp/log.json"
}
log_length() { jq '.commands | length' "$tmp/log.json" 2>/dev/null || echo 0; }

# Ctrl+S, again if the command log (written by every save) did not change within 3 s: a chord lost
# under load would leave a stale log, and the sketch's undo count with it.
save() {
  local before try
  before=$(stat -c %y "$tmp/log.json" 2>/dev/null)
  for try in 1 2 3; do
    chord s
    for _ in $(seq 1 15); do
      [ "$(stat -c %y "$tmp/log.json" 2>/dev/null)" != "$before" ] && return 0
      sleep 0.2
    done
  done
}

# Flies out and back (W/S, A/D, E/Q, a right drag and its reverse: the view's yaw and pitch come back
# exactly, the position about), then frames the selected birch (F), which puts the camera back where it
# was, and clicks it to keep it selected.
fly_and_frame() {
  hold w 0.6; hold s 0.6; hold a 0.4; hold d 0.4; hold e 0.3; hold q 0.3
  look 700 300 780 310
  look 780 310 700 300
  xdotool key f sleep 0.5
  click $CENTRE
}

# The birch's volumes: widen and narrow by key, drag the centre handle (right, or back left on odd
# rounds), undo twice and redo once.
volume_edits() {
  local r=$1 x=${HANDLE% *} y=${HANDLE#* } dx=20
  local k
  for k in bracketright bracketright bracketleft period comma; do xdotool key $k sleep 0.3; done
  [ $((r % 2)) -eq 1 ] && { x=$((x + dx)); dx=-$dx; }
  drag 1 5 $x $y $((x + dx)) $y
  chord z; chord z; chord y
}

# The ecosystem panel: broadleaf's bottom width dragged up (or back down on odd rounds): one
# setSpecies step that regrows its five trees; undo and redo it.
species_edit() {
  local r=$1 x=${WIDTH_MAX% *} y=${WIDTH_MAX#* } dx=30
  [ $((r % 2)) -eq 1 ] && { x=$((x + dx)); dx=-$dx; }
  xdotool key t sleep 0.8
  click $BROADLEAF
  drag 1 6 $x $y $((x + dx)) $y
  xdotool mousemove 900 200 sleep 0.2 key t sleep 0.5
  chord z; chord y
}

# The sketch tool: plant a tree, draw a trunk, predict on it (G), lasso the predictions;
# then undo every step the sketch added (the log, written on Ctrl+S, says how many), so that the
# document does not grow from round to round.
sketch_and_undo() {
  save
  local before
  before=$(log_length)
  xdotool key k sleep 0.5
  click $PLANT
  drag 1 5 $TRUNK_L
  drag 1 5 $TRUNK_R
  xdotool mousemove $TRUNK_CLICK sleep 0.5 key g sleep 2.5   # predict (a double click, but no frame can miss it)
  drag 1 15 $LASSO
  xdotool key k sleep 0.3
  save
  local n i
  n=$(log_net_since "$before")
  for i in $(seq 1 "$n"); do chord z; done
}

export_forest() {
  local before
  before=$(grep -c "^exported " "$tmp/err.log")
  xdotool key x
  for _ in $(seq 1 120); do
    [ "$(grep -c "^exported \|^export failed" "$tmp/err.log")" -gt "$before" ] && break
    sleep 0.5
  done
}

rss_line() { echo "$(($(date +%s) - $1)) $(awk '/^VmRSS:/ { print $2 }' "/proc/$VIEW_PID/status" 2>/dev/null)"; }

# Every $SOAK_SAMPLE seconds a line; it sleeps a second at a time so that it ends soon after its kill.
sample_rss() {
  local start=$1 next=0
  while kill -0 "$VIEW_PID" 2>/dev/null; do
    if [ $(($(date +%s) - start)) -ge "$next" ]; then
      rss_line "$start" >>"$tmp/rss.txt"
      next=$((next + SOAK_SAMPLE))
    fi
    sleep 1
  done
}

soak_session() {
  local start r=0 exports=0 sampler
  start=$(date +%s)
  sample_rss "$start" &
  sampler=$!
  click $START_TREE
  xdotool key f sleep 0.5
  # Rounds while one more fits (as long as the last took).
  local began last=0
  while [ $(($(date +%s) - start + last)) -le "$SOAK_SECONDS" ] || [ "$r" -eq 0 ]; do
    began=$(date +%s)
    fly_and_frame
    volume_edits $r
    species_edit $r
    if [ $(($(date +%s) - start)) -lt "$SOAK_WARMUP" ]; then species_edit $((r + 1)); species_edit $r; fi
    sketch_and_undo
    click $CENTRE
    if [ $((r % 3)) -eq 0 ]; then export_forest; exports=$((exports + 1)); fi
    save
    r=$((r + 1))
    echo "$r" >"$tmp/rounds"
    last=$(($(date +%s) - began))
  done
  export_forest
  exports=$((exports + 1))
  echo "$exports" >"$tmp/exports"
  # The last sample, then the sampler stops.
  rss_line "$start" >>"$tmp/rss.txt"
  kill "$sampler" 2>/dev/null
  wait "$sampler" 2>/dev/null
}
