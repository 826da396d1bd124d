#include "core/analysis/tool_access.h"

#include "core/base/format.h"
#include "core/check/blocking_rule.h"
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

double screwdriverRadius(double screwRadius) {
  if (screwRadius <= 1.0 + 1e-9) return 1.5;  // M1.6-M2: PH0
  if (screwRadius <= 1.5 + 1e-9) return 2.25; // M2.5-M3: PH1 (ISO 8764-1 blade 4.5 mm)
  if (screwRadius <= 2.5 + 1e-9) return 3.0;  // M3.5-M5: PH2
  return 4.0;                                 // M6 and up: PH3
}

double toolRadius(const ToolAccessOptions& opt, double screwRadius) {
  return opt.radius > 0 ? opt.radius : screwdriverRadius(screwRadius);
}

Polytope screwdriverSolid(const Vec3& head, const Vec3& dir, double radius, const ToolAccessOptions& opt) {
  MW_ASSERT(radius > 0, "screwdriver radius must be positive");
  const Vec3 d = dir.normalized();
  const Vec3 a = head - opt.standoff * d, b = a - opt.length * d;
  const int sides = std::max(3, opt.sides);
  const double r = radius / std::cos(kPi / sides);            // circumscribed
  auto p = Polytope::fromPoints(prismPoints(b, a, r, sides)); // b to a runs along d: the ring basis is d's
  MW_ASSERT(p.isOk(), "screwdriver prism is degenerate");
  return std::move(p).value();
}

std::vector<ToolAccessIssue> checkToolAccess(const Device& device, const Design& design,
                                             const ToolAccessOptions& opt) {
  std::vector<ToolAccessIssue> out;
  if (!(opt.radius >= 0) || !(opt.length > 0)) return out;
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
  const ObstacleSet world(device, parts); // the blocking rule's obstacles (walls include keep-out walls)

  for (size_t i = 0; i < order.size(); ++i) {
    const int c = order[i];
    const PlacedComponent& P = parts[size_t(c)];
    for (size_t k = 0; k < P.fasteners.size(); ++k) {
      if (opt.cancel && opt.cancel->cancelled()) return out;
      const PlacedFastener& f = P.fasteners[k];
      const Polytope tool = screwdriverSolid(f.head, f.dir, toolRadius(opt, f.radius), opt);
      const Shape ts = Shape::makePolytope(tool);
      const Aabb tb = tool.bounds;
      const Mover m = Mover::tool(c, int(k));
      const std::string who = "tool access: the screwdriver of " + id(c) + " screw " + std::to_string(k + 1);
      auto add = [&](ToolAccessKind kind, int other, double amount, const std::string& what) {
        out.push_back({c, int(k), kind, other, amount, who + " " + what});
      };
      bool wallSeen = false;
      world.fixedBlockers(m, ts, tb, tol, [&](const Obstacle& o) {
        const double d = -signedDistance(ts, o.shape);
        if (o.kind == Obstacle::Kind::Wall) {
          if (!wallSeen)
            add(ToolAccessKind::Wall, -1, d, "hits " + wallName(enc, o.index) + " by " + formatMm(d));
          wallSeen = true;
        } else {
          add(ToolAccessKind::Mount, o.owner, d, "hits the mount of " + id(o.owner) + " by " + formatMm(d));
        }
        return true;
      });
      // Components present: the earlier ones and the screw's own; screws already in.
      for (size_t j = 0; j <= i; ++j) {
        const int b = order[j];
        double worst = 0;
        std::vector<std::pair<int, double>> screws;
        world.partBlockers(m, ts, tb, tol, b, [&](const Obstacle& o) {
          if (o.kind == Obstacle::Kind::Box) {
            // A screw whose head starts inside a box of its own part goes through that box by design:
            // the box is an envelope (a board with its headers), and the real part is open above its
            // mounting hole. Only the part's other boxes can be in the tool's way.
            const Aabb& box = o.bounds;
            if (b == c && ((f.head - box.lo).array() >= -tol).all() &&
                ((box.hi - f.head).array() >= -tol).all())
              return true;
            worst = std::max(worst, -signedDistance(ts, o.shape));
          } else {
            screws.push_back({o.index, -signedDistance(ts, o.shape)});
          }
          return true;
        });
        if (worst > 0)
          add(ToolAccessKind::Part, b, worst,
              (b == c ? "hits its own part by " : "hits " + id(b) + " by ") + formatMm(worst));
        for (const auto& [q, d] : screws)
          add(ToolAccessKind::Screw, b, d,
              "hits " + (b == c ? std::string("its screw ") : id(b) + " screw ") + std::to_string(q + 1) +
                  " by " + formatMm(d));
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
