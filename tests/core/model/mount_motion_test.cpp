#include "core/model/mount_motion.h"

#include "../model_fixtures.h"
#include "core/base/rng.h"

#include <algorithm>
#include <cmath>

using namespace mw;
using namespace mw::test;

namespace {

// The support function of a piece along m.
double support(const Polytope& p, const Vec3& m) {
  double h = -kInf;
  for (const auto& v : p.vertices) h = std::max(h, m.dot(v));
  return h;
}

// The discrete choices of a build: equal signatures mean no switch between the two positions.
bool sameChoices(const ComponentMount& a, const std::vector<PieceMotion>& ma, const ComponentMount& b,
                 const std::vector<PieceMotion>& mb) {
  if (a.pieces.size() != b.pieces.size() || a.ok() != b.ok()) return false;
  for (size_t k = 0; k < a.pieces.size(); ++k) {
    const MountPiece &p = a.pieces[k], &q = b.pieces[k];
    if (p.fastener != q.fastener || p.direction != q.direction || p.wallFace != q.wallFace ||
        p.wallKeepout != q.wallKeepout || ma[k].attempt != mb[k].attempt ||
        ma[k].reachAxis != mb[k].reachAxis)
      return false;
  }
  return true;
}

} // namespace

TEST_CASE("a mount piece's motion is the derivative of its support function in the position",
          "[mount][gradient]") {
  // Boards, cradles, clips, slanted walls and keep-outs. Pieces are affine in the position between
  // switches, so a central difference with a 1e-3 mm step is exact up to rounding (~1e-10).
  const double h = 1e-3;
  int compared = 0, switched = 0, kinked = 0, slanted = 0;
  double worst = 0.0;
  for (const char* name :
       {"clumsy.json", "chirpy.json", "crusher.json", "keepout-l.device.json", "ushape-n8.json",
        "maker-owl.json", "maker-weather-station.json", "example-n8.device.json"}) {
    INFO(name);
    Device d = assetDevice(name);
    Aabb in;
    for (const auto& v : d.enclosure.inner().vertices) in.extend(v);
    Rng rng(5);
    std::vector<Vec3> dirs;
    for (int i = 0; i < 12; ++i) dirs.push_back(Vec3(rng.gauss(), rng.gauss(), rng.gauss()).normalized());
    for (int k = 0; k < 3; ++k) {
      dirs.push_back(Vec3::Unit(k));
      dirs.push_back(-Vec3::Unit(k));
    }
    for (int c = 0; c < int(d.components.size()); ++c) {
      if (!d.components[size_t(c)].mount) continue;
      const auto& rots = d.components[size_t(c)].rotationChoices();
      for (int trial = 0; trial < 8; ++trial) {
        Vec3 x;
        for (int a = 0; a < 3; ++a) x[a] = rng.uniform(in.lo[a], in.hi[a]);
        const int rot = rots[size_t(rng.below(int(rots.size())))];
        ComponentMount m0, mp, mm;
        std::vector<PieceMotion> v0, vp, vm;
        buildMountWithMotion(d, c, x, rot, {}, {}, m0, v0);
        // The plain build gives the same pieces.
        const ComponentMount plain = buildMount(d, c, x, rot);
        REQUIRE(plain.pieces.size() == m0.pieces.size());
        for (size_t k = 0; k < m0.pieces.size(); ++k)
          CHECK(plain.pieces[k].solid.vertices == m0.pieces[k].solid.vertices);
        for (int a = 0; a < 3; ++a) {
          Vec3 e = Vec3::Zero();
          e[a] = h;
          buildMountWithMotion(d, c, x + e, rot, {}, {}, mp, vp);
          buildMountWithMotion(d, c, x - e, rot, {}, {}, mm, vm);
          if (!sameChoices(m0, v0, mp, vp) || !sameChoices(m0, v0, mm, vm)) {
            ++switched;
            continue;
          }
          for (size_t k = 0; k < m0.pieces.size(); ++k) {
            if (v0[k].kink) {
              ++kinked;
              continue;
            }
            if (a == 0 &&
                v0[k].reachAxis >= 0) { // a wall end: still on a square wall, sliding on a slanted one
              const int r = v0[k].reachAxis;
              const Vec3& g = v0[k].dhi[r] != v0[k].axis[r] ? v0[k].dhi[r] : v0[k].dlo[r];
              if (g.norm() > 1e-9) ++slanted;
            }
            for (const Vec3& dir : dirs) {
              const double numeric =
                  (support(mp.pieces[k].solid, dir) - support(mm.pieces[k].solid, dir)) / (2 * h);
              const double analytic = v0[k].supportGradient(dir)[a];
              const double rel = std::abs(numeric - analytic) / std::max(1.0, std::abs(analytic));
              INFO("component " << c << " piece " << k << " axis " << a << ": analytic " << analytic
                                << ", numeric " << numeric);
              CHECK(rel <= 1e-6);
              worst = std::max(worst, rel);
              ++compared;
            }
          }
        }
      }
    }
  }
  WARN(compared << " support slopes compared, worst relative error " << worst << "; " << switched
                << " position steps excluded for a switch of the builder's choices within the step, "
                << kinked << " pieces at a tie; " << slanted
                << " pieces whose wall end slides on a slanted wall");
  CHECK(compared > 1000);
  CHECK(worst <= 1e-6);
}
