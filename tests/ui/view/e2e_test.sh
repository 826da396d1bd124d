#!/usr/bin/env bash
# End to end through the real window (Xvfb + Mesa software GL), driven with xdotool like a user:
# drag the Box enclosure from the palette into the empty workspace, drag a component in, drag its
# x arrow, press Automatic (A) and wait for a valid design, play the animation (N), save with
# Ctrl+Shift+S, quit with Ctrl+Q. Then the saved project must pass `mountwise check`.
# The app reports where its palette rows and gizmo handles are through MW_GUI_TRACE.
# Exit 77 (ctest: skipped) without xvfb-run or xdotool.
set -euo pipefail
: "${MOUNTWISE:?path to the mountwise binary}"
for tool in xvfb-run xdotool python3; do
  if ! command -v "$tool" >/dev/null 2>&1; then echo "SKIP: $tool is not installed"; exit 77; fi
done
OUT="${MW_GUI_OUT:-$(mktemp -d)}/e2e"
rm -rf "$OUT"; mkdir -p "$OUT"
if [ -z "${MW_E2E_INNER:-}" ]; then
  export MW_E2E_INNER=1 LIBGL_ALWAYS_SOFTWARE=1 MW_GUI_OUT="${MW_GUI_OUT:-$(dirname "$OUT")}"
  exec xvfb-run -a -s "-screen 0 1920x1080x24" bash "$0"
fi

TRACE="$OUT/trace.txt"
export MW_GUI_TRACE="$TRACE"
# A fresh state directory: no untitled autosave of an earlier run may offer itself for recovery.
export XDG_STATE_HOME="$OUT/state"
"$MOUNTWISE" gui --empty --size 1600x1000 --stall-seconds 5 >"$OUT/app.log" 2>&1 &
APP=$!
cleanup() { kill "$APP" 2>/dev/null || true; }
trap cleanup EXIT
# field, has, row, waitfor (and a drag and fail that this script replaces with its own below).
# shellcheck source=e2e_lib.sh
. "$(dirname "$0")/e2e_lib.sh"
fail() { echo "FAIL: $*"; [ -n "${MW_E2E_GDB:-}" ] && gdb -p "$APP" -batch -ex "thread apply all bt 8" 2>/dev/null | grep -E "^#|^Thread" | head -60; echo "--- trace"; cat "$TRACE" 2>/dev/null || true; echo "--- app log"; cat "$OUT/app.log"; exit 1; }
# A drag with intermediate moves, so ImGui sees it over several frames.
drag() { # X0 Y0 X1 Y1
  xdotool mousemove "$1" "$2"; sleep 0.3
  xdotool mousedown 1; sleep 0.3
  local i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove "$(python3 -c "print(round($1 + ($3 - $1) * $i / 10))")" \
                      "$(python3 -c "print(round($2 + ($4 - $2) * $i / 10))")"
    sleep 0.12
  done
  sleep 0.3; xdotool mouseup 1; sleep 0.5
}

waitfor "the window" 60 test -s "$TRACE"
WID=$(xdotool search --sync --name Mountwise | head -1)
echo "window $WID"
WS_X=800; WS_Y=470 # the middle of the workspace in a 1600x1000 window

# 1. The enclosure from the palette.
read -r BX BY <<<"$(row box)"
[ -n "$BX" ] || fail "no Box row in the palette"
drag "$BX" "$BY" "$WS_X" "$WS_Y"
waitfor "the enclosure" 20 has enclosure 1
echo "ok   enclosure dropped"

# 2. A component: the first library component the palette shows (not an enclosure, not the keep-out box).
COMP=$(awk '$1 == "row" && $2 != "box" && $2 != "trapezoid" && $2 != "hexagonal_prism" && $2 != "owl" && $2 != "keepout_box" { print $2 }' "$TRACE" |
       grep -v -E '^(box_|hex_|owl_|trapezoid_)' | head -1)
[ -n "$COMP" ] || fail "no component in the palette"
read -r CX CY <<<"$(row "$COMP")"
drag "$CX" "$CY" "$WS_X" "$WS_Y"
waitfor "the component" 20 has components 1
echo "ok   component $COMP dropped"

# 3. Drag its x arrow (the gizmo is on the new part, which is selected).
waitfor "the gizmo" 10 grep -q "^handle 0" "$TRACE"
read -r _ _ OX OY EX EY <<<"$(grep '^handle 0' "$TRACE")"
X0=$(field selected | awk '{ print $2 }')
PX=$(python3 -c "print(round($OX + 0.7 * ($EX - $OX)))"); PY=$(python3 -c "print(round($OY + 0.7 * ($EY - $OY)))")
QX=$(python3 -c "import math; d = math.hypot($EX - $OX, $EY - $OY); print(round($PX + 40 * ($EX - $OX) / d))")
QY=$(python3 -c "import math; d = math.hypot($EX - $OX, $EY - $OY); print(round($PY + 40 * ($EY - $OY) / d))")
drag "$PX" "$PY" "$QX" "$QY"
waitfor "the check after the drag" 20 has pending 0
X1=$(field selected | awk '{ print $2 }')
python3 -c "import sys; sys.exit(0 if abs($X1 - $X0) > 2 else 1)" || fail "the x handle did not move the part ($X0 -> $X1)"
echo "ok   handle drag moved x from $X0 to $X1"

# 4. Automatic: wait for a valid design.
xdotool mousemove "$WS_X" 120; sleep 0.2
xdotool key a
waitfor "the optimizer to start" 20 bash -c "grep -q '^auto running' '$TRACE' || grep -q '^auto idle' '$TRACE'"
waitfor "a valid design" 300 bash -c "grep -q '^auto idle' '$TRACE' && grep -q '^valid 1' '$TRACE'"
echo "ok   automatic design is valid"

# 5. The animation plays.
xdotool key n
waitfor "the animation" 10 bash -c "awk '\$1 == \"anim\" && \$2 == 1 && \$4 > 0.2 { f = 1 } END { exit !f }' '$TRACE'"
echo "ok   animation playing"
xdotool key n; sleep 0.5

# 6. Save through the dialog, then quit.
xdotool key ctrl+shift+s
waitfor "the save dialog" 10 has prompt 1
# Held over a few frames: the dialog's text field reads keys per frame (llvmpipe frames are slow).
xdotool keydown ctrl keydown a; sleep 0.6; xdotool keyup a keyup ctrl; sleep 0.3
xdotool type --delay 20 "$OUT/project.design.json"; sleep 0.3
xdotool key Return
waitfor "the saved file" 20 test -s "$OUT/project.design.json"
waitfor "a clean document" 10 has dirty 0
for _ in 1 2 3 4 5; do # the first may land while the dialog still has the keyboard
  kill -0 "$APP" 2>/dev/null || break
  xdotool key ctrl+q; sleep 1.5
done
waitfor "the app to exit" 20 bash -c "! kill -0 $APP 2>/dev/null"
trap - EXIT
echo "ok   saved and quit"

# 7. The saved project is valid for the command line too, with the part in it.
"$MOUNTWISE" check "$OUT/project.device.json" "$OUT/project.design.json" || fail "mountwise check rejects the saved project"
python3 - "$OUT/project.device.json" "$OUT/project.design.json" "$COMP" <<'PY' || fail "the saved files do not hold the part"
import json, sys
dev, des, comp = json.load(open(sys.argv[1])), json.load(open(sys.argv[2])), sys.argv[3]
ids = [c["id"] for c in dev["components"]]
assert len(ids) == 1, ids
assert [p["id"] for p in des["placements"]] == ids, des["placements"]
print("saved", ids)
PY
echo "6 passed, 0 failed"
