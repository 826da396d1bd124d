#include "ui/scene/part_editor_input.h"

#include "ui/scene/part_scene.h"
#include "ui/state/part_editor.h"

#include <glm/geometric.hpp>

namespace mw::ui {
namespace {

render::Ray rayAt(const AppState& s, const glm::vec2& pos, const Rect& ws) {
  return s.camera.screenRay(pos.x - ws.x, pos.y - ws.y);
}

void setHovered(AppState& s, int item, bool& changed) {
  PartEditorState& e = s.partEditor;
  if (item == e.hovered) return;
  e.hovered = item;
  PartSceneOptions o;
  o.selection = e.selection;
  o.hovered = partItemOf(e.scene, item);
  o.problem = e.problemAt;
  highlightPartScene(o, e.scene);
  changed = true;
}

} // namespace

bool handlePartEditorPointer(AppState& s, WorkspaceInput& in, const PointerState& p, const Rect& ws,
                             const WorkspaceInputOptions& opt) {
  PartEditorState& e = s.partEditor;
  if (!e.open) return false;
  bool changed = false;
  if (in.gesture == Gesture::Handle) {
    float t = 0.0f;
    const glm::vec3 axis = axisVector(e.drag.axis);
    if (p.delta != glm::vec2(0.0f) && axisParameter(rayAt(s, p.pos, ws), e.gizmo.origin, axis, t)) {
      // The widget follows what it moves; measure in the frame of the press.
      updatePartDrag(s, t + glm::dot(e.gizmo.origin - e.drag.startOrigin, axis));
      changed = true;
    }
    if (p.released[0] || !p.down[0]) {
      endPartDrag(s);
      in.gesture = Gesture::None;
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
        updatePartGizmo(s); // screen-sized arrows
        changed = true;
      }
    }
    if (p.released[in.button] || !p.down[in.button]) {
      if (in.button == 0 && in.travel <= opt.clickSlop)
        selectPartItem(s, partItemOf(e.scene, pick(e.scene, rayAt(s, in.pressPos, ws)).item));
      in.gesture = Gesture::None;
      changed = true;
    }
    if (changed) s.requestRedraw(true);
    return changed;
  }
  if (p.captured || !ws.contains(p.pos.x, p.pos.y)) {
    setHovered(s, -1, changed);
    if (changed) s.requestRedraw(true);
    return changed;
  }
  if (p.pressed[0] && !p.shift && e.gizmo.visible) {
    const int axis = pickGizmo(e.gizmo, s.camera, p.pos - glm::vec2(ws.x, ws.y));
    float t = 0.0f;
    if (axis >= 0 && axisParameter(rayAt(s, p.pos, ws), e.gizmo.origin, axisVector(axis), t)) {
      in.gesture = Gesture::Handle;
      e.gizmo.hot = axis;
      beginPartDrag(s, axis, t);
      s.requestRedraw(true);
      return true;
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
    updatePartGizmo(s);
    changed = true;
  }
  if (e.gizmo.visible && p.delta != glm::vec2(0.0f)) {
    const int hot = pickGizmo(e.gizmo, s.camera, p.pos - glm::vec2(ws.x, ws.y));
    if (hot != e.gizmo.hot) {
      e.gizmo.hot = hot;
      changed = true;
    }
  }
  if (p.delta != glm::vec2(0.0f)) setHovered(s, pick(e.scene, rayAt(s, p.pos, ws)).item, changed);
  if (changed) s.requestRedraw(true);
  return changed;
}

} // namespace mw::ui
