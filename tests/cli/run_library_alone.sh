#!/usr/bin/env bash
# Issue 16 item 7: every library part, dropped alone into a big box, gets a design from
# `mountwise design` that `mountwise check` calls valid with no warning at all (a maker cannot fix a
# part that warns about itself). Needs MOUNTWISE, MW_ASSETS_DIR and python3 (json only); exit 77
# without python3.
set -u
: "${MOUNTWISE:?set MOUNTWISE to the mountwise binary}"
: "${MW_ASSETS_DIR:?set MW_ASSETS_DIR}"
PY="${MW_PYTHON:-python3}"
command -v "$PY" >/dev/null 2>&1 || { echo "SKIP: no python3 to write the devices"; exit 77; }
T=$(mktemp -d /tmp/mw_alone.XXXXXX)
trap 'rm -rf "$T"' EXIT

# One device per part: a 200 x 160 x 100 mm box (2 mm walls, a lid on top), the part as it is in
# the library.
"$PY" - "$MW_ASSETS_DIR/components" "$T" <<'PY' || exit 1
import glob, json, os, sys
src, out = sys.argv[1], sys.argv[2]
hull = [[x, y, z] for x in (-100, 100) for y in (-80, 80) for z in (0, 100)]
for path in sorted(glob.glob(os.path.join(src, "*.json"))):
    part = json.load(open(path))
    dev = {"format": "device/1", "name": part["id"] + "-alone",
           "enclosure": {"hull": hull, "wall_thickness": 2.0, "lids": [[0, 0, 1]]},
           "margin": 1.0, "components": [part]}
    json.dump(dev, open(os.path.join(out, part["id"] + ".device.json"), "w"), indent=1)
PY

fails=0 pass=0
for dev in "$T"/*.device.json; do
  id=$(basename "$dev" .device.json)
  des="$T/$id.design.json"
  out=$("$MOUNTWISE" design "$dev" -o "$des" --seed 1 --threads 1 --time-limit 60 --quiet 2>&1)
  rc=$?
  if [ "$rc" != 0 ]; then
    echo "FAIL $id: design exited $rc"; echo "$out" | head -5; fails=$((fails + 1)); continue
  fi
  out=$("$MOUNTWISE" check "$dev" "$des" 2>&1)
  rc=$?
  if [ "$rc" != 0 ] || ! grep -q "^VALID" <<<"$out"; then
    echo "FAIL $id: check exited $rc"; echo "$out" | head -5; fails=$((fails + 1)); continue
  fi
  if grep -q "^warning" <<<"$out"; then
    echo "FAIL $id: a lone library part warns about itself"; grep "^warning" <<<"$out" | head -5
    fails=$((fails + 1)); continue
  fi
  pass=$((pass + 1))
done
echo "library parts alone: $pass passed, $fails failed"
[ "$pass" -gt 0 ] && [ "$fails" = 0 ]
