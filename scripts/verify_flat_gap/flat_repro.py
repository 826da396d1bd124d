import os
import sys, numpy as np
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
from scipy.optimize import minimize

def gap(u, A, B):
    u = u/np.linalg.norm(u)
    return (B@u).min() - (A@u).max()

def true_sd(A, B, starts=30, rng=None):
    """max over directions of the gap: local maximisation (Nelder-Mead) from the checker's best
    candidate and random starts."""
    best = -1e18; bu=None
    rng = rng or np.random.default_rng(0)
    cands = [B.mean(0)-A.mean(0)] + list(rng.normal(size=(starts,3)))
    for u0 in cands:
        r = minimize(lambda u: -gap(u, A, B), u0, method='Nelder-Mead',
                     options=dict(xatol=1e-12, fatol=1e-13, maxiter=4000))
        if -r.fun > best: best, bu = -r.fun, r.x/np.linalg.norm(r.x)
    return best, bu

def qp_dist(A, B):
    na, nb = len(A), len(B)
    def f(x):
        d = A.T@x[:na] - B.T@x[na:]; return d@d
    def g(x):
        d = A.T@x[:na] - B.T@x[na:]; return np.concatenate([2*A@d, -2*B@d])
    cons = [dict(type='eq', fun=lambda x: x[:na].sum()-1), dict(type='eq', fun=lambda x: x[na:].sum()-1)]
    best = 1e18
    rng = np.random.default_rng(1)
    for s in range(10):
        x0 = np.concatenate([rng.dirichlet(np.ones(na)), rng.dirichlet(np.ones(nb))])
        r = minimize(f, x0, jac=g, constraints=cons, bounds=[(0,1)]*(na+nb), method='SLSQP',
                     options=dict(ftol=1e-16, maxiter=1000))
        best = min(best, np.sqrt(max(r.fun, 0)))
    return best

def flat_hull(rng, npts=10, thick=1e-3, size=20):
    P = rng.uniform(-size, size, size=(npts, 3))
    n = rng.normal(size=3); n /= np.linalg.norm(n)
    P -= ((P@n) - rng.uniform(0, thick, size=npts))[:, None]*n
    return P

def swept_box(rng, c):
    lo = rng.uniform(-8, -1, 3); hi = rng.uniform(1, 8, 3)
    V = vd.box_corners(lo, hi) + c
    s = rng.normal(size=3)*rng.uniform(0, 10)
    return np.vstack([V, V+s])

if __name__ == '__main__':
    thick = float(sys.argv[1]) if len(sys.argv) > 1 else 1e-3
    N = int(sys.argv[2]) if len(sys.argv) > 2 else 200
    rng = np.random.default_rng(17)
    worst = 0; bad = 0; nsep = 0
    for i in range(N):
        H = flat_hull(rng, thick=thick)
        c = rng.uniform(-30, 30, 3)
        S = swept_box(rng, c)
        sd = vd.signed_distance(vd.Convex(S), vd.Convex(H))
        t, u = true_sd(S, H)
        if t > 1e-6:
            nsep += 1
        err = t - sd
        if err > 1e-6:
            bad += 1
        if err > worst:
            worst = err; wi = (i, sd, t, qp_dist(S, H) if t > 0 else None)
    print(f"thick {thick:g}: {N} pairs, {nsep} apart, {bad} with checker low by >1e-6; worst {worst:.6g} at", wi)
