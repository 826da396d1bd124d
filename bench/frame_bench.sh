#!/usr/bin/env bash
# Frame time of the desktop app under Xvfb with Mesa's software GL (llvmpipe), in two parts:
#
# 1. The drawing itself (issue 16, item 12; target: median <= 40 ms on an idle machine): the clumsy
#    robot (assets/devices/clumsy.json) at 1400x860, every frame drawing the whole 3-D view as when
#    orbiting (`mountwise gui DEVICE --bench-frames N`: input, panels, the 3-D view, ImGui, swap,
#    glFinish). Each round runs every variant once, interleaved: the whole frame, the frame with
#    one part of the picture left out (--bench-skip PART: what it costs is the difference), all
#    parts left out, and the still (anti-aliased) picture. Prints each round's whole frame, the
#    breakdown, the median frame, its p90, the process CPU time per frame (user+sys of all threads,
#    llvmpipe's included, over the measured frames: less sensitive to other load than wall time),
#    the GL time per drawing phase (a run with --bench-phases), and the load average before, during
#    and after: the machine is shared, so quote medians with the load they were measured under.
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
#   --repeat   rounds (part 1: 5, each running all 10 variants; part 2: 3, interleaved idle/running);
#              the median is reported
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
    -h|--help) sed -n '2,33p' "$0"; exit 0 ;;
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
glxinfo_renderer() { # what draws: the GL renderer string the app logs (llvmpipe and its threads)
  echo "GL: llvmpipe (LIBGL_ALWAYS_SOFTWARE=1), LP_NUM_THREADS=${LP_NUM_THREADS:-default (cores)}"
}

# ---- Part 1: the drawing of the clumsy robot ---------------------------------------------------
if [ -z "$part" ] || [ "$part" = 1 ]; then
  f1=${frames:-60} r1=${repeat:-5} s1=${size:-1400x860}
  [ -f "$device" ] || { echo "frame_bench: no device $device" >&2; exit 2; }
  echo "part 1: $(basename "$device") at $s1, orbiting 2 px a frame (every frame draws the whole 3-D view),"
  echo "  $r1 rounds of $f1 frames after 30 warm-up frames; $(glxinfo_renderer)"
  echo "  load before: $(cut -d' ' -f1-3 /proc/loadavg) (1, 5, 15 min; $(nproc) cores)"
  one() { # EXTRA...
    xvfb-run -a -s "-screen 0 1920x1080x24" "$MW" gui "$device" --size "$s1" --frames 30 --bench-frames "$f1" \
      --no-recover "$@" 2>"$TMP/err.log" | grep '^frame_' || { cat "$TMP/err.log" >&2; return 1; }
  }
  # Each round runs every variant once, interleaved, so the machine's load falls on all alike: the
  # whole frame, then the frame with one part of the picture left out (--bench-skip), then all of
  # them (what remains: input, panels' logic, clear, swap), then the still picture (--bench-still:
  # the anti-aliased frame drawn once the motion stops).
  variants=(none backdrop opaque grid lines glass overlay imgui
            backdrop,opaque,grid,lines,glass,overlay,imgui still)
  : >"$TMP/runs.txt"
  for r in $(seq 1 "$r1"); do
    for v in "${variants[@]}"; do
      case "$v" in
        none) l=$(one | grep '^frame_bench') ;;
        still) l=$(one --bench-still | grep '^frame_bench') ;;
        *) l=$(one --bench-skip "$v" | grep '^frame_bench') ;;
      esac
      echo "$v $(field median_ms <<<"$l") $(field p90_ms <<<"$l") $(field cpu_mean_ms <<<"$l") $(cut -d' ' -f1 /proc/loadavg)" >>"$TMP/runs.txt"
      [ "$v" = none ] && echo "  round $r: $l"
    done
  done
  echo "  phases (a run with --bench-phases: glFinish after each phase, so their sum exceeds a frame):"
  one --bench-phases | grep '^frame_phases' | sed 's/^/  /'
  "$PY" - "$TMP/runs.txt" <<'EOF2'
import statistics, sys
runs = {}
for line in open(sys.argv[1]):
    v, med, p90, cpu, load = line.split()
    runs.setdefault(v, []).append((float(med), float(p90), float(cpu), float(load)))
def m(v, k): return statistics.median(r[k] for r in runs[v])
full = runs["none"]
med, p90, cpu = m("none", 0), m("none", 1), m("none", 2)
print(f"  breakdown: what leaving one part out saves (median over {len(full)} rounds; wall ms and process CPU ms per frame)")
print(f"  {'left out':<12} {'frame ms':>9} {'saves':>7} {'CPU ms':>8} {'saves':>7}")
names = {"none": "(nothing)", "backdrop,opaque,grid,lines,glass,overlay,imgui": "all 7 parts", "still": "(still, MSAA)"}
for v in runs:
    fm, fc = m(v, 0), m(v, 2)
    print(f"  {names.get(v, v):<12} {fm:9.2f} {med - fm:7.2f} {fc:8.2f} {cpu - fc:7.2f}")
print(f"part 1: median frame {med:.2f} ms, p90 {p90:.2f} ms (runs {min(r[0] for r in full):.1f}..{max(r[0] for r in full):.1f}), "
      f"CPU per frame {cpu:.2f} ms; target <= 40 ms median: {'met' if med <= 40 else 'NOT met'} "
      f"(load during the runs {min(r[3] for r in full):.2f}..{max(r[3] for r in full):.2f})")
EOF2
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
