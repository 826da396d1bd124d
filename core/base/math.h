// Vector types for the core: Eigen, double precision, millimetres.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <vector>

namespace mw {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();

// Unit e1, e2 with (a, e1, e2) orthogonal: e1 = a x (the axis least aligned with a). `a` is unit.
inline void orthonormalBasis(const Vec3& a, Vec3& e1, Vec3& e2) {
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(a[i]) < std::abs(a[k])) k = i;
  e1 = a.cross(Vec3::Unit(k)).normalized();
  e2 = a.cross(e1);
}

// The vertices of a prism around the segment a-b whose section is a regular `sides`-gon of
// circumradius r, half a step off the basis axes: a ring point at a, then its twin at b.
inline std::vector<Vec3> prismPoints(const Vec3& a, const Vec3& b, double r, int sides) {
  Vec3 e1, e2;
  orthonormalBasis((b - a).normalized(), e1, e2);
  std::vector<Vec3> pts;
  pts.reserve(size_t(2 * sides));
  for (int i = 0; i < sides; ++i) {
    const double t = 2 * kPi * (i + 0.5) / sides;
    const Vec3 off = r * (std::cos(t) * e1 + std::sin(t) * e2);
    pts.push_back(a + off);
    pts.push_back(b + off);
  }
  return pts;
}

inline bool isFinite(const Vec3& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// Axis-aligned box; empty when lo > hi on some axis.
struct Aabb {
  Vec3 lo = Vec3::Constant(kInf);
  Vec3 hi = Vec3::Constant(-kInf);

  Aabb() = default;
  Aabb(const Vec3& lo_, const Vec3& hi_) : lo(lo_), hi(hi_) {}

  bool empty() const { return (lo.array() > hi.array()).any(); }
  void extend(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void extend(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  Aabb inflated(double r) const { return Aabb(lo.array() - r, hi.array() + r); }
  Aabb translated(const Vec3& t) const { return Aabb(lo + t, hi + t); }
  Vec3 center() const { return 0.5 * (lo + hi); }
  Vec3 size() const { return hi - lo; }
  double volume() const { return empty() ? 0.0 : size().prod(); }
  // Largest per-axis gap; > 0 means the boxes are apart by at least that much.
  double gap(const Aabb& b) const { return (lo - b.hi).cwiseMax(b.lo - hi).maxCoeff(); }
  bool overlaps(const Aabb& b, double slack = 0.0) const { return gap(b) < slack; }
};

} // namespace mw
