#include "core/analysis/tool_access.h"

#include "core/base/format.h"
#include "core/geometry/signed_distance.h"
#include "core/model/placed_geometry.h"
#include "core/optim/cancel_token.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mw {

const char* toolAccessKindName(ToolAccessKind k) {
  switch (k) {
  case ToolAccessKind::Wall:
    return "wall";
  case ToolAccessKind::Mount:
    return "mount";
  case ToolAccessKind::Part:
    return "part";
  case ToolAccessKind::Screw:
    return "screw";
  case ToolAccessKind::Reach:
    return "reach";
  }
  return "?";
}

Polytope screwdriverSolid(const Vec3& head, const Vec3& dir, const ToolAccessOptions& opt) {
  const Vec3 d = dir.normalized();
  const Vec3 a = head - opt.standoff * d, b = a - opt.length * d;
  const int sides = std::max(3, opt.sides);
  const double r = opt.radius / std::cos(kPi / sides);        // circumscribed
  auto p = Polytope::fromPoints(prismPoints(b, a, r, sides)); // b to a runs along d: the ring basis is d's
  MW_ASSERT(p.isOk(), "screwdriver prism is degenerate");
  return std::move(p).value();
}

std::vector<ToolAccessIssue> checkToolAccess(const Device& device, const Design& design,
                                             const ToolAccessOptions& opt) {
  std::vector<ToolAccessIssue> out;
  if (!(opt.radius > 0) || !(opt.length > 0)) return out;
  const size_t n = device.components.size();
  const Enclosure& enc = device.enclosure;
  const double tol = opt.tolerance;
  std::vector<PlacedComponent> parts(n);
  std::vector<int> order;
  for (const auto& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= n || p.rotation < 0) continue;
    ComponentMount m =
        size_t(p.component) < design.mounts.size() ? design.mounts[size_t(p.component)] : ComponentMount();
    placeComponent(device, p.component, p.position, p.rotation, {p.position}, std::move(m),
                   parts[size_t(p.component)]);
    order.push_back(p.component);
  }
  auto id = [&](int c) { return device.components[size_t(c)].id; };
  auto overlap = [&](const Shape& a, const Aabb& ab, const Shape& b, const Aabb& bb) {
    if (ab.gap(bb) >= -tol || !overlapsBeyond(a, b, tol)) return 0.0;
    return -signedDistance(a, b);
  };

  for (size_t i = 0; i < order.size(); ++i) {
    const int c = order[i];
    const PlacedComponent& P = parts[size_t(c)];
    for (size_t k = 0; k < P.fasteners.size(); ++k) {
      if (opt.cancel && opt.cancel->cancelled()) return out;
      const PlacedFastener& f = P.fasteners[k];
      const Polytope tool = screwdriverSolid(f.head, f.dir, opt);
      const Shape ts = Shape::makePolytope(tool);
      const Aabb tb = tool.bounds;
      const std::string who = "tool access: the screwdriver of " + id(c) + " screw " + std::to_string(k + 1);
      auto add = [&](ToolAccessKind kind, int other, double amount, const std::string& what) {
        out.push_back({c, int(k), kind, other, amount, who + " " + what});
      };
      for (const auto& w : enc.walls()) {
        double o = overlap(ts, tb, Shape::makePolytope(w.solid), w.solid.bounds);
        if (o > 0) {
          add(ToolAccessKind::Wall, -1, o,
              "hits the wall of face " + std::to_string(w.face) + " by " + formatMm(o));
          break;
        }
      }
      for (int o : order)
        for (size_t q = 0; q < parts[size_t(o)].mount.pieces.size(); ++q) {
          const auto& piece = parts[size_t(o)].mount.pieces[q];
          double d = overlap(ts, tb, parts[size_t(o)].mountShape(q), piece.solid.bounds);
          if (d > 0) add(ToolAccessKind::Mount, o, d, "hits the mount of " + id(o) + " by " + formatMm(d));
        }
      // Components present: the earlier ones and the screw's own; screws already in.
      for (size_t j = 0; j <= i; ++j) {
        const int b = order[j];
        const PlacedComponent& B = parts[size_t(b)];
        double worst = 0;
        for (size_t q = 0; q < B.boxes.size(); ++q) {
          // A screw whose head starts inside a box of its own part goes through that box by design:
          // the box is an envelope (a board with its headers), and the real part is open above its
          // mounting hole. Only the part's other boxes can be in the tool's way.
          const Aabb& box = B.boxes[q];
          if (b == c && ((f.head - box.lo).array() >= -tol).all() &&
              ((box.hi - f.head).array() >= -tol).all())
            continue;
          worst = std::max(worst, overlap(ts, tb, B.boxShape(q), box));
        }
        if (worst > 0)
          add(ToolAccessKind::Part, b, worst,
              (b == c ? "hits its own part by " : "hits " + id(b) + " by ") + formatMm(worst));
        const size_t nf = b == c ? k : B.fasteners.size();
        for (size_t q = 0; q < nf; ++q) {
          const Shape& fs = B.fasteners[q].capsule;
          double d = overlap(ts, tb, fs, fs.bounds());
          if (d > 0)
            add(ToolAccessKind::Screw, b, d,
                "hits " + (b == c ? std::string("its screw ") : id(b) + " screw ") + std::to_string(q + 1) +
                    " by " + formatMm(d));
        }
      }
      if (opt.requireReachOutside) {
        const Vec3 end = f.head - (opt.standoff + opt.length) * f.dir.normalized();
        double ex = enc.hullPolytope().planeExcess(end);
        if (ex <= 0) {
          char buf[200];
          std::snprintf(buf, sizeof buf,
                        "(%.0f mm) does not reach out of the enclosure: its end is %.1f mm inside",
                        opt.length, -ex);
          add(ToolAccessKind::Reach, -1, -ex, buf);
        }
      }
    }
  }
  return out;
}

} // namespace mw
