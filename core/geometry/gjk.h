// GJK distance between the polyhedral cores of shapes (a capsule's core is its segment; radii are
// handled by the callers). Written for the signed-distance kernels; allocation-free.
#pragma once

#include "core/geometry/shape.h"

namespace mw {

// A shape's core as the separating-axis and GJK code sees it: either a polytope, or the box
// [lo, hi] (+) segment(g). A capsule core is the point box [a, a] (+) segment(b - a), without the
// box's axes as edges or faces (hasAxes = false).
struct GjkCore {
  const Polytope* poly = nullptr;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero(), g = Vec3::Zero(), gUnit = Vec3::Zero();
  bool hasG = false, hasAxes = true;
  double radius = 0.0;

  static GjkCore of(const Shape& s) {
    GjkCore c;
    switch (s.kind) {
    case ShapeKind::Box:
      c.lo = s.box.lo, c.hi = s.box.hi;
      break;
    case ShapeKind::SweptBox:
      c.lo = s.box.lo, c.hi = s.box.hi, c.g = s.sweep;
      break;
    case ShapeKind::Capsule:
      c.lo = c.hi = s.a, c.g = s.b - s.a, c.hasAxes = false, c.radius = s.radius;
      break;
    case ShapeKind::Polytope:
      MW_ASSERT(s.poly, "Polytope shape without a polytope");
      if (s.poly->isAabb)
        c.lo = s.poly->bounds.lo, c.hi = s.poly->bounds.hi;
      else
        c.poly = s.poly;
      break;
    }
    const double gn = c.g.norm();
    c.hasG = gn > 0;
    if (c.hasG) c.gUnit = c.g / gn;
    return c;
  }

  Aabb bounds() const {
    if (poly) return poly->bounds;
    return Aabb(lo + g.cwiseMin(Vec3::Zero()), hi + g.cwiseMax(Vec3::Zero()));
  }
  // Extent [mn, mx] of the core along u.
  void interval(const Vec3& u, double& mn, double& mx) const {
    if (poly) {
      const auto& v = poly->vertices;
      mn = mx = u.dot(v[0]);
      for (size_t i = 1; i < v.size(); ++i) {
        const double x = u.dot(v[i]);
        mn = std::min(mn, x);
        mx = std::max(mx, x);
      }
      return;
    }
    mn = mx = 0;
    for (int k = 0; k < 3; ++k) {
      const double a = u[k] * lo[k], b = u[k] * hi[k];
      mn += std::min(a, b);
      mx += std::max(a, b);
    }
    if (hasG) {
      const double s = u.dot(g);
      if (s > 0)
        mx += s;
      else
        mn += s;
    }
  }
  Vec3 support(const Vec3& d) const {
    if (poly) {
      const auto& v = poly->vertices;
      size_t best = 0;
      double bd = d.dot(v[0]);
      for (size_t i = 1; i < v.size(); ++i) {
        const double x = d.dot(v[i]);
        if (x > bd) bd = x, best = i;
      }
      return v[best];
    }
    Vec3 p(d.x() >= 0 ? hi.x() : lo.x(), d.y() >= 0 ? hi.y() : lo.y(), d.z() >= 0 ? hi.z() : lo.z());
    if (hasG && d.dot(g) > 0) p += g;
    return p;
  }
};

// The closest points GJK ends with: v = pa - pb is the point of A - B nearest the origin.
struct GjkWitness {
  Vec3 v = Vec3::Zero(), pa = Vec3::Zero(), pb = Vec3::Zero();
  bool intersect = false;
};

// Distance between the cores a and b (0 when they intersect). When the lower bound proves the
// distance is at least `cap`, stops early and returns that bound (a value >= cap). `towardB`, when
// given, is a guess of the direction from a to b (a separating axis), to start from.
double gjkCoreDistance(const GjkCore& a, const GjkCore& b, double cap, const Vec3* towardB = nullptr);

// The same without a cap, with the closest points (for the derivative of the distance).
double gjkCoreWitness(const GjkCore& a, const GjkCore& b, const Vec3* towardB, GjkWitness& out);

} // namespace mw
