#include "core/optim/maker_moves.h"

#include "core/model/panel_seat.h"
#include "core/model/placed_geometry.h"
#include "core/model/rotation.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mw {
namespace {

std::string fmtVec(const Vec3& v) {
  char buf[80];
  std::snprintf(buf, sizeof buf, "(%.2f, %.2f, %.2f)", v.x() + 0.0, v.y() + 0.0, v.z() + 0.0);
  return buf;
}

std::vector<Aabb> worldBoxes(const Device& device, int c, const ComponentState& cs, bool bodyOnly) {
  const Component& comp = device.components[size_t(c)];
  const AxisRotation& R = axisRotation(cs.rotation);
  std::vector<Aabb> out;
  for (const auto& b : comp.boxes)
    if (!bodyOnly || b.role == BoxRole::Body) out.push_back(R.apply(b.box).translated(cs.position));
  return out;
}

// First contact time s >= 0 of box a moving along unit w with the fixed box b (slab method); inf if
// they never meet (or already overlap).
double contactTime(const Aabb& a, const Aabb& b, const Vec3& w) {
  double enter = -kInf, exit = kInf;
  for (int k = 0; k < 3; ++k) {
    if (std::abs(w[k]) < 1e-12) {
      if (a.hi[k] <= b.lo[k] || a.lo[k] >= b.hi[k]) return kInf; // never overlap across this axis
      continue;
    }
    double t0 = (b.lo[k] - a.hi[k]) / w[k], t1 = (b.hi[k] - a.lo[k]) / w[k];
    if (t0 > t1) std::swap(t0, t1);
    enter = std::max(enter, t0);
    exit = std::min(exit, t1);
  }
  if (enter > exit || enter < -1e-9) return kInf;
  return std::max(0.0, enter);
}

// How far component c can travel along unit w before touching a wall (its body boxes against the
// inner volume), another part's box, or a mount piece other than its own.
double travel(const Device& device, const DesignState& state, const Design& design, int c, const Vec3& w) {
  const Enclosure& enc = device.enclosure;
  const auto own = worldBoxes(device, c, state.components[size_t(c)], false);
  const auto body = worldBoxes(device, c, state.components[size_t(c)], true);
  double s = kInf;
  for (size_t f = 0; f < enc.faces().size(); ++f) {
    const Vec3& n = enc.faces()[f].normal;
    const double nw = n.dot(w);
    if (nw <= 1e-9) continue;
    for (const auto& b : body) {
      const Vec3 ctr = b.center(), h = 0.5 * b.size();
      const double hi =
          n.dot(ctr) + std::abs(n.x()) * h.x() + std::abs(n.y()) * h.y() + std::abs(n.z()) * h.z();
      s = std::min(s, std::max(0.0, (enc.innerOffset(f) - hi) / nw));
    }
  }
  for (size_t o = 0; o < device.components.size(); ++o) {
    if (int(o) != c)
      for (const auto& ob : worldBoxes(device, int(o), state.components[o], false))
        for (const auto& b : own) s = std::min(s, contactTime(b, ob, w));
    if (int(o) == c || o >= design.mounts.size()) continue;
    for (const auto& piece : design.mounts[o].pieces)
      for (const auto& b : own) s = std::min(s, contactTime(b, piece.solid.bounds, w));
  }
  return s;
}

int orderIndex(const DesignState& st, int c) {
  auto it = std::find(st.order.begin(), st.order.end(), c);
  return it == st.order.end() ? -1 : int(it - st.order.begin());
}

} // namespace

int makerProblemCount(const MakerReadyReport& report) {
  return int(report.loose.size() + report.tool.size());
}

std::vector<MakerCandidate> makerFixCandidates(const Device& device, const DesignState& state,
                                               const Design& design, const MakerReadyReport& report, Rng& rng,
                                               const MakerMoveOptions& opt) {
  std::vector<MakerCandidate> out;
  auto add = [&](DesignState st, int c, std::string what) {
    if (out.size() >= opt.maxCandidates) return;
    applyLocks(device, c, st.components[size_t(c)]);
    out.push_back({std::move(st), std::move(what)});
  };
  auto push = [&](int c, const Vec3& w, const char* why) {
    const double s = travel(device, state, design, c, w);
    if (!(s < kInf) || s <= 1e-4) return;
    DesignState st = state;
    st.components[size_t(c)].position += (s - opt.moveSlack) * w;
    char buf[64];
    std::snprintf(buf, sizeof buf, " by %.2f mm", s);
    add(std::move(st), c,
        std::string(why) + " " + device.components[size_t(c)].id + " along " + fmtVec(w) + buf);
  };

  for (const auto& p : report.loose) {
    const int c = p.component;
    const ComponentState& cs = state.components[size_t(c)];
    if (device.components[size_t(c)].effectiveHolding() == Holding::Panel) {
      PlacedComponent pc;
      placeComponent(device, c, cs.position, cs.rotation, {cs.position}, ComponentMount(), pc);
      const PanelSeat seat = panelSeat(device, pc);
      if (seat.face >= 0 && seat.shift > 0) {
        DesignState st = state;
        st.components[size_t(c)].position += (seat.shift + 1e-3) * seat.dir;
        add(std::move(st), c,
            "seat " + device.components[size_t(c)].id + " in face " + std::to_string(seat.face));
      }
    }
    if (p.translation.norm() > 1e-9 &&
        p.rotation.norm() * device.enclosure.diameter() < 1e-3 * p.translation.norm()) {
      const Vec3 w = p.translation.normalized();
      push(c, w, "wedge");
      push(c, -w, "wedge");
    } else {
      for (int a = 0; a < 6; ++a) push(c, Vec3::Unit(a / 2) * (a % 2 ? -1.0 : 1.0), "wedge");
    }
  }

  for (const auto& t : report.tool) {
    const int c = t.component;
    const Component& comp = device.components[size_t(c)];
    const ComponentState& cs = state.components[size_t(c)];
    const AxisRotation& R = axisRotation(cs.rotation);
    const Fastener& f = comp.fasteners[size_t(t.fastener)];
    const Vec3 head = R.apply(f.head) + cs.position, dir = R.apply(f.dir);
    if ((t.kind == ToolAccessKind::Part || t.kind == ToolAccessKind::Screw) && t.other >= 0 && t.other != c) {
      // Insert the blocking part after the screw's part: the driver is gone by then.
      if (orderIndex(state, t.other) < orderIndex(state, c)) {
        DesignState st = state;
        st.order.erase(std::find(st.order.begin(), st.order.end(), t.other));
        st.order.insert(st.order.begin() + orderIndex(st, c) + 1, t.other);
        add(std::move(st), t.other, "insert " + device.components[size_t(t.other)].id + " after " + comp.id);
      }
    }
    if ((t.kind == ToolAccessKind::Part || t.kind == ToolAccessKind::Screw ||
         t.kind == ToolAccessKind::Mount) &&
        t.other >= 0 && t.other != c) {
      // Move the blocker across the screw axis, away from it.
      Aabb ob;
      for (const auto& b : worldBoxes(device, t.other, state.components[size_t(t.other)], false))
        ob.extend(b);
      Vec3 away = ob.center() - head;
      away -= away.dot(dir) * dir;
      if (away.norm() < 1e-6) {
        Vec3 e1, e2;
        orthonormalBasis(dir, e1, e2);
        away = rng.chance(0.5) ? e1 : e2;
      }
      away.normalize();
      // Enough to clear the driver: its radius, the penetration, the slack.
      const double r = toolRadius(ToolAccessOptions(), f.radius);
      DesignState st = state;
      st.components[size_t(t.other)].position += (t.amount + r + opt.clearance) * away;
      add(std::move(st), t.other,
          "move " + device.components[size_t(t.other)].id + " out of " + comp.id + "'s screwdriver");
    }
    if (t.kind == ToolAccessKind::Mount && t.other == c) {
      DesignState st = state;
      auto& mc = st.components[size_t(c)].mountChoice;
      mc.resize(comp.fasteners.size(), kMountAuto);
      mc[size_t(t.fastener)] = uint8_t(rng.below(kMountDirections));
      add(std::move(st), c,
          "new mount direction for " + comp.id + " screw " + std::to_string(t.fastener + 1));
    }
    if (t.kind == ToolAccessKind::Wall) {
      // Slide the part across the screw axis, away from the wall the driver grazes: a part whose
      // rotation (and depth, like a display behind its window) is locked has no other fix. Each
      // axis across the driver is tried both ways; the judge keeps the one that clears.
      const double s = t.amount + opt.clearance;
      for (int a = 0; a < 6; ++a) {
        const Vec3 w = Vec3::Unit(a / 2) * (a % 2 ? -1.0 : 1.0);
        if (std::abs(w.dot(dir.normalized())) > 0.5) continue;
        DesignState st = state;
        st.components[size_t(c)].position += s * w;
        add(std::move(st), c,
            "slide " + comp.id + " along " + fmtVec(w) + " off the wall of its screwdriver");
      }
    }
    if (t.kind == ToolAccessKind::Wall || t.kind == ToolAccessKind::Reach || t.other == c) {
      std::vector<int> rots = comp.rotationChoices();
      rots.erase(std::remove(rots.begin(), rots.end(), cs.rotation), rots.end());
      if (!rots.empty()) {
        DesignState st = state;
        st.components[size_t(c)].rotation = rots[size_t(rng.below(int(rots.size())))];
        add(std::move(st), c, "turn " + comp.id);
      }
    }
  }
  return out;
}

} // namespace mw
