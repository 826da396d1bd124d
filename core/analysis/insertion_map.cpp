#include "core/analysis/insertion_map.h"

#include "core/optim/cancel_token.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

namespace mw {

const char* directionStatusName(DirectionStatus s) {
  switch (s) {
  case DirectionStatus::Free:
    return "free";
  case DirectionStatus::Wall:
    return "wall";
  case DirectionStatus::Mount:
    return "mount";
  case DirectionStatus::Part:
    return "part";
  }
  return "?";
}

DirectionVerdict directionVerdict(const SweepHits& h, const std::vector<char>& present) {
  if (h.wall) return {DirectionStatus::Wall, -1, h.wallIndex};
  if (h.mountOwner >= 0) return {DirectionStatus::Mount, h.mountOwner};
  if (auto b = h.presentBlockers(present); !b.empty()) return {DirectionStatus::Part, b.front()};
  return {};
}

int InsertionMap::freeCount() const {
  int n = 0;
  for (const auto& c : cells) n += c.status == DirectionStatus::Free;
  return n;
}

double InsertionMap::freeFraction() const {
  double f = 0, all = 0;
  for (const auto& c : cells) {
    double w = std::cos(c.alpha);
    all += w;
    if (c.status == DirectionStatus::Free) f += w;
  }
  return all > 0 ? f / all : 0.0;
}

bool InsertionMap::insertable() const {
  return freeCount() > 0 && slideBlockers.empty() && !slideFixedBlocked && fastenerBlockers.empty() &&
         !fastenersFixedBlocked;
}

int InsertionMap::bestCell(const Device& device) const {
  const Enclosure& enc = device.enclosure;
  std::vector<Vec3> lidIn;
  for (int f : enc.lidFaces()) lidIn.push_back(-enc.faces()[size_t(f)].normal);
  if (lidIn.empty()) lidIn.push_back(Vec3(0, 0, -1));
  int best = -1;
  double bestLid = -2;
  for (size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    if (c.status != DirectionStatus::Free) continue;
    double lid = -2;
    for (const auto& l : lidIn) lid = std::max(lid, c.direction.dot(l));
    if (best < 0 || c.clearance > cells[size_t(best)].clearance ||
        (c.clearance == cells[size_t(best)].clearance && lid > bestLid + 1e-12)) {
      best = int(i);
      bestLid = lid;
    }
  }
  return best;
}

std::vector<int> partsBefore(const Design& design, int component) {
  std::vector<int> out;
  for (const auto& p : design.placements) {
    if (p.component == component) break;
    out.push_back(p.component);
  }
  return out;
}

InsertionMap insertionDirectionMap(const InsertionWorld& W, int component, const std::vector<int>& before,
                                   double stepDeg, const CancelToken* cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  InsertionMap m;
  m.component = component;
  m.rows = std::max(2, int(std::lround(180.0 / std::max(0.25, stepDeg))));
  m.cols = 2 * m.rows;
  m.stepDeg = 180.0 / m.rows;
  std::vector<char> present(size_t(W.size()), 0);
  for (int b : before)
    if (b >= 0 && b < W.size() && b != component) present[size_t(b)] = 1;

  SweepHits sl = W.slide(component);
  m.slideFixedBlocked = sl.fixedBlocked();
  m.slideBlockers = sl.presentBlockers(present);
  SweepHits fa = W.fasteners(component);
  m.fastenersFixedBlocked = fa.fixedBlocked();
  m.fastenerBlockers = fa.presentBlockers(present);

  m.cells.resize(size_t(m.rows * m.cols));
  for (int i = 0; i < m.rows; ++i) {
    if (cancel && cancel->cancelled()) {
      m.cancelled = true;
      return m;
    }
    const double a = -kPi / 2 + (i + 0.5) * kPi / m.rows;
    for (int j = 0; j < m.cols; ++j) {
      DirectionCell& c = m.cells[size_t(i * m.cols + j)];
      c.alpha = a;
      c.beta = -kPi + (j + 0.5) * 2 * kPi / m.cols;
      c.direction = approachDirection(c.alpha, c.beta);
      const DirectionVerdict v = directionVerdict(W.approach(component, c.direction, false), present);
      c.status = v.status;
      c.blocker = v.blocker;
      c.wall = v.wall;
    }
  }
  // Clearance: breadth-first grid distance from the blocked cells (wrapping in beta; the rows at
  // the poles neighbour the row's opposite column).
  const int R = m.rows, C = m.cols;
  std::vector<int> dist(m.cells.size(), -1);
  std::deque<int> q;
  for (size_t k = 0; k < m.cells.size(); ++k)
    if (m.cells[k].status != DirectionStatus::Free) {
      dist[k] = 0;
      q.push_back(int(k));
    }
  if (q.empty()) std::fill(dist.begin(), dist.end(), R + C);
  while (!q.empty()) {
    int k = q.front();
    q.pop_front();
    int i = k / C, j = k % C;
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj) {
        if (!di && !dj) continue;
        int ni = i + di, nj = j + dj;
        if (ni < 0 || ni >= R) {
          ni = ni < 0 ? 0 : R - 1;
          nj = j + C / 2;
        }
        nj = ((nj % C) + C) % C;
        int nk = ni * C + nj;
        if (dist[size_t(nk)] < 0) {
          dist[size_t(nk)] = dist[size_t(k)] + 1;
          q.push_back(nk);
        }
      }
  }
  for (size_t k = 0; k < m.cells.size(); ++k) m.cells[k].clearance = std::max(0, dist[k]);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return m;
}

InsertionMap insertionDirectionMap(const Device& device, const Design& layout, int component,
                                   const std::vector<int>& before, const InsertionMapOptions& opt) {
  if (component < 0 || size_t(component) >= device.components.size() || !layout.placementOf(component) ||
      layout.placementOf(component)->rotation < 0) {
    InsertionMap m;
    m.component = component;
    return m; // no pose: an empty map
  }
  InsertionWorld world(device, layout, opt.world);
  return insertionDirectionMap(world, component, before, opt.stepDeg, opt.cancel);
}

} // namespace mw
