#include "render/math/ray.h"

#include <glm/geometric.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mw::render {

std::optional<float> hitBox(const Ray& ray, const glm::vec3& lo, const glm::vec3& hi) {
  float t0 = 0.0f;
  float t1 = std::numeric_limits<float>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (std::abs(ray.dir[k]) < 1e-12f) {
      if (ray.origin[k] < lo[k] || ray.origin[k] > hi[k])
        return std::nullopt; // parallel and outside the slab
      continue;
    }
    float inv = 1.0f / ray.dir[k];
    float a = (lo[k] - ray.origin[k]) * inv;
    float b = (hi[k] - ray.origin[k]) * inv;
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

std::optional<float> hitTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
  // Moller-Trumbore.
  const glm::vec3 e1 = b - a, e2 = c - a;
  const glm::vec3 p = glm::cross(ray.dir, e2);
  const float det = glm::dot(e1, p);
  const float scale = glm::length(e1) * glm::length(e2);
  if (std::abs(det) <= 1e-9f * scale || scale == 0.0f) return std::nullopt; // parallel or degenerate
  const float inv = 1.0f / det;
  const glm::vec3 s = ray.origin - a;
  const float u = glm::dot(s, p) * inv;
  if (u < 0.0f || u > 1.0f) return std::nullopt;
  const glm::vec3 q = glm::cross(s, e1);
  const float v = glm::dot(ray.dir, q) * inv;
  if (v < 0.0f || u + v > 1.0f) return std::nullopt;
  const float t = glm::dot(e2, q) * inv;
  if (t < 0.0f) return std::nullopt;
  return t;
}

std::optional<float> hitSphere(const Ray& ray, const glm::vec3& center, float radius) {
  const glm::vec3 oc = ray.origin - center;
  const float b = glm::dot(oc, ray.dir);
  const float c = glm::dot(oc, oc) - radius * radius;
  if (c <= 0.0f) return 0.0f; // inside
  const float h = b * b - c;
  if (h < 0.0f) return std::nullopt;
  const float t = -b - std::sqrt(h);
  if (t < 0.0f) return std::nullopt; // sphere behind the origin
  return t;
}

std::optional<float> hitCapsule(const Ray& ray, const glm::vec3& a, const glm::vec3& b, float radius) {
  // Union of the two end spheres and the finite cylinder: robust for rays parallel to the axis
  // and for zero-length segments, unlike the closed-form capsule test.
  std::optional<float> best;
  auto take = [&](std::optional<float> t) {
    if (t && (!best || *t < *best)) best = t;
  };
  take(hitSphere(ray, a, radius));
  take(hitSphere(ray, b, radius));
  const glm::vec3 axis = b - a;
  const float len2 = glm::dot(axis, axis);
  if (len2 > 1e-12f) {
    const glm::vec3 w = glm::normalize(axis);
    const glm::vec3 oa = ray.origin - a;
    // Components perpendicular to the axis.
    const glm::vec3 d = ray.dir - glm::dot(ray.dir, w) * w;
    const glm::vec3 o = oa - glm::dot(oa, w) * w;
    const float qa = glm::dot(d, d);
    const float qb = glm::dot(o, d);
    const float qc = glm::dot(o, o) - radius * radius;
    if (qa > 1e-12f) {
      const float h = qb * qb - qa * qc;
      if (h >= 0.0f) {
        const float sq = std::sqrt(h);
        for (float t : {(-qb - sq) / qa, (-qb + sq) / qa}) {
          if (t < 0.0f) t = (qc <= 0.0f) ? 0.0f : t; // origin inside the infinite cylinder
          if (t < 0.0f) continue;
          const float y = glm::dot(oa + t * ray.dir, w);
          if (y >= 0.0f && y * y <= len2) {
            take(t);
            break;
          }
        }
      }
    }
  }
  return best;
}

std::optional<float> hitPlane(const Ray& ray, const glm::vec3& n, float offset) {
  const float denom = glm::dot(n, ray.dir);
  if (std::abs(denom) < 1e-9f) return std::nullopt;
  const float t = (offset - glm::dot(n, ray.origin)) / denom;
  if (t < 0.0f) return std::nullopt;
  return t;
}

} // namespace mw::render
