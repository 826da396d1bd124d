#!/usr/bin/env python3
"""Benchmark of `mountwise design`: success rate, time to a valid design, cost evaluations.

Every "valid" counts only after ../shared/tools/verify_design.py accepts the written design.
Prints a table, writes a CSV and (with matplotlib) a PNG into --out.

  design_bench.py --mountwise build/app/mountwise suite  [--seeds 10] [--time-limit 120] [--variant ARGS]...
  design_bench.py ... table2  [--seeds 5]        # Table 2 ablations on crusher + incremental on clumsy
  design_bench.py ... sweep   [--time-limit 60]  # Fig. 12: largest fill ratio per part count
  design_bench.py ... shapes  [--n 8 --fill 0.2 --scenes 1]  # L and U scenes (keep-outs) beside convex twins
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


def run_one(args, device, method, seed, time_limit, extra=()):
    """Runs design once; returns a result row (exit code, verified validity, time, evaluations)."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "design.json")
        cmd = [args.mountwise, "design", device, "-o", out, "--seed", str(seed), "--time-limit",
               str(time_limit), "--threads", str(args.threads), "--method", method, "--quiet", *extra] + (["--cpu-clock"] if args.clock == "cpu" else [])
        t0 = time.monotonic()
        ru0 = resource.getrusage(resource.RUSAGE_CHILDREN)
        rc = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True).returncode
        ru1 = resource.getrusage(resource.RUSAGE_CHILDREN)
        wall = time.monotonic() - t0
        # CPU seconds are what one core spends; on a shared machine wall time overstates it.
        cpu = (ru1.ru_utime - ru0.ru_utime) + (ru1.ru_stime - ru0.ru_stime)
        verified = False
        seconds = wall
        evaluations = 0
        if os.path.exists(out):
            with open(out) as f:
                stats = json.load(f).get("stats", {})
            seconds = float(stats.get("seconds", wall))
            evaluations = int(stats.get("evaluations", 0))
            v = subprocess.run([sys.executable, args.verifier, device, out], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
            verified = v.returncode == 0
            if rc == 0 and not verified:
                print(f"  !! {os.path.basename(device)} seed {seed}: mountwise said valid, the verifier "
                      f"disagrees:\n{v.stdout[-800:]}", file=sys.stderr)
        return {"device": os.path.basename(device).replace(".json", ""), "method": " ".join((method,) + tuple(extra)),
                "seed": seed, "exit": rc, "claimed_valid": rc == 0, "verified": verified,
                "seconds": round(cpu if args.clock == "cpu" else seconds, 3), "job_seconds": round(seconds, 3),
                "cpu": round(cpu, 3), "wall": round(wall, 3), "evaluations": evaluations}


def summarize(rows, key=("device", "method")):
    groups = {}
    for r in rows:
        groups.setdefault(tuple(r[k] for k in key), []).append(r)
    out = []
    for k, rs in groups.items():
        ok = [r for r in rs if r["verified"]]
        times = [r["seconds"] for r in ok]
        out.append({
            **dict(zip(key, k)), "runs": len(rs), "valid": len(ok),
            "disagreements": sum(1 for r in rs if r["claimed_valid"] != r["verified"]),
            "median_s": statistics.median(times) if times else None,
            "max_s": max(times) if times else None,
            "mean_s": statistics.mean(times) if times else None,
            "median_evals": statistics.median([r["evaluations"] for r in ok]) if ok else None,
        })
    return out


def fmt(x, nd=2):
    return "-" if x is None else (f"{x:.{nd}f}" if isinstance(x, float) else str(x))


def print_table(summary):
    print(f"{'device':<18} {'method':<26} {'valid':>7} {'median s':>9} {'max s':>8} {'mean s':>8} "
          f"{'median evals':>13} {'disagree':>8}")
    for s in summary:
        print(f"{s['device']:<18} {s['method']:<26} {s['valid']:>3}/{s['runs']:<3} {fmt(s['median_s']):>9} "
              f"{fmt(s['max_s']):>8} {fmt(s['mean_s']):>8} {fmt(s['median_evals'], 0):>13} "
              f"{s['disagreements']:>8}")


def write_csv(path, rows):
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print(f"wrote {path}")


def plot(path, title, summary, label_key):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib not found: no PNG written")
        return
    fig, ax = plt.subplots(figsize=(8, 4))
    labels = [f"{s['device']}\n{s['method']}" if label_key == "both" else s[label_key] for s in summary]
    meds = [s["median_s"] or 0 for s in summary]
    maxs = [s["max_s"] or 0 for s in summary]
    xs = range(len(summary))
    ax.bar(xs, meds, label="median s")
    ax.scatter(xs, maxs, color="k", marker="_", s=400, label="max s")
    for x, s in zip(xs, summary):
        ax.text(x, (s["max_s"] or 0) * 1.02 + 0.1, f"{s['valid']}/{s['runs']}", ha="center", fontsize=8)
    ax.set_xticks(list(xs))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("seconds to a verified valid design")
    ax.set_title(title)
    ax.legend()
    fig.tight_layout()
    fig.savefig(path, dpi=120)
    print(f"wrote {path}")


def cmd_suite(args):
    devices = args.devices or ["crusher", "chirpy", "clumsy"]
    rows = []
    for d in devices:
        path = d if d.endswith(".json") else os.path.join(SHARED, "devices", d + ".json")
        for m in args.methods.split(","):
            for variant in args.variant or [""]:
                extra = tuple(variant.split())
                for seed in range(1, args.seeds + 1):
                    r = run_one(args, path, m, seed, args.time_limit, extra)
                    print(f"  {r['device']} {r['method']} seed {seed}: exit {r['exit']} verified {r['verified']} "
                          f"{r['seconds']:.2f} s", flush=True)
                    rows.append(r)
    summary = summarize(rows)
    print_table(summary)
    write_csv(os.path.join(args.out, "design_runs.csv"), rows)
    write_csv(os.path.join(args.out, "design_summary.csv"), summary)
    plot(os.path.join(args.out, "design_bench.png"), "mountwise design (verified by verify_design.py)",
         summary, "both")


def cmd_table2(args):
    rows = []
    dev = lambda name: os.path.join(SHARED, "devices", name + ".json")
    runs = [(dev(d), m, ()) for d in args.devices.split(",") for m in ("interleaved", "pt", "pt-bfgs", "bfgs")]
    runs += [(dev(d), "interleaved", ("--no-incremental",)) for d in args.incremental_devices.split(",")]
    for dev, m, extra in runs:
        for seed in range(1, args.seeds + 1):
            r = run_one(args, dev, m, seed, args.time_limit, extra)
            print(f"  {r['device']} {r['method']} seed {seed}: verified {r['verified']} {r['seconds']:.2f} s",
                  flush=True)
            rows.append(r)
    summary = summarize(rows)
    print("Table 2 (seed paper): success rate and time; failures count as the time limit in 'avg s (fail=limit)'")
    print_table(summary)
    for s in summary:
        rs = [r for r in rows if r["device"] == s["device"] and r["method"] == s["method"]]
        avg = statistics.mean([r["seconds"] if r["verified"] else args.time_limit for r in rs])
        print(f"  {s['device']:<10} {s['method']:<28} success {100.0 * s['valid'] / s['runs']:5.1f}%  "
              f"avg s (fail=limit) {avg:7.2f}")
    write_csv(os.path.join(args.out, "table2_runs.csv"), rows)
    write_csv(os.path.join(args.out, "table2_summary.csv"), summary)
    plot(os.path.join(args.out, "table2.png"), "Table 2 ablations", summary, "both")


def cmd_sweep(args):
    ns = [int(x) for x in args.ns.split(",")]
    fills = [float(x) for x in args.fills.split(",")]
    gen = os.path.join(SHARED, "tools", "gen_device.py")
    rows = []
    best = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in ns:
            best[n] = 0.0
            for fill in fills:
                ok_all = True
                for seed in range(1, args.seeds + 1):
                    dev = os.path.join(tmp, f"random-n{n}-f{int(round(fill * 100))}-s{seed}.json")
                    with open(dev, "w") as f:
                        subprocess.run([sys.executable, gen, "random", "--n", str(n), "--fill", str(fill),
                                        "--seed", str(seed)], stdout=f, check=True)
                    r = run_one(args, dev, args.method, 1, args.time_limit)
                    r.update({"n": n, "fill": fill, "scene_seed": seed})
                    rows.append(r)
                    print(f"  n={n} fill={fill:.2f} scene {seed}: verified {r['verified']} {r['seconds']:.2f} s",
                          flush=True)
                    ok_all &= r["verified"]
                if ok_all:
                    best[n] = fill
                elif not args.keep_going:
                    break
    print(f"Fig. 12 sweep: largest fill ratio with a verified valid design within {args.time_limit:g} s "
          f"(all {args.seeds} scene seeds)")
    print(f"{'n':>4} {'largest fill':>13}")
    for n in ns:
        print(f"{n:>4} {best[n]:>13.2f}")
    write_csv(os.path.join(args.out, "sweep_runs.csv"), rows)
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(ns, [best[n] for n in ns], "o-")
        ax.set_xlabel("components")
        ax.set_ylabel(f"largest fill ratio solved in {args.time_limit:g} s")
        ax.set_ylim(0, max(fills) * 1.1)
        ax.grid(True)
        fig.tight_layout()
        p = os.path.join(args.out, "sweep.png")
        fig.savefig(p, dpi=120)
        print(f"wrote {p}")
    except ImportError:
        print("matplotlib not found: no PNG written")


def cmd_shapes(args):
    """Concave scenes (tools/gen_shapes.py: an L and a U made with a keep-out) beside the convex scene
    of the same parts at the same usable fill ratio."""
    gen = os.path.join(ROOT, "tools", "gen_shapes.py")
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        for scene in range(1, args.scenes + 1):
            for shape in args.shapes.split(","):
                dev = os.path.join(tmp, f"{shape}-n{args.n}-f{int(round(args.fill * 100))}-s{scene}.json")
                with open(dev, "w") as f:
                    subprocess.run([sys.executable, gen, shape, "--n", str(args.n), "--fill", str(args.fill),
                                    "--seed", str(scene)], stdout=f, check=True)
                for seed in range(1, args.seeds + 1):
                    r = run_one(args, dev, args.method, seed, args.time_limit)
                    print(f"  {r['device']} seed {seed}: exit {r['exit']} verified {r['verified']} "
                          f"{r['seconds']:.2f} s", flush=True)
                    rows.append(r)
    summary = summarize(rows)
    print_table(summary)
    write_csv(os.path.join(args.out, "shapes_runs.csv"), rows)
    write_csv(os.path.join(args.out, "shapes_summary.csv"), summary)
    plot(os.path.join(args.out, "shapes.png"), "keep-outs: L and U beside convex (verified)", summary, "device")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mountwise", default=os.path.join(ROOT, "build", "app", "mountwise"))
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--clock", choices=["cpu", "wall"], default="cpu",
                    help="time reported: CPU seconds of the run (default; robust on a shared machine) "
                         "or the job's own wall-clock seconds")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    sub = ap.add_subparsers(dest="mode", required=True)
    s = sub.add_parser("suite")
    s.add_argument("devices", nargs="*")
    s.add_argument("--seeds", type=int, default=10)
    s.add_argument("--time-limit", type=float, default=120)
    s.add_argument("--methods", default="pt", help="comma-separated: pt, interleaved, pt-bfgs, bfgs")
    s.add_argument("--variant", action="append",
                   help='extra design arguments, one set per flag, each run as its own method: '
                        '--variant "" --variant "--plan-interval 0"')
    t = sub.add_parser("table2")
    t.add_argument("--seeds", type=int, default=5)
    t.add_argument("--time-limit", type=float, default=120)
    t.add_argument("--devices", default="crusher,chirpy,clumsy", help="devices for the four methods")
    t.add_argument("--incremental-devices", default="clumsy",
                   help="devices also run without the incremental heuristic")
    w = sub.add_parser("sweep")
    w.add_argument("--ns", default="4,8,12,16,24")
    w.add_argument("--fills", default="0.2,0.3,0.4,0.5,0.6")
    w.add_argument("--seeds", type=int, default=1, help="scenes per (n, fill)")
    w.add_argument("--time-limit", type=float, default=60)
    w.add_argument("--keep-going", action="store_true", help="try higher fills after a failure")
    w.add_argument("--method", default="pt")
    h = sub.add_parser("shapes")
    h.add_argument("--n", type=int, default=8)
    h.add_argument("--fill", type=float, default=0.2)
    h.add_argument("--scenes", type=int, default=1, help="part sets (gen_shapes.py --seed)")
    h.add_argument("--shapes", default="convex,L,U")
    h.add_argument("--seeds", type=int, default=10, help="design seeds per scene")
    h.add_argument("--time-limit", type=float, default=120)
    h.add_argument("--method", default="pt")
    args = ap.parse_args()
    if not os.path.exists(args.verifier):
        sys.exit(f"the shared checker {args.verifier} is missing: this benchmark needs it")
    os.makedirs(args.out, exist_ok=True)
    # Other work shares the machine: the load beside the figures says how much.
    print("load average at start: %.2f %.2f %.2f" % os.getloadavg(), flush=True)
    {"suite": cmd_suite, "table2": cmd_table2, "sweep": cmd_sweep, "shapes": cmd_shapes}[args.mode](args)
    print("load average at end: %.2f %.2f %.2f" % os.getloadavg(), flush=True)


if __name__ == "__main__":
    main()
