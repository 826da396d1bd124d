// Rays and the hit tests used for picking. Pure math (no GL), so the UI logic can pick in tests.
#pragma once

#include <glm/vec3.hpp>

#include <optional>

namespace mw::render {

struct Ray {
  glm::vec3 origin{0.0f};
  glm::vec3 dir{0.0f, 0.0f, -1.0f}; // unit length

  glm::vec3 at(float t) const { return origin + t * dir; }
};

// Each returns the ray parameter of the first hit with t >= 0 (0 when the origin is inside),
// or nothing.
std::optional<float> hitBox(const Ray& ray, const glm::vec3& lo, const glm::vec3& hi);
// Two-sided (picking must not depend on winding).
std::optional<float> hitTriangle(const Ray& ray, const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);
// The capsule around segment a-b; a == b gives a sphere.
std::optional<float> hitCapsule(const Ray& ray, const glm::vec3& a, const glm::vec3& b, float radius);
std::optional<float> hitSphere(const Ray& ray, const glm::vec3& center, float radius);
// The plane n . x = offset (n unit), from either side.
std::optional<float> hitPlane(const Ray& ray, const glm::vec3& n, float offset);

} // namespace mw::render
