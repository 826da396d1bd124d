// Orbit camera for the workspace: turns around a target point, z up (the device format's world
// frame), perspective or orthographic projection. Pure math (no GL): the UI logic drives it in
// tests.
#pragma once

#include "render/math/ray.h"

#include <glm/mat4x4.hpp>
#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

namespace mw::render {

struct CameraOptions {
  float fovyDegrees = 35.0f;     // vertical field of view; narrow, so boxes keep looking like boxes
  float orbitSpeed = 0.008f;     // radians per pixel of drag
  float zoomStep = 0.12f;        // fraction of the distance per wheel notch
  float minDistance = 5.0f;      // mm: closer than this the near plane cuts the target
  float maxDistance = 2.0e4f;    // mm
  float fitMargin = 1.15f;       // fitToBounds leaves this much air around the bounding sphere
  float maxPitchDegrees = 89.0f; // short of the pole, where the z-up view basis degenerates
};

class Camera {
public:
  explicit Camera(const CameraOptions& options = {});

  // Viewport in pixels (the workspace rectangle); screen coordinates are relative to its top-left.
  void setViewport(float width, float height);
  glm::vec2 viewport() const { return viewport_; }

  // Mouse gestures, in pixels (y down, as windows report it).
  void orbit(float dx, float dy);
  void pan(float dx, float dy); // the point under the cursor follows it (at the target's depth)
  void zoom(float wheelSteps);  // > 0 moves closer
  // Frames the box: target at its centre, distance so its bounding sphere fits the view.
  void fitToBounds(const glm::vec3& lo, const glm::vec3& hi);

  // Orthographic: the view shows the same width as the perspective one does at the target's depth
  // (zooming changes it the same way), and parallel lines stay parallel.
  void setOrthographic(bool on) { ortho_ = on; }
  bool orthographic() const { return ortho_; }

  void setTarget(const glm::vec3& target) { target_ = target; }
  void setAngles(float yawRadians, float pitchRadians);
  void setDistance(float distance);

  glm::vec3 target() const { return target_; }
  float yaw() const { return yaw_; }
  float pitch() const { return pitch_; }
  float distance() const { return distance_; }
  float fovy() const; // radians
  glm::vec3 eye() const;
  glm::vec3 forward() const; // unit, eye towards target
  glm::vec3 right() const;   // unit, screen x
  glm::vec3 up() const;      // unit, screen y

  glm::mat4 view() const;
  glm::mat4 projection() const;
  glm::mat4 viewProjection() const { return projection() * view(); }
  float nearPlane() const;
  float farPlane() const;

  // The ray through a viewport pixel: from the eye (perspective), or from behind everything the
  // view shows along the view direction (orthographic).
  Ray screenRay(float x, float y) const;
  // Viewport pixel of a world point; z is its NDC depth (outside [-1, 1]: clipped).
  glm::vec3 project(const glm::vec3& world) const;
  // World size of one pixel at the target's depth (for pan speed and screen-sized widgets).
  float pixelSizeAtTarget() const;
  // ... at the depth of `world` (the same everywhere when orthographic).
  float pixelSizeAt(const glm::vec3& world) const;

  const CameraOptions& options() const { return options_; }

private:
  CameraOptions options_;
  glm::vec2 viewport_{1.0f, 1.0f};
  glm::vec3 target_{0.0f};
  float yaw_;
  float pitch_;
  float distance_ = 400.0f;
  bool ortho_ = false;
};

} // namespace mw::render
