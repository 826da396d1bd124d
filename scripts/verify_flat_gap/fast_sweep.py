# The checker's own signed_distance with its small-hull features (brute force) against the same
# function with Qhull's features (every triangulated edge: a complete candidate set).
import os
import sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from flat_repro import flat_hull, swept_box

def sd_qhull(A, B):
    a, b = vd.Convex(A), vd.Convex(B)
    a._feat = a._features_qhull(); b._feat = b._features_qhull()
    return vd.signed_distance(a, b)

N = int(sys.argv[1])
for thick in [1.0, 0.3, 0.1, 0.05, 0.01, 1e-3, 1e-4, 1e-5, 1e-6]:
    rng = np.random.default_rng(17)
    worst, bad, near, worst_near = 0, 0, 0, 0
    for i in range(N):
        H = flat_hull(rng, thick=thick); S = swept_box(rng, rng.uniform(-30, 30, 3))
        sd = vd.signed_distance(vd.Convex(S), vd.Convex(H)); ex = sd_qhull(S, H)
        e = ex - sd
        bad += e > 1e-6; worst = max(worst, e)
        if abs(ex) < 1.0: near += 1; worst_near = max(worst_near, e)
    print(f"thick {thick:g} mm: {N} pairs, checker low by >1e-6 mm in {bad}, worst {worst:.4g} mm; "
          f"{near} pairs within 1 mm of contact, worst there {worst_near:.4g}", flush=True)
