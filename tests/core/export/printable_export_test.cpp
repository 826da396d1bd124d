// The printable export (issue 5): every exported body is a closed 2-manifold (CGAL's is_closed,
// no self-intersection, admesh fixes nothing), and its volume is that of the shell plus the mounts
// minus the holes, accounted independently of CGAL from the convex operands.
#include "core/export/export_job.h"
#include "core/export/printable_export.h"

#include "../model_fixtures.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/json.h"
#include "core/model/placed_geometry.h"
#include "core/optim/cancel_token.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <sstream>
#include <sys/wait.h>

using namespace mw;
using namespace mw::test;

namespace {

// The stored designs of tests/core/export/designs/NAME.design.json for assets/devices/NAME.json
// (made by tools/regen_designs.sh). They must still fit their devices and be valid: when a device
// or a rule changes, regenerate them (the test fails, it never skips).
Design storedDesign(const std::string& name, const Device& dev) {
  const std::string file = "tests/core/export/designs/" + name + ".design.json";
  auto d = readDesignFile(sourcePath(file), dev);
  INFO(file << ": regenerate it with tools/regen_designs.sh");
  REQUIRE(d.isOk());
  const CheckReport rep = checkDesign(dev, *d);
  INFO((rep.issues.empty() ? std::string() : rep.issues.front().message));
  REQUIRE(rep.valid());
  return std::move(d).value();
}
// ---- Volume accounting without CGAL: inclusion-exclusion over convex operands ------------------

struct Planes {
  std::vector<Vec3> n;
  std::vector<double> d;
  Aabb box;
};

Planes planesOf(const ConvexHull& c) {
  Planes p{c.planeNormals, c.planeOffsets, Aabb()};
  for (const auto& v : c.vertices) p.box.extend(v);
  return p;
}

// Volume of the intersection of convex solids (0 when empty).
double meet(std::initializer_list<const Planes*> ps) {
  Aabb box = (*ps.begin())->box;
  for (const Planes* p : ps) {
    box.lo = box.lo.cwiseMax(p->box.lo);
    box.hi = box.hi.cwiseMin(p->box.hi);
  }
  if ((box.hi - box.lo).minCoeff() <= 1e-9) return 0.0;
  std::vector<Vec3> n;
  std::vector<double> d;
  for (const Planes* p : ps) {
    n.insert(n.end(), p->n.begin(), p->n.end());
    d.insert(d.end(), p->d.begin(), p->d.end());
  }
  auto h = intersectHalfspaces(n, d);
  return h ? h->volume : 0.0;
}

struct Accounting {
  double shell = 0, added = 0, removed = 0;
  double total() const { return shell + added - removed; }
};

// body = ((start - hollow) + added) - removed, to second order in the overlaps.
Accounting account(const ExportBody& b) {
  Planes S = planesOf(b.start.solid);
  Planes none;
  none.box = S.box;
  Planes H = b.hollow.empty() ? none : planesOf(b.hollow[0].solid);
  bool hasHollow = !b.hollow.empty();
  std::vector<Planes> A, R;
  for (const auto& o : b.added) A.push_back(planesOf(o.solid));
  for (const auto& o : b.removed) R.push_back(planesOf(o.solid));
  Accounting acc;
  acc.shell = b.start.solid.volume - (hasHollow ? meet({&S, &H}) : 0.0);
  // Added solids count where they are not shell already: inside the hollow.
  for (size_t i = 0; i < A.size(); ++i) {
    acc.added += hasHollow ? meet({&A[i], &H}) : 0.0;
    for (size_t j = i + 1; j < A.size(); ++j) acc.added -= hasHollow ? meet({&A[i], &A[j], &H}) : 0.0;
  }
  // What a removed solid r takes from (shell + added).
  auto taken = [&](std::initializer_list<const Planes*> r) {
    std::vector<const Planes*> v(r);
    auto with = [&](std::vector<const Planes*> extra) {
      std::vector<const Planes*> all = v;
      all.insert(all.end(), extra.begin(), extra.end());
      double vol = 0;
      switch (all.size()) {
      case 1:
        vol = meet({all[0]});
        break;
      case 2:
        vol = meet({all[0], all[1]});
        break;
      case 3:
        vol = meet({all[0], all[1], all[2]});
        break;
      default:
        vol = meet({all[0], all[1], all[2], all[3]});
        break;
      }
      return vol;
    };
    double t = with({&S}) - (hasHollow ? with({&S, &H}) : 0.0);
    if (hasHollow)
      for (const auto& a : A) t += with({&a, &H});
    return t;
  };
  for (size_t i = 0; i < R.size(); ++i) {
    acc.removed += taken({&R[i]});
    for (size_t j = i + 1; j < R.size(); ++j) acc.removed -= taken({&R[i], &R[j]});
  }
  return acc;
}

// ---- admesh (Debian's), when installed, always under a timeout -------------------------------

bool haveAdmesh() {
  return std::system("command -v admesh > /dev/null 2>&1 && command -v timeout > /dev/null 2>&1") == 0;
}

// admesh's statistics for a file, by label ("Edges fixed" -> 0); empty when admesh did not return
// within the timeout (Debian's admesh 0.98 has been seen to hang on a valid closed U-shaped prism,
// ../shared/README.md).
std::map<std::string, double> admeshStats(const std::string& stl, bool& timedOut) {
  std::string log = stl + ".admesh.txt";
  std::string cmd = "timeout 60 admesh '" + stl + "' > '" + log + "' 2>&1";
  int rc = std::system(cmd.c_str());
  timedOut = WIFEXITED(rc) && WEXITSTATUS(rc) == 124;
  std::map<std::string, double> stats;
  if (timedOut) return stats;
  REQUIRE(rc == 0);
  std::ifstream in(log);
  std::string line;
  auto grab = [&](const std::string& label) {
    size_t at = line.find(label);
    if (at == std::string::npos) return;
    size_t colon = line.find(':', at + label.size());
    if (colon == std::string::npos) return;
    stats[label] = std::atof(line.c_str() + colon + 1);
  };
  while (std::getline(in, line))
    for (const char* l : {"Edges fixed", "Degenerate facets", "Facets removed", "Facets added",
                          "Facets reversed", "Backwards edges", "Number of parts", "Normals fixed"})
      grab(l);
  return stats;
}

// Our own edge check, independent of CGAL and admesh: every directed edge appears exactly once and
// its reverse exactly once (closed, consistently oriented, edge-manifold), no degenerate triangle,
// and no vertex whose triangles form more than one fan.
std::string edgeManifoldProblem(const TriangleMesh& m) {
  std::map<std::pair<int, int>, int> directed;
  for (const auto& t : m.triangles) {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return "a degenerate triangle";
    for (int e = 0; e < 3; ++e) ++directed[{t[size_t(e)], t[size_t((e + 1) % 3)]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1)
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " is used " +
             std::to_string(n) + " times in one direction";
    auto r = directed.find({e.second, e.first});
    if (r == directed.end() || r->second != 1)
      return "edge " + std::to_string(e.first) + "-" + std::to_string(e.second) + " has no opposite edge";
  }
  // One fan per vertex: the triangles around v, linked through their shared edges, are connected.
  std::vector<std::vector<size_t>> around(m.vertices.size());
  for (size_t t = 0; t < m.triangles.size(); ++t)
    for (int k : m.triangles[t]) around[size_t(k)].push_back(t);
  for (size_t v = 0; v < around.size(); ++v) {
    const auto& ts = around[v];
    if (ts.empty()) continue;
    // next[a] = the triangle across the edge (v, a) from the triangle holding (a, v)... walk the fan.
    std::map<int, size_t> byOutgoing; // triangle holding the directed edge v -> a
    for (size_t t : ts)
      for (int e = 0; e < 3; ++e)
        if (m.triangles[t][size_t(e)] == int(v)) byOutgoing[m.triangles[t][size_t((e + 1) % 3)]] = t;
    size_t walked = 0, t = ts.front();
    do {
      // In t, the edge arriving at v comes from vertex `from`; the next triangle leaves v towards it.
      int from = -1;
      for (int e = 0; e < 3; ++e)
        if (m.triangles[t][size_t((e + 1) % 3)] == int(v)) from = m.triangles[t][size_t(e)];
      auto it = byOutgoing.find(from);
      if (it == byOutgoing.end()) return "vertex " + std::to_string(v) + " has an open fan";
      t = it->second;
      ++walked;
    } while (t != ts.front() && walked <= ts.size());
    if (walked != ts.size()) return "vertex " + std::to_string(v) + " joins " + "more than one fan (pinched)";
  }
  return "";
}

std::string outDir(const std::string& name) {
  std::string d = std::string(MW_BINARY_DIR) + "/export_test/" + name;
  std::filesystem::remove_all(d);
  return d;
}

// Everything the issue asks of an exported body, checked on the file as written.
void requirePrintable(const ExportResult& res, const std::string& dir) {
  for (const auto& b : res.bodies) {
    INFO(b.name);
    std::string stl = dir + "/" + b.name + ".stl";
    auto back = readBinaryStl(stl);
    REQUIRE(back.isOk());
    REQUIRE(back->triangles.size() == b.mesh.triangles.size());
    CHECK(edgeManifoldProblem(*back) == "");
    MeshCheck c = checkMesh(*back);
    INFO(c.problem);
    CHECK(c.manifold);
    CHECK(c.closed);
    CHECK_FALSE(c.selfIntersects);
    CHECK(c.outward);
    CHECK(c.boundsVolume);
    CHECK(c.pieces == 1);
    CHECK(c.ok());
    CHECK(b.volume == Approx(c.volume).epsilon(1e-4));

    if (b.walls.empty() && b.opened.empty()) { // else: solidAgreement accounts for them
      Accounting acc = account(b);
      INFO("shell " << acc.shell << " + added " << acc.added << " - removed " << acc.removed << " = "
                    << acc.total() << " mm^3; the mesh holds " << c.volume);
      CHECK(c.volume == Approx(acc.total()).epsilon(0.01));
    }

    if (haveAdmesh()) {
      bool timedOut = false;
      auto s = admeshStats(stl, timedOut);
      if (timedOut) {
        WARN(
            stl << ": admesh did not return within 60 s (Debian's admesh 0.98 is known to hang on some "
                   "valid closed meshes, ../shared/README.md); the edge check and CGAL's checks above stand");
      } else {
        CHECK(s["Edges fixed"] == 0);
        CHECK(s["Degenerate facets"] == 0);
        CHECK(s["Facets removed"] == 0);
        CHECK(s["Facets added"] == 0);
        CHECK(s["Facets reversed"] == 0);
        CHECK(s["Backwards edges"] == 0);
        CHECK(s["Number of parts"] == 1);
      }
    } else {
      MW_SKIP_CHECK("admesh is not installed (setup.sh installs it: apt-get install admesh)");
    }
  }
}

// ---- The exported bodies against the printed solid the spec defines ----------------------------

struct Convex {
  std::vector<Vec3> n;
  std::vector<double> d;
  double excess(const Vec3& p) const {
    double e = -kInf;
    for (size_t k = 0; k < n.size(); ++k) e = std::max(e, n[k].dot(p) - d[k]);
    return e;
  }
};

Convex convexOf(const ConvexHull& h) { return Convex{h.planeNormals, h.planeOffsets}; }
Convex convexOf(const Polytope& p) { return Convex{p.faceNormals, p.faceOffsets}; }

struct Agreement {
  size_t samples = 0, mismatches = 0;
  size_t keepoutEmpty = 0, keepoutWallPrinted = 0, openedEmpty = 0, holesEmpty = 0, mountsPrinted = 0;
  std::string firstMismatch;
};

// Random points (fixed seed) in and around the hull, and in and around each keep-out: away from
// every surface (0.02 mm), the union of the read-back bodies must hold exactly
//   ((P - opened) + added) - holes,   P = (hull - every K) - (inner - every K+)   (the spec)
// where opened are the access openings, added the mount pieces, bosses and gussets, and holes the
// pilot holes, port openings and lid screw holes, each taken from the body the point belongs to (a
// lid's plate, else the enclosure: a lid's through hole reaches into the boss under it). So the
// keep-outs are empty (also of mounts), the hull's wall is open where a keep-out crosses it, K+ is
// printed, and nothing else is.
struct BodyOperands {
  Convex start;
  bool lid = false;
  std::vector<Convex> opened, added, holes;
};

Agreement solidAgreement(const Device& dev, const ExportResult& res, const std::vector<TriangleMesh>& meshes,
                         size_t count) {
  const Enclosure& enc = dev.enclosure;
  Convex hull = convexOf(enc.hull()), inner = convexOf(enc.inner());
  std::vector<Convex> K, Kp;
  for (const auto& k : enc.keepouts()) {
    K.push_back(convexOf(k.hull));
    Kp.push_back(convexOf(k.wall));
  }
  std::vector<BodyOperands> bodies;
  std::vector<Convex> all, other; // every operand (for the surface margin); other: the spec's own
  for (const auto& b : res.bodies) {
    BodyOperands bo;
    bo.start = convexOf(b.start.solid);
    bo.lid = b.name.rfind("lid_", 0) == 0;
    for (const auto& o : b.opened) bo.opened.push_back(convexOf(o.solid));
    for (const auto& o : b.added) bo.added.push_back(convexOf(o.solid));
    for (const auto& o : b.removed) {
      bool spec = o.what.rfind("keep-out ", 0) == 0 || o.what.rfind("the room of lids", 0) == 0;
      (spec ? other : bo.holes).push_back(convexOf(o.solid));
    }
    other.push_back(bo.start);
    for (const auto& o : b.hollow) other.push_back(convexOf(o.solid));
    for (const auto& o : b.walls) other.push_back(convexOf(o.solid));
    for (const auto* list : {&bo.opened, &bo.added, &bo.holes})
      all.insert(all.end(), list->begin(), list->end());
    bodies.push_back(std::move(bo));
  }
  all.insert(all.end(), other.begin(), other.end());
  std::vector<const TriangleMesh*> ptrs;
  for (const auto& m : meshes) ptrs.push_back(&m);
  MeshProbe probe(ptrs);
  auto any = [](const std::vector<Convex>& cs, const Vec3& p) {
    for (const auto& c : cs)
      if (c.excess(p) < 0) return true;
    return false;
  };
  auto nearAny = [](const std::vector<Convex>& cs, const Vec3& p) {
    for (const auto& c : cs)
      if (std::abs(c.excess(p)) < 0.02) return true;
    return false;
  };
  std::vector<Aabb> regions{enc.bounds().inflated(3.0)};
  for (const auto& k : enc.keepouts()) {
    Aabb kb = k.wall.bounds;
    const Aabb around = enc.bounds().inflated(3.0);
    kb.lo = kb.lo.cwiseMax(around.lo);
    kb.hi = kb.hi.cwiseMin(around.hi);
    regions.push_back(kb);
  }
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  Agreement a;
  for (size_t i = 0; i < count; ++i) {
    const Aabb& r = regions[i % regions.size()];
    Vec3 p(r.lo.x() + u01(rng) * r.size().x(), r.lo.y() + u01(rng) * r.size().y(),
           r.lo.z() + u01(rng) * r.size().z());
    if (std::abs(hull.excess(p)) < 0.02 || std::abs(inner.excess(p)) < 0.02 || nearAny(K, p) ||
        nearAny(Kp, p) || nearAny(all, p))
      continue;
    const BodyOperands* owner = &bodies.front(); // the enclosure, unless p is in a lid's plate
    for (const auto& bo : bodies)
      if (bo.lid && bo.start.excess(p) < 0) owner = &bo;
    const bool inK = any(K, p), inKp = any(Kp, p);
    const bool printed = hull.excess(p) < 0 && !inK && !(inner.excess(p) < 0 && !inKp);
    const bool inOpened = any(owner->opened, p), inAdded = any(owner->added, p),
               inHole = any(owner->holes, p);
    const bool expected = ((printed && !inOpened) || inAdded) && !inHole && !inK;
    const bool got = probe.inside(p);
    ++a.samples;
    if (got != expected) {
      if (a.mismatches++ == 0) {
        std::ostringstream os;
        os << "at (" << p.transpose() << "): the print " << (got ? "has" : "lacks") << " material; spec "
           << printed << ", opened " << inOpened << ", added " << inAdded << ", hole " << inHole << ", K "
           << inK << " (in " << (owner->lid ? "a lid" : "the enclosure") << ")";
        a.firstMismatch = os.str();
      }
      continue;
    }
    if (inK && hull.excess(p) < 0) ++a.keepoutEmpty;
    if (inKp && !inK && printed && !inOpened && !inHole) ++a.keepoutWallPrinted;
    if (inOpened && !inAdded && hull.excess(p) < 0) ++a.openedEmpty;
    if (inHole && hull.excess(p) < 0) ++a.holesEmpty;
    if (inAdded && !inHole && !inK) ++a.mountsPrinted;
  }
  return a;
}

std::vector<TriangleMesh> readBack(const ExportResult& res, const std::string& dir) {
  std::vector<TriangleMesh> out;
  for (const auto& b : res.bodies) {
    auto m = readBinaryStl(dir + "/" + b.name + ".stl");
    REQUIRE(m.isOk());
    out.push_back(std::move(m).value());
  }
  return out;
}

ExportResult exportOk(const Device& dev, const Design& des, const std::string& dir, ExportOptions opt = {}) {
  auto res = buildPrintable(dev, des, opt);
  if (!res) FAIL(res.message());
  Status st = writePrintable(*res, dir, opt);
  if (!st) FAIL(st.message());
  return std::move(res).value();
}

const ExportBody& body(const ExportResult& r, const std::string& name) {
  for (const auto& b : r.bodies)
    if (b.name == name) return b;
  FAIL("no body " << name);
  return r.bodies.front();
}

size_t countRemoved(const ExportBody& b, const std::string& prefix) {
  size_t n = 0;
  for (const auto& o : b.removed) n += o.what.rfind(prefix, 0) == 0;
  return n;
}

} // namespace

TEST_CASE("export of the example design: closed 2-manifolds whose volume adds up", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  std::string dir = outDir("example");
  ExportResult res = exportOk(dev, des, dir);
  REQUIRE(res.bodies.size() == 2);
  REQUIRE(res.bodies[0].name == "enclosure");
  REQUIRE(res.bodies[1].name == "lid_0");
  for (const auto& w : res.warnings) WARN(w);
  CHECK(res.warnings.empty());

  const ExportBody& e = res.bodies[0];
  size_t screws = 0, pieces = 0;
  for (const auto& c : dev.components) screws += c.fasteners.size();
  for (const auto& m : des.mounts) pieces += m.pieces.size();
  CHECK(countRemoved(e, "pilot hole of ") == screws);
  CHECK(e.added.size() == pieces + res.lidScrews.size());
  CHECK(res.lidScrews.size() == 4); // a box: four free corners under the lid
  CHECK(countRemoved(res.bodies[1], "hole for lid_0 screw") == 4);
  requirePrintable(res, dir);

  // The lid plate is the top wall: the hull's top face, as thick as the walls.
  Aabb hb = dev.enclosure.bounds();
  double t = dev.enclosure.wallThickness();
  CHECK(res.bodies[1].start.solid.volume == Approx(hb.size().x() * hb.size().y() * t).epsilon(1e-9));

  // Files: both STLs and a 3MF package.
  for (const char* f : {"enclosure.stl", "lid_0.stl", "print.3mf"}) CHECK(exists(dir + "/" + f));
  std::ifstream z(dir + "/print.3mf", std::ios::binary);
  std::string zip((std::istreambuf_iterator<char>(z)), std::istreambuf_iterator<char>());
  CHECK(zip.compare(0, 4, "PK\x03\x04") == 0);
  for (const char* part : {"[Content_Types].xml", "_rels/.rels", "3D/3dmodel.model", "unit=\"millimeter\""})
    CHECK(zip.find(part) != std::string::npos);
  if (std::system("command -v unzip > /dev/null 2>&1") == 0)
    CHECK(std::system(("unzip -tq '" + dir + "/print.3mf' > /dev/null").c_str()) == 0);
}

TEST_CASE("pilot holes reach the tip with 0.8 of the screw's diameter", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  auto res = buildPrintable(dev, des);
  REQUIRE(res.isOk());
  const ExportBody& e = res->bodies[0];
  const Placement& p = des.placements[0];
  const Component& c = dev.components[size_t(p.component)];
  const AxisRotation& R = axisRotation(p.rotation);
  Vec3 tip = R.apply(c.fasteners[0].tip()) + p.position;
  Vec3 head = R.apply(c.fasteners[0].head) + p.position;
  const ExportOperand* hole = nullptr;
  for (const auto& o : e.removed)
    if (o.what == "pilot hole of '" + c.id + "' screw 1") hole = &o;
  REQUIRE(hole);
  Aabb hb;
  for (const auto& v : hole->solid.vertices) hb.extend(v);
  Vec3 dir = (tip - head).normalized();
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (std::abs(dir[a]) > std::abs(dir[axis])) axis = a;
  CHECK(std::min(hb.lo[axis], hb.hi[axis]) == Approx(std::min(tip[axis], head[axis])).margin(1e-6));
  CHECK(std::max(hb.lo[axis], hb.hi[axis]) == Approx(std::max(tip[axis], head[axis])).margin(1e-6));
  int other = (axis + 1) % 3;
  CHECK(hb.size()[other] == Approx(2 * 0.8 * c.fasteners[0].radius).epsilon(0.02));
}

TEST_CASE("a port through a wall gets an opening with clearance", "[export]") {
  // The small box with a port sticking through the x = 100 wall.
  std::string text = kSmallBox;
  auto at = text.find("\"max\": [20,15,10]}]");
  REQUIRE(at != std::string::npos);
  text.replace(at, std::string("\"max\": [20,15,10]}]").size(),
               "\"max\": [20,15,10]}, {\"min\": [20,-4,3], \"max\": [31,4,7], \"role\": \"port\"}]");
  Device dev = deviceFromJson(text);
  // The board's port reaches x = 72 + 31 = 103 (through the 98..100 wall).
  DesignState st = initialState(dev);
  st.components[0].position = Vec3(72, 30, 12);
  st.components[0].rotation = 0;
  st.components[1].position = Vec3(25, 60, 2);
  st.components[1].rotation = 0;
  st.order = {0, 1};
  Design des = realizeDesign(dev, st);
  ExportOptions opt;
  opt.requireValidDesign = false; // the paths of this hand layout are not the point here
  std::string dir = outDir("port");
  ExportResult res = exportOk(dev, des, dir, opt);
  const ExportBody& e = body(res, "enclosure");
  const ExportOperand* opening = nullptr;
  for (const auto& o : e.removed)
    if (o.what.rfind("opening for 'board' port box 2", 0) == 0) opening = &o;
  REQUIRE(opening);
  Aabb ob;
  for (const auto& v : opening->solid.vertices) ob.extend(v);
  CHECK(ob.lo.y() == Approx(30 - 4 - 0.5));
  CHECK(ob.hi.y() == Approx(30 + 4 + 0.5));
  CHECK(ob.lo.z() == Approx(12 + 3 - 0.5));
  CHECK(ob.hi.z() == Approx(12 + 7 + 0.5));
  CHECK(ob.lo.x() == Approx(98 - 0.5)); // the wall only, not the mounts inside
  CHECK(ob.hi.x() > 100);
  requirePrintable(res, dir);
  // The opening is a hole through the wall: 9 x 5 mm through 2 mm.
  Accounting acc = account(e);
  CHECK(acc.removed > 9 * 5 * 2 * 0.99);
}

TEST_CASE("bad input gives one clear error", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  SECTION("a component not placed") {
    Design d = des;
    d.placements.pop_back();
    auto r = buildPrintable(dev, d);
    REQUIRE_FALSE(r.isOk());
    CHECK(r.status().kind() == ErrorKind::BadInput);
    CHECK(r.message().find("is not placed") != std::string::npos);
  }
  SECTION("a rotation that is not an axis rotation") {
    Design d = des;
    d.placements[0].rotation = -1;
    auto r = buildPrintable(dev, d);
    REQUIRE_FALSE(r.isOk());
    CHECK(r.message().find("axis rotation") != std::string::npos);
  }
  SECTION("an invalid design is refused unless forced") {
    Design d = des;
    d.placements[0].position += Vec3(0, 0, 500); // out of the enclosure
    d.placements[0].path.back() = d.placements[0].position;
    auto r = buildPrintable(dev, d);
    REQUIRE_FALSE(r.isOk());
    CHECK(r.status().kind() == ErrorKind::BadInput);
    CHECK(r.message().find("not valid") != std::string::npos);
    CHECK(r.message().find("--force") != std::string::npos);
    ExportOptions opt;
    opt.requireValidDesign = false;
    CHECK(buildPrintable(dev, d, opt).isOk());
  }
  SECTION("an unwritable output directory") {
    auto r = buildPrintable(dev, des);
    REQUIRE(r.isOk());
    std::string file = std::string(MW_BINARY_DIR) + "/export_test_not_a_dir";
    { std::ofstream(file) << "x"; }
    Status st = writePrintable(*r, file + "/sub");
    CHECK_FALSE(st.isOk());
    CHECK(st.kind() == ErrorKind::Io);
  }
  SECTION("a cancelled export stops with Cancelled") {
    CancelToken token;
    token.cancel();
    ExportOptions opt;
    opt.cancel = &token;
    auto r = buildPrintable(dev, des, opt);
    REQUIRE_FALSE(r.isOk());
    CHECK(r.status().kind() == ErrorKind::Cancelled);
  }
}

TEST_CASE("progress runs from 0 to 1 over the boolean steps", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  std::vector<double> seen;
  ExportOptions opt;
  opt.progress = [&](double f, const std::string&) { seen.push_back(f); };
  auto r = buildPrintable(dev, des, opt);
  REQUIRE(r.isOk());
  REQUIRE(seen.size() >= r->booleanOps);
  CHECK(seen.back() == 1.0);
  CHECK(std::is_sorted(seen.begin(), seen.end()));
}

TEST_CASE("the mesh check catches what a printer would choke on", "[export]") {
  auto cube = convexHull({Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(0, 0, 1),
                          Vec3(1, 0, 1), Vec3(0, 1, 1), Vec3(1, 1, 1)});
  REQUIRE(cube.isOk());
  TriangleMesh m = meshOf(*cube);
  MeshCheck ok = checkMesh(m);
  CHECK(ok.ok());
  CHECK(ok.volume == Approx(1.0));
  CHECK(m.volume() == Approx(1.0));
  TriangleMesh open = m;
  open.triangles.pop_back();
  CHECK_FALSE(checkMesh(open).closed);
  CHECK_FALSE(checkMesh(open).ok());
  TriangleMesh flipped = m;
  for (auto& t : flipped.triangles) std::swap(t[1], t[2]);
  CHECK_FALSE(checkMesh(flipped).outward);
  TriangleMesh two = m, shifted = m;
  for (auto& v : shifted.vertices) v += Vec3(0.5, 0.5, 0.5);
  two.append(shifted); // two overlapping cubes in one mesh
  CHECK(checkMesh(two).selfIntersects);
  CHECK_FALSE(checkMesh(two).ok());
}

TEST_CASE("crusher and chirpy export clean (designs from the optimizer)", "[export]") {
  struct Case {
    const char* device;
    size_t lids;
  };
  for (const Case& k : {Case{"crusher", 1}, Case{"chirpy", 2}}) {
    INFO(k.device);
    Device dev = assetDevice(std::string(k.device) + ".json");
    const Design des = storedDesign(k.device, dev);
    ExportOptions opt;
    std::string dir = outDir(k.device);
    ExportResult res = exportOk(dev, des, dir, opt);
    CHECK(res.bodies.size() == 1 + k.lids);
    for (const auto& w : res.warnings) WARN(w);
    requirePrintable(res, dir);
    // Every port box that leaves the inner volume has an opening.
    size_t crossing = 0;
    for (const auto& p : des.placements) {
      const Component& c = dev.components[size_t(p.component)];
      for (size_t b = 0; b < c.boxes.size(); ++b) {
        if (c.boxes[b].role != BoxRole::Port) continue;
        Aabb w = axisRotation(p.rotation).apply(c.boxes[b].box).translated(p.position);
        double excess = -kInf;
        for (int i = 0; i < 8; ++i)
          excess = std::max(
              excess, dev.enclosure.innerExcess(Vec3(i & 1 ? w.hi.x() : w.lo.x(), i & 2 ? w.hi.y() : w.lo.y(),
                                                     i & 4 ? w.hi.z() : w.lo.z())));
        if (excess <= 0.05) continue;
        ++crossing;
        size_t found = 0;
        // A panel part's (chirpy's power switch: no screws, no mount) is its bushing hole.
        const std::string port = "'" + c.id + "' port box " + std::to_string(b + 1);
        for (const auto& body : res.bodies)
          found += countRemoved(body, "opening for " + port) + countRemoved(body, "panel hole for " + port);
        INFO(c.id << " port box " << b + 1 << " leaves the inner volume by " << excess << " mm");
        CHECK(found >= 1);
      }
    }
    CHECK(crossing >= 2);
    CHECK(res.lidScrews.size() >= 2 * k.lids);
  }
}

TEST_CASE("PrusaSlicer slices the exported crusher enclosure into G-code", "[export][slicer]") {
  if (std::system("command -v prusa-slicer > /dev/null 2>&1") != 0)
    MW_SKIP("prusa-slicer is not installed (setup.sh installs it: apt-get install prusa-slicer)");
  Device dev = assetDevice("crusher.json");
  const Design des = storedDesign("crusher", dev);
  ExportOptions opt;
  std::string dir = outDir("slicer");
  exportOk(dev, des, dir, opt);
  std::string gcode = dir + "/enclosure.gcode", log = dir + "/prusa-slicer.log";
  std::string cmd =
      "prusa-slicer --export-gcode --output '" + gcode + "' '" + dir + "/enclosure.stl' > '" + log + "' 2>&1";
  int rc = std::system(cmd.c_str());
  std::ifstream l(log);
  std::string text((std::istreambuf_iterator<char>(l)), std::istreambuf_iterator<char>());
  INFO(text.substr(text.size() > 2000 ? text.size() - 2000 : 0));
  REQUIRE(rc == 0);
  CHECK(text.find("[error]") == std::string::npos);
  std::ifstream g(gcode);
  std::string out((std::istreambuf_iterator<char>(g)), std::istreambuf_iterator<char>());
  CHECK(out.find(";LAYER_CHANGE") != std::string::npos);
  CHECK(out.find("; filament used [mm]") != std::string::npos);
}

TEST_CASE("the export job runs on a worker, reports progress and can be cancelled", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  {
    std::string dir = outDir("job");
    ExportJob job(dev, des, dir);
    job.start();
    job.wait();
    REQUIRE(job.finished());
    REQUIRE(job.result().isOk());
    CHECK(job.progress() == 1.0);
    CHECK(job.result()->files.size() == 3);
    CHECK(exists(dir + "/enclosure.stl"));
  }
  {
    ExportJob job(dev, des, "");
    job.cancel(); // before it starts: it stops at the first checkpoint
    job.start();
    job.wait();
    REQUIRE(job.finished());
    REQUIRE_FALSE(job.result().isOk());
    CHECK(job.result().status().kind() == ErrorKind::Cancelled);
  }
  {
    ExportJob job(dev, des, ""); // destroyed while running: cancels and joins
    job.start();
  }
}

// ---- Access openings (issue 11) ---------------------------------------------------------------

namespace {

struct Example {
  std::string name, device, design; // device and design paths
};

Design loadDesign(const Example& e, const Device& dev) {
  auto d = readDesignFile(e.design, dev);
  if (!d) FAIL(e.design << ": " << d.message());
  return std::move(d).value();
}

// The examples with access ports and a stored design the checker accepts.
std::vector<Example> accessExamples() {
  std::vector<Example> out = {
      {"distance-meter", assetPath("devices/example.device.json"), assetPath("devices/example.design.json")},
      {"access-port", assetPath("devices/access-port.device.json"),
       assetPath("devices/access-port.design.json")}};
  for (const char* robot : {"crusher-access", "chirpy-access", "clumsy-access"}) {
    std::string design = sourcePath(std::string("tests/core/export/data/") + robot + ".design.json");
    if (exists(design)) out.push_back({robot, assetPath(std::string("devices/") + robot + ".json"), design});
  }
  return out;
}

} // namespace

TEST_CASE("access openings: no ray from a port face outward hits the exported STL", "[export][access]") {
  for (const Example& e : accessExamples()) {
    INFO(e.name);
    auto dev = readDeviceFile(e.device);
    REQUIRE(dev.isOk());
    Design des = loadDesign(e, *dev);
    CheckReport rep = checkDesign(*dev, des);
    INFO((rep.issues.empty() ? std::string() : rep.issues.front().message));
    REQUIRE(rep.valid());
    std::string dir = outDir("access-" + e.name);
    ExportResult res = exportOk(*dev, des, dir);
    requirePrintable(res, dir);
    std::vector<TriangleMesh> back = readBack(res, dir);
    std::vector<const TriangleMesh*> ptrs;
    for (const auto& m : back) ptrs.push_back(&m);
    auto rays = castAccessRays(*dev, des, ptrs);
    size_t ports = 0;
    for (const auto& c : dev->components)
      for (const auto& b : c.boxes) ports += b.access.has_value();
    REQUIRE(rays.size() == ports);
    int cast = 0, blocked = 0, insideHull = 0;
    for (const auto& r : rays) {
      INFO(r.port << ": " << r.blocked << " of " << r.rays << " rays blocked");
      CHECK(r.rays >= 25);
      CHECK(r.blocked == 0);
      cast += r.rays;
      blocked += r.blocked;
      insideHull += r.insideHull;
    }
    // The closed hull blocks every ray that starts inside it (a port face may stand out of the hull
    // already): the test can fail.
    TriangleMesh hull = meshOf(dev->enclosure.hull());
    int closedBlocked = 0;
    for (const auto& r : castAccessRays(*dev, des, {&hull})) closedBlocked += r.blocked;
    CHECK(closedBlocked >= insideHull); // a ray from outside may still cross a slanted face
    CHECK(insideHull > 0);
    // The access corridors themselves (spec rule 6b: B swept along d until outside the hull) cross
    // no triangle of the print, so each is empty of material (part of it lies outside); the closed
    // hull is crossed by every corridor that starts inside it.
    int corridors = 0, crossedHull = 0, crossedPrint = 0;
    for (const auto& p : des.placements) {
      if (!dev->components[size_t(p.component)].hasAccess()) continue;
      PlacedComponent pc;
      placeComponent(*dev, p.component, p.position, p.rotation, {p.position}, ComponentMount{}, pc);
      for (const PlacedAccess& acc : pc.access) {
        Aabb corridor = acc.corridor.bounds();
        corridor.lo += Vec3::Constant(1e-3); // open by a micron: a face the cut shares is not a crossing
        corridor.hi -= Vec3::Constant(1e-3);
        INFO(dev->components[size_t(p.component)].id << " box " << acc.box);
        const int crossing = trianglesCrossing(ptrs, corridor);
        CHECK(crossing == 0);
        crossedPrint += crossing > 0;
        ++corridors;
        crossedHull += trianglesCrossing({&hull}, corridor) > 0;
      }
    }
    CHECK(corridors == int(ports));
    CHECK(crossedHull > 0);
    // The export's own count agrees with the read-back files.
    int own = 0;
    for (const auto& r : res.access) own += r.blocked;
    CHECK(own == 0);
    Agreement a = solidAgreement(*dev, res, back, 60000);
    INFO(a.firstMismatch);
    CHECK(a.mismatches == 0);
    CHECK(a.openedEmpty > 0);
    std::printf(
        "access %-15s %zu ports, %d rays cast, %d blocked (closed hull: %d blocked); corridors crossing the "
        "print: %d of %d (the closed hull: %d); solid: %zu samples, %zu mismatches\n",
        e.name.c_str(), ports, cast, blocked, closedBlocked, crossedPrint, corridors, crossedHull, a.samples,
        a.mismatches);
  }
}

// ---- Keep-outs (issue 12) --------------------------------------------------------------------

TEST_CASE("keep-outs: the bodies are the printed solid of the spec, closed and manifold",
          "[export][keepout]") {
  std::vector<Example> cases = {
      {"keepout-l", assetPath("devices/keepout-l.device.json"), assetPath("devices/keepout-l.design.json")},
      {"ushape-n8", assetPath("devices/ushape-n8.json"),
       sourcePath("tests/core/export/data/ushape-n8.design.json")}};
  for (const Example& e : cases) {
    INFO(e.name);
    auto dev = readDeviceFile(e.device);
    REQUIRE(dev.isOk());
    REQUIRE(!dev->enclosure.keepouts().empty());
    Design des = loadDesign(e, *dev);
    REQUIRE(checkDesign(*dev, des).valid());
    std::string dir = outDir("keepout-" + e.name);
    ExportResult res = exportOk(*dev, des, dir);
    for (const auto& w : res.warnings) WARN(w);
    requirePrintable(res, dir);
    const ExportBody& encl = body(res, "enclosure");
    CHECK(encl.walls.size() == dev->enclosure.keepouts().size());
    CHECK(countRemoved(encl, "keep-out ") == dev->enclosure.keepouts().size());
    Agreement a = solidAgreement(*dev, res, readBack(res, dir), 150000);
    INFO(a.firstMismatch);
    CHECK(a.mismatches == 0);
    CHECK(a.keepoutEmpty > 100);       // K within the hull: empty, its hull walls open
    CHECK(a.keepoutWallPrinted > 100); // K+ within the inner volume: printed
    CHECK(a.holesEmpty > 0);
    CHECK(a.mountsPrinted > 0);
    std::printf(
        "keep-out %-10s solid: %zu samples, %zu mismatches; %zu in K (empty), %zu in K+ walls (printed)\n",
        e.name.c_str(), a.samples, a.mismatches, a.keepoutEmpty, a.keepoutWallPrinted);
  }
}

namespace {

// The enclosure of `from` (a box hull with box keep-outs) holding one small cell and nothing else to
// print (no mount, no screws, no access, no lid bosses), and a design with the cell in a corner of
// the inner volume: the bodies are then the spec's printed solid alone.
struct BareEnclosure {
  Device device;
  Design design;
};

std::string pointsJson(const std::vector<Vec3>& pts) {
  std::ostringstream os;
  os.precision(17);
  os << "[";
  for (size_t i = 0; i < pts.size(); ++i)
    os << (i ? "," : "") << "[" << pts[i].x() << "," << pts[i].y() << "," << pts[i].z() << "]";
  os << "]";
  return os.str();
}

Aabb hullBounds(const ConvexHull& h) {
  Aabb b;
  for (const auto& v : h.vertices) b.extend(v);
  return b;
}

BareEnclosure bareEnclosure(const Device& from) {
  const Enclosure& e = from.enclosure;
  std::ostringstream dev;
  dev.precision(17);
  dev << R"({"format": "device/1", "name": "bare", "enclosure": {"hull": )" << pointsJson(e.hullPoints())
      << R"(, "wall_thickness": )" << e.wallThickness() << R"(, "lids": [[0, 0, 1]], "keepouts": [)";
  for (size_t q = 0; q < e.keepouts().size(); ++q)
    dev << (q ? "," : "") << R"({"hull": )" << pointsJson(e.keepouts()[q].points) << "}";
  dev << R"(]}, "margin": 1, "components": [{"id": "cell", "boxes": [{"min": [-5, -5, 0], "max": [5, 5, 10]}],
           "mount": false, "rotations": "none"}]})";
  BareEnclosure b{deviceFromJson(dev.str()), Design{}};
  const Aabb in = hullBounds(b.device.enclosure.inner());
  const Vec3 at(in.lo.x() + 8, in.lo.y() + 8, in.lo.z());
  const Vec3 above(at.x(), at.y(), b.device.enclosure.bounds().hi.z() + 5);
  std::ostringstream des;
  des.precision(17);
  des << R"({"format": "design/1", "device": "bare", "placements": [{"id": "cell", "position": )"
      << "[" << at.x() << "," << at.y() << "," << at.z() << "]"
      << R"(, "rotation": [[1,0,0],[0,1,0],[0,0,1]], "path": )" << pointsJson({above, at})
      << R"(}], "mounts": []})";
  auto v = json::parse(des.str());
  REQUIRE(v.isOk());
  auto d = parseDesign(*v, b.device);
  if (!d) FAIL(d.message());
  b.design = std::move(d).value();
  return b;
}

double boxVolume(const Aabb& a, const Aabb& b) { // of their intersection
  Vec3 lo = a.lo.cwiseMax(b.lo), hi = a.hi.cwiseMin(b.hi);
  return (hi - lo).cwiseMax(Vec3::Zero()).prod();
}

} // namespace

TEST_CASE("keep-outs: the printed volume is the spec's, analytically (L and U shapes)", "[export][keepout]") {
  for (const char* file : {"keepout-l.device.json", "ushape-n8.json"}) {
    INFO(file);
    BareEnclosure b = bareEnclosure(assetDevice(file));
    const Enclosure& enc = b.device.enclosure;
    CheckReport rep = checkDesign(b.device, b.design);
    INFO((rep.issues.empty() ? std::string() : rep.issues.front().message));
    REQUIRE(rep.valid());
    // Box hull, box keep-outs: hull - K - (inner - K+) has the volume
    //   V(H) - V(H n K) - V(I) + V(I n K+)   (K within K+, the inner volume within the hull)
    const Aabb H = enc.bounds(), I = hullBounds(enc.inner());
    REQUIRE(enc.hull().volume == Approx(H.size().prod()).epsilon(1e-12));
    double analytic = H.size().prod() - I.size().prod();
    for (const auto& k : enc.keepouts()) {
      REQUIRE(k.hull.volume == Approx(k.solid.bounds.size().prod()).epsilon(1e-12));
      analytic += -boxVolume(H, k.solid.bounds) + boxVolume(I, k.wall.bounds);
    }
    ExportOptions opt;
    opt.bossLengths.clear(); // no lid bosses: nothing but the spec's solid
    opt.gussets = false;
    std::string dir = outDir(std::string("analytic-") + file);
    ExportResult res = exportOk(b.device, b.design, dir, opt);
    REQUIRE(res.lidScrews.empty());
    requirePrintable(res, dir); // closed, manifold, one piece each, admesh fixes nothing
    double exported = 0.0;
    for (const auto& m : readBack(res, dir)) exported += m.volume();
    std::printf("analytic %-22s printed volume %.1f mm^3, exported (enclosure + lids, read back) %.1f mm^3, "
                "rel. error %.2e\n",
                file, analytic, exported, std::abs(exported - analytic) / analytic);
    CHECK(exported == Approx(analytic).epsilon(1e-5)); // the STL's floats
    Agreement a = solidAgreement(b.device, res, readBack(res, dir), 60000);
    INFO(a.firstMismatch);
    CHECK(a.mismatches == 0);
    CHECK(a.keepoutEmpty > 100);
    CHECK(a.keepoutWallPrinted > 100);
  }
}

TEST_CASE("the bodies of plain designs are the printed solid too", "[export]") {
  Device dev = assetDevice("example-n8.device.json");
  Design des = assetDesign("example-n8.design.json", dev);
  std::string dir = outDir("agree-example-n8");
  ExportResult res = exportOk(dev, des, dir);
  Agreement a = solidAgreement(dev, res, readBack(res, dir), 60000);
  INFO(a.firstMismatch);
  CHECK(a.mismatches == 0);
  CHECK(a.mountsPrinted > 0);
  CHECK(a.holesEmpty > 0);
}

// ---- Printability and the 3MF (issue 14) -----------------------------------------------------

TEST_CASE("printability: the least-support orientation, gussets that pass the checker", "[export][print]") {
  std::vector<Example> cases = {
      {"example-n8", assetPath("devices/example-n8.device.json"),
       assetPath("devices/example-n8.design.json")},
      {"distance-meter", assetPath("devices/example.device.json"), assetPath("devices/example.design.json")},
      {"keepout-l", assetPath("devices/keepout-l.device.json"), assetPath("devices/keepout-l.design.json")},
      {"ushape-n8", assetPath("devices/ushape-n8.json"),
       sourcePath("tests/core/export/data/ushape-n8.design.json")}};
  size_t gussets = 0;
  for (const Example& e : cases) {
    INFO(e.name);
    auto dev = readDeviceFile(e.device);
    REQUIRE(dev.isOk());
    Design des = loadDesign(e, *dev);
    ExportOptions plain;
    plain.gussets = false;
    auto before = buildPrintable(*dev, des, plain);
    REQUIRE(before.isOk());
    std::string dir = outDir("print-" + e.name);
    ExportResult res = exportOk(*dev, des, dir);
    requirePrintable(res, dir);
    REQUIRE(res.bodies.size() == before->bodies.size());
    for (size_t i = 0; i < res.bodies.size(); ++i) {
      const ExportBody& b = res.bodies[i];
      const BodyPrintability& p = b.print;
      INFO(b.name << ": " << p.chosen.label << ", " << p.chosen.area.support << " mm^2 (before "
                  << p.supportBefore << ")");
      REQUIRE(p.candidates.size() >= 6);
      // Without gussets the chosen orientation needs no more support than any candidate (tie margin).
      const BodyPrintability& q = before->bodies[i].print;
      for (const auto& c : q.candidates)
        CHECK(q.chosen.area.support <= c.area.support + std::max(1.0, 0.01 * c.area.support));
      CHECK(q.chosen.down.dot(p.chosen.down) > 0.999); // the same orientation with gussets
      CHECK(p.supportBefore == Approx(q.chosen.area.support).margin(1e-6));
      CHECK(p.chosen.area.support <= p.supportBefore + 1e-6);
      // It is what the file holds, turned to the bed.
      auto back = readBinaryStl(dir + "/" + b.name + ".stl");
      REQUIRE(back.isOk());
      CHECK(overhangArea(*back, p.chosen.down).support == Approx(p.chosen.area.support).margin(0.01));
      CHECK((b.printRotation * p.chosen.down - Vec3(0, 0, -1)).norm() < 1e-9);
      double remaining = 0;
      for (const auto& r : p.remaining) remaining += r.area;
      CHECK(remaining == Approx(p.chosen.area.support).margin(0.01));
      if (b.name == "enclosure" && dev->enclosure.mainLid() >= 0) // open side up, on its floor
        CHECK(p.chosen.down.dot(dev->enclosure.faces()[size_t(dev->enclosure.mainLid())].normal) < -0.999);
      if (b.name.rfind("lid_", 0) == 0) CHECK(p.chosen.area.support == Approx(0.0).margin(1e-6));
      gussets += size_t(p.gussets);
    }
    // The gussets, taken as mount pieces of the design, keep it valid (ours and the shared checker).
    Design with = designWithGussets(des, res);
    CheckReport rep = checkDesign(*dev, with);
    INFO((rep.issues.empty() ? std::string() : rep.issues.front().message));
    CHECK(rep.valid());
    int shared = sharedVerdict(*dev, with, "gussets_" + e.name);
    if (shared < 0)
      WARN("the shared checker is absent; the gussets are judged by ours only");
    else
      CHECK(shared == 0);
    std::printf("print %-15s", e.name.c_str());
    for (const auto& b : res.bodies)
      std::printf("  %s: %.1f -> %.1f mm^2 (%d gussets)", b.name.c_str(), b.print.supportBefore,
                  b.print.chosen.area.support, b.print.gussets);
    std::printf("\n");
  }
  CHECK(gussets > 0);
}

namespace {

// The 3MF's model part, read back from the stored zip: per object its name and vertices.
struct ThreeMfContent {
  std::vector<std::string> names;
  std::vector<std::vector<Vec3>> vertices;
};

ThreeMfContent readThreeMf(const std::string& path) {
  std::ifstream z(path, std::ios::binary);
  std::string zip((std::istreambuf_iterator<char>(z)), std::istreambuf_iterator<char>());
  ThreeMfContent c;
  size_t at = zip.find("<resources>");
  REQUIRE(at != std::string::npos);
  while ((at = zip.find("<object ", at)) != std::string::npos) {
    size_t n = zip.find("name=\"", at) + 6;
    c.names.push_back(zip.substr(n, zip.find('"', n) - n));
    c.vertices.emplace_back();
    size_t end = zip.find("</object>", at);
    for (size_t v = zip.find("<vertex ", at); v < end; v = zip.find("<vertex ", v + 1)) {
      Vec3 p;
      for (int k = 0; k < 3; ++k) {
        size_t q = zip.find(std::string(" ") + char('x' + k) + "=\"", v) + 4;
        p[k] = std::atof(zip.c_str() + q);
      }
      c.vertices.back().push_back(p);
    }
    at = end;
  }
  return c;
}

} // namespace

TEST_CASE("print.3mf: one named object per body, turned for printing, side by side on the bed",
          "[export][3mf]") {
  Device dev = assetDevice("example.device.json"); // the distance meter: an enclosure and two lids
  Design des = assetDesign("example.design.json", dev);
  std::string dir = outDir("3mf");
  ExportResult res = exportOk(dev, des, dir);
  ThreeMfContent c = readThreeMf(dir + "/print.3mf");
  REQUIRE(c.names.size() == res.bodies.size());
  ExportOptions opt;
  std::vector<Aabb> boxes;
  for (size_t i = 0; i < c.names.size(); ++i) {
    INFO(c.names[i]);
    CHECK(c.names[i] == res.bodies[i].name);
    Aabb b;
    for (const auto& v : c.vertices[i]) b.extend(v);
    CHECK(b.lo.z() == Approx(0.0).margin(1e-6)); // on the bed
    CHECK(b.lo.x() >= 0.0);
    CHECK(b.lo.y() >= 0.0);
    CHECK(b.hi.x() <= opt.bedX);
    CHECK(b.hi.y() <= opt.bedY);
    // In its print orientation: the same support area as the report, measured with down = -z.
    TriangleMesh m;
    m.vertices = c.vertices[i];
    m.triangles = res.bodies[i].mesh.triangles;
    CHECK(overhangArea(m, Vec3(0, 0, -1)).support ==
          Approx(res.bodies[i].print.chosen.area.support).margin(0.5));
    for (const auto& o : boxes) CHECK(o.gap(b) > 0.0); // apart
    boxes.push_back(b);
  }
  if (std::system("command -v prusa-slicer > /dev/null 2>&1 && command -v timeout > /dev/null 2>&1 && "
                  "command -v unzip > /dev/null 2>&1") != 0) {
    WARN("prusa-slicer (or unzip) is not installed; PrusaSlicer's reading of print.3mf is not checked");
    return;
  }
  // PrusaSlicer reads it and saves it again as its own 3MF, positions kept: one object per body, with
  // the body's name, and its mesh repair found nothing to fix.
  std::string again = dir + "/prusa.3mf", log = dir + "/prusa.log", config = dir + "/prusa.config";
  int rc = std::system(("timeout 120 prusa-slicer --export-3mf --dont-arrange --output '" + again + "' '" +
                        dir + "/print.3mf' > '" + log + "' 2>&1 && unzip -p '" + again +
                        "' Metadata/Slic3r_PE_model.config > '" + config + "'")
                           .c_str());
  std::ifstream l(config);
  std::string text((std::istreambuf_iterator<char>(l)), std::istreambuf_iterator<char>());
  INFO(text.substr(0, 3000));
  REQUIRE(rc == 0);
  size_t objects = 0;
  for (size_t at = text.find("<object "); at != std::string::npos; at = text.find("<object ", at + 1))
    ++objects;
  CHECK(objects == res.bodies.size());
  for (const auto& b : res.bodies)
    CHECK(text.find("key=\"name\" value=\"" + b.name + "\"") != std::string::npos);
  size_t clean = 0, stats = 0;
  for (size_t at = text.find("edges_fixed=\""); at != std::string::npos;
       at = text.find("edges_fixed=\"", at + 1)) {
    ++stats;
    clean += text.compare(at, 15, "edges_fixed=\"0\"") == 0;
  }
  CHECK(stats == res.bodies.size());
  CHECK(clean == stats);
}
