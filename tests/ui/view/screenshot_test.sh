#!/usr/bin/env bash
# Screenshots of the real window under Xvfb with Mesa's software GL: an empty workspace, crusher
# loaded, a red conflict, the assembly animation at t = 0.5, the insertion-direction map of a
# part, a device with a loose part (yellow), the colliding sweep of a part blocked on its way in
# and, when CGAL is built, the STL export preview. Each PNG must be a real picture (not blank:
# grey-level spread), and each must show its colour: red parts in the conflict shot and (almost)
# none in the valid example, green and red cells in the map panel, yellow in the rattle shot, a
# translucent red sweep when the blocked part is selected (none without), printed (warm white)
# bodies in the export preview.
# Exit 77 (ctest: skipped) without xvfb-run.
set -euo pipefail
: "${MOUNTWISE:?path to the mountwise binary}"
: "${MW_ASSETS_DIR:?path to assets/}"
OUT="${MW_GUI_OUT:-$(mktemp -d)}"
HERE="$(cd "$(dirname "$0")" && pwd)"
if ! command -v xvfb-run >/dev/null 2>&1; then
  echo "SKIP: xvfb-run is not installed (apt-get install xvfb)"
  exit 77
fi
mkdir -p "$OUT"
export LIBGL_ALWAYS_SOFTWARE=1
fails=0
shoot() { # NAME ARGS...
  local name="$1"; shift
  if ! xvfb-run -a -s "-screen 0 1920x1080x24" "$MOUNTWISE" gui "$@" --size 1600x1000 --frames 6 \
      --screenshot "$OUT/$name.png" >"$OUT/$name.log" 2>&1; then
    echo "FAIL $name: mountwise gui exited non-zero"; cat "$OUT/$name.log"; fails=$((fails + 1)); return 1
  fi
  [ -s "$OUT/$name.png" ] || { echo "FAIL $name: no PNG"; fails=$((fails + 1)); return 1; }
}
# The workspace is the middle of the window (panels left and right); stats over it only.
stats() { python3 "$HERE/png_stats.py" "$OUT/$1.png" 0.2 0.02 0.8 0.95; }
check() { # NAME MIN_STDDEV MIN_RED MAX_RED
  local name="$1" sd_min="$2" red_min="$3" red_max="$4" s
  s=$(stats "$name") || { echo "FAIL $name: cannot read PNG"; fails=$((fails + 1)); return; }
  read -r w h sd red _ <<<"$s"
  if python3 -c "import sys; sys.exit(0 if ($w>=1600 and $h>=1000 and $sd>=$sd_min and $red>=$red_min and $red<=$red_max) else 1)"; then
    echo "ok   $name: ${w}x${h} stddev $sd red $red"
  else
    echo "FAIL $name: ${w}x${h} stddev $sd (min $sd_min) red $red (want $red_min..$red_max)"; fails=$((fails + 1))
  fi
}

shoot empty --empty && check empty 8 0 0.004
shoot crusher "$MW_ASSETS_DIR/devices/crusher.json" && check crusher 15 0.002 1
# The window's own example (no file given): the distance meter, a valid design (no red).
shoot default && check default 15 0 0.003
# The eight-part example the shots below move and select parts of (part00..part07).
EX="$MW_ASSETS_DIR/devices/example-n8.device.json"
shoot example "$EX" && check example 15 0 0.003
# part07 pushed into part05: both (and whatever else it hits) turn red.
shoot conflict "$EX" --move "part07:4.8,20,15" && check conflict 15 0.004 1
shoot animation "$EX" --animate 0.5 && check animation 15 0 0.01
# At t = 0.5 fewer parts are in than in the assembled example: the pictures must differ.
if [ -f "$OUT/animation.png" ] && [ -f "$OUT/example.png" ] && cmp -s "$OUT/animation.png" "$OUT/example.png"; then
  echo "FAIL animation: identical to the assembled view"; fails=$((fails + 1))
fi
# want NAME "CROP" EXPR: EXPR over the stats of the crop (w h sd red green yellow print_ tint).
want() {
  local name="$1" crop="$2" expr="$3" s
  [ -f "$OUT/$name.png" ] || return 0 # shoot already failed
  s=$(python3 "$HERE/png_stats.py" "$OUT/$name.png" $crop) || { echo "FAIL $name: cannot read PNG"; fails=$((fails + 1)); return; }
  read -r w h sd red green yellow print tint <<<"$s"
  if python3 -c "w,h,sd,red,green,yellow,print_,tint=$w,$h,$sd,$red,$green,$yellow,$print,$tint; import sys; sys.exit(0 if ($expr) else 1)"; then
    echo "ok   $name: $expr  (sd $sd red $red green $green yellow $yellow print $print tint $tint)"
  else
    echo "FAIL $name: want $expr, got sd $sd red $red green $green yellow $yellow print $print tint $tint"; fails=$((fails + 1))
  fi
}
WS="0.2 0.02 0.8 0.95"
# The insertion map of part05 (part07 goes in before it): its panel at the workspace's lower right
# shows free (green) and part-blocked (red) cells; the sphere adds green around the part.
shoot insertion-map "$EX" --select part05 --insertion-map && {
  want insertion-map "0.55 0.63 0.8 0.85" "green >= 0.02 and red >= 0.005 and sd >= 15"
  want insertion-map "$WS" "green >= 0.005"; }
# A valid device whose LiPo cell has no mount and no screws: it rattles (yellow); the example has
# every part screwed down.
shoot rattle "$HERE/../data/rattle.device.json" && want rattle "$WS" "yellow >= 0.004 and sd >= 15 and red <= 0.003"
want example "$WS" "yellow <= 0.0005"
# The example with part06 moved first in the order: part02's way down runs into it. Selected, part02
# shows the swept volume the checker tested (a translucent red column over the scene, which must
# not swallow it); unselected, only the two red parts.
shoot sweep "$HERE/../data/blocked.device.json" --select part02 &&
  want sweep "$WS" "tint >= 0.03 and tint <= 0.3 and sd >= 15"
shoot sweep-unselected "$HERE/../data/blocked.device.json" &&
  want sweep-unselected "$WS" "red >= 0.01 and tint <= 0.01 and sd >= 15"
want example "$WS" "tint <= 0.01"
# The STL export when CGAL is built: enclosure.stl and lid_0.stl written, the printed bodies shown.
export_usage=$("$MOUNTWISE" export 2>&1 || true) # exit 2 either way; the message tells
if grep -q "needs CGAL" <<<"$export_usage"; then
  echo "SKIP export-preview: this build has no CGAL (MW_BUILD_EXPORT=OFF)"
  skipped=1
else
  rm -rf "$OUT/export-stl"
  shoot export-preview "$EX" --export-preview "$OUT/export-stl" && {
    want export-preview "$WS" "print_ >= 0.03 and sd >= 15 and red <= 0.003"
    for f in enclosure.stl lid_0.stl; do
      if [ -s "$OUT/export-stl/$f" ]; then echo "ok   export-preview: wrote $f"
      else echo "FAIL export-preview: no $f"; fails=$((fails + 1)); fi
    done; }
  want example "$WS" "print_ <= 0.02"
fi
echo "screenshots in $OUT"
if [ "$fails" -ne 0 ]; then echo "$fails screenshot check(s) failed"; exit 1; fi
if [ -n "${skipped:-}" ]; then echo "the other screenshot checks passed"; exit 77; fi
echo "all screenshot checks passed"
