// Benchmarks of the assembly analyses (docs/planning.md): `plan` on 8, 16 and 24 parts (the
// design's own order, and scrambled orders and paths), the immobilization test, the 2-degree
// insertion-direction map and the tool-access check.
//
//   plan_bench [--designs DIR] [--reps N] [--design-time S] [--example]
//
// Layouts: DIR/random-nN-f20.design.json when given (made by `mountwise design`); otherwise the
// optimizer is run in process on ../shared/devices/random-nN-f20.json (seed 1, one thread), as
// `mountwise design` does; without ../shared (or with --example), copies of the example design
// side by side.
// Prints medians (ms) and the ratio to the 8-part case measured in the same run.
#include "core/analysis/immobilization.h"
#include "core/analysis/insertion_map.h"
#include "core/analysis/tool_access.h"
#include "core/base/lp_solver.h"
#include "core/check/checker.h"
#include "core/io/device_io.h"
#include "core/optim/design_job.h"
#include "core/plan/planner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <sys/stat.h>
#include <vector>

using namespace mw;

namespace {

bool exists(const std::string& p) {
  struct stat st {};
  return ::stat(p.c_str(), &st) == 0;
}

double medianMs(int reps, const std::function<void()>& f) {
  std::vector<double> t;
  for (int i = 0; i < reps; ++i) {
    auto t0 = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

Design scramble(const Design& g, unsigned seed) {
  Design s = g;
  std::mt19937 rng(seed);
  std::shuffle(s.placements.begin(), s.placements.end(), rng);
  std::uniform_real_distribution<double> u(-300, 300);
  for (auto& p : s.placements) p.path = {p.position + Vec3(u(rng), u(rng), u(rng)), p.position};
  return s;
}

// k copies of the example side by side along x (walls between them dropped; mounts that used
// them then float, which the planner does not mind).
bool tiledExample(int k, Device& dev, Design& des) {
  auto d = readDeviceFile(std::string(MW_ASSETS_DIR) + "/devices/example-n8.device.json");
  if (!d) return false;
  auto g = readDesignFile(std::string(MW_ASSETS_DIR) + "/devices/example-n8.design.json", *d);
  if (!g) return false;
  const Aabb b = d->enclosure.bounds();
  const double w = b.size().x();
  std::vector<Vec3> hull;
  for (const auto& v : d->enclosure.hullPoints())
    hull.push_back(v.x() > b.center().x() ? Vec3(v.x() + (k - 1) * w, v.y(), v.z()) : v);
  auto enc = Enclosure::build(hull, d->enclosure.wallThickness(), d->enclosure.lidNormals());
  if (!enc) return false;
  dev = Device();
  dev.name = "example-x" + std::to_string(k);
  dev.margin = d->margin;
  dev.enclosure = std::move(enc).value();
  des = Design();
  des.device = dev.name;
  for (int t = 0; t < k; ++t) {
    const Vec3 shift(t * w, 0, 0);
    for (size_t c = 0; c < d->components.size(); ++c) {
      Component comp = d->components[c];
      comp.id += "_" + std::to_string(t);
      dev.components.push_back(comp);
      ComponentMount m = g->mounts[c];
      for (auto& piece : m.pieces) {
        std::vector<Vec3> pts = piece.solid.vertices;
        for (auto& v : pts) v += shift;
        piece.solid = Polytope::fromPoints(pts).value();
      }
      des.mounts.push_back(m);
    }
    for (const auto& p : g->placements) {
      Placement q = p;
      q.component = p.component + t * int(d->components.size());
      q.position += shift;
      for (auto& x : q.path) x += shift;
      des.placements.push_back(q);
    }
  }
  return true;
}

bool optimizedLayout(const std::string& devPath, double seconds, Device& dev, Design& des, std::string& how) {
  auto d = readDeviceFile(devPath);
  if (!d) return false;
  auto device = std::make_shared<const Device>(std::move(d).value());
  DesignJobOptions job;
  job.timeLimit = seconds;
  job.threads = 1;
  job.optimizer.seed = 1;
  DesignJob runner(device, initialState(*device), job);
  runner.start();
  runner.wait();
  des = realizeDesign(*device, runner.result(), job.optimizer.cost.mount, job.optimizer.cost.path);
  dev = *device;
  auto snap = runner.snapshot();
  char buf[120];
  std::snprintf(buf, sizeof buf, "optimizer seed 1, %.1f s", snap->elapsed);
  how = buf;
  return true;
}

// n boxes packed wall to wall in a 100 x 80 x 50 box with a top lid, without screws: each is held by
// its contacts only, so the immobilization test needs all 12 LPs per part (its worst case).
Device packed(int nx, int ny, int nz) {
  Device d;
  d.name = "packed";
  std::vector<Vec3> hull;
  for (int i = 0; i < 8; ++i) hull.push_back(Vec3(i & 1 ? 100 : 0, i & 2 ? 80 : 0, i & 4 ? 50 : 0));
  d.enclosure = Enclosure::build(hull, 2.0, {Vec3(0, 0, 1)}).value();
  const Vec3 lo(2, 2, 2), size(96.0 / nx, 76.0 / ny, 46.0 / nz);
  for (int i = 0; i < nx; ++i)
    for (int j = 0; j < ny; ++j)
      for (int k = 0; k < nz; ++k) {
        Component c;
        c.id = "box" + std::to_string(d.components.size());
        Vec3 a = lo + Vec3(i * size.x(), j * size.y(), k * size.z());
        ComponentBox box;
        box.box = Aabb(a, a + size);
        c.boxes.push_back(box);
        c.rotations = RotationSet::None;
        d.components.push_back(c);
      }
  return d;
}

} // namespace

int main(int argc, char** argv) {
  std::string designs;
  int reps = 5;
  double designTime = 120;
  bool example = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--example") {
      example = true;
      continue;
    }
    if (i + 1 >= argc) break;
    if (a == "--designs")
      designs = argv[++i];
    else if (a == "--reps")
      reps = std::max(1, std::atoi(argv[++i]));
    else if (a == "--design-time")
      designTime = std::atof(argv[++i]);
  }
  std::printf("LP backend: %s\n", lpBackendName());
  std::printf("%-5s %-22s %6s | %9s %9s %8s | %9s %9s %5s %5s %5s | %9s | %9s\n", "parts", "layout", "valid",
              "plan ms", "scr. ms", "sweeps", "immob ms", "loose ms", "vars", "rows", "LPs", "map2 ms",
              "tool ms");
  double base[4] = {0, 0, 0, 0};
  struct Row {
    int n;
    double plan, scr, immob, map;
  };
  std::vector<Row> rows;
  for (int n : {8, 16, 24}) {
    Device dev;
    Design des;
    std::string how;
    const std::string name = "random-n" + std::to_string(n) + "-f20";
    const std::string devPath = std::string(MW_SHARED_DIR) + "/devices/" + name + ".json";
    bool ok = false;
    if (!example && !designs.empty() && exists(devPath) && exists(designs + "/" + name + ".design.json")) {
      auto d = readDeviceFile(devPath);
      auto g = d ? readDesignFile(designs + "/" + name + ".design.json", *d) : Result<Design>(d.status());
      if (d && g) {
        dev = *d;
        des = *g;
        how = "mountwise design";
        ok = true;
      }
    }
    if (!ok && !example && exists(devPath)) ok = optimizedLayout(devPath, designTime, dev, des, how);
    if (!ok) {
      ok = tiledExample(n / 8, dev, des);
      how = "example x" + std::to_string(n / 8);
    }
    if (!ok) {
      std::printf("%-5d no layout\n", n);
      continue;
    }
    const bool valid = checkDesign(dev, des).valid();
    PlanResult last;
    double plan = medianMs(reps, [&] { last = std::move(planAssembly(dev, des).value()); });
    int sweeps = last.sweeps + last.arrangementSweeps + last.fineSweeps;
    bool allFound = last.found;
    unsigned seed = 1;
    double scr = medianMs(reps, [&] {
      PlanResult r = std::move(planAssembly(dev, scramble(des, seed++)).value());
      allFound &= r.found && r.check.valid() == valid;
    });
    ImmobilizationReport im, loose;
    double immob = medianMs(reps, [&] { im = analyzeImmobilization(dev, des); });
    ImmobilizationOptions unscrewed;
    unscrewed.fastenersBind = false; // every part then needs its LPs: the test's worst case
    double immobLoose = medianMs(reps, [&] { loose = analyzeImmobilization(dev, des, unscrewed); });
    InsertionWorld world(dev, des);
    const int lastPart = des.placements.back().component;
    const std::vector<int> before = partsBefore(des, lastPart);
    double map = medianMs(reps, [&] { (void)insertionDirectionMap(world, lastPart, before, 2.0); });
    size_t toolIssues = 0;
    double tool = medianMs(reps, [&] { toolIssues = checkToolAccess(dev, des, {}).size(); });
    std::printf("%-5d %-22s %6s | %9.2f %9.2f %8d | %9.2f %9.2f %5d %5d %5d | %9.2f | %9.2f\n", n,
                how.c_str(), valid ? "yes" : "no", plan, scr, sweeps, immob, immobLoose, loose.variables,
                loose.constraints, loose.lpSolves, map, tool);
    std::printf("      plans found: %s; movable parts: %zu of %zu screwed, %zu unscrewed; tool-access "
                "warnings: %zu\n",
                allFound ? "all" : "NOT ALL", im.movableParts().size(), im.parts.size(),
                loose.movableParts().size(), toolIssues);
    rows.push_back({n, plan, scr, immobLoose, map});
  }
  std::printf("packed boxes without screws (held by contacts only):\n");
  for (auto dims : {std::array<int, 3>{2, 2, 2}, std::array<int, 3>{4, 2, 2}, std::array<int, 3>{3, 4, 2}}) {
    Device d = packed(dims[0], dims[1], dims[2]);
    DesignState st = initialState(d);
    for (auto& c : st.components) c.position = Vec3::Zero();
    Design g = realizeDesign(d, st);
    ImmobilizationReport r;
    double ms = medianMs(reps, [&] { r = analyzeImmobilization(d, g); });
    std::printf("  %2zu parts: %8.2f ms  %zu contacts, %d vars, %d rows, %d LPs, immobilized: %s\n",
                d.components.size(), ms, r.contacts.size(), r.variables, r.constraints, r.lpSolves,
                r.immobilized() ? "yes" : "NO");
  }
  if (!rows.empty()) {
    base[0] = rows[0].plan;
    base[1] = rows[0].scr;
    base[2] = rows[0].immob;
    base[3] = rows[0].map;
    std::printf("ratios to 8 parts (plan, scrambled plan, unscrewed immobilization, map):\n");
    for (const auto& r : rows)
      std::printf("  %2d: %5.2f %5.2f %5.2f %5.2f\n", r.n, r.plan / base[0], r.scr / base[1],
                  r.immob / base[2], r.map / base[3]);
  }
  return 0;
}
