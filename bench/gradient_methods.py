#!/usr/bin/env python3
"""Interleaved search (Algorithm 1) with the analytic gradient against PT only, and against
interleaved with the numeric gradient it replaced (issue 13), on generated scenes and devices.

Every "valid" counts only after ../shared/tools/verify_design.py accepts the written design
(run_one of design_bench.py). Times are CPU seconds of the design process (`--cpu-clock` caps).

  gradient_methods.py [--scenes 8:0.45:1,16:0.45:1] [--devices crusher,clumsy] [--seeds 2]
                      [--time-limit 60] [--methods "pt;interleaved;interleaved --numeric-gradient"]

A scene n:fill:seed is `gen_device.py random --n n --fill fill --seed seed`. Prints per scene and
method: verified/runs, median and mean CPU s (a failure counts as the limit), median evaluations.
Writes build/bench/gradient_methods.csv.
"""
import argparse
import os
import statistics
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import design_bench  # noqa: E402  (run_one, write_csv)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--mountwise", default=os.path.join(design_bench.ROOT, "build", "app", "mountwise"))
    ap.add_argument("--verifier", default=os.path.join(design_bench.SHARED, "tools", "verify_design.py"))
    ap.add_argument("--threads", type=int, default=1)
    ap.add_argument("--scenes", default="8:0.45:1,16:0.45:1")
    ap.add_argument("--devices", default="", help="shared devices, e.g. crusher,clumsy")
    ap.add_argument("--seeds", type=int, default=2, help="design seeds 1..N per scene and method")
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--methods", default="pt;interleaved;interleaved --numeric-gradient")
    ap.add_argument("--out", default=os.path.join(design_bench.ROOT, "build", "bench"))
    args = ap.parse_args()
    args.clock = "cpu"
    os.makedirs(args.out, exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        targets = []
        for d in filter(None, args.devices.split(",")):
            targets.append((d, os.path.join(design_bench.SHARED, "devices", d + ".json")))
        for sc in filter(None, args.scenes.split(",")):
            n, fill, seed = sc.split(":")
            path = design_bench.random_scene(tmp, n, fill, seed)
            targets.append((f"n{n} f{fill} scene {seed}", path))
        for label, path in targets:
            for spec in args.methods.split(";"):
                method, *extra = spec.split()
                for seed in range(1, args.seeds + 1):
                    r = design_bench.run_one(args, path, method, seed, args.time_limit, tuple(extra))
                    r["scene"] = label
                    rows.append(r)
                    print(f"  {label:<22} {spec:<32} seed {seed}: exit {r['exit']} verified {r['verified']} "
                          f"{r['cpu']:.2f} CPU s", flush=True)
    print(f"\n{'scene':<22} {'method':<32} {'valid':>7} {'median CPU s':>13} {'mean (fail=limit)':>18} "
          f"{'median evals':>13}")
    for label in dict.fromkeys(r["scene"] for r in rows):
        for spec in args.methods.split(";"):
            rs = [r for r in rows if r["scene"] == label and r["method"] == " ".join(spec.split())]
            if not rs:
                continue
            t = [r["cpu"] if r["verified"] else args.time_limit for r in rs]
            ev = [r["evaluations"] for r in rs if r["verified"]]
            print(f"{label:<22} {spec:<32} {sum(r['verified'] for r in rs):>3}/{len(rs):<3} "
                  f"{statistics.median(t):>13.2f} {statistics.mean(t):>18.2f} "
                  f"{(statistics.median(ev) if ev else float('nan')):>13.0f}")
    bad = [r for r in rows if r["claimed_valid"] and not r["verified"]]
    print(f"claimed valid but rejected by the verifier: {len(bad)}")
    design_bench.write_csv(os.path.join(args.out, "gradient_methods.csv"), rows)


if __name__ == "__main__":
    main()
