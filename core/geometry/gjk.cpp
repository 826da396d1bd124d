#include "core/geometry/gjk.h"

#include <cmath>

namespace mw {
namespace {

// Signed-volume distance sub-algorithm (Montanari, Petrinic, Barbieri 2017): the closest point of
// a simplex to the origin from signed areas/volumes, recursing only into the faces whose
// barycentric coordinate has the wrong sign. More robust than Johnson's determinants on nearly
// degenerate simplices.
struct Simplex {
  Vec3 p[4] = {Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  int n = 0;
};

inline bool sameSign(double a, double b) { return (a > 0 && b > 0) || (a < 0 && b < 0); }

Vec3 s1d(const Vec3& a, const Vec3& b, Simplex& out) {
  const Vec3 t = b - a;
  const double tt = t.squaredNorm();
  if (tt > 0) {
    const double l = -a.dot(t) / tt;
    if (l >= 1) {
      out.p[0] = b, out.n = 1;
      return b;
    }
    if (l > 0) {
      out.p[0] = a, out.p[1] = b, out.n = 2;
      return a + l * t;
    }
  }
  out.p[0] = a, out.n = 1;
  return a;
}

inline void keepBest(const Vec3& v, const Simplex& s, Vec3& best, double& bestSq, Simplex& bestS) {
  const double d = v.squaredNorm();
  if (d < bestSq) bestSq = d, best = v, bestS = s;
}

Vec3 s2d(const Vec3& a, const Vec3& b, const Vec3& c, Simplex& out) {
  const Vec3 n = (b - a).cross(c - a);
  const double nn = n.squaredNorm();
  const double l2 = std::max((b - a).squaredNorm(), std::max((c - a).squaredNorm(), (c - b).squaredNorm()));
  Vec3 best = a;
  double bestSq = kInf;
  Simplex tmp, bestS;
  if (!(nn > 1e-24 * l2 * l2)) { // degenerate triangle: best of its edges
    keepBest(s1d(a, b, tmp), tmp, best, bestSq, bestS);
    keepBest(s1d(b, c, tmp), tmp, best, bestSq, bestS);
    keepBest(s1d(a, c, tmp), tmp, best, bestSq, bestS);
    out = bestS;
    return best;
  }
  const Vec3 p = n * (n.dot(a) / nn); // the origin projected onto the plane
  int k = 0;
  if (std::abs(n.y()) > std::abs(n[k])) k = 1;
  if (std::abs(n.z()) > std::abs(n[k])) k = 2;
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  auto area = [i, j](const Vec3& x, const Vec3& y, const Vec3& z) {
    return (y[i] - x[i]) * (z[j] - x[j]) - (y[j] - x[j]) * (z[i] - x[i]);
  };
  const double mu = area(a, b, c);
  const double C0 = area(p, b, c), C1 = area(a, p, c), C2 = area(a, b, p);
  const bool in0 = sameSign(mu, C0), in1 = sameSign(mu, C1), in2 = sameSign(mu, C2);
  if (in0 && in1 && in2) {
    out.p[0] = a, out.p[1] = b, out.p[2] = c, out.n = 3;
    return (C0 * a + C1 * b + C2 * c) / mu;
  }
  if (!in0) keepBest(s1d(b, c, tmp), tmp, best, bestSq, bestS);
  if (!in1) keepBest(s1d(a, c, tmp), tmp, best, bestSq, bestS);
  if (!in2) keepBest(s1d(a, b, tmp), tmp, best, bestSq, bestS);
  out = bestS;
  return best;
}

Vec3 s3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d, Simplex& out, bool& inside) {
  inside = false;
  const double V = (b - a).dot((c - a).cross(d - a));
  const double Ca = b.dot(c.cross(d));
  const double Cb = -a.dot((c - a).cross(d - a));
  const double Cc = -(b - a).dot(a.cross(d - a));
  const double Cd = -(b - a).dot((c - a).cross(a));
  const double scale = (b - a).norm() * (c - a).norm() * (d - a).norm();
  Vec3 best = a;
  double bestSq = kInf;
  Simplex tmp, bestS;
  if (!(std::abs(V) > 1e-14 * scale)) { // flat tetrahedron: best of its faces
    keepBest(s2d(b, c, d, tmp), tmp, best, bestSq, bestS);
    keepBest(s2d(a, c, d, tmp), tmp, best, bestSq, bestS);
    keepBest(s2d(a, b, d, tmp), tmp, best, bestSq, bestS);
    keepBest(s2d(a, b, c, tmp), tmp, best, bestSq, bestS);
    out = bestS;
    return best;
  }
  const bool ia = sameSign(V, Ca), ib = sameSign(V, Cb), ic = sameSign(V, Cc), id = sameSign(V, Cd);
  if (ia && ib && ic && id) {
    inside = true;
    out.p[0] = a, out.p[1] = b, out.p[2] = c, out.p[3] = d, out.n = 4;
    return Vec3::Zero();
  }
  if (!ia) keepBest(s2d(b, c, d, tmp), tmp, best, bestSq, bestS);
  if (!ib) keepBest(s2d(a, c, d, tmp), tmp, best, bestSq, bestS);
  if (!ic) keepBest(s2d(a, b, d, tmp), tmp, best, bestSq, bestS);
  if (!id) keepBest(s2d(a, b, c, tmp), tmp, best, bestSq, bestS);
  out = bestS;
  return best;
}

} // namespace

double gjkCoreDistance(const GjkCore& a, const GjkCore& b, double cap, const Vec3* towardB) {
  auto supD = [&](const Vec3& d) -> Vec3 { return a.support(d) - b.support(-d); };
  Vec3 d0;
  if (towardB) {
    d0 = *towardB;
  } else {
    const Aabb ba = a.bounds(), bb = b.bounds();
    d0 = 0.5 * ((bb.lo - ba.lo) + (bb.hi - ba.hi));
  }
  // The point of A - B farthest along a -> b is the one nearest the origin side.
  Vec3 v = supD(d0.isZero(0) ? Vec3(1, 0, 0) : d0);
  Simplex s;
  s.p[0] = v, s.n = 1;
  double vv = v.squaredNorm();
  double wMax = vv;
  for (int iter = 0; iter < 128; ++iter) {
    if (vv <= 1e-28 * wMax) return 0.0; // the origin is (numerically) in A - B
    const Vec3 w = supD(-v);
    wMax = std::max(wMax, w.squaredNorm());
    const double vw = v.dot(w);
    // v.w / |v| is a lower bound of the distance: enough to prove it is >= cap.
    if (vw > 0 && (cap <= 0 || vw * vw >= cap * cap * vv)) return vw / std::sqrt(vv);
    if (vv - vw <= 1e-14 * vv) break;
    bool repeated = false;
    for (int i = 0; i < s.n; ++i) repeated = repeated || s.p[i] == w;
    if (repeated) break;
    s.p[s.n++] = w;
    const Simplex cur = s;
    Vec3 nv;
    bool inside = false;
    switch (cur.n) {
    case 2:
      nv = s1d(cur.p[0], cur.p[1], s);
      break;
    case 3:
      nv = s2d(cur.p[0], cur.p[1], cur.p[2], s);
      break;
    default:
      nv = s3d(cur.p[0], cur.p[1], cur.p[2], cur.p[3], s, inside);
      break;
    }
    if (inside) return 0.0;
    const double nvv = nv.squaredNorm();
    if (!(nvv < vv)) break; // no progress: rounding has taken over
    v = nv;
    vv = nvv;
  }
  return std::sqrt(vv);
}

} // namespace mw
