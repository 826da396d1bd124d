#include "ui/state/enclosure_edit.h"

#include "core/base/assert.h"
#include "ui/state/editing.h"
#include "ui/state/part_draft.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

namespace mw::ui {
namespace {

std::vector<Vec3> boxCorners(const Aabb& b) {
  std::vector<Vec3> pts;
  for (int i = 0; i < 8; ++i)
    pts.emplace_back(i & 1 ? b.hi.x() : b.lo.x(), i & 2 ? b.hi.y() : b.lo.y(), i & 4 ? b.hi.z() : b.lo.z());
  return pts;
}

bool overlaps(const Aabb& a, const Aabb& b, double eps = 1e-6) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] <= b.lo[k] + eps || b.hi[k] <= a.lo[k] + eps) return false;
  return true;
}

bool within(const Aabb& a, const Aabb& room, double eps = 1e-6) {
  for (int k = 0; k < 3; ++k)
    if (a.lo[k] < room.lo[k] - eps || a.hi[k] > room.hi[k] + eps) return false;
  return true;
}

std::string formatMm(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

bool validKeepout(const AppState& s, int k) {
  return s.document && s.document->device && k >= 0 &&
         size_t(k) < s.document->device->enclosure.keepouts().size();
}

// Replaces the document's enclosure (one undo step); parts keep their poses.
bool commitEnclosure(AppState& s, const std::string& label, Result<Enclosure> enc) {
  if (!enc) {
    s.setStatus(enc.message(), true);
    return false;
  }
  commitEdit(s, label, [&](Document& d) {
    auto dev = std::make_shared<Device>(*d.device);
    dev->enclosure = std::move(enc).value();
    d.device = std::move(dev);
  });
  return true;
}

} // namespace

PartInfo keepoutPaletteEntry() {
  PartInfo p;
  p.kind = PartKind::Enclosure;
  p.path = "builtin:keepout_box";
  p.id = "keepout_box";
  p.name = "Keep-out box";
  p.category = "keep-out";
  p.size = glm::vec3(40.0f, 40.0f, 60.0f);
  return p;
}

bool isKeepoutEntry(const PartInfo& part) { return part.path == "builtin:keepout_box"; }

Aabb keepoutBounds(const Keepout& k) {
  Aabb b{k.points.front(), k.points.front()};
  for (const Vec3& p : k.points) {
    b.lo = b.lo.cwiseMin(p);
    b.hi = b.hi.cwiseMax(p);
  }
  return b;
}

Aabb defaultKeepoutBox(const Enclosure& e, const Vec3& where, const KeepoutBoxOptions& opt) {
  const Aabb hb = e.bounds();
  const double out = e.wallThickness() + 1.0; // past the hull: its wall there opens
  Aabb b;
  for (int k = 0; k < 2; ++k) {
    const double extent = hb.hi[k] - hb.lo[k];
    const double size = std::min(std::max(opt.minSize, opt.footprint * extent), 0.6 * extent);
    const double c = std::clamp(where[k], hb.lo[k] + 0.5 * size, hb.hi[k] - 0.5 * size);
    b.lo[k] = c - 0.5 * size;
    b.hi[k] = c + 0.5 * size;
  }
  b.lo.z() = hb.lo.z() - out;
  b.hi.z() = hb.hi.z() + out;
  // Through the nearest side wall: a notch, not a hole in the middle.
  int axis = 0;
  bool low = true;
  double best = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 2; ++k) {
    if (b.lo[k] - hb.lo[k] < best) best = b.lo[k] - hb.lo[k], axis = k, low = true;
    if (hb.hi[k] - b.hi[k] < best) best = hb.hi[k] - b.hi[k], axis = k, low = false;
  }
  if (low)
    b.lo[axis] = hb.lo[axis] - out;
  else
    b.hi[axis] = hb.hi[axis] + out;
  return b;
}

Result<Enclosure> withKeepout(const Enclosure& e, size_t index, const std::vector<Vec3>& points) {
  std::vector<std::vector<Vec3>> ks;
  for (const Keepout& k : e.keepouts()) ks.push_back(k.points);
  MW_ASSERT(index <= ks.size(), "withKeepout: index past the end");
  if (index == ks.size())
    ks.push_back(points);
  else if (points.empty())
    ks.erase(ks.begin() + long(index));
  else
    ks[index] = points;
  return Enclosure::build(e.hullPoints(), e.wallThickness(), e.lidNormals(), std::move(ks));
}

Result<int> addKeepoutBox(Document& doc, const Vec3& where, const KeepoutBoxOptions& opt) {
  if (!doc.device) return Status::badInput("Add an enclosure first: a keep-out is cut out of it");
  const Enclosure& e = doc.device->enclosure;
  auto enc = withKeepout(e, e.keepouts().size(), boxCorners(defaultKeepoutBox(e, where, opt)));
  if (!enc) return Status::badInput("Keep-out box: " + enc.message());
  auto dev = std::make_shared<Device>(*doc.device);
  dev->enclosure = std::move(enc).value();
  doc.device = std::move(dev);
  return int(doc.device->enclosure.keepouts().size()) - 1;
}

bool addKeepout(AppState& s, const Vec3& where) {
  if (!s.document || !s.document->device) {
    s.setStatus("Add an enclosure first: a keep-out is cut out of it", true);
    return false;
  }
  const Enclosure& e = s.document->device->enclosure;
  return commitEnclosure(s, "Add keep-out " + std::to_string(e.keepouts().size()),
                         withKeepout(e, e.keepouts().size(), boxCorners(defaultKeepoutBox(e, where))));
}

Result<Enclosure> withKeepoutBounds(const Enclosure& e, int k, const Aabb& box) {
  MW_ASSERT(k >= 0 && size_t(k) < e.keepouts().size(), "withKeepoutBounds: no such keep-out");
  const Keepout& K = e.keepouts()[size_t(k)];
  const Aabb old = keepoutBounds(K);
  const std::string name = "Keep-out " + std::to_string(k);
  static const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a)
    if (!(std::isfinite(box.lo[a]) && std::isfinite(box.hi[a]) && box.hi[a] - box.lo[a] >= 1.0))
      return Status::badInput(name + ": each side must be at least 1 mm (" + axes[a] + " would be " +
                              formatMm(box.hi[a] - box.lo[a]) + ")");
  // An affine map of the bounds: a box stays a box, any convex keep-out stays convex.
  std::vector<Vec3> pts;
  for (const Vec3& p : K.points) {
    Vec3 q;
    for (int a = 0; a < 3; ++a)
      q[a] = box.lo[a] + (p[a] - old.lo[a]) * (box.hi[a] - box.lo[a]) / (old.hi[a] - old.lo[a]);
    pts.push_back(q);
  }
  auto enc = withKeepout(e, size_t(k), pts);
  if (!enc) return Status::badInput(name + ": " + enc.message());
  return enc;
}

bool setKeepoutBounds(AppState& s, int k, const Aabb& box) {
  if (!validKeepout(s, k)) return false;
  return commitEnclosure(s, "Move keep-out " + std::to_string(k),
                         withKeepoutBounds(s.document->device->enclosure, k, box));
}

bool removeKeepout(AppState& s, int k) {
  if (!validKeepout(s, k)) return false;
  const int selected = s.selection.keepout;
  s.selection.keepout = -1; // the indices after k shift down
  if (commitEnclosure(s, "Remove keep-out " + std::to_string(k),
                      withKeepout(s.document->device->enclosure, size_t(k), {})))
    return true;
  s.selection.keepout = selected;
  return false;
}

void selectKeepout(AppState& s, int k) {
  s.selection.clear();
  if (validKeepout(s, k)) s.selection.keepout = k;
  updateGizmo(s);
  refreshHighlights(s);
}

Aabb draggedKeepoutBounds(const Aabb& start, int axis, int face, double delta) {
  MW_ASSERT(axis >= 0 && axis < 3 && face >= -1 && face <= 1, "draggedKeepoutBounds: bad handle");
  Aabb b = start;
  if (face != 1) b.lo[axis] += delta;
  if (face != 0) b.hi[axis] += delta;
  return b;
}

void beginKeepoutDrag(AppState& s, KeepoutDrag& d, int k, int axis, int face, float t) {
  d = KeepoutDrag{};
  if (!validKeepout(s, k)) return;
  d.active = true;
  d.keepout = k;
  d.axis = axis;
  d.face = face;
  d.startT = t;
  d.startBox = d.box = keepoutBounds(s.document->device->enclosure.keepouts()[size_t(k)]);
  d.before = *s.document;
}

void updateKeepoutDrag(AppState& s, KeepoutDrag& d, float t, float step) {
  if (!d.active || !s.document || !s.document->device) return;
  double delta = double(t - d.startT);
  if (step > 0) delta = std::round(delta / double(step)) * double(step);
  const Aabb box = draggedKeepoutBounds(d.startBox, d.axis, d.face, delta);
  if (box.lo.isApprox(d.box.lo) && box.hi.isApprox(d.box.hi)) return;
  d.box = box;
  auto enc = withKeepoutBounds(d.before->device->enclosure, d.keepout, box);
  if (!enc) {
    d.refused = enc.message();
    s.setStatus(d.refused, true);
    return;
  }
  d.refused.clear();
  auto dev = std::make_shared<Device>(*d.before->device);
  dev->enclosure = std::move(enc).value();
  s.document->device = std::move(dev);
  documentChanged(s, false); // checked at the release
  static const char* axes[] = {"x", "y", "z"};
  s.setStatus("Keep-out " + std::to_string(d.keepout) + ": " + axes[d.axis] + " " + formatMm(box.lo[d.axis]) +
              " to " + formatMm(box.hi[d.axis]));
}

bool endKeepoutDrag(AppState& s, KeepoutDrag& d) {
  if (!d.active) return false;
  d.active = false;
  if (!s.document || !d.before) return false;
  const bool moved = !(d.box.lo.isApprox(d.startBox.lo) && d.box.hi.isApprox(d.startBox.hi));
  const std::string name = "keep-out " + std::to_string(d.keepout);
  if (!moved || !d.refused.empty()) {
    s.document = std::move(*d.before); // as at the press: no undo step
    d.before.reset();
    documentChanged(s, true);
    if (!d.refused.empty()) s.setStatus(d.refused + "; " + name + " put back", true);
    return false;
  }
  const std::string label = std::string(d.face < 0 ? "Move " : "Resize ") + name;
  s.history.record(label, *d.before);
  d.before.reset();
  s.document->dirty = true;
  documentChanged(s, true);
  const Aabb& b = d.box;
  s.setStatus((d.face < 0 ? "Moved " : "Resized ") + name + " to x " + formatMm(b.lo.x()) + ".." +
              formatMm(b.hi.x()) + ", y " + formatMm(b.lo.y()) + ".." + formatMm(b.hi.y()) + ", z " +
              formatMm(b.lo.z()) + ".." + formatMm(b.hi.z()) +
              (s.analysis.valid ? "" : "  (red parts are in conflict)"));
  return true;
}

bool setPortAccess(AppState& s, int c, int box, const std::optional<Access>& access) {
  if (!s.document || !s.document->device || c < 0 || c >= s.document->componentCount()) return false;
  const Component& comp = s.document->device->components[size_t(c)];
  if (box < 0 || size_t(box) >= comp.boxes.size()) return false;
  const std::string what = componentLabel(*s.document, c) + ": " + comp.boxLabel(size_t(box));
  if (comp.boxes[size_t(box)].role != BoxRole::Port) {
    s.setStatus(what + " is a body box: only a port can have access", true);
    return false;
  }
  if (access) {
    if ((axisDirection(axisDirectionIndex(access->dir)) - access->dir).norm() > 1e-9 ||
        !(access->clearance >= 0) || !std::isfinite(access->clearance) ||
        (access->reach && !(*access->reach >= 0 && std::isfinite(*access->reach)))) {
      s.setStatus(what + ": access needs one of the six axis directions and a clearance and reach >= 0",
                  true);
      return false;
    }
  } else if (comp.effectiveHolding() == Holding::Panel) {
    int others = 0;
    for (size_t i = 0; i < comp.boxes.size(); ++i) others += i != size_t(box) && comp.boxes[i].access ? 1 : 0;
    if (others == 0) {
      s.setStatus(what + ": a panel part is held by the wall its access port passes through; it keeps one",
                  true);
      return false;
    }
  }
  std::string label = access ? "Access of " + what + " " + axisDirectionName(axisDirectionIndex(access->dir))
                             : "No access for " + what;
  commitEdit(s, label, [&](Document& d) {
    auto dev = std::make_shared<Device>(*d.device);
    dev->components[size_t(c)].boxes[size_t(box)].access = access;
    d.device = std::move(dev);
  });
  return true;
}

bool pushOutOfKeepouts(const Enclosure& e, const Aabb& wb, const Aabb& room, Vec3& shift, int& keepout) {
  shift = Vec3::Zero();
  keepout = -1;
  auto clear = [&](const Aabb& b) {
    for (const Keepout& k : e.keepouts())
      if (overlaps(b, k.wall.bounds)) return false;
    return true;
  };
  if (clear(wb)) return true;
  for (size_t j = 0; j < e.keepouts().size() && keepout < 0; ++j)
    if (overlaps(wb, e.keepouts()[j].wall.bounds)) keepout = int(j);
  const double margin = 0.5; // mm of air: touching the wall is allowed, but reads as stuck
  double best = std::numeric_limits<double>::infinity();
  for (const Keepout& k : e.keepouts()) {
    const Aabb& kb = k.wall.bounds;
    if (!overlaps(wb, kb)) continue;
    for (int a = 0; a < 3; ++a)
      for (double d : {kb.lo[a] - wb.hi[a] - margin, kb.hi[a] - wb.lo[a] + margin}) {
        Aabb moved = wb;
        moved.lo[a] += d;
        moved.hi[a] += d;
        if (std::abs(d) < best && within(moved, room) && clear(moved)) {
          best = std::abs(d);
          shift = Vec3::Zero();
          shift[a] = d;
        }
      }
  }
  return std::isfinite(best);
}

} // namespace mw::ui
