# Add a near-flat keep-out K next to a mount piece of a valid design (exact gap +0.01 mm: no overlap)
# and look for one where verify_design.py reports the mount piece sticking into K.
import os
import sys, json, copy, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from fast_sweep_lib import sd_qhull
D = os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'spec', 'examples', 'random-n8-f20')
dev = json.load(open(D + '.device.json')); des = json.load(open(D + '.design.json'))
thick = float(sys.argv[1]); tries = int(sys.argv[2])
rng = np.random.default_rng(int(sys.argv[3]) if len(sys.argv) > 3 else 1)
pieces = [(m['owner'], np.array(p)) for m in des['mounts'] for p in m['pieces']]
found = 0
for it in range(tries):
    owner, P = pieces[rng.integers(len(pieces))]
    n = rng.normal(size=3); n /= np.linalg.norm(n)
    a = np.cross(n, rng.normal(size=3)); a /= np.linalg.norm(a); b = np.cross(n, a)
    K0 = np.array([s * a + t * b + rng.uniform(0, thick) * n for s, t in rng.uniform(-4, 4, size=(10, 2))])
    u = rng.normal(size=3); u[2] = -abs(u[2]) - 1.0; u /= np.linalg.norm(u)
    c = P.mean(0); lo, hi = 0.0, 100.0
    for _ in range(60):
        m = (lo + hi) / 2
        if sd_qhull(P, K0 + c + m * u) < 0.01: lo = m
        else: hi = m
    K = K0 + c + hi * u
    ex = sd_qhull(P, K); sd = vd.signed_distance(vd.Convex(P), vd.Convex(K))
    if sd >= -0.05: continue
    d2 = copy.deepcopy(dev); d2['enclosure']['keepouts'] = [{'hull': K.tolist()}]
    try:
        ck = vd.Checker(d2, des, 0.05); ck.run()
    except vd.InputError as e:
        continue
    others = [e for e in ck.errors if 'sticks into keep-out' not in e]
    print(f"try {it}: mount of {owner}: exact {ex:.4f} checker {sd:.4f}; verify errors {len(ck.errors)}, other than keep-out {len(others)}", flush=True)
    if not others:
        json.dump(d2, open(f'crafted-{thick:g}-{found}.json', 'w'), indent=1); found += 1
        print("   written", ck.errors)
        if found >= 2: break
