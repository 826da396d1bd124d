// The translate and rotate widgets drawn on the selected component (there is no gizmo library in
// Debian): three axis arrows (translate) or three rings (rotate, a click turns a quarter turn about
// that axis, snapped to the allowed set). Pure math over the camera: picking and dragging are
// tested without a display; the view draws the handles this computes. On a selected keep-out the
// arrows move it and six face handles resize it (a face moves, the opposite one stays).
#pragma once

#include "render/math/camera.h"

#include <glm/vec2.hpp>
#include <glm/vec3.hpp>

#include <array>
#include <vector>

namespace mw::ui {

enum class GizmoKind { Translate, Rotate };

struct Gizmo {
  bool visible = false;
  GizmoKind kind = GizmoKind::Translate;
  int component = -1;
  glm::vec3 origin{0.0f};                            // world: the centre of the component's boxes
  float length = 40.0f;                              // world length of an arrow (about 90 px on screen)
  std::array<bool, 3> locked{{false, false, false}}; // per axis: drawn grey, not draggable
  int hot = -1;     // axis under the pointer or being dragged; on a keep-out 3 + face (faceHandle)
  int keepout = -1; // >= 0: on this keep-out (component -1), with face handles
  glm::vec3 boxLo{0.0f}, boxHi{0.0f}; // the keep-out's bounds (world)

  glm::vec3 tip(int axis) const;
  // A ring of `n` points around `axis` (Rotate).
  std::vector<glm::vec3> ring(int axis, int n = 48) const;
  // Face handle `face` (0..5: axis face / 2, the high face when odd) of a keep-out: the centre of
  // that face of boxLo..boxHi.
  glm::vec3 faceCentre(int face) const;
};

struct GizmoOptions {
  float arrowPixels = 90.0f; // on-screen arrow length
  float pickPixels = 9.0f;   // how close the pointer must be to a handle
  float facePixels = 7.0f;   // half size of a keep-out's square face handle on screen
};

// A gizmo at `origin` sized for the camera.
Gizmo makeGizmo(const render::Camera& camera, GizmoKind kind, int component, const glm::vec3& origin,
                const GizmoOptions& opt = {});

// Axis under a viewport pixel, or -1 (locked axes are skipped for Translate).
int pickGizmo(const Gizmo& g, const render::Camera& camera, const glm::vec2& viewportPx,
              const GizmoOptions& opt = {});

// Face handle (0..5) of a keep-out gizmo under a viewport pixel, or -1. Checked before the
// arrows: a face handle is small and an arrow may pass over it.
int pickFaceHandle(const Gizmo& g, const render::Camera& camera, const glm::vec2& viewportPx,
                   const GizmoOptions& opt = {});

// Parameter along the line origin + t * axis closest to the ray (for dragging an arrow); false when
// the ray is nearly parallel to the axis.
bool axisParameter(const render::Ray& ray, const glm::vec3& origin, const glm::vec3& axis, float& t);

// Pixel distance from p to segment ab.
float segmentDistance(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b);

glm::vec3 axisVector(int axis);

} // namespace mw::ui
