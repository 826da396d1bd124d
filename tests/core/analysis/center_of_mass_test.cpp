#include "core/analysis/center_of_mass.h"

#include "../model_fixtures.h"

using namespace mw;
using namespace mw::test;

namespace {

// A 100 x 80 x 50 box (wall 2, open at the top) with two parts: "arm" weighs 30 g and has two body
// boxes and a port; "block" has no mass_g (estimated) and one screw.
const char* kTwoParts = R"({
  "format": "device/1", "name": "two",
  "enclosure": {"hull": [[0,0,0],[100,0,0],[0,80,0],[100,80,0],[0,0,50],[100,0,50],[0,80,50],[100,80,50]],
                "wall_thickness": 2, "lids": [[0,0,1]]},
  "components": [
    {"id": "arm", "mass_g": 30,
     "boxes": [{"min": [0,0,0], "max": [10,10,10]}, {"min": [10,0,0], "max": [40,10,10]},
               {"min": [40,0,0], "max": [50,2,2], "role": "port"}]},
    {"id": "block", "boxes": [{"min": [-5,-5,0], "max": [5,5,20]}],
     "fasteners": [{"head": [0,0,20], "dir": [0,0,-1], "length": 10, "radius": 1.5}]}
  ],
  "balance": {"target": [50, 40, 0], "axes": [1, 0, 2], "weight": 3}
})";

int quarterTurnZ() {
  Mat3 m;
  m << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  return axisRotationIndex(m);
}

Design handMade(const Device& d) {
  Design g;
  g.mounts.resize(d.components.size());
  Placement a;
  a.component = 0;
  a.position = Vec3(10, 20, 5);
  a.rotation = quarterTurnZ();
  a.rotationMatrix = axisRotation(a.rotation).matrix();
  Placement b;
  b.component = 1;
  b.position = Vec3(60, 30, 2);
  g.placements = {a, b};
  return g;
}

MassOptions partsOnly() {
  MassOptions o;
  o.fasteners = false;
  o.mounts = false;
  o.enclosure = false;
  return o;
}

} // namespace

TEST_CASE("a part's mass sits at the volume-weighted centroid of its body boxes", "[center_of_mass]") {
  Device d = deviceFromJson(kTwoParts);
  // (1000 mm^3 at x 5, 3000 mm^3 at x 25): x = 20; the port box does not count.
  REQUIRE((partCentroid(d.components[0]) - Vec3(20, 5, 5)).norm() < 1e-12);
  bool estimated = true;
  REQUIRE(partMass(d.components[0], {}, &estimated) == 30);
  REQUIRE(!estimated);
  // 2000 mm^3 at 1.4 g/cm^3.
  REQUIRE(partMass(d.components[1], {}, &estimated) == Approx(2.8));
  REQUIRE(estimated);
}

TEST_CASE("the centre of mass of a hand-made design is the hand-computed one", "[center_of_mass]") {
  Device d = deviceFromJson(kTwoParts);
  REQUIRE(quarterTurnZ() >= 0);
  Design g = handMade(d);
  MassProperties m = centerOfMass(d, g, partsOnly());
  // arm: R (20, 5, 5) = (-5, 20, 5), at (10, 20, 5): (5, 40, 10), 30 g. block: (0, 0, 10) at
  // (60, 30, 2): (60, 30, 12), 2.8 g.
  const Vec3 expected = (30 * Vec3(5, 40, 10) + 2.8 * Vec3(60, 30, 12)) / 32.8;
  REQUIRE((m.center - expected).norm() < 1e-9);
  REQUIRE(m.mass == Approx(32.8));
  REQUIRE(m.partsMass == Approx(32.8));
  REQUIRE(m.estimated == std::vector<int>{1});
  REQUIRE(m.unplaced.empty());
  // The goal weighs x once, y not at all and z twice.
  REQUIRE(m.balanceDistance);
  const Vec3 off = expected - Vec3(50, 40, 0);
  REQUIRE(*m.balanceDistance == Approx(std::sqrt(off.x() * off.x() + 2 * off.z() * off.z())));
  REQUIRE(d.balance->weight == 3);
}

TEST_CASE("screws, mounts and the enclosure shell add their hand-computed masses", "[center_of_mass]") {
  Device d = deviceFromJson(kTwoParts);
  Design g = handMade(d);
  SECTION("the shell: hull less inner volume, PLA") {
    MassOptions o = partsOnly();
    o.enclosure = true;
    MassModel model(d, o);
    const double shell = (100.0 * 80 * 50 - 96.0 * 76 * 46) * 1.24e-3;
    REQUIRE(model.enclosure().mass == Approx(shell));
    // The box is symmetric about its centre on every axis (the lid slab is as thick as the floor).
    REQUIRE((model.enclosure().center() - Vec3(50, 40, 25)).norm() < 1e-9);
    MassProperties m = centerOfMass(d, g, o);
    REQUIRE(m.enclosureMass == Approx(shell));
    const Vec3 expected =
        (30 * Vec3(5, 40, 10) + 2.8 * Vec3(60, 30, 12) + shell * Vec3(50, 40, 25)) / (32.8 + shell);
    REQUIRE((m.center - expected).norm() < 1e-9);
  }
  SECTION("a screw: a steel cylinder at its midpoint") {
    MassOptions o = partsOnly();
    o.fasteners = true;
    MassProperties m = centerOfMass(d, g, o);
    const double screw = kPi * 1.5 * 1.5 * 10 * 7.85e-3;
    REQUIRE(m.fastenersMass == Approx(screw));
    // Midpoint (0, 0, 15) of the block's frame, at (60, 30, 2).
    const Vec3 expected =
        (30 * Vec3(5, 40, 10) + 2.8 * Vec3(60, 30, 12) + screw * Vec3(60, 30, 17)) / (32.8 + screw);
    REQUIRE((m.center - expected).norm() < 1e-9);
  }
  SECTION("a mount piece: its convex volume and centroid") {
    MassOptions o = partsOnly();
    o.mounts = true;
    // A 10 mm cube and a tetrahedron (centroid = mean of its vertices).
    std::vector<Vec3> cube;
    for (int i = 0; i < 8; ++i) cube.push_back(Vec3(i & 1 ? 10 : 0, i & 2 ? 10 : 0, i & 4 ? 10 : 0));
    MassSum c = convexSolidMass(cube, 1.24);
    REQUIRE(c.mass == Approx(1.24));
    REQUIRE((c.center() - Vec3(5, 5, 5)).norm() < 1e-9);
    std::vector<Vec3> tet = {Vec3(0, 0, 0), Vec3(12, 0, 0), Vec3(0, 6, 0), Vec3(0, 0, 9)};
    MassSum t = convexSolidMass(tet, 1.0);
    REQUIRE(t.mass == Approx(12.0 * 6 * 9 / 6 * 1e-3));
    REQUIRE((t.center() - Vec3(3, 1.5, 2.25)).norm() < 1e-9);
    REQUIRE(convexSolidMass({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0)}, 1.0).mass == 0);

    auto piece = Polytope::fromPoints(cube);
    REQUIRE(piece.isOk());
    MountPiece mp;
    mp.solid = *piece;
    g.mounts[1].pieces.push_back(mp);
    MassProperties m = centerOfMass(d, g, o);
    REQUIRE(m.mountsMass == Approx(1.24));
    const Vec3 expected =
        (30 * Vec3(5, 40, 10) + 2.8 * Vec3(60, 30, 12) + 1.24 * Vec3(5, 5, 5)) / (32.8 + 1.24);
    REQUIRE((m.center - expected).norm() < 1e-9);
  }
  SECTION("a part the design leaves out is reported, not counted") {
    g.placements.pop_back();
    MassProperties m = centerOfMass(d, g, partsOnly());
    REQUIRE(m.unplaced == std::vector<int>{1});
    REQUIRE((m.center - Vec3(5, 40, 10)).norm() < 1e-9);
  }
}

TEST_CASE("the one-line summary names the estimated parts and the goal distance", "[center_of_mass]") {
  Device d = deviceFromJson(kTwoParts);
  MassProperties m = centerOfMass(d, handMade(d));
  const std::string s = massSummary(d, m);
  REQUIRE_THAT(s, Catch::StartsWith("centre of mass ("));
  REQUIRE_THAT(s, Catch::Contains("estimated from the body volume at 1.4 g/cm^3 for block"));
  REQUIRE_THAT(s, Catch::Contains("balance goal distance"));
}
