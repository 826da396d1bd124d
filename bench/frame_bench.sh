#!/usr/bin/env bash
# Frame time of the desktop app under Xvfb with Mesa's software GL (llvmpipe), in two parts:
#
# 1. The drawing itself (issue 16, item 12; target: median <= 40 ms): the clumsy robot
#    (assets/devices/clumsy.json) at 1400x860, every frame drawing the whole 3-D view as when
#    orbiting (`mountwise gui DEVICE --bench-frames N`: input, panels, the 3-D view, ImGui, swap,
#    glFinish). Prints each run, the median run, its process CPU time per frame (llvmpipe's
#    threads included: less sensitive to other load than wall time), the GL time per drawing phase
#    (a run with --bench-phases), and the load average before and after: the machine is shared,
#    so quote medians with the load they were measured under.
# 2. The optimizer at work (--auto) against idle, with 30 components: the UI thread only takes
#    the optimizer's lock-free snapshot once a frame, so it must never wait for it. ("poll": the
#    hand-over itself; "logic": everything before the GL draw.) With --auto the optimizer is
#    started again whenever it finishes, so it works during every measured frame.
#
#   bench/frame_bench.sh [--build DIR] [--frames N] [--repeat R] [--size WxH] [--threads K]
#                        [--device FILE] [--part 1|2]
#
#   --build    the build folder holding app/mountwise (default: the first build*/ that has one)
#   --frames   measured frames per run (part 1: 60, part 2: 300), after 30 warm-up frames
#   --repeat   runs per mode (part 1: 5; part 2: 3, interleaved idle/running); the median is reported
#   --size     window size (part 1: 1400x860, part 2: 1600x1000)
#   --device   part 1's device (default assets/devices/clumsy.json)
#   --threads  optimizer chain threads (default: the app's own, min(2, cores))
#   --part     run only part 1 or part 2 (part 2 needs ../shared/tools/gen_device.py)
#
# The part 2 device: python3 ../shared/tools/gen_device.py random --n 30 --fill 0.2 --seed 1, opened
# with the design `mountwise design` finds for it (so idle shows a full, valid layout).
# Exit 2 when it cannot run (no xvfb-run, no mountwise).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
build="" frames="" repeat="" size="" threads="" device="$ROOT/assets/devices/clumsy.json" part=""
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift ;;
    --frames) frames="$2"; shift ;;
    --repeat) repeat="$2"; shift ;;
    --size) size="$2"; shift ;;
    --threads) threads="$2"; shift ;;
    --device) device="$2"; shift ;;
    --part) part="$2"; shift ;;
    -h|--help) sed -n '2,29p' "$0"; exit 0 ;;
    *) echo "frame_bench: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$build" ]; then
  for d in "$ROOT"/build* "$ROOT"/../build*; do
    if [ -x "$d/app/mountwise" ]; then build="$d"; break; fi
  done
fi
MW="$build/app/mountwise"
[ -x "$MW" ] || { echo "frame_bench: no app/mountwise (use --build DIR)" >&2; exit 2; }
command -v xvfb-run >/dev/null 2>&1 || { echo "frame_bench: xvfb-run is not installed (apt-get install xvfb)" >&2; exit 2; }
PY=python3
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
export LIBGL_ALWAYS_SOFTWARE=1
field() { sed -n "s/.* $1=\([^ ]*\).*/\1/p"; }

# ---- Part 1: the drawing of the clumsy robot ---------------------------------------------------
if [ -z "$part" ] || [ "$part" = 1 ]; then
  f1=${frames:-60} r1=${repeat:-5} s1=${size:-1400x860}
  [ -f "$device" ] || { echo "frame_bench: no device $device" >&2; exit 2; }
  echo "part 1: $(basename "$device") at $s1, $r1 runs of $f1 frames; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
  one() { # EXTRA...
    xvfb-run -a -s "-screen 0 1920x1080x24" "$MW" gui "$device" --size "$s1" --frames 30 --bench-frames "$f1" \
      --no-recover "$@" 2>"$TMP/err.log" | grep '^frame_' || { cat "$TMP/err.log" >&2; return 1; }
  }
  meds=() cpus=()
  for r in $(seq 1 "$r1"); do
    l=$(one | grep '^frame_bench'); echo "  $l"
    meds+=("$(field median_ms <<<"$l")"); cpus+=("$(field cpu_median_ms <<<"$l")")
  done
  echo "  phases (a run with --bench-phases: glFinish after each phase, so their sum exceeds a frame):"
  one --bench-phases | grep '^frame_phases' | sed 's/^/  /'
  "$PY" - "${meds[@]}" -- "${cpus[@]}" <<'EOF'
import statistics, sys
a = sys.argv[1:]; cut = a.index('--')
m, c = [float(x) for x in a[:cut]], [float(x) for x in a[cut + 1:]]
med = statistics.median(m)
print(f"part 1: median frame {med:.2f} ms (runs {min(m):.1f}..{max(m):.1f}), CPU per frame {statistics.median(c):.2f} ms; target <= 40 ms: {'met' if med <= 40 else 'NOT met'}")
EOF
  echo "part 1: load after: $(cut -d' ' -f1-3 /proc/loadavg)"
fi
[ "$part" = 1 ] && exit 0

# ---- Part 2: optimizer running against idle ----------------------------------------------------
frames=${frames:-300} repeat=${repeat:-3} size=${size:-1600x1000}
GEN="$ROOT/../shared/tools/gen_device.py"
[ -f "$GEN" ] || { echo "frame_bench: $GEN not found (part 2 needs ../shared)" >&2; exit 2; }
DEV="$TMP/bench30.device.json"
"$PY" "$GEN" random --n 30 --fill 0.2 --seed 1 >"$DEV" 2>/dev/null || /usr/bin/python3 "$GEN" random --n 30 --fill 0.2 --seed 1 >"$DEV"
# The design next to it ("bench30.design.json") is opened with the device.
"$MW" design "$DEV" -o "$TMP/bench30.design.json" --seed 1 --threads 1 --time-limit 60 --quiet || true
[ -f "$TMP/bench30.design.json" ] || echo "frame_bench: no design found: idle shows the parts in the middle"

extra=()
[ -n "$threads" ] && extra+=(--threads "$threads")
run() { # MODE
  local flags=()
  [ "$1" = running ] && flags+=(--auto)
  xvfb-run -a -s "-screen 0 1920x1080x24" "$MW" gui "$DEV" --size "$size" --frames 30 --bench-frames "$frames" \
    --no-recover "${flags[@]}" "${extra[@]}" 2>"$TMP/err.log" | grep '^frame_bench' || { cat "$TMP/err.log" >&2; return 1; }
}
idle=() running=()
for r in $(seq 1 "$repeat"); do
  l=$(run idle); echo "$l"; idle+=("$(field median_ms <<<"$l") $(field p95_ms <<<"$l") $(field poll_max_ms <<<"$l") $(field logic_median_ms <<<"$l")")
  l=$(run running); echo "$l"; running+=("$(field median_ms <<<"$l") $(field p95_ms <<<"$l") $(field poll_max_ms <<<"$l") $(field logic_median_ms <<<"$l")")
done
"$PY" - "${idle[@]}" -- "${running[@]}" <<'EOF'
import statistics, sys
args = sys.argv[1:]
cut = args.index('--')
def runs(a): return [tuple(float(v) for v in s.split()) for s in a]
idle, running = runs(args[:cut]), runs(args[cut + 1:])
def med(rs, k): return statistics.median(r[k] for r in rs)
im, ip, ipoll, il = med(idle, 0), med(idle, 1), max(r[2] for r in idle), med(idle, 3)
rm, rp, rpoll, rl = med(running, 0), med(running, 1), max(r[2] for r in running), med(running, 3)
print(f"idle:    median {im:.2f} ms  p95 {ip:.2f} ms  logic {il:.2f} ms  hand-over max {ipoll:.3f} ms  (median of {len(idle)} runs)")
print(f"running: median {rm:.2f} ms  p95 {rp:.2f} ms  logic {rl:.2f} ms  hand-over max {rpoll:.3f} ms  (median of {len(running)} runs)")
print(f"ratio running/idle: median {rm / im:.2f}  p95 {rp / ip:.2f}")
EOF
