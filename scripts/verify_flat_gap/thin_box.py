# Thin boxes (a film, a sticker) swept along random and near-axis directions, near contact with
# random hulls and other boxes: the checker's brute-force features against Qhull's.
import os
import sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from fast_sweep_lib import sd_qhull
N = int(sys.argv[1])
for th in [0.8, 0.05, 1e-3, 1e-5]:
    rng = np.random.default_rng(3); worst = 0; bad = 0
    for i in range(N):
        lo = rng.uniform(-15, -1, 3); hi = rng.uniform(1, 15, 3); hi[2] = lo[2] + th
        V = vd.box_corners(lo, hi)
        s = rng.normal(size=3) * rng.uniform(0, 20)
        if i % 2: s[2] = rng.choice([0, 1e-7, 1e-6, 1e-5]) * np.linalg.norm(s)   # nearly level sweeps
        A = np.vstack([V, V + s])
        B = rng.uniform(-10, 10, size=(10, 3)) if i % 3 else vd.box_corners(rng.uniform(-9, -1, 3), rng.uniform(1, 9, 3))
        u = rng.normal(size=3); u /= np.linalg.norm(u); target = rng.uniform(-1, 0.2); a_, b_ = 0.0, 200.0
        for _ in range(50):
            m = (a_ + b_) / 2
            if sd_qhull(A, B + m * u) < target: a_ = m
            else: b_ = m
        B = B + b_ * u
        e = sd_qhull(A, B) - vd.signed_distance(vd.Convex(A), vd.Convex(B))
        bad += e > 1e-6; worst = max(worst, e)
    print(f"box {th:g} mm thick, swept: {N} pairs near contact, checker low by >1e-6 in {bad}, worst {worst:.3g} mm", flush=True)
