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

# --help and --version: exit 0 on stdout. Every option a command's help lists is one it accepts
# (given with four extra words, every command stops at its argument count before doing anything).
expect "--version" 0 "^mountwise [0-9]+\.[0-9]+\.[0-9]+$" -- "$MOUNTWISE" --version
expect "--help" 0 "mountwise COMMAND --help" -- "$MOUNTWISE" --help
expect "help design" 0 "^usage: mountwise design DEVICE" -- "$MOUNTWISE" help design
expect "help unknown" 2 "unknown command 'frobnicate'" -- "$MOUNTWISE" help frobnicate
expect "app options --help" 0 "^usage: mountwise gui" -- "$MOUNTWISE" --no-recover --help
for cmd in gui design check plan export import bom; do
  expect "$cmd --help" 0 "^usage: mountwise $cmd" -- "$MOUNTWISE" "$cmd" --help
  expect "$cmd -h" 0 "^usage: mountwise $cmd" -- "$MOUNTWISE" "$cmd" -h
  # --help wins over everything else on the line, even a bad option.
  expect "$cmd --bogus --help" 0 "^usage: mountwise $cmd" -- "$MOUNTWISE" "$cmd" --bogus --help
  help_out=$("$MOUNTWISE" "$cmd" --help 2>/dev/null)
  [ -z "$("$MOUNTWISE" "$cmd" --help 2>&1 >/dev/null)" ] && pass=$((pass + 1)) || { echo "FAIL $cmd --help wrote to stderr"; fails=$((fails + 1)); }
  for opt in $(grep -oE '^  (-[a-z], )?--?[a-z0-9-]+' <<<"$help_out" | grep -oE -- '--?[a-z0-9-]+'); do
    out=$("$MOUNTWISE" "$cmd" "$opt" v a b c 2>&1)
    if grep -q "unknown option" <<<"$out"; then echo "FAIL $cmd --help lists $opt, which $cmd refuses"; fails=$((fails + 1)); else pass=$((pass + 1)); fi
  done
done

# design: a valid design of the example, deterministic for a seed and thread count.
expect "design example" 0 "valid design" -- "$MOUNTWISE" design "$A/example-n8.device.json" -o "$T/d1.json" --seed 7 --reproducible
expect "check designed example" 0 "^VALID" -- "$MOUNTWISE" check "$A/example-n8.device.json" "$T/d1.json"
"$MOUNTWISE" design "$A/example-n8.device.json" -o "$T/d2.json" --seed 7 --reproducible --quiet
if cmp -s "$T/d1.json" "$T/d2.json"; then pass=$((pass + 1)); else echo "FAIL determinism: same seed, different files"; fails=$((fails + 1)); fi
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t1.json" --seed 3 --threads 2 --reproducible --quiet --time-limit 600
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t2.json" --seed 3 --threads 2 --reproducible --quiet --time-limit 600
if cmp -s "$T/t1.json" "$T/t2.json"; then pass=$((pass + 1)); else echo "FAIL determinism (2 threads): different files"; fails=$((fails + 1)); fi
# The design does not depend on the thread count either: 1 and 3 threads give the same file.
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t3.json" --seed 3 --threads 1 --reproducible --quiet --time-limit 600
"$MOUNTWISE" design "$A/chirpy.json" -o "$T/t4.json" --seed 3 --threads 3 --reproducible --quiet --time-limit 600
if cmp -s "$T/t1.json" "$T/t3.json" && cmp -s "$T/t1.json" "$T/t4.json"; then pass=$((pass + 1)); else echo "FAIL determinism (1, 2, 3 threads): different files"; fails=$((fails + 1)); fi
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

# Automatic never buries a port: b's port turned to face the floor from 5 mm up with a reach of
# 0.5 mm cannot be reached by a valid design, so design ends at its time limit (exit 3), and every
# access violation `check` finds in what it wrote is named in design's own message (check's warnings,
# such as a screwdriver's tool access, are not design's to name: design prints violations only).
"${MW_PYTHON:-python3}" - "$A" "$T" <<'PY'
import json, sys
a, t = sys.argv[1], sys.argv[2]
d = json.load(open(a + "/access-port.device.json"))
port = next(c for c in d["components"] if c["id"] == "b")["boxes"][1]
port["min"], port["max"] = [15, -4, 5], [19, 4, 8]
port["access"] = {"dir": [0, 0, -1], "clearance": 1.0, "reach": 0.5}
json.dump(d, open(t + "/floorport.device.json", "w"))
PY
expect "design: no valid design with a port that cannot be reached" 3 "^no valid design" -- \
  "$MOUNTWISE" design "$T/floorport.device.json" -o "$T/floorport.design.json" --time-limit 2 --seed 1
said=$("$MOUNTWISE" design "$T/floorport.device.json" -o "$T/floorport.design.json" --time-limit 2 --seed 1 2>&1)
missing=0
while IFS= read -r line; do
  [ -z "$line" ] && continue
  grep -qF -- "$line" <<<"$said" || { echo "FAIL design does not name: $line"; missing=1; }
done < <("$MOUNTWISE" check "$T/floorport.device.json" "$T/floorport.design.json" | grep -E "^ *access:" | sed 's/^ *//')
[ $missing = 0 ] && pass=$((pass + 1)) || fails=$((fails + 1))

# export (issues 11, 12, 14): the printability report, the access openings' rays, a keep-out device.
if "$MOUNTWISE" export 2>&1 | grep -q "needs CGAL"; then
  echo "SKIP export: this build has no mw_export"
else
  expect "export distance meter: printability" 0 "^  enclosure +open side up .* support +[0-9.]+ mm\^2" -- \
    "$MOUNTWISE" export "$A/example.device.json" "$A/example.design.json" --out "$T/exp-meter"
  expect "export distance meter: access rays" 0 "^access: 9 port\(s\) open to the outside, [0-9]+ rays cast from the port faces, 0 blocked" -- \
    "$MOUNTWISE" export "$A/example.device.json" "$A/example.design.json" --out "$T/exp-meter"
  expect "export keep-out L" 0 "wrote .*/print.3mf" -- \
    "$MOUNTWISE" export "$A/keepout-l.device.json" "$A/keepout-l.design.json" --out "$T/exp-l"
  expect "export bad access margin" 2 "--access-margin" -- \
    "$MOUNTWISE" export "$A/keepout-l.device.json" "$A/keepout-l.design.json" --out "$T/exp-l" --access-margin -1
fi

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
  skipped=1
fi

# check --strict (maker-ready, issue 15): a block 10 mm under the lid rattles; filling the height it
# is held. Plain check stays the spec's verdict on both.
"${MW_PYTHON:-python3}" - "$T" <<'PY'
import json, sys
t = sys.argv[1]
for name, h in (("rattle", 36), ("wedged", 46)):
    dev = {"format": "device/1", "name": name,
           "enclosure": {"hull": [[x, y, z] for x in (0, 100) for y in (0, 80) for z in (0, 50)],
                         "wall_thickness": 2, "lids": [[0, 0, 1]]}, "margin": 1,
           "components": [{"id": "block", "boxes": [{"min": [0, 0, 0], "max": [96, 76, h]}], "mount": False,
                           "rotations": "none"}]}
    des = {"format": "design/1", "device": name, "mounts": [],
           "placements": [{"id": "block", "position": [2, 2, 2], "rotation": [[1, 0, 0], [0, 1, 0], [0, 0, 1]],
                           "path": [[2, 2, 60], [2, 2, 2]]}]}
    json.dump(dev, open(f"{t}/{name}.device.json", "w"))
    json.dump(des, open(f"{t}/{name}.design.json", "w"))
PY
expect "plain check of a rattling design" 0 "^VALID" -- "$MOUNTWISE" check "$T/rattle.device.json" "$T/rattle.design.json"
expect "strict check of a rattling design" 1 "NOT MAKER-READY \(immobilization\)" -- "$MOUNTWISE" check "$T/rattle.device.json" "$T/rattle.design.json" --strict
expect "strict names the loose part" 1 "immobilization: block can rattle" -- "$MOUNTWISE" check "$T/rattle.device.json" "$T/rattle.design.json" --strict
expect "strict --json counts" 1 '"loose": 1' -- "$MOUNTWISE" check "$T/rattle.device.json" "$T/rattle.design.json" --strict --json
expect "strict check of the wedged design" 0 "^MAKER-READY" -- "$MOUNTWISE" check "$T/wedged.device.json" "$T/wedged.design.json" --strict
expect "strict --json maker_ready" 0 '"maker_ready": true' -- "$MOUNTWISE" check "$T/wedged.device.json" "$T/wedged.design.json" --strict --json
expect "strict refuses tool access off" 2 "--tool-access" -- "$MOUNTWISE" check "$T/wedged.device.json" "$T/wedged.design.json" --strict --tool-access off
# design --strict on a block that nothing can wedge (36 mm tall in a 46 mm cavity, no mount): the
# search ends spec-valid (exit 0), writes it, and says which requirement failed.
expect "design --strict, not reachable" 0 "NOT maker-ready.*" -- "$MOUNTWISE" design "$T/rattle.device.json" -o "$T/rattle.strict.json" --strict --seed 1 --from "$T/rattle.design.json"
grep -q '"maker_ready": false' "$T/rattle.strict.json" && grep -q '"maker_failed": "immobilization: block can' "$T/rattle.strict.json" && pass=$((pass + 1)) || { echo "FAIL design --strict: stats lack maker_ready false and what failed"; fails=$((fails + 1)); }
expect "design --strict, reachable" 0 "^maker-ready design" -- "$MOUNTWISE" design "$A/maker-console.json" -o "$T/console.strict.json" --strict --seed 1 --threads 1

echo "cli tests: $pass passed, $fails failed"
[ "$fails" = 0 ] || exit 1
[ -z "${skipped:-}" ] || exit 77 # ctest: skipped (the agreement with the shared checker did not run)
