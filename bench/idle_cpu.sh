#!/usr/bin/env bash
# CPU use of the idle window (issue 16, item 11): the app opened on a device under Xvfb with
# Mesa's software GL, left alone (no input, nothing computing); its process CPU time (all
# threads, from /proc/PID/stat) over a 10 s window after 8 s of settling, and the frames it drew
# meanwhile (from MW_GUI_TRACE, written once per drawn frame). Prints each run and the medians.
#
#   bench/idle_cpu.sh [--build DIR | --mountwise BIN] [--device FILE] [--repeat R] [--seconds S]
#                     [--no-trace]
#
# --no-trace: count no frames (builds before issue 16 drew continuously while MW_GUI_TRACE was
# set, so their CPU figure is only right without it).
# The load average is printed too: on a shared machine a loaded CPU makes the app's own share
# smaller, not larger, so compare binaries in the same run (--mountwise OLD, then the new one).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)
build="" mw="" device="$ROOT/assets/devices/clumsy.json" repeat=3 secs=10 trace=1
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift ;;
    --mountwise) mw="$2"; shift ;;
    --device) device="$2"; shift ;;
    --repeat) repeat="$2"; shift ;;
    --seconds) secs="$2"; shift ;;
    --no-trace) trace=0 ;;
    -h|--help) sed -n '2,15p' "$0"; exit 0 ;;
    *) echo "idle_cpu: unknown argument '$1'" >&2; exit 2 ;;
  esac
  shift
done
if [ -z "$mw" ]; then
  if [ -z "$build" ]; then
    for d in "$ROOT"/build* "$ROOT"/../build*; do
      if [ -x "$d/app/mountwise" ]; then build="$d"; break; fi
    done
  fi
  mw="$build/app/mountwise"
fi
[ -x "$mw" ] || { echo "idle_cpu: no mountwise (use --build DIR or --mountwise BIN)" >&2; exit 2; }
command -v xvfb-run >/dev/null 2>&1 || { echo "idle_cpu: xvfb-run is not installed" >&2; exit 2; }
TMP=$(mktemp -d)
trap 'rm -rf "$TMP"' EXIT
cat >"$TMP/probe.sh" <<'PROBE'
#!/usr/bin/env bash
# probe.sh MOUNTWISE DEVICE SECONDS TRACE: prints "cpu_percent frames"
"$1" gui "$2" --size 1400x860 --no-recover >/dev/null 2>&1 &
APP=$!
sleep 8
frame() { awk '$1 == "frame" { print $2; exit }' "$4" 2>/dev/null || echo 0; }
t0=$(awk '{ print $14 + $15 }' "/proc/$APP/stat"); f0=$(frame "$@"); s0=$(date +%s.%N)
sleep "$3"
t1=$(awk '{ print $14 + $15 }' "/proc/$APP/stat"); f1=$(frame "$@"); s1=$(date +%s.%N)
kill "$APP"; wait "$APP" 2>/dev/null || true
python3 -c "print('%.2f %d' % (100.0 * ($t1 - $t0) / $(getconf CLK_TCK) / ($s1 - $s0), ${f1:-0} - ${f0:-0}))"
PROBE
export LIBGL_ALWAYS_SOFTWARE=1 XDG_STATE_HOME="$TMP/state"
echo "idle_cpu: $mw on $(basename "$device"), ${secs} s windows; load before: $(cut -d' ' -f1-3 /proc/loadavg)"
cpus=() frames=()
for r in $(seq 1 "$repeat"); do
  rm -f "$TMP/trace.txt"
  tr=""; [ "$trace" = 1 ] && tr="$TMP/trace.txt"
  read -r c f <<<"$(MW_GUI_TRACE="$tr" xvfb-run -a -s "-screen 0 1920x1080x24" bash "$TMP/probe.sh" "$mw" "$device" "$secs" "$TMP/trace.txt")"
  echo "  run $r: ${c}% of a core, $f frames drawn"
  cpus+=("$c"); frames+=("$f")
done
python3 - "${cpus[@]}" -- "${frames[@]}" <<'PY'
import statistics, sys
a = sys.argv[1:]; cut = a.index('--')
c, f = [float(x) for x in a[:cut]], [int(x) for x in a[cut + 1:]]
print(f"idle_cpu: median {statistics.median(c):.2f}% of a core, {statistics.median(f)} frames drawn per window")
PY
echo "idle_cpu: load after: $(cut -d' ' -f1-3 /proc/loadavg)"
