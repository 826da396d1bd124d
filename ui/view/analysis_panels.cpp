// Panels for the background work (view side, ImGui): the STL export's progress and preview, the
// insertion-direction map of the selected part, and the warnings under the check (parts that
// rattle, screwdriver access, a plan that was not found).
#include "ui/view/analysis_panels.h"

#include "ui/jobs/jobs.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"
#include "ui/view/panel_style.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>

namespace mw::ui {
namespace {

constexpr ImGuiWindowFlags kOverlayFlags = ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                                           ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse;

ImU32 toU32(const glm::vec4& c) { return ImGui::GetColorU32(ImVec4(c.r, c.g, c.b, c.a)); }

void heading(const char* text, const ImVec4& color) {
  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, color);
  ImGui::TextUnformatted(text);
  ImGui::PopStyleColor();
}

std::string names(const Document& doc, const std::vector<int>& parts) {
  std::string out;
  for (size_t i = 0; i < parts.size(); ++i) out += (i ? ", " : "") + componentLabel(doc, parts[i]);
  return out;
}

} // namespace

void drawCheckWarnings(PanelContext& ctx) {
  AppState& st = ctx.state;
  if (!st.document || !st.document->device) return;
  const Document& doc = *st.document;
  ImGui::PushTextWrapPos(0.0f);
  if (st.planNotice.show) {
    const PlanOutcome& o = st.planNotice.outcome;
    heading("NO ASSEMBLY PLAN", kRedText);
    ImGui::TextColored(kRedText, "%s", o.summary.c_str());
    if (!o.details.empty() && ImGui::TreeNode("Why (the planner's search)")) {
      for (const auto& l : o.details) ImGui::TextDisabled("%s", l.c_str());
      ImGui::TreePop();
    }
    if (ImGui::SmallButton("Dismiss##plan")) st.planNotice.show = false;
  }
  const DesignExtras& x = st.extras.data;
  if (st.extras.componentCount == doc.componentCount() && x.ran) {
    if (!x.loose.empty()) {
      char h[64];
      std::snprintf(h, sizeof h, "%zu PART%s CAN RATTLE (yellow)", x.loose.size(),
                    x.loose.size() == 1 ? "" : "S");
      heading(h, kYellowText);
      for (const auto& p : x.loose) {
        if (ImGui::Selectable(
                (componentLabel(doc, p.component) + "##loose" + std::to_string(p.component)).c_str(),
                st.selection.contains(p.component)))
          selectComponent(st, p.component);
        ImGui::Indent();
        ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
        ImGui::TextWrapped("%s", looseText(p).c_str());
        ImGui::PopStyleColor();
        ImGui::Unindent();
      }
    }
    if (!x.toolIssues.empty()) {
      char h[64];
      std::snprintf(h, sizeof h, "SCREWDRIVER ACCESS (%zu)", x.toolIssues.size());
      heading(h, kOrangeText);
      int shown = 0;
      for (const auto& t : x.toolIssues) {
        if (++shown > 4) {
          ImGui::TextDisabled("... %zu more (hover a part for its own)", x.toolIssues.size() - 4);
          break;
        }
        std::string m = t.message;
        if (m.rfind("tool access: ", 0) == 0) m = m.substr(13);
        ImGui::Bullet();
        ImGui::SameLine();
        ImGui::TextWrapped("%s", m.c_str());
      }
    }
    if (!x.immobilizationAvailable && !x.immobilizationNote.empty())
      ImGui::TextDisabled("Rattle check unavailable: %s", x.immobilizationNote.c_str());
  }
  ImGui::PopTextWrapPos();
}

void drawExportPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  if (!st.exporter.active() && !st.preview.active) return;
  ImGui::SetNextWindowPos(ImVec2(ws.x + 0.5f * ws.w, ws.y + 12.0f * s), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  if (st.exporter.active()) {
    ImGui::Begin("Exporting STL", nullptr, kOverlayFlags);
    const std::string stage = st.exporter.stage();
    ImGui::Text("%s", stage.empty() ? "starting" : stage.c_str());
    char over[32];
    std::snprintf(over, sizeof over, "%.0f%%  %.1f s", 100.0 * st.exporter.progress(), st.exporter.elapsed());
    ImGui::ProgressBar(float(st.exporter.progress()), ImVec2(420.0f * s, 0.0f), over);
    ImGui::TextDisabled("CGAL booleans run in the background: keep working meanwhile.");
    if (ImGui::Button("Cancel", ImVec2(100.0f * s, 0))) st.exporter.cancel();
    ImGui::End();
    return;
  }
  ExportPreview& p = st.preview;
  ImGui::Begin("Export preview", nullptr, kOverlayFlags);
  ImGui::Text("Written to %s", p.directory.c_str());
  if (ImGui::BeginTable("##bodies", 6, ImGuiTableFlags_RowBg | ImGuiTableFlags_SizingFixedFit)) {
    for (const auto& b : p.bodies) {
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(std::filesystem::path(b.file).filename().string().c_str());
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%zu triangles", b.triangles.size());
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%.1f cm3", b.volume / 1000.0);
      ImGui::TableNextColumn();
      if (b.pieces == 1)
        ImGui::TextDisabled("one piece");
      else
        ImGui::TextColored(kOrangeText, "%d pieces", b.pieces);
      // Printability (issue 14): the print orientation of print.3mf and the support it needs.
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", b.printOrientation.c_str());
      ImGui::TableNextColumn();
      if (b.supportArea < 0.05)
        ImGui::TextDisabled("no support");
      else
        ImGui::TextColored(kOrangeText, "support %.0f mm2", b.supportArea);
      if (b.gussets > 0 && ImGui::IsItemHovered())
        ImGui::SetTooltip("%d gusset(s) took it down from %.0f mm2", b.gussets, b.supportBefore);
    }
    for (const ExportFileRow& f : otherExportFiles(p)) { // print.3mf
      ImGui::TableNextRow();
      ImGui::TableNextColumn();
      ImGui::TextUnformatted(f.name.c_str());
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%.1f KB", double(f.bytes) / 1024.0);
      ImGui::TableNextColumn();
      ImGui::TextDisabled("%s", f.what.c_str());
      ImGui::TableNextColumn();
    }
    ImGui::EndTable();
  }
  ImGui::TextDisabled("Support: faces steeper than 45 deg from vertical, in each body's print orientation.");
  if (!p.warnings.empty()) {
    ImGui::PushTextWrapPos(480.0f * s);
    for (const auto& w : p.warnings) ImGui::TextColored(kOrangeText, "%s", w.c_str());
    ImGui::PopTextWrapPos();
  }
  ImGui::TextDisabled("Lids are lifted off so the inside shows.");
  bool parts = p.showParts;
  if (ImGui::Checkbox("Show the parts", &parts)) setPreviewShowsParts(st, parts);
  ImGui::SameLine();
  if (ImGui::Button("Close preview")) closeExportPreview(st);
  ImGui::End();
}

void drawInsertionMapPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  InsertionMapView& mv = st.insertion;
  if (!mv.open || !st.document || !st.document->device || st.anim.active) return;
  const Document& doc = *st.document;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  const int sel = selectedComponent(st);
  ImGui::SetNextWindowPos(ImVec2(ws.right() - 12.0f * s, ws.bottom() - 12.0f * s), ImGuiCond_Always,
                          ImVec2(1.0f, 1.0f));
  ImGui::SetNextWindowBgAlpha(0.92f);
  bool open = true;
  const std::string title =
      (sel >= 0 ? "Insertion directions: " + componentLabel(doc, sel) : std::string("Insertion directions")) +
      "###imap";
  ImGui::Begin(title.c_str(), &open, kOverlayFlags);
  if (!open) {
    closeInsertionMap(st);
    ImGui::End();
    return;
  }
  if (sel < 0) {
    ImGui::TextDisabled("Select a part to see from where it can go in.");
    ImGui::End();
    return;
  }
  const bool current = mv.component == sel && mv.result.ok;
  if (!current) {
    ImGui::TextDisabled(mv.result.error.empty() || mv.component != sel ? "Computing..."
                                                                       : mv.result.error.c_str());
    ImGui::End();
    return;
  }
  const InsertionMap& m = mv.result.map;
  const float cw = std::max(1.0f, std::round(360.0f * s / float(m.cols))), chh = cw;
  const float W = cw * float(m.cols), H = chh * float(m.rows);
  const float labelW = ImGui::CalcTextSize("down ").x;
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  const ImVec2 o(p0.x + labelW, p0.y);
  ImDrawList* dl = ImGui::GetWindowDrawList();
  for (int i = 0; i < m.rows; ++i) {
    int j = 0;
    while (j < m.cols) {
      const DirectionStatus k = m.at(i, j).status;
      int e = j + 1;
      while (e < m.cols && m.at(i, e).status == k) ++e;
      dl->AddRectFilled(ImVec2(o.x + cw * float(j), o.y + chh * float(i)),
                        ImVec2(o.x + cw * float(e), o.y + chh * float(i + 1)), toU32(directionColor(k)));
      j = e;
    }
  }
  dl->AddRect(o, ImVec2(o.x + W, o.y + H), IM_COL32(220, 224, 230, 120));
  for (int q = 1; q < 4; ++q) { // heading -90, 0, 90
    const float x = o.x + W * float(q) / 4.0f;
    dl->AddLine(ImVec2(x, o.y), ImVec2(x, o.y + H), IM_COL32(255, 255, 255, 40));
  }
  dl->AddLine(ImVec2(o.x, o.y + 0.5f * H), ImVec2(o.x + W, o.y + 0.5f * H), IM_COL32(255, 255, 255, 40));
  const ImU32 ink = ImGui::GetColorU32(ImGuiCol_TextDisabled);
  dl->AddText(ImVec2(p0.x, o.y), ink, "down");
  dl->AddText(ImVec2(p0.x, o.y + H - ImGui::GetTextLineHeight()), ink, "up");
  auto markCell = [&](int cell, ImU32 col, float r, float thick) {
    if (cell < 0) return;
    const int i = cell / m.cols, j = cell % m.cols;
    const ImVec2 c(o.x + cw * (float(j) + 0.5f), o.y + chh * (float(i) + 0.5f));
    dl->AddCircle(c, r, col, 16, thick);
  };
  const int best = m.bestCell(*doc.device);
  markCell(best, IM_COL32(255, 255, 255, 150), 4.0f * s, 1.5f * s);
  const int cur = cellOf(m, mv.result.currentAlpha, mv.result.currentBeta);
  markCell(cur, IM_COL32(255, 255, 255, 255), 6.0f * s, 2.5f * s);
  ImGui::SetCursorScreenPos(o);
  ImGui::InvisibleButton("##map", ImVec2(W, H));
  if (ImGui::IsItemHovered()) {
    const ImVec2 mp = ImGui::GetIO().MousePos;
    const int j = std::clamp(int((mp.x - o.x) / cw), 0, m.cols - 1),
              i = std::clamp(int((mp.y - o.y) / chh), 0, m.rows - 1);
    const int cell = i * m.cols + j;
    ImGui::SetTooltip("%s", cellText(m, cell, *doc.device).c_str());
    if (ImGui::IsItemClicked(0) && m.cells[size_t(cell)].status == DirectionStatus::Free &&
        st.automatic != AutoState::Running) {
      const DirectionCell& dc = m.cells[size_t(cell)];
      setApproach(st, sel, dc.alpha, dc.beta);
    }
  }
  // Heading ticks under the map.
  const float ty = o.y + H + 2.0f * s;
  const char* ticks[] = {"-180", "-90", "0", "90", "180"};
  for (int q = 0; q < 5; ++q) {
    const float tw = ImGui::CalcTextSize(ticks[q]).x;
    const float x = std::clamp(o.x + W * float(q) / 4.0f - 0.5f * tw, o.x, o.x + W - tw);
    dl->AddText(ImVec2(x, ty), ink, ticks[q]);
  }
  ImGui::SetCursorScreenPos(ImVec2(p0.x, ty + ImGui::GetTextLineHeight() + 4.0f * s));
  // Legend.
  const struct {
    DirectionStatus k;
    const char* label;
  } legend[] = {{DirectionStatus::Free, "free"},
                {DirectionStatus::Part, "a part in before it"},
                {DirectionStatus::Mount, "a mount"},
                {DirectionStatus::Wall, "a wall"}};
  for (size_t q = 0; q < 4; ++q) {
    if (q) ImGui::SameLine();
    const ImVec2 c = ImGui::GetCursorScreenPos();
    const float b = ImGui::GetTextLineHeight() * 0.8f;
    dl->AddRectFilled(ImVec2(c.x, c.y + 0.1f * b), ImVec2(c.x + b, c.y + 1.1f * b),
                      toU32(directionColor(legend[q].k)), 2.0f);
    ImGui::Dummy(ImVec2(b + 2.0f * s, b));
    ImGui::SameLine();
    ImGui::TextDisabled("%s", legend[q].label);
  }
  ImGui::Text("%.1f%% of all directions are free.", 100.0 * m.freeFraction());
  ImGui::SameLine();
  {
    const InsertionMapResult& r = mv.result;
    if (r.currentStatus == DirectionStatus::Free)
      ImGui::TextColored(ImVec4(0.45f, 0.85f, 0.50f, 1.0f), "Its approach is free.");
    else if (r.currentBlocker >= 0)
      ImGui::TextColored(kRedText, "Its approach meets %s%s.",
                         r.currentStatus == DirectionStatus::Mount ? "the mount of " : "",
                         componentLabel(doc, r.currentBlocker).c_str());
    else
      ImGui::TextColored(kRedText, "Its approach meets a wall.");
  }
  ImGui::PushTextWrapPos(ImGui::GetCursorPosX() + W + labelW);
  if (m.fastenersFixedBlocked || !m.fastenerBlockers.empty())
    ImGui::TextColored(kRedText, "Its screws are blocked%s%s: no direction helps.",
                       m.fastenerBlockers.empty() ? " by a wall or mount" : " by ",
                       names(doc, m.fastenerBlockers).c_str());
  if (m.slideFixedBlocked || !m.slideBlockers.empty())
    ImGui::TextColored(kRedText, "Its slide is blocked%s%s.",
                       m.slideBlockers.empty() ? " by a wall or mount" : " by ",
                       names(doc, m.slideBlockers).c_str());
  ImGui::TextDisabled(
      "White ring: its approach; small ring: the most open direction. Click a green cell to go in that "
      "way. On the sphere a cell sits where the part comes from.");
  ImGui::PopTextWrapPos();
  ImGui::End();
}

} // namespace mw::ui
