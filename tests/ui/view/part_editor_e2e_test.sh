#!/usr/bin/env bash
# The part editor end to end through the real window (Xvfb + Mesa software GL), driven with
# xdotool like a user (issue 18): New Part, name it, two M3 screws into the board, a second box
# added, moved with its x arrow and made taller with the Resize arrows, Save (the file appears in
# the user library, XDG_DATA_HOME), Close; then the Box enclosure and the new part from "My parts"
# dragged into the workspace, Automatic (A) until the design is valid, saved with Ctrl+Shift+S.
# The saved project must pass `mountwise check` and carry the whole part. verify_e2e_design.sh
# (its own ctest, skipped without ../shared) runs the shared checker on it.
# Screenshots of the editor and of the finished design go to $MW_GUI_OUT/part-editor-e2e/.
# The app reports where its widgets are through MW_GUI_TRACE. Exit 77 without xvfb-run or xdotool.
set -euo pipefail
: "${MOUNTWISE:?path to the mountwise binary}"
for tool in xvfb-run xdotool python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool is not installed"; exit 77; fi
done
OUT="${MW_GUI_OUT:-$(mktemp -d)}/part-editor-e2e"
if [ -z "${MW_E2E_INNER:-}" ]; then
  rm -rf "$OUT"; mkdir -p "$OUT"
  export MW_E2E_INNER=1 LIBGL_ALWAYS_SOFTWARE=1 MW_GUI_OUT="${MW_GUI_OUT:-$(dirname "$OUT")}"
  exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0"
fi

TRACE="$OUT/trace.txt"
export MW_GUI_TRACE="$TRACE"
export XDG_STATE_HOME="$OUT/state" # no autosave of an earlier run offers itself
export XDG_DATA_HOME="$OUT/data"   # the user library of this run: empty
LIB="$XDG_DATA_HOME/mountwise/components"
"$MOUNTWISE" gui --empty --size 1600x1000 --stall-seconds 5 >"$OUT/app.log" 2>&1 &
APP=$!
cleanup() { kill "$APP" 2>/dev/null || true; }
trap cleanup EXIT
# field, has, row, waitfor (and a drag and fail that this script replaces with its own below).
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"
fail() { echo "FAIL: $*"; echo "--- trace"; cat "$TRACE" 2>/dev/null || true; echo "--- app log"; cat "$OUT/app.log"; exit 1; }
part() { awk -v k="$1" '$1 == "part" && $2 == k { $1 = ""; $2 = ""; sub(/^  /, ""); print; exit }' "$TRACE" 2>/dev/null; }
haspart() { [ "$(part "$1")" = "$2" ]; }
widget() { awk -v n="$1" '$1 == "widget" && $2 == n { print $3, $4; exit }' "$TRACE"; }
click() { # X Y: press and release over a few frames (ImGui reads the mouse once a frame)
  xdotool mousemove "$1" "$2"; sleep 0.4
  xdotool mousedown 1; sleep 0.3; xdotool mouseup 1; sleep 0.6
}
clickwidget() {
  local x y
  waitfor "the $1 button" 10 bash -c "awk -v n='$1' '\$1 == \"widget\" && \$2 == n { f = 1 } END { exit !f }' '$TRACE'"
  read -r x y <<<"$(widget "$1")"
  click "$x" "$y"
}
drag() { # X0 Y0 X1 Y1
  xdotool mousemove "$1" "$2"; sleep 0.3
  xdotool mousedown 1; sleep 0.3
  local i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove "$(python3 -c "print(round($1 + ($3 - $1) * $i / 10))")" \
                      "$(python3 -c "print(round($2 + ($4 - $2) * $i / 10))")"
    sleep 0.12
  done
  sleep 0.3; xdotool mouseup 1; sleep 0.6
}
# Drags arrow AXIS of the part editor's widget by PIXELS along itself.
dragarrow() { # AXIS PIXELS
  local ox oy ex ey
  read -r _ _ _ ox oy ex ey <<<"$(grep "^part handle $1 " "$TRACE" | head -1)"
  [ -n "$ex" ] || fail "no arrow $1 in the trace"
  read -r px py qx qy <<<"$(python3 -c "
import math
d = math.hypot($ex - $ox, $ey - $oy); ux, uy = ($ex - $ox) / d, ($ey - $oy) / d
px, py = $ox + 0.7 * ($ex - $ox), $oy + 0.7 * ($ey - $oy)
print(round(px), round(py), round(px + $2 * ux), round(py + $2 * uy))")"
  drag "$px" "$py" "$qx" "$qy"
}
boxfield() { # BOX INDEX (0..5: min x y z, max x y z)
  awk -v b="$1" -v i="$2" '$1 == "part" && $2 == "box" && $3 == b { print $(4 + i); exit }' "$TRACE"
}
shot() { # NAME: the whole screen, when ImageMagick's import is there (pictures to look at, not asserted)
  if command -v import >/dev/null 2>&1; then import -window root "$OUT/$1.png" && echo "     screenshot $OUT/$1.png"; fi
}

waitfor "the window" 60 test -s "$TRACE"
xdotool search --sync --name Mountwise >/dev/null
WS_X=800; WS_Y=470 # the middle of the workspace in a 1600x1000 window

# 1. New Part: the editor opens on a board with box 0 selected.
clickwidget new_part
waitfor "the part editor" 10 haspart open 1
haspart boxes 1 || fail "a new part should have one box"
[ "$(part id)" = "my_part" ] || fail "the new part's id is '$(part id)', not my_part"
echo "ok   New Part opened the editor"

# 2. Its name, typed into the Name field.
clickwidget part_name
xdotool keydown ctrl keydown a; sleep 0.6; xdotool keyup a keyup ctrl; sleep 0.3
xdotool type --delay 40 "E2E bracket"; sleep 0.4
xdotool key Return; sleep 0.6

# 3. Two M3 screws into the board (box 0 is selected: they go into its top, diagonal corners).
clickwidget screw_M3
waitfor "the first screw" 10 haspart fasteners 1
[ "$(part selection)" = "2 0" ] || fail "the new screw should be selected, got '$(part selection)'"
# The screw is selected now, not a box: the second preset goes to box 0 too, its next corner.
clickwidget screw_M3
waitfor "the second screw" 10 haspart fasteners 2
haspart problem none || fail "the screws should load: $(part problem)"
echo "ok   two M3 screws added, the part loads"

# 4. A second box, moved along x with its arrow, then made taller with the Resize arrows.
clickwidget add_box
waitfor "the second box" 10 haspart boxes 2
[ "$(part selection)" = "1 1" ] || fail "the new box should be selected, got '$(part selection)'"
X0=$(boxfield 1 0)
waitfor "the widget on box 2" 10 grep -q "^part handle 0" "$TRACE"
dragarrow 0 60
waitfor "the move" 10 bash -c "[ \"\$(awk '\$1 == \"part\" && \$2 == \"box\" && \$3 == 1 { print \$4; exit }' '$TRACE')\" != '$X0' ]"
X1=$(boxfield 1 0)
python3 -c "import sys; sys.exit(0 if $X1 - $X0 > 2 else 1)" || fail "the x arrow did not move box 2 ($X0 -> $X1)"
echo "ok   box 2 moved along x from $X0 to $X1"
shot part-editor-move
clickwidget mode_resize
sleep 0.5
Z0=$(boxfield 1 5); ZLO=$(boxfield 1 2)
dragarrow 2 50
waitfor "the resize" 10 bash -c "[ \"\$(awk '\$1 == \"part\" && \$2 == \"box\" && \$3 == 1 { print \$9; exit }' '$TRACE')\" != '$Z0' ]"
Z1=$(boxfield 1 5)
python3 -c "import sys; sys.exit(0 if $Z1 - $Z0 > 2 and $(boxfield 1 2) == $ZLO else 1)" ||
  fail "the z arrow in Resize mode did not make box 2 taller ($Z0 -> $Z1, min z $ZLO -> $(boxfield 1 2))"
haspart problem none || fail "the part should still load: $(part problem)"
echo "ok   box 2 resized: max z $Z0 -> $Z1, min z kept"
shot part-editor

# 5. Save: the file appears in the user library; Close.
clickwidget save
waitfor "the saved part" 10 test -s "$LIB/my_part.json"
waitfor "a clean part" 10 haspart dirty 0
python3 - "$LIB/my_part.json" <<'PY' || fail "the saved part is not what was made"
import json, sys
p = json.load(open(sys.argv[1]))
assert p["id"] == "my_part", p["id"]
assert p["name"] == "E2E bracket", p.get("name")
assert len(p["boxes"]) == 2 and len(p["fasteners"]) == 2, (len(p["boxes"]), len(p["fasteners"]))
assert all(abs(f["radius"] - 1.5) < 1e-9 for f in p["fasteners"]), p["fasteners"]
assert p["mount"] is True
print("     saved", sys.argv[1], [b["max"] for b in p["boxes"]])
PY
clickwidget close
waitfor "the design's workspace" 10 haspart open 0
echo "ok   saved into My parts and closed"

# 6. The Box enclosure, then the new part from My parts.
waitfor "the part in My parts" 10 bash -c "awk '\$1 == \"row\" && \$2 == \"my_part\" { f = 1 } END { exit !f }' '$TRACE'"
read -r BX BY <<<"$(row box)"
[ -n "$BX" ] || fail "no Box row in the palette"
drag "$BX" "$BY" "$WS_X" "$WS_Y"
waitfor "the enclosure" 20 has enclosure 1
read -r CX CY <<<"$(row my_part)"
drag "$CX" "$CY" "$WS_X" "$WS_Y"
waitfor "the part in the design" 20 has components 1
echo "ok   my_part dropped into a Box"

# 7. Automatic until valid.
xdotool mousemove "$WS_X" 120; sleep 0.2
xdotool key a
waitfor "the optimizer to start" 20 bash -c "grep -q '^auto running' '$TRACE' || grep -q '^auto idle' '$TRACE'"
waitfor "a valid design" 300 bash -c "grep -q '^auto idle' '$TRACE' && grep -q '^valid 1' '$TRACE'"
echo "ok   automatic design is valid"
sleep 1; shot design

# 8. Save the project, quit.
xdotool key ctrl+shift+s
waitfor "the save dialog" 10 has prompt 1
xdotool keydown ctrl keydown a; sleep 0.6; xdotool keyup a keyup ctrl; sleep 0.3
xdotool type --delay 20 "$OUT/project.design.json"; sleep 0.3
xdotool key Return
waitfor "the saved project" 20 test -s "$OUT/project.design.json"
waitfor "a clean document" 10 has dirty 0
for _ in 1 2 3 4 5; do
  kill -0 "$APP" 2>/dev/null || break
  xdotool key ctrl+q; sleep 1.5
done
waitfor "the app to exit" 20 bash -c "! kill -0 $APP 2>/dev/null"
trap - EXIT
echo "ok   project saved, app closed"

# 9. Valid for the command line; the device carries the whole part, also without the library.
rm -rf "$XDG_DATA_HOME"
"$MOUNTWISE" check "$OUT/project.device.json" "$OUT/project.design.json" || fail "mountwise check rejects the saved project"
python3 - "$OUT/project.device.json" <<'PY' || fail "the device does not carry the part"
import json, sys
d = json.load(open(sys.argv[1]))
(c,) = d["components"]
assert c["id"] == "my_part" and c["name"] == "E2E bracket", (c["id"], c.get("name"))
assert len(c["boxes"]) == 2 and len(c["fasteners"]) == 2
print("     the device holds", c["id"], "with", len(c["boxes"]), "boxes and", len(c["fasteners"]), "screws")
PY
echo "9 passed, 0 failed"
