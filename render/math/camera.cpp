#include "render/math/camera.h"

#include <glm/geometric.hpp>
#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cmath>

namespace mw::render {

Camera::Camera(const CameraOptions& options)
    : options_(options), yaw_(glm::radians(-60.0f)), pitch_(glm::radians(28.0f)) {}

void Camera::setViewport(float width, float height) {
  viewport_ = glm::vec2(std::max(width, 1.0f), std::max(height, 1.0f));
}

void Camera::setAngles(float yawRadians, float pitchRadians) {
  const float limit = glm::radians(options_.maxPitchDegrees);
  yaw_ = std::remainder(yawRadians, 2.0f * glm::pi<float>());
  pitch_ = std::clamp(pitchRadians, -limit, limit);
}

void Camera::setDistance(float distance) {
  distance_ = std::clamp(distance, options_.minDistance, options_.maxDistance);
}

void Camera::orbit(float dx, float dy) {
  // Dragging right turns the scene right; dragging down shows more of the top (three.js convention).
  setAngles(yaw_ - dx * options_.orbitSpeed, pitch_ + dy * options_.orbitSpeed);
}

void Camera::pan(float dx, float dy) {
  const float s = pixelSizeAtTarget();
  target_ += (-dx * s) * right() + (dy * s) * up();
}

void Camera::zoom(float wheelSteps) {
  setDistance(distance_ * std::pow(1.0f - options_.zoomStep, wheelSteps));
}

void Camera::fitToBounds(const glm::vec3& lo, const glm::vec3& hi) {
  target_ = 0.5f * (lo + hi);
  const float radius = std::max(0.5f * glm::length(hi - lo), 1.0f);
  const float halfY = 0.5f * fovy();
  const float halfX = std::atan(std::tan(halfY) * viewport_.x / viewport_.y);
  setDistance(options_.fitMargin * radius / std::sin(std::min(halfX, halfY)));
}

float Camera::fovy() const { return glm::radians(options_.fovyDegrees); }

glm::vec3 Camera::eye() const { return target_ - distance_ * forward(); }

glm::vec3 Camera::forward() const {
  // The eye sits at (yaw, pitch) on a sphere around the target; forward points back at it.
  const float cp = std::cos(pitch_);
  return -glm::vec3(cp * std::cos(yaw_), cp * std::sin(yaw_), std::sin(pitch_));
}

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0, 0, 1))); }

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target_, up()); }

float Camera::nearPlane() const { return std::max(0.5f, 0.01f * distance_); }

// Far enough for the ground grid's fade-out radius around any target we can reach.
float Camera::farPlane() const { return 50.0f * distance_ + 2000.0f; }

glm::mat4 Camera::projection() const {
  const float aspect = viewport_.x / viewport_.y;
  if (ortho_) {
    const float h = distance_ * std::tan(0.5f * fovy()), w = h * aspect;
    // The clip range reaches behind the eye too: zoomed in, nothing in front of the target is cut.
    return glm::ortho(-w, w, -h, h, -farPlane(), farPlane());
  }
  return glm::perspective(fovy(), aspect, nearPlane(), farPlane());
}

Ray Camera::screenRay(float x, float y) const {
  const glm::mat4 inv = glm::inverse(viewProjection());
  const float nx = 2.0f * x / viewport_.x - 1.0f;
  const float ny = 1.0f - 2.0f * y / viewport_.y;
  glm::vec4 pNear = inv * glm::vec4(nx, ny, -1.0f, 1.0f);
  glm::vec4 pFar = inv * glm::vec4(nx, ny, 1.0f, 1.0f);
  const glm::vec3 a = glm::vec3(pNear) / pNear.w;
  const glm::vec3 b = glm::vec3(pFar) / pFar.w;
  // Perspective: start at the eye, not the near plane, so hits in front of it still count.
  // Orthographic: every ray is parallel; start on the near plane, behind the eye.
  Ray r;
  r.origin = ortho_ ? a : eye();
  r.dir = glm::normalize(b - a);
  return r;
}

glm::vec3 Camera::project(const glm::vec3& world) const {
  const glm::vec4 c = viewProjection() * glm::vec4(world, 1.0f);
  const glm::vec3 ndc = glm::vec3(c) / c.w;
  return glm::vec3((ndc.x + 1.0f) * 0.5f * viewport_.x, (1.0f - ndc.y) * 0.5f * viewport_.y, ndc.z);
}

float Camera::pixelSizeAtTarget() const { return 2.0f * distance_ * std::tan(0.5f * fovy()) / viewport_.y; }

float Camera::pixelSizeAt(const glm::vec3& world) const {
  if (ortho_) return pixelSizeAtTarget();
  const float depth = std::max(1.0f, glm::dot(world - eye(), forward()));
  return 2.0f * depth * std::tan(0.5f * fovy()) / viewport_.y;
}

} // namespace mw::render
