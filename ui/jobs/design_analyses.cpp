#include "ui/jobs/design_analyses.h"

#include "core/optim/cancel_token.h"
#include "core/plan/insertion_world.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>

namespace mw::ui {

const LoosePart* DesignExtras::looseOf(int component) const {
  for (const auto& p : loose)
    if (p.component == component) return &p;
  return nullptr;
}

std::vector<int> DesignExtras::looseComponents() const {
  std::vector<int> out;
  for (const auto& p : loose) out.push_back(p.component);
  return out;
}

std::vector<const ToolAccessIssue*> DesignExtras::toolIssuesOf(int component) const {
  std::vector<const ToolAccessIssue*> out;
  for (const auto& t : toolIssues)
    if (t.component == component || t.other == component) out.push_back(&t);
  return out;
}

DesignExtras analyzeExtras(const Device& device, const Design& design, const CancelToken* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  DesignExtras x;
  if (device.components.empty() || !InsertionWorld::validateLayout(device, design).empty()) return x;
  x.ran = true;
  ImmobilizationOptions io;
  io.cancel = cancel;
  const ImmobilizationReport rep = analyzeImmobilization(device, design, io);
  if (rep.cancelled) {
    x.cancelled = true;
    return x;
  }
  x.immobilizationAvailable = rep.available;
  x.immobilizationNote = rep.message;
  if (rep.available) {
    for (const PartMobility& m : rep.parts) {
      if (!m.movable) continue;
      LoosePart p;
      p.component = m.component;
      p.canDrop = m.canDrop;
      p.description = m.description;
      x.loose.push_back(std::move(p));
    }
  }
  ToolAccessOptions to;
  to.cancel = cancel;
  x.toolIssues = checkToolAccess(device, design, to);
  x.cancelled = cancel && cancel->cancelled();
  x.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return x;
}

std::string looseText(const LoosePart& p, bool detail) {
  std::string t = p.canDrop ? "can fall out of its place: nothing holds it from below"
                            : "can rattle once the lid is closed: no screw or wall holds it";
  if (detail && !p.description.empty()) t += " (" + p.description + ")";
  return t;
}

InsertionMapResult computeInsertionMap(const Device& device, const Design& design, int component,
                                       double stepDeg, const CancelToken* cancel) {
  InsertionMapResult r;
  if (component < 0 || size_t(component) >= device.components.size()) {
    r.error = "no such component";
    return r;
  }
  if (std::string why = InsertionWorld::validateLayout(device, design); !why.empty()) {
    r.error = why;
    return r;
  }
  const InsertionWorld world(device, design);
  const std::vector<int> before = partsBefore(design, component);
  if (const Placement* p = design.placementOf(component)) {
    const Vec3 u = InsertionWorld::approachOf(device, *p);
    if (u.squaredNorm() > 0) {
      approachAngles(u.normalized(), r.currentAlpha, r.currentBeta);
      std::vector<char> present(device.components.size(), 0);
      for (int b : before)
        if (b != component) present[size_t(b)] = 1;
      const DirectionVerdict v = directionVerdict(world.approach(component, u.normalized(), false), present);
      r.currentStatus = v.status;
      r.currentBlocker = v.blocker;
    }
  }
  r.map = insertionDirectionMap(world, component, before, stepDeg, cancel);
  if (r.map.cancelled) {
    r.error = "cancelled";
    return r;
  }
  r.ok = !r.map.cells.empty();
  if (!r.ok) r.error = "the part has no pose in the design";
  return r;
}

glm::vec4 directionColor(DirectionStatus s) {
  switch (s) {
  case DirectionStatus::Free:
    return {0.25f, 0.80f, 0.35f, 1.0f};
  case DirectionStatus::Part:
    return {0.90f, 0.22f, 0.20f, 1.0f};
  case DirectionStatus::Wall:
    return {0.45f, 0.20f, 0.18f, 1.0f};
  case DirectionStatus::Mount:
    return {0.93f, 0.55f, 0.18f, 1.0f};
  }
  return {0.5f, 0.5f, 0.5f, 1.0f};
}

int cellOf(const InsertionMap& m, double alpha, double beta) {
  if (m.rows <= 0 || m.cols <= 0) return -1;
  const double step = kPi / m.rows;
  int i = int(std::floor((alpha + kPi / 2) / step));
  if (i < 0 || i > m.rows) return -1;
  i = std::min(i, m.rows - 1);
  double b = std::fmod(beta + kPi, 2 * kPi);
  if (b < 0) b += 2 * kPi;
  const int j = std::min(m.cols - 1, int(std::floor(b / (2 * kPi / m.cols))));
  return i * m.cols + j;
}

std::string cellText(const InsertionMap& m, int cell, const Device& device) {
  if (cell < 0 || size_t(cell) >= m.cells.size()) return "";
  const DirectionCell& c = m.cells[size_t(cell)];
  char head[96];
  std::snprintf(head, sizeof head, "elevation %.0f, heading %.0f deg: ", c.alpha * 180 / kPi,
                c.beta * 180 / kPi);
  auto name = [&](int k) {
    if (k < 0 || size_t(k) >= device.components.size()) return std::string("a part");
    const Component& comp = device.components[size_t(k)];
    return comp.name.empty() ? comp.id : comp.name;
  };
  switch (c.status) {
  case DirectionStatus::Free:
    return head + std::string("free (click to go in this way)");
  case DirectionStatus::Wall:
    return head + std::string("meets a solid wall");
  case DirectionStatus::Mount:
    return head + std::string("meets the mount of ") + name(c.blocker);
  case DirectionStatus::Part:
    return head + std::string("blocked by ") + name(c.blocker) + " (inserted before)";
  }
  return head;
}

render::MeshData insertionSphere(const InsertionMap& m, const glm::vec3& centre, float radius, float alpha) {
  render::MeshData md;
  if (m.rows <= 0 || m.cols <= 0) return md;
  // Each cell a quad with flat colour (its own four vertices), smooth normals: a matte globe.
  auto at = [&](double a, double b) {
    const Vec3 u = approachDirection(a, b);
    return glm::vec3(float(-u.x()), float(-u.y()), float(-u.z())); // the side the part comes from
  };
  const double da = kPi / m.rows, db = 2 * kPi / m.cols;
  md.positions.reserve(size_t(m.rows * m.cols) * 4);
  for (int i = 0; i < m.rows; ++i) {
    const double a0 = -kPi / 2 + i * da, a1 = a0 + da;
    for (int j = 0; j < m.cols; ++j) {
      const double b0 = -kPi + j * db, b1 = b0 + db;
      const DirectionStatus st = m.at(i, j).status;
      glm::vec4 col = directionColor(st);
      // Free cells dense, walls faint: the way in stands out and the part stays visible.
      col.a = st == DirectionStatus::Free   ? std::min(1.0f, 1.5f * alpha)
              : st == DirectionStatus::Wall ? 0.4f * alpha
                                            : alpha;
      const glm::vec3 n[4] = {at(a0, b0), at(a0, b1), at(a1, b1), at(a1, b0)};
      const auto base = uint32_t(md.positions.size());
      for (const auto& v : n) {
        md.positions.push_back(centre + radius * v);
        md.normals.push_back(v);
        md.colors.push_back(col);
      }
      // Outward winding: (p2 - p0) x (p3 - p1) is the normal of the order 0-1-2-3 (non-zero at the
      // poles, where two corners coincide).
      const glm::vec3 f = glm::cross(n[2] - n[0], n[3] - n[1]);
      const bool ccw = glm::dot(f, n[0] + n[1] + n[2] + n[3]) > 0;
      static const uint32_t kCcw[6] = {0, 1, 2, 0, 2, 3}, kCw[6] = {0, 2, 1, 0, 3, 2};
      for (uint32_t k : ccw ? kCcw : kCw) md.indices.push_back(base + k);
    }
  }
  return md;
}

} // namespace mw::ui
