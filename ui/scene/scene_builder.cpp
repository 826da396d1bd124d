#include "ui/scene/scene_builder.h"

#include "core/analysis/center_of_mass.h"
#include "core/model/placed_geometry.h"
#include "core/model/rotation.h"
#include "ui/scene/part_icon.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>

#include <limits>
#include <map>
#include <tuple>

namespace mw::ui {
namespace {

void addEnclosure(const Device& device, Scene& scene) {
  const Enclosure& e = device.enclosure;
  std::vector<glm::vec3> v;
  for (const auto& p : e.hull().vertices) v.push_back(toGlm(p));
  SceneItem it = SceneItem::polytope(std::move(v), e.hull().triangles, enclosureColor());
  it.role = ItemRole::Enclosure;
  it.transparent = true;
  scene.items.push_back(std::move(it));
  // Each keep-out K, a darker solid inside the glass: the space the device leaves free.
  for (size_t k = 0; k < e.keepouts().size(); ++k) {
    const ConvexHull& h = e.keepouts()[k].hull;
    std::vector<glm::vec3> kv;
    for (const auto& p : h.vertices) kv.push_back(toGlm(p));
    SceneItem ki = SceneItem::polytope(std::move(kv), h.triangles, keepoutColor());
    ki.role = ItemRole::Keepout;
    ki.sub = int(k);
    ki.transparent = true; // picked through the glass: a click on it selects it (its gizmo)
    scene.items.push_back(std::move(ki));
  }
}

// Each access corridor of a placed part as the checker builds it (placeComponent's PlacedAccess):
// B, the port box grown by its clearance, swept along dir by its exit distance, i.e. until it is
// outside the device. Hidden: showAccessCorridors shows the selected part's. Red when the check
// reports an access issue of that port.
void addAccessCorridors(const Device& device, const Placement& p, const CheckReport* report, Scene& scene) {
  const Component& c = device.components[size_t(p.component)];
  if (!c.hasAccess() || p.rotation < 0) return;
  PlacedComponent pc;
  const std::vector<Vec3> path = p.path.empty() ? std::vector<Vec3>{p.position} : p.path;
  placeComponent(device, p.component, p.position, p.rotation, path, ComponentMount(), pc);
  for (const PlacedAccess& a : pc.access) {
    bool failed = false;
    if (report)
      for (const Infeasibility& i : report->issues)
        failed = failed ||
                 (i.kind == IssueKind::Access && i.component == p.component && (i.box < 0 || i.box == a.box));
    const double length = std::max(0.0, a.exit);
    std::vector<Vec3> pts;
    pts.reserve(16);
    for (const Vec3& shift : {Vec3(Vec3::Zero()), Vec3(length * a.dir)})
      for (int i = 0; i < 8; ++i)
        pts.push_back(Vec3(i & 1 ? a.grown.hi.x() : a.grown.lo.x(), i & 2 ? a.grown.hi.y() : a.grown.lo.y(),
                           i & 4 ? a.grown.hi.z() : a.grown.lo.z()) +
                      shift);
    auto it = SceneItem::hullOf(pts, failed ? blockedCorridorColor() : corridorColor());
    if (!it) continue;
    it->role = ItemRole::Corridor;
    it->owner = p.component;
    it->sub = a.box;
    it->transparent = true;
    it->pickable = false;
    it->visible = false;
    it->outline = true;
    scene.items.push_back(std::move(it).value());
  }
}

// The checker's own shape as an item: a swept box is the hull of the box at both ends of the
// segment, a screw's sweep a capsule.
Result<SceneItem> itemOfShape(const Shape& s, const glm::vec4& color) {
  switch (s.kind) {
  case ShapeKind::Box:
    return SceneItem::box(toGlm(s.box.lo), toGlm(s.box.hi), color);
  case ShapeKind::SweptBox: {
    std::vector<Vec3> pts;
    pts.reserve(16);
    for (const Vec3& shift : {Vec3(Vec3::Zero()), s.sweep})
      for (int i = 0; i < 8; ++i)
        pts.push_back(Vec3(i & 1 ? s.box.hi.x() : s.box.lo.x(), i & 2 ? s.box.hi.y() : s.box.lo.y(),
                           i & 4 ? s.box.hi.z() : s.box.lo.z()) +
                      shift);
    return SceneItem::hullOf(pts, color);
  }
  case ShapeKind::Capsule:
    if (s.radius <= 0) return Status::badInput("a sweep capsule without radius");
    return SceneItem::capsule(toGlm(s.a), toGlm(s.b), float(s.radius), color);
  case ShapeKind::Polytope:
    if (!s.poly) return Status::badInput("a sweep polytope without vertices");
    return SceneItem::hullOf(s.poly->vertices, color);
  }
  return Status::badInput("unknown shape");
}

// Marker items: not pickable, owned by no part (the animation and the highlights leave them be).
SceneItem markerBall(const Vec3& at, float radius, const glm::vec4& color) {
  // A capsule needs a segment: a short vertical one makes a ball.
  SceneItem it = SceneItem::capsule(toGlm(at - Vec3(0, 0, 0.25 * radius)),
                                    toGlm(at + Vec3(0, 0, 0.25 * radius)), radius, color);
  it.pickable = false;
  return it;
}

// The centre of mass of the placed parts, screws, mounts and shell, with a plumb line to the inner
// floor below it (whether it stands over the support is what a maker reads), and the goal.
void addCenterOfMass(const Device& device, const Design& design, Scene& scene) {
  const MassProperties m = centerOfMass(device, design);
  if (m.mass <= 0) return;
  double floor = m.center.z();
  for (const auto& v : device.enclosure.inner().vertices) floor = std::min(floor, v.z());
  const double size = 3.0; // mm: a ball the size of a screw head, seen through the glass
  scene.items.push_back(markerBall(m.center, float(size), centerOfMassColor()));
  if (m.center.z() - floor > size) {
    SceneItem line = SceneItem::capsule(toGlm(m.center), toGlm(Vec3(m.center.x(), m.center.y(), floor)),
                                        float(0.2 * size), centerOfMassColor());
    line.pickable = false;
    scene.items.push_back(std::move(line));
  }
  if (device.balance)
    scene.items.push_back(markerBall(device.balance->target, float(0.7 * size), balanceGoalColor()));
}

// One Sweep item per swept shape the report names, with what it runs into.
void addCollidingSweeps(const Device& device, const Design& design, const CheckReport& report, Scene& scene) {
  std::map<int, PlacedComponent> placed;
  std::map<std::tuple<int, int, int>, size_t> itemOf; // (component, segment, box) or (component, -1, screw)
  for (const Infeasibility& i : report.issues) {
    const bool box = i.kind == IssueKind::Insertion && i.segment >= 0 && i.box >= 0;
    const bool screw = i.kind == IssueKind::Fastener && i.fastener >= 0;
    if ((!box && !screw) || i.component < 0 || size_t(i.component) >= device.components.size()) continue;
    const Placement* p = design.placementOf(i.component);
    if (!p || p->rotation < 0 || p->path.empty()) continue;
    auto pc = placed.find(i.component);
    if (pc == placed.end()) {
      pc = placed.emplace(i.component, PlacedComponent()).first;
      placeComponent(device, i.component, p->position, p->rotation, p->path, ComponentMount(), pc->second);
    }
    const PlacedComponent& P = pc->second;
    // The report belongs to this design; still, an index it names must exist here.
    if (box && (size_t(i.segment) >= P.segmentCount() || size_t(i.box) >= P.boxes.size())) continue;
    if (screw && size_t(i.fastener) >= P.fasteners.size()) continue;
    const auto key =
        box ? std::make_tuple(i.component, i.segment, i.box) : std::make_tuple(i.component, -1, i.fastener);
    auto at = itemOf.find(key);
    if (at == itemOf.end()) {
      auto it =
          itemOfShape(box ? P.sweep(size_t(i.segment), size_t(i.box)) : P.fasteners[size_t(i.fastener)].sweep,
                      sweepColor());
      if (!it) continue;
      it->role = ItemRole::Sweep;
      it->owner = i.component;
      it->sub = box ? i.segment : -1;
      it->transparent = true;
      it->pickable = false;
      it->visible = false;
      at = itemOf.emplace(key, scene.items.size()).first;
      scene.items.push_back(std::move(it).value());
    }
    if (i.other >= 0) {
      auto& bl = scene.items[at->second].blockers;
      const SweepBlocker b{i.other, i.otherMount};
      if (std::find(bl.begin(), bl.end(), b) == bl.end()) bl.push_back(b);
    }
  }
}

} // namespace

glm::vec4 bodyColor(const Component& c) {
  const PartIcon icon = partIconFor(c.category, c.id);
  if (icon == PartIcon::Generic) {
    // No category: a soft colour from the id, so neighbouring parts tell apart.
    static const glm::vec4 kSoft[] = {{0.55f, 0.68f, 0.86f, 1}, {0.62f, 0.80f, 0.60f, 1},
                                      {0.84f, 0.70f, 0.52f, 1}, {0.72f, 0.62f, 0.86f, 1},
                                      {0.52f, 0.78f, 0.78f, 1}, {0.86f, 0.62f, 0.70f, 1},
                                      {0.78f, 0.78f, 0.56f, 1}, {0.62f, 0.66f, 0.72f, 1}};
    size_t h = 1469598103u;
    for (char ch : c.id) h = (h ^ size_t(static_cast<unsigned char>(ch))) * 1099511628211u;
    return kSoft[h % 8];
  }
  glm::vec4 col = partIconColor(icon);
  col.a = 1.0f;
  return col;
}
glm::vec4 portColor() { return {0.93f, 0.62f, 0.22f, 1.0f}; }
glm::vec4 fastenerColor() { return {0.80f, 0.82f, 0.86f, 1.0f}; }
glm::vec4 mountColor() { return {0.86f, 0.80f, 0.66f, 1.0f}; }
glm::vec4 enclosureColor() { return {0.62f, 0.78f, 0.92f, 0.22f}; }
glm::vec4 printColor() { return {0.93f, 0.90f, 0.84f, 1.0f}; }
glm::vec4 sweepColor() { return {0.95f, 0.16f, 0.12f, 0.26f}; }
glm::vec4 keepoutColor() { return {0.20f, 0.20f, 0.26f, 0.55f}; }
glm::vec4 corridorColor() { return {0.30f, 0.85f, 0.45f, 0.25f}; }
glm::vec4 blockedCorridorColor() { return {0.95f, 0.30f, 0.20f, 0.30f}; }
glm::vec4 centerOfMassColor() { return {0.88f, 0.18f, 0.82f, 1.0f}; }
glm::vec4 balanceGoalColor() { return {0.20f, 0.78f, 0.36f, 1.0f}; }

void addExportPreview(const Device& device, const std::vector<PreviewBody>& bodies, bool showParts,
                      Scene& scene) {
  auto& items = scene.items;
  items.erase(std::remove_if(items.begin(), items.end(),
                             [&](const SceneItem& it) {
                               return it.role == ItemRole::Enclosure || it.role == ItemRole::Mount ||
                                      (!showParts && it.owner >= 0);
                             }),
              items.end());
  const Enclosure& enc = device.enclosure;
  const Aabb eb = enc.bounds();
  const float lift = float(0.45 * (eb.hi - eb.lo).maxCoeff());
  const auto& lids = enc.lidFaces();
  for (const PreviewBody& b : bodies) {
    if (b.triangles.empty()) continue;
    SceneItem it = SceneItem::mesh(b.vertices, b.triangles, printColor());
    it.role = ItemRole::Printed;
    it.pickable = false;
    int k = -1;
    if (b.name.rfind("lid_", 0) == 0) k = std::atoi(b.name.c_str() + 4);
    if (k >= 0 && size_t(k) < lids.size()) {
      // Off along its outward normal, then aside along the box's longest extent across it, so
      // that neither hides the other.
      const glm::vec3 n = toGlm(enc.faces()[size_t(lids[size_t(k)])].normal);
      const glm::vec3 size = toGlm(eb.hi - eb.lo);
      glm::vec3 aside(0.0f);
      float best = -1.0f;
      for (int a = 0; a < 3; ++a) {
        glm::vec3 e(0.0f);
        e[a] = 1.0f;
        const float across = size[a] * (1.0f - std::abs(glm::dot(e, n)));
        if (across > best) {
          best = across;
          aside = e * (size[a] + 15.0f) * float(k + 1);
        }
      }
      it.transform = glm::translate(glm::mat4(1.0f), 0.3f * lift * n + aside);
      it.color = glm::vec4(0.86f, 0.83f, 0.76f, 1.0f); // a shade darker: tells lid from box
    }
    items.push_back(std::move(it));
  }
  scene.paths.clear();
  ++scene.geometryRevision;
  ++scene.revision;
}

void buildEnclosureScene(const Device& device, Scene& scene, const SceneBuildOptions& opt) {
  scene.items.clear();
  scene.paths.clear();
  if (opt.enclosure) addEnclosure(device, scene);
  ++scene.geometryRevision;
  ++scene.revision;
}

void buildScene(const Device& device, const Design& design, Scene& scene, const SceneBuildOptions& opt) {
  buildEnclosureScene(device, scene, opt);
  for (const Placement& p : design.placements) {
    if (p.component < 0 || size_t(p.component) >= device.components.size()) continue;
    const Component& c = device.components[size_t(p.component)];
    const int rot = p.rotation >= 0 ? p.rotation : 0;
    const AxisRotation& R = axisRotation(rot);
    const glm::vec3 pos = toGlm(p.position);
    for (size_t b = 0; b < c.boxes.size(); ++b) {
      const Aabb w = R.apply(c.boxes[b].box);
      const bool port = c.boxes[b].role == BoxRole::Port;
      SceneItem it = SceneItem::box(toGlm(w.lo) + pos, toGlm(w.hi) + pos, port ? portColor() : bodyColor(c));
      it.role = port ? ItemRole::Port : ItemRole::Component;
      it.owner = p.component;
      it.sub = int(b);
      it.outline = true;
      scene.items.push_back(std::move(it));
    }
    for (size_t f = 0; f < c.fasteners.size(); ++f) {
      const Fastener& fa = c.fasteners[f];
      const glm::vec3 head = toGlm(R.apply(fa.head)) + pos, tip = toGlm(R.apply(fa.tip())) + pos;
      SceneItem it = SceneItem::capsule(head, tip, float(fa.radius), fastenerColor());
      it.role = ItemRole::Fastener;
      it.owner = p.component;
      it.sub = int(f);
      scene.items.push_back(std::move(it));
    }
    if (size_t(p.component) < design.mounts.size()) {
      for (const MountPiece& m : design.mounts[size_t(p.component)].pieces) {
        auto it = SceneItem::hullOf(m.solid.vertices, mountColor());
        if (!it) continue;
        it->role = ItemRole::Mount;
        it->owner = p.component;
        it->sub = m.fastener;
        scene.items.push_back(std::move(it).value());
      }
    }
    addAccessCorridors(device, p, opt.report, scene);
    if (opt.paths && p.path.size() >= 2) {
      ScenePath sp;
      for (const auto& q : p.path) sp.points.push_back(toGlm(q));
      sp.owner = p.component;
      scene.paths.push_back(std::move(sp));
    }
  }
  if (opt.report) addCollidingSweeps(device, design, *opt.report, scene);
  if (opt.centerOfMass && !design.placements.empty()) addCenterOfMass(device, design, scene);
}

void showCollidingSweeps(Scene& scene, const std::vector<int>& components) {
  auto listed = [&](int c) {
    return c >= 0 && std::find(components.begin(), components.end(), c) != components.end();
  };
  std::vector<SweepBlocker> blocking;
  for (SceneItem& it : scene.items) {
    if (it.role != ItemRole::Sweep) continue;
    bool show = listed(it.owner);
    for (const SweepBlocker& b : it.blockers) show = show || listed(b.component);
    it.visible = show;
    if (!show) continue;
    for (const SweepBlocker& b : it.blockers)
      if (b.component != it.owner || b.mount) blocking.push_back(b); // its own screws stay red
  }
  for (SceneItem& it : scene.items) {
    if (it.owner < 0 || it.highlight == Highlight::Selected) continue;
    const bool isMount = it.role == ItemRole::Mount;
    const bool isPart =
        it.role == ItemRole::Component || it.role == ItemRole::Port || it.role == ItemRole::Fastener;
    if (!isMount && !isPart) continue;
    for (const SweepBlocker& b : blocking)
      if (b.component == it.owner && b.mount == isMount) it.highlight = Highlight::Blocking;
  }
  ++scene.revision;
}

void showAccessCorridors(Scene& scene, const std::vector<int>& components) {
  for (SceneItem& it : scene.items)
    if (it.role == ItemRole::Corridor)
      it.visible = std::find(components.begin(), components.end(), it.owner) != components.end();
  ++scene.revision;
}

bool componentBounds(const Scene& scene, int component, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(std::numeric_limits<float>::infinity());
  hi = -lo;
  for (const auto& it : scene.items) {
    if (it.owner != component || (it.role != ItemRole::Component && it.role != ItemRole::Port)) continue;
    glm::vec3 l, h;
    it.bounds(l, h);
    lo = glm::min(lo, l);
    hi = glm::max(hi, h);
  }
  return lo.x <= hi.x;
}

} // namespace mw::ui
