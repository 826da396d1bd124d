# Shared by the xdotool end-to-end scripts: start the app with a trace, wait on what it reports,
# drag like a user. Source after setting OUT and MOUNTWISE; the caller runs under xvfb-run.
# The app writes MW_GUI_TRACE at every frame it draws (and only then: idle, it draws nothing).

start_app() { # ARGS... (the trace file: $TRACE)
  rm -f "$TRACE"
  MW_GUI_TRACE="$TRACE" "$MOUNTWISE" gui "$@" >"$OUT/app.log" 2>&1 &
  APP=$!
  waitfor "the window" 60 test -s "$TRACE"
  WID=$(xdotool search --sync --name Mountwise | head -1)
}
stop_app() {
  kill "$APP" 2>/dev/null || true
  wait "$APP" 2>/dev/null || true
}
fail() {
  echo "FAIL: $*"
  echo "--- trace"; cat "$TRACE" 2>/dev/null || true
  echo "--- app log"; cat "$OUT/app.log" 2>/dev/null || true
  stop_app; exit 1
}
field() { awk -v k="$1" '$1 == k { $1 = ""; sub(/^ /, ""); print; exit }' "$TRACE" 2>/dev/null; }
has() { [ "$(field "$1")" = "$2" ]; }
waitfor() { # DESCRIPTION SECONDS CONDITION...
  local what="$1" secs="$2"; shift 2
  local end=$((SECONDS + secs))
  until "$@"; do
    kill -0 "$APP" 2>/dev/null || fail "the app exited while waiting for $what"
    [ $SECONDS -lt $end ] || fail "timed out waiting for $what"
    sleep 0.2
  done
}
row() { awk -v id="$1" '$1 == "row" && $2 == id { print $3, $4; exit }' "$TRACE"; }
frame_no() { field frame; }
# The trace is written when a frame is drawn: wait for one drawn after now.
next_frame() {
  local f; f=$(frame_no)
  waitfor "a new frame" 30 bash -c "[ \"\$(awk '\$1 == \"frame\" { print \$2; exit }' '$TRACE')\" != '$f' ]"
}
# Nudge the pointer so the app draws a frame (and so writes the trace) with the latest state.
poke() { xdotool mousemove_relative 1 0; sleep 0.2; xdotool mousemove_relative -- -1 0; sleep 0.3; }
drag() { # X0 Y0 X1 Y1 [MODIFIER]
  xdotool mousemove "$1" "$2"; sleep 0.3
  [ -n "${5:-}" ] && xdotool keydown "$5"
  xdotool mousedown 1; sleep 0.4
  local i
  for i in 1 2 3 4 5 6 7 8 9 10; do
    xdotool mousemove "$(python3 -c "print(round($1 + ($3 - $1) * $i / 10))")" \
                      "$(python3 -c "print(round($2 + ($4 - $2) * $i / 10))")"
    sleep 0.15
  done
  sleep 0.4; xdotool mouseup 1; sleep 0.3
  [ -n "${5:-}" ] && xdotool keyup "$5"
  sleep 0.5
}
# Screen pixel of a floor point (world X Y) from the four floor corners in the trace: the floor is
# a plane, so corners -> pixels is a homography.
floor_px() { # X Y
  python3 - "$TRACE" "$1" "$2" <<'PY'
import sys
trace, x, y = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
src, dst = [], []
for line in open(trace):
    f = line.split()
    if f and f[0] == "floor":
        src.append((float(f[2]), float(f[3]))); dst.append((float(f[4]), float(f[5])))
# h33 = 1: eight equations in eight unknowns, Gaussian elimination with pivoting.
A, b = [], []
for (u, v), (X, Y) in zip(src, dst):
    A.append([u, v, 1, 0, 0, 0, -X * u, -X * v]); b.append(X)
    A.append([0, 0, 0, u, v, 1, -Y * u, -Y * v]); b.append(Y)
n = 8
M = [A[i] + [b[i]] for i in range(n)]
for c in range(n):
    p = max(range(c, n), key=lambda r: abs(M[r][c])); M[c], M[p] = M[p], M[c]
    for r in range(n):
        if r != c:
            k = M[r][c] / M[c][c]
            M[r] = [M[r][j] - k * M[c][j] for j in range(n + 1)]
h = [M[i][n] / M[i][i] for i in range(n)] + [1.0]
w = h[6] * x + h[7] * y + h[8]
print(round((h[0] * x + h[1] * y + h[2]) / w), round((h[3] * x + h[4] * y + h[5]) / w))
PY
}
