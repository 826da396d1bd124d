#!/usr/bin/env python3
"""Issue 13's frontier: one thread, 60 s of CPU, generated scenes at (24 parts, 50% fill),
(32 parts, 45%) and (40 parts, 40%); the target is at least 2 of 3 scenes valid per cell.

For every cell and scene seed it generates `gen_device.py random --n N --fill F --seed S`, runs
`mountwise design --threads 1 --cpu-clock --time-limit 60 --seed 1` under /usr/bin/time -v, and
confirms every design the program calls valid with ../shared/tools/verify_design.py. Per run it
reports validity (claimed and verified), CPU seconds (user + sys of the process), the stage
reached, restarts and peak RSS; per cell the count of verified valid designs.

  frontier_bench.py [--mountwise build/app/mountwise] [--cells 24:0.5,32:0.45,40:0.4]
                    [--scene-seeds 1,2,3] [--seed 1] [--time-limit 60] [--extra "ARGS"]
                    [--label NAME] [--out build/bench]

Tune on scene seeds 1-3 and report 4-6 as held-out scenes (docs/benchmarks.md, "Frontier").
Writes <out>/frontier_<label>.csv.
"""
import argparse
import concurrent.futures
import csv
import os
import re
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(HERE)
SHARED = os.path.join(ROOT, "..", "shared")
sys.path.insert(0, HERE)
import design_bench  # noqa: E402  (random_scene)

STAGE = re.compile(r"stage (\d+)/(\d+)\s+best J (\S+)\s+iterations (\d+)(?:\s+restarts (\d+))?(?:\s+backtracks (\d+))?")


def parse_time_v(text):
    """user, sys seconds and max RSS (MB) from /usr/bin/time -v's report."""
    def num(key):
        m = re.search(re.escape(key) + r":\s*([0-9.]+)", text)
        return float(m.group(1)) if m else 0.0
    return num("User time (seconds)"), num("System time (seconds)"), num("Maximum resident set size (kbytes)") / 1024


def run(args, device, out):
    cmd = ["/usr/bin/time", "-v", args.mountwise, "design", device, "-o", out, "--seed", str(args.seed),
           "--time-limit", str(args.time_limit), "--cpu-clock", "--threads", "1", "--reproducible",
           "--no-balance", *args.extra.split()]
    p = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    if args.keep:
        with open(os.path.join(args.keep, os.path.basename(out) + ".log"), "w") as f:
            f.write(p.stderr)
    user, sys_, rss = parse_time_v(p.stderr)
    stage, stages, best_j, iters, restarts, backtracks = 0, 0, float("nan"), 0, 0, 0
    for m in STAGE.finditer(p.stderr):
        stage, stages, best_j, iters = int(m.group(1)), int(m.group(2)), float(m.group(3)), int(m.group(4))
        restarts, backtracks = int(m.group(5) or 0), int(m.group(6) or 0)
    claimed = p.returncode == 0
    verified = False
    if os.path.exists(out):
        v = subprocess.run([sys.executable, args.verifier, device, out], stdout=subprocess.PIPE,
                           stderr=subprocess.STDOUT, text=True)
        verified = v.returncode == 0
        if claimed != verified:
            print(f"  !! {os.path.basename(device)}: mountwise exit {p.returncode}, verifier "
                  f"{'accepts' if verified else 'rejects'}:\n{v.stdout[-800:]}", file=sys.stderr)
    if claimed:
        stage = stages  # the last progress line may precede the final stage's success
    return {"exit": p.returncode, "claimed_valid": claimed, "verified": verified, "cpu_s": round(user + sys_, 2),
            "stage": stage, "stages": stages, "best_J": best_j, "iterations": iters, "restarts": restarts, "backtracks": backtracks,
            "rss_mb": round(rss, 1)}


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--mountwise", default=os.path.join(ROOT, "build", "app", "mountwise"))
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--gen", default=os.path.join(SHARED, "tools", "gen_device.py"))
    ap.add_argument("--cells", default="24:0.5,32:0.45,40:0.4", help="n:fill, comma-separated")
    ap.add_argument("--scene-seeds", default="1,2,3", help="gen_device.py random --seed values")
    ap.add_argument("--seed", type=int, default=1, help="the design seed")
    ap.add_argument("--time-limit", type=float, default=60, help="CPU seconds (design --cpu-clock)")
    ap.add_argument("--extra", default="", help="extra design arguments")
    ap.add_argument("--label", default="run")
    ap.add_argument("--jobs", type=int, default=1,
                    help="runs at once (each is limited in its own CPU seconds, so the figures hold)")
    ap.add_argument("--keep", help="directory to keep each scene, design and progress log in")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench"))
    args = ap.parse_args()
    for path, what in ((args.verifier, "the shared checker"), (args.gen, "gen_device.py")):
        if not os.path.exists(path):
            sys.exit(f"{what} ({path}) is missing: this benchmark needs it")
    os.makedirs(args.out, exist_ok=True)
    print("load average at start: %.2f %.2f %.2f" % os.getloadavg(), flush=True)
    cells = [(int(n), float(f)) for n, f in (c.split(":") for c in args.cells.split(","))]
    seeds = [int(s) for s in args.scene_seeds.split(",")]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        if args.keep:
            os.makedirs(args.keep, exist_ok=True)
            tmp = args.keep
        jobs = []
        for n, fill in cells:
            for s in seeds:
                dev = design_bench.random_scene(tmp, n, fill, s, args.gen)
                jobs.append((n, fill, s, dev))

        def one(job):
            n, fill, s, dev = job
            r = {"label": args.label, "n": n, "fill": fill, "scene_seed": s, "seed": args.seed,
                 **run(args, dev, os.path.join(tmp, f"design-{args.label}-{n}-{int(round(fill * 100))}-{s}.json"))}
            print(f"  n {n} fill {fill:.2f} scene {s}: {'VALID' if r['verified'] else 'no design'}"
                  f" (exit {r['exit']})  {r['cpu_s']:.1f} CPU s  stage {r['stage']}/{r['stages']}"
                  f"  J {r['best_J']:.3g}  restarts {r['restarts']}  backtracks {r['backtracks']}"
                  f"  RSS {r['rss_mb']} MB", flush=True)
            return r

        with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
            rows = list(pool.map(one, jobs))
    print(f"\n{'cell':>12}  valid  scenes")
    for n, fill in cells:
        rs = [r for r in rows if r["n"] == n and r["fill"] == fill]
        ok = [str(r["scene_seed"]) for r in rs if r["verified"]]
        print(f"{n:>4} @ {fill:.2f}  {len(ok)}/{len(rs)}    {','.join(ok) or '-'}"
              f"   (max RSS {max(r['rss_mb'] for r in rs)} MB)")
    print(f"disagreements with the verifier: {sum(1 for r in rows if r['claimed_valid'] != r['verified'])}")
    path = os.path.join(args.out, f"frontier_{args.label}.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
        w.writeheader()
        w.writerows(rows)
    print("load average at end: %.2f %.2f %.2f" % os.getloadavg(), flush=True)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
