// Printable-export benchmark (issue 5): the time of buildPrintable (geometry + CGAL corefinement
// booleans) on the example design and on designs of crusher and chirpy, median over repeats.
// Baseline in the same run: one boolean per operand instead of one per group of disjoint operands
// (ExportOptions::batchDisjoint = false); the ratio is baseline / batched. The file writing
// (STL + 3MF) is timed once.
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
  std::vector<Case> cases = {
      {"example-n8", assets + "/devices/example-n8.device.json", assets + "/devices/example-n8.design.json"},
      {"crusher", assets + "/devices/crusher.json", ""},
      {"chirpy", assets + "/devices/chirpy.json", ""},
  };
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
      origin = c.design == assets + "/devices/example-n8.design.json" ? "stored" : "file";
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
  return 0;
}
