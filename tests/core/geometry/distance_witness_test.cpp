#include "core/base/rng.h"
#include "core/geometry/distance_witness.h"
#include "core/geometry/signed_distance.h"
#include "random_shapes.h"

#include <catch2/catch.hpp>

#include <cmath>
#include <deque>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

using namespace mw;
using mw::test::Kind;

namespace {

const Kind kKinds[] = {Kind::Box, Kind::SweptBox, Kind::Capsule, Kind::Polytope, Kind::OrientedBox};

// A shape moved by t: the whole shape, or one end of its segment (end 0: the box / a, 1: box + sweep / b).
// Polytopes are copied into `store` (a Shape points at its polytope).
Shape moved(const Shape& s, const Vec3& t, int end, std::deque<Polytope>& store) {
  Shape m = s;
  switch (s.kind) {
  case ShapeKind::Box:
    m.box = s.box.translated(t);
    break;
  case ShapeKind::SweptBox:
    if (end != 1) m.box = s.box.translated(t);
    if (end == 0) m.sweep = s.sweep - t;
    if (end == 1) m.sweep = s.sweep + t;
    break;
  case ShapeKind::Capsule:
    if (end != 1) m.a = s.a + t;
    if (end != 0) m.b = s.b + t;
    break;
  case ShapeKind::Polytope: {
    Polytope p = *s.poly;
    for (Vec3& v : p.vertices) v += t;
    for (size_t k = 0; k < p.faceNormals.size(); ++k) p.faceOffsets[k] += p.faceNormals[k].dot(t);
    p.bounds = p.bounds.translated(t);
    store.push_back(std::move(p));
    m.poly = &store.back();
    break;
  }
  }
  return m;
}

bool hasSegment(const Shape& s) { return s.kind == ShapeKind::SweptBox || s.kind == ShapeKind::Capsule; }

} // namespace

TEST_CASE("witness points and normal agree with delta", "[geometry][witness]") {
  Rng rng(4242);
  test::ShapePool pool;
  for (Kind ka : kKinds)
    for (Kind kb : kKinds)
      for (int i = 0; i < 60; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        const DistanceWitness w = signedDistanceWitness(a, b);
        INFO("kinds " << int(ka) << " " << int(kb) << " pair " << i << " delta " << w.delta);
        CHECK(w.delta == signedDistance(a, b));
        CHECK(w.normal.norm() == Approx(1).margin(1e-12));
        // The gap along the normal between the two support points is delta.
        CHECK(w.normal.dot(w.pointB - w.pointA) == Approx(w.delta).margin(1e-9));
        if (w.delta > 1e-9) CHECK((w.pointB - w.pointA - w.delta * w.normal).norm() < 1e-8);
      }
}

// dDelta/dx for the moves of both shapes, from the witness, against central differences, on random
// pairs of every kind where delta is C1 (the witness says where it is not; pairs whose one-sided
// differences disagree have a kink within h and are left out too).
TEST_CASE("the witness gives the derivative of delta wrt translations and segment ends",
          "[geometry][witness][random]") {
  Rng rng(9090);
  test::ShapePool pool;
  const double h = 1e-5;
  int pairs = 0, tested = 0, notSmooth = 0, kinked = 0, endTests = 0;
  double worst = 0;
  std::string worstCase;
  for (Kind ka : kKinds)
    for (Kind kb : kKinds)
      for (int i = 0; i < 80; ++i) {
        const auto [a, b] = test::randomPair(rng, ka, kb, pool);
        ++pairs;
        const DistanceWitness w = signedDistanceWitness(a, b);
        if (!w.smooth) {
          ++notSmooth;
          continue;
        }
        // (which shape, end: -1 the whole shape, 0 near, 1 far) and its analytic gradient.
        struct Var {
          bool moveB;
          int end;
          Vec3 grad;
        };
        std::vector<Var> vars = {{false, -1, -w.normal}, {true, -1, w.normal}};
        // Each end alone where one end supports (a tie is differentiable only in both together).
        if (hasSegment(a) && w.endA != 0.5) {
          vars.push_back({false, 0, -(1 - w.endA) * w.normal});
          vars.push_back({false, 1, -w.endA * w.normal});
          ++endTests;
        }
        if (hasSegment(b) && w.endB != 0.5) {
          vars.push_back({true, 0, (1 - w.endB) * w.normal});
          vars.push_back({true, 1, w.endB * w.normal});
          ++endTests;
        }
        bool kink = false;
        double err = 0;
        std::ostringstream msg;
        for (const Var& v : vars)
          for (int k = 0; k < 3 && !kink; ++k) {
            std::deque<Polytope> store;
            auto at = [&](double x) {
              const Vec3 t = x * Vec3::Unit(k);
              return v.moveB ? signedDistance(a, moved(b, t, v.end, store))
                             : signedDistance(moved(a, t, v.end, store), b);
            };
            const double fp = at(h), fm = at(-h);
            const double fwd = (fp - w.delta) / h, bwd = (w.delta - fm) / h;
            if (std::abs(fwd - bwd) > 1e-3) {
              kink = true;
              break;
            }
            const double fd = (fp - fm) / (2 * h);
            const double e = std::abs(fd - v.grad[k]);
            if (e > err) {
              err = e;
              msg.str("");
              msg << "kinds " << int(ka) << " " << int(kb) << " pair " << i << " delta " << w.delta
                  << " moveB " << v.moveB << " end " << v.end << " axis " << k << ": central " << fd
                  << " analytic " << v.grad[k];
            }
          }
        if (kink) {
          ++kinked;
          continue;
        }
        ++tested;
        if (err > worst) worst = err, worstCase = msg.str();
      }
  INFO("pairs " << pairs << ", tested " << tested << " (" << endTests << " with segment ends), not smooth "
                << notSmooth << ", kink within h " << kinked << "; worst: " << worstCase);
  CHECK(worst <= 1e-6);
  // Nearly every random pair is C1: the test must cover them, not skip them.
  CHECK(tested >= pairs * 9 / 10);
  CHECK(endTests >= pairs / 4);
}

TEST_CASE("witness ends of a swept box and a capsule", "[geometry][witness]") {
  // A box swept along +x toward a box beyond its far end: the far end supports it.
  const Shape wall = Shape::makeBox(Aabb(Vec3(10, -5, -5), Vec3(11, 5, 5)));
  const Shape sweep = Shape::makeSweptBox(Aabb(Vec3(0, 0, 0), Vec3(1, 1, 1)), Vec3(5, 0, 0));
  DistanceWitness w = signedDistanceWitness(sweep, wall);
  CHECK(w.delta == Approx(4));
  CHECK(w.normal.isApprox(Vec3(1, 0, 0)));
  CHECK(w.endA == 1.0);
  CHECK(w.smooth);
  // Seen from the wall, the same end (the sweep is b now, supported along -normal).
  w = signedDistanceWitness(wall, sweep);
  CHECK(w.normal.isApprox(Vec3(-1, 0, 0)));
  CHECK(w.endB == 1.0);
  // A wall beside the path (along y): both ends support it equally, not differentiable per end.
  const Shape side = Shape::makeBox(Aabb(Vec3(-5, 3, -5), Vec3(15, 4, 5)));
  w = signedDistanceWitness(sweep, side);
  CHECK(w.delta == Approx(2));
  CHECK(w.endA == 0.5);
  CHECK(w.smooth); // in translations
  // A capsule pointing at a box with its a end.
  const Shape cap = Shape::makeCapsule(Vec3(7, 0, 0), Vec3(2, 0, 0), 0.5);
  w = signedDistanceWitness(cap, wall);
  CHECK(w.delta == Approx(2.5));
  CHECK(w.endA == 0.0);
  CHECK(w.pointA.isApprox(Vec3(7.5, 0, 0)));
  // Overlapping: the depth axis.
  const Shape into = Shape::makeCapsule(Vec3(10.8, 0, 0), Vec3(20, 0, 0), 0.5);
  w = signedDistanceWitness(wall, into);
  CHECK(w.delta == Approx(-0.7));
  CHECK(w.normal.isApprox(Vec3(1, 0, 0))); // the capsule leaves toward +x
  CHECK(w.endB == 0.0);                    // its a end is the one inside
  // Boxes overlapping by as much along x as along y: two depth axes, delta has a kink there.
  w = signedDistanceWitness(Shape::makeBox(Aabb(Vec3(0, 0, 0), Vec3(2, 2, 2))),
                            Shape::makeBox(Aabb(Vec3(1.5, 1.5, -5), Vec3(4, 4, 5))));
  CHECK(w.delta == Approx(-0.5));
  CHECK_FALSE(w.smooth);
}
