#include "ui/scene/workspace_input.h"

#include "ui/state/controller.h"

#include <glm/geometric.hpp>

#include <algorithm>

namespace mw::ui {
namespace {

render::Ray rayAt(const AppState& s, const glm::vec2& pos, const Rect& ws) {
  return s.camera.screenRay(pos.x - ws.x, pos.y - ws.y);
}

void clickSelect(AppState& s, const PickHit& hit, bool additive) {
  int owner = -1;
  if (hit) {
    const SceneItem& it = s.scene.items[size_t(hit.item)];
    if (it.role == ItemRole::Keepout && !additive) {
      selectKeepout(s, it.sub);
      return;
    }
    if (it.role != ItemRole::Enclosure && it.role != ItemRole::Keepout) owner = it.owner;
  }
  if (owner < 0 && additive) return;
  selectComponent(s, owner, additive);
}

void clickMeasure(AppState& s, const PickHit& hit) {
  if (!addMeasurePoint(s.measure, hit)) {
    s.setStatus("Measure: click on a part or a wall");
    return;
  }
  s.setStatus(s.measure.complete() ? "Distance: " + s.measure.text() : "Measure: click the second point");
}

} // namespace

bool handlePointer(AppState& s, WorkspaceInput& in, const PointerState& p, const Rect& ws,
                   const WorkspaceInputOptions& opt) {
  bool changed = false;
  // A gesture in progress keeps the mouse even over a panel: ImGui does not claim drags that began
  // outside its windows, so `captured` stays false for them.
  if (in.gesture == Gesture::Handle) {
    float t = 0.0f;
    const glm::vec3 axis = axisVector(in.drag.axis);
    if (p.delta != glm::vec2(0.0f) && axisParameter(rayAt(s, p.pos, ws), s.gizmo.origin, axis, t)) {
      // The gizmo follows the part; measure from where the press was, in a fixed frame.
      updateHandleDrag(s, in.drag, t + glm::dot(s.gizmo.origin - in.dragOrigin, axis), 0.5f,
                       s.view.snap && !p.alt);
      changed = true;
    }
    if (p.released[0] || !p.down[0]) {
      endHandleDrag(s, in.drag);
      in.gesture = Gesture::None;
      s.gizmo.hot = -1;
      changed = true;
    }
    if (changed) s.requestRedraw(true);
    return changed;
  }
  if (in.gesture == Gesture::KeepoutHandle) {
    float t = 0.0f;
    // Measured along the handle's axis through where it was at the press: a fixed frame.
    if (p.delta != glm::vec2(0.0f) &&
        axisParameter(rayAt(s, p.pos, ws), in.dragOrigin, axisVector(in.keepoutDrag.axis), t)) {
      updateKeepoutDrag(s, in.keepoutDrag, t, 0.5f);
      changed = true;
    }
    if (p.released[0] || !p.down[0]) {
      endKeepoutDrag(s, in.keepoutDrag);
      in.gesture = Gesture::None;
      s.gizmo.hot = -1;
      changed = true;
    }
    if (changed) s.requestRedraw(true);
    return changed;
  }
  if (in.gesture != Gesture::None) {
    if (p.delta != glm::vec2(0.0f)) {
      in.travel += glm::length(p.delta);
      if (in.travel > opt.clickSlop) {
        if (in.gesture == Gesture::Orbit)
          s.camera.orbit(p.delta.x, p.delta.y);
        else
          s.camera.pan(p.delta.x, p.delta.y);
        updateGizmo(s); // screen-sized handles
        changed = true;
      }
    }
    if (p.released[in.button] || !p.down[in.button]) {
      if (in.button == 0 && in.travel <= opt.clickSlop && !s.anim.active) {
        const PickHit hit = pick(s.scene, rayAt(s, in.pressPos, ws));
        if (s.tool == Tool::Measure)
          clickMeasure(s, hit);
        else
          clickSelect(s, hit, in.shift);
        changed = true;
      }
      in.gesture = Gesture::None;
    }
    if (changed) s.requestRedraw(true);
    return changed;
  }

  if (p.captured || !ws.contains(p.pos.x, p.pos.y)) {
    if (s.hoveredItem != -1) { // the pointer left the workspace: drop the hover glow
      s.hoveredItem = -1;
      refreshHighlights(s);
      s.requestRedraw(true);
      return true;
    }
    return false;
  }

  if (p.pressed[0] && !p.shift && s.gizmo.visible && s.gizmo.keepout >= 0) {
    // A keep-out: a face handle resizes it (the opposite face stays), an arrow moves it.
    const glm::vec2 px = p.pos - glm::vec2(ws.x, ws.y);
    const int face = pickFaceHandle(s.gizmo, s.camera, px);
    const int axis = face >= 0 ? face / 2 : pickGizmo(s.gizmo, s.camera, px);
    const glm::vec3 at = face >= 0 ? s.gizmo.faceCentre(face) : s.gizmo.origin;
    float t = 0.0f;
    if (axis >= 0 && axisParameter(rayAt(s, p.pos, ws), at, axisVector(axis), t)) {
      in.gesture = Gesture::KeepoutHandle;
      in.dragOrigin = at;
      s.gizmo.hot = face >= 0 ? 3 + face : axis;
      beginKeepoutDrag(s, in.keepoutDrag, s.gizmo.keepout, axis, face >= 0 ? face % 2 : -1, t);
      s.requestRedraw(true);
      return true;
    }
  }
  if (p.pressed[0] && !p.shift && s.gizmo.visible && s.gizmo.keepout < 0) {
    const int axis = pickGizmo(s.gizmo, s.camera, p.pos - glm::vec2(ws.x, ws.y));
    if (axis >= 0) {
      if (s.gizmo.kind == GizmoKind::Rotate) {
        rotateAbout(s, s.gizmo.component, axis, 1);
        s.requestRedraw(true);
        return true;
      }
      float t = 0.0f;
      if (axisParameter(rayAt(s, p.pos, ws), s.gizmo.origin, axisVector(axis), t)) {
        in.gesture = Gesture::Handle;
        in.dragOrigin = s.gizmo.origin;
        s.gizmo.hot = axis;
        beginHandleDrag(s, in.drag, s.gizmo.component, axis, t);
        s.requestRedraw(true);
        return true;
      }
    }
  }
  for (int b = 0; b < 3; ++b) {
    if (!p.pressed[b]) continue;
    in.button = b;
    in.shift = p.shift;
    in.gesture = (b == 0 && !p.shift) ? Gesture::Orbit : Gesture::Pan;
    in.pressPos = p.pos;
    in.travel = 0.0f;
    break;
  }
  if (p.wheel != 0.0f) {
    s.camera.zoom(p.wheel);
    updateGizmo(s);
    changed = true;
  }
  if (s.gizmo.visible && p.delta != glm::vec2(0.0f)) {
    const glm::vec2 px = p.pos - glm::vec2(ws.x, ws.y);
    const int face = pickFaceHandle(s.gizmo, s.camera, px);
    const int hot = face >= 0 ? 3 + face : pickGizmo(s.gizmo, s.camera, px);
    if (hot != s.gizmo.hot) {
      s.gizmo.hot = hot;
      changed = true;
    }
  }
  if (p.delta != glm::vec2(0.0f) || in.gesture != Gesture::None) {
    const PickHit hit = pick(s.scene, rayAt(s, p.pos, ws));
    const int hovered = hit ? hit.item : -1;
    if (hovered != s.hoveredItem) {
      s.hoveredItem = hovered;
      refreshHighlights(s);
      changed = true;
    }
  }
  if (changed) s.requestRedraw(true);
  return changed;
}

} // namespace mw::ui
