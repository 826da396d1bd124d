#include "core/geometry/signed_distance.h"

#include "core/geometry/gjk.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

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
// box axes: every candidate axis in O(1) except the few edge x g ones, and no early exit on
// separation, so that the winning axis can often give the distance without GJK.
class PolyZonoSat {
public:
  PolyZonoSat(const Polytope& P, const GjkCore& z, double cap)
      : P_(P), z_(z), cap_(cap), zh_(0.5 * (z.hi - z.lo)), zc_(0.5 * (z.lo + z.hi)) {}

  // The largest gap (exact -depth when <= 0); a value >= cap as soon as one reaches it.
  double run() {
    const Aabb bz = z_.bounds();
    for (int k = 0; k < 3; ++k) {
      if (record(bz.lo[k] - P_.bounds.hi[k], kAxisAbove + k)) return best_;
      if (record(P_.bounds.lo[k] - bz.hi[k], kAxisBelow + k)) return best_;
    }
    // P's faces, one-sided: gap = min over Z of n . x - o. Only the largest is recorded: a pair
    // overlapping needs them all anyway.
    {
      double worst = -kInf;
      int wf = 0;
      const size_t nf = P_.faceNormals.size();
      for (size_t f = 0; f < nf; ++f) {
        const Vec3& n = P_.faceNormals[f];
        double gap = n.dot(zc_) - n.cwiseAbs().dot(zh_) - P_.faceOffsets[f];
        if (z_.hasG) gap += neg(n.dot(z_.g));
        if (gap > worst) worst = gap, wf = int(f);
      }
      if (record(worst, wf)) return best_;
    }
    if (z_.hasG) {
      if (z_.hasAxes)
        for (int k = 0; k < 3; ++k) // Z's own facets e_k x g
          if (testRaw(Vec3::Unit(k).cross(z_.gUnit))) return best_;
      if (segmentEdges()) return best_;
    }
    if (z_.hasAxes) {
      const Vec3 d = zc_ - P_.vertices[0];
      double worst = -kInf;
      int wi = 0;
      const size_t na = P_.boxAxes.size();
      if (z_.hasG) { // the sweep moves Z's centre and half width by s / 2
        const Vec3 hg = 0.5 * z_.g;
        for (size_t i = 0; i < na; ++i) {
          const Polytope::BoxAxis& ax = P_.boxAxes[i];
          const double s = ax.u.dot(hg);
          const double gap =
              std::abs(ax.u.dot(d) + s - ax.centre) - ax.halfWidth - ax.u.cwiseAbs().dot(zh_) - std::abs(s);
          if (gap > worst) worst = gap, wi = int(i);
        }
      } else {
        for (size_t i = 0; i < na; ++i) {
          const Polytope::BoxAxis& ax = P_.boxAxes[i];
          const double gap = std::abs(ax.u.dot(d) - ax.centre) - ax.halfWidth - ax.u.cwiseAbs().dot(zh_);
          if (gap > worst) worst = gap, wi = int(i);
        }
      }
      if (record(worst, kBoxAxis - wi)) return best_;
    }
    return best_;
  }

  // For a separated pair: true when the winning axis is realised by a pair of points, so that best
  // is the exact distance without GJK: a face of P and Z's support point beyond it, Z's face and a
  // vertex of P, or an edge of each whose closest points are inside both.
  bool bestIsDistance() const {
    if (best_ <= 0 || tag_ == kOther) return false;
    const double tol = 1e-12 * (1.0 + P_.bounds.size().maxCoeff() + P_.bounds.hi.cwiseAbs().maxCoeff());
    if (tag_ <= kBoxAxis) return edgesMeet(P_.boxAxes[size_t(kBoxAxis - tag_)], tol);
    if (tag_ >= 0) {
      const Vec3& n = P_.faceNormals[size_t(tag_)];
      Vec3 q(n.x() > 0 ? z_.lo.x() : z_.hi.x(), n.y() > 0 ? z_.lo.y() : z_.hi.y(),
             n.z() > 0 ? z_.lo.z() : z_.hi.z());
      if (z_.hasG && n.dot(z_.g) < 0) q += z_.g;
      return P_.planeExcess(q - best_ * n) <= tol;
    }
    // A bounding-box axis: Z's face normal to e_k against P's extreme vertices.
    const bool above = tag_ >= kAxisAbove; // Z beyond P along +e_k (kAxisAbove + k)
    const int k = tag_ - (above ? kAxisAbove : kAxisBelow);
    Vec3 lo = z_.lo, hi = z_.hi;
    if (z_.hasG) {
      if (z_.g[k] == 0) return false;                     // that face is the box face swept: not a rectangle
      if ((z_.g[k] < 0) == above) lo += z_.g, hi += z_.g; // the end of the sweep faces P
    }
    const double ext = above ? P_.bounds.hi[k] : P_.bounds.lo[k];
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (const Vec3& v : P_.vertices)
      if (std::abs(v[k] - ext) <= tol && v[i] >= lo[i] && v[i] <= hi[i] && v[j] >= lo[j] && v[j] <= hi[j])
        return true;
    return false;
  }
  // The winning axis, pointing from P to Z; zero when it is not known cheaply.
  Vec3 towardZ() const {
    if (tag_ >= 0) return P_.faceNormals[size_t(tag_)];
    if (tag_ >= kAxisBelow && tag_ < kAxisBelow + 3) return -Vec3::Unit(tag_ - kAxisBelow);
    if (tag_ >= kAxisAbove && tag_ < kAxisAbove + 3) return Vec3::Unit(tag_ - kAxisAbove);
    return Vec3::Zero();
  }

private:
  // tag >= 0: a face of P; kAxisAbove / kAxisBelow + k: bounding-box axis k with Z above / below P;
  // kBoxAxis - i: P.boxAxes[i].
  static constexpr int kOther = -1, kAxisAbove = -10, kAxisBelow = -20, kBoxAxis = -100;

  // Edge-edge axis u = e x e_k: the distance is the gap when an edge of P extreme along u (towards
  // Z) and Z's e_k edge extreme the other way have their closest points inside both.
  bool edgesMeet(const Polytope::BoxAxis& ax, double tol) const {
    const Vec3 d = zc_ - P_.vertices[0];
    const double s = z_.hasG ? ax.u.dot(z_.g) : 0.0;
    const Vec3 u = ax.u.dot(d) + 0.5 * s - ax.centre >= 0 ? ax.u : Vec3(-ax.u); // from P to Z
    // Z's edge: the corner coordinates off axis k minimise u . x; ties make it a face: give up.
    const int k = ax.k;
    Vec3 q = z_.lo;
    for (int j = 0; j < 3; ++j) {
      if (j == k) continue;
      if (u[j] == 0) return false;
      q[j] = u[j] > 0 ? z_.lo[j] : z_.hi[j];
    }
    if (z_.hasG) {
      if (s == 0) return false;
      if ((u.dot(z_.g) < 0)) q += z_.g;
    }
    const double t0 = q[k], t1 = q[k] + (z_.hi[k] - z_.lo[k]);
    // P's edges with that direction at its maximum along u.
    const double top =
        u.dot(P_.vertices[0]) + (u == ax.u ? ax.centre + ax.halfWidth : -ax.centre + ax.halfWidth);
    const Vec3& e = P_.edgeDirs[size_t(ax.dir)];
    for (const Polytope::Edge& pe : P_.edges) {
      if (pe.dir != ax.dir) continue;
      const Vec3 &p0 = P_.vertices[size_t(pe.v0)], &p1 = P_.vertices[size_t(pe.v1)];
      if (u.dot(p0) < top - tol || u.dot(p1) < top - tol) continue;
      // Closest points of the lines p0 + a e and q + b e_k (b measured from q[k] = 0).
      Vec3 r = p0 - q;
      r[k] += q[k];                           // q with its k coordinate at 0
      const double c = e[k], den = 1 - c * c; // |e x e_k|^2 > 0 for a box axis
      const double re = r.dot(e), rk = r[k];
      const double a = (c * rk - re) / den, b = (rk - c * re) / den;
      const double len = (p1 - p0).dot(e);
      const double lo = std::min(0.0, len), hi = std::max(0.0, len);
      if (a >= lo - tol && a <= hi + tol && b >= t0 - tol && b <= t1 + tol) return true;
    }
    return false;
  }

  bool record(double gap, int tag) {
    if (gap > best_) best_ = gap, tag_ = tag;
    return gap >= cap_;
  }
  bool testRaw(const Vec3& c) {
    const double l2 = c.squaredNorm();
    if (l2 <= kParallel2) return false;
    const Vec3 u = c / std::sqrt(l2);
    double p0 = kInf, p1 = -kInf, z0, z1;
    for (const Vec3& v : P_.vertices) {
      const double x = u.dot(v);
      p0 = std::min(p0, x);
      p1 = std::max(p1, x);
    }
    z_.interval(u, z0, z1);
    return record(std::max(z0 - p1, p0 - z1), kOther);
  }
  // e x g matters only for edges whose arc crosses the great circle normal to g (the arcs of Z's
  // g edges cover that circle).
  bool segmentEdges() {
    uint64_t done[4] = {0, 0, 0, 0}; // directions already tested (the first 256)
    for (const Polytope::Edge& e : P_.edges) {
      const double s0 = P_.faceNormals[size_t(e.face0)].dot(z_.gUnit),
                   s1 = P_.faceNormals[size_t(e.face1)].dot(z_.gUnit);
      if (s0 * s1 > kArcSlack) continue;
      if (e.dir < 256) {
        uint64_t& w = done[e.dir >> 6];
        const uint64_t bit = uint64_t(1) << (e.dir & 63);
        if (w & bit) continue;
        w |= bit;
      }
      if (testRaw(P_.edgeDirs[size_t(e.dir)].cross(z_.gUnit))) return true;
    }
    return false;
  }

  const Polytope& P_;
  const GjkCore& z_;
  double cap_;
  Vec3 zh_, zc_;
  double best_ = -kInf;
  int tag_ = kOther;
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
    if (best <= 0 || best >= coreCap || sat.bestIsDistance()) return best - rr;
    const Vec3 towardB = pz ? sat.towardZ() : Vec3(-sat.towardZ());
    return std::max(gjkCoreDistance(a, b, coreCap, towardB.isZero(0) ? nullptr : &towardB), best) - rr;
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
