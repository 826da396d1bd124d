#include "core/check/checker.h"

#include "../model_fixtures.h"
#include "core/io/file_io.h"
#include "core/model/mount_builder.h"
#include "core/optim/optimizer.h"

#include <cstdio>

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
  if (v == -1) { // our verdict is still asserted; the [agreement] cases (check_agreement) skip with 77
    WARN("../shared/tools/verify_design.py not found: not compared with the shared checker");
    return;
  }
  REQUIRE((v == 0) == valid);
}

// The [agreement] cases run as their own ctest entry (check_agreement, SKIP_RETURN_CODE 77): without
// the shared checker they exit 77 so that ctest reports them skipped, never passed.
void requireSharedOrSkip() {
  if (haveShared()) return;
  std::printf("SKIP: ../shared/tools/verify_design.py or a Python with numpy not found\n");
  std::fflush(stdout);
  std::_Exit(77);
}

bool hasMessage(const CheckReport& r, const std::string& part) {
  for (const auto& i : r.issues)
    if (i.message.find(part) != std::string::npos) return true;
  return false;
}

void movePart(Placement& p, const Vec3& delta) {
  p.position += delta;
  for (auto& q : p.path) q += delta;
}

Placement& placementOf(Design& g, const Device& d, const std::string& id) {
  for (auto& p : g.placements)
    if (p.component == d.indexOf(id)) return p;
  FAIL("no placement of " << id);
  return g.placements[0];
}

std::string messages(const CheckReport& r) {
  std::string s;
  for (const auto& i : r.issues) s += i.message + "\n";
  return s;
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
  requireSharedOrSkip();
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

TEST_CASE("rule 6: the access example is valid; a buried port and a blocked corridor are not",
          "[check][access]") {
  Device d = assetDevice("access-port.device.json");
  const Design good = assetDesign("access-port.design.json", d);
  CheckReport ok = checkDesign(d, good);
  INFO(messages(ok));
  REQUIRE(ok.valid());
  expectAgreement(d, good, true);

  SECTION("turned round: the port faces the other part, 64 mm from the outside") {
    Design g = good;
    Placement& b = placementOf(g, d, "b");
    b.rotation = axisRotationIndex((Mat3() << -1, 0, 0, 0, -1, 0, 0, 0, 1).finished());
    b.rotationMatrix = axisRotation(b.rotation).matrix();
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "access: b: port box 1 is 64.0 mm inside the wall (it may be 4)"));
    REQUIRE(hasMessage(r, "access: b: port box 1's access path is blocked by a"));
    for (const auto& i : r.issues)
      if (i.kind == IssueKind::Access) CHECK(i.box == 1);
    expectAgreement(d, g, false);
  }
  SECTION("pulled in 3 mm: within reach (2 + 3 = 5 > 4 fails, 2 + 1.9 passes)") {
    Design g = good;
    movePart(placementOf(g, d, "b"), Vec3(-3, 0, 0));
    g.mounts[size_t(d.indexOf("b"))] = buildMount(d, d.indexOf("b"), placementOf(g, d, "b").position, 0);
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "port box 1 is 5.0 mm inside the wall (it may be 4)"));
    REQUIRE(r.issues.size() == 1);
    expectAgreement(d, g, false);
    movePart(placementOf(g, d, "b"), Vec3(1.1, 0, 0));
    g.mounts[size_t(d.indexOf("b"))] = buildMount(d, d.indexOf("b"), placementOf(g, d, "b").position, 0);
    REQUIRE(checkDesign(d, g).valid());
    expectAgreement(d, g, true);
  }
  SECTION("a mount piece in the corridor, in the wall beyond the port") {
    Design g = good;
    g.mounts[size_t(d.indexOf("a"))].pieces.push_back(
        {Polytope::fromAabb(Aabb(Vec3(50.5, -2, 14), Vec3(51.5, 2, 16))), -1, 0, -1, -1});
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "port box 1's access path is blocked by the mount of a"));
    REQUIRE(r.issues.size() == 1);
    REQUIRE(r.issues[0].otherMount);
    expectAgreement(d, g, false);
  }
  SECTION("a box name is used in the messages") {
    d.components[size_t(d.indexOf("b"))].boxes[1].name = "USB-C socket";
    Design g = good;
    movePart(placementOf(g, d, "b"), Vec3(-3, 0, 0));
    g.mounts[size_t(d.indexOf("b"))] = buildMount(d, d.indexOf("b"), placementOf(g, d, "b").position, 0);
    REQUIRE(hasMessage(checkDesign(d, g), "access: b: USB-C socket is 5.0 mm inside the wall (it may be 4)"));
  }
}

TEST_CASE("keep-outs: the L example is valid; parts in K+, mounts in K and sweeps through K+ are not",
          "[check][keepout]") {
  Device d = assetDevice("keepout-l.device.json");
  const Design good = assetDesign("keepout-l.design.json", d);
  CheckReport ok = checkDesign(d, good);
  INFO(messages(ok));
  REQUIRE(ok.valid());
  expectAgreement(d, good, true);
  const int b = d.indexOf("b");

  SECTION("b pushed into the keep-out wall") {
    Design g = good;
    movePart(placementOf(g, d, "b"), Vec3(0, 20, 0)); // body y -10..10: K+ starts at y = 8
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "keep-out: b (box 0) enters keep-out 0's wall by 2.000 mm"));
    expectAgreement(d, g, false);
  }
  SECTION("a mount piece of b into K") {
    Design g = good;
    g.mounts[size_t(b)].pieces.push_back(
        {Polytope::fromAabb(Aabb(Vec3(25, -9, 2), Vec3(35, 15, 11))), -1, 0, -1, -1});
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "keep-out: mount of b sticks into keep-out 0 by 5.000 mm"));
    expectAgreement(d, g, false);
  }
  SECTION("a mount piece attached only to the keep-out wall K+ holds") {
    Design g = good;
    // x 10..40, y -9..9: touches K+ (y >= 8) and nothing else of the walls (the floor is z <= 2).
    g.mounts[size_t(b)].pieces.push_back(
        {Polytope::fromAabb(Aabb(Vec3(30, -9, 13), Vec3(34, 9, 30))), -1, 0, -1, 0});
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(r.valid());
    expectAgreement(d, g, true);
  }
  SECTION("b's sweep comes down through the keep-out wall") {
    Design g = good;
    placementOf(g, d, "b").path.front() = Vec3(25, 30, 80);
    CheckReport r = checkDesign(d, g);
    INFO(messages(r));
    REQUIRE(hasMessage(r, "assembly: b box 0 (segment 1) hits keep-out 0's wall by"));
    for (const auto& i : r.issues)
      if (i.kind == IssueKind::Insertion) CHECK(i.reason == "blocked during insertion by keep-out 0's wall");
    expectAgreement(d, g, false);
  }
}

namespace {

// Random perturbations of a valid design, as the shared checker sees them.
Design perturb(const Device& d, const Design& base, Rng& rng, int kind) {
  Design g = base;
  std::vector<size_t> withAccess; // kind 4 slides a part with an access port when there is one
  for (size_t i = 0; i < g.placements.size(); ++i)
    if (d.components[size_t(g.placements[i].component)].hasAccess()) withAccess.push_back(i);
  auto& p = kind == 4 && !withAccess.empty()
                ? g.placements[withAccess[size_t(rng.below(int(withAccess.size())))]]
                : g.placements[size_t(rng.below(int(g.placements.size())))];
  const Component& comp = d.components[size_t(p.component)];
  switch (kind) {
  case 0: // nudge a part (and its path) by up to 4 mm
    movePart(p, Vec3(rng.uniform(-4, 4), rng.uniform(-4, 4), rng.uniform(-4, 4)));
    break;
  case 1: // swap two parts in the order
    std::swap(g.placements[size_t(rng.below(int(g.placements.size())))], p);
    break;
  case 2: // move one mount piece by up to 3 mm
    for (auto& m : g.mounts)
      if (!m.pieces.empty() && rng.chance(0.5)) {
        Vec3 delta(rng.uniform(-3, 3), rng.uniform(-3, 3), rng.uniform(-3, 3));
        auto pts = m.pieces[0].solid.vertices;
        for (auto& v : pts) v += delta;
        m.pieces[0].solid = Polytope::fromPoints(pts).value();
        break;
      }
    break;
  case 3: { // turn a part about its centre to another allowed rotation (its mount rebuilt)
    const auto& rots = comp.rotationChoices();
    p.rotation = rots[size_t(rng.below(int(rots.size())))];
    p.rotationMatrix = axisRotation(p.rotation).matrix();
    ComponentState cs;
    cs.position = p.position;
    cs.rotation = p.rotation;
    p.path = buildPath(d, p.component, cs);
    g.mounts[size_t(p.component)] = buildMount(d, p.component, p.position, p.rotation);
    break;
  }
  case 4: { // slide a part along one of its access directions (or toward a keep-out), mount rebuilt
    Vec3 dir = Vec3::UnitX();
    for (const auto& b : comp.boxes)
      if (b.access) dir = axisRotation(p.rotation).apply(b.access->dir);
    if (!d.enclosure.keepouts().empty() && rng.chance(0.5))
      dir = (d.enclosure.keepouts()[0].solid.bounds.center() - p.position).normalized();
    movePart(p, dir * rng.uniform(-6, 6));
    g.mounts[size_t(p.component)] = buildMount(d, p.component, p.position, p.rotation);
    break;
  }
  default: // tilt the approach: shift the path start sideways by up to 30 mm
    if (p.path.size() >= 2) p.path.front() += Vec3(rng.uniform(-30, 30), rng.uniform(-30, 30), 0);
  }
  return g;
}

} // namespace

TEST_CASE(
    "on random perturbations of valid access and keep-out designs, check agrees with the shared checker",
    "[check][agreement][access][keepout]") {
  requireSharedOrSkip();
  int valid = 0, invalid = 0;
  std::vector<std::pair<std::string, std::string>> cases = {
      {"access-port.device.json", "access-port.design.json"},
      {"keepout-l.device.json", "keepout-l.design.json"}};
  for (const auto& [dev, des] : cases) {
    Device d = assetDevice(dev);
    const Design base = assetDesign(des, d);
    REQUIRE(checkDesign(d, base).valid());
    Rng rng(11);
    for (int trial = 0; trial < 36; ++trial) {
      const int kind = trial % 6;
      Design g = perturb(d, base, rng, kind);
      const CheckReport r = checkDesign(d, g);
      r.valid() ? ++valid : ++invalid;
      INFO(dev << " trial " << trial << " kind " << kind << "\n" << messages(r));
      expectAgreement(d, g, r.valid());
    }
  }
  std::printf("access/keep-out agreement: %d valid and %d invalid perturbations, all agreed\n", valid,
              invalid);
  CHECK(valid > 0);
  CHECK(invalid > 0);
}

TEST_CASE(
    "on random perturbations of optimized access and keep-out designs, check agrees with the shared checker",
    "[check][agreement][access][keepout][optim]") {
  requireSharedOrSkip();
  int valid = 0, invalid = 0, accessIssues = 0, keepoutIssues = 0;
  for (const char* name :
       {"crusher-access.json", "chirpy-access.json", "clumsy-access.json", "ushape-n8.json"}) {
    Device d = assetDevice(name);
    OptimizerOptions o;
    o.seed = 3;
    // The search of session 13 (no relocation move, full restarts only): the 12 perturbations per
    // device below reach access and keep-out issues from its designs. This case tests the two
    // checkers' agreement, not the search; with today's defaults ushape-n8's design draws no
    // keep-out issue from these 12 (docs/benchmarks.md, "Frontier (issue 13), session 14").
    o.relocateProbability = 0;
    o.backtrackStages = 0;
    Optimizer opt(d, o);
    opt.begin(initialState(d));
    InlineRunner inl;
    for (int i = 0; i < 50000 && !opt.iterate(inl); ++i) {
    }
    REQUIRE(opt.converged());
    const Design base = realizeDesign(d, opt.bestState());
    REQUIRE(checkDesign(d, base).valid());
    expectAgreement(d, base, true);
    Rng rng(19);
    for (int trial = 0; trial < 12; ++trial) { // a Python checker run each (~2 s): 12 per device
      const int kind = trial % 6;
      Design g = perturb(d, base, rng, kind);
      const CheckReport r = checkDesign(d, g);
      r.valid() ? ++valid : ++invalid;
      for (const auto& i : r.issues) {
        accessIssues += i.kind == IssueKind::Access;
        keepoutIssues += i.message.find("keep-out") != std::string::npos;
      }
      INFO(name << " trial " << trial << " kind " << kind << "\n" << messages(r));
      expectAgreement(d, g, r.valid());
    }
  }
  std::printf("optimized access/keep-out agreement: %d valid and %d invalid perturbations, all agreed "
              "(%d access and %d keep-out issues among them)\n",
              valid, invalid, accessIssues, keepoutIssues);
  CHECK(valid > 0);
  CHECK(invalid > 0);
  CHECK(accessIssues > 0);
  CHECK(keepoutIssues > 0);
}
