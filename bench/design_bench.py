#!/usr/bin/env python3
"""Benchmark of `mountwise design`: success rate, time to a valid design, cost evaluations.

Every "valid" counts only after ../shared/tools/verify_design.py accepts the written design.
Prints a table, writes a CSV and (with matplotlib) a PNG into --out.

  design_bench.py --mountwise build/app/mountwise suite  [--seeds 10] [--time-limit 120] [--variant ARGS]...
  design_bench.py ... table2  [--seeds 5]        # Table 2 ablations on crusher + incremental on clumsy
  design_bench.py ... sweep   [--time-limit 60] [--seeds 3 --need 2]  # Fig. 12: largest fill ratio per part count
  design_bench.py ... threads [--ns 16,24,32,40] [--fill 0.4] [--scene-seeds 1,2,3]
                                                 # wall time to a valid design, 1 vs 2 threads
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


GEN_DEVICE = os.path.join(SHARED, "tools", "gen_device.py")


def random_scene(folder, n, fill, seed, gen=GEN_DEVICE):
    """Writes `gen_device.py random --n n --fill fill --seed seed` to folder; returns its path.

    Every bench names a generated scene this way, so a scene's file name says how to remake it."""
    path = os.path.join(folder, f"random-n{n}-f{int(round(float(fill) * 100))}-s{seed}.json")
    with open(path, "w") as f:
        subprocess.run([sys.executable, gen, "random", "--n", str(n), "--fill", str(fill), "--seed", str(seed)],
                       stdout=f, check=True)
    return path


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
    need = args.seeds if args.need is None else args.need
    if not 1 <= need <= args.seeds:
        sys.exit(f"--need must be between 1 and --seeds ({args.seeds})")
    rows = []
    best = {}
    cells = {}  # (n, fill) -> (valid, run)
    with tempfile.TemporaryDirectory() as tmp:
        for n in ns:
            best[n] = 0.0
            for fill in fills:
                valid = run = 0
                for seed in range(1, args.seeds + 1):
                    if valid + (args.seeds - seed + 1) < need:
                        break  # the cell can no longer reach --need: its last scenes are not run
                    dev = random_scene(tmp, n, fill, seed)
                    r = run_one(args, dev, args.method, 1, args.time_limit)
                    r.update({"n": n, "fill": fill, "scene_seed": seed})
                    rows.append(r)
                    print(f"  n={n} fill={fill:.2f} scene {seed}: verified {r['verified']} {r['seconds']:.2f} s",
                          flush=True)
                    run += 1
                    valid += bool(r["verified"])
                cells[(n, fill)] = (valid, run)
                if valid >= need:
                    best[n] = fill
                elif not args.keep_going:
                    break
    print(f"Fig. 12 sweep: largest fill ratio with a verified valid design within {args.time_limit:g} s "
          f"on at least {need} of {args.seeds} scene seeds")
    print(f"{'n':>4} {'largest fill':>13}   " + " ".join(f"{x:>6.2f}" for x in fills))
    for n in ns:
        per = " ".join(f"{'%d/%d' % cells[(n, x)] if (n, x) in cells else '-':>6}" for x in fills)
        print(f"{n:>4} {best[n]:>13.2f}   {per}")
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


def load_average():
    try:
        with open("/proc/loadavg") as f:
            return " ".join(f.read().split()[:3])
    except OSError:
        return "?"


def run_threads_once(args, device, threads, out):
    """One `design --reproducible` run; wall, CPU and context switches of the child, verified validity."""
    cmd = [args.mountwise, "design", device, "-o", out, "--seed", str(args.seed), "--time-limit",
           str(args.time_limit), "--threads", str(threads), "--reproducible", "--quiet", *args.extra.split()]
    t0 = time.monotonic()
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    _, status, ru = os.wait4(proc.pid, 0)  # this child's own usage (RUSAGE_CHILDREN keeps the max RSS)
    proc.returncode = os.waitstatus_to_exitcode(status)
    wall = time.monotonic() - t0
    rc = proc.returncode
    verified = False
    if rc == 0 and os.path.exists(out):
        v = subprocess.run([sys.executable, args.verifier, device, out], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        verified = v.returncode == 0
        if not verified:
            print(f"  !! {device} threads {threads}: mountwise said valid, the verifier disagrees:\n"
                  f"{v.stdout[-800:]}", file=sys.stderr)
    return {"exit": rc, "verified": verified, "wall": wall, "cpu": ru.ru_utime + ru.ru_stime, "sys": ru.ru_stime,
            "csw": ru.ru_nvcsw + ru.ru_nivcsw, "maxrss_mb": ru.ru_maxrss / 1024.0}


def cmd_threads(args):
    """Wall time to a verified valid design with 1 and with 2 threads (issue 13: >= 1.7x on 2 cores).

    Same device and seed for both; the designs must be byte-identical (the design does not depend on
    the thread count). Each scene is run --repeats times per thread count, alternating, and the
    median wall time is kept: on a shared machine other processes take cores at random moments.
    """
    ns = [int(x) for x in args.ns.split(",")]
    seeds = [int(x) for x in args.scene_seeds.split(",")]
    counts = [int(x) for x in args.threads_list.split(",")]
    rows = []
    print(f"load average before: {load_average()}   (nproc {os.cpu_count()})", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        for n in ns:
            for scene in seeds:
                dev = random_scene(tmp, n, args.fill, scene)
                per = {t: [] for t in counts}
                files = {}
                for r in range(args.repeats):
                    for t in counts:
                        out = os.path.join(tmp, f"d-{n}-{scene}-{t}-{r}.json")
                        res = run_threads_once(args, dev, t, out)
                        per[t].append(res)
                        if os.path.exists(out):
                            with open(out, "rb") as f:
                                files.setdefault(t, f.read())
                row = {"n": n, "fill": args.fill, "scene_seed": scene, "seed": args.seed,
                       "load_after": load_average()}
                ok = True
                for t in counts:
                    rs = per[t]
                    ok &= all(x["verified"] for x in rs)
                    row[f"wall_{t}"] = round(statistics.median(x["wall"] for x in rs), 3)
                    row[f"cpu_{t}"] = round(statistics.median(x["cpu"] for x in rs), 3)
                    row[f"sys_{t}"] = round(statistics.median(x["sys"] for x in rs), 3)
                    row[f"csw_{t}"] = int(statistics.median(x["csw"] for x in rs))
                    row[f"rss_mb_{t}"] = round(max(x["maxrss_mb"] for x in rs), 1)
                row["valid"] = ok
                row["identical"] = len(set(files.values())) == 1 and len(files) == len(counts)
                if len(counts) >= 2:
                    a, b = counts[0], counts[1]
                    row["speedup"] = round(row[f"wall_{a}"] / row[f"wall_{b}"], 3) if row[f"wall_{b}"] else None
                rows.append(row)
                print("  " + "  ".join(f"{k} {v}" for k, v in row.items()), flush=True)
    print(f"load average after: {load_average()}")
    valid = [r for r in rows if r["valid"]]
    a, b = counts[0], counts[-1]
    print(f"\n{'n':>4} {'scene':>5} {'valid':>5} {'same':>5} " +
          " ".join(f"{'wall' + str(t):>8} {'cpu' + str(t):>8} {'csw' + str(t):>8}" for t in counts) + f" {'ratio':>6}")
    for r in rows:
        print(f"{r['n']:>4} {r['scene_seed']:>5} {str(r['valid']):>5} {str(r['identical']):>5} " +
              " ".join(f"{r[f'wall_{t}']:>8.2f} {r[f'cpu_{t}']:>8.2f} {r[f'csw_{t}']:>8}" for t in counts) +
              f" {fmt(r.get('speedup')):>6}")
    for n in ns:
        rs = [r for r in valid if r["n"] == n]
        if rs:
            print(f"n={n}: median wall {a} thread(s) {statistics.median(r[f'wall_{a}'] for r in rs):.2f} s, "
                  f"{b} threads {statistics.median(r[f'wall_{b}'] for r in rs):.2f} s, median ratio "
                  f"{statistics.median(r['speedup'] for r in rs):.2f} over {len(rs)} scenes")
    if valid:
        print(f"all: median ratio {statistics.median(r['speedup'] for r in valid):.2f} over {len(valid)} valid "
              f"scenes; {sum(1 for r in rows if not r['identical'])} scenes with different designs per thread count")
    write_csv(os.path.join(args.out, "threads_runs.csv"), rows)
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
    w.add_argument("--need", type=int, default=None,
                   help="valid scenes a fill needs to count (default: all --seeds); a cell stops once it cannot")
    w.add_argument("--keep-going", action="store_true", help="try higher fills after a failure")
    w.add_argument("--method", default="pt")
    h = sub.add_parser("threads")
    h.add_argument("--ns", default="16,24,32,40")
    h.add_argument("--fill", type=float, default=0.40)
    h.add_argument("--scene-seeds", default="1,2,3", help="gen_device.py random seeds, one scene each")
    h.add_argument("--seed", type=int, default=1, help="the design seed (the same for every thread count)")
    h.add_argument("--threads-list", default="1,2")
    h.add_argument("--repeats", type=int, default=1, help="runs per scene and thread count (median kept)")
    h.add_argument("--time-limit", type=float, default=300)
    h.add_argument("--extra", default="", help="extra design arguments, e.g. '--block-iterations 1'")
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
    {"suite": cmd_suite, "table2": cmd_table2, "sweep": cmd_sweep, "shapes": cmd_shapes,
     "threads": cmd_threads}[args.mode](args)
    print("load average at end: %.2f %.2f %.2f" % os.getloadavg(), flush=True)


if __name__ == "__main__":
    main()
