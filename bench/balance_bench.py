#!/usr/bin/env python3
"""Benchmark of the balance refiner (issue 13, centre of mass): the goal distance it reaches on a
device with a "balance" goal, against plain valid designs of the same seeds (refiner off).

For each seed: `mountwise design --no-balance` (the plain design) and `mountwise design` (the
optimizer, then the refiner), each written design accepted by ../shared/tools/verify_design.py,
and its centre of mass and goal distance read back with `mountwise check --json`. Prints a table
per seed and the medians; the baseline is the median of the plain designs measured in this run.

  balance_bench.py [--mountwise build/app/mountwise] [--device assets/devices/clumsy.json]
                   [--seeds 10] [--time-limit 120] [--balance-moves N] [--csv OUT]
"""
import argparse
import csv
import json
import os
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(ROOT, "..", "shared")


def design(args, out, seed, balance):
    cmd = [args.mountwise, "design", args.device, "-o", out, "--seed", str(seed), "--time-limit",
           str(args.time_limit), "--cpu-clock"]
    if balance:
        if args.balance_moves is not None:
            cmd += ["--balance-moves", str(args.balance_moves)]
    else:
        cmd += ["--no-balance"]
    p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    return p.returncode, p.stderr


def measure(args, out):
    """verify_design.py's verdict and `check --json`'s centre of mass and goal distance."""
    v = subprocess.run([sys.executable, args.verifier, args.device, out], stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    c = subprocess.run([args.mountwise, "check", args.device, out, "--json"], stdout=subprocess.PIPE,
                       stderr=subprocess.PIPE, text=True)
    rep = json.loads(c.stdout)
    with open(out) as f:
        stats = json.load(f)["stats"]
    return {
        "verified": v.returncode == 0,
        "ours_valid": rep["valid"],
        "distance": rep["balance"]["distance"],
        "com": rep["center_of_mass"]["position"],
        "mass": rep["center_of_mass"]["mass_g"],
        "seconds": stats.get("seconds", 0.0),
        "verifier_tail": v.stdout[-600:],
    }


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mountwise", default=os.path.join(ROOT, "build", "app", "mountwise"))
    ap.add_argument("--device", default=os.path.join(ROOT, "assets", "devices", "clumsy.json"))
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--seeds", type=int, default=10)
    ap.add_argument("--time-limit", type=float, default=120)
    ap.add_argument("--balance-moves", type=int, default=None, help="refiner budget (default: the CLI's)")
    ap.add_argument("--csv", default=os.path.join(ROOT, "build", "bench", "balance_bench.csv"))
    args = ap.parse_args()
    if not os.path.exists(args.verifier):
        sys.exit(f"the shared checker {args.verifier} is missing: this benchmark needs it")

    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, args.seeds + 1):
            row = {"seed": seed}
            for kind, balance in (("plain", False), ("refined", True)):
                out = os.path.join(tmp, f"{kind}-{seed}.json")
                rc, err = design(args, out, seed, balance)
                row[f"{kind}_exit"] = rc
                if not os.path.exists(out):
                    row[f"{kind}_verified"] = False
                    continue
                m = measure(args, out)
                if rc == 0 and not m["verified"]:
                    print(f"  !! seed {seed} {kind}: mountwise said valid, the verifier disagrees:\n"
                          f"{m['verifier_tail']}", file=sys.stderr)
                row[f"{kind}_verified"] = m["verified"] and rc == 0
                row[f"{kind}_distance"] = round(m["distance"], 3)
                row[f"{kind}_com"] = " ".join(f"{x:.1f}" for x in m["com"])
                row[f"{kind}_seconds"] = m["seconds"]
                row["mass_g"] = round(m["mass"], 1)
                if balance:
                    line = [l for l in err.splitlines() if l.startswith("balance:")]
                    row["refiner"] = line[-1] if line else ""
            rows.append(row)
            print(f"  seed {seed}: plain {row.get('plain_distance', '-')} mm "
                  f"({'verified' if row.get('plain_verified') else 'NOT verified'}), refined "
                  f"{row.get('refined_distance', '-')} mm "
                  f"({'verified' if row.get('refined_verified') else 'NOT verified'})", flush=True)

    plain = [r["plain_distance"] for r in rows if r.get("plain_verified")]
    refined = [r["refined_distance"] for r in rows if r.get("refined_verified")]
    print()
    print("| seed | plain: goal distance mm | plain: centre of mass mm | refined: goal distance mm | "
          "refined: centre of mass mm | refined / plain | job s (CPU) |")
    print("|---|---|---|---|---|---|---|")
    for r in rows:
        ratio = (r["refined_distance"] / r["plain_distance"]
                 if r.get("plain_verified") and r.get("refined_verified") else None)
        print(f"| {r['seed']} | {r.get('plain_distance', '-')} | {r.get('plain_com', '-')} | "
              f"{r.get('refined_distance', '-')} | {r.get('refined_com', '-')} | "
              f"{'-' if ratio is None else f'{ratio:.3f}'} | {r.get('refined_seconds', '-')} |")
    print()
    print(f"valid (verified): plain {len(plain)}/{len(rows)}, refined {len(refined)}/{len(rows)}")
    if plain and refined:
        base = statistics.median(plain)
        print(f"median goal distance: plain {base:.2f} mm, refined {statistics.median(refined):.2f} mm "
              f"(median over seeds, ratio {statistics.median(refined) / base:.3f} of the plain median); "
              f"best refined {min(refined):.2f} mm, worst {max(refined):.2f} mm")
        print(f"refined designs below the plain median: {sum(1 for d in refined if d < base)}/{len(refined)}")
    os.makedirs(os.path.dirname(args.csv), exist_ok=True)
    with open(args.csv, "w", newline="") as f:
        keys = sorted({k for r in rows for k in r})
        w = csv.DictWriter(f, fieldnames=keys)
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {args.csv}")


if __name__ == "__main__":
    main()
