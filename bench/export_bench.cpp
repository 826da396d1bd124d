// Printable-export benchmark (issue 5): the time of buildPrintable (geometry + CGAL corefinement
// booleans) on the example design and on designs of crusher and chirpy, median over repeats.
// Baseline in the same run: one boolean per operand instead of one per group of disjoint operands
// (ExportOptions::batchDisjoint = false); the ratio is baseline / batched. The file writing
// (STL + 3MF) is timed once. Then, per body, the printability report (issue 14): the support area in
// the chosen print orientation without gussets (ExportOptions::gussets = false, the baseline) and with
// them, and the access rays cast from every port face (issue 11), with the time the gusset pass adds.
//
//   export_bench [repeats=5] [--design DEVICE=DESIGN.json ...] [--out DIR]
//
// crusher and chirpy have no stored design: unless --design names one, the optimizer designs them
// here (seed 1, one thread, at most 120 s); a device it cannot design is reported and skipped.
#include "core/check/checker.h"
#include "core/export/printable_export.h"
#include "core/io/device_io.h"
#include "core/optim/design_job.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <map>
#include <memory>
#include <string>
#include <vector>

using namespace mw;

namespace {

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}
double cpuSeconds() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

struct Timing {
  double wall = 0, cpu = 0;
  size_t ops = 0;
};

Timing timeExport(const Device& dev, const Design& des, const ExportOptions& opt, int repeats,
                  ExportResult* keep) {
  std::vector<double> wall, cpu;
  Timing t;
  for (int r = 0; r < repeats; ++r) {
    double w0 = wallSeconds(), c0 = cpuSeconds();
    auto res = buildPrintable(dev, des, opt);
    cpu.push_back(cpuSeconds() - c0);
    wall.push_back(wallSeconds() - w0);
    if (!res) {
      std::fprintf(stderr, "export failed: %s\n", res.message().c_str());
      std::exit(1);
    }
    t.ops = res->booleanOps;
    if (keep && r == 0) *keep = std::move(res).value();
  }
  t.wall = median(wall);
  t.cpu = median(cpu);
  return t;
}

// A design of the device by the optimizer, as `mountwise design DEVICE --seed 1` makes it.
bool designHere(const Device& dev, Design& out, double& seconds) {
  auto device = std::make_shared<const Device>(dev);
  DesignJobOptions job;
  job.optimizer.seed = 1;
  job.threads = 1;
  job.timeLimit = 120.0;
  double w0 = wallSeconds();
  DesignJob runner(device, initialState(*device), job);
  runner.start();
  runner.wait();
  seconds = wallSeconds() - w0;
  out = realizeDesign(*device, runner.result(), job.optimizer.cost.mount, job.optimizer.cost.path);
  return checkDesign(*device, out).valid();
}

} // namespace

int main(int argc, char** argv) {
  int repeats = 5;
  std::map<std::string, std::string> given;
  std::string outDir;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--design" && i + 1 < argc) {
      std::string kv = argv[++i];
      auto eq = kv.find('=');
      if (eq == std::string::npos) {
        std::fprintf(stderr, "--design needs DEVICE=DESIGN.json\n");
        return 2;
      }
      given[kv.substr(0, eq)] = kv.substr(eq + 1);
    } else if (a == "--out" && i + 1 < argc) {
      outDir = argv[++i];
    } else {
      repeats = std::max(1, std::atoi(a.c_str()));
    }
  }

  struct Case {
    std::string name, device, design; // design: "" = run the optimizer
  };
  const std::string assets = MW_ASSETS_DIR;
  const std::string data = assets + "/../tests/core/export/data"; // designs stored for the export tests
  std::vector<Case> cases = {
      {"example-n8", assets + "/devices/example-n8.device.json", assets + "/devices/example-n8.design.json"},
      {"crusher", assets + "/devices/crusher.json", ""},
      {"chirpy", assets + "/devices/chirpy.json", ""},
      {"example", assets + "/devices/example.device.json", assets + "/devices/example.design.json"},
      {"access-port", assets + "/devices/access-port.device.json",
       assets + "/devices/access-port.design.json"},
      {"keepout-l", assets + "/devices/keepout-l.device.json", assets + "/devices/keepout-l.design.json"},
      {"ushape-n8", assets + "/devices/ushape-n8.json", data + "/ushape-n8.design.json"},
      {"crusher-access", assets + "/devices/crusher-access.json", data + "/crusher-access.design.json"},
      {"chirpy-access", assets + "/devices/chirpy-access.json", data + "/chirpy-access.design.json"},
  };
  struct PrintRow {
    std::string device, body, orientation;
    double before = 0, after = 0;
    int gussets = 0;
    std::string remaining;
  };
  std::vector<PrintRow> printRows;
  std::vector<std::string> accessRows;
  std::printf("export_bench: median of %d repeats; wall and thread-CPU seconds of buildPrintable\n", repeats);
  std::printf("%-11s %-18s %5s %6s %8s %8s  %8s %8s %6s  %7s  %s\n", "device", "design", "ops", "tris",
              "wall s", "cpu s", "1-by-1 s", "cpu s", "ratio", "write s", "bodies (mm^3)");
  for (auto& c : cases) {
    auto dev = readDeviceFile(c.device);
    if (!dev) {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), dev.message().c_str());
      return 2;
    }
    if (given.count(c.name)) c.design = given[c.name];
    Design des;
    std::string origin;
    if (!c.design.empty()) {
      auto d = readDesignFile(c.design, *dev);
      if (!d) {
        std::fprintf(stderr, "%s: %s\n", c.name.c_str(), d.message().c_str());
        return 2;
      }
      des = std::move(d).value();
      origin = c.design.rfind(assets, 0) == 0 ? "stored" : "file";
    } else {
      double s = 0;
      if (!designHere(*dev, des, s)) {
        std::printf("%-11s no valid design from the optimizer in %.0f s; skipped\n", c.name.c_str(), s);
        continue;
      }
      char buf[64];
      std::snprintf(buf, sizeof buf, "optimizer %.1fs", s);
      origin = buf;
    }
    ExportOptions batched;
    batched.write3mf = true;
    ExportOptions single = batched;
    single.batchDisjoint = false;
    ExportResult res;
    Timing tb = timeExport(*dev, des, batched, repeats, &res);
    Timing ts = timeExport(*dev, des, single, std::max(1, repeats / 2), nullptr);
    ExportOptions plain = batched; // no gussets: one pass of booleans per body
    plain.gussets = false;
    Timing tp = timeExport(*dev, des, plain, repeats, nullptr);
    for (const auto& b : res.bodies) {
      PrintRow r{
          c.name,          b.name, b.print.chosen.label, b.print.supportBefore, b.print.chosen.area.support,
          b.print.gussets, ""};
      for (const auto& n : b.print.remaining) {
        char buf[160];
        std::snprintf(buf, sizeof buf, "%s%.1f under %s", r.remaining.empty() ? "" : "; ", n.area,
                      n.what.c_str());
        r.remaining += buf;
      }
      printRows.push_back(r);
    }
    {
      int rays = 0, blocked = 0;
      for (const auto& a : res.access) {
        rays += a.rays;
        blocked += a.blocked;
      }
      char buf[200];
      std::snprintf(buf, sizeof buf, "%-15s %5zu %7d %7d   %8.3f %8.3f %6.2fx", c.name.c_str(),
                    res.access.size(), rays, blocked, tp.cpu, tb.cpu, tb.cpu / std::max(tp.cpu, 1e-9));
      accessRows.push_back(buf);
    }
    size_t tris = 0;
    std::string bodies;
    for (const auto& b : res.bodies) {
      tris += b.mesh.triangles.size();
      char buf[64];
      std::snprintf(buf, sizeof buf, "%s%s %.0f", bodies.empty() ? "" : ", ", b.name.c_str(), b.volume);
      bodies += buf;
    }
    std::string dir = outDir.empty() ? std::string("/tmp/mw_export_bench/") + c.name : outDir + "/" + c.name;
    double w0 = wallSeconds();
    Status st = writePrintable(res, dir, batched);
    double write = wallSeconds() - w0;
    if (!st) {
      std::fprintf(stderr, "%s: %s\n", c.name.c_str(), st.message().c_str());
      return 1;
    }
    std::printf("%-11s %-18s %5zu %6zu %8.3f %8.3f  %8.3f %8.3f %5.1fx  %7.3f  %s\n", c.name.c_str(),
                origin.c_str(), tb.ops, tris, tb.wall, tb.cpu, ts.wall, ts.cpu,
                ts.cpu / std::max(tb.cpu, 1e-9), write, bodies.c_str());
    std::fflush(stdout);
  }
  std::printf(
      "\nprintability: support area (mm^2, faces steeper than 45 deg from vertical, off the bed) in the "
      "chosen orientation,\nwithout gussets (baseline) and with them\n");
  std::printf("%-15s %-10s %-28s %10s %10s %8s  %s\n", "device", "body", "orientation", "before", "after",
              "gussets", "still needing support");
  for (const auto& r : printRows)
    std::printf("%-15s %-10s %-28s %10.1f %10.1f %8d  %s\n", r.device.c_str(), r.body.c_str(),
                r.orientation.c_str(), r.before, r.after, r.gussets, r.remaining.c_str());
  std::printf("\naccess rays (from every port face outward, through the exported bodies) and the cost of the "
              "gusset pass\n%-15s %5s %7s %7s   %8s %8s %7s\n",
              "device", "ports", "rays", "blocked", "cpu s", "+gussets", "ratio");
  for (const auto& r : accessRows) std::printf("%s\n", r.c_str());
  return 0;
}
