// Random shapes at millimetre scale for the geometry tests and kernel_bench: boxes 5-80 mm, sweeps
// up to 50 mm, fastener capsules, mount-piece-like polytopes of 8-16 vertices and tilted pillars
// (oriented boxes); pairs placed so that most overlap by up to ~10 mm or are a few mm apart.
#pragma once

#include "core/base/rng.h"
#include "core/geometry/polytope.h"
#include "core/geometry/shape.h"

#include <deque>

namespace mw::test {

inline Vec3 randomUnit(Rng& rng) {
  Vec3 v;
  do v = Vec3(rng.gauss(), rng.gauss(), rng.gauss());
  while (v.norm() < 1e-6);
  return v.normalized();
}

inline Aabb randomBox(Rng& rng, const Vec3& centre, double minSize = 5, double maxSize = 80) {
  const Vec3 h(0.5 * rng.uniform(minSize, maxSize), 0.5 * rng.uniform(minSize, maxSize),
               0.5 * rng.uniform(minSize, maxSize));
  return Aabb(centre - h, centre + h);
}

inline Shape randomSweptBox(Rng& rng, const Vec3& centre) {
  const Aabb b = randomBox(rng, centre, 5, 50);
  Vec3 sweep = randomUnit(rng) * rng.uniform(1, 50);
  if (rng.chance(0.3)) { // paths are often axis-aligned
    const int k = rng.below(3);
    sweep = Vec3::Zero();
    sweep[k] = rng.uniform(-50, 50);
  }
  return Shape::makeSweptBox(b.translated(-0.5 * sweep), sweep);
}

inline Shape randomCapsule(Rng& rng, const Vec3& centre) {
  Vec3 dir = randomUnit(rng);
  if (rng.chance(0.3)) {
    dir = Vec3::Zero();
    dir[rng.below(3)] = rng.chance(0.5) ? 1 : -1;
  }
  const double len = rng.uniform(10, 60);
  return Shape::makeCapsule(centre - 0.5 * len * dir, centre + 0.5 * len * dir, rng.uniform(1, 3));
}

// A mount-piece-like polytope: the hull of 8-16 points in a random box of 5-40 mm.
inline Polytope randomPolytope(Rng& rng, const Vec3& centre, int minVerts = 8, int maxVerts = 16) {
  for (;;) {
    const Aabb b = randomBox(rng, centre, 5, 40);
    const int n = minVerts + rng.below(maxVerts - minVerts + 1);
    std::vector<Vec3> pts;
    for (int i = 0; i < n; ++i)
      pts.push_back(Vec3(rng.uniform(b.lo.x(), b.hi.x()), rng.uniform(b.lo.y(), b.hi.y()),
                         rng.uniform(b.lo.z(), b.hi.z())));
    auto p = Polytope::fromPoints(pts);
    if (p && int(p->vertices.size()) >= minVerts) return std::move(p).value();
  }
}

// A mount piece as core/model/mount_builder.cpp makes one for a screw that is not axis-aligned: a
// pillar (a box 3.5-6 mm square, 5-30 mm long) in a rotated frame.
inline Polytope randomOrientedBox(Rng& rng, const Vec3& centre) {
  const Mat3 r = Eigen::AngleAxisd(rng.uniform(0.05, kPi - 0.05), randomUnit(rng)).toRotationMatrix();
  const double w = 0.5 * rng.uniform(3.5, 6.0), l = 0.5 * rng.uniform(5, 30);
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.push_back(centre + r * Vec3(i & 1 ? w : -w, i & 2 ? w : -w, i & 4 ? l : -l));
  return Polytope::fromPoints(pts).value();
}

// Places the second shape's centre so the pair overlaps or nearly touches.
inline Vec3 nearCentre(Rng& rng, const Vec3& c, double reach) {
  return c + Vec3(rng.uniform(-reach, reach), rng.uniform(-reach, reach), rng.uniform(-reach, reach));
}

// Owns the polytopes that Polytope shapes point to.
struct ShapePool {
  std::deque<Polytope> polys;
  Shape polytope(Polytope p) {
    polys.push_back(std::move(p));
    Shape s;
    s.kind = ShapeKind::Polytope; // never the box fast path, even for an axis-aligned box
    s.poly = &polys.back();
    return s;
  }
};

enum class Kind { Box, SweptBox, Capsule, Polytope, OrientedBox };

inline Shape randomShape(Rng& rng, Kind k, const Vec3& centre, ShapePool& pool) {
  switch (k) {
  case Kind::Box:
    return Shape::makeBox(randomBox(rng, centre));
  case Kind::SweptBox:
    return randomSweptBox(rng, centre);
  case Kind::Capsule:
    return randomCapsule(rng, centre);
  case Kind::Polytope:
    return pool.polytope(randomPolytope(rng, centre));
  case Kind::OrientedBox:
    return pool.polytope(randomOrientedBox(rng, centre));
  }
  return Shape::makeBox(randomBox(rng, centre));
}

// A pair at overlap-or-near distance: the centres are placed so that the bounding boxes meet.
inline std::pair<Shape, Shape> randomPair(Rng& rng, Kind ka, Kind kb, ShapePool& pool) {
  const Vec3 ca(rng.uniform(-100, 100), rng.uniform(-100, 100), rng.uniform(-100, 100));
  Shape a = randomShape(rng, ka, ca, pool);
  const Aabb ba = a.bounds();
  Shape b = randomShape(rng, kb, Vec3::Zero(), pool);
  const Aabb bb = b.bounds();
  // Centre offset per axis within the sum of half sizes (+ a few mm): overlaps and near misses.
  const Vec3 reach = 0.5 * (ba.size() + bb.size()) + Vec3::Constant(4.0);
  const Vec3 off(rng.uniform(-1, 1) * reach.x(), rng.uniform(-1, 1) * reach.y(),
                 rng.uniform(-1, 1) * reach.z());
  const Vec3 t = ba.center() + off - bb.center();
  switch (b.kind) {
  case ShapeKind::Box:
  case ShapeKind::SweptBox:
    b.box = b.box.translated(t);
    break;
  case ShapeKind::Capsule:
    b.a += t, b.b += t;
    break;
  case ShapeKind::Polytope: {
    Polytope& p = pool.polys.back();
    for (Vec3& v : p.vertices) v += t;
    for (size_t k = 0; k < p.faceNormals.size(); ++k) p.faceOffsets[k] += p.faceNormals[k].dot(t);
    p.bounds = p.bounds.translated(t);
    break;
  }
  }
  return {a, b};
}

} // namespace mw::test
