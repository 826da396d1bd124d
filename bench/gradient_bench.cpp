// The gradient of J (issue 13): CPU time of the analytic gradient (core/cost/cost_gradient.h)
// against the central differences it replaced (2 evaluations of a component's terms per
// variable), on the variables the optimizer differentiates: those of the parts in conflict.
//
//   gradient_bench [--states N] [DEVICE.json ...]
//
// States: N random layouts per device (uniform positions in the inner box, approach within 0.3 rad
// of straight down), and the same layouts pulled halfway to the device's design when one is given
// as DEVICE with .design.json beside it. Prints the median CPU microseconds per gradient: numeric;
// session 12's analytic gradient (own-mount terms and exit distance by central differences,
// GradientOptions::ownMountDifferences / exitDifferences); and today's fully analytic one; the
// ratios numeric / analytic and session 12 / analytic measured in the same run, the mount builds
// the analytic gradient spends (per state), and the largest difference between the gradients.
#include "core/cost/cost_gradient.h"
#include "core/io/device_io.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <random>
#include <string>
#include <vector>

using namespace mw;

namespace {

double cpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec);
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0.0 : v[v.size() / 2];
}

DesignState randomState(const Device& d, std::mt19937& rng) {
  DesignState s = initialState(d);
  Aabb in;
  for (const auto& v : d.enclosure.inner().vertices) in.extend(v);
  std::uniform_real_distribution<double> u01(0.0, 1.0);
  for (size_t c = 0; c < d.components.size(); ++c) {
    auto& cs = s.components[c];
    for (int a = 0; a < 3; ++a) cs.position[a] = in.lo[a] + u01(rng) * (in.hi[a] - in.lo[a]);
    const auto& rots = d.components[c].rotationChoices();
    cs.rotation = rots[size_t(rng() % rots.size())];
    cs.alpha = -kPi / 2 + 0.6 * (u01(rng) - 0.5);
    cs.beta = kPi * (2 * u01(rng) - 1);
    applyLocks(d, int(c), cs);
  }
  return s;
}

} // namespace

int main(int argc, char** argv) {
  int states = 20;
  std::vector<std::string> devices;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--states") && i + 1 < argc)
      states = std::max(1, std::atoi(argv[++i]));
    else
      devices.push_back(argv[i]);
  }
  if (devices.empty())
    for (const char* n :
         {"crusher.json", "example-n8.device.json", "random-n16-f35.json", "crusher-access.json"})
      devices.push_back(std::string(MW_ASSETS_DIR) + "/devices/" + n);
  std::printf("%-24s %6s %6s %11s %11s %11s %8s %8s %8s %11s\n", "device", "states", "vars", "numeric us",
              "s12 us", "analytic us", "num/an", "s12/an", "builds", "max |diff|");
  for (const auto& path : devices) {
    auto dev = readDeviceFile(path);
    if (!dev) {
      std::fprintf(stderr, "%s: %s\n", path.c_str(), dev.message().c_str());
      return 2;
    }
    const Device& d = *dev;
    CostModel model(d);
    std::mt19937 rng(7);
    std::vector<double> tn, to, ta, ratios, ratiosOld;
    double maxDiff = 0.0, builds = 0.0, varsTotal = 0.0;
    GradientOptions old;
    old.ownMountDifferences = true;
    old.exitDifferences = true;
    for (int k = 0; k < states; ++k) {
      DesignState s = randomState(d, rng);
      CostCache cache;
      cache.reset(model, s, std::vector<uint8_t>(d.components.size(), 1));
      std::vector<StateVar> vars;
      for (int c = 0; c < int(d.components.size()); ++c) {
        if (!(cache.componentPenetration(c) > 1e-9)) continue;
        for (int w = 0; w < 5; ++w)
          if (w >= 3 || !d.components[size_t(c)].lock.locksPosition(w)) vars.push_back({c, w});
      }
      if (vars.empty()) continue;
      varsTotal += double(vars.size());
      // Repeat each a few times so that one measurement is well above the clock's resolution.
      const int reps = 3;
      double t0 = cpuSeconds();
      Eigen::VectorXd gn;
      for (int r = 0; r < reps; ++r) gn = numericCostGradient(cache, s, vars);
      double t1 = cpuSeconds();
      Eigen::VectorXd go;
      for (int r = 0; r < reps; ++r) go = costGradient(cache, s, vars, old);
      double t2 = cpuSeconds();
      Eigen::VectorXd ga;
      GradientReport report;
      for (int r = 0; r < reps; ++r) ga = costGradient(cache, s, vars, {}, &report);
      double t3 = cpuSeconds();
      tn.push_back(1e6 * (t1 - t0) / reps);
      to.push_back(1e6 * (t2 - t1) / reps);
      ta.push_back(1e6 * (t3 - t2) / reps);
      ratios.push_back((t1 - t0) / std::max(1e-12, t3 - t2));
      ratiosOld.push_back((t2 - t1) / std::max(1e-12, t3 - t2));
      builds += double(report.mountBuilds);
      maxDiff = std::max({maxDiff, (ga - gn).cwiseAbs().maxCoeff(), (ga - go).cwiseAbs().maxCoeff()});
    }
    const size_t m = tn.size();
    std::string name = path.substr(path.find_last_of('/') + 1);
    std::printf("%-24s %6zu %6.1f %11.0f %11.0f %11.0f %8.2f %8.2f %8.1f %11.3g\n", name.c_str(), m,
                m ? varsTotal / double(m) : 0.0, median(tn), median(to), median(ta), median(ratios),
                median(ratiosOld), m ? builds / double(m) : 0.0, maxDiff);
  }
  std::printf("(CPU time of this process; num/an, s12/an = medians over states of numeric / analytic and "
              "session-12 analytic / analytic; builds = mount builds per state for the pieces' motion; "
              "max |diff| includes states at kinks, where the gradients may differ)\n");
  return 0;
}
