#include "ui/view/panels.h"

#include "ui/jobs/jobs.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"
#include "ui/state/issue_text.h"
#include "ui/state/part_editor.h"
#include "ui/view/file_dialog.h"
#include "ui/view/icons.h"
#include "ui/view/inspector.h"
#include "ui/view/part_editor_panel.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <string>

namespace mw::ui {
namespace {

constexpr ImGuiWindowFlags kPanelFlags =
    ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
    ImGuiWindowFlags_NoCollapse | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoBringToFrontOnFocus;

const ImVec4 kAccent(0.259f, 0.525f, 0.957f, 1.0f);
const ImVec4 kError(0.96f, 0.42f, 0.40f, 1.0f);
const ImVec4 kDeep(0.090f, 0.096f, 0.108f, 1.0f);

void placeWindow(const Rect& r) {
  ImGui::SetNextWindowPos(ImVec2(r.x, r.y));
  ImGui::SetNextWindowSize(ImVec2(r.w, r.h));
}

void disabledTooltip(PanelContext& ctx, Action a) {
  if (!ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled)) return;
  const char* why = disabledReason(ctx.state, ctx.services, a);
  ImGui::SetTooltip("%s", why[0] ? why : actionInfo(a).tooltip);
}

// The menu headers and the enabled items are in MW_GUI_TRACE ("widget menu-Edit", "widget
// menuitem-N" with N the Action): the soak opens menus and picks items.
void menuItem(PanelContext& ctx, Action a, const char* label = nullptr) {
  const ActionInfo& info = actionInfo(a);
  const bool enabled = isEnabled(ctx.state, ctx.services, a);
  if (ImGui::MenuItem(label ? label : info.label, info.shortcutText, isChecked(ctx.state, a), enabled))
    ctx.actions.push_back(a);
  if (enabled) noteWidget(ctx, ("menuitem-" + std::to_string(int(a))).c_str());
  if (!enabled) disabledTooltip(ctx, a);
}

bool beginMenu(PanelContext& ctx, const char* name) {
  const bool open = ImGui::BeginMenu(name);
  noteWidget(ctx, (std::string("menu-") + name).c_str());
  return open;
}

void sectionLabel(const char* text) {
  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(text);
  ImGui::PopStyleColor();
}

// A full-width tool-bar button: icon, label, shortcut; pressed look for the active tool.
void toolButton(PanelContext& ctx, Action a, const char* labelOverride = nullptr, bool iconState = false) {
  const ActionInfo& info = actionInfo(a);
  const bool enabled = isEnabled(ctx.state, ctx.services, a);
  const bool checked = isChecked(ctx.state, a);
  const float s = ctx.uiScale;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  const ImVec2 size(ImGui::GetContentRegionAvail().x, 32.0f * s);
  ImGui::PushID(int(a));
  ImGui::BeginDisabled(!enabled);
  if (ImGui::InvisibleButton("##tool", size)) ctx.actions.push_back(a);
  if (enabled) traceButton(ctx, a);
  ImGui::EndDisabled();
  const bool hovered = ImGui::IsItemHovered(ImGuiHoveredFlags_AllowWhenDisabled);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  const ImVec2 q(p.x + size.x, p.y + size.y);
  if (checked)
    dl->AddRectFilled(p, q, ImGui::GetColorU32(ImVec4(kAccent.x, kAccent.y, kAccent.z, 0.30f)), 4.0f * s);
  else if (hovered && enabled)
    dl->AddRectFilled(p, q, ImGui::GetColorU32(ImGuiCol_FrameBgHovered), 4.0f * s);
  if (checked) dl->AddRectFilled(p, ImVec2(p.x + 3.0f * s, q.y), ImGui::GetColorU32(kAccent), 2.0f * s);
  const ImU32 ink = ImGui::GetColorU32(enabled ? ImGuiCol_Text : ImGuiCol_TextDisabled);
  const float icon = 18.0f * s;
  drawActionIcon(dl, ImVec2(p.x + 10.0f * s, p.y + 0.5f * (size.y - icon)), icon, a, ink, iconState);
  const char* label = labelOverride ? labelOverride : info.label;
  const float th = ImGui::GetTextLineHeight();
  dl->AddText(ImVec2(p.x + 38.0f * s, p.y + 0.5f * (size.y - th)), ink, label);
  if (info.shortcutText[0]) {
    const float w = ImGui::CalcTextSize(info.shortcutText).x;
    dl->AddText(ImVec2(q.x - w - 10.0f * s, p.y + 0.5f * (size.y - th)),
                ImGui::GetColorU32(ImGuiCol_TextDisabled), info.shortcutText);
  }
  if (hovered) {
    const char* why = disabledReason(ctx.state, ctx.services, a);
    ImGui::SetTooltip("%s", why[0] ? why : info.tooltip);
  }
  ImGui::PopID();
}

std::string titleCase(std::string s) {
  bool start = true;
  for (char& c : s) {
    if (c == '_' || c == '-') c = ' ';
    if (start && std::isalpha(static_cast<unsigned char>(c)))
      c = char(std::toupper(static_cast<unsigned char>(c)));
    start = c == ' ';
  }
  return s;
}

bool matchesFilter(const PartInfo& p, const std::string& filter) {
  if (filter.empty()) return true;
  auto lower = [](std::string s) {
    for (char& c : s) c = char(std::tolower(static_cast<unsigned char>(c)));
    return s;
  };
  const std::string f = lower(filter);
  return lower(p.name).find(f) != std::string::npos || lower(p.id).find(f) != std::string::npos ||
         p.category.find(f) != std::string::npos;
}

void partRow(PanelContext& ctx, int index) {
  const PartInfo& part = ctx.state.library.parts[size_t(index)];
  const float s = ctx.uiScale;
  const float rowH = 40.0f * s, icon = 28.0f * s;
  const ImVec2 p = ImGui::GetCursorScreenPos();
  ImGui::PushID(index);
  ImGui::Selectable("##part", false, ImGuiSelectableFlags_AllowDoubleClick, ImVec2(0.0f, rowH));
  if (ImGui::IsItemVisible()) {
    const ImVec2 mn = ImGui::GetItemRectMin(), mx = ImGui::GetItemRectMax();
    ctx.rowCentres.emplace_back(index, glm::vec2(0.5f * (mn.x + mx.x), 0.5f * (mn.y + mx.y)));
  }
  const bool hovered = ImGui::IsItemHovered();
  if (hovered && ImGui::IsMouseDoubleClicked(0)) {
    const Rect& ws = ctx.layout.workspace;
    ctx.drop = PartDrop{index, glm::vec2(ws.x + 0.5f * ws.w, ws.y + 0.5f * ws.h)};
  }
  if (part.kind == PartKind::Component && ImGui::BeginPopupContextItem("##part_menu")) {
    if (ImGui::MenuItem(part.user ? "Edit part..." : "Edit a copy in My parts..."))
      (void)openPartEditor(ctx.state, part); // a refusal is on the status line
    ImGui::EndPopup();
  }
  if (ImGui::BeginDragDropSource()) {
    ImGui::SetDragDropPayload(kPartPayload, &index, sizeof index);
    const ImVec2 c = ImGui::GetCursorScreenPos();
    drawPartIcon(ImGui::GetWindowDrawList(), c, 20.0f * s, partIconFor(part.category, part.id));
    ImGui::Dummy(ImVec2(20.0f * s, 20.0f * s));
    ImGui::SameLine();
    ImGui::TextUnformatted(part.name.c_str());
    ImGui::EndDragDropSource();
  } else if (hovered) {
    ImGui::BeginTooltip();
    ImGui::TextUnformatted(part.name.c_str());
    ImGui::TextDisabled("%s  (%s)", part.id.c_str(), part.category.c_str());
    ImGui::Text("%s", formatSize(part.size).c_str());
    if (part.kind == PartKind::Component) {
      ImGui::Text("%d box%s, %d port%s, %d fastener%s%s", part.boxCount, part.boxCount == 1 ? "" : "es",
                  part.portCount, part.portCount == 1 ? "" : "s", part.fastenerCount,
                  part.fastenerCount == 1 ? "" : "s", part.mount ? ", printed mount" : "");
    }
    ImGui::TextDisabled(part.kind == PartKind::Component
                            ? "Drag into the workspace, or double-click; right-click to edit"
                            : "Drag into the workspace, or double-click");
    ImGui::EndTooltip();
  }
  if (!ImGui::IsItemVisible()) { // scrolled out: nothing to draw (the icons are many triangles)
    ImGui::PopID();
    return;
  }
  ImDrawList* dl = ImGui::GetWindowDrawList();
  drawPartIcon(dl, ImVec2(p.x + 4.0f * s, p.y + 0.5f * (rowH - icon)), icon,
               partIconFor(part.category, part.id));
  const float tx = p.x + icon + 14.0f * s, lh = ImGui::GetTextLineHeight();
  const float top = p.y + 0.5f * (rowH - 2.0f * lh - 1.0f * s);
  dl->PushClipRect(p, ImVec2(p.x + ImGui::GetContentRegionAvail().x, p.y + rowH), true);
  dl->AddText(ImVec2(tx, top), ImGui::GetColorU32(ImGuiCol_Text), part.name.c_str());
  dl->AddText(ImVec2(tx, top + lh + 1.0f * s), ImGui::GetColorU32(ImGuiCol_TextDisabled),
              formatSize(part.size).c_str());
  dl->PopClipRect();
  ImGui::PopID();
}

void dashedRect(ImDrawList* dl, ImVec2 a, ImVec2 b, ImU32 col, float dash, float thickness) {
  auto line = [&](ImVec2 p, ImVec2 q) {
    const float len = std::hypot(q.x - p.x, q.y - p.y);
    const ImVec2 d((q.x - p.x) / len, (q.y - p.y) / len);
    for (float t = 0.0f; t < len; t += 2.0f * dash) {
      const float e = std::min(t + dash, len);
      dl->AddLine(ImVec2(p.x + d.x * t, p.y + d.y * t), ImVec2(p.x + d.x * e, p.y + d.y * e), col, thickness);
    }
  };
  line(a, ImVec2(b.x, a.y));
  line(ImVec2(b.x, a.y), b);
  line(b, ImVec2(a.x, b.y));
  line(ImVec2(a.x, b.y), a);
}

void centredText(ImDrawList* dl, ImFont* font, float size, ImVec2 centre, ImU32 col, const char* text) {
  const ImVec2 ts = font->CalcTextSizeA(size, 1e9f, 0.0f, text);
  dl->AddText(font, size, ImVec2(centre.x - 0.5f * ts.x, centre.y - 0.5f * ts.y), col, text);
}

// World axes at the workspace's lower-left corner, turning with the camera.
void axesGizmo(PanelContext& ctx, ImDrawList* dl) {
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale, len = 26.0f * s;
  const ImVec2 o(ws.x + 44.0f * s, ws.bottom() - 44.0f * s);
  const glm::mat4 view = ctx.state.camera.view();
  struct Axis {
    glm::vec3 dir;
    ImU32 col;
    const char* name;
    float depth;
  } axes[3] = {{{1, 0, 0}, IM_COL32(230, 92, 86, 255), "x", 0},
               {{0, 1, 0}, IM_COL32(110, 200, 100, 255), "y", 0},
               {{0, 0, 1}, IM_COL32(96, 148, 240, 255), "z", 0}};
  for (auto& a : axes) a.depth = (view * glm::vec4(a.dir, 0.0f)).z;
  std::sort(std::begin(axes), std::end(axes), [](const Axis& a, const Axis& b) { return a.depth < b.depth; });
  dl->AddCircleFilled(o, len + 12.0f * s, IM_COL32(20, 22, 26, 110), 32);
  for (const auto& a : axes) { // far first, so the near axis is drawn on top
    const glm::vec4 v = view * glm::vec4(a.dir, 0.0f);
    const ImVec2 tip(o.x + v.x * len, o.y - v.y * len);
    dl->AddLine(o, tip, a.col, 2.0f * s);
    dl->AddCircleFilled(tip, 7.0f * s, a.col, 16);
    const ImVec2 ts = ImGui::CalcTextSize(a.name);
    dl->AddText(ImVec2(tip.x - 0.5f * ts.x, tip.y - 0.5f * ts.y), IM_COL32(20, 22, 26, 255), a.name);
  }
}

// The Measure tool's points, the line between them and the distance, over the 3-D view.
void drawMeasurement(PanelContext& ctx, ImDrawList* dl) {
  const AppState& st = ctx.state;
  if (st.tool != Tool::Measure || st.measure.points.empty()) return;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  dl->PushClipRect(ImVec2(ws.x, ws.y), ImVec2(ws.right(), ws.bottom()), true);
  std::vector<ImVec2> px;
  for (const MeasurePoint& m : st.measure.points) {
    const glm::vec3 p = st.camera.project(m.point);
    if (p.z < -1.0f || p.z > 1.0f) {
      dl->PopClipRect();
      return;
    }
    px.emplace_back(ws.x + p.x, ws.y + p.y);
  }
  const ImU32 ink = IM_COL32(255, 214, 90, 255), shadow = IM_COL32(10, 12, 16, 200);
  if (px.size() == 2) {
    dl->AddLine(px[0], px[1], shadow, 4.0f * s);
    dl->AddLine(px[0], px[1], ink, 2.0f * s);
  }
  for (const ImVec2& q : px) {
    dl->AddCircleFilled(q, 5.0f * s, shadow, 16);
    dl->AddCircleFilled(q, 3.5f * s, ink, 16);
  }
  if (px.size() == 2) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.1f mm", double(st.measure.distance()));
    std::string label = buf;
    if (st.measure.facesParallel()) {
      std::snprintf(buf, sizeof buf, "  (faces %.1f mm apart)", double(st.measure.faceGap()));
      label += buf;
    }
    ImFont* font = ctx.fonts.large;
    const ImVec2 ts = font->CalcTextSizeA(font->FontSize, 1e9f, 0.0f, label.c_str());
    const ImVec2 mid(0.5f * (px[0].x + px[1].x), 0.5f * (px[0].y + px[1].y) - 18.0f * s);
    const ImVec2 a(mid.x - 0.5f * ts.x - 8.0f * s, mid.y - 0.5f * ts.y - 4.0f * s);
    const ImVec2 b(mid.x + 0.5f * ts.x + 8.0f * s, mid.y + 0.5f * ts.y + 4.0f * s);
    dl->AddRectFilled(a, b, IM_COL32(20, 22, 26, 220), 5.0f * s);
    dl->AddRect(a, b, ink, 5.0f * s, 0, 1.2f * s);
    dl->AddText(font, font->FontSize, ImVec2(mid.x - 0.5f * ts.x, mid.y - 0.5f * ts.y), ink, label.c_str());
  }
  dl->PopClipRect();
}

} // namespace

void traceButton(PanelContext& ctx, Action a) {
  const ImVec2 lo = ImGui::GetItemRectMin(), hi = ImGui::GetItemRectMax();
  ctx.buttonCentres.emplace_back(a, glm::vec2(0.5f * (lo.x + hi.x), 0.5f * (lo.y + hi.y)));
}

void drawToolPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  placeWindow(ctx.layout.left);
  // No background: the frame starts by clearing the window to WindowBg, and a full-height fill
  // blended by software GL costs as much as the backdrop (issue 16, item 12).
  ImGui::Begin("Tools", nullptr, kPanelFlags | ImGuiWindowFlags_MenuBar | ImGuiWindowFlags_NoBackground);
  if (ImGui::BeginMenuBar()) {
    if (beginMenu(ctx, "File")) {
      menuItem(ctx, Action::FileNew);
      menuItem(ctx, Action::FileOpen);
      ImGui::Separator();
      menuItem(ctx, Action::FileSave);
      menuItem(ctx, Action::FileSaveAs);
      ImGui::Separator();
      menuItem(ctx, Action::ExportStl);
      menuItem(ctx, Action::ExportBom);
      ImGui::Separator();
      menuItem(ctx, Action::Quit);
      ImGui::EndMenu();
    }
    if (beginMenu(ctx, "Edit")) {
      const bool pe = st.partEditor.open; // Undo and Redo act on the part being edited
      const std::string undoLabel = pe ? st.partEditor.history.undoLabel() : st.history.undoLabel();
      const std::string redoLabel = pe ? st.partEditor.history.redoLabel() : st.history.redoLabel();
      const std::string undo = undoLabel.empty() ? "Undo" : "Undo " + undoLabel;
      const std::string redo = redoLabel.empty() ? "Redo" : "Redo " + redoLabel;
      menuItem(ctx, Action::Undo, undo.c_str());
      menuItem(ctx, Action::Redo, redo.c_str());
      ImGui::Separator();
      menuItem(ctx, Action::EditCopy);
      menuItem(ctx, Action::EditPaste);
      menuItem(ctx, Action::EditDuplicate);
      menuItem(ctx, Action::Delete);
      menuItem(ctx, Action::EditSelectAll);
      ImGui::Separator();
      menuItem(ctx, Action::ViewToggleSnap, "Snap to Walls and Parts");
      ImGui::EndMenu();
    }
    if (beginMenu(ctx, "View")) {
      menuItem(ctx, Action::ViewFit);
      menuItem(ctx, Action::ViewIso);
      ImGui::Separator();
      menuItem(ctx, Action::ViewFront);
      menuItem(ctx, Action::ViewBack);
      menuItem(ctx, Action::ViewLeft);
      menuItem(ctx, Action::ViewRight);
      menuItem(ctx, Action::ViewTop);
      menuItem(ctx, Action::ViewBottom);
      ImGui::Separator();
      menuItem(ctx, Action::ViewToggleOrtho);
      ImGui::Separator();
      menuItem(ctx, Action::ViewToggleGrid);
      menuItem(ctx, Action::ViewTogglePaths);
      menuItem(ctx, Action::ViewToggleEnclosure);
      menuItem(ctx, Action::ViewToggleSweeps);
      ImGui::EndMenu();
    }
    if (beginMenu(ctx, "Help")) {
      menuItem(ctx, Action::HelpControls);
      menuItem(ctx, Action::HelpAbout);
      ImGui::EndMenu();
    }
    ImGui::EndMenuBar();
  }

  if (st.partEditor.open) { // the part editor takes the panel; the menus stay
    drawPartEditorPanel(ctx);
    ImGui::End();
    return;
  }
  sectionLabel("MANUAL DESIGN");
  toolButton(ctx, Action::ToolSelect);
  toolButton(ctx, Action::ToolMove);
  toolButton(ctx, Action::ToolRotate);
  toolButton(ctx, Action::ToolMeasure);
  sectionLabel("AUTOMATIC DESIGN");
  toolButton(ctx, Action::Automatic);
  const bool paused = st.automatic == AutoState::Paused;
  toolButton(ctx, Action::PauseResume, paused ? "Resume" : "Pause", paused);
  sectionLabel("ASSEMBLY");
  toolButton(ctx, Action::Plan);
  toolButton(ctx, Action::InsertionMap);
  toolButton(ctx, Action::Animate, st.animating ? "Stop" : nullptr);
  sectionLabel("VIEW");
  toolButton(ctx, Action::ViewFit);
  drawInspector(ctx);
  ImGui::End();
}

void drawPartsPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  const PartLibrary& lib = st.library;
  const float s = ctx.uiScale;
  placeWindow(ctx.layout.right);
  ImGui::Begin("Parts", nullptr, kPanelFlags | ImGuiWindowFlags_NoBackground); // as the tool panel
  ImGui::PushFont(ctx.fonts.large);
  ImGui::TextUnformatted("Parts");
  ImGui::PopFont();
  ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize("Rescan").x -
                  2.0f * ImGui::GetStyle().FramePadding.x);
  if (ImGui::SmallButton("Rescan")) ctx.rescanLibrary = true;
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Read %s/enclosures and /components again", lib.assetsDir.c_str());
  std::string& filter = st.paletteFilter;
  ImGui::SetNextItemWidth(-1.0f);
  ImGui::InputTextWithHint("##filter", "Filter by name or category", &filter);
  if (ImGui::IsItemVisible()) {
    const ImVec2 mn = ImGui::GetItemRectMin(), mx = ImGui::GetItemRectMax();
    ctx.filterCentre = glm::vec2(0.5f * (mn.x + mx.x), 0.5f * (mn.y + mx.y));
  }
  ImGui::Spacing();

  ImGui::BeginChild("##list", ImVec2(0, 0), false);
  const int enclosures = lib.count(PartKind::Enclosure), components = lib.count(PartKind::Component);
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Enclosures")) {
    if (enclosures == 0) ImGui::TextDisabled("None in assets/enclosures yet");
    for (size_t i = 0; i < lib.parts.size(); ++i)
      if (lib.parts[i].kind == PartKind::Enclosure && matchesFilter(lib.parts[i], filter))
        partRow(ctx, int(i));
  }
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("My parts")) { // the user's own, first: what they reach for most
    if (ImGui::SmallButton("New Part")) (void)openNewPart(st); // a refusal is on the status line
    noteWidget(ctx, "new_part");
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("Make a part of your own in the part editor (saved in %s)", lib.userDir.c_str());
    int mine = 0;
    for (size_t i = 0; i < lib.parts.size(); ++i)
      if (lib.parts[i].user && matchesFilter(lib.parts[i], filter)) {
        partRow(ctx, int(i));
        ++mine;
      }
    if (mine == 0) {
      ImGui::PushTextWrapPos(0.0f);
      ImGui::TextDisabled("None yet: New Part, Edit on a component (right-click), or drop a .kicad_pcb board "
                          "on the window");
      ImGui::PopTextWrapPos();
    }
  }
  ImGui::SetNextItemOpen(true, ImGuiCond_Once);
  if (ImGui::CollapsingHeader("Components")) {
    if (components == 0) ImGui::TextDisabled("None in assets/components yet");
    std::string category;
    for (size_t i = 0; i < lib.parts.size(); ++i) {
      const PartInfo& p = lib.parts[i];
      if (p.kind != PartKind::Component || p.user || !matchesFilter(p, filter)) continue;
      if (p.category != category) { // parts are sorted by category: a heading per run
        category = p.category;
        ImGui::Spacing();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextUnformatted(titleCase(category).c_str());
        ImGui::PopStyleColor();
      }
      partRow(ctx, int(i));
    }
  }
  if (!lib.problems.empty()) {
    ImGui::Spacing();
    ImGui::PushStyleColor(ImGuiCol_Text, kError);
    char head[64];
    std::snprintf(head, sizeof head, "%zu file%s not readable###problems", lib.problems.size(),
                  lib.problems.size() == 1 ? "" : "s");
    const bool open = ImGui::CollapsingHeader(head);
    ImGui::PopStyleColor();
    if (open) {
      ImGui::PushTextWrapPos(0.0f);
      for (const auto& msg : lib.problems) ImGui::TextDisabled("%s", msg.c_str());
      ImGui::PopTextWrapPos();
    }
  }
  ImGui::Dummy(ImVec2(0, 8.0f * s));
  ImGui::EndChild();
  ImGui::End();
}

void drawStatusBar(PanelContext& ctx) {
  const AppState& st = ctx.state;
  placeWindow(ctx.layout.status);
  ImGui::PushStyleColor(ImGuiCol_WindowBg, kDeep);
  ImGui::PushStyleVar(ImGuiStyleVar_WindowPadding, ImVec2(10.0f * ctx.uiScale, 0.0f));
  ImGui::Begin("Status", nullptr,
               kPanelFlags | ImGuiWindowFlags_NoScrollbar | ImGuiWindowFlags_NoScrollWithMouse);
  const float h = ImGui::GetWindowHeight(), lh = ImGui::GetTextLineHeight();
  const char* tool = st.tool == Tool::Select   ? "Select"
                     : st.tool == Tool::Move   ? "Move"
                     : st.tool == Tool::Rotate ? "Rotate"
                                               : "Measure";
  std::string right = std::string("Tool: ") + tool;
  if (st.automatic != AutoState::Idle)
    right += st.automatic == AutoState::Running ? "  |  Optimizing" : "  |  Paused";
  if (st.document && st.document->device && st.automatic == AutoState::Idle)
    right += st.checkPending     ? "  |  checking"
             : st.analysis.valid ? "  |  VALID"
                                 : "  |  " + std::to_string(st.analysis.report.issues.size()) + " issue(s)";
  if (st.document) {
    right += "  |  " + st.document->name + (st.document->dirty ? " *" : "");
  } else {
    right += "  |  No design";
  }
  char parts[48];
  std::snprintf(parts, sizeof parts, "  |  %d enclosures, %d components",
                st.library.count(PartKind::Enclosure), st.library.count(PartKind::Component));
  right += parts;
  const float w = ImGui::CalcTextSize(right.c_str()).x;
  // A long message (an import summary) is cut where the right part starts; hovering shows it all.
  const ImVec2 wp = ImGui::GetWindowPos();
  ImGui::PushClipRect(wp, ImVec2(wp.x + ImGui::GetWindowWidth() - w - 30.0f * ctx.uiScale, wp.y + h), true);
  ImGui::SetCursorPosY(0.5f * (h - lh));
  if (st.statusIsError)
    ImGui::TextColored(kError, "%s", st.status.c_str());
  else
    ImGui::TextUnformatted(st.status.c_str());
  ImGui::PopClipRect();
  if (ImGui::IsItemHovered() &&
      ImGui::GetItemRectSize().x > ImGui::GetWindowWidth() - w - 40.0f * ctx.uiScale)
    ImGui::SetTooltip("%s", st.status.c_str());
  ImGui::SameLine(
      std::max(ImGui::GetWindowWidth() - w - 10.0f * ctx.uiScale, ImGui::GetCursorPosX() + 20.0f));
  ImGui::SetCursorPosY(0.5f * (h - lh));
  ImGui::TextDisabled("%s", right.c_str());
  ImGui::End();
  ImGui::PopStyleVar();
  ImGui::PopStyleColor();
}

void drawWorkspaceOverlay(PanelContext& ctx) {
  AppState& st = ctx.state;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  ImDrawList* dl = ImGui::GetBackgroundDrawList(); // over the 3-D view, under every window
  const ImGuiPayload* payload = ImGui::GetDragDropPayload();
  const bool dragging = payload && payload->IsDataType(kPartPayload);
  const ImVec2 mouse = ImGui::GetIO().MousePos;
  const bool overWorkspace =
      ws.contains(mouse.x, mouse.y) && !ImGui::IsWindowHovered(ImGuiHoveredFlags_AnyWindow);

  if (!st.scene.hasEnclosure() && !st.partEditor.open) {
    const ImVec2 c(ws.x + 0.5f * ws.w, ws.y + 0.5f * ws.h);
    const float bw = std::min(440.0f * s, ws.w - 40.0f * s), bh = 132.0f * s;
    const ImVec2 a(c.x - 0.5f * bw, c.y - 0.5f * bh), b(c.x + 0.5f * bw, c.y + 0.5f * bh);
    const bool hot = dragging && overWorkspace;
    const ImU32 edge = hot ? ImGui::GetColorU32(kAccent) : IM_COL32(200, 206, 216, 110);
    dl->AddRectFilled(a, b, hot ? IM_COL32(66, 134, 244, 40) : IM_COL32(18, 20, 24, 90), 10.0f * s);
    dashedRect(dl, a, b, edge, 9.0f * s, 1.5f * s);
    ImFont* big = ctx.fonts.large;
    centredText(dl, big, big->FontSize, ImVec2(c.x, c.y - 14.0f * s), IM_COL32(226, 230, 236, 235),
                "Drag an enclosure here");
    const char* sub = st.library.count(PartKind::Enclosure) > 0 ? "from the Parts palette on the right"
                                                                : "(assets/enclosures has no enclosures yet)";
    ImFont* reg = ctx.fonts.regular;
    centredText(dl, reg, reg->FontSize, ImVec2(c.x, c.y + 18.0f * s), IM_COL32(170, 176, 186, 220), sub);
  }
  if (dragging && overWorkspace) {
    dl->AddRect(ImVec2(ws.x + 2.0f, ws.y + 2.0f), ImVec2(ws.right() - 2.0f, ws.bottom() - 2.0f),
                ImGui::GetColorU32(kAccent), 0.0f, 0, 2.0f * s);
    if (ImGui::IsMouseReleased(0)) {
      int index = -1;
      std::memcpy(&index, payload->Data, sizeof index);
      if (index >= 0 && size_t(index) < st.library.parts.size())
        ctx.drop = PartDrop{index, glm::vec2(mouse.x, mouse.y)};
    }
  }
  axesGizmo(ctx, dl);
  drawMeasurement(ctx, dl);

  // Why a red part is red: the checker's short reasons for the part under the pointer.
  if (!dragging && overWorkspace && st.hoveredItem >= 0 && size_t(st.hoveredItem) < st.scene.items.size() &&
      st.document && !st.anim.active && !st.partEditor.open) {
    const int owner = st.scene.items[size_t(st.hoveredItem)].owner;
    if (owner >= 0) {
      const auto issues = st.analysis.issuesOf(owner);
      const auto loose = loosePartsShown(st);
      const LoosePart* lp = std::find(loose.begin(), loose.end(), owner) != loose.end()
                                ? st.extras.data.looseOf(owner)
                                : nullptr;
      const auto tools = st.automatic == AutoState::Running ? std::vector<const ToolAccessIssue*>{}
                                                            : st.extras.data.toolIssuesOf(owner);
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 36.0f); // never wider than the screen
      ImGui::TextUnformatted(componentLabel(*st.document, owner).c_str());
      if (lp) ImGui::TextColored(ImVec4(0.98f, 0.86f, 0.30f, 1.0f), "%s", looseText(*lp, true).c_str());
      std::vector<std::string> toolText;
      for (const auto* t : tools) toolText.push_back(t->message);
      for (const auto& l : tooltipLines(toolText))
        ImGui::TextColored(ImVec4(1.0f, 0.70f, 0.30f, 1.0f), "%s", l.c_str());
      if (issues.empty()) {
        if (!lp && tools.empty())
          ImGui::TextDisabled(st.automatic == AutoState::Running ? "optimizing" : "no conflict");
      } else {
        for (const auto& l : tooltipLines(issueReasons(*st.document, st.analysis, owner)))
          ImGui::TextColored(kError, "%s", l.c_str());
      }
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    }
  }
}

void drawDialogs(PanelContext& ctx) {
  AppState& st = ctx.state;
  const float s = ctx.uiScale;
  const ImVec2 centre = ImGui::GetMainViewport()->GetCenter();

  // Open / Save As / Export: the file browser, one modal titled by purpose (view/file_dialog.cpp).
  drawFileDialog(ctx);

  if (st.confirmDiscard != Action::Count) {
    if (!ImGui::IsPopupOpen("Unsaved changes")) ImGui::OpenPopup("Unsaved changes");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Unsaved changes", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::Text("'%s' has unsaved changes.", st.document ? st.document->name.c_str() : "");
      ImGui::TextDisabled("Save them first?");
      ImGui::Spacing();
      const bool save = ImGui::Button("Save", ImVec2(110.0f * s, 0));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip(st.document && st.document->path.empty() ? "Choose where to save, then go on"
                                                                   : "Save, then go on");
      ImGui::SameLine();
      const bool discard = ImGui::Button("Discard", ImVec2(110.0f * s, 0));
      ImGui::SameLine();
      const bool keep = ImGui::Button("Cancel", ImVec2(110.0f * s, 0)) ||
                        ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape));
      if (save || discard || keep) {
        ImGui::CloseCurrentPopup();
        answerUnsaved(st, ctx.services,
                      save      ? UnsavedAnswer::Save
                      : discard ? UnsavedAnswer::Discard
                                : UnsavedAnswer::Cancel);
      }
      ImGui::EndPopup();
    }
  }

  if (st.recovery.open) {
    if (!ImGui::IsPopupOpen("Recover unsaved changes?")) ImGui::OpenPopup("Recover unsaved changes?");
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::BeginPopupModal("Recover unsaved changes?", nullptr, ImGuiWindowFlags_AlwaysAutoResize)) {
      ImGui::TextUnformatted(st.recovery.projectPath.c_str());
      ImGui::PushTextWrapPos(520.0f * s);
      ImGui::TextDisabled("%s: Mountwise was closed before these changes were saved.",
                          st.recovery.reason.c_str());
      ImGui::PopTextWrapPos();
      ImGui::Spacing();
      const bool recover = ImGui::Button("Recover", ImVec2(110.0f * s, 0));
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Open the autosave (unsaved: Ctrl+S keeps it)");
      ImGui::SameLine();
      const bool discard = ImGui::Button("Discard", ImVec2(110.0f * s, 0));
      if (ImGui::IsItemHovered())
        ImGui::SetTooltip("Delete the autosave and keep the project as it was saved");
      if (recover || discard) {
        answerRecovery(st, recover);
        ImGui::CloseCurrentPopup();
      }
      ImGui::EndPopup();
    }
  }

  if (st.showAbout) {
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("About Mountwise", &st.showAbout,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                         ImGuiWindowFlags_NoSavedSettings)) {
      ImGui::PushFont(ctx.fonts.large);
      ImGui::TextUnformatted("Mountwise");
      ImGui::PopFont();
      ImGui::TextUnformatted("Place parts in a 3-D printed enclosure, plan how they go in,\nand export the "
                             "enclosure with its mounts for printing.");
      ImGui::Spacing();
      ImGui::TextDisabled("OpenGL %s", ctx.glInfo.c_str());
      ImGui::TextDisabled("Dear ImGui %s", IMGUI_VERSION);
    }
    ImGui::End();
  }

  if (st.showControls) {
    ImGui::SetNextWindowPos(centre, ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
    if (ImGui::Begin("Controls", &st.showControls,
                     ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoCollapse |
                         ImGuiWindowFlags_NoSavedSettings)) {
      if (ImGui::BeginTable("##controls", 2, ImGuiTableFlags_RowBg | ImGuiTableFlags_BordersInnerV)) {
        for (const ControlRow& r : controlRows()) { // every shortcut the actions have (actions.cpp)
          ImGui::TableNextRow();
          ImGui::TableNextColumn();
          ImGui::TextUnformatted(r.keys.c_str());
          ImGui::TableNextColumn();
          ImGui::TextDisabled("%s", r.what.c_str());
        }
        ImGui::EndTable();
      }
    }
    ImGui::End();
  }
}

void collectShortcuts(PanelContext& ctx) {
  const ImGuiIO& io = ImGui::GetIO();
  if (ctx.state.prompt.isOpen() || ctx.state.confirmDiscard != Action::Count || ctx.state.recovery.open ||
      ctx.state.partEditor.confirmClose)
    return;
  // A text field has the keyboard when ImGui said so last frame, or when a widget became active in
  // this very frame (the click that focused the filter and the first letter can share a frame).
  const bool typing = io.WantTextInput || io.WantCaptureKeyboard || ImGui::IsAnyItemActive();
  for (const auto& [key, mods] : ctx.keyPresses) {
    const bool ctrl = (mods & 0x0002) != 0, shift = (mods & 0x0001) != 0; // GLFW_MOD_CONTROL, GLFW_MOD_SHIFT
    const Action a = actionForShortcut(key, ctrl, shift);
    if (a == Action::Count) continue;
    // Plain keys and the editing chords (Ctrl+A, C, V, X, Z) belong to a focused field; the other
    // chords (Ctrl+S, Ctrl+O ...) never do.
    if (typing && (!ctrl || isTextEditingChord(key, ctrl, shift))) continue;
    ctx.actions.push_back(a);
  }
}

} // namespace mw::ui
