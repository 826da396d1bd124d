#!/usr/bin/env bash
# End to end for `mountwise import-board` on Debian's kicad-demos boards: each board imported,
# dropped alone into a box enclosure, designed with `mountwise design`, and the design accepted
# by ../shared/tools/verify_design.py. Exit 77 (skipped) when kicad-demos is absent; when only
# ../shared is absent the imports are still checked, then the run reports itself skipped.
set -u
: "${MOUNTWISE:?set MOUNTWISE to the mountwise binary}"
DEMOS=${MW_KICAD_DEMOS:-/usr/share/kicad/demos}
PY=${MW_PYTHON:-python3}
if [ ! -d "$DEMOS" ]; then
  echo "SKIP: $DEMOS not found (apt-get install kicad-demos)"
  exit 77
fi
VERIFY=""
if [ -n "${MW_SHARED_DIR:-}" ] && [ -f "$MW_SHARED_DIR/tools/verify_design.py" ] && "$PY" -c "import numpy" 2>/dev/null; then
  VERIFY="$MW_SHARED_DIR/tools/verify_design.py"
fi
T=$(mktemp -d /tmp/mw_board.XXXXXX)
trap 'rm -rf "$T"' EXIT
fails=0
pass=0
fail() { echo "FAIL $1"; fails=$((fails + 1)); }

# Port access (spec rule 6) is written by import-board. A build whose device reader does not know
# "access" yet (it accepts access on a body box, which the spec calls bad input) cannot design for
# it: then the designs are made and checked without the access keys, and the run reports itself
# skipped at the end instead of passing.
cat >"$T/probe.json" <<'JSON'
{"format": "device/1", "name": "probe", "enclosure": {"hull": [[0,0,0],[50,0,0],[0,50,0],[50,50,0],
 [0,0,50],[50,0,50],[0,50,50],[50,50,50]], "wall_thickness": 2, "lids": [[0,0,1]]},
 "components": [{"id": "a", "boxes": [{"min": [0,0,0], "max": [5,5,5],
 "access": {"dir": [1,0,0]}}]}]}
JSON
ACCESS=yes
if "$MOUNTWISE" design "$T/probe.json" -o "$T/probe.design.json" --time-limit 5 --quiet >/dev/null 2>&1; then
  ACCESS=no
  echo "NOTE: this mountwise does not read port access yet: designs are checked without rule 6"
fi

BOARDS="pic_programmer/pic_programmer video/video complex_hierarchy/complex_hierarchy ecc83/ecc83-pp
stickhub/StickHub interf_u/interf_u flat_hierarchy/flat_hierarchy microwave/microwave"
for b in $BOARDS; do
  name=$(basename "$b")
  part="$T/$name.part.json"
  dev="$T/$name.device.json"
  des="$T/$name.design.json"
  if ! out=$("$MOUNTWISE" import-board "$DEMOS/$b.kicad_pcb" -o "$part" 2>&1); then
    fail "import-board $name: $out"
    continue
  fi
  echo "$out" | head -1
  # The part alone in a box that hugs it: 1.5 mm of room on its four sides (a port's face is then
  # within the default reach, wall + 2 mm, of the outside, on opposite sides too), 14 mm below
  # (pillars, cradle, bottom-side parts) and 6 mm above, a lid on top.
  if ! "$PY" - "$part" "$dev" "$name" "$ACCESS" <<'PY'; then
import json, sys
part = json.load(open(sys.argv[1]))
lo = [min(b["min"][k] for b in part["boxes"]) for k in range(3)]
hi = [max(b["max"][k] for b in part["boxes"]) for k in range(3)]
for f in part["fasteners"]:
    for k in range(3):
        tip = f["head"][k] + f["length"] * f["dir"][k]
        lo[k] = min(lo[k], tip - f["radius"]); hi[k] = max(hi[k], f["head"][k] + f["radius"])
wall = 2.0
x0, x1 = lo[0] - 1.5 - wall, hi[0] + 1.5 + wall
y0, y1 = lo[1] - 1.5 - wall, hi[1] + 1.5 + wall
z0, z1 = lo[2] - 14 - wall, hi[2] + 6 + wall
hull = [[x, y, z] for x in (x0, x1) for y in (y0, y1) for z in (z0, z1)]
dev = {"format": "device/1", "name": sys.argv[3] + "-alone",
       "enclosure": {"hull": hull, "wall_thickness": wall, "lids": [[0, 0, 1]]},
       "margin": 1.0, "components": [part]}
if sys.argv[4] == "no":
    for b in part["boxes"]:
        b.pop("access", None)
json.dump(dev, open(sys.argv[2], "w"), indent=1)
PY
    fail "device for $name"
    continue
  fi
  if [ -z "$VERIFY" ]; then pass=$((pass + 1)); continue; fi
  out=$("$MOUNTWISE" design "$dev" -o "$des" --seed 1 --time-limit 120 --quiet 2>&1)
  rc=$?
  if [ "$rc" != 0 ]; then
    fail "design $name: exit $rc: $(echo "$out" | tail -2)"
    continue
  fi
  if vout=$("$PY" "$VERIFY" "$dev" "$des" 2>&1); then
    echo "  $name: design valid, verify_design.py: $(echo "$vout" | tail -1)"
    pass=$((pass + 1))
  else
    fail "verify_design $name: $(echo "$vout" | head -5)"
  fi
done

if [ -z "$VERIFY" ]; then
  echo "board import: $pass imports passed, $fails failed; SKIP the designs: ../shared/tools/verify_design.py (or numpy) not found"
  [ "$fails" = 0 ] || exit 1
  exit 77
fi
if [ "$ACCESS" = no ]; then
  echo "board import: $pass passed, $fails failed; SKIP rule 6: this build does not read port access, the designs were checked without it"
  [ "$fails" = 0 ] || exit 1
  exit 77
fi
echo "board import: $pass passed, $fails failed"
[ "$fails" = 0 ]
