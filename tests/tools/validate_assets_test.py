#!/usr/bin/env python3
"""tools/validate_assets.py catches each kind of bad library data: a copy of the components (with
one enclosure, to keep it quick) with one fault at a time must fail with a message naming the
field; the copy without a fault must pass. (ctest's "assets" test runs it on all of assets/.)
Usage: validate_assets_test.py ASSETS_DIR. Exit 77 without numpy (the validator needs it)."""
import copy, json, os, shutil, subprocess, sys, tempfile

try:
    import numpy  # noqa: F401  (the validator's only dependency)
except ImportError:
    print("SKIP: needs numpy")
    sys.exit(77)

HERE = os.path.dirname(os.path.abspath(__file__))
TOOL = os.path.join(HERE, "..", "..", "tools", "validate_assets.py")
assets = sys.argv[1]


def run(d):
    r = subprocess.run([sys.executable, TOOL, d], capture_output=True, text=True)
    return r.returncode, r.stdout + r.stderr


def box(c, name):
    return next(b for b in c["boxes"] if b.get("name") == name)


# (file, change, expected text in a PROBLEM line)
CASES = [
    ("arduino_uno", lambda c: box(c, "USB-B socket")["access"].update(dir=[-1, 1, 0]), "six axis directions"),
    ("arduino_uno", lambda c: box(c, "USB-B socket")["access"].update(dir=[0, 0, 0]), "six axis directions"),
    ("arduino_uno", lambda c: box(c, "USB-B socket")["access"].update(clearance=-1), "access.clearance: must be a finite"),
    ("arduino_uno", lambda c: box(c, "DC barrel jack")["access"].update(reach="far"), "access.reach: must be a finite"),
    ("arduino_uno", lambda c: box(c, "DC barrel jack")["access"].pop("reach"), "states its clearance and reach"),
    ("arduino_uno", lambda c: c["boxes"][0].update(access={"dir": [0, 0, 1]}), "only a box with \"role\": \"port\""),
    ("arduino_uno", lambda c: box(c, "USB-B socket").update(access=[-1, 0, 0]), "access: expected an object"),
    ("arduino_uno", lambda c: box(c, "USB-B socket")["access"].update(side=1), "unknown key 'side'"),
    ("arduino_uno", lambda c: box(c, "USB-B socket").pop("name"), "a port box needs a \"name\""),
    ("arduino_uno", lambda c: box(c, "USB-B socket").update(name=7), "name: must be a non-empty string"),
    ("arduino_uno", lambda c: c.update(mass_g=0), "'mass_g' must be a positive number"),
    ("arduino_uno", lambda c: c.pop("mass_g"), "'mass_g' must be a positive number"),
    ("arduino_uno", lambda c: c.update(mass_g=float("nan")), "'mass_g' must be a positive number"),
    # A face behind the part's own body: the USB box shortened to end inside the board.
    ("arduino_uno", lambda c: box(c, "USB-B socket").update(min=[-30.0, 5.43, 1.6]), "behind the part's own boxes[0]"),
]

def copy_assets(dst):
    shutil.copytree(os.path.join(assets, "components"), os.path.join(dst, "components"))
    os.makedirs(os.path.join(dst, "enclosures"))
    os.makedirs(os.path.join(dst, "devices"))
    shutil.copy(os.path.join(assets, "enclosures", "box_140x100x60.json"), os.path.join(dst, "enclosures"))


fails = 0
with tempfile.TemporaryDirectory() as tmp:
    clean = os.path.join(tmp, "clean")
    copy_assets(clean)
    rc, out = run(clean)
    if rc != 0:
        print("FAIL: the library parts do not validate\n" + out[-2000:])
        fails += 1
    for i, (part, change, want) in enumerate(CASES):
        d = os.path.join(tmp, f"case{i}")
        copy_assets(d)
        p = os.path.join(d, "components", part + ".json")
        c = json.load(open(p))
        change(c)
        with open(p, "w") as f:
            f.write(json.dumps(c, allow_nan=True))
        rc, out = run(d)
        lines = [l for l in out.splitlines() if l.startswith("PROBLEM") and want in l]
        if rc != 1 or not lines:
            print(f"FAIL case {i} ({want}): exit {rc}\n" +
                  "\n".join(l for l in out.splitlines() if l.startswith("PROBLEM"))[:1500])
            fails += 1
        shutil.rmtree(d)
print(f"validate_assets: {len(CASES) + 1 - fails} of {len(CASES) + 1} cases pass")
sys.exit(1 if fails else 0)
