# Pairs placed near contact: a swept box moved along a random direction until the exact signed
# distance (the checker's function on Qhull's complete features) is a target in [-1, 0.2] mm.
import os
import sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from flat_repro import flat_hull, swept_box
from fast_sweep_lib import sd_qhull

N = int(sys.argv[1]); npts = int(sys.argv[2]) if len(sys.argv) > 2 else 10
for thick in [0.1, 0.05, 0.02, 0.01, 3e-3, 1e-3, 1e-4, 1e-5]:
    rng = np.random.default_rng(23)
    worst, bad, flagged = 0, 0, 0
    for i in range(N):
        H = flat_hull(rng, npts=npts, thick=thick); S0 = swept_box(rng, np.zeros(3))
        u = rng.normal(size=3); u /= np.linalg.norm(u); target = rng.uniform(-1, 0.2)
        lo, hi = 0.0, 200.0
        for _ in range(60):
            m = (lo + hi) / 2
            if sd_qhull(S0 + m * u, H) < target: lo = m
            else: hi = m
        S = S0 + hi * u
        ex = sd_qhull(S, H); sd = vd.signed_distance(vd.Convex(S), vd.Convex(H))
        e = ex - sd; bad += e > 1e-6; worst = max(worst, e)
        flagged += (sd < -0.05) and (ex >= -0.05)   # the checker would report an overlap that is not there
    print(f"{npts} pts, thick {thick:g} mm: {N} pairs near contact, checker low by >1e-6 in {bad}, "
          f"worst {worst:.4g} mm, false overlaps (> 0.05 mm tol) {flagged}", flush=True)
