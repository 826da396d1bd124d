#include "core/geometry/distance_witness.h"

#include "core/geometry/gjk.h"
#include "core/geometry/signed_distance.h"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mw {
namespace {

// Separating axes closer than this (|u . v| above 1 - it) count as one direction.
constexpr double kSameAxis = 1e-12;

// Over every candidate axis of two cores (their face normals and the cross products of their edge
// directions, both orientations: a superset of the facet normals of a - b, so exact for an
// overlap), the largest gap of b beyond a, its axis, and the largest gap along any other direction.
struct AxisChoice {
  double best = -kInf, second = -kInf;
  Vec3 n = Vec3::UnitX();

  void consider(const Vec3& u, double gap) {
    if (gap > best) {
      if (std::abs(u.dot(n)) < 1 - kSameAxis) second = std::max(second, best);
      best = gap, n = u;
    } else if (std::abs(u.dot(n)) < 1 - kSameAxis) {
      second = std::max(second, gap);
    }
  }
};

void faceAxes(const GjkCore& c, std::vector<Vec3>& out) {
  if (c.poly) {
    out.insert(out.end(), c.poly->faceNormals.begin(), c.poly->faceNormals.end());
    return;
  }
  if (!c.hasAxes) return; // a capsule's core is a segment: no faces
  for (int k = 0; k < 3; ++k) out.push_back(Vec3::Unit(k));
  if (c.hasG)
    for (int k = 0; k < 3; ++k) out.push_back(Vec3::Unit(k).cross(c.gUnit));
}

void edgeDirections(const GjkCore& c, std::vector<Vec3>& out) {
  if (c.poly) {
    out.insert(out.end(), c.poly->edgeDirs.begin(), c.poly->edgeDirs.end());
    return;
  }
  if (c.hasAxes)
    for (int k = 0; k < 3; ++k) out.push_back(Vec3::Unit(k));
  if (c.hasG) out.push_back(c.gUnit);
}

AxisChoice deepestAxis(const GjkCore& a, const GjkCore& b) {
  std::vector<Vec3> axes, ea, eb;
  faceAxes(a, axes);
  faceAxes(b, axes);
  edgeDirections(a, ea);
  edgeDirections(b, eb);
  for (const Vec3& e : ea)
    for (const Vec3& f : eb) axes.push_back(e.cross(f));
  AxisChoice choice;
  for (const Vec3& raw : axes) {
    const double l2 = raw.squaredNorm();
    if (!(l2 > kParallelAxis2)) continue;
    const Vec3 u = raw / std::sqrt(l2);
    double a0, a1, b0, b1;
    a.interval(u, a0, a1);
    b.interval(u, b0, b1);
    choice.consider(u, b0 - a1);
    choice.consider(-u, a0 - b1);
  }
  return choice;
}

// Which end of s's segment supports it along d: 1 far, 0 near, 0.5 a tie.
double endShare(const Shape& s, const Vec3& d) {
  Vec3 g;
  if (s.kind == ShapeKind::SweptBox)
    g = s.sweep;
  else if (s.kind == ShapeKind::Capsule)
    g = s.b - s.a;
  else
    return 0.0;
  const double gn = g.norm();
  if (!(gn > 0)) return 0.0;
  const double c = d.dot(g) / gn;
  if (c > 1e-9) return 1.0;
  if (c < -1e-9) return 0.0;
  return 0.5;
}

} // namespace

DistanceWitness signedDistanceWitness(const Shape& a, const Shape& b) {
  DistanceWitness w;
  w.delta = signedDistance(a, b);
  const GjkCore ca = GjkCore::of(a), cb = GjkCore::of(b);
  const Aabb ba = ca.bounds(), bb = cb.bounds();
  const double scale = 1.0 + std::max(ba.size().maxCoeff(), bb.size().maxCoeff()) +
                       std::max(ba.hi.cwiseAbs().maxCoeff(), bb.hi.cwiseAbs().maxCoeff());
  const double core = w.delta + ca.radius + cb.radius;  // distance of the cores, or minus their overlap
  if (std::abs(core) <= 1e-9 * scale) w.smooth = false; // the normal flips as the cores pass
  if (core > 0) {
    GjkWitness g;
    gjkCoreWitness(ca, cb, nullptr, g);
    const double vn = g.v.norm();
    if (vn > 0) w.normal = -g.v / vn;
    w.pointA = g.pa + ca.radius * w.normal;
    w.pointB = g.pb - cb.radius * w.normal;
  } else {
    const AxisChoice axis = deepestAxis(ca, cb);
    w.normal = axis.n;
    if (axis.second >= axis.best - 1e-9 * scale) w.smooth = false;
    w.pointA = ca.support(w.normal) + ca.radius * w.normal;
    w.pointB = cb.support(-w.normal) - cb.radius * w.normal;
  }
  w.endA = endShare(a, w.normal);
  w.endB = endShare(b, -w.normal);
  return w;
}

} // namespace mw
