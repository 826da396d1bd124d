// The printable export (issue 5): every exported body is a closed 2-manifold (CGAL's is_closed,
// no self-intersection, admesh fixes nothing), and its volume is that of the shell plus the mounts
// minus the holes, accounted independently of CGAL from the convex operands.
#include "core/export/export_job.h"
#include "core/export/printable_export.h"

#include "../model_fixtures.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/io/json.h"
#include "core/optim/cancel_token.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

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

// ---- admesh (Debian's), when installed -------------------------------------------------------

bool haveAdmesh() { return std::system("command -v admesh > /dev/null 2>&1") == 0; }

// admesh's statistics for a file, by label ("Edges fixed" -> 0).
std::map<std::string, double> admeshStats(const std::string& stl) {
  std::string log = stl + ".admesh.txt";
  std::string cmd = "admesh '" + stl + "' > '" + log + "' 2>&1";
  REQUIRE(std::system(cmd.c_str()) == 0);
  std::ifstream in(log);
  std::map<std::string, double> stats;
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
    MeshCheck c = checkMesh(*back);
    INFO(c.problem);
    CHECK(c.manifold);
    CHECK(c.closed);
    CHECK_FALSE(c.selfIntersects);
    CHECK(c.outward);
    CHECK(c.boundsVolume);
    CHECK(c.pieces == 1);
    CHECK(c.ok());

    Accounting acc = account(b);
    INFO("shell " << acc.shell << " + added " << acc.added << " - removed " << acc.removed << " = "
                  << acc.total() << " mm^3; the mesh holds " << c.volume);
    CHECK(c.volume == Approx(acc.total()).epsilon(0.01));
    CHECK(b.volume == Approx(c.volume).epsilon(1e-4));

    if (haveAdmesh()) {
      auto s = admeshStats(stl);
      CHECK(s["Edges fixed"] == 0);
      CHECK(s["Degenerate facets"] == 0);
      CHECK(s["Facets removed"] == 0);
      CHECK(s["Facets added"] == 0);
      CHECK(s["Facets reversed"] == 0);
      CHECK(s["Backwards edges"] == 0);
      CHECK(s["Number of parts"] == 1);
    } else {
      MW_SKIP_CHECK("admesh is not installed (setup.sh installs it: apt-get install admesh)");
    }
  }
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
        for (const auto& body : res.bodies)
          found += countRemoved(body, "opening for '" + c.id + "' port box " + std::to_string(b + 1));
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
