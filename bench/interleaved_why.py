#!/usr/bin/env python3
"""Why interleaved loses to PT only, measured (docs/benchmarks.md, session 16): runs
build/bench/method_bench --stats (OptimizerOptions::collectStats) for each scene, arm and design
seed, verifies every written design with ../shared/tools/verify_design.py, and prints where the
chains' CPU goes and what it buys.

  interleaved_why.py [--devices crusher,clumsy] [--scenes 16:0.35:1] [--seeds 3] [--time-limit 30]
                     [--arms "pt;interleaved;interleaved --gradient-chains coldest"]

An arm is a method and method_bench options. A scene n:fill:seed is `gen_device.py random --n n
--fill fill --seed seed`. One thread, CPU-second caps (--cpu-clock). Columns (sums over the seeds'
runs; slot 0 is the coldest chain, beta = 1):
  valid, median CPU s (a failure counts as the limit), iters (median iterations per chain), grad% (gradient steps' share of the chains'
  CPU), rest% (process CPU outside the chains' blocks: stage set-up, swaps, plans, the checker),
  LS ok (share of gradient steps that moved), tries/step (cache updates per line search), move mm
  (mean largest move of a moved step), dJ/s grad and dJ/s MH (J falls of moved gradient steps per
  CPU s of gradient steps, and J falls of accepted proposals per CPU s of proposals; all chains,
  then slot 0 only: grad0, MH0), MH acc0 (proposal acceptance of slot 0), jam%
  (gradient steps without progress while not valid; jam%0: slot 0's), jam len (mean run), jam max, J jam (mean J
  in a jam), swap0 and swap mean (swap acceptance of the coldest pair and over all pairs), dist mm
  (mean distance of a part between two chains), orders (distinct orders among the 10 chains).
Writes build/bench/interleaved_why.csv (one row per run) and .json (the raw stats).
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
sys.path.insert(0, HERE)
import design_bench  # noqa: E402  (random_scene)


def run(args, device, arm, seed):
    method, *extra = arm.split()
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "design.json")
        cmd = [args.method_bench, "design", device, "-o", out, "--seed", str(seed), "--time-limit",
               str(args.time_limit), "--threads", "1", "--method", method, "--cpu-clock", "--stats", *extra]
        p = subprocess.run(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        stats = None
        final = ""
        for line in p.stderr.splitlines():
            if line.startswith("search-stats "):
                stats = json.loads(line[len("search-stats "):])
            elif line.startswith("stage "):
                final = line
        verified = False
        if os.path.exists(out):
            v = subprocess.run([sys.executable, args.verifier, device, out], stdout=subprocess.PIPE,
                               stderr=subprocess.STDOUT, text=True)
            verified = v.returncode == 0
        if stats is None:
            raise SystemExit(f"no search-stats from {' '.join(cmd)}:\n{p.stderr[-800:]}")
        return {"exit": p.returncode, "claimed_valid": p.returncode == 0, "verified": verified,
                "cpu": stats["cpu_s"], "stats": stats, "final": final}


def ratio(a, b):
    return a / b if b else float("nan")


def summarize(rs, limit):
    t = {k: sum(r["stats"]["total"][k] for r in rs) for k in rs[0]["stats"]["total"]}
    s0 = {k: sum(r["stats"]["slots"][0][k] for r in rs) for k in rs[0]["stats"]["slots"][0]}
    cpu = sum(r["cpu"] for r in rs)
    mh_s = t["block_s"] - t["gradient_step_s"]
    attempts = t["gradient_steps"] + t["gradient_flat"]
    swaps0 = [r["stats"]["swap_rates"][0] for r in rs if r["stats"]["swap_rates"]]
    swaps = [statistics.mean(r["stats"]["swap_rates"]) for r in rs if r["stats"]["swap_rates"]]
    return {
        "valid": sum(r["verified"] for r in rs), "runs": len(rs),
        "median_cpu": statistics.median([r["cpu"] if r["verified"] else limit for r in rs]),
        "grad_pct": 100 * ratio(t["gradient_step_s"], t["block_s"]),
        "gradonly_pct": 100 * ratio(t["gradient_s"], t["block_s"]),
        "rest_pct": 100 * ratio(cpu - t["block_s"], cpu),
        "ls_ok": 100 * ratio(t["gradient_accepted"], t["gradient_steps"]),
        "tries": ratio(t["line_search_tries"], t["gradient_steps"]),
        "move": ratio(t["accepted_move"], t["gradient_accepted"]),
        "dj_grad": ratio(t["gradient_decrease"], t["gradient_step_s"]),
        "dj_mh": ratio(t["proposal_decrease"] - t["proposal_increase"], mh_s),
        "dj_mh_down": ratio(t["proposal_decrease"], mh_s),
        "dj_grad0": ratio(s0["gradient_decrease"], s0["gradient_step_s"]),
        "dj_mh0": ratio(s0["proposal_decrease"], s0["block_s"] - s0["gradient_step_s"]),
        "mh_acc0": 100 * ratio(s0["proposals_accepted"], s0["proposals"]),
        "mh_acc": 100 * ratio(t["proposals_accepted"], t["proposals"]),
        "jam_pct": 100 * ratio(t["jam_steps"], attempts),
        "jam_pct0": 100 * ratio(s0["jam_steps"], s0["gradient_steps"] + s0["gradient_flat"]),
        "jam_len": ratio(t["jam_steps"], t["jam_episodes"]),
        "jam_max": max(r["stats"]["total"]["longest_jam"] for r in rs),
        "jam_J": ratio(t["jam_cost"], t["jam_steps"]),
        "swap0": 100 * statistics.mean(swaps0) if swaps0 else float("nan"),
        "swap": 100 * statistics.mean(swaps) if swaps else float("nan"),
        "dist": statistics.mean(r["stats"]["chain_distance"] for r in rs),
        "orders": statistics.mean(r["stats"]["distinct_orders"] for r in rs),
        "iters_per_s": ratio(t["iterations"], t["block_s"]),
        "iters": statistics.median(r["stats"]["total"]["iterations"] / len(r["stats"]["slots"]) for r in rs),
        "bfgs_steps": t["bfgs_steps"], "bfgs_decrease": t["bfgs_decrease"],
    }


COLS = [("valid", "{valid}/{runs}"), ("CPU s", "{median_cpu:.2f}"), ("iters", "{iters:.0f}"), ("grad%", "{grad_pct:.0f}"),
        ("rest%", "{rest_pct:.0f}"), ("it/s", "{iters_per_s:.0f}"), ("LS ok%", "{ls_ok:.0f}"),
        ("tries", "{tries:.2f}"), ("move mm", "{move:.3f}"), ("dJ/s grad", "{dj_grad:.3g}"),
        ("dJ/s MH", "{dj_mh_down:.3g}"), ("dJ/s grad0", "{dj_grad0:.3g}"), ("dJ/s MH0", "{dj_mh0:.3g}"), ("MH acc0%", "{mh_acc0:.1f}"), ("jam%", "{jam_pct:.0f}"), ("jam%0", "{jam_pct0:.0f}"),
        ("jam len", "{jam_len:.1f}"), ("jam max", "{jam_max}"), ("J jam", "{jam_J:.3g}"),
        ("swap0%", "{swap0:.0f}"), ("swap%", "{swap:.0f}"), ("dist mm", "{dist:.1f}"),
        ("orders", "{orders:.1f}")]


def print_tables(rows, arms, limit):
    print()
    print("| scene | arm | " + " | ".join(c for c, _ in COLS) + " |")
    print("|" + "---|" * (len(COLS) + 2))
    for label in dict.fromkeys(r["scene"] for r in rows):
        for arm in arms:
            rs = [r for r in rows if r["scene"] == label and r["arm"] == arm]
            if not rs:
                continue
            s = summarize(rs, limit)
            print(f"| {label} | {arm} | " + " | ".join(f.format(**s) for _, f in COLS) + " |")
    bad = [r for r in rows if r["claimed_valid"] and not r["verified"]]
    print(f"\nclaimed valid but rejected by the verifier: {len(bad)}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--method-bench", default=os.path.join(ROOT, "build", "bench", "method_bench"))
    ap.add_argument("--verifier", default=os.path.join(SHARED, "tools", "verify_design.py"))
    ap.add_argument("--devices", default="crusher,clumsy,chirpy")
    ap.add_argument("--scenes", default="")
    ap.add_argument("--seeds", default="1,2,3", help="design seeds, comma-separated")
    ap.add_argument("--time-limit", type=float, default=30)
    ap.add_argument("--arms", default="pt;interleaved")
    ap.add_argument("--out", default=os.path.join(ROOT, "build", "bench", "interleaved_why"))
    ap.add_argument("--from-json", default="", help="only print the tables of an earlier run's .json")
    args = ap.parse_args()
    if args.from_json:
        with open(args.from_json) as f:
            rows = json.load(f)
        arms = list(dict.fromkeys(r["arm"] for r in rows))
        print_tables(rows, arms, args.time_limit)
        return
    seeds = [int(s) for s in args.seeds.split(",")]
    arms = [" ".join(a.split()) for a in args.arms.split(";") if a.strip()]
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        targets = [(d, os.path.join(SHARED, "devices", d + ".json")) for d in filter(None, args.devices.split(","))]
        for sc in filter(None, args.scenes.split(",")):
            n, fill, seed = sc.split(":")
            path = design_bench.random_scene(tmp, n, fill, seed)
            targets.append((f"n{n}f{fill}s{seed}", path))
        for label, path in targets:
            for arm in arms:
                for seed in seeds:
                    r = run(args, path, arm, seed)
                    r.update({"scene": label, "arm": arm, "seed": seed})
                    rows.append(r)
                    print(f"  {label:<14} {arm:<44} seed {seed}: exit {r['exit']} verified {r['verified']} "
                          f"{r['cpu']:.2f} CPU s  | {r['final']}", flush=True)
    print_tables(rows, arms, args.time_limit)
    os.makedirs(os.path.dirname(args.out), exist_ok=True)
    with open(args.out + ".json", "w") as f:
        json.dump([{k: v for k, v in r.items()} for r in rows], f)
    with open(args.out + ".csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["scene", "arm", "seed", "exit", "verified", "cpu"])
        for r in rows:
            w.writerow([r["scene"], r["arm"], r["seed"], r["exit"], r["verified"], round(r["cpu"], 3)])


if __name__ == "__main__":
    main()
