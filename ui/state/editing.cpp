#include "ui/state/editing.h"

#include "core/model/rotation.h"
#include "ui/jobs/jobs.h"
#include "ui/scene/scene_builder.h"
#include "ui/state/controller.h"
#include "ui/state/enclosure_edit.h"
#include "ui/state/snapping.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace mw::ui {
namespace {

bool validComponent(const AppState& s, int c) {
  return s.document && s.document->device && c >= 0 && c < s.document->componentCount() &&
         size_t(c) < s.document->state.components.size();
}

Vec3 localCentre(const Component& c, int rotation) {
  const Aabb b = axisRotation(rotation).apply(c.insideBounds());
  return 0.5 * (b.lo + b.hi);
}

// A quarter turn about world axis k as a matrix.
Mat3 quarterTurn(int axis, int turns) {
  Mat3 m = Mat3::Identity();
  const int a = (axis + 1) % 3, b = (axis + 2) % 3;
  turns = ((turns % 4) + 4) % 4;
  for (int i = 0; i < turns; ++i) {
    Mat3 r = Mat3::Identity();
    r(a, a) = 0;
    r(a, b) = -1;
    r(b, a) = 1;
    r(b, b) = 0;
    m = r * m;
  }
  return m;
}

void rebuildScene(AppState& s, const Design& design) {
  const Document& d = *s.document;
  SceneBuildOptions o;
  o.paths = s.view.paths;
  o.enclosure = s.view.enclosure;
  // The check's blocked insertions, when it judged this very design (not while a drag waits for
  // its check, nor for the optimizer's previews).
  if (!s.checkPending && s.automatic != AutoState::Running) o.report = &s.analysis.report;
  buildScene(*d.device, design, s.scene, o);
  if (s.preview.active) addExportPreview(*d.device, s.preview.bodies, s.preview.showParts, s.scene);
  s.timeline = buildTimeline(*d.device, design);
  if (s.anim.active)
    poseScene(s.scene, *d.device, design, s.timeline, s.anim.time, s.anim.explode);
  else if (s.anim.explode > 0)
    poseScene(s.scene, *d.device, design, s.timeline, s.timeline.duration, s.anim.explode);
}

} // namespace

std::string componentLabel(const Document& doc, int c) {
  if (!doc.device || c < 0 || c >= doc.componentCount()) return "part";
  const Component& comp = doc.device->components[size_t(c)];
  return comp.name.empty() ? comp.id : comp.name;
}

std::vector<int> sweepsShown(const AppState& s) {
  std::vector<int> out;
  if (!s.view.sweeps || !s.document || s.checkPending || s.automatic == AutoState::Running || s.anim.active ||
      s.anim.explode > 0 || s.preview.active)
    return out;
  out = s.selection.components;
  if (s.hoveredItem >= 0 && size_t(s.hoveredItem) < s.scene.items.size()) {
    const SceneItem& it = s.scene.items[size_t(s.hoveredItem)];
    if (it.owner >= 0 && it.role != ItemRole::Enclosure && it.role != ItemRole::Sweep &&
        it.role != ItemRole::Corridor)
      out.push_back(it.owner);
  }
  return out;
}

void refreshHighlights(AppState& s) {
  std::vector<int> costly = s.runner.active() ? s.runner.status().stalled : std::vector<int>{};
  applyHighlights(s.scene, s.selection, s.hoveredItem, s.infeasibleComponents, costly, loosePartsShown(s));
  showCollidingSweeps(s.scene, sweepsShown(s));
  // The selected parts' access corridors, on the final layout only (not in the animation, the
  // export preview or while the optimizer moves parts).
  const bool still =
      !s.anim.active && s.anim.explode <= 0 && !s.preview.active && s.automatic != AutoState::Running;
  showAccessCorridors(s.scene, still ? s.selection.components : std::vector<int>{});
  s.requestRedraw(true);
}

void rebuildView(AppState& s) {
  if (!s.document || !s.document->device) return;
  rebuildScene(s, s.analysis.design);
  updateGizmo(s);
  refreshHighlights(s);
}

void documentChanged(AppState& s, bool check) {
  s.hoveredItem = -1;
  ++s.revision;
  s.preview.active = false; // the exported bodies no longer match
  if (!s.document || !s.document->device) {
    s.analysis = Analysis{};
    s.infeasibleComponents.clear();
    s.scene.clear();
    s.timeline = AssemblyTimeline{};
    updateGizmo(s);
    refreshHighlights(s);
    return;
  }
  s.document->syncFlags();
  // Drop selections of parts that no longer exist.
  auto& sel = s.selection.components;
  sel.erase(std::remove_if(sel.begin(), sel.end(), [&](int c) { return c >= s.document->componentCount(); }),
            sel.end());
  if (s.selection.keepout >= int(s.document->device->enclosure.keepouts().size())) s.selection.keepout = -1;
  if (check) {
    s.analysis = analyze(*s.document);
    s.infeasibleComponents = s.analysis.conflicts;
    s.checkPending = false;
  } else {
    s.analysis.design = realizeDesign(*s.document->device, s.document->state);
    s.checkPending = true;
  }
  rebuildScene(s, s.analysis.design);
  updateGizmo(s);
  refreshHighlights(s);
}

void showPreview(AppState& s, const DesignState& preview) {
  if (!s.document || !s.document->device ||
      preview.components.size() != s.document->device->components.size())
    return;
  const Design d = realizeDesign(*s.document->device, preview);
  s.analysis.design = d;
  s.infeasibleComponents.clear(); // the optimizer's cost, not the checker, judges a running design
  rebuildScene(s, d);
  s.gizmo.visible = false;
  refreshHighlights(s);
}

void commitEdit(AppState& s, const std::string& label, const std::function<void(Document&)>& edit) {
  if (!s.document) return;
  s.history.record(label, *s.document);
  edit(*s.document);
  s.document->dirty = true;
  documentChanged(s);
}

void setPosition(AppState& s, int c, const Vec3& p, bool record) {
  if (!validComponent(s, c)) return;
  auto apply = [&](Document& d) {
    ComponentState& cs = d.state.components[size_t(c)];
    cs.position = p;
    applyLocks(*d.device, c, cs);
  };
  if (record) {
    commitEdit(s, "Move " + componentLabel(*s.document, c), apply);
  } else {
    apply(*s.document);
    s.document->dirty = true;
    documentChanged(s, false);
  }
}

bool setRotation(AppState& s, int c, int r) {
  if (!validComponent(s, c)) return false;
  const Component& comp = s.document->device->components[size_t(c)];
  if (comp.lock.rotation) {
    s.setStatus(componentLabel(*s.document, c) + ": the rotation is locked");
    return false;
  }
  if (!isAllowed(comp.rotations, r)) {
    s.setStatus(componentLabel(*s.document, c) +
                " may not turn that way (allowed: " + rotationSetName(comp.rotations) + ")");
    return false;
  }
  const ComponentState& cur = s.document->state.components[size_t(c)];
  const Vec3 centre = cur.position + localCentre(comp, cur.rotation);
  const Vec3 pos = centre - localCentre(comp, r);
  commitEdit(s, "Rotate " + componentLabel(*s.document, c), [&](Document& d) {
    ComponentState& cs = d.state.components[size_t(c)];
    cs.rotation = r;
    cs.position = pos;
    applyLocks(*d.device, c, cs);
  });
  s.setStatus("Turned " + componentLabel(*s.document, c) + " to rotation #" + std::to_string(r));
  return true;
}

bool rotateAbout(AppState& s, int c, int axis, int turns) {
  if (!validComponent(s, c)) return false;
  const Component& comp = s.document->device->components[size_t(c)];
  const Mat3 cur = axisRotation(s.document->state.components[size_t(c)].rotation).matrix();
  for (int k = 0; k < 3; ++k) { // the requested turn, else the next quarter turns in that sense
    const int q = turns + k * (turns >= 0 ? 1 : -1);
    const int r = axisRotationIndex(quarterTurn(axis, q) * cur);
    if (r >= 0 && isAllowed(comp.rotations, r) && !comp.lock.rotation) {
      if (!setRotation(s, c, r)) return false;
      static const char* axisNames[] = {"x", "y", "z"};
      s.setStatus("Turned " + componentLabel(*s.document, c) + " " + std::to_string(90 * std::abs(q)) +
                  " degrees about " + axisNames[axis] + " (rotation #" + std::to_string(r) + ")");
      return true;
    }
  }
  static const char* names[] = {"x", "y", "z"};
  s.setStatus(componentLabel(*s.document, c) +
              (comp.lock.rotation ? ": the rotation is locked"
                                  : std::string(" only turns within its allowed set (") +
                                        rotationSetName(comp.rotations) + "), not about " + names[axis]));
  return false;
}

void setLock(AppState& s, int c, int dof, bool locked) {
  if (!validComponent(s, c) || dof < 0 || dof > 3) return;
  static const char* names[] = {"x", "y", "z", "rotation"};
  commitEdit(s,
             std::string(locked ? "Lock " : "Unlock ") + names[dof] + " of " + componentLabel(*s.document, c),
             [&](Document& d) {
               auto dev = std::make_shared<Device>(*d.device);
               Component& comp = dev->components[size_t(c)];
               const ComponentState& cs = d.state.components[size_t(c)];
               std::optional<double> v;
               if (locked && dof < 3) v = cs.position[dof];
               switch (dof) {
               case 0:
                 comp.lock.x = v;
                 break;
               case 1:
                 comp.lock.y = v;
                 break;
               case 2:
                 comp.lock.z = v;
                 break;
               default:
                 comp.lock.rotation = locked ? std::optional<int>(cs.rotation) : std::nullopt;
                 break;
               }
               d.device = std::move(dev);
             });
}

void setApproach(AppState& s, int c, double alpha, double beta) {
  if (!validComponent(s, c)) return;
  commitEdit(s, "Change how " + componentLabel(*s.document, c) + " goes in", [&](Document& d) {
    d.state.components[size_t(c)].alpha = alpha;
    d.state.components[size_t(c)].beta = beta;
  });
}

void setApproachFromLid(AppState& s, int c, int face) {
  if (!validComponent(s, c)) return;
  const auto& faces = s.document->device->enclosure.faces();
  if (face < 0 || size_t(face) >= faces.size()) return;
  double a = 0, b = 0;
  approachAngles(-faces[size_t(face)].normal, a, b);
  setApproach(s, c, a, b);
}

void moveInOrder(AppState& s, int from, int to) {
  if (!s.document) return;
  auto& order = s.document->state.order;
  if (from < 0 || to < 0 || size_t(from) >= order.size() || size_t(to) >= order.size() || from == to) return;
  const int comp = order[size_t(from)];
  commitEdit(s, "Reorder " + componentLabel(*s.document, comp), [&](Document& d) {
    auto& o = d.state.order;
    o.erase(o.begin() + from);
    o.insert(o.begin() + to, comp);
  });
}

void removeComponent(AppState& s, int c) {
  if (!validComponent(s, c)) return;
  s.selection.clear();
  commitEdit(s, "Remove " + componentLabel(*s.document, c), [&](Document& d) {
    auto dev = std::make_shared<Device>(*d.device);
    dev->components.erase(dev->components.begin() + c);
    d.state.components.erase(d.state.components.begin() + c);
    std::vector<int> order;
    for (int k : d.state.order)
      if (k != c) order.push_back(k > c ? k - 1 : k);
    d.state.order = order;
    d.device = std::move(dev);
    d.syncFlags();
  });
}

void removeComponents(AppState& s, std::vector<int> cs) {
  cs.erase(std::remove_if(cs.begin(), cs.end(), [&](int c) { return !validComponent(s, c); }), cs.end());
  std::sort(cs.begin(), cs.end());
  cs.erase(std::unique(cs.begin(), cs.end()), cs.end());
  if (cs.empty()) return;
  if (cs.size() == 1) {
    const std::string name = componentLabel(*s.document, cs.front());
    removeComponent(s, cs.front());
    s.setStatus("Removed " + name + " (Ctrl+Z brings it back)");
    return;
  }
  const std::string label = "Remove " + std::to_string(cs.size()) + " parts";
  s.selection.clear();
  commitEdit(s, label, [&](Document& d) {
    auto dev = std::make_shared<Device>(*d.device);
    std::vector<int> newIndex(dev->components.size(), -1);
    std::vector<Component> keep;
    std::vector<ComponentState> keepState;
    for (size_t i = 0; i < dev->components.size(); ++i) {
      if (std::binary_search(cs.begin(), cs.end(), int(i))) continue;
      newIndex[i] = int(keep.size());
      keep.push_back(dev->components[i]);
      keepState.push_back(d.state.components[i]);
    }
    std::vector<int> order;
    for (int k : d.state.order)
      if (k >= 0 && size_t(k) < newIndex.size() && newIndex[size_t(k)] >= 0)
        order.push_back(newIndex[size_t(k)]);
    dev->components = std::move(keep);
    d.state.components = std::move(keepState);
    d.state.order = std::move(order);
    d.device = std::move(dev);
    d.syncFlags();
  });
  s.setStatus("Removed " + std::to_string(cs.size()) + " parts (Ctrl+Z brings them back)");
}

namespace {

std::vector<ClipboardPart> partsOf(const AppState& s, std::vector<int> cs) {
  std::sort(cs.begin(), cs.end());
  std::vector<ClipboardPart> out;
  for (int c : cs)
    if (validComponent(s, c))
      out.push_back(
          ClipboardPart{s.document->device->components[size_t(c)], s.document->state.components[size_t(c)]});
  return out;
}

// Beside the group along +x, -x, +y or -y (the first where it fits inside), else a small step.
Vec3 pasteOffset(const Device& dev, const std::vector<ClipboardPart>& parts) {
  Aabb group;
  group.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
  group.hi = -group.lo;
  for (const ClipboardPart& p : parts) {
    const Aabb b = axisRotation(p.state.rotation).apply(p.component.insideBounds());
    group.lo = group.lo.cwiseMin(b.lo + p.state.position);
    group.hi = group.hi.cwiseMax(b.hi + p.state.position);
  }
  const Aabb inner = innerBounds(dev.enclosure);
  const double gap = 4.0;
  const Vec3 size = group.hi - group.lo;
  for (const Vec3& off : {Vec3(size.x() + gap, 0, 0), Vec3(-size.x() - gap, 0, 0), Vec3(0, size.y() + gap, 0),
                          Vec3(0, -size.y() - gap, 0)}) {
    const Vec3 lo = group.lo + off, hi = group.hi + off;
    if ((lo.array() >= inner.lo.array()).all() && (hi.array() <= inner.hi.array()).all()) return off;
  }
  return Vec3(10, 10, 0);
}

void pasteParts(AppState& s, const std::vector<ClipboardPart>& parts, const std::string& verb) {
  if (!s.document || !s.document->device || parts.empty()) return;
  const Vec3 off = pasteOffset(*s.document->device, parts);
  std::vector<Component> comps;
  std::vector<ComponentState> states;
  for (const ClipboardPart& p : parts) {
    comps.push_back(p.component);
    states.push_back(p.state);
  }
  std::vector<int> added;
  Status failed = Status::ok();
  const std::string label =
      verb + " " +
      (parts.size() == 1 ? (parts[0].component.name.empty() ? parts[0].component.id : parts[0].component.name)
                         : std::to_string(parts.size()) + " parts");
  commitEdit(s, label, [&](Document& d) {
    auto r = addComponentCopies(d, comps, states, off);
    if (r)
      added = r.value();
    else
      failed = r.status();
  });
  if (!failed) {
    s.setStatus(failed.message(), true);
    return;
  }
  s.selection.clear();
  s.selection.components = added;
  updateGizmo(s);
  refreshHighlights(s);
  s.setStatus(label + (s.analysis.valid ? "" : "  (red parts are in conflict: move the copies)"));
}

} // namespace

void copySelection(AppState& s) {
  s.clipboard = partsOf(s, s.selection.components);
  s.setStatus("Copied " + std::to_string(s.clipboard.size()) +
              (s.clipboard.size() == 1 ? " part" : " parts"));
}

void pasteClipboard(AppState& s) { pasteParts(s, s.clipboard, "Paste"); }

void duplicateSelection(AppState& s) { pasteParts(s, partsOf(s, s.selection.components), "Duplicate"); }

void selectAll(AppState& s) {
  s.selection.clear();
  for (int c = 0; s.document && c < s.document->componentCount(); ++c) s.selection.components.push_back(c);
  updateGizmo(s);
  refreshHighlights(s);
  s.setStatus("Selected " + std::to_string(s.selection.components.size()) + " parts");
}

void selectComponent(AppState& s, int c, bool additive) {
  if (!additive) s.selection.clear();
  s.selection.keepout = -1; // parts or a keep-out, not both
  if (c >= 0) {
    auto& v = s.selection.components;
    auto it = std::find(v.begin(), v.end(), c);
    if (it == v.end())
      v.push_back(c);
    else if (additive)
      v.erase(it);
  }
  updateGizmo(s);
  refreshHighlights(s);
}

int selectedComponent(const AppState& s) {
  return s.selection.components.size() == 1 ? s.selection.components.front() : -1;
}

void updateGizmo(AppState& s) {
  const int c = selectedComponent(s);
  const int hot = s.gizmo.hot;
  s.gizmo = Gizmo{};
  const int k = s.selection.keepout;
  if (k >= 0 && s.document && s.document->device &&
      size_t(k) < s.document->device->enclosure.keepouts().size() && !s.runner.running() && !s.anim.active &&
      s.tool != Tool::Measure) {
    // A keep-out: arrows that move it and face handles that resize it (no rotation: Translate in
    // every tool).
    const Aabb b = keepoutBounds(s.document->device->enclosure.keepouts()[size_t(k)]);
    s.gizmo = makeGizmo(s.camera, GizmoKind::Translate, -1, toGlm(0.5 * (b.lo + b.hi)));
    s.gizmo.keepout = k;
    s.gizmo.boxLo = toGlm(b.lo);
    s.gizmo.boxHi = toGlm(b.hi);
    s.gizmo.hot = hot;
    return;
  }
  if (c < 0 || !validComponent(s, c) || s.runner.running() || s.anim.active || s.tool == Tool::Measure)
    return;
  glm::vec3 lo, hi;
  if (!componentBounds(s.scene, c, lo, hi)) return;
  s.gizmo = makeGizmo(s.camera, s.tool == Tool::Rotate ? GizmoKind::Rotate : GizmoKind::Translate, c,
                      0.5f * (lo + hi));
  const Lock& lock = s.document->device->components[size_t(c)].lock;
  for (int k = 0; k < 3; ++k) s.gizmo.locked[size_t(k)] = lock.locksPosition(k);
  s.gizmo.hot = hot;
}

void beginHandleDrag(AppState& s, HandleDrag& d, int c, int axis, float t) {
  if (!validComponent(s, c)) return;
  d.active = true;
  d.component = c;
  d.axis = axis;
  d.startT = t;
  d.startPosition = s.document->state.components[size_t(c)].position;
  static const char* names[] = {"x", "y", "z"};
  s.history.record("Move " + componentLabel(*s.document, c) + " along " + names[axis], *s.document);
}

void updateHandleDrag(AppState& s, HandleDrag& d, float t, float step, bool snap) {
  if (!d.active || !validComponent(s, d.component)) return;
  double delta = double(t - d.startT);
  if (step > 0) delta = std::round(delta / step) * step;
  Vec3 p = d.startPosition;
  p[d.axis] += delta;
  d.snappedTo.clear();
  if (snap) {
    const SnapResult r =
        snapAlongAxis(*s.document->device, s.document->state, d.component, d.axis, p[d.axis]);
    if (r.snapped) {
      p[d.axis] = r.coordinate;
      d.snappedTo = r.target;
    }
  }
  if ((p - s.document->state.components[size_t(d.component)].position).norm() < 1e-9) return;
  setPosition(s, d.component, p, false);
}

void endHandleDrag(AppState& s, HandleDrag& d) {
  if (!d.active) return;
  d.active = false;
  if (s.document) documentChanged(s, true);
  if (s.document && d.component >= 0 && d.component < s.document->componentCount()) {
    const Vec3 p = s.document->state.components[size_t(d.component)].position;
    char buf[128];
    std::snprintf(buf, sizeof buf, "Moved %s to (%.1f, %.1f, %.1f)",
                  componentLabel(*s.document, d.component).c_str(), p.x(), p.y(), p.z());
    s.setStatus(std::string(buf) + (d.snappedTo.empty() ? "" : ", flush with " + d.snappedTo));
  }
}

Status startAutomatic(AppState& s) {
  if (!s.document) return Status::badInput("Start or open a design first");
  stopAnimation(s);
  if (s.preview.active) {
    s.preview.active = false;
    rebuildView(s);
  }
  Status st = s.runner.start(*s.document);
  if (!st) return st;
  s.automatic = AutoState::Running;
  s.gizmo.visible = false;
  return Status::ok();
}

void pauseAutomatic(AppState& s) {
  if (!s.runner.active() || s.automatic != AutoState::Running) return;
  s.runner.pause();
  s.automatic = AutoState::Paused;
  if (const DesignState* p = s.runner.preview(); p && s.document) {
    const DesignState best = *p;
    commitEdit(s, "Optimizer's design so far", [&](Document& d) { d.state = best; });
  } else {
    documentChanged(s);
  }
  s.setStatus("Paused: edit the design, then resume");
}

void resumeAutomatic(AppState& s) {
  if (!s.runner.active() || s.automatic != AutoState::Paused || !s.document) return;
  s.runner.resume(*s.document);
  s.automatic = AutoState::Running;
  s.gizmo.visible = false;
  s.setStatus("Automatic design resumed from your edits");
}

void stopAutomatic(AppState& s, bool adopt) {
  if (!s.runner.active()) return;
  if (adopt && s.document) {
    const DesignState* p = s.runner.preview();
    if (p) {
      const DesignState best = *p;
      s.runner.stop();
      s.automatic = AutoState::Idle;
      commitEdit(s, "Automatic design", [&](Document& d) { d.state = best; });
      return;
    }
  }
  s.runner.stop();
  s.automatic = AutoState::Idle;
  if (s.document) documentChanged(s);
}

void pollAutomatic(AppState& s) {
  if (!s.runner.active()) {
    (void)s.runner.poll(); // collects the stopped jobs whose workers have ended
    return;
  }
  const AutoRunner::Poll p = s.runner.poll();
  if (p.finished) {
    const JobState js = s.runner.status().jobState;
    DesignState result = s.runner.result();
    const std::string notice = s.runner.status().notice;
    const double elapsed = s.runner.status().elapsed;
    s.runner.stop();
    s.automatic = AutoState::Idle;
    if (s.document && result.components.size() == s.document->state.components.size()) {
      commitEdit(s, "Automatic design", [&](Document& d) { d.state = result; });
    } else if (s.document) {
      documentChanged(s);
    }
    // Runs under a second never show the progress panel for long: the time goes in the message.
    char took[48];
    std::snprintf(took, sizeof took, elapsed < 10.0 ? " in %.2f s" : " in %.1f s", elapsed);
    s.setStatus(js == JobState::Converged
                    ? (s.analysis.valid ? std::string("Automatic design found a valid design") + took
                                        : std::string("The optimizer converged") + took +
                                              "; the check still reports issues")
                    : notice + " (after" + std::string(took).substr(3) + ")",
                js != JobState::Converged);
    return;
  }
  // The workspace follows the best-so-far at most kPreviewHz times a second: each update realizes
  // the design and rebuilds the scene's meshes on this thread, and snapshots can come every few
  // milliseconds. The last snapshot is always shown (a pending one goes up at the next chance).
  s.previewPending = s.previewPending || p.newSnapshot;
  const double now =
      std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
  bool shown = false;
  if (s.previewPending && s.automatic == AutoState::Running && now - s.lastPreview >= 1.0 / kPreviewHz) {
    if (const DesignState* st = s.runner.preview()) {
      showPreview(s, *st);
      s.lastPreview = now;
      s.previewPending = false;
      shown = true;
    }
  }
  if (!s.runner.status().stalled.empty()) refreshHighlights(s);
  s.requestRedraw(shown);
}

void startAnimation(AppState& s) {
  if (!s.document || !s.document->device) return;
  if (s.checkPending) documentChanged(s);
  s.anim.active = true;
  s.animating = true;
  if (s.anim.time >= s.timeline.duration) s.anim.time = 0;
  s.anim.playing = true;
  s.gizmo.visible = false;
  poseScene(s.scene, *s.document->device, s.analysis.design, s.timeline, s.anim.time, s.anim.explode);
  s.requestRedraw(true);
}

void stopAnimation(AppState& s) {
  if (!s.anim.active) return;
  s.anim.active = false;
  s.anim.playing = false;
  s.animating = false;
  if (s.document && s.document->device && s.anim.explode > 0)
    poseScene(s.scene, *s.document->device, s.analysis.design, s.timeline, s.timeline.duration,
              s.anim.explode);
  else
    resetPose(s.scene);
  updateGizmo(s);
  refreshHighlights(s);
  s.requestRedraw(true);
}

void setAnimationTime(AppState& s, double t) {
  s.anim.time = std::clamp(t, 0.0, s.timeline.duration);
  if (s.anim.active && s.document && s.document->device)
    poseScene(s.scene, *s.document->device, s.analysis.design, s.timeline, s.anim.time, s.anim.explode);
  s.requestRedraw(true);
}

void tickAnimation(AppState& s, double dt) {
  if (!s.anim.active) return;
  if (s.anim.playing) {
    s.anim.advance(s.timeline, dt);
    setAnimationTime(s, s.anim.time);
  }
}

} // namespace mw::ui
