#include "ui/view/part_editor_panel.h"

#include "ui/state/part_editor.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

namespace mw::ui {
namespace {

const ImVec4 kRedText(0.98f, 0.45f, 0.42f, 1.0f);
const ImVec4 kGreenText(0.45f, 0.85f, 0.50f, 1.0f);

// One undo step per field edited: a field's first change after it was activated is recorded,
// its next keystrokes join that step.
bool g_newActivation = true;
// Call right after a field widget with what it returned; true when it changed the value.
bool fieldEdit(bool changed, bool& record) {
  if (ImGui::IsItemActivated()) g_newActivation = true;
  if (!changed) return false;
  record = g_newActivation;
  g_newActivation = false;
  return true;
}

void heading(const char* text) {
  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(text);
  ImGui::PopStyleColor();
  ImGui::Separator();
}

bool button(PanelContext& ctx, const char* label, const char* traceName, const ImVec2& size = ImVec2(0, 0)) {
  const bool pressed = ImGui::Button(label, size);
  noteWidget(ctx, traceName);
  return pressed;
}

// Three numbers in one row; true (and `v` changed) while the user types or drags.
bool vec3Field(const char* label, Vec3& v, const char* format = "%.2f") {
  double d[3] = {v.x(), v.y(), v.z()};
  ImGui::SetNextItemWidth(-60.0f);
  if (!ImGui::InputScalarN(label, ImGuiDataType_Double, d, 3, nullptr, nullptr, format)) return false;
  v = Vec3(d[0], d[1], d[2]);
  return true;
}

bool numberField(const char* label, double& v, const char* format = "%.2f") {
  ImGui::SetNextItemWidth(-110.0f);
  return ImGui::InputDouble(label, &v, 0.0, 0.0, format);
}

bool directionCombo(const char* label, Vec3& dir) {
  int index = axisDirectionIndex(dir);
  bool changed = false;
  ImGui::SetNextItemWidth(-110.0f);
  if (ImGui::BeginCombo(label, axisDirectionName(index))) {
    for (int i = 0; i < 6; ++i)
      if (ImGui::Selectable(axisDirectionName(i), i == index)) {
        dir = axisDirection(i);
        changed = true;
      }
    ImGui::EndCombo();
  }
  return changed;
}

std::string sizeText(const Aabb& b) {
  char buf[96];
  const Vec3 s = b.hi - b.lo;
  std::snprintf(buf, sizeof buf, "%.1f x %.1f x %.1f", s.x(), s.y(), s.z());
  return buf;
}

void partSettings(PanelContext& ctx) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  Component& c = e.draft.part;
  std::string name = c.name;
  ImGui::SetNextItemWidth(-70.0f);
  bool rec = true;
  if (fieldEdit(ImGui::InputText("Name##part", &name), rec)) setPartName(st, name, rec);
  noteWidget(ctx, "part_name");
  std::string id = c.id;
  ImGui::SetNextItemWidth(-70.0f);
  if (fieldEdit(ImGui::InputText("Id", &id), rec)) setPartId(st, id, rec);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Unique among your parts; devices get their own copy under this id");
  std::string cat = c.category;
  ImGui::SetNextItemWidth(-70.0f);
  if (fieldEdit(ImGui::InputText("Category", &cat), rec)) setPartCategory(st, cat, rec);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("board, motor, battery, sensor, display, switch, ... (the palette's icon)");

  bool mount = c.mount;
  if (ImGui::Checkbox("Printed mount", &mount)) setPartMount(st, mount);
  noteWidget(ctx, "mount");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Mountwise prints pillars for its screws (or a cradle when it has none)");
  static const RotationSet sets[] = {RotationSet::Axis24, RotationSet::Z4, RotationSet::None};
  static const char* setNames[] = {"axis24: any quarter turns", "z4: about z only", "none: as drawn"};
  int cur = c.rotations == RotationSet::Axis24 ? 0 : c.rotations == RotationSet::Z4 ? 1 : 2;
  ImGui::SetNextItemWidth(-70.0f);
  if (ImGui::Combo("Turns", &cur, setNames, 3)) setPartRotations(st, sets[cur]);
  double mass = c.massGrams ? *c.massGrams : 0.0;
  ImGui::SetNextItemWidth(-70.0f);
  if (fieldEdit(ImGui::InputDouble("Mass g", &mass, 0.0, 0.0, "%.1f"), rec))
    setPartMass(st, mass > 0 && std::isfinite(mass) ? std::optional<double>(mass) : std::nullopt, rec);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("Grams (\"mass_g\"); 0: not given");

  bool slide = c.slide.has_value();
  if (ImGui::Checkbox("Final slide", &slide))
    setPartSlide(st, slide ? std::optional<Slide>(Slide{Vec3(0, 0, -1), 5.0}) : std::nullopt);
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("The last straight move of its way in, fixed (a board sliding into a rail)");
  if (c.slide) {
    Slide sl = *c.slide;
    ImGui::Indent();
    if (directionCombo("Slide dir", sl.dir)) setPartSlide(st, sl);
    if (fieldEdit(numberField("Slide mm", sl.length), rec)) setPartSlide(st, sl, rec);
    ImGui::Unindent();
  }
}

void itemLists(PanelContext& ctx) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  const Component& c = e.draft.part;
  heading("BOXES");
  if (button(ctx, "+ Box", "add_box")) addPartBox(st, BoxRole::Body);
  ImGui::SameLine();
  if (button(ctx, "+ Port box", "add_port")) addPartBox(st, BoxRole::Port);
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    const ComponentBox& b = c.boxes[i];
    char label[160];
    const std::string& nm = boxName(e.draft, i);
    std::snprintf(label, sizeof label, "%zu. %s%s  %s##box%zu", i + 1, nm.empty() ? "" : (nm + ", ").c_str(),
                  b.role == BoxRole::Port ? "port" : "body", sizeText(b.box).c_str(), i);
    const bool bad = e.problemAt.kind == 1 && e.problemAt.index == int(i);
    if (bad) ImGui::PushStyleColor(ImGuiCol_Text, kRedText);
    if (ImGui::Selectable(label, e.selection.is(PartItem::Box, int(i))))
      selectPartItem(st, PartSelection{PartItem::Box, int(i)});
    if (bad) ImGui::PopStyleColor();
  }
  heading("SCREWS");
  const auto& presets = fastenerPresets();
  for (size_t k = 0; k < presets.size(); ++k) {
    if (k) ImGui::SameLine();
    char label[32], trace[32];
    std::snprintf(label, sizeof label, "+ %s", presets[k].name);
    std::snprintf(trace, sizeof trace, "screw_%s", presets[k].name);
    if (button(ctx, label, trace)) addPartFastener(st, int(k));
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("%s x %.0f mm, down into the top of the selected box", presets[k].name,
                        presets[k].length);
  }
  for (size_t i = 0; i < c.fasteners.size(); ++i) {
    const Fastener& f = c.fasteners[i];
    char label[160];
    std::snprintf(label, sizeof label, "%zu. M%.3g x %.3g at (%.1f, %.1f, %.1f) %s##screw%zu", i + 1,
                  2.0 * f.radius, f.length, f.head.x(), f.head.y(), f.head.z(),
                  axisDirectionName(axisDirectionIndex(f.dir)), i);
    const bool bad = e.problemAt.kind == 2 && e.problemAt.index == int(i);
    if (bad) ImGui::PushStyleColor(ImGuiCol_Text, kRedText);
    if (ImGui::Selectable(label, e.selection.is(PartItem::Fastener, int(i))))
      selectPartItem(st, PartSelection{PartItem::Fastener, int(i)});
    if (bad) ImGui::PopStyleColor();
  }
  if (c.fasteners.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextDisabled("None: with a printed mount, the part rests on a cradle");
    ImGui::PopTextWrapPos();
  }
}

void selectedBox(PanelContext& ctx, int i) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  const ComponentBox b = e.draft.part.boxes[size_t(i)];
  char title[64];
  std::snprintf(title, sizeof title, "BOX %d", i + 1);
  heading(title);
  ImGui::PushID("box");
  ImGui::PushID(i); // a field being typed into belongs to its box, not to the next one selected
  std::string name = boxName(e.draft, size_t(i));
  ImGui::SetNextItemWidth(-60.0f);
  bool rec = true;
  if (fieldEdit(ImGui::InputTextWithHint("Name##box", "optional, e.g. USB socket", &name), rec))
    setPartBoxName(st, i, name, rec);
  int role = b.role == BoxRole::Port ? 1 : 0;
  if (ImGui::RadioButton("Body", &role, 0)) setPartBoxRole(st, i, BoxRole::Body);
  ImGui::SameLine();
  if (ImGui::RadioButton("Port", &role, 1)) setPartBoxRole(st, i, BoxRole::Port);
  noteWidget(ctx, "role_port");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("A port may pass through a wall (a socket, a shaft, a sensor)");
  Aabb box = b.box;
  if (fieldEdit(vec3Field("Min", box.lo), rec)) setPartBox(st, i, box, rec);
  box = b.box;
  if (fieldEdit(vec3Field("Max", box.hi), rec)) setPartBox(st, i, box, rec);
  Vec3 size = b.box.hi - b.box.lo;
  if (fieldEdit(vec3Field("Size", size), rec)) {
    box = b.box;
    box.hi = box.lo + size;
    setPartBox(st, i, box, rec);
  }
  int mode = e.handleMode == BoxHandleMode::Move ? 0 : 1;
  ImGui::TextDisabled("Arrows:");
  ImGui::SameLine();
  if (ImGui::RadioButton("Move", &mode, 0)) setBoxHandleMode(st, BoxHandleMode::Move);
  ImGui::SameLine();
  if (ImGui::RadioButton("Resize", &mode, 1)) setBoxHandleMode(st, BoxHandleMode::Resize);
  noteWidget(ctx, "mode_resize");
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The arrows pull the box's max corner; the min corner stays");

  if (b.role == BoxRole::Port) {
    std::optional<AccessDraft> acc = boxAccess(e.draft, size_t(i));
    bool has = acc.has_value();
    if (ImGui::Checkbox("Reachable from outside (access)", &has)) {
      setPartBoxAccess(st, i,
                       has ? std::optional<AccessDraft>(defaultAccess(e.draft, size_t(i))) : std::nullopt);
    }
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Spec rule 6: a cable, a finger or a sensor must reach it once the case is closed");
    if (acc) {
      ImGui::Indent();
      AccessDraft a = *acc;
      if (directionCombo("Direction", a.dir)) setPartBoxAccess(st, i, a);
      if (fieldEdit(numberField("Clearance mm", a.clearance), rec)) {
        a.clearance = std::max(0.0, a.clearance);
        setPartBoxAccess(st, i, a, rec);
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Room for the plug's housing around the port (mm)");
      bool ownReach = a.reach.has_value();
      if (ImGui::Checkbox("Own reach", &ownReach)) {
        a.reach = ownReach ? std::optional<double>(4.0) : std::nullopt;
        setPartBoxAccess(st, i, a);
      }
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(
            "How far inside the outer surface its face may sit; default: wall thickness + 2 mm");
      if (a.reach) {
        ImGui::SameLine();
        double r = *a.reach;
        ImGui::SetNextItemWidth(-60.0f);
        if (fieldEdit(ImGui::InputDouble("mm##reach", &r, 0.0, 0.0, "%.1f"), rec)) {
          a.reach = std::max(0.0, r);
          setPartBoxAccess(st, i, a, rec);
        }
      } else {
        ImGui::SameLine();
        ImGui::TextDisabled("(wall + 2 mm)");
      }
      ImGui::Unindent();
    }
  }
  if (ImGui::Button("Duplicate")) duplicatePartSelection(st);
  ImGui::SameLine();
  if (ImGui::Button("Remove box")) removePartSelection(st);
  ImGui::PopID();
  ImGui::PopID();
}

void selectedFastener(PanelContext& ctx, int i) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  const Fastener f = e.draft.part.fasteners[size_t(i)];
  char title[64];
  std::snprintf(title, sizeof title, "SCREW %d", i + 1);
  heading(title);
  ImGui::PushID("screw");
  ImGui::PushID(i);
  Fastener g = f;
  bool rec = true;
  if (fieldEdit(vec3Field("Head", g.head), rec)) setPartFastener(st, i, g, rec);
  g = f;
  if (directionCombo("Direction", g.dir)) setPartFastener(st, i, g);
  g = f;
  if (fieldEdit(numberField("Length mm", g.length), rec)) setPartFastener(st, i, g, rec);
  g = f;
  if (fieldEdit(numberField("Radius mm", g.radius), rec)) setPartFastener(st, i, g, rec);
  ImGui::TextDisabled("Size:");
  for (const auto& p : fastenerPresets()) {
    ImGui::SameLine();
    if (ImGui::SmallButton(p.name)) {
      g = f;
      g.radius = 0.5 * p.diameter;
      setPartFastener(st, i, g);
    }
  }
  if (ImGui::Button("Duplicate")) duplicatePartSelection(st);
  ImGui::SameLine();
  if (ImGui::Button("Remove screw")) removePartSelection(st);
  ImGui::PopID();
  ImGui::PopID();
}

} // namespace

void noteWidget(PanelContext& ctx, const char* name) {
  const ImVec2 a = ImGui::GetItemRectMin(), b = ImGui::GetItemRectMax();
  ctx.widgetCentres.emplace_back(name, glm::vec2(0.5f * (a.x + b.x), 0.5f * (a.y + b.y)));
}

void drawPartEditorPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  const float s = ctx.uiScale;
  ImGui::PushFont(ctx.fonts.large);
  ImGui::TextUnformatted("Part editor");
  ImGui::PopFont();
  ImGui::PushTextWrapPos(0.0f);
  ImGui::TextDisabled("%s", e.origin.c_str());
  ImGui::PopTextWrapPos();
  ImGui::BeginDisabled(!e.problem.empty());
  if (button(ctx, e.dirty ? "Save *" : "Save", "save", ImVec2(100.0f * s, 0)))
    (void)savePart(st); // the status line and the panel say how it went
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("%s", e.problem.empty() ? "Write it to My parts (Ctrl+S)" : "Fix the problem first");
  ImGui::SameLine();
  if (button(ctx, "Close", "close", ImVec2(100.0f * s, 0))) closePartEditor(st);
  ImGui::SameLine();
  ImGui::BeginDisabled(!e.history.canUndo());
  if (ImGui::ArrowButton("##undo", ImGuiDir_Left)) undoPartEdit(st);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Undo %s (Ctrl+Z)", e.history.undoLabel().c_str());
  ImGui::SameLine();
  ImGui::BeginDisabled(!e.history.canRedo());
  if (ImGui::ArrowButton("##redo", ImGuiDir_Right)) redoPartEdit(st);
  ImGui::EndDisabled();
  if (ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled))
    ImGui::SetTooltip("Redo %s (Ctrl+Shift+Z)", e.history.redoLabel().c_str());
  ImGui::PushTextWrapPos(0.0f);
  if (e.problem.empty())
    ImGui::TextColored(kGreenText, "Loads: a valid part");
  else
    ImGui::TextColored(kRedText, "%s", e.problem.c_str());
  ImGui::PopTextWrapPos();

  ImGui::BeginChild("##part_editor", ImVec2(0, 0), false);
  heading("PART");
  partSettings(ctx);
  itemLists(ctx);
  if (e.selection.kind == PartItem::Box && size_t(e.selection.index) < e.draft.part.boxes.size())
    selectedBox(ctx, e.selection.index);
  else if (e.selection.kind == PartItem::Fastener &&
           size_t(e.selection.index) < e.draft.part.fasteners.size())
    selectedFastener(ctx, e.selection.index);
  else
    ImGui::TextDisabled("Click a box or a screw to edit it");
  ImGui::Dummy(ImVec2(0, 8.0f * s));
  ImGui::EndChild();
  if (!ImGui::IsAnyItemActive()) g_newActivation = true; // the next change starts a new undo step
}

void drawPartEditorOverlay(PanelContext& ctx) {
  AppState& st = ctx.state;
  const PartEditorState& e = st.partEditor;
  if (!e.open) return;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  ImDrawList* dl = ImGui::GetBackgroundDrawList();
  // The part's title, top left of the workspace.
  const std::string title =
      (e.draft.part.name.empty() ? e.draft.part.id : e.draft.part.name) + (e.dirty ? " *" : "");
  dl->AddRectFilled(ImVec2(ws.x + 10 * s, ws.y + 10 * s),
                    ImVec2(ws.x + 24 * s + ImGui::CalcTextSize(title.c_str()).x + 110 * s, ws.y + 38 * s),
                    IM_COL32(18, 20, 24, 190), 6.0f * s);
  dl->AddText(ImVec2(ws.x + 18 * s, ws.y + 16 * s), IM_COL32(150, 200, 255, 255), "PART EDITOR");
  dl->AddText(ImVec2(ws.x + 18 * s + ImGui::CalcTextSize("PART EDITOR").x + 10 * s, ws.y + 16 * s),
              IM_COL32(235, 238, 242, 255), title.c_str());
  // Box numbers (and names) at their centres, where they face the camera.
  const Component& c = e.draft.part;
  for (size_t i = 0; i < c.boxes.size(); ++i) {
    const Vec3 centre = 0.5 * (c.boxes[i].box.lo + c.boxes[i].box.hi);
    const glm::vec3 p = st.camera.project(toGlm(centre));
    if (p.z < -1.0f || p.z > 1.0f) continue;
    const std::string& nm = boxName(e.draft, i);
    const std::string text = std::to_string(i + 1) + (nm.empty() ? "" : " " + nm);
    const ImVec2 ts = ImGui::CalcTextSize(text.c_str());
    const ImVec2 at(ws.x + p.x - 0.5f * ts.x, ws.y + p.y - 0.5f * ts.y);
    if (!ws.contains(at.x, at.y)) continue;
    dl->AddRectFilled(ImVec2(at.x - 3 * s, at.y - 1 * s), ImVec2(at.x + ts.x + 3 * s, at.y + ts.y + 1 * s),
                      IM_COL32(18, 20, 24, 150), 3.0f * s);
    dl->AddText(at, IM_COL32(240, 242, 246, 255), text.c_str());
  }
}

void drawPartEditorDialogs(PanelContext& ctx) {
  AppState& st = ctx.state;
  PartEditorState& e = st.partEditor;
  if (!e.confirmClose) return;
  const float s = ctx.uiScale;
  if (!ImGui::IsPopupOpen("Unsaved part")) ImGui::OpenPopup("Unsaved part");
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  if (ImGui::BeginPopupModal("Unsaved part", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
    ImGui::Text("'%s' has unsaved changes.",
                e.draft.part.name.empty() ? e.draft.part.id.c_str() : e.draft.part.name.c_str());
    ImGui::TextDisabled("Discard them?");
    ImGui::Spacing();
    const bool discard = ImGui::Button("Discard", ImVec2(110.0f * s, 0));
    ImGui::SameLine();
    const bool keep = ImGui::Button("Cancel", ImVec2(110.0f * s, 0));
    if (discard || keep) {
      answerPartDiscard(st, discard);
      ImGui::CloseCurrentPopup();
    }
    ImGui::EndPopup();
  }
}

} // namespace mw::ui
