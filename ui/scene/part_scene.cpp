#include "ui/scene/part_scene.h"

#include "ui/scene/scene_builder.h"

#include <algorithm>
#include <cmath>

namespace mw::ui {
namespace {

Highlight highlightOf(const PartSceneOptions& o, PartItem kind, int index) {
  if (o.selection.is(kind, index)) return Highlight::Selected;
  if ((o.problem.kind == 1 && kind == PartItem::Box && o.problem.index == index) ||
      (o.problem.kind == 2 && kind == PartItem::Fastener && o.problem.index == index))
    return Highlight::Infeasible;
  if (o.hovered.is(kind, index)) return Highlight::Hovered;
  return Highlight::None;
}

glm::vec4 slideColor() { return {0.45f, 0.75f, 1.0f, 1.0f}; }

} // namespace

glm::vec4 accessColor() { return {0.30f, 0.85f, 0.45f, 0.22f}; }

Aabb accessCorridor(const Aabb& box, const AccessDraft& a, double defaultReach) {
  const int axis = axisDirectionIndex(a.dir) / 2;
  const bool up = a.dir[axis] > 0;
  Aabb c = box;
  for (int k = 0; k < 3; ++k)
    if (k != axis) {
      c.lo[k] -= a.clearance;
      c.hi[k] += a.clearance;
    }
  const double reach = a.reach ? *a.reach : defaultReach;
  if (up) {
    c.lo[axis] = box.hi[axis];
    c.hi[axis] = box.hi[axis] + reach;
  } else {
    c.hi[axis] = box.lo[axis];
    c.lo[axis] = box.lo[axis] - reach;
  }
  return c;
}

void buildPartScene(const PartDraft& d, const PartSceneOptions& o, Scene& scene) {
  scene.clear();
  const Component& c = d.part;
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    const ComponentBox& b = c.boxes[i];
    const bool port = b.role == BoxRole::Port;
    const glm::vec3 lo = toGlm(b.box.lo), hi = toGlm(b.box.hi);
    SceneItem it = SceneItem::box(glm::min(lo, hi), glm::max(lo, hi), port ? portColor() : bodyColor(c));
    it.role = port ? ItemRole::Port : ItemRole::Component;
    it.sub = int(i);
    it.outline = true;
    scene.items.push_back(std::move(it));
  }
  for (size_t i = 0; i < c.fasteners.size(); ++i) {
    const Fastener& f = c.fasteners[i];
    // A screw the loader refuses (no length, no radius) still shows where it is.
    const float r = std::isfinite(f.radius) && f.radius > 0 ? float(f.radius) : 0.3f;
    const Vec3 dir = f.dir.norm() > 1e-9 ? Vec3(f.dir.normalized()) : Vec3(0, 0, -1);
    const double len = std::isfinite(f.length) && f.length > 0 ? f.length : 0.0;
    SceneItem it = SceneItem::capsule(toGlm(f.head), toGlm(f.head + len * dir), r, fastenerColor());
    it.role = ItemRole::Fastener;
    it.sub = int(i);
    scene.items.push_back(std::move(it));
  }
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    const auto& a = boxAccess(d, i);
    if (!a || c.boxes[i].role != BoxRole::Port || c.boxes[i].box.empty()) continue;
    const Aabb corridor = accessCorridor(c.boxes[i].box, *a, o.defaultReach);
    SceneItem it = SceneItem::box(toGlm(corridor.lo), toGlm(corridor.hi), accessColor());
    it.role = ItemRole::Other;
    it.sub = int(i);
    it.transparent = true;
    it.pickable = false;
    it.outline = true;
    scene.items.push_back(std::move(it));
    // An arrow out of the port's face, past the corridor: the way the cable or finger comes.
    const Vec3 centre = 0.5 * (c.boxes[i].box.lo + c.boxes[i].box.hi);
    const int axis = axisDirectionIndex(a->dir) / 2;
    Vec3 face = centre;
    face[axis] = a->dir[axis] > 0 ? c.boxes[i].box.hi[axis] : c.boxes[i].box.lo[axis];
    const double reach = a->reach ? *a->reach : o.defaultReach;
    ScenePath p;
    p.points = {toGlm(face), toGlm(face + (reach + 8.0) * a->dir)};
    p.color = glm::vec4(0.35f, 0.90f, 0.50f, 1.0f);
    scene.paths.push_back(std::move(p));
  }
  if (c.slide && !c.boxes.empty()) {
    // The last straight segment of the way in ends where the part is: drawn as the way it comes.
    Aabb b;
    for (const auto& x : c.boxes) b.extend(x.box);
    const Vec3 centre = 0.5 * (b.lo + b.hi);
    const Vec3 dir = c.slide->dir.norm() > 1e-9 ? Vec3(c.slide->dir.normalized()) : Vec3(0, 0, -1);
    ScenePath p;
    p.points = {toGlm(centre - c.slide->length * dir), toGlm(centre)};
    p.color = slideColor();
    p.widthPx = 3.0f;
    scene.paths.push_back(std::move(p));
  }
  highlightPartScene(o, scene);
  ++scene.geometryRevision;
}

void highlightPartScene(const PartSceneOptions& o, Scene& scene) {
  for (SceneItem& it : scene.items) {
    if (it.role == ItemRole::Component || it.role == ItemRole::Port)
      it.highlight = highlightOf(o, PartItem::Box, it.sub);
    else if (it.role == ItemRole::Fastener)
      it.highlight = highlightOf(o, PartItem::Fastener, it.sub);
  }
  ++scene.revision;
}

PartSelection partItemOf(const Scene& scene, int item) {
  PartSelection s;
  if (item < 0 || size_t(item) >= scene.items.size()) return s;
  const SceneItem& it = scene.items[size_t(item)];
  if (it.role == ItemRole::Component || it.role == ItemRole::Port) s.kind = PartItem::Box;
  if (it.role == ItemRole::Fastener) s.kind = PartItem::Fastener;
  if (s.kind != PartItem::None) s.index = it.sub;
  return s;
}

} // namespace mw::ui
