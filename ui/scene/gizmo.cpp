#include "ui/scene/gizmo.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mw::ui {

glm::vec3 axisVector(int axis) {
  glm::vec3 v(0.0f);
  v[axis] = 1.0f;
  return v;
}

glm::vec3 Gizmo::tip(int axis) const { return origin + length * axisVector(axis); }

std::vector<glm::vec3> Gizmo::ring(int axis, int n) const {
  const glm::vec3 u = axisVector((axis + 1) % 3), v = axisVector((axis + 2) % 3);
  const float r = 0.8f * length;
  std::vector<glm::vec3> pts;
  for (int i = 0; i <= n; ++i) {
    const float a = 2.0f * 3.14159265f * float(i) / float(n);
    pts.push_back(origin + r * (std::cos(a) * u + std::sin(a) * v));
  }
  return pts;
}

glm::vec3 Gizmo::faceCentre(int face) const {
  glm::vec3 c = 0.5f * (boxLo + boxHi);
  const int axis = face / 2;
  c[axis] = face % 2 ? boxHi[axis] : boxLo[axis];
  return c;
}

int pickFaceHandle(const Gizmo& g, const render::Camera& cam, const glm::vec2& px, const GizmoOptions& opt) {
  if (!g.visible || g.keepout < 0) return -1;
  int best = -1;
  float bestD = 0.0f, bestDepth = 0.0f;
  for (int f = 0; f < 6; ++f) {
    const glm::vec3 q = cam.project(g.faceCentre(f));
    const float d = std::max(std::abs(px.x - q.x), std::abs(px.y - q.y)); // a square handle
    if (d > opt.facePixels + 2.0f) continue;
    // Two handles under the pointer (faces seen edge-on): the nearer one to the viewer.
    if (best < 0 || d < bestD - 1.0f || (d <= bestD + 1.0f && q.z < bestDepth)) {
      best = f;
      bestD = d;
      bestDepth = q.z;
    }
  }
  return best;
}

Gizmo makeGizmo(const render::Camera& cam, GizmoKind kind, int component, const glm::vec3& origin,
                const GizmoOptions& opt) {
  Gizmo g;
  g.visible = true;
  g.kind = kind;
  g.component = component;
  g.origin = origin;
  g.length = opt.arrowPixels * cam.pixelSizeAt(origin);
  return g;
}

float segmentDistance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
  const glm::vec2 ab = b - a;
  const float l2 = glm::dot(ab, ab);
  const float t = l2 > 0 ? glm::clamp(glm::dot(p - a, ab) / l2, 0.0f, 1.0f) : 0.0f;
  return glm::length(p - (a + t * ab));
}

int pickGizmo(const Gizmo& g, const render::Camera& cam, const glm::vec2& px, const GizmoOptions& opt) {
  if (!g.visible) return -1;
  int best = -1;
  float bestD = opt.pickPixels;
  for (int axis = 0; axis < 3; ++axis) {
    float d = std::numeric_limits<float>::infinity();
    if (g.kind == GizmoKind::Translate) {
      if (g.locked[size_t(axis)]) continue;
      const glm::vec3 a = cam.project(g.origin), b = cam.project(g.tip(axis));
      d = segmentDistance(px, glm::vec2(a), glm::vec2(b));
    } else {
      const auto pts = g.ring(axis, 48);
      for (size_t i = 1; i < pts.size(); ++i)
        d = std::min(d,
                     segmentDistance(px, glm::vec2(cam.project(pts[i - 1])), glm::vec2(cam.project(pts[i]))));
    }
    if (d < bestD) {
      bestD = d;
      best = axis;
    }
  }
  return best;
}

bool axisParameter(const render::Ray& ray, const glm::vec3& origin, const glm::vec3& axis, float& t) {
  // Closest points of two lines: origin + t axis and ray.origin + s ray.dir.
  const glm::vec3 w = origin - ray.origin;
  const float a = glm::dot(axis, axis), b = glm::dot(axis, ray.dir), c = glm::dot(ray.dir, ray.dir);
  const float d = glm::dot(axis, w), e = glm::dot(ray.dir, w);
  const float den = a * c - b * b;
  if (std::abs(den) < 1e-6f * a * c) return false;
  t = (b * e - c * d) / den;
  return true;
}

} // namespace mw::ui
