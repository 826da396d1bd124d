#include "ui/state/part_editor.h"

#include "core/io/file_io.h"
#include "core/io/json.h"
#include "core/io/kicad_board.h"
#include "core/io/user_library.h"
#include "ui/jobs/jobs.h"
#include "ui/scene/part_scene.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"

#include <glm/common.hpp>
#include <glm/trigonometric.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <set>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

PartEditorState& ed(AppState& s) { return s.partEditor; }

std::string partLabel(const PartDraft& d) { return d.part.name.empty() ? d.part.id : d.part.name; }

// Ids of the user library's parts, except the file `except` (the one being edited).
std::set<std::string> userIds(const std::string& dir, const std::string& except = {}) {
  std::set<std::string> ids;
  if (dir.empty()) return ids;
  std::error_code ec;
  for (const UserPart& u : listUserParts(dir).parts)
    if (except.empty() || !fs::equivalent(u.path, except, ec)) ids.insert(u.component.id);
  return ids;
}

std::string uniqueId(const std::set<std::string>& taken, const std::string& base) {
  const std::string b = base.empty() ? std::string("part") : base;
  if (!taken.count(b)) return b;
  for (int n = 2;; ++n) {
    const std::string id = b + "_" + std::to_string(n);
    if (!taken.count(id)) return id;
  }
}

PartSceneOptions sceneOptions(const PartEditorState& e) {
  PartSceneOptions o;
  o.selection = e.selection;
  o.hovered = partItemOf(e.scene, e.hovered);
  o.problem = e.problemAt;
  return o;
}

void revalidate(PartEditorState& e) {
  e.problem = validateDraft(e.draft);
  e.problemAt = e.problem.empty() ? ProblemSite{} : problemSite(e.problem);
}

void clampSelection(PartEditorState& e) {
  const Component& c = e.draft.part;
  if ((e.selection.kind == PartItem::Box && size_t(e.selection.index) >= c.boxes.size()) ||
      (e.selection.kind == PartItem::Fastener && size_t(e.selection.index) >= c.fasteners.size()) ||
      e.selection.index < 0)
    e.selection = PartSelection{};
}

void afterChange(AppState& s) {
  PartEditorState& e = ed(s);
  clampSelection(e);
  revalidate(e);
  refreshPartScene(s);
}

void enter(AppState& s, PartDraft draft, std::string path, std::string origin) {
  PartEditorState& e = ed(s);
  stopAnimation(s);
  if (s.insertion.open) closeInsertionMap(s);
  const bool wasOpen = e.open;
  const render::Camera designCamera = wasOpen ? e.designCamera : s.camera;
  e = PartEditorState();
  e.open = true;
  e.draft = std::move(draft);
  e.draft.extras.resize(e.draft.part.boxes.size());
  e.path = std::move(path);
  e.origin = std::move(origin);
  e.designCamera = designCamera;
  // The view keeps its meshes while the geometry revision stays the same; the two scenes it draws
  // in turn (the design's, this one) must never share a revision number.
  e.scene.geometryRevision = s.scene.geometryRevision + (uint64_t(1) << 40);
  revalidate(e);
  s.hoveredItem = -1;
  refreshPartScene(s);
  s.camera.setAngles(glm::radians(-60.0f), glm::radians(28.0f));
  framePart(s);
}

// A box's centre, the widget's origin for Move; its max corner for Resize.
glm::vec3 handleOrigin(const PartEditorState& e) {
  const Component& c = e.draft.part;
  if (e.selection.kind == PartItem::Box) {
    const Aabb& b = c.boxes[size_t(e.selection.index)].box;
    if (e.handleMode == BoxHandleMode::Resize) return toGlm(b.lo.cwiseMax(b.hi));
    return toGlm(0.5 * (b.lo + b.hi));
  }
  return toGlm(c.fasteners[size_t(e.selection.index)].head);
}

// Where a new box goes: beside the others along +x, on the same floor, as big as a small part.
Aabb nextBoxBounds(const Component& c, BoxRole role) {
  const Vec3 size = role == BoxRole::Port ? Vec3(8, 6, 4) : Vec3(20, 15, 8);
  if (c.boxes.empty())
    return Aabb(Vec3(-0.5 * size.x(), -0.5 * size.y(), 0), Vec3(0.5 * size.x(), 0.5 * size.y(), size.z()));
  Aabb all;
  for (const auto& b : c.boxes) all.extend(Aabb(b.box.lo.cwiseMin(b.box.hi), b.box.lo.cwiseMax(b.box.hi)));
  const Vec3 lo(all.hi.x() + 2.0, 0.5 * (all.lo.y() + all.hi.y()) - 0.5 * size.y(), all.lo.z());
  return Aabb(lo, lo + size);
}

} // namespace

// ---- Library ------------------------------------------------------------------------------------

void reloadLibrary(AppState& s) {
  const std::string assets = s.library.assetsDir, user = s.library.userDir;
  s.library = loadPartLibrary(assets);
  addBuiltinEnclosures(s.library);
  addUserParts(s.library, user);
  s.requestRedraw();
}

// ---- Opening and closing ------------------------------------------------------------------------

Status canOpenPartEditor(const AppState& s) {
  if (s.runner.active()) return Status::badInput("Stop the optimizer before editing a part");
  if (s.exporter.active()) return Status::badInput("Wait for the STL export to finish before editing a part");
  if (s.partEditor.open && s.partEditor.dirty)
    return Status::badInput("Save or close the part you are editing first");
  return Status::ok();
}

Status openNewPart(AppState& s) {
  if (Status st = canOpenPartEditor(s); !st) {
    s.setStatus(st.message(), true);
    return st;
  }
  const std::string id = uniqueId(userIds(s.library.userDir), "my_part");
  PartDraft d = newPartDraft(id);
  if (id != "my_part") d.part.name = "My part " + id.substr(std::string("my_part_").size());
  enter(s, std::move(d), "", "new part");
  selectPartItem(s, PartSelection{PartItem::Box, 0}); // its board, ready for the arrows
  ed(s).dirty = true;                                 // never saved
  s.setStatus("New part: add boxes and screws, then Save (it goes to My parts)");
  return Status::ok();
}

Status openPartEditor(AppState& s, const PartInfo& entry) {
  // A copy: the entry is usually one of s.library's, which reloadLibrary() below replaces.
  const PartInfo part = entry;
  if (part.kind != PartKind::Component) return Status::badInput("Only components can be edited");
  if (Status st = canOpenPartEditor(s); !st) {
    s.setStatus(st.message(), true);
    return st;
  }
  auto d = readDraftFile(part.path);
  if (!d) {
    s.setStatus(d.message(), true);
    return d.status();
  }
  if (part.user) {
    enter(s, std::move(d).value(), part.path, "My parts: " + fs::path(part.path).filename().string());
    s.setStatus("Editing " + part.name + " (" + part.path + ")");
    return Status::ok();
  }
  // A shipped part: edit a copy of it in the user library, never the file in assets/.
  PartDraft copy = std::move(d).value();
  const std::string original = copy.part.id;
  copy.part.id = uniqueId(userIds(s.library.userDir), original);
  if (copy.part.id != original)
    copy.part.name = partLabel(copy) + " (" + copy.part.id.substr(original.size() + 1) + ")";
  auto saved = saveUserPart(s.library.userDir, json::write(draftToJson(copy)));
  if (!saved) {
    s.setStatus("Cannot copy " + part.name + " into My parts: " + saved.message(), true);
    return saved.status();
  }
  reloadLibrary(s);
  enter(s, std::move(copy), *saved, "A copy of " + original + " in My parts: the original file is unchanged");
  s.setStatus("Copied " + part.name + " to My parts (" + *saved + "): edit the copy, then Save");
  return Status::ok();
}

bool closePartEditor(AppState& s, bool discard) {
  PartEditorState& e = ed(s);
  if (!e.open) return true;
  if (e.dirty && !discard) {
    e.confirmClose = true;
    s.requestRedraw();
    return false;
  }
  const render::Camera cam = e.designCamera;
  const std::string name = partLabel(e.draft);
  e = PartEditorState();
  s.camera = cam;
  s.gizmo = Gizmo{};
  if (s.document && s.document->device) rebuildView(s); // the design's scene and widget
  s.requestRedraw(true);
  s.setStatus("Closed the part editor (" + name + ")");
  return true;
}

void answerPartDiscard(AppState& s, bool discard) {
  PartEditorState& e = ed(s);
  const bool quit = e.quitAfterClose;
  e.confirmClose = false;
  e.quitAfterClose = false;
  s.requestRedraw();
  if (!discard) return;
  closePartEditor(s, true);
  if (!quit) return;
  // Then Quit as the controller does it: the design's own unsaved changes are asked about next.
  if (s.document && s.document->dirty)
    s.confirmDiscard = Action::Quit;
  else
    s.quitRequested = true;
}

// ---- Edits --------------------------------------------------------------------------------------

void editPart(AppState& s, const std::string& label, const std::function<void(PartDraft&)>& edit,
              bool record) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  if (record || !e.history.canUndo()) e.history.record(label, e.draft);
  edit(e.draft);
  e.dirty = true;
  afterChange(s);
}

void addPartBox(AppState& s, BoxRole role) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  ComponentBox b;
  b.role = role;
  b.box = nextBoxBounds(e.draft.part, role);
  editPart(s, role == BoxRole::Port ? "Add port box" : "Add box", [&](PartDraft& d) { addBox(d, b); });
  e.selection = PartSelection{PartItem::Box, int(e.draft.part.boxes.size()) - 1};
  afterChange(s);
  framePart(s); // the new box beside the others may be out of view
}

void setPartBox(AppState& s, int box, const Aabb& bounds, bool record) {
  if (!ed(s).open || box < 0 || size_t(box) >= ed(s).draft.part.boxes.size()) return;
  editPart(
      s, "Change box " + std::to_string(box + 1),
      [&](PartDraft& d) { d.part.boxes[size_t(box)].box = bounds; }, record);
}

void setPartBoxRole(AppState& s, int box, BoxRole role) {
  if (!ed(s).open || box < 0 || size_t(box) >= ed(s).draft.part.boxes.size()) return;
  editPart(s, "Make box " + std::to_string(box + 1) + (role == BoxRole::Port ? " a port" : " a body box"),
           [&](PartDraft& d) {
             d.part.boxes[size_t(box)].role = role;
             if (role == BoxRole::Body) setBoxAccess(d, size_t(box), std::nullopt); // access is for ports
           });
}

void setPartBoxName(AppState& s, int box, const std::string& name, bool record) {
  if (!ed(s).open || box < 0 || size_t(box) >= ed(s).draft.part.boxes.size()) return;
  editPart(
      s, "Name box " + std::to_string(box + 1), [&](PartDraft& d) { setBoxName(d, size_t(box), name); },
      record);
}

void setPartBoxAccess(AppState& s, int box, const std::optional<AccessDraft>& access, bool record) {
  if (!ed(s).open || box < 0 || size_t(box) >= ed(s).draft.part.boxes.size()) return;
  editPart(
      s, std::string(access ? "Set access of box " : "Remove access of box ") + std::to_string(box + 1),
      [&](PartDraft& d) { setBoxAccess(d, size_t(box), access); }, record);
}

void addPartFastener(AppState& s, int preset) {
  PartEditorState& e = ed(s);
  if (!e.open || preset < 0 || size_t(preset) >= fastenerPresets().size()) return;
  if (e.draft.part.boxes.empty()) {
    s.setStatus("Add a box first: a screw goes into one", true);
    return;
  }
  size_t box = 0;
  if (e.selection.kind == PartItem::Box) box = size_t(e.selection.index);
  if (box >= e.draft.part.boxes.size()) box = 0;
  const Fastener f = presetFastener(e.draft, preset, box);
  editPart(s, std::string("Add ") + fastenerPresets()[size_t(preset)].name + " screw",
           [&](PartDraft& d) { d.part.fasteners.push_back(f); });
  e.selection = PartSelection{PartItem::Fastener, int(e.draft.part.fasteners.size()) - 1};
  afterChange(s);
}

void setPartFastener(AppState& s, int i, const Fastener& f, bool record) {
  if (!ed(s).open || i < 0 || size_t(i) >= ed(s).draft.part.fasteners.size()) return;
  editPart(
      s, "Change screw " + std::to_string(i + 1), [&](PartDraft& d) { d.part.fasteners[size_t(i)] = f; },
      record);
}

void removePartSelection(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  const PartSelection sel = e.selection;
  if (sel.kind == PartItem::Box && size_t(sel.index) < e.draft.part.boxes.size()) {
    editPart(s, "Remove box " + std::to_string(sel.index + 1),
             [&](PartDraft& d) { removeBox(d, size_t(sel.index)); });
  } else if (sel.kind == PartItem::Fastener && size_t(sel.index) < e.draft.part.fasteners.size()) {
    editPart(s, "Remove screw " + std::to_string(sel.index + 1),
             [&](PartDraft& d) { d.part.fasteners.erase(d.part.fasteners.begin() + sel.index); });
  } else {
    s.setStatus("Select a box or a screw first");
    return;
  }
  e.selection = PartSelection{};
  afterChange(s);
}

void duplicatePartSelection(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  const PartSelection sel = e.selection;
  if (sel.kind == PartItem::Box && size_t(sel.index) < e.draft.part.boxes.size()) {
    editPart(s, "Duplicate box " + std::to_string(sel.index + 1), [&](PartDraft& d) {
      ComponentBox b = d.part.boxes[size_t(sel.index)];
      const double w = std::abs(b.box.hi.x() - b.box.lo.x());
      b.box.lo.x() += w + 2.0;
      b.box.hi.x() += w + 2.0;
      const PartDraft::BoxExtra extra =
          sel.index < int(d.extras.size()) ? d.extras[size_t(sel.index)] : PartDraft::BoxExtra{};
      addBox(d, b);
      setBoxName(d, d.part.boxes.size() - 1, extra.name);
      setBoxAccess(d, d.part.boxes.size() - 1, extra.access);
    });
    e.selection = PartSelection{PartItem::Box, int(e.draft.part.boxes.size()) - 1};
  } else if (sel.kind == PartItem::Fastener && size_t(sel.index) < e.draft.part.fasteners.size()) {
    editPart(s, "Duplicate screw " + std::to_string(sel.index + 1), [&](PartDraft& d) {
      Fastener f = d.part.fasteners[size_t(sel.index)];
      f.head.x() += 4.0 * f.radius + 2.0;
      d.part.fasteners.push_back(f);
    });
    e.selection = PartSelection{PartItem::Fastener, int(e.draft.part.fasteners.size()) - 1};
  } else {
    return;
  }
  afterChange(s);
}

void setPartMount(AppState& s, bool mount) {
  editPart(s, mount ? "Print a mount" : "No printed mount", [&](PartDraft& d) { d.part.mount = mount; });
}

void setPartRotations(AppState& s, RotationSet r) {
  editPart(s, std::string("Rotations ") + rotationSetName(r), [&](PartDraft& d) {
    d.part.rotations = r;
    // A locked rotation outside the new set would make the part unreadable: the loader says so.
  });
}

void setPartSlide(AppState& s, const std::optional<Slide>& slide, bool record) {
  editPart(
      s, slide ? "Set slide" : "Remove slide", [&](PartDraft& d) { d.part.slide = slide; }, record);
}

void setPartMass(AppState& s, const std::optional<double>& grams, bool record) {
  editPart(
      s, "Set mass", [&](PartDraft& d) { d.part.massGrams = grams; }, record);
}

void setPartName(AppState& s, const std::string& name, bool record) {
  editPart(
      s, "Rename part", [&](PartDraft& d) { d.part.name = name; }, record);
}

void setPartCategory(AppState& s, const std::string& category, bool record) {
  editPart(
      s, "Set category", [&](PartDraft& d) { d.part.category = category; }, record);
}

void setPartId(AppState& s, const std::string& id, bool record) {
  editPart(
      s, "Change id", [&](PartDraft& d) { d.part.id = id; }, record);
}

bool undoPartEdit(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return false;
  const std::string label = e.history.undoLabel();
  if (!e.history.undo(e.draft)) return false;
  e.dirty = true;
  afterChange(s);
  s.setStatus("Undid " + label);
  return true;
}

bool redoPartEdit(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return false;
  const std::string label = e.history.redoLabel();
  const size_t boxes = e.draft.part.boxes.size(), screws = e.draft.part.fasteners.size();
  if (!e.history.redo(e.draft)) return false;
  // A redone addition is selected again, as it was when it was made.
  if (e.draft.part.boxes.size() > boxes)
    e.selection = PartSelection{PartItem::Box, int(e.draft.part.boxes.size()) - 1};
  if (e.draft.part.fasteners.size() > screws)
    e.selection = PartSelection{PartItem::Fastener, int(e.draft.part.fasteners.size()) - 1};
  e.dirty = true;
  afterChange(s);
  s.setStatus("Redid " + label);
  return true;
}

// ---- Selection and the arrows -------------------------------------------------------------------

void selectPartItem(AppState& s, PartSelection item) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  e.selection = item;
  clampSelection(e);
  highlightPartScene(sceneOptions(e), e.scene);
  updatePartGizmo(s);
  s.requestRedraw(true);
}

void setBoxHandleMode(AppState& s, BoxHandleMode mode) {
  ed(s).handleMode = mode;
  updatePartGizmo(s);
  s.requestRedraw(true);
}

void refreshPartScene(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return;
  buildPartScene(e.draft, sceneOptions(e), e.scene);
  updatePartGizmo(s);
  s.requestRedraw(true);
}

void updatePartGizmo(AppState& s) {
  PartEditorState& e = ed(s);
  const int hot = e.gizmo.hot;
  e.gizmo = Gizmo{};
  if (!e.open || e.selection.kind == PartItem::None) return;
  clampSelection(e);
  if (e.selection.kind == PartItem::None) return;
  e.gizmo = makeGizmo(s.camera, GizmoKind::Translate, e.selection.index, handleOrigin(e));
  e.gizmo.hot = hot;
}

void framePart(AppState& s) {
  PartEditorState& e = ed(s);
  glm::vec3 lo, hi;
  if (!e.scene.bounds(lo, hi)) {
    lo = glm::vec3(-30.0f, -30.0f, 0.0f);
    hi = glm::vec3(30.0f, 30.0f, 20.0f);
  }
  // Small parts are framed with some room, so the arrows fit around them.
  const glm::vec3 c = 0.5f * (lo + hi), half = glm::max(0.5f * (hi - lo), glm::vec3(12.0f));
  s.camera.fitToBounds(c - half, c + half);
  updatePartGizmo(s);
  s.requestRedraw(true);
}

void beginPartDrag(AppState& s, int axis, float t) {
  PartEditorState& e = ed(s);
  if (!e.open || e.selection.kind == PartItem::None || axis < 0 || axis > 2) return;
  PartHandleDrag& d = e.drag;
  d = PartHandleDrag{};
  d.active = true;
  d.axis = axis;
  d.startT = t;
  d.item = e.selection;
  d.startOrigin = e.gizmo.origin;
  static const char* names[] = {"x", "y", "z"};
  std::string what;
  if (d.item.kind == PartItem::Box) {
    d.startBox = e.draft.part.boxes[size_t(d.item.index)].box;
    what = (e.handleMode == BoxHandleMode::Resize ? "Resize box " : "Move box ") +
           std::to_string(d.item.index + 1);
  } else {
    d.startHead = e.draft.part.fasteners[size_t(d.item.index)].head;
    what = "Move screw " + std::to_string(d.item.index + 1);
  }
  e.history.record(what + " along " + names[axis], e.draft);
}

void updatePartDrag(AppState& s, float t, float snap) {
  PartEditorState& e = ed(s);
  PartHandleDrag& d = e.drag;
  if (!e.open || !d.active) return;
  double delta = double(t - d.startT);
  if (snap > 0) delta = std::round(delta / snap) * snap;
  const int k = d.axis;
  if (d.item.kind == PartItem::Box && size_t(d.item.index) < e.draft.part.boxes.size()) {
    Aabb b = d.startBox;
    if (e.handleMode == BoxHandleMode::Resize) {
      // The max face follows, never past the min face (a drag does not make a degenerate box).
      const double lo = std::min(b.lo[k], b.hi[k]);
      b.hi[k] = std::max(lo + kMinBoxSize, std::max(b.lo[k], b.hi[k]) + delta);
      b.lo[k] = lo;
    } else {
      b.lo[k] += delta;
      b.hi[k] += delta;
    }
    e.draft.part.boxes[size_t(d.item.index)].box = b;
  } else if (d.item.kind == PartItem::Fastener && size_t(d.item.index) < e.draft.part.fasteners.size()) {
    Vec3 h = d.startHead;
    h[k] += delta;
    e.draft.part.fasteners[size_t(d.item.index)].head = h;
  } else {
    return;
  }
  e.dirty = true;
  afterChange(s);
}

void endPartDrag(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.drag.active) return;
  e.drag.active = false;
  e.gizmo.hot = -1;
  afterChange(s);
  if (e.drag.item.kind == PartItem::Box && size_t(e.drag.item.index) < e.draft.part.boxes.size()) {
    const Aabb& b = e.draft.part.boxes[size_t(e.drag.item.index)].box;
    char buf[160];
    std::snprintf(buf, sizeof buf, "Box %d: min (%.1f, %.1f, %.1f), max (%.1f, %.1f, %.1f)",
                  e.drag.item.index + 1, b.lo.x(), b.lo.y(), b.lo.z(), b.hi.x(), b.hi.y(), b.hi.z());
    s.setStatus(buf);
  }
}

// ---- Saving and importing -----------------------------------------------------------------------

Status savePart(AppState& s) {
  PartEditorState& e = ed(s);
  if (!e.open) return Status::badInput("No part is open");
  if (!e.problem.empty()) {
    const Status st = Status::badInput("Cannot save: " + e.problem);
    s.setStatus(st.message(), true);
    return st;
  }
  const std::string dir = s.library.userDir;
  if (dir.empty()) {
    const Status st = Status::badInput("Cannot save: no user library folder (set XDG_DATA_HOME or HOME)");
    s.setStatus(st.message(), true);
    return st;
  }
  const std::set<std::string> taken = userIds(dir, e.path);
  if (taken.count(e.draft.part.id)) {
    const Status st = Status::badInput("Cannot save: id '" + e.draft.part.id +
                                       "' is already used by another part in My parts; choose another id");
    s.setStatus(st.message(), true);
    return st;
  }
  const std::string text = json::write(draftToJson(e.draft));
  std::string written;
  if (e.path.empty()) {
    auto saved = saveUserPart(dir, text); // a new file: "<id>.json", or "<id>_2.json" when taken
    if (!saved) {
      s.setStatus("Cannot save: " + saved.message(), true);
      return saved.status();
    }
    written = *saved;
  } else {
    if (Status w = writeFileAtomic(e.path, text); !w) {
      s.setStatus("Cannot save: " + w.message(), true);
      return w;
    }
    written = e.path;
  }
  e.path = written;
  e.dirty = false;
  reloadLibrary(s);
  s.setStatus("Saved " + partLabel(e.draft) + " to " + written + " (My parts)");
  return Status::ok();
}

bool isKicadBoardPath(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  for (char& c : ext) c = char(std::tolower(static_cast<unsigned char>(c)));
  return ext == ".kicad_pcb";
}

Result<std::string> importBoardToLibrary(AppState& s, const std::string& boardPath) {
  auto board = importKicadBoardFile(boardPath);
  if (!board) {
    s.setStatus(board.message(), true);
    return board.status();
  }
  // Dropping the same board twice gives two parts, never two files with one id (the second would
  // be skipped by the library).
  board->component.id = uniqueId(userIds(s.library.userDir), board->component.id);
  auto saved = saveUserPart(s.library.userDir, json::write(boardImportToJson(*board)));
  if (!saved) {
    s.setStatus(saved.message(), true);
    return saved.status();
  }
  reloadLibrary(s);
  s.setStatus(boardImportSummary(*board, fs::path(boardPath).filename().string()) + "; in My parts as '" +
              board->component.id + "'");
  return saved;
}

// ---- Actions ------------------------------------------------------------------------------------

const char* partEditorDisabledReason(const AppState& s, Action a) {
  const PartEditorState& e = s.partEditor;
  if (!e.open) return nullptr;
  switch (a) {
  case Action::Undo:
    return e.history.canUndo() ? "" : "Nothing to undo in this part";
  case Action::Redo:
    return e.history.canRedo() ? "" : "Nothing to redo in this part";
  case Action::Delete:
    return e.selection.kind != PartItem::None ? "" : "Select a box or a screw first";
  case Action::FileSave:
  case Action::Quit:
  case Action::ViewFit:
  case Action::ViewTop:
  case Action::ViewFront:
  case Action::ViewIso:
    return "";
  case Action::ViewToggleGrid:
  case Action::HelpControls:
  case Action::HelpAbout:
    return nullptr; // as usual
  default:
    return "Close the part editor first";
  }
}

bool applyPartEditorAction(AppState& s, Action a) {
  PartEditorState& e = ed(s);
  if (!e.open) return false;
  switch (a) {
  case Action::Undo:
    undoPartEdit(s);
    return true;
  case Action::Redo:
    redoPartEdit(s);
    return true;
  case Action::Delete:
    removePartSelection(s);
    return true;
  case Action::FileSave:
    (void)savePart(s); // the status line says how it went
    return true;
  case Action::Quit:
    if (e.dirty) {
      e.confirmClose = true;
      e.quitAfterClose = true;
      s.requestRedraw();
      return true;
    }
    closePartEditor(s, true);
    return false; // and quit as usual (which asks about the design's unsaved changes)
  case Action::ViewFit:
    framePart(s);
    return true;
  case Action::ViewTop:
  case Action::ViewFront:
  case Action::ViewIso: {
    const float yaw = a == Action::ViewIso ? -60.0f : -90.0f;
    const float pitch = a == Action::ViewTop ? 89.0f : a == Action::ViewFront ? 0.0f : 28.0f;
    s.camera.setAngles(glm::radians(yaw), glm::radians(pitch));
    framePart(s);
    return true;
  }
  case Action::ViewToggleGrid:
  case Action::HelpControls:
  case Action::HelpAbout:
    return false;
  default:
    s.setStatus(std::string(actionInfo(a).label) + ": close the part editor first");
    return true;
  }
}

std::string partEditorTrace(const AppState& s, const glm::vec2& offset) {
  const PartEditorState& e = s.partEditor;
  std::string t;
  char buf[200];
  std::snprintf(buf, sizeof buf, "part open %d\npart dirty %d\npart boxes %zu\npart fasteners %zu\n",
                e.open ? 1 : 0, e.dirty ? 1 : 0, e.draft.part.boxes.size(), e.draft.part.fasteners.size());
  t += buf;
  if (!e.open) return t;
  t += "part id " + e.draft.part.id + "\n";
  t += "part path " + e.path + "\n";
  t += "part problem " + (e.problem.empty() ? std::string("none") : e.problem) + "\n";
  std::snprintf(buf, sizeof buf, "part selection %d %d\npart mount %d\n", int(e.selection.kind),
                e.selection.index, e.draft.part.mount ? 1 : 0);
  t += buf;
  if (e.gizmo.visible) {
    for (int a = 0; a < 3; ++a) {
      const glm::vec3 o = s.camera.project(e.gizmo.origin), p = s.camera.project(e.gizmo.tip(a));
      std::snprintf(buf, sizeof buf, "part handle %d %.1f %.1f %.1f %.1f\n", a, o.x + offset.x,
                    o.y + offset.y, p.x + offset.x, p.y + offset.y);
      t += buf;
    }
  }
  for (size_t i = 0; i < e.draft.part.boxes.size(); ++i) {
    const Aabb& b = e.draft.part.boxes[i].box;
    std::snprintf(buf, sizeof buf, "part box %zu %.3f %.3f %.3f %.3f %.3f %.3f\n", i, b.lo.x(), b.lo.y(),
                  b.lo.z(), b.hi.x(), b.hi.y(), b.hi.z());
    t += buf;
  }
  return t;
}

PartSceneSwap::PartSceneSwap(AppState& s) : s_(s) {
  if (!s.partEditor.open) return;
  std::swap(s.scene, s.partEditor.scene);
  std::swap(s.gizmo, s.partEditor.gizmo);
  swapped_ = true;
}

PartSceneSwap::~PartSceneSwap() {
  if (!swapped_) return;
  std::swap(s_.scene, s_.partEditor.scene);
  std::swap(s_.gizmo, s_.partEditor.gizmo);
}

} // namespace mw::ui
