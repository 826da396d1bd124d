#!/usr/bin/env bash
# End-to-end tests of the command line: exit codes and messages of the real binary.
# Needs MOUNTWISE (the binary) and MW_ASSETS_DIR; uses MW_SHARED_DIR's checker when present.
set -u
: "${MOUNTWISE:?set MOUNTWISE to the mountwise binary}"
: "${MW_ASSETS_DIR:?set MW_ASSETS_DIR}"
A="$MW_ASSETS_DIR/devices"
T=$(mktemp -d /tmp/mw_cli.XXXXXX)
trap 'rm -rf "$T"' EXIT
fails=0
pass=0

# expect NAME WANT_RC PATTERN -- command...
expect() {
  local name=$1 want=$2 pattern=$3
  shift 4
  local out rc
  out=$("$@" 2>&1)
  rc=$?
  if [ "$rc" != "$want" ]; then
    echo "FAIL $name: exit $rc, wanted $want"; echo "$out" | head -5; fails=$((fails + 1)); return
  fi
  if [ -n "$pattern" ] && ! grep -qE -- "$pattern" <<<"$out"; then
    echo "FAIL $name: output lacks /$pattern/"; echo "$out" | head -5; fails=$((fails + 1)); return
  fi
  pass=$((pass + 1))
}

expect "check valid example" 0 "^VALID" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$A/example-n8.design.json"
expect "check --json" 0 '"valid": true' -- "$MOUNTWISE" check "$A/example-n8.device.json" "$A/example-n8.design.json" --json

# The stored design of the distance meter (library parts, access on their ports): valid, and no
# part warns (tool access).
expect "check stored distance meter" 0 "^VALID" -- "$MOUNTWISE" check "$A/example.device.json" "$A/example.design.json"
if "$MOUNTWISE" check "$A/example.device.json" "$A/example.design.json" | grep -q "^warning"; then
  echo "FAIL stored distance meter: check warns"; fails=$((fails + 1))
else pass=$((pass + 1)); fi

# An invalid design: the first placement moved onto the second.
"${MW_PYTHON:-python3}" - "$A/example-n8.design.json" "$T/nudged.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
a, b = d["placements"][0], d["placements"][1]
delta = [b["position"][i] - a["position"][i] for i in range(3)]
a["position"] = [a["position"][i] + 0.8 * delta[i] for i in range(3)]
a["path"] = [[p[i] + 0.8 * delta[i] for i in range(3)] for p in a["path"]]
json.dump(d, open(sys.argv[2], "w"))
PY
expect "check invalid" 1 "INVALID" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$T/nudged.json"

# Bad input: exit 2 and one message naming the field.
printf '{"format": "device/1", "enclosure": ' > "$T/trunc.json"
expect "malformed json" 2 "malformed JSON at line 1" -- "$MOUNTWISE" check "$T/trunc.json" "$A/example-n8.design.json"
expect "missing file" 2 "cannot open" -- "$MOUNTWISE" check "$T/nope.json" "$A/example-n8.design.json"
expect "directory" 2 "is a directory" -- "$MOUNTWISE" check "$T" "$A/example-n8.design.json"
sed 's/"part03"/"ghost"/' "$A/example-n8.design.json" > "$T/ghost.json"
expect "unknown id" 2 "unknown component 'ghost'" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$T/ghost.json"
expect "unknown command" 2 "unknown command" -- "$MOUNTWISE" frobnicate
expect "unknown option" 2 "unknown option" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$A/example-n8.design.json" --bogus

# design: a valid design of the example, deterministic for a seed and thread count.
expect "design example" 0 "valid design" -- "$MOUNTWISE" design "$A/example-n8.device.json" -o "$T/d1.json" --seed 7 --reproducible
expect "check designed example" 0 "^VALID" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$T/d1.json"
"$MOUNTWISE" design "$A/example-n8.device.json" -o "$T/d2.json" --seed 7 --reproducible --quiet
if cmp -s "$T/d1.json" "$T/d2.json"; then pass=$((pass + 1)); else echo "FAIL determinism: same seed, different files"; fails=$((fails + 1)); fi
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t1.json" --seed 3 --threads 2 --reproducible --quiet --time-limit 600
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t2.json" --seed 3 --threads 2 --reproducible --quiet --time-limit 600
if cmp -s "$T/t1.json" "$T/t2.json"; then pass=$((pass + 1)); else echo "FAIL determinism (2 threads): different files"; fails=$((fails + 1)); fi
expect "design time limit" 3 "no valid design" -- "$MOUNTWISE" design "$A/chirpy.json" -o "$T/tl.json" --time-limit 0.01
grep -q '"valid": false' "$T/tl.json" && pass=$((pass + 1)) || { echo "FAIL time limit: design not written as invalid"; fails=$((fails + 1)); }
expect "design needs -o" 2 "needs -o" -- "$MOUNTWISE" design "$A/example-n8.device.json"
expect "design bad seed" 2 "--seed" -- "$MOUNTWISE" design "$A/example-n8.device.json" -o "$T/x.json" --seed -4
"${MW_PYTHON:-python3}" - "$A/example-n8.device.json" "$T/huge.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
d["components"][0]["boxes"][0]["max"] = [900, 900, 900]
json.dump(d, open(sys.argv[2], "w"))
PY
expect "impossible device" 2 "impossible device: .*do not fit" -- "$MOUNTWISE" design "$T/huge.json" -o "$T/x.json"
[ ! -e "$T/x.json" ] && pass=$((pass + 1)) || { echo "FAIL bad input wrote a design"; fails=$((fails + 1)); }

# import: the good meshes of tests/core/io/meshes (make_meshes.py) become device files that load.
MESHES="$(cd "$(dirname "$0")/../core/io/meshes" && pwd)"
for f in box.stl trapezoid.stl box.gltf octagon.glb non-manifold.stl rotated-box.stl uv-sphere.stl; do
  rm -f "$T/imported.device.json"
  expect "import $f" 0 "^imported .*hull vertices" -- "$MOUNTWISE" import "$MESHES/$f" -o "$T/imported.device.json"
  if "${MW_PYTHON:-python3}" - "$T/imported.device.json" <<'PY'
import json, sys
d = json.load(open(sys.argv[1]))
assert d["format"] == "device/1" and d["components"] == [] and len(d["enclosure"]["lids"]) == 1, d
PY
  then pass=$((pass + 1)); else echo "FAIL import $f: the device file is not device/1 with one lid and no components"; fails=$((fails + 1)); fi
done
expect "import box" 0 "8 hull vertices, 6 faces, 80 x 60 x 40 mm, wall 2 mm, lid \(0, 0, 1\)" -- \
  "$MOUNTWISE" import "$MESHES/box.stl" -o "$T/box.device.json"
expect "import --wall --scale --name" 0 "40 x 30 x 20 mm, wall 3 mm" -- \
  "$MOUNTWISE" import "$MESHES/box.stl" -o "$T/half.device.json" --wall 3 --scale 0.5 --name half
grep -q '"name": "half"' "$T/half.device.json" && pass=$((pass + 1)) || { echo "FAIL import --name not written"; fails=$((fails + 1)); }
expect "import gltf in mm" 0 "62.5 x 125 x 46.875 mm" -- "$MOUNTWISE" import "$MESHES/box.gltf" -o "$T/g.device.json"
expect "design an imported device" 0 "valid design" -- "$MOUNTWISE" design "$T/box.device.json" -o "$T/box.design.json" --time-limit 10
expect "check an imported device" 0 "^VALID" -- "$MOUNTWISE" check "$T/box.device.json" "$T/box.design.json"
expect "import metres hint" 2 "is the STL in metres\? Scale it by 1000" -- "$MOUNTWISE" import "$MESHES/metres.stl" -o "$T/m.json"
expect "import metres scaled" 0 "80 x 60 x 40 mm" -- "$MOUNTWISE" import "$MESHES/metres.stl" -o "$T/m.json" --scale 1000
expect "import bad wall" 2 "--wall: expected a positive number" -- "$MOUNTWISE" import "$MESHES/box.stl" -o "$T/x.json" --wall -1
expect "import bad scale" 2 "--scale: expected a positive factor" -- "$MOUNTWISE" import "$MESHES/box.stl" -o "$T/x.json" --scale abc
expect "import wall too thick" 2 "box.stl': .*wall_thickness" -- "$MOUNTWISE" import "$MESHES/box.stl" -o "$T/x.json" --wall 25
expect "import needs -o" 2 "needs -o" -- "$MOUNTWISE" import "$MESHES/box.stl"
expect "import needs a mesh" 2 "needs one MESH" -- "$MOUNTWISE" import -o "$T/x.json"
[ ! -e "$T/x.json" ] && pass=$((pass + 1)) || { echo "FAIL import: bad input wrote a device"; fails=$((fails + 1)); }

# Access (spec rule 6) and keep-outs: the spec's examples are valid; broken copies say why, in a maker's words.
expect "check access example" 0 "^VALID" -- "$MOUNTWISE" check "$A/access-port.device.json" "$A/access-port.design.json"
expect "check keep-out example" 0 "^VALID" -- "$MOUNTWISE" check "$A/keepout-l.device.json" "$A/keepout-l.design.json"
"${MW_PYTHON:-python3}" - "$A" "$T" <<'PY'
import json, sys
a, t = sys.argv[1], sys.argv[2]
d = json.load(open(a + "/access-port.design.json"))
b = next(p for p in d["placements"] if p["id"] == "b")
b["rotation"] = [[-1, 0, 0], [0, -1, 0], [0, 0, 1]]   # the port turned to face the other part
json.dump(d, open(t + "/buried.json", "w"))
d = json.load(open(a + "/keepout-l.design.json"))
b = next(p for p in d["placements"] if p["id"] == "b")
b["position"][1] += 20
b["path"] = [[q[0], q[1] + 20, q[2]] for q in b["path"]]
json.dump(d, open(t + "/inwall.json", "w"))
PY
expect "check buried port" 1 "access: b: port box 1 is 64.0 mm inside the wall \(it may be 4\)" -- \
  "$MOUNTWISE" check "$A/access-port.device.json" "$T/buried.json"
expect "check blocked port" 1 "access: b: port box 1's access path is blocked by a" -- \
  "$MOUNTWISE" check "$A/access-port.device.json" "$T/buried.json"
expect "check --json access" 1 '"kind": "access", "component": "b", "other": null' -- \
  "$MOUNTWISE" check "$A/access-port.device.json" "$T/buried.json" --json
expect "check part in keep-out wall" 1 "keep-out: b \(box 0\) enters keep-out 0's wall" -- \
  "$MOUNTWISE" check "$A/keepout-l.device.json" "$T/inwall.json"

# The bill of materials (issue 16, item 17): CSV on stdout or into a file; bad input exit 2.
expect "bom" 0 "^part,name,category,count,screws,ids" -- "$MOUNTWISE" bom "$A/example.device.json"
expect "bom screws" 0 "^screw,M[0-9.]+ x [0-9.]+ screw,fastener,[0-9]+" -- "$MOUNTWISE" bom "$A/example.device.json"
expect "bom -o" 0 "" -- "$MOUNTWISE" bom "$A/example.device.json" -o "$T/bom.csv"
if [ -s "$T/bom.csv" ] && [ "$(head -1 "$T/bom.csv")" = "part,name,category,count,screws,ids" ]; then
  pass=$((pass + 1))
else echo "FAIL bom -o: no CSV in $T/bom.csv"; fails=$((fails + 1)); fi
expect "bom missing device" 2 "cannot open" -- "$MOUNTWISE" bom "$T/nope.json"
expect "bom no device" 2 "bom needs one DEVICE" -- "$MOUNTWISE" bom
expect "bom malformed" 2 "malformed JSON" -- "$MOUNTWISE" bom "$T/trunc.json"
# The app's own options without the word gui (issue 16, item 10): parsed as the app's, so a bad
# value is the app's message, not "unknown command".
expect "app options without gui" 2 "^error: (--size: expected WIDTHxHEIGHT|this build has no GUI)" -- "$MOUNTWISE" --no-recover --size 1x1

# Agreement with the shared checker where it exists.
V="${MW_SHARED_DIR:-}/tools/verify_design.py"
PY="${MW_PYTHON:-}"
if [ -f "$V" ] && [ -n "$PY" ]; then
  for f in example-n8.design.json; do
    "$PY" "$V" "$A/example-n8.device.json" "$A/$f" >/dev/null 2>&1; want=$?
    expect "shared agrees on $f" "$want" "" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$A/$f"
  done
  "$PY" "$V" "$A/example-n8.device.json" "$T/nudged.json" >/dev/null 2>&1; want=$?
  expect "shared agrees on nudged" "$want" "" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$T/nudged.json"
  for f in buried inwall; do
    dev=$([ $f = buried ] && echo access-port || echo keepout-l)
    "$PY" "$V" "$A/$dev.device.json" "$T/$f.json" >/dev/null 2>&1; want=$?
    expect "shared agrees on $f" "$want" "" -- "$MOUNTWISE" check "$A/$dev.device.json" "$T/$f.json"
  done
  expect "shared accepts the designed example" 0 "VALID" -- "$PY" "$V" "$A/example-n8.device.json" "$T/d1.json"
  expect "shared accepts the 2-thread chirpy" 0 "VALID" -- "$PY" "$V" "$A/chirpy.json" "$T/t1.json"
  # Rule 6 (access) included: the stored distance-meter design is one a maker can use.
  expect "shared accepts the stored distance meter" 0 "^VALID" -- "$PY" "$V" "$A/example.device.json" "$A/example.design.json"
else
  echo "SKIP shared-checker agreement: $V not found or no Python with numpy"
fi

echo "cli tests: $pass passed, $fails failed"
[ "$fails" = 0 ]
