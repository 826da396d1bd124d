import os
import numpy as np
from flat_repro import *
from fast_sweep_lib import sd_qhull
rng = np.random.default_rng(17); n = 0
for i in range(300):
    H = flat_hull(rng, thick=1e-4); S = swept_box(rng, rng.uniform(-30, 30, 3))
    sd = vd.signed_distance(vd.Convex(S), vd.Convex(H)); q = sd_qhull(S, H)
    if q - sd > 1e-6 and n < 4:
        n += 1; t, _ = true_sd(S, H, starts=10); print(f"pair {i}: checker {sd:.6f} qhull-features {q:.6f} direction search {t:.6f}", "QP", qp_dist(S, H) if t > 0 else "-")
