#!/usr/bin/env python3
"""Benchmark of the balance goal (issue 13, centre of mass): how far the centre of mass moves with
and without the goal, on the paper's three robots.

For each device and seed: `mountwise design --no-balance` (the plain design: the optimizer alone)
and `mountwise design` (the optimizer, then the balance refiner), the same seed. Every written
design is confirmed by ../shared/tools/verify_design.py against the device WITHOUT the extension
keys (the shared robot file when it exists), and its centre of mass and goal distance are read back
with `mountwise check --json`. Reported per device: the goal distance of both (medians; the baseline
is the plain median of this run), the centre of mass of both, how far the refiner moved it (same
seed) and how much lower it went, and the CPU seconds of each run (getrusage of the child, robust on
a shared machine). The load average is printed at the start and the end.

A robot whose file has no "balance" key gets the bench's default goal, written into a temporary
copy: low and centred over the floor, i.e. target = (centre x, centre y, floor z) of the inner
volume's bounds, axes [1, 1, 1], weight 1. clumsy keeps its own goal (assets/devices/clumsy.json).

  balance_bench.py [--mountwise build/app/mountwise] [--devices clumsy,crusher,chirpy]
                   [--seeds 10] [--time-limit 120] [--balance-moves N] [--csv OUT]
"""
import argparse
import csv
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(ROOT, "..", "shared")


def child_cpu():
    r = resource.getrusage(resource.RUSAGE_CHILDREN)
    return r.ru_utime + r.ru_stime


def load():
    return "load average %.2f, %.2f, %.2f" % os.getloadavg()


def with_goal(device_path, tmp):
    """(device for the program, device for the verifier, goal text): a copy with the default goal
    when the robot has none; the verifier always gets the file without extension keys."""
    with open(device_path) as f:
        dev = json.load(f)
    name = os.path.splitext(os.path.basename(device_path))[0]
    shared = os.path.join(SHARED, "devices", name + ".json")
    plain_file = shared if os.path.exists(shared) else device_path
    if "balance" in dev:
        b = dev["balance"]
        return device_path, plain_file, f"own: target {b['target']}, axes {b.get('axes', [1, 1, 1])}"
    hull = dev["enclosure"]["hull"]
    t = dev["enclosure"]["wall_thickness"]
    lo = [min(p[a] for p in hull) for a in range(3)]
    hi = [max(p[a] for p in hull) for a in range(3)]
    target = [round(0.5 * (lo[0] + hi[0]), 3), round(0.5 * (lo[1] + hi[1]), 3), round(lo[2] + t, 3)]
    dev["balance"] = {"target": target, "axes": [1, 1, 1], "weight": 1}
    out = os.path.join(tmp, name + "-goal.json")
    with open(out, "w") as f:
        json.dump(dev, f)
    return out, plain_file, f"bench default (low, centred): target {target}, axes [1, 1, 1]"


def design(args, device, out, seed, balance):
    cmd = [args.mountwise, "design", device, "-o", out, "--seed", str(seed), "--time-limit",
           str(args.time_limit), "--cpu-clock"]
    if balance:
        cmd += ["--balance-time", str(args.balance_time)]
        if args.balance_moves is not None:
            cmd += ["--balance-moves", str(args.balance_moves)]
    else:
        cmd += ["--no-balance"]
    before = child_cpu()
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stderr, child_cpu() - before


def measure(args, device, plain_device, out):
    """verify_design.py's verdict (on the device without extension keys) and `check --json`."""
    v = subprocess.run([sys.executable, args.verifier, plain_device, out], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    c = subprocess.run([args.mountwise, "check", device, out, "--json"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    rep = json.loads(c.stdout)
    return {
        "verified": v.returncode == 0,
        "ours_valid": rep["valid"],
        "distance": rep["balance"]["distance"],
        "com": rep["center_of_mass"]["position"],
        "mass": rep["center_of_mass"]["mass_g"],
        "estimated": rep["center_of_mass"]["estimated"],
        "verifier_tail": v.stdout[-600:],
    }


def run_device(args, name, tmp):
    path = name if name.endswith(".json") else os.path.join(ROOT, "assets", "devices", name + ".json")
    device, plain_device, goal = with_goal(path, tmp)
    label = os.path.splitext(os.path.basename(path))[0]
    print(f"## {label}: goal {goal}; verified against {os.path.relpath(plain_device, ROOT)}", flush=True)
    rows = []
    for seed in range(1, args.seeds + 1):
        row = {"device": label, "seed": seed}
        for kind, balance in (("plain", False), ("refined", True)):
            out = os.path.join(tmp, f"{label}-{kind}-{seed}.json")
            rc, err, cpu = design(args, device, out, seed, balance)
            row[f"{kind}_exit"] = rc
            row[f"{kind}_cpu_s"] = round(cpu, 2)
            if not os.path.exists(out):
                row[f"{kind}_verified"] = False
                continue
            m = measure(args, device, plain_device, out)
            if rc == 0 and not m["verified"]:
                print(f"  !! {label} seed {seed} {kind}: mountwise said valid, the verifier disagrees:\n"
                      f"{m['verifier_tail']}", file=sys.stderr)
            row[f"{kind}_verified"] = m["verified"] and rc == 0 and m["ours_valid"]
            row[f"{kind}_distance"] = round(m["distance"], 3)
            row[f"{kind}_com"] = [round(x, 2) for x in m["com"]]
            row["mass_g"] = round(m["mass"], 1)
            row["estimated"] = len(m["estimated"])
            if balance:
                line = [l for l in err.splitlines() if l.startswith("balance:")]
                row["refiner"] = line[-1] if line else ""
        if row.get("plain_verified") and row.get("refined_verified"):
            a, b = row["plain_com"], row["refined_com"]
            row["shift_mm"] = round(sum((x - y) ** 2 for x, y in zip(a, b)) ** 0.5, 2)
            row["drop_z_mm"] = round(a[2] - b[2], 2)
        rows.append(row)
        print(f"  seed {seed}: plain {row.get('plain_distance', '-')} mm "
              f"({'verified' if row.get('plain_verified') else 'NOT verified'}), refined "
              f"{row.get('refined_distance', '-')} mm "
              f"({'verified' if row.get('refined_verified') else 'NOT verified'}), "
              f"centre moved {row.get('shift_mm', '-')} mm", flush=True)
    return label, goal, rows


def report(label, goal, rows):
    print()
    print(f"### {label} ({goal})")
    print()
    print("| seed | plain: goal distance mm | plain: centre of mass mm | refined: goal distance mm | "
          "refined: centre of mass mm | centre moved mm | lower by mm | CPU s plain / refined |")
    print("|---|---|---|---|---|---|---|---|")
    fmt = lambda c: "-" if c is None else "(" + ", ".join(f"{x:.1f}" for x in c) + ")"
    for r in rows:
        print(f"| {r['seed']} | {r.get('plain_distance', '-')} | {fmt(r.get('plain_com'))} | "
              f"{r.get('refined_distance', '-')} | {fmt(r.get('refined_com'))} | {r.get('shift_mm', '-')} | "
              f"{r.get('drop_z_mm', '-')} | {r.get('plain_cpu_s', '-')} / {r.get('refined_cpu_s', '-')} |")
    plain = [r["plain_distance"] for r in rows if r.get("plain_verified")]
    refined = [r["refined_distance"] for r in rows if r.get("refined_verified")]
    both = [r for r in rows if "shift_mm" in r]
    print()
    print(f"valid (verified): plain {len(plain)}/{len(rows)}, refined {len(refined)}/{len(rows)}; "
          f"mass {rows[0].get('mass_g', '-')} g, {rows[0].get('estimated', '-')} part(s) estimated from volume")
    if plain and refined:
        base = statistics.median(plain)
        print(f"median goal distance: plain {base:.2f} mm, refined {statistics.median(refined):.2f} mm "
              f"(ratio {statistics.median(refined) / base:.3f}); best refined {min(refined):.2f} mm, "
              f"worst {max(refined):.2f} mm; refined below the plain median: "
              f"{sum(1 for d in refined if d < base)}/{len(refined)}")
    if both:
        print(f"centre of mass moved by the goal (same seed): median {statistics.median(r['shift_mm'] for r in both):.2f} mm, "
              f"lower by a median {statistics.median(r['drop_z_mm'] for r in both):.2f} mm; CPU s median "
              f"plain {statistics.median(r['plain_cpu_s'] for r in both):.2f}, "
              f"refined {statistics.median(r['refined_cpu_s'] for r in both):.2f}")
    return plain, refined


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mountwise", default=os.path.join(ROOT, "build", "app", "mountwise"))
    ap.add_argument("--devices", default="clumsy,crusher,chirpy",
                    help="names in assets/devices or paths (default: the paper's three robots)")
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=120)
    ap.add_argument("--balance-moves", type=int, default=None, help="refiner budget (default: the CLI's)")
    ap.add_argument("--balance-time", type=float, default=300,
                    help="refiner safety stop, s (default 300, so that the move budget decides)")
    ap.add_argument("--csv", default=os.path.join(ROOT, "build", "bench", "balance_bench.csv"))
    args = ap.parse_args()
    if not os.path.exists(args.verifier):
        sys.exit(f"the shared checker {args.verifier} is missing: this benchmark needs it")

    print("command: " + " ".join([os.path.relpath(sys.argv[0], ROOT)] + sys.argv[1:]))
    print(f"start: {time.strftime('%Y-%m-%d %H:%M:%S')}, {load()}", flush=True)
    all_rows = []
    results = []
    with tempfile.TemporaryDirectory() as tmp:
        for name in args.devices.split(","):
            label, goal, rows = run_device(args, name, tmp)
            results.append((label, goal, rows))
            all_rows += rows
    for label, goal, rows in results:
        report(label, goal, rows)
    print()
    print(f"end: {time.strftime('%Y-%m-%d %H:%M:%S')}, {load()}")
    os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        keys = sorted({k for r in all_rows for k in r})
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(all_rows)
    print(f"wrote {args.csv}")
    bad = [r for r in all_rows for k in ("plain", "refined") if r.get(f"{k}_exit") == 0 and not r.get(f"{k}_verified")]
    if bad:
        sys.exit("a design mountwise called valid was refused by the verifier (see above)")


if __name__ == "__main__":
    main()
