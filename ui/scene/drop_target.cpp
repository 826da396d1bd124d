#include "ui/scene/drop_target.h"

#include "ui/state/document.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mw::ui {
namespace {

// The ray's parameter range inside the convex inner volume (false: it misses it).
bool clipInner(const Enclosure& e, const render::Ray& r, float& tIn, float& tOut) {
  tIn = 0.0f;
  tOut = std::numeric_limits<float>::infinity();
  for (size_t k = 0; k < e.faces().size(); ++k) {
    const Vec3& n = e.faces()[k].normal;
    const float nd = float(n.x()) * r.dir.x + float(n.y()) * r.dir.y + float(n.z()) * r.dir.z;
    const float no = float(n.x()) * r.origin.x + float(n.y()) * r.origin.y + float(n.z()) * r.origin.z;
    const float off = float(e.innerOffset(k));
    if (std::abs(nd) < 1e-9f) {
      if (no > off) return false; // parallel and outside
      continue;
    }
    const float t = (off - no) / nd;
    if (nd < 0)
      tIn = std::max(tIn, t); // entering
    else
      tOut = std::min(tOut, t); // leaving
  }
  return tIn <= tOut && std::isfinite(tOut);
}

} // namespace

DropTarget dropTarget(const AppState& s, const render::Ray& ray) {
  DropTarget out;
  if (!s.document || !s.document->device) {
    const float z = s.camera.target().z;
    const float t = std::abs(ray.dir.z) > 1e-4f ? (z - ray.origin.z) / ray.dir.z : -1.0f;
    out.point = t > 0 ? ray.at(t) : s.camera.target();
    return out;
  }
  const Enclosure& enc = s.document->device->enclosure;
  const float floorZ = float(innerBounds(enc).lo.z());
  float tIn = 0, tOut = 0;
  const bool inside = clipInner(enc, ray, tIn, tOut);
  // The nearest opaque part hit within the inner volume (the glass is not a target).
  const PickHit hit = pick(s.scene, ray);
  if (hit && !s.scene.items[size_t(hit.item)].transparent && (!inside || hit.t <= tOut + 1e-3f)) {
    const SceneItem& it = s.scene.items[size_t(hit.item)];
    out.part = it.owner;
    if (hit.normal.z > 0.5f) { // a top face: rest on it
      out.point = hit.point;
      out.onPart = true;
    } else {
      out.point = glm::vec3(hit.point.x, hit.point.y, floorZ);
    }
    return out;
  }
  if (inside) {
    const glm::vec3 p = ray.at(tOut);
    out.point = glm::vec3(p.x, p.y, floorZ);
    return out;
  }
  const float t = std::abs(ray.dir.z) > 1e-4f ? (floorZ - ray.origin.z) / ray.dir.z : -1.0f;
  out.point = t > 0 ? ray.at(t) : glm::vec3(s.camera.target().x, s.camera.target().y, floorZ);
  out.point.z = floorZ;
  return out;
}

} // namespace mw::ui
