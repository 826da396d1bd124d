// Narrow-phase kernel benchmark: signed distance delta (core/geometry/signed_distance.h) against the
// libccd GJK+EPA baseline (core/geometry/ccd_reference.h), on the same fixed-seed random pairs that
// overlap or nearly touch. Per pair type: median ns/query over the repeats, the libccd/fast ratio,
// and the error of both against the brute-force exact reference (tests/core/geometry).
//
//   kernel_bench [pairs-per-type=4000] [repeats=7] [pair-type-substring]
//
// Timing runs over the first 1000 pairs of each type, accuracy over all of them. A design's shapes
// stay in L2 while the optimizer or checker queries them over and over; 1000 mount pieces (~4 KB of
// tables each) do not, so the polytope rows include L3 traffic (docs/benchmarks.md, session 14).
#include "core/base/rng.h"
#include "core/geometry/ccd_reference.h"
#include "core/geometry/signed_distance.h"
#include "tests/core/geometry/exact_reference.h"
#include "tests/core/geometry/random_shapes.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <string>
#include <vector>

using namespace mw;
using mw::test::Kind;

namespace {

volatile double gSink = 0; // keeps the timed loops from being optimised away

// Thread CPU time: the machine is shared, and wall time would count the time we are descheduled.
double cpuNs() {
  timespec ts;
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return 1e9 * double(ts.tv_sec) + double(ts.tv_nsec);
}

// Per method, the median over `repeats` of the mean time per query of one pass over the pairs,
// after untimed passes (>= 50 ms): the first tens of ms of a run are measurably slower here.
std::vector<double> medianNs(int repeats, size_t n, const std::vector<std::function<double()>>& passes) {
  std::vector<double> med;
  for (const auto& pass : passes) {
    for (const double w0 = cpuNs(); cpuNs() - w0 < 5e7;) gSink = gSink + pass();
    std::vector<double> t;
    for (int r = 0; r < repeats; ++r) {
      const double t0 = cpuNs();
      gSink = gSink + pass();
      t.push_back((cpuNs() - t0) / double(n));
    }
    std::sort(t.begin(), t.end());
    med.push_back(t[t.size() / 2]);
  }
  return med;
}

struct Accuracy {
  double maxErr = 0, sumErr = 0;
  int n = 0;
  int wrongSide = 0; // the overlap verdict disagrees with the sign of the exact value
  int over6 = 0;     // errors above 1e-6 relative
  void add(double e, double scale = 1.0) {
    maxErr = std::max(maxErr, e);
    over6 += e > 1e-6 * std::max(scale, 1.0);
    sumErr += e;
    ++n;
  }
  double mean() const { return n ? sumErr / n : 0.0; }
};

struct PairType {
  const char* name;
  Kind a, b;
};

} // namespace

int main(int argc, char** argv) {
  const int nPairs = argc > 1 ? std::max(1, std::atoi(argv[1])) : 4000;
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 7;
  const std::string only = argc > 3 ? argv[3] : "";
  const PairType types[] = {
      {"box-box", Kind::Box, Kind::Box},
      {"swept-box vs box", Kind::SweptBox, Kind::Box},
      {"capsule vs box", Kind::Capsule, Kind::Box},
      {"mount-piece vs box", Kind::Polytope, Kind::Box},      // 8-16 vertex hull
      {"tilted pillar vs box", Kind::OrientedBox, Kind::Box}, // mount_builder's non-axis piece
      // Sweeps and screws vs mount-piece-like hulls (issue 13's goal names these two).
      {"swept-box vs mount-piece", Kind::SweptBox, Kind::Polytope},
      {"capsule vs mount-piece", Kind::Capsule, Kind::Polytope},
      // The same partners against the mount pieces the builder makes for screws that are not
      // axis-aligned (oriented boxes; the others are axis-aligned boxes: the rows above): the
      // oriented-box kernels of signed_distance.cpp (docs/benchmarks.md, session 16).
      {"swept-box vs tilted pillar", Kind::SweptBox, Kind::OrientedBox},
      {"capsule vs tilted pillar", Kind::Capsule, Kind::OrientedBox},
  };
  CcdOptions loose; // libccd's own defaults (CCD_INIT)
  loose.epaTolerance = 1e-4;
  loose.mprTolerance = 1e-4;
  loose.distTolerance = 1e-6;
  const CcdOptions tight; // the reference settings of ccd_reference.h

  std::printf(
      "kernel_bench: %d pairs per type (fixed seed); timing: first %d of them, median of %d repeats,\n"
      "thread CPU time\n\n",
      nPairs, std::min(nPairs, 1000), repeats);
  struct Row {
    const char* name;
    double overlapPct, fastNs, belowNs, ccdNs, ccdDefNs;
    Accuracy fast, ccd, ccdDef;
  };
  std::vector<Row> rows;
  for (const PairType& pt : types) {
    if (std::string(pt.name).find(only) == std::string::npos) continue;
    Rng rng(0x5eed, uint64_t(pt.a) * 4 + uint64_t(pt.b));
    test::ShapePool pool;
    std::vector<std::pair<Shape, Shape>> pairs;
    std::vector<double> exact;
    pairs.reserve(size_t(nPairs));
    for (int i = 0; i < nPairs; ++i) {
      pairs.push_back(test::randomPair(rng, pt.a, pt.b, pool));
      exact.push_back(ref::signedDistance(pairs.back().first, pairs.back().second));
    }
    const size_t n = pairs.size();
    Row row{pt.name, 0, 0, 0, 0, 0, {}, {}, {}};

    const std::vector<std::pair<Shape, Shape>> hot(pairs.begin(), pairs.begin() + std::min<size_t>(n, 1000));
    row.overlapPct = 100.0 *
                     double(std::count_if(exact.begin(), exact.begin() + long(hot.size()),
                                          [](double e) { return e < 0; })) /
                     double(hot.size());
    auto ccdPass = [&hot](const CcdOptions& opt) {
      return [&hot, &opt] {
        double s = 0;
        for (const auto& [a, b] : hot) s += ccdPenetration(a, b, opt).depth;
        return s;
      };
    };
    const std::vector<double> ns = medianNs(
        repeats, hot.size(),
        {[&] {
           double s = 0;
           for (const auto& [a, b] : hot) s += signedDistance(a, b);
           return s;
         },
         [&] { // the same information libccd gives: the depth when overlapping, only "apart" otherwise
           double s = 0;
           for (const auto& [a, b] : hot) s += signedDistanceBelow(a, b, 0.0);
           return s;
         },
         ccdPass(tight), ccdPass(loose)});
    row.fastNs = ns[0], row.belowNs = ns[1], row.ccdNs = ns[2], row.ccdDefNs = ns[3];

    for (size_t i = 0; i < n; ++i) {
      const auto& [a, b] = pairs[i];
      row.fast.add(std::abs(signedDistance(a, b) - exact[i]));
      if (std::abs(exact[i]) > 1e-6 && (signedDistanceBelow(a, b, 0.0) < 0) != (exact[i] < 0))
        ++row.fast.wrongSide;
      for (auto [acc, opt] :
           {std::pair<Accuracy*, const CcdOptions*>{&row.ccd, &tight}, {&row.ccdDef, &loose}}) {
        const CcdResult r = ccdPenetration(a, b, *opt);
        if (std::abs(exact[i]) > 1e-6 && r.intersect != (exact[i] < 0)) ++acc->wrongSide;
        if (exact[i] < 0 && r.intersect) acc->add(std::abs(r.depth + exact[i]), -exact[i]);
      }
    }
    rows.push_back(row);
  }

  std::printf("Speed (ns/query; ratio = libccd / fast, goal >= 10)\n");
  std::printf("%-27s %5s | %8s %8s | %8s %8s | %7s %7s %7s\n", "pair type", "ovl%", "fast", "fast<0", "ccd",
              "ccd-def", "ccd/f", "ccd/f<0", "def/f");
  for (const Row& r : rows)
    std::printf("%-27s %5.1f | %8.1f %8.1f | %8.1f %8.1f | %7.1f %7.1f %7.1f\n", r.name, r.overlapPct,
                r.fastNs, r.belowNs, r.ccdNs, r.ccdDefNs, r.ccdNs / r.fastNs, r.ccdNs / r.belowNs,
                r.ccdDefNs / r.fastNs);
  std::printf(
      "\nAccuracy vs the exact reference (mm; wrong = overlap/apart verdict differs, |exact| > 1e-6)\n");
  std::printf("%-27s | %9s %9s %5s | %9s %9s %5s %6s | %9s %9s %5s %6s\n", "pair type", "fast max",
              "fast mean", "wrong", "ccd max", "ccd mean", "wrong", ">1e-6", "def max", "def mean", "wrong",
              ">1e-6");
  for (const Row& r : rows)
    std::printf("%-27s | %9.2e %9.2e %5d | %9.2e %9.2e %5d %6d | %9.2e %9.2e %5d %6d\n", r.name,
                r.fast.maxErr, r.fast.mean(), r.fast.wrongSide, r.ccd.maxErr, r.ccd.mean(), r.ccd.wrongSide,
                r.ccd.over6, r.ccdDef.maxErr, r.ccdDef.mean(), r.ccdDef.wrongSide, r.ccdDef.over6);
  std::printf(
      "\nfast = signedDistance (distance too); fast<0 = signedDistanceBelow(cap 0), libccd's information.\n"
      "ccd = libccd GJK+EPA at the reference tolerances (epa 1e-9); ccd-def / def = libccd's defaults\n"
      "(epa 1e-4). libccd errors are over the overlapping pairs it reports as such (depth only);\n"
      ">1e-6 counts those off by more than 1e-6 relative. The fast path's are over all pairs.\n");
  return 0;
}
