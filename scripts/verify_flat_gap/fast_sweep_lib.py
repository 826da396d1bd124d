import os
import sys
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', '..', '..', 'shared', 'tools'))
import verify_design as vd
def sd_qhull(A, B):
    a, b = vd.Convex(A), vd.Convex(B)
    a._feat = a._features_qhull(); b._feat = b._features_qhull()
    return vd.signed_distance(a, b)
