#include "core/geometry/gjk.h"

#include <cmath>
#include <cstdint>
#include <cstring>

namespace mw {
namespace {

// Signed-volume distance sub-algorithm (Montanari, Petrinic, Barbieri 2017): the closest point of
// a simplex to the origin from signed areas/volumes, recursing only into the faces whose
// barycentric coordinate has the wrong sign. More robust than Johnson's determinants on nearly
// degenerate simplices. The simplex is kept in place: each sub-step returns the closest point, its
// barycentric weights and the bit mask of the vertices it uses, and the caller compacts once.
struct Simplex {
  Vec3 w[4];         // points of A - B
  Vec3 pa[4], pb[4]; // their support points in A and B (witness tracking only)
  int n = 0;
};

struct Closest {
  Vec3 v;
  double lambda[4]; // weights of the simplex slots (0 for slots not in `mask`)
  unsigned mask;
};

inline bool sameSign(double a, double b) { return (a > 0 && b > 0) || (a < 0 && b < 0); }

inline void vertexOnly(const Vec3* w, int i, Closest& out) {
  out.v = w[i];
  out.lambda[0] = out.lambda[1] = out.lambda[2] = out.lambda[3] = 0;
  out.lambda[i] = 1;
  out.mask = 1u << i;
}

void s1d(const Vec3* w, int i, int j, Closest& out) {
  const Vec3& a = w[i];
  const Vec3 t = w[j] - a;
  const double tt = t.squaredNorm();
  if (tt > 0) {
    const double l = -a.dot(t) / tt;
    if (l >= 1) return vertexOnly(w, j, out);
    if (l > 0) {
      out.v = a + l * t;
      out.lambda[0] = out.lambda[1] = out.lambda[2] = out.lambda[3] = 0;
      out.lambda[i] = 1 - l;
      out.lambda[j] = l;
      out.mask = (1u << i) | (1u << j);
      return;
    }
  }
  vertexOnly(w, i, out);
}

inline void keepBest(const Closest& c, Closest& best, double& bestSq) {
  const double d = c.v.squaredNorm();
  if (d < bestSq) bestSq = d, best = c;
}

void s2d(const Vec3* w, int i0, int i1, int i2, Closest& out) {
  const Vec3 &a = w[i0], &b = w[i1], &c = w[i2];
  const Vec3 ab = b - a, ac = c - a;
  const Vec3 n = ab.cross(ac);
  const double nn = n.squaredNorm();
  const double l2 = std::max(ab.squaredNorm(), std::max(ac.squaredNorm(), (c - b).squaredNorm()));
  Closest tmp;
  double bestSq = kInf;
  if (!(nn > 1e-24 * l2 * l2)) { // degenerate triangle: best of its edges
    s1d(w, i0, i1, out);
    bestSq = out.v.squaredNorm();
    s1d(w, i1, i2, tmp);
    keepBest(tmp, out, bestSq);
    s1d(w, i0, i2, tmp);
    keepBest(tmp, out, bestSq);
    return;
  }
  const Vec3 p = n * (n.dot(a) / nn); // the origin projected onto the plane
  int k = 0;
  if (std::abs(n.y()) > std::abs(n[k])) k = 1;
  if (std::abs(n.z()) > std::abs(n[k])) k = 2;
  const int x = (k + 1) % 3, y = (k + 2) % 3;
  auto area = [x, y](const Vec3& p0, const Vec3& p1, const Vec3& p2) {
    return (p1[x] - p0[x]) * (p2[y] - p0[y]) - (p1[y] - p0[y]) * (p2[x] - p0[x]);
  };
  const double mu = area(a, b, c);
  const double C0 = area(p, b, c), C1 = area(a, p, c), C2 = area(a, b, p);
  const bool in0 = sameSign(mu, C0), in1 = sameSign(mu, C1), in2 = sameSign(mu, C2);
  if (in0 && in1 && in2) {
    const double inv = 1.0 / mu;
    out.lambda[0] = out.lambda[1] = out.lambda[2] = out.lambda[3] = 0;
    out.lambda[i0] = C0 * inv, out.lambda[i1] = C1 * inv, out.lambda[i2] = C2 * inv;
    out.v = out.lambda[i0] * a + out.lambda[i1] * b + out.lambda[i2] * c;
    out.mask = (1u << i0) | (1u << i1) | (1u << i2);
    return;
  }
  if (!in0) {
    s1d(w, i1, i2, tmp);
    keepBest(tmp, out, bestSq);
  }
  if (!in1) {
    s1d(w, i0, i2, tmp);
    keepBest(tmp, out, bestSq);
  }
  if (!in2) {
    s1d(w, i0, i1, tmp);
    keepBest(tmp, out, bestSq);
  }
}

// Returns false when the origin is inside the tetrahedron.
bool s3d(const Vec3* w, Closest& out) {
  const Vec3 &a = w[0], &b = w[1], &c = w[2], &d = w[3];
  const Vec3 ab = b - a, ac = c - a, ad = d - a;
  const double V = ab.dot(ac.cross(ad));
  const double Ca = b.dot(c.cross(d));
  const double Cb = -a.dot(ac.cross(ad));
  const double Cc = -ab.dot(a.cross(ad));
  const double Cd = -ab.dot(ac.cross(a));
  const double scale2 = ab.squaredNorm() * ac.squaredNorm() * ad.squaredNorm();
  Closest tmp;
  double bestSq = kInf;
  if (!(V * V > 1e-28 * scale2)) { // flat tetrahedron: best of its faces
    s2d(w, 1, 2, 3, out);
    bestSq = out.v.squaredNorm();
    s2d(w, 0, 2, 3, tmp);
    keepBest(tmp, out, bestSq);
    s2d(w, 0, 1, 3, tmp);
    keepBest(tmp, out, bestSq);
    s2d(w, 0, 1, 2, tmp);
    keepBest(tmp, out, bestSq);
    return true;
  }
  const bool ia = sameSign(V, Ca), ib = sameSign(V, Cb), ic = sameSign(V, Cc), id = sameSign(V, Cd);
  if (ia && ib && ic && id) return false;
  if (!ia) {
    s2d(w, 1, 2, 3, tmp);
    keepBest(tmp, out, bestSq);
  }
  if (!ib) {
    s2d(w, 0, 2, 3, tmp);
    keepBest(tmp, out, bestSq);
  }
  if (!ic) {
    s2d(w, 0, 1, 3, tmp);
    keepBest(tmp, out, bestSq);
  }
  if (!id) {
    s2d(w, 0, 1, 2, tmp);
    keepBest(tmp, out, bestSq);
  }
  return true;
}

// GjkCore::support with the sweep added by a select instead of a branch (p + 0 * g is p, also for
// -0.0 up to the sign of a zero): the side of g changes from one support to the next, and that
// branch mispredicts (docs/benchmarks.md, session 15). Polytopes keep the header's scan.
inline Vec3 supportOf(const GjkCore& c, const Vec3& d) {
  if (c.poly) return c.support(d);
  Vec3 p(d.x() >= 0 ? c.hi.x() : c.lo.x(), d.y() >= 0 ? c.hi.y() : c.lo.y(),
         d.z() >= 0 ? c.hi.z() : c.lo.z());
  if (c.hasG) { // g or 0 by a bit mask (GCC turns a ?: or a bool product here back into a branch)
    const uint64_t m = uint64_t(0) - uint64_t(d.dot(c.g) > 0);
    for (int k = 0; k < 3; ++k) {
      uint64_t bits;
      std::memcpy(&bits, &c.g[k], sizeof bits);
      bits &= m;
      double gk;
      std::memcpy(&gk, &bits, sizeof gk);
      p[k] += gk;
    }
  }
  return p;
}

template <bool Witness>
double gjkRun(const GjkCore& a, const GjkCore& b, double cap, const Vec3* towardB, GjkWitness* wit) {
  Simplex s;
  for (Vec3& w : s.w) w.setZero(); // the repeated-point test reads all three first slots
  auto push = [&](const Vec3& d) { // d: search direction in A - B
    const Vec3 pa = supportOf(a, d), pb = supportOf(b, -d);
    s.w[s.n] = pa - pb;
    if constexpr (Witness) s.pa[s.n] = pa, s.pb[s.n] = pb;
    ++s.n;
  };
  Vec3 d0;
  if (towardB) {
    d0 = *towardB;
  } else {
    const Aabb ba = a.bounds(), bb = b.bounds();
    d0 = 0.5 * ((bb.lo - ba.lo) + (bb.hi - ba.hi));
  }
  // The point of A - B farthest along a -> b is the one nearest the origin side.
  push(d0.isZero(0) ? Vec3(1, 0, 0) : d0);
  Vec3 v = s.w[0];
  double lambda[4] = {1, 0, 0, 0};
  double vv = v.squaredNorm();
  double wMax = vv;
  auto finish = [&](double dist, bool intersect) {
    if constexpr (Witness) {
      wit->v = v;
      wit->intersect = intersect;
      wit->pa = Vec3::Zero(), wit->pb = Vec3::Zero();
      for (int i = 0; i < s.n; ++i) wit->pa += lambda[i] * s.pa[i], wit->pb += lambda[i] * s.pb[i];
    }
    return dist;
  };
  for (int iter = 0; iter < 128; ++iter) {
    if (vv <= 1e-28 * wMax) return finish(0.0, true); // the origin is (numerically) in A - B
    const Vec3 pa = supportOf(a, -v), pb = supportOf(b, v);
    const Vec3 w = pa - pb;
    wMax = std::max(wMax, w.squaredNorm());
    const double vw = v.dot(w);
    // v.w / |v| is a lower bound of the distance: enough to prove it is >= cap. The cap tests come
    // first: for a given query they go the same way every iteration (for cap = kInf both are false),
    // so they predict well, while vw > 0 changes from one iteration to the next.
    if ((cap <= 0 || vw * vw >= cap * cap * vv) && vw > 0) return finish(vw / std::sqrt(vv), false);
    if (vv - vw <= 1e-14 * vv) break;
    // w equal to a point of the simplex (s.n is 1 to 3 here): bitwise, without a branch per slot.
    bool repeated = false;
    for (int i = 0; i < 3; ++i)
      repeated |= (i < s.n) & (s.w[i].x() == w.x()) & (s.w[i].y() == w.y()) & (s.w[i].z() == w.z());
    if (repeated) break;
    s.w[s.n] = w;
    if constexpr (Witness) s.pa[s.n] = pa, s.pb[s.n] = pb;
    ++s.n;
    Closest c;
    switch (s.n) {
    case 2:
      s1d(s.w, 0, 1, c);
      break;
    case 3:
      s2d(s.w, 0, 1, 2, c);
      break;
    default:
      if (!s3d(s.w, c)) return finish(0.0, true);
      break;
    }
    const double nvv = c.v.squaredNorm();
    if (!(nvv < vv)) { // no progress: rounding has taken over; keep the previous simplex
      s.n--;
      break;
    }
    // Keep only the vertices the closest point uses.
    int m = 0;
    for (int i = 0; i < s.n; ++i) {
      if (!(c.mask & (1u << i))) continue;
      s.w[m] = s.w[i];
      if constexpr (Witness) s.pa[m] = s.pa[i], s.pb[m] = s.pb[i];
      lambda[m] = c.lambda[i];
      ++m;
    }
    s.n = m;
    v = c.v;
    vv = nvv;
  }
  return finish(std::sqrt(vv), false);
}

} // namespace

double gjkCoreDistance(const GjkCore& a, const GjkCore& b, double cap, const Vec3* towardB) {
  return gjkRun<false>(a, b, cap, towardB, nullptr);
}

double gjkCoreWitness(const GjkCore& a, const GjkCore& b, const Vec3* towardB, GjkWitness& out) {
  return gjkRun<true>(a, b, kInf, towardB, &out);
}

} // namespace mw
