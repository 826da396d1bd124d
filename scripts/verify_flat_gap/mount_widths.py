import os, json, glob, numpy as np, sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from scipy.spatial import ConvexHull
files = sorted(glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '**', '*design*.json'), recursive=True) + glob.glob(os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', '**', '*design*.json'), recursive=True))
files = [f for f in files if '/build/' not in f ]
n = 0; worst = (1e9, ''); gaps = 0
for f in files:
    try: d = json.load(open(f))
    except Exception: continue
    for m in d.get('mounts', []) if isinstance(d, dict) else []:
        for p in m.get('pieces', []):
            P = np.array(p, float)
            try: h = ConvexHull(P)
            except Exception: continue
            w = min((P @ e[:3]).max() - (P @ e[:3]).min() for e in h.equations); n += 1
            if w < worst[0]: worst = (w, f)
            if len(P) <= 64:   # does the checker's brute path lose edges? compare edge counts to Qhull's
                c = vd.Convex(P); fn, ed, edges = c.features()
                qe = {tuple(sorted((t[a], t[b]))) for t in h.simplices for a, b in ((0,1),(1,2),(0,2))}
                # Qhull triangulates flat faces: only count Qhull edges between non-coplanar facets
                ce = set(map(tuple, edges.tolist()))
                # map P indices: vd.Convex dedupes rounded; assume no duplicates
                if len(c.V) == len(P) and len(h.equations):
                    nb = h.neighbors; real = set()
                    for i, t in enumerate(h.simplices):
                        for k in range(3):
                            j = nb[i][k]
                            if abs(h.equations[i][:3] @ h.equations[j][:3]) < 1 - 1e-12:
                                e = tuple(sorted(np.delete(t, k)))
                                real.add(e)
                    if real - ce: gaps += 1
print(n, "mount pieces in", len(files), "design files; thinnest", worst, "; pieces whose checker features miss a hull edge:", gaps)
