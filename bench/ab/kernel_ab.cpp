// Old-against-new harness for the signed-distance kernels (docs/benchmarks.md, "Kernels, session 15").
// Not a CMake target: bench/ab/kernel_ab.sh compiles it against two source trees (e.g. `git archive`
// of the base commit and the work tree) and runs it; it uses kernel_bench's fixed-seed pair generator
// (tests/core/geometry/random_shapes.h, the same seeds per pair type).
//
//   kernel_ab time [pairs=1000] [passes=31] [type substring]  min / median ns per query, thread CPU
//                 (REP=r in the environment: pairs/r pairs, each repeated r times with its own copy of
//                 the polytope: the same memory footprint, a pattern the branch predictor can learn)
//   kernel_ab count PASSES "exact type name"   exactly PASSES full-delta passes over 1000 pairs (for
//                 cachegrind's instruction and simulated-mispredict counts; subtract PASSES = 0)
//   kernel_ab dump FILE [pairs=4000] [ref=0]   per pair: signedDistance both orders, signedDistanceBelow
//                 at caps -0.2, -1e-6, 0, 0.5, 2 both orders, the brute-force reference if ref, the type
//   kernel_ab split [passes=15] [type substring]   where the time goes (docs/benchmarks.md, session
//                 17): min ns per query of signedDistance over all 1000 pairs, the overlapping ones
//                 and the apart ones on their own, and gjkDistance and signedDistanceBelow(cap 0)
//                 over the apart ones (timing a subset alone also changes what the predictor sees)
#include "core/base/rng.h"
#include "core/geometry/signed_distance.h"
#include "tests/core/geometry/exact_reference.h"
#include "tests/core/geometry/random_shapes.h"
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <ctime>
#include <functional>
#include <string>
#include <vector>
using namespace mw;
using mw::test::Kind;
static volatile double gSink = 0;
static double cpuNs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * double(ts.tv_sec) + double(ts.tv_nsec);
}
struct PT {
  const char* name;
  Kind a, b;
};
static const PT types[] = {{"box-box", Kind::Box, Kind::Box},
                           {"swept-box vs box", Kind::SweptBox, Kind::Box},
                           {"capsule vs box", Kind::Capsule, Kind::Box},
                           {"mount-piece vs box", Kind::Polytope, Kind::Box},
                           {"tilted pillar vs box", Kind::OrientedBox, Kind::Box},
                           {"swept-box vs mount-piece", Kind::SweptBox, Kind::Polytope},
                           {"capsule vs mount-piece", Kind::Capsule, Kind::Polytope},
                           {"swept-box vs tilted pillar", Kind::SweptBox, Kind::OrientedBox},
                           {"capsule vs tilted pillar", Kind::Capsule, Kind::OrientedBox}};
int main(int argc, char** argv) {
  const std::string mode = argc > 1 ? argv[1] : "time";
  if (mode == "time") { // time N passes filter
    const int n = argc > 2 ? atoi(argv[2]) : 1000, passes = argc > 3 ? atoi(argv[3]) : 31;
    const std::string only = argc > 4 ? argv[4] : "mount";
    for (const PT& pt : types) {
      if (std::string(pt.name).find(only) == std::string::npos) continue;
      Rng rng(0x5eed, uint64_t(pt.a) * 4 + uint64_t(pt.b));
      test::ShapePool pool;
      std::vector<std::pair<Shape, Shape>> pairs;
      const int rep = getenv("REP") ? atoi(getenv("REP")) : 1;
      for (int i = 0; i < n / rep; ++i) pairs.push_back(test::randomPair(rng, pt.a, pt.b, pool));
      const size_t base = pairs.size();
      for (int r = 1; r < rep; ++r)
        for (size_t i = 0; i < base; ++i) {
          std::pair<Shape, Shape> q = pairs[i];
          if (q.second.kind == ShapeKind::Polytope) q.second = pool.polytope(*q.second.poly);
          pairs.push_back(q);
        }
      auto pass = [&] {
        double s = 0;
        for (auto& [a, b] : pairs) s += signedDistance(a, b);
        return s;
      };
      auto passB = [&] {
        double s = 0;
        for (auto& [a, b] : pairs) s += signedDistanceBelow(a, b, 0.0);
        return s;
      };
      for (const double w0 = cpuNs(); cpuNs() - w0 < 5e7;) gSink = gSink + pass();
      std::vector<double> t, tb;
      for (int r = 0; r < passes; ++r) {
        double t0 = cpuNs();
        gSink = gSink + pass();
        t.push_back((cpuNs() - t0) / n);
        t0 = cpuNs();
        gSink = gSink + passB();
        tb.push_back((cpuNs() - t0) / n);
      }
      std::sort(t.begin(), t.end());
      std::sort(tb.begin(), tb.end());
      printf("%-26s n=%d full min %6.1f med %6.1f | capped0 min %6.1f med %6.1f\n", pt.name, n, t[0],
             t[t.size() / 2], tb[0], tb[tb.size() / 2]);
    }
    return 0;
  }
  if (mode ==
      "count") { // count passes filter: exactly `passes` full-delta passes over 1000 pairs (for cachegrind)
    const int passes = atoi(argv[2]);
    const std::string only = argv[3];
    for (const PT& pt : types) {
      if (std::string(pt.name) != only) continue;
      Rng rng(0x5eed, uint64_t(pt.a) * 4 + uint64_t(pt.b));
      test::ShapePool pool;
      std::vector<std::pair<Shape, Shape>> pairs;
      for (int i = 0; i < 1000; ++i) pairs.push_back(test::randomPair(rng, pt.a, pt.b, pool));
      for (int r = 0; r < passes; ++r) {
        double s = 0;
        for (auto& [a, b] : pairs) s += signedDistance(a, b);
        gSink = gSink + s;
      }
    }
    return 0;
  }
  if (mode == "split") {
    const int passes = argc > 2 ? atoi(argv[2]) : 15;
    const std::string only = argc > 3 ? argv[3] : "vs mount";
    using Pairs = std::vector<std::pair<Shape, Shape>>;
    auto minNs = [passes](const Pairs& v, const std::function<double(const Shape&, const Shape&)>& f) {
      if (v.empty()) return 0.0;
      double best = kInf;
      for (int r = 0; r < passes; ++r) {
        const double t0 = cpuNs();
        double s = 0;
        for (const auto& [a, b] : v) s += f(a, b);
        gSink = gSink + s;
        best = std::min(best, (cpuNs() - t0) / double(v.size()));
      }
      return best;
    };
    for (const PT& pt : types) {
      if (std::string(pt.name).find(only) == std::string::npos) continue;
      Rng rng(0x5eed, uint64_t(pt.a) * 4 + uint64_t(pt.b));
      test::ShapePool pool;
      Pairs all, over, apart;
      for (int i = 0; i < 1000; ++i) all.push_back(test::randomPair(rng, pt.a, pt.b, pool));
      for (const auto& p : all) (signedDistance(p.first, p.second) < 0 ? over : apart).push_back(p);
      auto sd = [](const Shape& a, const Shape& b) { return signedDistance(a, b); };
      auto gjk = [](const Shape& a, const Shape& b) { return gjkDistance(a, b); };
      auto below0 = [](const Shape& a, const Shape& b) { return signedDistanceBelow(a, b, 0.0); };
      for (const auto& p : all) gSink = gSink + sd(p.first, p.second); // warm up
      printf(
          "%-26s all %4zu %6.1f | overlap %4zu %6.1f | apart %4zu %6.1f, gjkDistance %6.1f, capped0 %6.1f\n",
          pt.name, all.size(), minNs(all, sd), over.size(), minNs(over, sd), apart.size(), minNs(apart, sd),
          minNs(apart, gjk), minNs(apart, below0));
    }
    return 0;
  }
  if (mode == "dump") { // dump file N withref
    FILE* f = fopen(argv[2], "wb");
    const int n = argc > 3 ? atoi(argv[3]) : 4000;
    const bool withRef = argc > 4 && atoi(argv[4]);
    const double caps[] = {-0.2, -1e-6, 0, 0.5, 2};
    for (const PT& pt : types) {
      Rng rng(0x5eed, uint64_t(pt.a) * 4 + uint64_t(pt.b));
      test::ShapePool pool;
      for (int i = 0; i < n; ++i) {
        auto [a, b] = test::randomPair(rng, pt.a, pt.b, pool);
        double rec[14];
        rec[0] = signedDistance(a, b);
        rec[1] = signedDistance(b, a);
        for (int c = 0; c < 5; ++c)
          rec[2 + c] = signedDistanceBelow(a, b, caps[c]), rec[7 + c] = signedDistanceBelow(b, a, caps[c]);
        rec[12] = withRef ? ref::signedDistance(a, b) : 0;
        rec[13] = double(int(&pt - types));
        fwrite(rec, sizeof rec, 1, f);
      }
    }
    fclose(f);
    return 0;
  }
  return 2;
}
