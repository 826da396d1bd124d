#!/usr/bin/env bash
# Issue 12, import of concave meshes, end to end:
#   1. make_concave_stl.py writes the L, U and comb meshes (python3 only);
#   2. the Catch2 cases "[concave]" of mw_export_tests on them (keep-out counts, volumes);
#   3. `mountwise import` on the L and U: keep-out count and the volume given away as printed, the
#      device loads (`mountwise check` reads it), --convex gives none;
#   4. `mountwise design` on each with two library parts, `mountwise check` calls it VALID, and
#      ../shared/tools/verify_design.py accepts it (device checks included).
# Mode `core` runs 1-3 (no ../shared needed); mode `design` runs 1, 3 and 4 and exits 77 where
# ../shared's checker (or numpy) is absent. Needs MOUNTWISE, MW_EXPORT_TESTS, MW_ASSETS_DIR.
set -u
mode=${1:?usage: run_concave_import.sh core|design}
: "${MOUNTWISE:?set MOUNTWISE}"
: "${MW_ASSETS_DIR:?set MW_ASSETS_DIR}"
PY3=python3
command -v "$PY3" >/dev/null 2>&1 || { echo "SKIP: no python3 to write the meshes"; exit 77; }
here=$(cd "$(dirname "$0")" && pwd)
T=$(mktemp -d /tmp/mw_concave.XXXXXX)
trap 'rm -rf "$T"' EXIT
"$PY3" "$here/make_concave_stl.py" "$T" || { echo "FAIL: make_concave_stl.py"; exit 1; }
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

if [ "$mode" = core ]; then
  : "${MW_EXPORT_TESTS:?set MW_EXPORT_TESTS}"
  MW_CONCAVE_MESHES="$T" "$MW_EXPORT_TESTS" "[concave]" || fail "mw_export_tests [concave]"
fi

# Import: the count of keep-outs in the file, the summary line with the volume given away.
for shape in l-shape u-shape; do
  out=$("$MOUNTWISE" import "$T/$shape.stl" -o "$T/$shape.device.json" 2>&1)
  rc=$?
  echo "$out"
  [ "$rc" = 0 ] || { fail "import $shape exited $rc"; continue; }
  grep -q -- "-> 1 keep-outs" <<<"$out" || fail "import $shape: expected '-> 1 keep-outs' in the summary"
  given=$(sed -n 's/.*volume given away \([^ ]*\) mm^3.*/\1/p' <<<"$out")
  [ -n "$given" ] || { fail "import $shape: no 'volume given away' in the summary"; continue; }
  "$PY3" - "$given" <<'PY' || fail "import $shape: volume given away $given mm^3, expected < 1 mm^3"
import sys
sys.exit(0 if float(sys.argv[1]) < 1.0 else 1)
PY
  n=$("$PY3" -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["enclosure"].get("keepouts", [])))' \
      "$T/$shape.device.json")
  [ "$n" = 1 ] || fail "import $shape: $n keep-outs in the device file, expected 1"
  "$MOUNTWISE" import "$T/$shape.stl" -o "$T/$shape-convex.device.json" --convex --quiet || fail "import --convex $shape"
  n=$("$PY3" -c 'import json,sys; print(len(json.load(open(sys.argv[1]))["enclosure"].get("keepouts", [])))' \
      "$T/$shape-convex.device.json")
  [ "$n" = 0 ] || fail "import --convex $shape: $n keep-outs, expected none"
done
out=$("$MOUNTWISE" import "$T/l-shape.stl" -o "$T/x.json" --max-keepouts 0 2>&1)
[ $? = 2 ] || fail "--max-keepouts 0 should be bad input (exit 2): $out"
grep -q -- "--max-keepouts" <<<"$out" || fail "the --max-keepouts message does not name the option: $out"

if [ "$mode" = design ]; then
  PY="${MW_PYTHON:-}"
  SHARED="${MW_SHARED_DIR:-}"
  if [ -z "$PY" ] || [ ! -f "$SHARED/tools/verify_design.py" ]; then
    echo "SKIP: ../shared/tools/verify_design.py or numpy is absent"; exit 77
  fi
  # Two library parts in each imported device.
  for shape in l-shape u-shape; do
    [ -f "$T/$shape.device.json" ] || continue
    "$PY3" - "$T/$shape.device.json" "$MW_ASSETS_DIR/components" <<'PY' || { fail "adding parts to $shape"; continue; }
import json, sys
dev = json.load(open(sys.argv[1]))
dev["components"] = [json.load(open(f"{sys.argv[2]}/{p}.json")) for p in ("arduino_nano", "holder_2xaa")]
json.dump(dev, open(sys.argv[1], "w"), indent=1)
PY
    des="$T/$shape.design.json"
    out=$("$MOUNTWISE" design "$T/$shape.device.json" -o "$des" --seed 1 --threads 1 --time-limit 120 --quiet 2>&1)
    rc=$?
    [ "$rc" = 0 ] || { fail "design $shape exited $rc"; echo "$out" | head -5; continue; }
    out=$("$MOUNTWISE" check "$T/$shape.device.json" "$des" 2>&1)
    grep -q "^VALID" <<<"$out" || { fail "check $shape"; echo "$out" | head -5; }
    out=$("$PY" "$SHARED/tools/verify_design.py" "$T/$shape.device.json" "$des" 2>&1)
    rc=$?
    [ "$rc" = 0 ] || { fail "verify_design.py $shape exited $rc"; echo "$out" | head -8; continue; }
    echo "$shape: designed with arduino_nano and holder_2xaa; verify_design.py: $(tail -1 <<<"$out")"
  done
fi
[ "$fails" = 0 ] && echo "concave import ($mode): all passed"
[ "$fails" = 0 ]
