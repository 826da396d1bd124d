#include "ui/scene/scene.h"

#include "core/geometry/convex_hull.h"

#include <glm/common.hpp>
#include <glm/geometric.hpp>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mw::ui {
namespace {

constexpr float kInfF = std::numeric_limits<float>::infinity();

void localBounds(const SceneItem& it, glm::vec3& lo, glm::vec3& hi) {
  switch (it.shape) {
  case ItemShape::Box:
    lo = glm::min(it.a, it.b);
    hi = glm::max(it.a, it.b);
    return;
  case ItemShape::Capsule:
    lo = glm::min(it.a, it.b) - glm::vec3(it.radius);
    hi = glm::max(it.a, it.b) + glm::vec3(it.radius);
    return;
  case ItemShape::Polytope:
  case ItemShape::Mesh:
    lo = glm::vec3(kInfF);
    hi = glm::vec3(-kInfF);
    for (const auto& p : it.vertices) {
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    return;
  }
}

// Ray parameter of the hit in the item's local frame; world t is the same when the transform is
// rigid (rotation + translation), which is all the device model uses. `normal`: of the surface
// there, local frame.
std::optional<float> hitLocal(const SceneItem& it, const render::Ray& local, glm::vec3& normal) {
  switch (it.shape) {
  case ItemShape::Box: {
    const glm::vec3 lo = glm::min(it.a, it.b), hi = glm::max(it.a, it.b);
    auto t = render::hitBox(local, lo, hi);
    if (t) { // the face nearest to the hit point
      const glm::vec3 p = local.at(*t);
      float best = std::numeric_limits<float>::infinity();
      for (int k = 0; k < 3; ++k)
        for (int side = 0; side < 2; ++side) {
          const float d = std::abs(p[k] - (side ? hi[k] : lo[k]));
          if (d < best) {
            best = d;
            normal = glm::vec3(0.0f);
            normal[k] = side ? 1.0f : -1.0f;
          }
        }
    }
    return t;
  }
  case ItemShape::Capsule: {
    auto t = render::hitCapsule(local, it.a, it.b, it.radius);
    if (t) {
      const glm::vec3 p = local.at(*t), ab = it.b - it.a;
      const float l2 = glm::dot(ab, ab);
      const float u = l2 > 0 ? glm::clamp(glm::dot(p - it.a, ab) / l2, 0.0f, 1.0f) : 0.0f;
      const glm::vec3 r = p - (it.a + u * ab);
      normal = glm::length(r) > 1e-6f ? glm::normalize(r) : -local.dir;
    }
    return t;
  }
  case ItemShape::Polytope:
  case ItemShape::Mesh: {
    std::optional<float> best;
    for (const auto& t : it.triangles) {
      const glm::vec3 &a = it.vertices[size_t(t[0])], &b = it.vertices[size_t(t[1])],
                      &c = it.vertices[size_t(t[2])];
      auto h = render::hitTriangle(local, a, b, c);
      if (h && (!best || *h < *best)) {
        best = h;
        normal = glm::cross(b - a, c - a);
      }
    }
    if (best) normal = glm::length(normal) > 0 ? glm::normalize(normal) : -local.dir;
    return best;
  }
  }
  return std::nullopt;
}

} // namespace

SceneItem SceneItem::box(const glm::vec3& lo, const glm::vec3& hi, const glm::vec4& color) {
  SceneItem it;
  it.shape = ItemShape::Box;
  it.a = lo;
  it.b = hi;
  it.color = color;
  return it;
}

SceneItem SceneItem::capsule(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec4& color) {
  MW_ASSERT(radius > 0.0f, "SceneItem::capsule needs a positive radius");
  SceneItem it;
  it.shape = ItemShape::Capsule;
  it.a = a;
  it.b = b;
  it.radius = radius;
  it.color = color;
  return it;
}

SceneItem SceneItem::polytope(std::vector<glm::vec3> vertices, std::vector<std::array<int, 3>> triangles,
                              const glm::vec4& color) {
  for (const auto& t : triangles)
    for (int k : t)
      MW_ASSERT(k >= 0 && size_t(k) < vertices.size(), "SceneItem::polytope: triangle index out of range");
  SceneItem it;
  it.shape = ItemShape::Polytope;
  it.vertices = std::move(vertices);
  it.triangles = std::move(triangles);
  it.color = color;
  return it;
}

SceneItem SceneItem::mesh(std::vector<glm::vec3> vertices, std::vector<std::array<int, 3>> triangles,
                          const glm::vec4& color) {
  SceneItem it = polytope(std::move(vertices), std::move(triangles), color);
  it.shape = ItemShape::Mesh;
  return it;
}

Result<SceneItem> SceneItem::hullOf(const std::vector<Vec3>& points, const glm::vec4& color) {
  auto hull = convexHull(points);
  if (!hull) return hull.status();
  std::vector<glm::vec3> v;
  v.reserve(hull->vertices.size());
  for (const auto& p : hull->vertices) v.push_back(toGlm(p));
  return polytope(std::move(v), hull->triangles, color);
}

void SceneItem::bounds(glm::vec3& lo, glm::vec3& hi) const {
  glm::vec3 l(0.0f), h(0.0f);
  localBounds(*this, l, h);
  lo = glm::vec3(kInfF);
  hi = glm::vec3(-kInfF);
  if (l.x > h.x) return;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 c(i & 1 ? h.x : l.x, i & 2 ? h.y : l.y, i & 4 ? h.z : l.z);
    const glm::vec3 w = glm::vec3(transform * glm::vec4(c, 1.0f));
    lo = glm::min(lo, w);
    hi = glm::max(hi, w);
  }
}

bool Scene::hasEnclosure() const {
  return std::any_of(items.begin(), items.end(), [](const SceneItem& it) {
    return it.role == ItemRole::Enclosure || it.role == ItemRole::Printed;
  });
}

void Scene::clear() {
  items.clear();
  paths.clear();
  ++geometryRevision;
  ++revision;
}

bool Scene::bounds(glm::vec3& lo, glm::vec3& hi) const {
  lo = glm::vec3(kInfF);
  hi = glm::vec3(-kInfF);
  for (const auto& it : items) {
    // Shown on hover or selection and reaching far outside: framing and the grid ignore them.
    if (it.role == ItemRole::Sweep || it.role == ItemRole::Corridor) continue;
    glm::vec3 l, h;
    it.bounds(l, h);
    lo = glm::min(lo, l);
    hi = glm::max(hi, h);
  }
  for (const auto& p : paths)
    for (const auto& q : p.points) {
      lo = glm::min(lo, q);
      hi = glm::max(hi, q);
    }
  return lo.x <= hi.x;
}

float Scene::floorZ() const {
  float z = kInfF;
  for (const auto& it : items) {
    if (it.role == ItemRole::Sweep || it.role == ItemRole::Corridor || it.role == ItemRole::Keepout) continue;
    glm::vec3 l, h;
    it.bounds(l, h);
    z = std::min(z, l.z);
  }
  return z == kInfF ? 0.0f : z;
}

PickHit pick(const Scene& scene, const render::Ray& ray) {
  PickHit opaque, glass;
  for (size_t i = 0; i < scene.items.size(); ++i) {
    const SceneItem& it = scene.items[i];
    if (!it.pickable || !it.visible) continue;
    const glm::mat4 inv = glm::inverse(it.transform);
    render::Ray local;
    local.origin = glm::vec3(inv * glm::vec4(ray.origin, 1.0f));
    local.dir = glm::normalize(glm::vec3(inv * glm::vec4(ray.dir, 0.0f)));
    glm::vec3 n(0.0f, 0.0f, 1.0f);
    auto t = hitLocal(it, local, n);
    if (!t) continue;
    // A keep-out is drawn as a dark solid and picked as one: in front of a part it is what is hit.
    PickHit& best = it.transparent && it.role != ItemRole::Keepout ? glass : opaque;
    if (!best || *t < best.t) {
      best.item = int(i);
      best.t = *t;
      best.point = ray.at(*t);
      glm::vec3 w = glm::normalize(glm::mat3(it.transform) * n);
      if (glm::dot(w, ray.dir) > 0.0f) w = -w; // facing the viewer (a glass wall seen from inside)
      best.normal = w;
    }
  }
  return opaque ? opaque : glass;
}

} // namespace mw::ui
