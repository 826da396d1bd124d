#include "core/geometry/signed_distance.h"

#include "core/geometry/gjk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

namespace mw {
namespace {

inline double pos(double x) { return x > 0 ? x : 0.0; }
inline double neg(double x) { return x < 0 ? x : 0.0; }

// Cross-product axes with |e x f|^2 below this (relative to |e|^2 |f|^2) are skipped: their facet
// is a sliver of width |e x f| * L, and its normal would carry a rounding error of 1e-16 / |e x f|.
// At 1e-8 both errors stay below ~1e-6 mm for 100 mm parts.
constexpr double kParallel2 = kParallelAxis2;

// Gauss-map arc tests keep an edge pair when a product of its sign tests is below this: they err on
// the side of testing an axis (a superfluous axis costs time, a missing one correctness).
constexpr double kArcSlack = 1e-12;

// Two doubles per operation (SSE2, NEON) through the GCC/Clang vector extension: the per-face and
// per-axis loops below are maps over structure-of-arrays tables.
typedef double V2 __attribute__((vector_size(16)));
inline V2 load2(const double* p) {
  V2 v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store2(double* p, V2 v) { std::memcpy(p, &v, sizeof v); }
inline V2 splat(double x) { return V2{x, x}; }
typedef long long V2i __attribute__((vector_size(16)));
inline V2 abs2(V2 v) { return (V2)((V2i)v & V2i{0x7fffffffffffffffLL, 0x7fffffffffffffffLL}); }
inline V2 neg2(V2 v) { return v < 0 ? v : V2{0, 0}; }

// gap[i] = n_i . d - |n_i| . h + min(0, n_i . g) - rel[i] for the unit vectors n_i = (x, y, z)[i]
// (g null: no segment term); ng[i] = n_i . g when g is given.
void supportGaps(const double* x, const double* y, const double* z, const double* rel, size_t n,
                 const Vec3& d, const Vec3& h, const Vec3* g, double* gap, double* ng) {
  size_t i = 0;
  const V2 dx = splat(d.x()), dy = splat(d.y()), dz = splat(d.z()), hx = splat(h.x()), hy = splat(h.y()),
           hz = splat(h.z());
  if (g) {
    const V2 gx = splat(g->x()), gy = splat(g->y()), gz = splat(g->z());
    for (; i + 2 <= n; i += 2) {
      const V2 a = load2(x + i), b = load2(y + i), c = load2(z + i);
      const V2 s = a * gx + b * gy + c * gz;
      store2(gap + i, a * dx + b * dy + c * dz - (abs2(a) * hx + abs2(b) * hy + abs2(c) * hz) + neg2(s) -
                          load2(rel + i));
      store2(ng + i, s);
    }
  } else {
    for (; i + 2 <= n; i += 2) {
      const V2 a = load2(x + i), b = load2(y + i), c = load2(z + i);
      store2(gap + i,
             a * dx + b * dy + c * dz - (abs2(a) * hx + abs2(b) * hy + abs2(c) * hz) - load2(rel + i));
    }
  }
  for (; i < n; ++i) {
    const double s = g ? x[i] * g->x() + y[i] * g->y() + z[i] * g->z() : 0.0;
    gap[i] = x[i] * d.x() + y[i] * d.y() + z[i] * d.z() -
             (std::abs(x[i]) * h.x() + std::abs(y[i]) * h.y() + std::abs(z[i]) * h.z()) + neg(s) - rel[i];
    if (g) ng[i] = s;
  }
}

// The largest of v[0..n) (n >= 1), without a branch per element.
inline double maxOf(const double* v, size_t n) {
  double m = v[0];
  size_t i = 1;
  if (n >= 4) {
    V2 a = load2(v), b = load2(v + 2);
    for (i = 4; i + 2 <= n; i += 2) {
      const V2 x = load2(v + i);
      a = a > x ? a : x;
      std::swap(a, b);
    }
    a = a > b ? a : b;
    m = std::max(a[0], a[1]);
  }
  for (; i < n; ++i) m = std::max(m, v[i]);
  return m;
}
// The first index of the value m in v.
inline size_t indexOf(const double* v, double m) {
  size_t i = 0;
  while (v[i] != m) ++i;
  return i;
}

// ---------------------------------------------------------------- closed forms

inline double boxBoxSd(const Aabb& A, const Aabb& B) {
  const double gx = std::max(A.lo.x() - B.hi.x(), B.lo.x() - A.hi.x());
  const double gy = std::max(A.lo.y() - B.hi.y(), B.lo.y() - A.hi.y());
  const double gz = std::max(A.lo.z() - B.hi.z(), B.lo.z() - A.hi.z());
  const double m = std::max(gx, std::max(gy, gz));
  if (m <= 0) return m; // the Minkowski difference is a box: depth is the smallest axis overlap
  return std::sqrt(pos(gx) * pos(gx) + pos(gy) * pos(gy) + pos(gz) * pos(gz));
}

inline double pointBoxDistSq(const Vec3& x, const Vec3& lo, const Vec3& hi) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double g = std::max(lo[k] - x[k], x[k] - hi[k]);
    if (g > 0) s += g * g;
  }
  return s;
}

// min over t in [0, 1] of dist^2(p + t v, [lo, hi]). Per axis the distance is piecewise linear in
// t, so the square is a convex piecewise quadratic with at most 6 breakpoints: minimise the
// quadratic of each piece in closed form, left to right, and stop at the first interior minimum.
double minDistSqAlong(const Vec3& p, const Vec3& v, const Vec3& lo, const Vec3& hi) {
  double bp[8];
  int nb = 0;
  bp[nb++] = 0.0;
  for (int k = 0; k < 3; ++k) {
    if (v[k] == 0) continue;
    const double inv = 1.0 / v[k];
    const double t1 = (lo[k] - p[k]) * inv, t2 = (hi[k] - p[k]) * inv;
    if (t1 > 0 && t1 < 1) bp[nb++] = t1;
    if (t2 > 0 && t2 < 1) bp[nb++] = t2;
  }
  bp[nb++] = 1.0;
  for (int i = 2; i < nb - 1; ++i) {
    const double x = bp[i];
    int j = i - 1;
    while (j > 0 && bp[j] > x) {
      bp[j + 1] = bp[j];
      --j;
    }
    bp[j + 1] = x;
  }
  double best = kInf;
  for (int i = 0; i + 1 < nb; ++i) {
    const double t0 = bp[i], t1 = bp[i + 1];
    const double mid = 0.5 * (t0 + t1);
    double A = 0, B = 0;
    for (int k = 0; k < 3; ++k) {
      const double x = p[k] + mid * v[k];
      double bound;
      if (x < lo[k])
        bound = lo[k];
      else if (x > hi[k])
        bound = hi[k];
      else
        continue;
      A += v[k] * v[k];
      B += v[k] * (p[k] - bound);
    }
    double t = t0;
    if (A > 0) t = std::min(std::max(-B / A, t0), t1);
    best = std::min(best, pointBoxDistSq(p + t * v, lo, hi));
    if (t < t1) break; // convex: it only grows beyond this piece's minimiser
  }
  return best;
}

inline double pointSegDistSq(const Vec3& p, const Vec3& a, const Vec3& d) {
  const double dd = d.squaredNorm();
  double t = 0;
  if (dd > 0) t = std::min(std::max((p - a).dot(d) / dd, 0.0), 1.0);
  return (a + t * d - p).squaredNorm();
}

// Exact segment-segment distance: the minimum of a convex quadratic over [0,1]^2 is its interior
// critical point or lies on one of the four sides (point-segment distances).
double segSegDistSq(const Vec3& a0, const Vec3& a1, const Vec3& b0, const Vec3& b1) {
  const Vec3 d1 = a1 - a0, d2 = b1 - b0, r = a0 - b0;
  double best = std::min(std::min(pointSegDistSq(a0, b0, d2), pointSegDistSq(a1, b0, d2)),
                         std::min(pointSegDistSq(b0, a0, d1), pointSegDistSq(b1, a0, d1)));
  const double A = d1.dot(d1), E = d2.dot(d2), B = d1.dot(d2), C = d1.dot(r), F = d2.dot(r);
  const double den = A * E - B * B;
  if (den > kParallel2 * A * E && den > 0) {
    const double s = (B * F - C * E) / den, t = (A * F - B * C) / den;
    if (s > 0 && s < 1 && t > 0 && t < 1) best = std::min(best, (r + s * d1 - t * d2).squaredNorm());
  }
  return best;
}

// ---------------------------------------------------------------- zonotope pairs

// The Minkowski difference A - B of two shapes from {box, swept box, capsule core}:
// the box [lo, hi] (+) segment(g1) (+) segment(g2).
struct Zono {
  Vec3 lo, hi, g1, g2;
  bool has1, has2;
};

// Gap of the origin outside Z along unit u; negative = depth of the origin inside that slab.
inline double zonoGap(const Zono& z, const Vec3& u) {
  double mn = 0, mx = 0;
  for (int k = 0; k < 3; ++k) {
    const double a = u[k] * z.lo[k], b = u[k] * z.hi[k];
    mn += std::min(a, b);
    mx += std::max(a, b);
  }
  if (z.has1) {
    const double s = u.dot(z.g1);
    mn += neg(s);
    mx += pos(s);
  }
  if (z.has2) {
    const double s = u.dot(z.g2);
    mn += neg(s);
    mx += pos(s);
  }
  return std::max(mn, -mx);
}

// Largest gap over every facet normal of Z (the axes, e_k x g_i, g1 x g2), or the first one >= cap.
// The set holds all facet normals, so when every gap is <= 0 the largest is minus the exact depth.
double zonoSat(const Zono& z, double cap) {
  double best = -kInf;
  for (int k = 0; k < 3; ++k) {
    const double mn = z.lo[k] + (z.has1 ? neg(z.g1[k]) : 0.0) + (z.has2 ? neg(z.g2[k]) : 0.0);
    const double mx = z.hi[k] + (z.has1 ? pos(z.g1[k]) : 0.0) + (z.has2 ? pos(z.g2[k]) : 0.0);
    best = std::max(best, std::max(mn, -mx));
  }
  if (best >= cap) return best;
  auto crossAxes = [&](const Vec3& g) {
    const double gg = g.squaredNorm();
    const Vec3 c[3] = {Vec3(0, -g.z(), g.y()), Vec3(g.z(), 0, -g.x()), Vec3(-g.y(), g.x(), 0)};
    for (const Vec3& a : c) {
      const double l2 = a.squaredNorm();
      if (l2 <= kParallel2 * gg) continue;
      best = std::max(best, zonoGap(z, a / std::sqrt(l2)));
      if (best >= cap) return true;
    }
    return false;
  };
  if (z.has1 && crossAxes(z.g1)) return best;
  if (z.has2 && crossAxes(z.g2)) return best;
  if (z.has1 && z.has2) {
    const Vec3 a = z.g1.cross(z.g2);
    const double l2 = a.squaredNorm();
    if (l2 > kParallel2 * z.g1.squaredNorm() * z.g2.squaredNorm())
      best = std::max(best, zonoGap(z, a / std::sqrt(l2)));
  }
  return best;
}

// dist^2(0, Z) for two generators: the closest point has s or t at 0 or 1 (a 1-D problem), or
// both inside (0, 1) with the box part at a corner (the origin projected onto a parallelogram).
double twoGeneratorDistSq(const Zono& z) {
  const Vec3 zero = Vec3::Zero();
  double d2 = minDistSqAlong(zero, -z.g2, z.lo, z.hi);
  d2 = std::min(d2, minDistSqAlong(-z.g1, -z.g2, z.lo, z.hi));
  d2 = std::min(d2, minDistSqAlong(zero, -z.g1, z.lo, z.hi));
  d2 = std::min(d2, minDistSqAlong(-z.g2, -z.g1, z.lo, z.hi));
  const double g11 = z.g1.squaredNorm(), g12 = z.g1.dot(z.g2), g22 = z.g2.squaredNorm();
  const double det = g11 * g22 - g12 * g12;
  if (det > kParallel2 * g11 * g22 && det > 0) {
    for (int i = 0; i < 8; ++i) {
      const Vec3 c(i & 1 ? z.hi.x() : z.lo.x(), i & 2 ? z.hi.y() : z.lo.y(), i & 4 ? z.hi.z() : z.lo.z());
      const double r1 = -c.dot(z.g1), r2 = -c.dot(z.g2);
      const double s = (r1 * g22 - g12 * r2) / det, t = (g11 * r2 - g12 * r1) / det;
      if (s > 0 && s < 1 && t > 0 && t < 1) d2 = std::min(d2, (c + s * z.g1 + t * z.g2).squaredNorm());
    }
  }
  return d2;
}

double zonoSd(const Zono& z, double cap) {
  const double gap = zonoSat(z, cap);
  if (gap <= 0 || gap >= cap) return gap;
  double d2;
  if (!z.has1 && !z.has2)
    d2 = pointBoxDistSq(Vec3::Zero(), z.lo, z.hi);
  else if (z.has1 != z.has2)
    d2 = minDistSqAlong(Vec3::Zero(), z.has1 ? Vec3(-z.g1) : Vec3(-z.g2), z.lo, z.hi);
  else
    d2 = twoGeneratorDistSq(z);
  return std::max(std::sqrt(d2), gap);
}

// ---------------------------------------------------------------- oriented boxes

// Against a polytope that is an oriented box O (Polytope::isOrientedBox: every mount piece the
// builder makes for a screw that is not axis-aligned), a capsule is a zonotope pair in O's frame,
// and a swept box a zonotope of seven generators with 21 facet normals.

// A capsule core a + t g (t in [0, 1]) against O: in O's frame O is [-h, h], and the pair is the
// zonotope pair of a capsule and a box (zonoSd: exact, no GJK).
double segmentOBoxSd(const Vec3& a, const Vec3& g, bool hasG, const Polytope& p, double cap) {
  const Vec3 c = p.vertices[0] + p.obCentreRel;
  const Vec3 ar = p.obAxes * (a - c), gr = p.obAxes * g;
  const Zono z{ar - p.obHalf, ar + p.obHalf, gr, Vec3::Zero(), hasG, false};
  return zonoSd(z, cap);
}

// A swept box S = [lo, hi] (+) segment(g) against O. S - O is the zonotope centred at cz with the
// seven half-generators w (S's half sizes along e_k, g / 2, O's half axes h_j r_j); its facet
// normals are the 21 cross products of generator pairs: e_k and r_j (no square root), then
// e_k x r_j, e_k x g and r_j x g, whose dot products with the generators are entries of R, of the
// rows r_j x g / 2 and of g x cz, so each numerator is a few abs-and-adds, and only the axes whose
// squared gap can beat the best pay a square root. The cheap six decide most capped queries and most pairs
// apart; the largest gap over all 21 is minus the exact depth when it is <= 0. Apart, the winning facet gives
// the distance when the origin projects into its parallelogram (facetWitness), else GJK from it.
// (A first try, all 21 axes normalised before any exit, was no faster: docs/benchmarks.md,
// sessions 16 and 17.)
struct SweptOBox {
  Vec3 w[7], cz;
};

// The distance from the origin to Z when the point of the facet along unit u (generators i, j in
// its plane, the others at the side facing the origin) nearest the origin is the nearest point of Z:
// inside the parallelogram (then it is the gap along u), or on its edge or corner (Z's edge or
// vertex: corner against edge or corner) when the gap along its own direction matches its length
// (a lower bound equal to a point's distance). Else -1: GJK decides.
double facetWitness(const SweptOBox& z, const Vec3& u, int i, int j) {
  const double side = u.dot(z.cz) > 0 ? 1.0 : -1.0; // Z lies on this side of the origin along u
  Vec3 f = z.cz;
  double scale = 1.0 + z.cz.cwiseAbs().sum();
  for (int m = 0; m < 7; ++m) {
    const double s = u.dot(z.w[m]);
    if (m != i && m != j) f -= (s > 0 ? side : s < 0 ? -side : 0.0) * z.w[m];
    scale += z.w[m].cwiseAbs().sum();
  }
  const Vec3 &wi = z.w[i], &wj = z.w[j];
  const double g11 = wi.squaredNorm(), g12 = wi.dot(wj), g22 = wj.squaredNorm();
  const double det = g11 * g22 - g12 * g12, r1 = -wi.dot(f), r2 = -wj.dot(f);
  if (!(det > 0)) return -1;
  const double al = (r1 * g22 - g12 * r2) / det, be = (g11 * r2 - g12 * r1) / det;
  if (std::abs(al) <= 1 && std::abs(be) <= 1) return std::abs(u.dot(f)); // the facet's interior
  // The parallelogram's nearest point is on one of its four sides.
  Vec3 q = Vec3::Zero();
  double q2 = kInf;
  auto side1 = [&](const Vec3& a, const Vec3& w, double ww) { // segment a + t w, t in [-1, 1]
    const double t = std::min(std::max(-a.dot(w) / ww, -1.0), 1.0);
    const Vec3 x = a + t * w;
    const double x2 = x.squaredNorm();
    if (x2 < q2) q2 = x2, q = x;
  };
  side1(f + wi, wj, g22), side1(f - wi, wj, g22), side1(f + wj, wi, g11), side1(f - wj, wi, g11);
  const double len = std::sqrt(q2);
  if (!(len > 0)) return -1;
  const Vec3 n = q / len;
  double gap = std::abs(n.dot(z.cz));
  for (int m = 0; m < 7; ++m) gap -= std::abs(n.dot(z.w[m]));
  return gap >= len - 1e-12 * scale ? len : -1;
}

double sweptBoxOBoxSd(const Shape& zs, const Shape& ps, double cap) {
  const Polytope& p = *ps.poly;
  const Mat3& R = p.obAxes; // rows r_j: O's unit axes
  const Vec3 &h = p.obHalf, ha = 0.5 * (zs.box.hi - zs.box.lo), hg = 0.5 * zs.sweep;
  const Vec3 cz = 0.5 * (zs.box.lo + zs.box.hi) + hg - (p.vertices[0] + p.obCentreRel);
  double aR[3][3]; // |R(j, k)|
  for (int j = 0; j < 3; ++j)
    for (int k = 0; k < 3; ++k) aR[j][k] = std::abs(R(j, k));

  // The six face normals: e_k (S's box) and r_j (O).
  double best = -kInf;
  int bestAxis = -1; // 0-2: e_k, 3-5: r_j, 6-20: the cross products below
  double rg[3];
  for (int k = 0; k < 3; ++k) {
    const double gap =
        std::abs(cz[k]) - ha[k] - std::abs(hg[k]) - (h[0] * aR[0][k] + h[1] * aR[1][k] + h[2] * aR[2][k]);
    if (gap > best) best = gap, bestAxis = k;
  }
  for (int j = 0; j < 3; ++j) {
    const Vec3 r = R.row(j).transpose();
    rg[j] = r.dot(hg);
    const double gap = std::abs(r.dot(cz)) - h[j] - (ha[0] * aR[j][0] + ha[1] * aR[j][1] + ha[2] * aR[j][2]) -
                       std::abs(rg[j]);
    if (gap > best) best = gap, bestAxis = 3 + j;
  }
  if (best >= cap) return best;

  // The 15 cross products: for a pair not yet apart they decide the depth; apart, the facet of the
  // largest gap is the only one that can hold the nearest point. Numerators (gap times |n|) and
  // |n|^2, parallel pairs masked.
  Vec3 Q[3]; // rows r_j x g / 2
  {
    double num[16], l2[16];
    const double hgg = hg.squaredNorm();
    Vec3 P[3]; // rows r_j x cz
    for (int j = 0; j < 3; ++j) {
      const Vec3 r = R.row(j).transpose();
      Q[j] = r.cross(hg), P[j] = r.cross(cz);
    }
    const Vec3 G = hg.cross(cz);
    for (int k = 0; k < 3; ++k) {
      const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
      for (int j = 0; j < 3; ++j) { // e_k x r_j
        const int j1 = (j + 1) % 3, j2 = (j + 2) % 3, t = 3 * k + j;
        num[t] = std::abs(P[j][k]) - ha[k1] * aR[j][k2] - ha[k2] * aR[j][k1] - h[j1] * aR[j2][k] -
                 h[j2] * aR[j1][k] - std::abs(Q[j][k]);
        l2[t] = R(j, k1) * R(j, k1) + R(j, k2) * R(j, k2);
        if (!(l2[t] > kParallel2)) num[t] = -kInf, l2[t] = 1;
      }
      // e_k x g
      num[9 + k] = std::abs(G[k]) - ha[k1] * std::abs(hg[k2]) - ha[k2] * std::abs(hg[k1]) -
                   (h[0] * std::abs(Q[0][k]) + h[1] * std::abs(Q[1][k]) + h[2] * std::abs(Q[2][k]));
      l2[9 + k] = hg[k1] * hg[k1] + hg[k2] * hg[k2];
      if (!(l2[9 + k] > kParallel2 * hgg)) num[9 + k] = -kInf, l2[9 + k] = 1;
    }
    for (int j = 0; j < 3; ++j) { // r_j x g
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      num[12 + j] = std::abs(Q[j].dot(cz)) - Q[j].cwiseAbs().dot(ha) - h[j1] * std::abs(rg[j2]) -
                    h[j2] * std::abs(rg[j1]);
      l2[12 + j] = Q[j].squaredNorm();
      if (!(l2[12 + j] > kParallel2 * hgg)) num[12 + j] = -kInf, l2[12 + j] = 1;
    }
    num[15] = -kInf, l2[15] = 1;
    // Only the axes whose gap num / |n| can beat best pay a square root: compared squared,
    // num^2 < best^2 |n|^2 for best <= 0 (or num > 0), num^2 > best^2 |n|^2 with num > 0 above it.
    // Usually a face axis decides the depth, and none is left.
    const double b2 = best * best;
    unsigned mask = 0;
    if (best <= 0)
      for (int t = 0; t < 15; ++t) mask |= unsigned(num[t] > 0 || num[t] * num[t] < b2 * l2[t]) << t;
    else
      for (int t = 0; t < 15; ++t) mask |= unsigned(num[t] > 0 && num[t] * num[t] > b2 * l2[t]) << t;
    for (; mask; mask &= mask - 1) {
      const int t = __builtin_ctz(mask);
      const double gap = num[t] / std::sqrt(l2[t]);
      if (gap > best) best = gap, bestAxis = 6 + t;
    }
    if (best <= 0 || best >= cap) return best;
  }

  // Apart along bestAxis: its unit normal and facet generators, the witness, else GJK from it.
  const SweptOBox z{{Vec3(ha.x(), 0, 0), Vec3(0, ha.y(), 0), Vec3(0, 0, ha.z()), hg,
                     h[0] * R.row(0).transpose(), h[1] * R.row(1).transpose(), h[2] * R.row(2).transpose()},
                    cz};
  Vec3 u;
  int gi, gj;
  if (bestAxis < 3) {
    u = Vec3::Unit(bestAxis), gi = (bestAxis + 1) % 3, gj = (bestAxis + 2) % 3;
  } else if (bestAxis < 6) {
    const int j = bestAxis - 3;
    u = R.row(j).transpose(), gi = 4 + (j + 1) % 3, gj = 4 + (j + 2) % 3;
  } else if (bestAxis < 15) {
    const int t = bestAxis - 6, k = t / 3, j = t % 3;
    u = Vec3::Unit(k).cross(R.row(j).transpose()).normalized(), gi = k, gj = 4 + j;
  } else if (bestAxis < 18) {
    const int k = bestAxis - 15;
    u = Vec3::Unit(k).cross(hg).normalized(), gi = k, gj = 3;
  } else {
    const int j = bestAxis - 18;
    u = Q[j].normalized(), gi = 4 + j, gj = 3;
  }
  const double d = facetWitness(z, u, gi, gj);
  if (d >= 0) return std::max(d, best);
  const Vec3 towardO = u.dot(cz) > 0 ? Vec3(-u) : u;
  return std::max(gjkCoreDistance(GjkCore::of(zs), GjkCore::of(ps), cap, &towardO), best);
}

// ---------------------------------------------------------------- general SAT (polytopes)

// The candidate axes of A - B are the face normals of A and B and the cross products of their edge
// directions; the largest gap over them is the signed distance when it is <= 0 (exact depth), and a
// lower bound of the distance otherwise. Used for polytope pairs, and for a polytope without its
// precomputed tables against the other shapes.
class Sat {
public:
  Sat(const GjkCore& a, const GjkCore& b, double cap) : a_(a), b_(b), cap_(cap) {}

  // 0: every axis overlaps (best = -depth, exact); 1: an axis reached cap; 2: separated (best > 0).
  int run() {
    // Bounding-box axes first: cheap, and they separate most pairs that are apart.
    const Aabb ba = a_.bounds(), bb = b_.bounds();
    for (int k = 0; k < 3; ++k)
      if (record(std::max(bb.lo[k] - ba.hi[k], ba.lo[k] - bb.hi[k]))) return state_;
    if (faces(a_, b_) || faces(b_, a_)) return state_;
    if (edgePairs()) return state_;
    return 0;
  }
  double best() const { return best_; }

private:
  bool record(double gap) {
    if (gap > best_) best_ = gap;
    if (gap >= cap_) return state_ = 1, true;
    if (gap > 0) return state_ = 2, true;
    return false;
  }
  bool test(const Vec3& u) {
    double a0, a1, b0, b1;
    a_.interval(u, a0, a1);
    b_.interval(u, b0, b1);
    return record(std::max(b0 - a1, a0 - b1));
  }
  bool testRaw(const Vec3& c) { // unit edge directions: |c| = sin(angle)
    const double l2 = c.squaredNorm();
    if (l2 <= kParallel2) return false;
    return test(c / std::sqrt(l2));
  }
  static double lowest(const GjkCore& c, const Vec3& u) {
    if (c.poly) {
      double mn = kInf;
      for (const Vec3& v : c.poly->vertices) mn = std::min(mn, u.dot(v));
      return mn;
    }
    double mn = c.hasG ? neg(u.dot(c.g)) : 0.0;
    for (int k = 0; k < 3; ++k) mn += std::min(u[k] * c.lo[k], u[k] * c.hi[k]);
    return mn;
  }
  // The facets of s. A polytope face n (offset o) is the facet of A - B whose far side holds
  // `other` alone, so one side suffices: gap = min over other of n . x - o.
  bool faces(const GjkCore& s, const GjkCore& other) {
    if (s.poly) {
      const auto& n = s.poly->faceNormals;
      const auto& o = s.poly->faceOffsets;
      for (size_t k = 0; k < n.size(); ++k)
        if (record(lowest(other, n[k]) - o[k])) return true;
      return false;
    }
    if (!s.hasAxes || !s.hasG) return false; // box facets are the bounding-box axes, done above
    for (int k = 0; k < 3; ++k)
      if (testRaw(Vec3::Unit(k).cross(s.gUnit))) return true;
    return false;
  }
  bool edgePairs() {
    if (a_.poly && b_.poly && !a_.poly->edges.empty() && !b_.poly->edges.empty()) return polyPolyEdges();
    const int na = edgeCount(a_), nb = edgeCount(b_);
    for (int i = 0; i < na; ++i) {
      const Vec3 e = edge(a_, i);
      for (int j = 0; j < nb; ++j)
        if (testRaw(e.cross(edge(b_, j)))) return true;
    }
    return false;
  }
  // Two polytopes: an edge pair is a facet of A - B only where the arc of A's edge crosses that of
  // -B's edge (Gregorius, "The Separating Axis Test between convex polyhedra", GDC 2013).
  bool polyPolyEdges() {
    const Polytope &A = *a_.poly, &B = *b_.poly;
    for (const Polytope::Edge& ea : A.edges) {
      const Vec3 &a = A.faceNormals[size_t(ea.face0)], &b = A.faceNormals[size_t(ea.face1)];
      const Vec3 bxa = b.cross(a);
      for (const Polytope::Edge& eb : B.edges) {
        const Vec3 c = -B.faceNormals[size_t(eb.face0)], d = -B.faceNormals[size_t(eb.face1)];
        const double cba = c.dot(bxa), dba = d.dot(bxa);
        if (cba * dba > kArcSlack) continue;
        const Vec3 dxc = d.cross(c);
        const double adc = a.dot(dxc), bdc = b.dot(dxc);
        if (adc * bdc > kArcSlack || cba * bdc < -kArcSlack) continue;
        if (testRaw(A.edgeDirs[size_t(ea.dir)].cross(B.edgeDirs[size_t(eb.dir)]))) return true;
      }
    }
    return false;
  }
  static int edgeCount(const GjkCore& s) {
    if (s.poly) return int(s.poly->edgeDirs.size());
    return (s.hasAxes ? 3 : 0) + (s.hasG ? 1 : 0);
  }
  static Vec3 edge(const GjkCore& s, int i) {
    if (s.poly) return s.poly->edgeDirs[i];
    if (s.hasAxes && i < 3) return Vec3::Unit(i);
    return s.gUnit;
  }

  const GjkCore& a_;
  const GjkCore& b_;
  double cap_;
  double best_ = -kInf;
  int state_ = 0;
};

// A polytope P against a box-and-segment core Z (box, swept box, capsule core) with P's precomputed
// box axes. Every candidate axis costs O(1) but Z's three e_k x g faces (P's extent over its
// vertices): P's faces one-sided; the edge pairs e x e_k from P's table; and e x g from the edge
// itself: that pair is a facet of P - Z only where the edge's arc on the Gauss map crosses the great
// circle normal to g (Z's g edges cover that circle), and there the edge is P's support along the
// facet normal.
//
// For a pair apart, an axis often gives the distance without GJK (witness()): a face and the
// support point beyond it, or two edges whose closest points lie inside both. The axes are tried
// cheapest first. The test ends at the first positive gap with such a witness; for a Z with a
// segment (swept box, capsule) at the first positive gap, GJK starting from that axis when it has
// no witness. That was measured cheaper than testing the remaining axes for a better one with a
// witness for those (capsule vs mount piece 270 -> 235 ns, swept box 330 -> 317 ns, 100 hot pairs),
// and dearer against a box (mount piece vs box 111 -> 131 ns: GJK against a box takes more steps).
class PolyZonoSat {
  static inline const Vec3 kUnit[3] = {Vec3::UnitX(), Vec3::UnitY(),
                                       Vec3::UnitZ()}; // without Unit(k)'s branches

public:
  PolyZonoSat(const Polytope& P, const GjkCore& z, double cap)
      : P_(P), z_(z), cap_(cap), zh_(0.5 * (z.hi - z.lo)), zc_(0.5 * (z.lo + z.hi)),
        tol_(1e-12 * (1.0 + P.bounds.size().maxCoeff() + P.bounds.hi.cwiseAbs().maxCoeff())) {}

  // The largest gap found (exact -depth when <= 0), a value >= cap as soon as one reaches it, or
  // the first positive gap with a witness (then exact()), or with a segment in Z the first positive
  // gap (a lower bound of the distance; exact() when it has a witness).
  double run() {
    bboxAxes() || faces() || (z_.hasG && segmentEdges()) || (z_.hasG && z_.hasAxes && zFaces()) ||
        (z_.hasAxes && boxAxes());
    return best_;
  }
  // best() is the distance between P and Z (only meaningful when it is > 0).
  bool exact() const { return exact_; }
  // The winning axis, a unit vector from P to Z.
  const Vec3& towardZ() const { return n_; }

private:
  enum Kind : int { kNone, kBBox, kFace, kEdgeG, kZFace, kBoxAxis };

  // Ends the test when the gap reaches cap, at a positive gap with a witness, or with a segment in Z
  // at any positive gap (GJK then gives the distance).
  bool record(double gap, const Vec3& n, Kind kind, int index) {
    if (!(gap > best_)) return false;
    best_ = gap, n_ = n, kind_ = kind, index_ = index;
    if (gap >= cap_) return true;
    if (gap > 0 && witness()) return exact_ = true;
    return gap > 0 && z_.hasG; // Z with a segment: GJK from here (see the class comment)
  }
  // Two-sided: the gap of Z beyond P along u or -u.
  bool record2(double zLo, double zHi, double pLo, double pHi, const Vec3& u, Kind kind, int index) {
    const double above = zLo - pHi, below = pLo - zHi;
    // Which side, by selects, not a branch (it mispredicts): the larger gap, and +-1 with the sign
    // bit set by a shift (GCC turns a ?: of two constants here into a branch).
    const bool down = !(above >= below);
    const uint64_t bits = 0x3ff0000000000000ULL | (uint64_t(down) << 63);
    double sign;
    std::memcpy(&sign, &bits, sizeof sign);
    return record(std::max(above, below), sign * u, kind, index);
  }

  double zMin(const Vec3& u) const { // min over Z of u . x
    double m = u.dot(zc_) - u.cwiseAbs().dot(zh_);
    if (z_.hasG) m += neg(u.dot(z_.g));
    return m;
  }
  Vec3 zSupport(const Vec3& d) const { // a point of Z extreme along d
    Vec3 q(d.x() > 0 ? z_.hi.x() : z_.lo.x(), d.y() > 0 ? z_.hi.y() : z_.lo.y(),
           d.z() > 0 ? z_.hi.z() : z_.lo.z());
    if (z_.hasG && d.dot(z_.g) > 0) q += z_.g;
    return q;
  }
  int pSupport(const Vec3& d) const {
    const auto& v = P_.vertices;
    int best = 0;
    double bd = d.dot(v[0]);
    for (size_t i = 1; i < v.size(); ++i) {
      const double x = d.dot(v[i]);
      if (x > bd) bd = x, best = int(i);
    }
    return best;
  }

  // Face f's normal from the structure-of-arrays table (the lines the face loop has read).
  Vec3 normal(size_t f) const {
    const size_t nf = P_.faceNormals.size();
    const double* t = P_.satTable.data();
    return Vec3(t[f], t[nf + f], t[2 * nf + f]);
  }
  // Polytope::planeExcess from the same table.
  double planeExcess(const Vec3& p) const {
    const size_t nf = P_.faceNormals.size();
    const double *nx = P_.satTable.data(), *ny = nx + nf, *nz = ny + nf, *rel = nz + nf;
    const Vec3 d = p - P_.vertices[0];
    double worst = -kInf;
    for (size_t f = 0; f < nf; ++f)
      worst = std::max(worst, nx[f] * d.x() + ny[f] * d.y() + nz[f] * d.z() - rel[f]);
    return worst;
  }

  bool bboxAxes() {
    const Aabb bz = z_.bounds();
    for (int k = 0; k < 3; ++k)
      if (record2(bz.lo[k], bz.hi[k], P_.bounds.lo[k], P_.bounds.hi[k], kUnit[k], kBBox, k)) return true;
    return false;
  }
  // P's faces, one-sided: gap = min over Z of n . x - o, from the structure-of-arrays table (the
  // loop vectorises); with a sweep, also n . g of each face for the arc tests of segmentEdges().
  bool faces() {
    const size_t nf = P_.faceNormals.size();
    double* gap = scratch(2 * nf);
    fg_ = gap + nf;
    const double *nx = P_.satTable.data(), *ny = nx + nf, *nz = ny + nf, *rel = nz + nf;
    supportGaps(nx, ny, nz, rel, nf, zc_ - P_.vertices[0], zh_, z_.hasG ? &z_.g : nullptr, gap, fg_);
    const double worst = maxOf(gap, nf);
    if (!(worst > best_)) return false;
    if (worst <= 0) return best_ = worst, false; // which face matters only for a pair apart
    const size_t wf = indexOf(gap, worst);
    return record(worst, normal(wf), kFace, int(wf));
  }

  // On an edge whose face normals n0, n1 lie on both sides of the great circle normal to g
  // (s_i = n_i . g of opposite signs), the arc crosses it at |s1| n0 + |s0| n1: normal to the edge
  // and to g, oriented out of P, with the edge as P's support. Edges near parallel to g (both s_i
  // near 0) are skipped as in kParallel2.
  bool segmentEdges() {
    const double* fg = fg_; // n . g per face, from faces()
    const double gg = z_.g.squaredNorm(), slack = kArcSlack * gg, parallel = kParallel2 * gg;
    const Polytope::Edge* edges = P_.edges.data();
    const size_t ne = P_.edges.size(), nf = P_.faceNormals.size();
    const double *nx = P_.satTable.data(), *ny = nx + nf, *nz = ny + nf;
    const Vec3* verts = P_.vertices.data();
    auto tryEdge = [&](size_t i) {
      const Polytope::Edge& e = edges[i];
      const double a = std::abs(fg[e.face1]), b = std::abs(fg[e.face0]);
      if (a * a + b * b <= parallel) return false;
      double ux = a * nx[e.face0] + b * nx[e.face1], uy = a * ny[e.face0] + b * ny[e.face1],
             uz = a * nz[e.face0] + b * nz[e.face1];
      const double inv = 1.0 / std::sqrt(ux * ux + uy * uy + uz * uz);
      ux *= inv, uy *= inv, uz *= inv;
      // Z's minimum along u (u is normal to g) against the edge's value.
      const Vec3& p0 = verts[e.v0];
      const double gap = ux * (zc_.x() - p0.x()) + uy * (zc_.y() - p0.y()) + uz * (zc_.z() - p0.z()) -
                         (std::abs(ux) * zh_.x() + std::abs(uy) * zh_.y() + std::abs(uz) * zh_.z());
      return gap > best_ && record(gap, Vec3(ux, uy, uz), kEdgeG, int(i));
    };
    if (!P_.faceEdgeMask.empty()) {
      // The crossing edges from the face/edge adjacency: an edge with exactly one face where
      // n . g > 0 has the XOR of the faces' edge sets; one that passes the product test with both
      // signs alike has a face with (n . g)^2 <= slack. A superset, checked exactly below, visited in
      // edge order as in the scan.
      const uint64_t* mask = P_.faceEdgeMask.data();
      uint64_t odd = 0, near = 0;
      for (size_t f = 0; f < nf; ++f) {
        odd ^= mask[f] & (uint64_t(0) - uint64_t(fg[f] > 0));
        near |= mask[f] & (uint64_t(0) - uint64_t(fg[f] * fg[f] <= slack));
      }
      for (uint64_t m = odd | near; m; m &= m - 1) {
        const size_t i = size_t(__builtin_ctzll(m));
        if (fg[edges[i].face0] * fg[edges[i].face1] > slack) continue;
        if (tryEdge(i)) return true;
      }
      return false;
    }
    // The crossing edges first, without a branch per edge.
    int buf[64];
    std::vector<int> heap;
    int* cross = buf;
    if (ne > 64) heap.resize(ne), cross = heap.data();
    size_t nc = 0;
    for (size_t i = 0; i < ne; ++i) {
      cross[nc] = int(i);
      nc += fg[edges[i].face0] * fg[edges[i].face1] <= slack;
    }
    for (size_t j = 0; j < nc; ++j)
      if (tryEdge(size_t(cross[j]))) return true;
    return false;
  }
  // Z's own facets e_k x g (both sides: Z is centrally symmetric).
  bool zFaces() {
    // The three axes first, then one pass over P's vertices for all of them (one loop exit to
    // predict instead of three), then the gaps in axis order as before.
    Vec3 u[3];
    bool ok[3];
    for (int k = 0; k < 3; ++k) {
      const Vec3 c = kUnit[k].cross(z_.gUnit);
      const double l2 = c.squaredNorm();
      ok[k] = l2 > kParallel2;
      u[k] = ok[k] ? Vec3(c / std::sqrt(l2)) : Vec3::Zero();
    }
    double p0[3] = {kInf, kInf, kInf}, p1[3] = {-kInf, -kInf, -kInf};
    for (const Vec3& v : P_.vertices)
      for (int k = 0; k < 3; ++k) {
        const double x = u[k].dot(v);
        p0[k] = std::min(p0[k], x);
        p1[k] = std::max(p1[k], x);
      }
    for (int k = 0; k < 3; ++k) {
      if (!ok[k]) continue;
      const double z0 = zMin(u[k]), z1 = z0 + u[k].cwiseAbs().dot(z_.hi - z_.lo) + std::abs(u[k].dot(z_.g));
      if (record2(z0, z1, p0[k], p1[k], u[k], kZFace, k)) return true;
    }
    return false;
  }
  // P's edge pairs with Z's box edges: |u . (zc - c)| - w - |u| . zh with P's centre c and half width
  // w along u, Z's centre and half width moved by s / 2 along a sweep (s = u . g).
  bool boxAxes() {
    const size_t nf = P_.faceNormals.size(), na = P_.boxAxes.size();
    if (na == 0) return false;
    const double *ux = P_.satTable.data() + 4 * nf, *uy = ux + na, *uz = uy + na, *ce = uz + na,
                 *hw = ce + na;
    const Vec3 d = zc_ - P_.vertices[0];
    double* gap = scratch(2 * na);
    double* off = gap + na;
    size_t i = 0;
    const V2 dx = splat(d.x()), dy = splat(d.y()), dz = splat(d.z()), hx = splat(zh_.x()),
             hy = splat(zh_.y()), hz = splat(zh_.z());
    if (z_.hasG) {
      const Vec3 hg = 0.5 * z_.g;
      const V2 gx = splat(hg.x()), gy = splat(hg.y()), gz = splat(hg.z());
      for (; i + 2 <= na; i += 2) {
        const V2 a = load2(ux + i), b = load2(uy + i), c = load2(uz + i);
        const V2 sv = a * gx + b * gy + c * gz, o = a * dx + b * dy + c * dz + sv - load2(ce + i);
        store2(off + i, o);
        store2(gap + i, abs2(o) - load2(hw + i) - (abs2(a) * hx + abs2(b) * hy + abs2(c) * hz) - abs2(sv));
      }
      for (; i < na; ++i) {
        const double sv = ux[i] * hg.x() + uy[i] * hg.y() + uz[i] * hg.z();
        off[i] = ux[i] * d.x() + uy[i] * d.y() + uz[i] * d.z() + sv - ce[i];
        gap[i] = std::abs(off[i]) - hw[i] -
                 (std::abs(ux[i]) * zh_.x() + std::abs(uy[i]) * zh_.y() + std::abs(uz[i]) * zh_.z()) -
                 std::abs(sv);
      }
    } else {
      for (; i + 2 <= na; i += 2) {
        const V2 a = load2(ux + i), b = load2(uy + i), c = load2(uz + i);
        const V2 o = a * dx + b * dy + c * dz - load2(ce + i);
        store2(off + i, o);
        store2(gap + i, abs2(o) - load2(hw + i) - (abs2(a) * hx + abs2(b) * hy + abs2(c) * hz));
      }
      for (; i < na; ++i) {
        off[i] = ux[i] * d.x() + uy[i] * d.y() + uz[i] * d.z() - ce[i];
        gap[i] = std::abs(off[i]) - hw[i] -
                 (std::abs(ux[i]) * zh_.x() + std::abs(uy[i]) * zh_.y() + std::abs(uz[i]) * zh_.z());
      }
    }
    const double worst = maxOf(gap, na);
    if (!(worst > best_)) return false;
    if (worst <= 0) return best_ = worst, false;
    const size_t wi = indexOf(gap, worst);
    const Vec3& u = P_.boxAxes[wi].u;
    return record(worst, off[wi] >= 0 ? u : Vec3(-u), kBoxAxis, int(wi));
  }

  // For the best axis n_ (gap best_ > 0): true when a point pair best_ apart along n_ realises it,
  // so that best_ is the distance (any axis's gap is a lower bound of it).
  bool witness() const {
    switch (kind_) {
    case kFace: { // Z's support point beyond the face lands on the face
      const Vec3 q = zSupport(-n_) - best_ * n_;
      return planeExcess(q) <= tol_;
    }
    case kZFace: { // P's support vertex beyond Z's face lands on it
      const Vec3 p = P_.vertices[size_t(pSupport(n_))] + best_ * n_;
      return insideZ(p);
    }
    case kBBox:
      return bboxWitness();
    case kBoxAxis:
      return edgesMeet(size_t(index_), kUnit[P_.boxAxes[size_t(index_)].k], false);
    case kEdgeG:
      return edgesMeet(size_t(index_), z_.gUnit, true);
    case kNone:
      break;
    }
    return false;
  }
  bool insideZ(const Vec3& p) const { // p in box (+) segment(g), within tol
    double t0 = 0, t1 = 1;
    for (int k = 0; k < 3; ++k) {
      const double lo = p[k] - z_.hi[k] - tol_, hi = p[k] - z_.lo[k] + tol_; // lo <= t g_k <= hi
      const double gk = z_.hasG ? z_.g[k] : 0.0;
      if (gk == 0) {
        if (lo > 0 || hi < 0) return false;
        continue;
      }
      double a = lo / gk, b = hi / gk;
      if (gk < 0) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
    }
    return t0 <= t1;
  }
  // A bounding-box axis: Z's face normal to e_k against P's extreme vertices.
  bool bboxWitness() const {
    // A capsule's core has no box: its end is a point, which lands within tol of one of P's
    // vertices only in degenerate cases (GJK then gives the same distance). Skipping the vertex scan
    // here saves a loop with data-dependent exits on most separated capsule pairs.
    if (!z_.hasAxes) return false;
    const int k = index_;
    const bool above = n_[k] > 0; // Z beyond P along +e_k
    Vec3 lo = z_.lo, hi = z_.hi;
    if (z_.hasG) {
      if (z_.g[k] == 0) return false;                     // that face is the box face swept: not a rectangle
      if ((z_.g[k] < 0) == above) lo += z_.g, hi += z_.g; // the end of the sweep faces P
    }
    const double ext = above ? P_.bounds.hi[k] : P_.bounds.lo[k];
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (const Vec3& v : P_.vertices)
      if (std::abs(v[k] - ext) <= tol_ && v[i] >= lo[i] - tol_ && v[i] <= hi[i] + tol_ &&
          v[j] >= lo[j] - tol_ && v[j] <= hi[j] + tol_)
        return true;
    return false;
  }
  // Edge-edge axis n_ = e x f (f = e_k of Z's box, or g): the distance is the gap when an edge of P
  // with direction e, extreme along n_, and Z's f edge extreme the other way have their closest
  // points inside both. `index` is the box axis (f = e_k) or P's edge (f = g).
  bool edgesMeet(size_t index, const Vec3& f, bool fIsG) const {
    const Vec3& u = n_; // from P to Z
    // Z's edge q + b f, b in [0, len]: the corner minimising u . x off f, unique unless u has a zero
    // component there (then Z's support is a face).
    Vec3 q = z_.lo;
    double len;
    int k = -1;
    if (!fIsG) {
      k = f.x() != 0 ? 0 : f.y() != 0 ? 1 : 2;
      len = z_.hi[k] - z_.lo[k];
      if (z_.hasG) {
        const double s = u.dot(z_.g);
        if (std::abs(s) <= tol_) return false;
        if (s < 0) q += z_.g;
      }
    } else {
      len = z_.g.norm();
    }
    for (int j = 0; j < 3; ++j) {
      if (j == k) continue;
      if (u[j] == 0 && z_.hi[j] > z_.lo[j]) return false;
      q[j] += u[j] > 0 ? 0.0 : z_.hi[j] - z_.lo[j];
    }
    const double top =
        fIsG ? u.dot(P_.vertices[size_t(P_.edges[index].v0)]) : u.dot(P_.vertices[size_t(pSupport(u))]);
    auto meets = [&](const Polytope::Edge& pe) {
      const Vec3 &p0 = P_.vertices[size_t(pe.v0)], &p1 = P_.vertices[size_t(pe.v1)];
      if (u.dot(p0) < top - tol_ || u.dot(p1) < top - tol_) return false;
      // Closest points of the lines p0 + a e (a in [0, 1]) and q + b f.
      const Vec3 e = p1 - p0, r = p0 - q;
      const double ee = e.squaredNorm(), ef = e.dot(f), ff = f.squaredNorm();
      const double re = r.dot(e), rf = r.dot(f), den = ee * ff - ef * ef;
      if (!(den > 0)) return false;
      const double a = (ef * rf - ff * re) / den, b = (ee * rf - ef * re) / den;
      const double ta = tol_ / std::sqrt(ee);
      return a >= -ta && a <= 1 + ta && b >= -tol_ && b <= len + tol_;
    };
    if (fIsG) return meets(P_.edges[index]);
    const int dir = P_.boxAxes[index].dir;
    for (const Polytope::Edge& pe : P_.edges)
      if (pe.dir == dir && meets(pe)) return true;
    return false;
  }

  // Room for per-axis values: on the stack for the usual small polytopes.
  double* scratch(size_t n) {
    if (n <= sizeof(buf_) / sizeof(double)) return buf_;
    heap_.resize(n);
    return heap_.data();
  }

  const Polytope& P_;
  const GjkCore& z_;
  double cap_;
  double buf_[128];
  std::vector<double> heap_;
  double* fg_ = nullptr;
  Vec3 zh_, zc_;
  double tol_;
  double best_ = -kInf;
  Vec3 n_ = Vec3::Zero();
  Kind kind_ = kNone;
  int index_ = -1;
  bool exact_ = false;
};

double generalSd(const GjkCore& a, const GjkCore& b, double cap) {
  const double rr = a.radius + b.radius;
  const double coreCap = cap + rr;
  const bool pz = a.poly && !b.poly, zp = b.poly && !a.poly;
  if ((pz || zp) && (pz ? a : b).poly->boxAxesReady) {
    const GjkCore& p = pz ? a : b;
    const GjkCore& z = pz ? b : a;
    PolyZonoSat sat(*p.poly, z, coreCap);
    const double best = sat.run();
    if (best <= 0 || best >= coreCap || sat.exact()) return best - rr;
    const Vec3 towardB = pz ? sat.towardZ() : Vec3(-sat.towardZ());
    return std::max(gjkCoreDistance(a, b, coreCap, &towardB), best) - rr;
  }
  Sat sat(a, b, coreCap);
  const int state = sat.run();
  if (state != 2) return sat.best() - rr;
  const double d = gjkCoreDistance(a, b, coreCap);
  return std::max(d, sat.best()) - rr;
}

inline bool isPolytope(const Shape& s) { return s.kind == ShapeKind::Polytope && !s.poly->isAabb; }

// The box-and-segment form of a non-polytope shape: [lo, hi] (+) segment(g).
struct BoxSeg {
  Vec3 lo, hi, g;
  bool hasG;
};

inline BoxSeg boxPart(const Shape& s) {
  if (s.kind == ShapeKind::SweptBox) return {s.box.lo, s.box.hi, s.sweep, !s.sweep.isZero(0)};
  if (s.kind == ShapeKind::Capsule) return {s.a, s.a, s.b - s.a, s.b != s.a};
  const Aabb& b = s.kind == ShapeKind::Polytope ? s.poly->bounds : s.box; // Polytope here: an isAabb one
  return {b.lo, b.hi, Vec3::Zero(), false};
}

inline double radiusOf(const Shape& s) { return s.kind == ShapeKind::Capsule ? s.radius : 0.0; }

} // namespace

double signedDistanceBelow(const Shape& a, const Shape& b, double cap) {
  if (a.kind == ShapeKind::Box && b.kind == ShapeKind::Box) return boxBoxSd(a.box, b.box);
  if (a.kind == ShapeKind::Capsule && b.kind == ShapeKind::Capsule)
    return std::sqrt(segSegDistSq(a.a, a.b, b.a, b.b)) - a.radius - b.radius;
  MW_ASSERT(a.kind != ShapeKind::Polytope || a.poly, "Polytope shape without a polytope");
  MW_ASSERT(b.kind != ShapeKind::Polytope || b.poly, "Polytope shape without a polytope");
  if (!isPolytope(a) && !isPolytope(b)) {
    const BoxSeg pa = boxPart(a), pb = boxPart(b);
    const double rr = radiusOf(a) + radiusOf(b);
    const Zono z{pa.lo - pb.hi, pa.hi - pb.lo, pa.g, -pb.g, pa.hasG, pb.hasG};
    return zonoSd(z, cap + rr) - rr;
  }
  if (isPolytope(a) != isPolytope(b)) {
    const Shape& ps = isPolytope(a) ? a : b;
    const Shape& zs = isPolytope(a) ? b : a;
    if (ps.poly->isOrientedBox && zs.kind == ShapeKind::Capsule)
      return segmentOBoxSd(zs.a, zs.b - zs.a, zs.b != zs.a, *ps.poly, cap + zs.radius) - zs.radius;
    if (ps.poly->isOrientedBox && zs.kind == ShapeKind::SweptBox) return sweptBoxOBoxSd(zs, ps, cap);
  }
  return generalSd(GjkCore::of(a), GjkCore::of(b), cap);
}

double signedDistance(const Shape& a, const Shape& b) { return signedDistanceBelow(a, b, kInf); }

bool overlapsBeyond(const Shape& a, const Shape& b, double tol) {
  return signedDistanceBelow(a, b, -tol) < -tol;
}

double signedDistance(const Vec3& p, const Shape& s) {
  return signedDistanceBelow(Shape::makeCapsule(p, p, 0.0), s, kInf);
}

double gjkDistance(const Shape& a, const Shape& b) {
  const GjkCore ca = GjkCore::of(a), cb = GjkCore::of(b);
  return std::max(0.0, gjkCoreDistance(ca, cb, kInf) - ca.radius - cb.radius);
}

} // namespace mw
