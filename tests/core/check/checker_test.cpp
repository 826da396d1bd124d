#include "core/check/checker.h"

#include "../model_fixtures.h"
#include "core/io/file_io.h"
#include "core/optim/optimizer.h"

#include <cstdlib>
#include <unistd.h>

using namespace mw;
using namespace mw::test;

namespace {

// The small device with the board on the floor pillars and the cell stacked above it.
DesignState stackedState(const Device& d) {
  DesignState s = initialState(d);
  s.components[0].position = Vec3(40, 40, 12);
  s.components[1].position = Vec3(40, 40, 23);
  s.order = {0, 1};
  return s;
}

bool hasKind(const CheckReport& r, IssueKind k) {
  for (const auto& i : r.issues)
    if (i.kind == k) return true;
  return false;
}

void expectAgreement(const Device& d, const Design& g, bool valid) {
  int v = sharedVerdict(d, g, "check");
  if (v != -1 && v != 0 && v != 1) FAIL("the shared checker did not run (exit " << v << ")");
  if (v == -1) MW_SKIP("../shared/tools/verify_design.py not found: no comparison with the shared checker");
  REQUIRE((v == 0) == valid);
}

} // namespace

TEST_CASE("a stacked design is valid and agrees with the shared checker", "[check]") {
  Device d = deviceFromJson(kSmallBox);
  Design g = realizeDesign(d, stackedState(d));
  CheckReport r = checkDesign(d, g);
  for (const auto& i : r.issues) INFO(i.message);
  REQUIRE(r.valid());
  expectAgreement(d, g, true);
}

TEST_CASE("perturbed designs are invalid for the right reason", "[check]") {
  Device d = deviceFromJson(kSmallBox);
  DesignState s = stackedState(d);

  SECTION("reversed order: the board is blocked by the cell above it") {
    s.order = {1, 0};
    Design g = realizeDesign(d, s);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Insertion));
    REQUIRE(r.componentsInConflict() == std::vector<int>{0, 1});
    // Each insertion issue names the segment and the box whose sweep collides (the GUI draws it).
    for (const auto& i : r.issues) {
      if (i.kind != IssueKind::Insertion) continue;
      const Placement& p = g.placements[size_t(i.component == g.placements[0].component ? 0 : 1)];
      CHECK(i.segment >= 0);
      CHECK(size_t(i.segment) + 1 < p.path.size());
      CHECK(i.box >= 0);
      CHECK(size_t(i.box) < d.components[size_t(i.component)].boxes.size());
      CHECK(i.fastener == -1);
    }
    expectAgreement(d, g, false);
  }
  SECTION("nudged into the other part") {
    s.components[1].position.z() = 20;
    Design g = realizeDesign(d, s);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Layout));
    expectAgreement(d, g, false);
  }
  SECTION("dropped mount") {
    Design g = realizeDesign(d, s);
    g.mounts[0].pieces.clear();
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Mount));
    expectAgreement(d, g, false);
  }
  SECTION("a mount piece that floats") {
    Design g = realizeDesign(d, s);
    auto& piece = g.mounts[0].pieces[0].solid;
    piece = Polytope::fromAabb(Aabb(piece.bounds.lo + Vec3(0, 0, 3), piece.bounds.hi));
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Mount));
    expectAgreement(d, g, false);
  }
  SECTION("moved lock") {
    d.components[1].lock.x = 40.0;
    s.components[1].position.x() = 40.5;
    Design g = realizeDesign(d, s);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Lock));
    expectAgreement(d, g, false);
  }
  SECTION("skipped slide") {
    d.components[1].slide = Slide{Vec3(0, 0, -1), 3.0};
    Design g = realizeDesign(d, s);
    REQUIRE(checkDesign(d, g).valid());
    Placement& p = g.placements[1];
    p.path.erase(p.path.end() - 2); // straight in, no slide
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Slide));
    expectAgreement(d, g, false);
  }
  SECTION("a part outside the inner volume") {
    s.components[1].position = Vec3(40, 40, 40);
    Design g = realizeDesign(d, s);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Outside));
    expectAgreement(d, g, false);
  }
  SECTION("a screw blocked by a part inserted before") {
    // The cell sits right above the board's first screw, but inserted first.
    s.components[1].position = Vec3(23, 28, 25);
    s.order = {1, 0};
    Design g = realizeDesign(d, s);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Fastener));
    for (const auto& i : r.issues) {
      if (i.kind != IssueKind::Fastener) continue;
      CHECK(i.fastener >= 0);
      CHECK(size_t(i.fastener) < d.components[size_t(i.component)].fasteners.size());
      CHECK(i.segment == -1);
      CHECK(i.box == -1);
    }
    expectAgreement(d, g, false);
  }
  SECTION("a path that starts inside") {
    Design g = realizeDesign(d, s);
    g.placements[0].path.front() = Vec3(40, 40, 30);
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Path));
    expectAgreement(d, g, false);
  }
  SECTION("a missing placement") {
    Design g = realizeDesign(d, s);
    g.placements.pop_back();
    CheckReport r = checkDesign(d, g);
    REQUIRE(hasKind(r, IssueKind::Identity));
  }
}

TEST_CASE("the shipped example design is valid", "[check]") {
  Device d = assetDevice("example-n8.device.json");
  Design g = assetDesign("example-n8.design.json", d);
  CheckReport r = checkDesign(d, g);
  for (const auto& i : r.issues) INFO(i.message);
  REQUIRE(r.valid());
  REQUIRE(r.fillRatio == Approx(0.200).margin(0.001));
  // Reversing its order breaks it (some parts sit above others' insertion columns or mounts)
  // or not; either way our verdict must match the shared checker's.
  std::reverse(g.placements.begin(), g.placements.end());
  expectAgreement(d, g, checkDesign(d, g).valid());
  // Nudge every part 3 mm toward the next one: invalid, and both checkers say so.
  Design n = assetDesign("example-n8.design.json", d);
  Vec3 delta = n.placements[1].position - n.placements[0].position;
  n.placements[0].position += delta.normalized() * (delta.norm() * 0.5);
  for (auto& q : n.placements[0].path) q += delta.normalized() * (delta.norm() * 0.5);
  CheckReport bad = checkDesign(d, n);
  REQUIRE(!bad.valid());
  expectAgreement(d, n, false);
}

TEST_CASE("on random perturbations of optimized designs, check agrees with the shared checker",
          "[check][agreement]") {
  if (!haveShared()) MW_SKIP("../shared/tools/verify_design.py or a Python with numpy not found");
  int valid = 0, invalid = 0;
  for (const char* name : {"crusher.json", "example-n8.device.json"}) {
    Device d = assetDevice(name);
    OptimizerOptions o;
    o.seed = 5;
    Optimizer opt(d, o);
    opt.begin(initialState(d));
    InlineRunner inl;
    for (int i = 0; i < 20000 && !opt.iterate(inl); ++i) {
    }
    REQUIRE(opt.converged());
    const Design base = realizeDesign(d, opt.bestState());
    REQUIRE(checkDesign(d, base).valid());
    Rng rng(77);
    for (int trial = 0; trial < 12; ++trial) {
      Design g = base;
      const int kind = trial % 4;
      auto& p = g.placements[size_t(rng.below(int(g.placements.size())))];
      if (kind == 0) { // nudge a part (and its path) by up to 4 mm
        Vec3 delta(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4));
        p.position += delta;
        for (auto& q : p.path) q += delta;
      } else if (kind == 1) { // swap two parts in the order
        std::swap(g.placements[size_t(rng.below(int(g.placements.size())))], p);
      } else if (kind == 2) { // move one mount piece by up to 3 mm
        for (auto& m : g.mounts)
          if (!m.pieces.empty()) {
            Vec3 delta(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
            auto pts = m.pieces[0].solid.vertices;
            for (auto& v : pts) v += delta;
            m.pieces[0].solid = Polytope::fromPoints(pts).value();
            break;
          }
      } else { // tilt the approach: shift the path start sideways by up to 30 mm
        if (p.path.size() >= 2) p.path.front() += Vec3(rng.uniform(-30, 30), rng.uniform(-30, 30), 0);
      }
      const bool ours = checkDesign(d, g).valid();
      ours ? ++valid : ++invalid;
      INFO(name << " trial " << trial << " kind " << kind << " ours " << ours);
      expectAgreement(d, g, ours);
    }
  }
  // The perturbations must exercise both verdicts, or the agreement says little.
  CHECK(valid > 0);
  CHECK(invalid > 0);
}
