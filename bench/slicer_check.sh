#!/usr/bin/env bash
# A real slicer on the printable export (issues 5, 11, 12, 14): designs each device (unless a design
# is given or stored), exports it with `mountwise export`, and checks every body:
#   - admesh (when installed, under `timeout`): 0 edges fixed, 0 facets added/removed/reversed,
#     0 backwards edges, 1 part (a timeout is reported, not counted: admesh 0.98 can hang);
#   - Debian's PrusaSlicer CLI (`prusa-slicer --export-gcode`, default printer profile, under
#     `timeout`) on enclosure.stl, every lid_K.stl and print.3mf (on a 250 x 210 mm bed);
#   - print.3mf read by PrusaSlicer and saved as its own 3MF (--export-3mf --dont-arrange): one
#     object per body, named like it, its mesh repair finding nothing to fix;
#   - the shared checker on the design with the export's gussets taken as mount pieces
#     (mountwise export --gusset-design), when ../shared is there.
# A body passes when PrusaSlicer exits 0, logs no [error] and writes G-code with layers, and admesh
# fixes nothing.
#
#   bench/slicer_check.sh [--install] [--build DIR] [NAME[=DESIGN.json] ...]
#
#   NAME       a device in assets/devices (default: crusher chirpy example-n8 example access-port
#              keepout-l ushape-n8 crusher-access chirpy-access). Its design: the one given, else
#              assets/devices/NAME.design.json, else tests/core/export/data/NAME.design.json, else
#              `mountwise design --seed 1`.
#   --install  apt-get install prusa-slicer first, and time it (what CI would pay)
#   --build    the build folder holding app/mountwise (default: the first build*/ that has one)
#
# Prints one line per body and ends with "slicer_check: N passed, N failed". Exit 0 when all pass,
# 1 when some fail, 2 when it cannot run (no mountwise, no prusa-slicer).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$(pwd)

install=0
build=""
names=()
while [ $# -gt 0 ]; do
  case "$1" in
    --install) install=1 ;;
    --build) build="$2"; shift ;;
    -h|--help) sed -n '2,27p' "$0"; exit 0 ;;
    *) names+=("$1") ;;
  esac
  shift
done
[ ${#names[@]} -gt 0 ] || names=(crusher chirpy example-n8 example access-port keepout-l ushape-n8 crusher-access chirpy-access)
T=timeout
command -v timeout > /dev/null 2>&1 || { echo "slicer_check: needs coreutils' timeout" >&2; exit 2; }
have_admesh=0
command -v admesh > /dev/null 2>&1 && have_admesh=1
CHECKER="$ROOT/../shared/tools/verify_design.py"

MW="${MOUNTWISE:-}"
if [ -z "$MW" ]; then
  if [ -n "$build" ]; then MW="$build/app/mountwise"; else
    for b in "$ROOT"/build* "$ROOT"/../build*; do
      if [ -x "$b/app/mountwise" ]; then MW="$b/app/mountwise"; break; fi
    done
  fi
fi
if [ -z "$MW" ] || [ ! -x "$MW" ]; then
  echo "slicer_check: no mountwise binary (build it, or pass --build DIR or MOUNTWISE=...)" >&2
  exit 2
fi

if [ "$install" = 1 ]; then
  t0=$(date +%s.%N)
  DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends prusa-slicer > /tmp/slicer_check_apt.log 2>&1 || {
    echo "slicer_check: apt-get install prusa-slicer failed (see /tmp/slicer_check_apt.log)" >&2; exit 2; }
  t1=$(date +%s.%N)
  printf 'apt-get install prusa-slicer: %.1f s (%s)\n' "$(echo "$t1 - $t0" | bc)" \
    "$(grep -Eo 'Need to get [^ ]+ [^ ]+ of archives' /tmp/slicer_check_apt.log || echo 'already installed')"
fi
if ! command -v prusa-slicer > /dev/null 2>&1; then
  echo "slicer_check: prusa-slicer is not installed (apt-get install prusa-slicer, or pass --install)" >&2
  exit 2
fi
echo "slicer: $(prusa-slicer --help 2>/dev/null | grep -m1 -o 'PrusaSlicer-[^ ]*' || echo prusa-slicer)"

work=$(mktemp -d /tmp/slicer_check.XXXXXX)
passed=0
failed=0
now() { date +%s.%N; }
secs() { echo "$2 - $1" | bc; }

for spec in "${names[@]}"; do
  name="${spec%%=*}"
  design=""
  [ "$spec" != "$name" ] && design="${spec#*=}"
  dev="$ROOT/assets/devices/$name.json"
  [ -f "$dev" ] || dev="$ROOT/assets/devices/$name.device.json"
  if [ ! -f "$dev" ]; then echo "$name: no device file"; failed=$((failed + 1)); continue; fi
  if [ -z "$design" ] && [ -f "$ROOT/assets/devices/$name.design.json" ]; then design="$ROOT/assets/devices/$name.design.json"; fi
  if [ -z "$design" ] && [ -f "$ROOT/tests/core/export/data/$name.design.json" ]; then design="$ROOT/tests/core/export/data/$name.design.json"; fi
  if [ -z "$design" ]; then
    design="$work/$name.design.json"
    t0=$(now)
    if ! $T 300 "$MW" design "$dev" -o "$design" --seed 1 --time-limit 120 > "$work/$name.design.log" 2>&1; then
      echo "$name: FAIL no valid design (mountwise design; see $work/$name.design.log)"
      failed=$((failed + 1)); continue
    fi
    printf '%s: designed in %.1f s\n' "$name" "$(secs "$t0" "$(now)")"
  fi
  t0=$(now)
  if ! $T 300 "$MW" export "$dev" "$design" --out "$work/$name" --gusset-design "$work/$name.gussets.json" \
      > "$work/$name.export.log" 2>&1; then
    echo "$name: FAIL export: $(tail -1 "$work/$name.export.log")"
    failed=$((failed + 1)); continue
  fi
  printf '%s: exported in %.2f s\n' "$name" "$(secs "$t0" "$(now)")"
  sed -n '/^printability/,/^wrote/p' "$work/$name.export.log" | grep -v '^wrote' | sed 's/^/  /'
  grep '^warning' "$work/$name.export.log" | sed 's/^/  /' || true
  if [ -f "$CHECKER" ]; then
    verdict=$($T 300 python3 "$CHECKER" "$dev" "$work/$name.gussets.json" 2>&1 | tail -1 || true)
    case "$verdict" in
      VALID*) echo "  gussets as mount pieces: shared checker $verdict" ;;
      *) echo "  gussets as mount pieces: FAIL shared checker: $verdict"; failed=$((failed + 1)) ;;
    esac
  fi
  # Every STL with the default profile, and the 3MF (all bodies laid out) on a 250 x 210 mm bed.
  for stl in "$work/$name"/enclosure.stl "$work/$name"/lid_*.stl "$work/$name"/print.3mf; do
    [ -f "$stl" ] || continue
    body=$(basename "$stl")
    body=${body%.stl}
    gcode="$work/$name/$body.gcode"
    log="$work/$name/$body.slicer.log"
    bed=()
    case "$stl" in *.3mf) bed=(--bed-shape 0x0,250x0,250x210,0x210) ;; esac
    mesh=""
    if [ "$have_admesh" = 1 ] && [ "${stl%.stl}" != "$stl" ]; then
      arc=0
      $T 60 admesh "$stl" > "$log.admesh" 2>&1 || arc=$?
      if [ "$arc" = 124 ]; then mesh="admesh timed out (60 s)"
      elif [ "$arc" != 0 ]; then mesh="admesh FAILED (exit $arc)"
      else
        bad=$(grep -E '^(Edges fixed|Facets removed|Facets added|Facets reversed|Backwards edges)' "$log.admesh" \
              | awk -F: '$2+0 != 0' | tr -s ' ' | paste -sd, -)
        parts=$(grep -E '^Number of parts' "$log.admesh" | awk -F: '{print $2+0}')
        if [ -z "$bad" ] && [ "$parts" = 1 ]; then mesh="admesh: 0 edges fixed, 1 part"
        else mesh="admesh FAILED: ${bad:-} parts $parts"; fi
      fi
    fi
    t0=$(now)
    rc=0
    $T 300 prusa-slicer --export-gcode "${bed[@]}" --output "$gcode" "$stl" > "$log" 2>&1 || rc=$?
    dt=$(secs "$t0" "$(now)")
    layers=0
    [ -f "$gcode" ] && layers=$(grep -c '^;LAYER_CHANGE' "$gcode" || true)
    errors=$(grep -c '\[error\]' "$log" || true)
    if [ "$rc" = 0 ] && [ "$errors" = 0 ] && [ "$layers" -gt 0 ] && [ "${mesh#*FAIL}" = "$mesh" ]; then
      filament=$(grep -m1 '^; filament used \[cm3\]' "$gcode" | sed 's/.*= *//')
      ptime=$(grep -m1 '^; estimated printing time (normal mode)' "$gcode" | sed 's/.*= *//')
      printf '  %-10s PASS  sliced in %5.1f s: %d layers, %s cm3 of filament, %s%s\n' "$body" "$dt" "$layers" \
        "$filament" "$ptime" "${mesh:+; $mesh}"
      passed=$((passed + 1))
    else
      printf '  %-10s FAIL  exit %s, %s error line(s), %s layers%s: %s\n' "$body" "$rc" "$errors" "$layers" \
        "${mesh:+; $mesh}" "$(grep -v '\[trace\]\|\[debug\]\|\[info\]' "$log" | tail -1)"
      failed=$((failed + 1))
    fi
  done
  # print.3mf as PrusaSlicer reads it: saved again as its own 3MF, positions kept.
  if [ -f "$work/$name/print.3mf" ] && command -v unzip > /dev/null 2>&1; then
    rc=0
    $T 300 prusa-slicer --export-3mf --dont-arrange --output "$work/$name/prusa.3mf" "$work/$name/print.3mf" \
      > "$work/$name/prusa3mf.log" 2>&1 || rc=$?
    cfg=$(unzip -p "$work/$name/prusa.3mf" Metadata/Slic3r_PE_model.config 2> /dev/null || true)
    got=$(echo "$cfg" | grep -o 'type="object" key="name" value="[^"]*"' | sed 's/.*value="//; s/"$//' | paste -sd' ' -)
    want=$(cd "$work/$name" && ls enclosure.stl lid_*.stl 2> /dev/null | sed 's/\.stl$//' | paste -sd' ' -)
    fixed=$(echo "$cfg" | grep -o 'edges_fixed="[0-9]*"' | grep -vc 'edges_fixed="0"' || true)
    if [ "$rc" = 0 ] && [ "$got" = "$want" ] && [ "$fixed" = 0 ]; then
      printf '  %-10s PASS  PrusaSlicer reads %s objects named %s, nothing to repair\n' "3mf names" \
        "$(echo "$got" | wc -w)" "$got"
      passed=$((passed + 1))
    else
      printf '  %-10s FAIL  exit %s, objects "%s" (expected "%s"), %s repaired\n' "3mf names" "$rc" "$got" "$want" "$fixed"
      failed=$((failed + 1))
    fi
  fi
done
echo "outputs in $work"
echo "slicer_check: $passed passed, $failed failed"
[ "$failed" = 0 ]
