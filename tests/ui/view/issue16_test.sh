#!/usr/bin/env bash
# Issue 16 through the real window (Xvfb + Mesa software GL, xdotool), replaying a new user's
# steps and asserting on what the app reports (MW_GUI_TRACE: positions, files, state):
#   1  typing "bat" in the parts filter starts nothing (the A is text, not Automatic)
#   2  12 BackSpace presses of 120 ms each all reach the filter
#   3  a battery dropped on the free floor at the back lands there, in the isometric view
#   4  Save As "robot" writes robot.design.json + robot.device.json, which open together
#   5  E and W switch the selected part's widget at once
#  11  idle, the window draws no frames (and uses next to no CPU)
#  13  1 / Ctrl+1 / 3 / Ctrl+3 / 7 / Ctrl+7 views, 5 orthographic
#  14  M, two clicks: the distance
#  16  Ctrl+A, Ctrl+C, Ctrl+V, Ctrl+Z, Ctrl+D, Delete
#   9  the Open dialog is a file browser; the unsaved-changes prompt comes up, Escape cancels it
#  10  `mountwise --no-recover` starts the app
#  K   (issue 12) a keep-out box dragged from the palette cuts a notch; Ctrl+Z / Ctrl+Shift+Z; saved
#  A   (issue 11) a port's access checkbox in the inspector turns it off; Ctrl+Z turns it on
#  G   (issue 12) the keep-out clicked in the workspace gets the gizmo: its x arrow dragged moves it,
#      its -x face handle resizes it (the +x face stays); Ctrl+S saves each in robot.device.json,
#      Ctrl+Z puts it back (saved again)
# Screenshots of the measurement, the file browser and the unsaved prompt go to $OUT (the user
# guide's pictures are taken from them).
# Exit 77 (ctest: skipped) without xvfb-run or xdotool.
set -euo pipefail
: "${MOUNTWISE:?path to the mountwise binary}"
for tool in xvfb-run xdotool python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool is not installed"; exit 77; fi
done
HERE="$(cd "$(dirname "$0")" && pwd)"
OUT="${MW_GUI_OUT:-$(mktemp -d)}/issue16"
if [ -z "${MW_E2E_INNER:-}" ]; then
  rm -rf "$OUT"; mkdir -p "$OUT"
  export MW_E2E_INNER=1 LIBGL_ALWAYS_SOFTWARE=1 MW_GUI_OUT="${MW_GUI_OUT:-$(dirname "$OUT")}"
  exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0"
fi
TRACE="$OUT/trace.txt"
export XDG_STATE_HOME="$OUT/state" # no autosave or recent file of an earlier run
# shellcheck source=e2e_lib.sh
. "$HERE/e2e_lib.sh"
trap stop_app EXIT
passed=0
ok() { echo "ok   $*"; passed=$((passed + 1)); }
shot() { import -window "${WID:-root}" "$OUT/$1.png" 2>/dev/null || echo "note: no screenshot $1 (ImageMagick import)"; }
# A part's pixel, whole (xdotool ignores a mousemove with decimals).
partpx() { awk -v c="$1" '$1 == "partpx" && $2 == c { printf "%.0f %.0f\n", $3, $4; exit }' "$TRACE"; }
parts() { awk '$1 == "part" && $2 ~ /^[0-9]+$/ { print $2, $3, $4, $5, $6 }' "$TRACE"; } # the design's parts (not the part editor's lines)

# ---- 1, 2: the parts filter (the example has parts, so A would start Automatic) --------------
start_app --size 1600x1000 --no-recover
waitfor "the filter field" 20 grep -q '^filterpos' "$TRACE"
read -r FX FY <<<"$(field filterpos)"
BEFORE=$(parts)
xdotool mousemove "$FX" "$FY"; sleep 0.3; xdotool click 1
xdotool type --delay 40 "bat"
waitfor "the filter text" 20 has filter bat
sleep 1; poke
has auto idle || fail "typing 'bat' in the filter started Automatic ($(field auto))"
[ "$(parts)" = "$BEFORE" ] || fail "typing in the filter moved parts"
[ "$(field undo)" = 0 ] || fail "typing in the filter made an edit (undo $(field undo))"
ok "1: typing 'bat' in the filter: filter 'bat', Automatic idle, no part moved"
xdotool type --delay 40 "teryholde"
waitfor "12 characters" 20 has filter batteryholde
for _ in $(seq 12); do xdotool keydown BackSpace; sleep 0.12; xdotool keyup BackSpace; sleep 0.05; done
waitfor "an empty filter" 30 bash -c "awk '\$1 == \"filter\" && NF == 1 { f = 1 } END { exit !f }' '$TRACE'"
ok "2: 12 BackSpace presses of 120 ms: all 12 registered (filter empty)"
xdotool key Escape; sleep 0.5

# ---- 11: idle, nothing is drawn -------------------------------------------------------------
xdotool mousemove 800 500; sleep 2
F0=$(frame_no); T0=$(awk '{ print $14 + $15 }' "/proc/$APP/stat")
sleep 5
F1=$(frame_no); T1=$(awk '{ print $14 + $15 }' "/proc/$APP/stat")
CPU=$(python3 -c "print('%.1f' % (100.0 * ($T1 - $T0) / $(getconf CLK_TCK) / 5.0))")
[ $((F1 - F0)) -le 1 ] || fail "idle for 5 s the window drew $((F1 - F0)) frames"
ok "11: idle 5 s: $((F1 - F0)) frames drawn, ${CPU}% CPU"

# ---- 5: the tool keys change the selected part's widget -------------------------------------
read -r PX PY <<<"$(partpx 3)"
xdotool mousemove "$PX" "$PY"; sleep 0.3; xdotool click 1
waitfor "a selection" 20 bash -c "grep -q '^selected 3 ' '$TRACE'"
waitfor "the move arrows" 10 has gizmo "1 0"
xdotool key e
waitfor "the rotate rings" 10 has gizmo "1 1"
xdotool key w
waitfor "the move arrows again" 10 has gizmo "1 0"
ok "5: E and W switch the selected part's widget (rings, arrows)"

# ---- 16: the Edit menu's keys ------------------------------------------------------------------
# The embedded example's part count (the distance meter has 7; the test does not depend on it).
N=$(field components)
[ "$N" -ge 2 ] 2>/dev/null || fail "the example should have parts, the trace says '$N'"
xdotool key ctrl+a
waitfor "everything selected" 10 has selection "$N"
xdotool key ctrl+c
waitfor "$N copied" 10 has clipboard "$N"
xdotool key ctrl+v
waitfor "$N pasted" 30 has components $((2 * N))
xdotool key ctrl+z
waitfor "the paste undone" 30 has components "$N"
xdotool mousemove "$PX" "$PY"; sleep 0.3; xdotool click 1
waitfor "one selected" 10 has selection 1
xdotool key ctrl+d
waitfor "a duplicate" 30 has components $((N + 1))
xdotool key Delete
waitfor "the duplicate deleted" 30 has components "$N"
ok "16: Ctrl+A $N selected, Ctrl+C, Ctrl+V $((2 * N)) parts, Ctrl+Z $N, Ctrl+D $((N + 1)), Delete $N"

# ---- 13: the views --------------------------------------------------------------------------
view() { # KEY FORWARD
  xdotool key "$1"
  waitfor "view $1" 10 bash -c "awk -v w='$2' '\$1 == \"camera\" { split(w, f, \" \"); if ((\$3 - f[1])^2 + (\$4 - f[2])^2 + (\$5 - f[3])^2 < 0.01) ok = 1 } END { exit !ok }' '$TRACE'"
}
view 1 "0 1 0"; view ctrl+1 "0 -1 0"; view 3 "-1 0 0"; view ctrl+3 "1 0 0"; view 7 "0 0 -1"; view ctrl+7 "0 0 1"
xdotool key 5
waitfor "orthographic" 10 bash -c "grep -q '^camera 1 ' '$TRACE'"
xdotool key 5
waitfor "perspective" 10 bash -c "grep -q '^camera 0 ' '$TRACE'"
ok "13: front, back, right, left, top, bottom views; 5 toggles orthographic"

# ---- 14: measure between two parts ---------------------------------------------------------
xdotool key 0; sleep 1; poke
read -r AX AY <<<"$(partpx 1)"
read -r BX BY <<<"$(partpx 6)"
xdotool key m
waitfor "the measure tool" 10 has tool 3
xdotool mousemove "$AX" "$AY"; sleep 0.3; xdotool click 1; sleep 0.8
xdotool mousemove "$BX" "$BY"; sleep 0.3; xdotool click 1
waitfor "a measurement" 20 bash -c "awk '\$1 == \"measure\" && \$2 == 2 && \$3 > 1 { f = 1 } END { exit !f }' '$TRACE'"
D=$(awk '$1 == "measure" { print $3; exit }' "$TRACE")
grep -q "^status Distance: " "$TRACE" || fail "no distance in the status line"
sleep 0.5; poke; shot measure
ok "14: M and two clicks: ${D} mm between parts 1 and 6"
xdotool key q; sleep 0.5
stop_app

# ---- 3: drop on the free floor at the back -------------------------------------------------
start_app --empty --size 1600x1000 --no-recover
waitfor "the palette" 20 bash -c "grep -q '^row box ' '$TRACE'"
read -r BX BY <<<"$(row box)"
drag "$BX" "$BY" 800 470
waitfor "the box" 30 has enclosure 1
poke
# K: the keep-out box onto the right front of the floor: a notch through the right wall.
read -r KX KY <<<"$(row keepout_box)"
[ -n "$KX" ] || fail "no keepout_box row in the palette"
read -r DX DY <<<"$(floor_px 50 -30)"
drag "$KX" "$KY" "$DX" "$DY"
waitfor "the keep-out" 30 has keepouts 1
grep -q "^status Added Keep-out box: keep-out 0 cut out" "$TRACE" || fail "no keep-out message ($(field status))"
xdotool key ctrl+z
waitfor "the keep-out undone" 20 has keepouts 0
xdotool key ctrl+shift+z
waitfor "the keep-out redone" 20 has keepouts 1
sleep 0.5; poke; shot keepout
ok "K: a keep-out box dragged from the palette: 1 keep-out; Ctrl+Z 0, Ctrl+Shift+Z 1"
# A part at the front first (y -25), then the battery onto the free floor at the back (y +25).
read -r HX HY <<<"$(row arduino_nano)"
[ -n "$HX" ] || fail "no arduino_nano row in the palette"
read -r DX DY <<<"$(floor_px 0 -25)"
drag "$HX" "$HY" "$DX" "$DY"
waitfor "the first part" 30 has components 1
poke
# The holders are below the fold of the palette: filter it first, as a user would.
read -r FX FY <<<"$(field filterpos)"
xdotool mousemove "$FX" "$FY"; sleep 0.3; xdotool click 1; sleep 0.3
xdotool type --delay 40 "battery holder"
# The rows move while the filter is still being typed (the holders show from "bat" on): read the
# row only from a frame drawn after the whole filter took effect (a slow frame rate, e.g. under
# ASan, otherwise drags from where the row was a few letters earlier).
waitfor "the whole filter" 20 has filter "battery holder"
poke
waitfor "the holder in the palette" 20 bash -c "grep -q '^row holder_2xaa ' '$TRACE'"
read -r AX2 AY2 <<<"$(row holder_2xaa)"
read -r DX DY <<<"$(floor_px 0 25)"
drag "$AX2" "$AY2" "$DX" "$DY"
waitfor "the battery" 30 has components 2
waitfor "its check" 30 has pending 0
poke
read -r _ _ _ X2 Y2 _ RED <<<"$(grep '^part 1 ' "$TRACE")"
python3 -c "import sys; sys.exit(0 if $Y2 > 5 else 1)" || fail "the battery dropped at the back (y 25) landed at y $Y2"
[ "$RED" = 0 ] || fail "the battery dropped on free floor is in conflict"
ok "3: dropped at the back floor (0, 25): landed at ($X2, $Y2), not red"

# ---- A: a port's access off in the inspector (the Nano, part 0, has its USB port's) ----------
read -r PX PY <<<"$(partpx 0)"
xdotool mousemove "$PX" "$PY"; sleep 0.3; xdotool click 1
waitfor "the Nano selected" 20 bash -c "grep -q '^selected 0 ' '$TRACE'"
waitfor "its port's access checkbox" 20 bash -c "grep -q '^widget access_' '$TRACE'"
PORTS=$(field accessports)
read -r _ _ CX CY <<<"$(grep -m1 '^widget access_' "$TRACE")"
xdotool mousemove "$CX" "$CY"; sleep 0.3; xdotool click 1
waitfor "the access off" 20 has accessports $((PORTS - 1))
xdotool key ctrl+z
waitfor "the access back" 20 has accessports "$PORTS"
ok "A: the Nano's port access checkbox: $PORTS -> $((PORTS - 1)) ports with access; Ctrl+Z $PORTS"

# ---- 4: Save As 'robot' ---------------------------------------------------------------------
xdotool key ctrl+shift+s
waitfor "the save dialog" 20 has prompt 1
xdotool keydown ctrl keydown a; sleep 0.6; xdotool keyup a keyup ctrl; sleep 0.3
xdotool type --delay 30 "$OUT/robot"; sleep 0.3
xdotool key Return
waitfor "the saved project" 30 test -s "$OUT/robot.design.json"
waitfor "a clean document" 20 has dirty 0
[ -s "$OUT/robot.device.json" ] || fail "no robot.device.json next to robot.design.json"
grep -q '"keepouts"' "$OUT/robot.device.json" || fail "robot.device.json lost the keep-out"
[ ! -e "$OUT/robot" ] || fail "Save As 'robot' wrote a file named 'robot'"
"$MOUNTWISE" check "$OUT/robot.device.json" "$OUT/robot.design.json" >/dev/null || [ $? = 1 ] || fail "check cannot read the pair"
SAVED=$(parts)
# Open robot.device.json again (Ctrl+O): the same two parts where they were.
xdotool key ctrl+o
waitfor "the open dialog" 20 has prompt 1
xdotool keydown ctrl keydown a; sleep 0.6; xdotool keyup a keyup ctrl; sleep 0.3
xdotool type --delay 30 "$OUT/robot.device.json"; sleep 0.5; poke
grep -q "^promptfolder $OUT\$" "$TRACE" || fail "the Open dialog does not start in the project's folder ($(field promptfolder))"
shot file-browser
xdotool key Return
waitfor "the reopened project" 30 bash -c "grep -q '^status Opened $OUT/robot.device.json' '$TRACE'"
poke
[ "$(parts)" = "$SAVED" ] || fail "robot.device.json reopened with other positions: $(parts) vs $SAVED"
ok "4: Save As 'robot' wrote robot.design.json + robot.device.json; reopened with the same layout"

# ---- G: the keep-out's gizmo, with the real mouse --------------------------------------------
# Keep-out 0's bounds (lo x y z, hi x y z): from the trace, or from a saved device file.
kbox() { awk '$1 == "keepout" && $2 == 0 { print $3, $4, $5, $6, $7, $8; exit }' "$TRACE"; }
kbox_file() {
  python3 -c "import json, sys; h = json.load(open(sys.argv[1]))['enclosure']['keepouts'][0]['hull']
print(*['%.3f' % f(p[i] for p in h) for f in (min, max) for i in range(3)])" "$1"
}
# BOX_A BOX_B TEST: python on the two boxes (a, b lists of 6), e.g. 'abs(a[0] - b[0]) < 1e-3'.
kcmp() { python3 -c "import sys; a = [float(v) for v in sys.argv[1].split()]; b = [float(v) for v in sys.argv[2].split()]; sys.exit(0 if ($3) else 1)" "$1" "$2"; }
same() { kcmp "$1" "$2" 'all(abs(x - y) < 2e-3 for x, y in zip(a, b))'; }
kbox_is() { same "$(kbox)" "$1"; }                                # (waitfor re-runs it)
saved_is() { same "$(kbox_file "$OUT/robot.device.json")" "$1"; }
saved_as() { # BOX: Ctrl+S writes it into robot.device.json
  xdotool key ctrl+s
  waitfor "the save" 20 has dirty 0
  waitfor "keep-out $1 in robot.device.json" 20 saved_is "$1"
}
K0=$(kbox)
[ -n "$K0" ] || fail "no keep-out in the trace"
read -r KX KY <<<"$(awk '$1 == "keepoutpx" && $2 == 0 { print $3, $4; exit }' "$TRACE")"
xdotool mousemove "$KX" "$KY"; sleep 0.3; xdotool click 1
waitfor "the keep-out selected" 20 has keepoutsel 0
waitfor "its gizmo" 20 bash -c "grep -q '^facehandle 5 ' '$TRACE'"
sleep 0.5; poke; shot keepout-gizmo
# A point on the x arrow clear of the face handles, and 35% of the arrow's length towards -x.
read -r AX AY BX BY <<<"$(python3 - "$TRACE" <<'PY'
import sys
h, faces = None, []
for line in open(sys.argv[1]):
    f = line.split()
    if f[:2] == ["handle", "0"]: h = [float(v) for v in f[2:6]]
    if f and f[0] == "facehandle": faces.append((float(f[2]), float(f[3])))
ox, oy, ex, ey = h
for t in (0.75, 0.85, 0.65, 0.95, 0.55):
    x, y = ox + t * (ex - ox), oy + t * (ey - oy)
    if all(max(abs(x - u), abs(y - v)) > 14 for u, v in faces): break
print(round(x), round(y), round(x - 0.35 * (ex - ox)), round(y - 0.35 * (ey - oy)))
PY
)"
drag "$AX" "$AY" "$BX" "$BY"
waitfor "the keep-out moved" 30 bash -c "grep -q '^status Moved keep-out 0 to' '$TRACE'"
waitfor "its check" 30 has pending 0
K1=$(kbox)
kcmp "$K0" "$K1" 'b[0] < a[0] - 2 and abs((b[3] - b[0]) - (a[3] - a[0])) < 1e-3 and a[1:3] == b[1:3] and a[4:] == b[4:]' ||
  fail "the x arrow did not move the keep-out along -x only: $K0 -> $K1"
[ "$(field undo)" -ge 1 ] || fail "no undo step for the drag"
saved_as "$K1"
xdotool key ctrl+z
waitfor "the move undone" 20 kbox_is "$K0"
saved_as "$K0"
# The -x face handle 40 px further along -x: the keep-out grows inwards, its +x face stays.
read -r FX FY BX BY <<<"$(python3 - "$TRACE" <<'PY'
import sys
h, face = None, None
for line in open(sys.argv[1]):
    f = line.split()
    if f[:2] == ["handle", "0"]: h = [float(v) for v in f[2:6]]
    if f[:2] == ["facehandle", "0"]: face = (float(f[2]), float(f[3]))
ox, oy, ex, ey = h
n = ((ex - ox) ** 2 + (ey - oy) ** 2) ** 0.5
print(round(face[0]), round(face[1]), round(face[0] - 40 * (ex - ox) / n), round(face[1] - 40 * (ey - oy) / n))
PY
)"
drag "$FX" "$FY" "$BX" "$BY"
waitfor "the keep-out resized" 30 bash -c "grep -q '^status Resized keep-out 0 to' '$TRACE'"
waitfor "its check" 30 has pending 0
K2=$(kbox)
kcmp "$K0" "$K2" 'b[0] < a[0] - 2 and abs(b[3] - a[3]) < 1e-3 and a[1:3] == b[1:3] and a[4:] == b[4:]' ||
  fail "the -x face handle did not move only the -x face: $K0 -> $K2"
saved_as "$K2"
xdotool key ctrl+z
waitfor "the resize undone" 20 kbox_is "$K0"
saved_as "$K0"
ok "G: keep-out 0 clicked, x arrow dragged: x ${K0%% *} -> ${K1%% *}, saved; -x face dragged: -> ${K2%% *} (+x face kept), saved; Ctrl+Z restores each (saved)"

# ---- 9: the unsaved-changes prompt ------------------------------------------------------------
xdotool key ctrl+a; sleep 0.3; xdotool key Delete
waitfor "an edit" 20 has dirty 1
xdotool key ctrl+n
waitfor "the unsaved-changes prompt" 20 has confirm 1
sleep 0.5; poke; shot unsaved-changes
xdotool key Escape
waitfor "the prompt cancelled" 20 has confirm 0
has dirty 1 || fail "Cancel in the unsaved prompt lost the edit"
has enclosure 1 || fail "Cancel in the unsaved prompt closed the design"
ok "9: Open starts in the project's folder; Ctrl+N on unsaved changes asks (Save/Discard/Cancel), Escape cancels"
stop_app

# ---- 10: `mountwise --no-recover` is the app, not an unknown command --------------------------
"$MOUNTWISE" --no-recover --screenshot "$OUT/norecover.png" --frames 2 --size 800x600 >"$OUT/norecover.log" 2>&1 ||
  fail "mountwise --no-recover: $(cat "$OUT/norecover.log")"
[ -s "$OUT/norecover.png" ] || fail "mountwise --no-recover wrote no screenshot"
ok "10: mountwise --no-recover starts the app"

trap - EXIT
echo "$passed passed, 0 failed"
