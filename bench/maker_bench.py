#!/usr/bin/env python3
"""Benchmark of maker-ready automatic design (issue 15): `design --strict` against plain `design`.

For every device and seed, runs both on one thread (CPU clock, --cpu-clock; --no-balance: the
time compared is the time to a valid design, not the centre-of-mass refiner's 30 s after it), then
  - ../shared/tools/verify_design.py on each written design (a "valid" counts only when it agrees),
  - `mountwise check --strict --json` on each for the counts: loose parts (rattle or fall) and
    tool access problems (the "warnings" a maker would see).
Prints per device: maker-ready rate of --strict, median CPU seconds of each and their ratio, and
the warning counts (median and total) before (plain) and after (--strict). Writes a CSV and a
Markdown table into --out. Reports figures only; nothing here passes or fails.
The shipped examples come from assets/devices/, the access robots (NAME-access) from
../shared/devices/ when it is there. Each run also has a wall-clock cap (--wall-cap, default
3 x the time limit + 60 s: the machine is shared) and the load (`uptime`) is printed before and after.

  maker_bench.py [--mountwise build/app/mountwise] [--seeds 3] [--time-limit 120] [DEVICE...]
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
DEFAULT_DEVICES = ["maker-console", "maker-owl", "maker-weather-station", "crusher", "chirpy", "clumsy",
                   "crusher-access", "chirpy-access", "clumsy-access"]


def strict_counts(args, device, design):
    r = subprocess.run([args.mountwise, "check", device, design, "--strict", "--json"], stdout=subprocess.PIPE,
                       stderr=subprocess.DEVNULL, text=True)
    try:
        o = json.loads(r.stdout)
    except ValueError:
        return None
    c = o.get("counts", {})
    return {"maker_ready": bool(o.get("maker_ready")), "loose": c.get("loose", -1),
            "tool": c.get("tool_access", -1), "failed": ",".join(o.get("failed", []))}


def run_one(args, device, seed, strict):
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "design.json")
        cmd = [args.mountwise, "design", device, "-o", out, "--seed", str(seed), "--time-limit",
               str(args.time_limit), "--threads", "1", "--quiet", "--cpu-clock", "--no-balance"] + (["--strict"] if strict else [])
        try:
            rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL,
                                timeout=args.wall_cap or 3 * args.time_limit + 60).returncode
        except subprocess.TimeoutExpired:
            rc = "wall-cap"
        row = {"device": os.path.basename(device)[:-5], "seed": seed, "mode": "strict" if strict else "plain",
               "exit": rc, "verified": False, "seconds": None, "maker_ready": False, "loose": -1, "tool": -1,
               "failed": ""}
        if not os.path.exists(out):
            return row
        with open(out) as f:
            row["seconds"] = float(json.load(f).get("stats", {}).get("seconds", 0.0))
        v = subprocess.run([sys.executable, args.verifier, device, out], stdout=subprocess.DEVNULL,
                           stderr=subprocess.DEVNULL)
        row["verified"] = v.returncode == 0
        if rc == 0 and not row["verified"]:
            print(f"  !! {row['device']} seed {seed} ({row['mode']}): mountwise said valid, the verifier disagrees",
                  file=sys.stderr)
        c = strict_counts(args, device, out)
        if c:
            row.update(c)
        return row


def med(xs):
    xs = [x for x in xs if x is not None]
    return statistics.median(xs) if xs else float("nan")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("devices", nargs="*")
    ap.add_argument("--mountwise", default=os.path.join(ROOT, "build", "app", "mountwise"))
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--seeds", type=int, default=3)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=120)
    ap.add_argument("--wall-cap", type=float, default=0, help="wall seconds per run (0: 3 x limit + 60)")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    args = ap.parse_args()
    if not os.path.exists(args.verifier):
        print(f"maker_bench: the shared checker {args.verifier} is missing; validity cannot be verified",
              file=sys.stderr)
        return 77
    names = args.devices or DEFAULT_DEVICES
    def resolve(n):
        if n.endswith(".json"):
            return n
        shared = os.path.join(SHARED, "devices", n + ".json")
        if n.endswith("-access") and os.path.exists(shared):
            return shared
        return os.path.join(ROOT, "assets", "devices", n + ".json")
    devices = [resolve(n) for n in names]
    load0 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
    print("load before:", load0, flush=True)
    os.makedirs(args.out, exist_ok=True)
    rows = []
    for d in devices:
        for seed in range(args.first_seed, args.first_seed + args.seeds):
            for strict in (False, True):
                r = run_one(args, d, seed, strict)
                rows.append(r)
                print(f"{r['device']:22s} seed {seed:2d} {r['mode']:6s} exit {r['exit']} verified {int(r['verified'])} "
                      f"{r['seconds'] if r['seconds'] is not None else float('nan'):7.2f} s  maker-ready "
                      f"{int(r['maker_ready'])}  loose {r['loose']} tool {r['tool']} {r['failed']}", flush=True)
    with open(os.path.join(args.out, "maker_bench.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    lines = ["| device | plain: valid | plain: median s | plain: loose+tool (total) | strict: valid | "
             "strict: maker-ready | strict: median s | ratio | strict: loose+tool (total) |",
             "|---|---|---|---|---|---|---|---|---|"]
    for d in devices:
        name = os.path.basename(d)[:-5]
        p = [r for r in rows if r["device"] == name and r["mode"] == "plain"]
        s = [r for r in rows if r["device"] == name and r["mode"] == "strict"]
        pv = [r for r in p if r["verified"]]
        sv = [r for r in s if r["verified"]]
        sr = [r for r in sv if r["maker_ready"]]
        pt, st = med([r["seconds"] for r in pv]), med([r["seconds"] for r in sr])
        warn = lambda rs: sum(max(0, r["loose"]) + max(0, r["tool"]) for r in rs)
        lines.append(f"| {name} | {len(pv)}/{len(p)} | {pt:.2f} | {warn(pv)} | {len(sv)}/{len(s)} | "
                     f"{len(sr)}/{len(s)} | {st:.2f} | {st / pt if pt > 0 else float('nan'):.2f} | {warn(sv)} |")
    load1 = subprocess.run(["uptime"], stdout=subprocess.PIPE, text=True).stdout.strip()
    lines += ["", f"load before: `{load0}`", f"load after: `{load1}`"]
    not_ready = [r for r in rows if r["mode"] == "strict" and r["verified"] and not r["maker_ready"]]
    for r in not_ready:
        lines.append(f"- {r['device']} seed {r['seed']}: spec-valid, not maker-ready ({r['failed']}; "
                     f"loose {r['loose']}, tool {r['tool']})")
    table = "\n".join(lines)
    print(table)
    with open(os.path.join(args.out, "maker_bench.md"), "w") as f:
        f.write(table + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
