// What the first derivatives of the signed distance delta need (groundwork for the analytic gradient
// of J, issue 13): the separating axis and the features of both shapes that realise delta.
//
// delta(a, b) = max over unit u of [min over b of u . y - max over a of u . x] (the distance when
// apart, minus the penetration depth when overlapping), so by Danskin's theorem its derivative, where
// the maximising u is unique, is that of the bracket at u = normal:
//   - translating b by t changes delta by normal . t, translating a by t by -normal . t;
//   - a swept box is box (+) segment [0, sweep] (the box's positions at the two ends of its path) and
//     a capsule is ball (+) segment [a, b], so the support along a direction comes from one end of the
//     segment: moving the end of a's segment that supports it along +normal by t changes delta by
//     -normal . t, moving the other end changes nothing; for b, the end supporting -normal, by
//     +normal . t. endA / endB say which end: 1 the far one (box + sweep, or b), 0 the near one (the
//     box, or a);
//   - any rigid motion: d(delta) = normal . (vB - vA), vA and vB the velocities of pointA and pointB.
#pragma once

#include "core/geometry/shape.h"

namespace mw {

struct DistanceWitness {
  double delta = 0.0;          // signedDistance(a, b)
  Vec3 normal = Vec3::UnitX(); // unit, from a toward b
  Vec3 pointA = Vec3::Zero();  // a point of a extreme along +normal (radius included)
  Vec3 pointB = Vec3::Zero();  // a point of b extreme along -normal; apart: pointB - pointA = delta * normal
  // Which segment end supports a (along +normal) and b (along -normal): 1 far, 0 near, 0.5 a tie
  // (the normal numerically normal to the segment: delta is then not differentiable in either end
  // alone, only in both together, which is a translation).
  double endA = 0.0, endB = 0.0;
  // False where delta is not differentiable in translations (the formulas above then give one
  // subgradient): two separating axes within 1e-9 mm of each other in an overlap, or cores touching.
  bool smooth = true;
};

// delta with the separating axis and the support features; shapes of any kind.
DistanceWitness signedDistanceWitness(const Shape& a, const Shape& b);

} // namespace mw
