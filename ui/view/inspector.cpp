// The inspector (selected part: position fields, locks, rotation, insertion direction), the
// assembly order list, the automatic-mode panel and the animation panel. View side (ImGui).
#include "ui/view/inspector.h"

#include "core/model/rotation.h"
#include "ui/state/controller.h"
#include "ui/state/editing.h"
#include "ui/state/enclosure_edit.h"
#include "ui/state/issue_text.h"
#include "ui/state/part_draft.h"
#include "ui/view/analysis_panels.h"
#include "ui/view/panel_style.h"
#include "ui/view/part_editor_panel.h"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>

namespace mw::ui {
namespace {

void heading(const char* text) {
  ImGui::Spacing();
  ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
  ImGui::TextUnformatted(text);
  ImGui::PopStyleColor();
  ImGui::Separator();
}

std::string rotationLabel(int r) {
  const Mat3 m = axisRotation(r).matrix();
  // Where the part's own up (+z) ends up, and its front (+x): readable for a maker.
  auto dirName = [](const Vec3& v) {
    static const char* n[3][2] = {{"-x", "+x"}, {"-y", "+y"}, {"-z", "+z"}};
    for (int k = 0; k < 3; ++k)
      if (std::abs(v[k]) > 0.5) return n[k][v[k] > 0];
    return "?";
  };
  char buf[64];
  std::snprintf(buf, sizeof buf, "#%d: top to %s, front to %s", r, dirName(m.col(2)), dirName(m.col(0)));
  return buf;
}

void orderList(PanelContext& ctx) {
  AppState& st = ctx.state;
  Document& doc = *st.document;
  heading("ASSEMBLY ORDER  (drag to reorder)");
  const auto order = doc.state.order;
  for (size_t i = 0; i < order.size(); ++i) {
    const int c = order[i];
    ImGui::PushID(int(i));
    const bool red = std::find(st.infeasibleComponents.begin(), st.infeasibleComponents.end(), c) !=
                     st.infeasibleComponents.end();
    char label[160];
    std::snprintf(label, sizeof label, "%zu. %s", i + 1, componentLabel(doc, c).c_str());
    if (red) ImGui::PushStyleColor(ImGuiCol_Text, kRedText);
    if (ImGui::Selectable(label, st.selection.contains(c))) selectComponent(st, c, ImGui::GetIO().KeyShift);
    if (red) ImGui::PopStyleColor();
    if (ImGui::BeginDragDropSource()) {
      int from = int(i);
      ImGui::SetDragDropPayload("MW_ORDER", &from, sizeof from);
      ImGui::TextUnformatted(label);
      ImGui::EndDragDropSource();
    }
    if (ImGui::BeginDragDropTarget()) {
      if (const ImGuiPayload* p = ImGui::AcceptDragDropPayload("MW_ORDER")) {
        int from = 0;
        std::memcpy(&from, p->Data, sizeof from);
        moveInOrder(st, from, int(i));
      }
      ImGui::EndDragDropTarget();
    }
    ImGui::PopID();
  }
}

// Each port box of the selected part: access on or off (spec rule 6), its direction in the part's
// own frame and its clearance. Each change is one undo step and is saved in the device file.
void portAccess(PanelContext& ctx, int c) {
  AppState& st = ctx.state;
  const Component& comp = st.document->device->components[size_t(c)];
  bool any = false;
  for (size_t b = 0; b < comp.boxes.size(); ++b) {
    if (comp.boxes[b].role != BoxRole::Port) continue;
    if (!any) heading("PORTS  (reachable from outside)");
    any = true;
    ImGui::PushID(int(b));
    const std::optional<Access>& a = comp.boxes[b].access;
    bool on = a.has_value();
    if (ImGui::Checkbox(comp.boxLabel(b).c_str(), &on)) {
      std::optional<Access> next;
      if (on) {
        // Out of the side of the part the port sits nearest to, as the part editor does.
        Access fresh;
        PartDraft draft;
        draft.part = comp;
        fresh.dir = defaultAccess(draft, b).dir;
        fresh.clearance = 1.0;
        next = fresh;
      }
      setPortAccess(st, c, int(b), next);
    }
    noteWidget(ctx, ("access_" + std::to_string(b)).c_str());
    if (ImGui::IsItemHovered())
      ImGui::SetTooltip("A cable, a finger or a sensor's view must reach this port from outside (rule 6)");
    if (a) {
      const int dir = axisDirectionIndex(a->dir);
      ImGui::SameLine();
      ImGui::SetNextItemWidth(60.0f * ctx.uiScale);
      if (ImGui::BeginCombo("##dir", axisDirectionName(dir))) {
        for (int d = 0; d < 6; ++d)
          if (ImGui::Selectable(axisDirectionName(d), d == dir) && d != dir) {
            Access next = *a;
            next.dir = axisDirection(d);
            setPortAccess(st, c, int(b), next);
          }
        ImGui::EndCombo();
      }
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Direction out of the port, in the part's own frame");
      ImGui::SameLine();
      float clearance = float(a->clearance);
      ImGui::SetNextItemWidth(-1.0f);
      ImGui::DragFloat("##clr", &clearance, 0.1f, 0.0f, 50.0f, "%.1f mm clear");
      if (ImGui::IsItemDeactivatedAfterEdit() && clearance >= 0.0f) {
        Access next = *a;
        next.clearance = double(clearance);
        setPortAccess(st, c, int(b), next);
      }
    }
    ImGui::PopID();
  }
}

// The enclosure's keep-outs: the bounds of each, moved and resized with drags (one undo step per
// drag), selected for the workspace's gizmo, and removed.
void keepoutList(PanelContext& ctx) {
  AppState& st = ctx.state;
  const Enclosure& e = st.document->device->enclosure;
  heading("KEEP-OUTS  (cut out of the enclosure)");
  if (ImGui::SmallButton("Add keep-out box")) {
    const Aabb hb = e.bounds();
    if (addKeepout(st, Vec3(hb.hi.x(), 0.5 * (hb.lo.y() + hb.hi.y()), hb.lo.z())))
      selectKeepout(st, int(st.document->device->enclosure.keepouts().size()) - 1);
  }
  noteWidget(ctx, "add_keepout");
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(
        "A notch through the right wall; or drag \"Keep-out box\" from the palette to where it goes");
  static int editing = -1; // the keep-out whose drag is under way, and its bounds so far
  static float centre[3], size[3];
  for (size_t k = 0; k < e.keepouts().size(); ++k) {
    ImGui::PushID(int(k));
    const Aabb b = keepoutBounds(e.keepouts()[k]);
    if (editing != int(k)) {
      for (int a = 0; a < 3; ++a) {
        centre[a] = float(0.5 * (b.lo[a] + b.hi[a]));
        size[a] = float(b.hi[a] - b.lo[a]);
      }
    }
    // The number selects it: the gizmo's arrows move it, its face handles resize it.
    char id[24]; // fits any size_t
    std::snprintf(id, sizeof id, "%zu", k);
    if (ImGui::Selectable(id, st.selection.keepout == int(k), 0, ImGui::CalcTextSize("00")))
      selectKeepout(st, int(k));
    noteWidget(ctx, ("keepout_" + std::to_string(k)).c_str());
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Select: move it with the arrows, resize it by a face");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-60.0f * ctx.uiScale);
    const bool c1 = ImGui::DragFloat3("centre", centre, 0.5f, -1000.0f, 1000.0f, "%.1f");
    const bool a1 = ImGui::IsItemActive(), d1 = ImGui::IsItemDeactivatedAfterEdit();
    ImGui::SetCursorPosX(ImGui::GetCursorPosX() + ImGui::CalcTextSize("00").x);
    ImGui::SetNextItemWidth(-60.0f * ctx.uiScale);
    const bool c2 = ImGui::DragFloat3("size", size, 0.5f, 1.0f, 1000.0f, "%.1f");
    const bool a2 = ImGui::IsItemActive(), d2 = ImGui::IsItemDeactivatedAfterEdit();
    if (c1 || c2 || a1 || a2) editing = int(k);
    if (d1 || d2) {
      Aabb nb;
      for (int a = 0; a < 3; ++a) {
        nb.lo[a] = double(centre[a]) - 0.5 * double(size[a]);
        nb.hi[a] = double(centre[a]) + 0.5 * double(size[a]);
      }
      editing = -1;
      (void)setKeepoutBounds(st, int(k), nb);
    }
    if (ImGui::SmallButton("Remove")) (void)removeKeepout(st, int(k));
    ImGui::PopID();
  }
  if (e.keepouts().empty()) ImGui::TextDisabled("None: the enclosure is convex");
}

} // namespace

void drawInspector(PanelContext& ctx) {
  AppState& st = ctx.state;
  if (!st.document || !st.document->device) return;
  Document& doc = *st.document;
  const bool running = st.automatic == AutoState::Running;
  const int c = selectedComponent(st);

  // Verdict of the check.
  heading("CHECK");
  if (running) {
    ImGui::TextDisabled("Optimizer running...");
  } else if (st.checkPending) {
    ImGui::TextDisabled("Checking after the drag...");
  } else if (st.analysis.valid) {
    // Strict: spec-valid is not enough; the rattle and screwdriver analyses (drawn below) must be
    // clear too. Which requirement is missing is named here, where in the lists below.
    const DesignExtras& x = st.extras.data;
    const bool extrasNow = st.extras.componentCount == doc.componentCount() && x.ran;
    std::string missing;
    if (doc.strict && extrasNow) {
      if (!x.immobilizationAvailable || !x.loose.empty()) missing = "immobilization";
      if (!x.toolIssues.empty()) missing += std::string(missing.empty() ? "" : ", ") + "tool access";
    }
    if (!doc.strict)
      ImGui::TextColored(kGreenText, "Valid design");
    else if (!extrasNow)
      ImGui::TextColored(kGreenText, "Valid design (maker-ready check running)");
    else if (missing.empty())
      ImGui::TextColored(kGreenText, "Maker-ready design");
    else
      ImGui::TextColored(kYellowText, "Valid, not maker-ready: %s", missing.c_str());
    ImGui::TextDisabled("fill ratio %.2f", st.analysis.report.fillRatio);
  } else {
    ImGui::TextColored(kRedText, "%zu issue(s)", st.analysis.report.issues.size());
    ImGui::PushTextWrapPos(0.0f);
    // The same reason once with a count; each entry's full messages on hover, and the ones that
    // do not fit listed under "... N more".
    const std::vector<IssueGroup> groups = groupIssues(doc, st.analysis);
    const size_t shown = std::min<size_t>(groups.size(), 6);
    auto hoverMessages = [](const std::vector<std::string>& msgs) {
      if (!ImGui::IsItemHovered()) return;
      ImGui::BeginTooltip();
      ImGui::PushTextWrapPos(ImGui::GetFontSize() * 40.0f);
      for (const auto& l : tooltipLines(msgs, TooltipOptions{12})) ImGui::TextUnformatted(l.c_str());
      ImGui::PopTextWrapPos();
      ImGui::EndTooltip();
    };
    for (size_t k = 0; k < shown; ++k) {
      ImGui::BulletText("%s", groups[k].text.c_str());
      hoverMessages(groups[k].messages);
    }
    if (groups.size() > shown) {
      ImGui::TextDisabled("... %zu more (hover)", groups.size() - shown);
      std::vector<std::string> rest;
      for (size_t k = shown; k < groups.size(); ++k) rest.push_back(groups[k].text);
      hoverMessages(rest);
    }
    ImGui::PopTextWrapPos();
  }
  if (ImGui::Checkbox("Maker-ready (strict)", &doc.strict)) doc.dirty = true; // saved in the project file
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip("Valid also needs: no part rattles or falls, every screw can be driven.\n"
                      "Automatic searches on until it holds.");
  if (!running) drawCheckWarnings(ctx);

  if (c >= 0 && c < doc.componentCount()) {
    const Component& comp = doc.device->components[size_t(c)];
    ComponentState cs = doc.state.components[size_t(c)];
    char title[160];
    std::snprintf(title, sizeof title, "SELECTED: %s", componentLabel(doc, c).c_str());
    heading(title);
    if (!comp.name.empty()) ImGui::TextDisabled("id %s", comp.id.c_str());
    ImGui::BeginDisabled(running);
    static const char* axes[] = {"X", "Y", "Z"};
    for (int k = 0; k < 3; ++k) {
      ImGui::PushID(k);
      bool locked = comp.lock.locksPosition(k);
      if (ImGui::Checkbox("##lock", &locked)) setLock(st, c, k, locked);
      if (ImGui::IsItemHovered()) ImGui::SetTooltip("Lock %s: the optimizer and the widget keep it", axes[k]);
      ImGui::SameLine();
      double v = cs.position[k];
      ImGui::SetNextItemWidth(-40.0f * ctx.uiScale);
      ImGui::BeginDisabled(locked);
      if (ImGui::InputDouble(axes[k], &v, 1.0, 10.0, "%.1f mm", ImGuiInputTextFlags_EnterReturnsTrue) &&
          v != cs.position[k]) {
        Vec3 p = cs.position;
        p[k] = v;
        setPosition(st, c, p);
      }
      ImGui::EndDisabled();
      ImGui::PopID();
    }
    // Rotation: the allowed set, quarter-turn buttons.
    bool rlock = comp.lock.rotation.has_value();
    if (ImGui::Checkbox("##rlock", &rlock)) setLock(st, c, 3, rlock);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("Lock the rotation");
    ImGui::SameLine();
    ImGui::BeginDisabled(rlock);
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##rot", rotationLabel(cs.rotation).c_str())) {
      for (int r : allowedRotations(comp.rotations))
        if (ImGui::Selectable(rotationLabel(r).c_str(), r == cs.rotation)) setRotation(st, c, r);
      ImGui::EndCombo();
    }
    ImGui::TextDisabled("Turn 90:");
    for (int k = 0; k < 3; ++k) {
      ImGui::SameLine();
      char b[16];
      std::snprintf(b, sizeof b, "%s##turn", axes[k]);
      if (ImGui::SmallButton(b)) rotateAbout(st, c, k, 1);
    }
    ImGui::SameLine();
    ImGui::TextDisabled("(%s)", rotationSetName(comp.rotations));
    ImGui::EndDisabled();

    // Insertion direction: from a lid, or free angles.
    const Enclosure& enc = doc.device->enclosure;
    const Vec3 u = approachDirection(cs.alpha, cs.beta);
    int current = -1;
    for (int f : enc.lidFaces())
      if ((-enc.faces()[size_t(f)].normal - u).norm() < 1e-3) current = f;
    std::string curLabel =
        current >= 0 ? "from the " + (faceName(enc, current)) + " lid" : std::string("custom angles");
    ImGui::TextDisabled("Goes in");
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##approach", curLabel.c_str())) {
      for (int f : enc.lidFaces()) {
        const std::string l = "from the " + faceName(enc, f) + " lid";
        if (ImGui::Selectable(l.c_str(), f == current)) setApproachFromLid(st, c, f);
      }
      ImGui::EndCombo();
    }
    float ab[2] = {float(cs.alpha * 180.0 / kPi), float(cs.beta * 180.0 / kPi)};
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::DragFloat2("##ab", ab, 0.5f, -180.0f, 180.0f, "%.0f deg") &&
        ImGui::IsItemDeactivatedAfterEdit()) {
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) setApproach(st, c, ab[0] * kPi / 180.0, ab[1] * kPi / 180.0);
    if (ImGui::IsItemHovered()) ImGui::SetTooltip("alpha (elevation; -90 is straight down), beta (heading)");
    if (ImGui::Button("Remove part")) removeComponents(st, {c});
    portAccess(ctx, c);
    ImGui::EndDisabled();
    // Why it is red.
    const auto issues = st.analysis.issuesOf(c);
    if (!issues.empty() && !running) {
      ImGui::PushTextWrapPos(0.0f);
      std::vector<std::string> msgs;
      for (const auto* i : issues) msgs.push_back(i->message);
      for (const auto& l : tooltipLines(msgs)) ImGui::TextColored(kRedText, "%s", l.c_str());
      ImGui::PopTextWrapPos();
    }
  } else if (doc.componentCount() > 0) {
    heading("SELECTED");
    ImGui::TextDisabled("Click a part to move or turn it");
  }
  if (doc.componentCount() > 0) orderList(ctx);
  ImGui::BeginDisabled(running);
  keepoutList(ctx);
  ImGui::EndDisabled();
}

void drawAutomaticPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  if (!st.runner.active()) return;
  const AutoStatus& a = st.runner.status();
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  ImGui::SetNextWindowPos(ImVec2(ws.x + 0.5f * ws.w, ws.y + 12.0f * s), ImGuiCond_Always, ImVec2(0.5f, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.88f);
  ImGui::Begin("Automatic design", nullptr,
               ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse);
  ImGui::Text("Stage %d of %d   best cost %.4g   %.1f s   %s", a.stage, a.stages, a.bestCost, a.elapsed,
              a.paused ? "PAUSED" : "running");
  const float frac = a.stages > 0 ? float(std::max(0, a.stage - 1)) / float(a.stages) : 0.0f;
  ImGui::ProgressBar(frac, ImVec2(420.0f * s, 0.0f), "");
  if (ImGui::Button(a.paused ? "Resume" : "Pause", ImVec2(100.0f * s, 0)))
    ctx.actions.push_back(Action::PauseResume);
  traceButton(ctx, Action::PauseResume);
  ImGui::SameLine();
  if (ImGui::Button("Stop, keep best", ImVec2(140.0f * s, 0))) ctx.actions.push_back(Action::Stop);
  traceButton(ctx, Action::Stop);
  if (a.paused) {
    ImGui::SameLine();
    ImGui::TextDisabled("edit the parts, then resume");
  }
  if (!a.notice.empty()) {
    ImGui::PushTextWrapPos(420.0f * s);
    ImGui::TextColored(kOrangeText, "%s", a.notice.c_str());
    if (!a.stalled.empty() && st.document) {
      std::string names;
      for (int c : a.stalled) names += (names.empty() ? "" : ", ") + componentLabel(*st.document, c);
      ImGui::TextColored(kOrangeText, "Costliest: %s", names.c_str());
    }
    ImGui::PopTextWrapPos();
  }
  ImGui::End();
}

void drawAnimationPanel(PanelContext& ctx) {
  AppState& st = ctx.state;
  if (!st.anim.active || !st.document) return;
  const Rect& ws = ctx.layout.workspace;
  const float s = ctx.uiScale;
  const float w = std::min(ws.w - 24.0f * s, 620.0f * s);
  ImGui::SetNextWindowPos(ImVec2(ws.x + 0.5f * ws.w, ws.bottom() - 12.0f * s), ImGuiCond_Always,
                          ImVec2(0.5f, 1.0f));
  ImGui::SetNextWindowSize(ImVec2(w, 0.0f));
  ImGui::SetNextWindowBgAlpha(0.9f);
  ImGui::Begin("Assembly", nullptr,
               ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoCollapse |
                   ImGuiWindowFlags_AlwaysAutoResize | ImGuiWindowFlags_NoResize);
  AnimationState& an = st.anim;
  if (ImGui::Button(an.playing ? "Pause" : "Play", ImVec2(70.0f * s, 0))) {
    if (an.playing)
      an.playing = false;
    else {
      if (an.time >= st.timeline.duration) setAnimationTime(st, 0.0);
      an.playing = true;
    }
  }
  ImGui::SameLine();
  if (ImGui::Button("|<")) setAnimationTime(st, 0.0);
  ImGui::SameLine();
  if (ImGui::Button(">|")) setAnimationTime(st, st.timeline.duration);
  ImGui::SameLine();
  float t = float(an.time);
  ImGui::SetNextItemWidth(w - 330.0f * s);
  if (ImGui::SliderFloat("##time", &t, 0.0f, float(st.timeline.duration), "%.1f s")) {
    an.playing = false;
    setAnimationTime(st, double(t));
  }
  ImGui::SameLine();
  ImGui::SetNextItemWidth(70.0f * s);
  ImGui::SliderFloat("##speed", &an.speed, 0.25f, 4.0f, "x%.2f");
  ImGui::SameLine();
  if (ImGui::Button("Close")) ctx.actions.push_back(Action::Animate);
  ImGui::SetNextItemWidth(160.0f * s);
  if (ImGui::SliderFloat("Exploded view", &an.explode, 0.0f, 1.0f, "%.2f")) setAnimationTime(st, an.time);
  const int cur = st.timeline.stepAt(an.time);
  ImGui::BeginChild("##steps",
                    ImVec2(0, std::min(160.0f * s, 22.0f * s * float(st.timeline.steps.size() + 1))), true);
  for (size_t i = 0; i < st.timeline.steps.size(); ++i) {
    const AnimStep& step = st.timeline.steps[i];
    char label[200];
    std::snprintf(label, sizeof label, "%zu. %s", i + 1, step.text.c_str());
    const bool done = an.time >= step.end;
    if (done) ImGui::PushStyleColor(ImGuiCol_Text, ImGui::GetStyleColorVec4(ImGuiCol_TextDisabled));
    if (ImGui::Selectable(label, int(i) == cur)) {
      an.playing = false;
      setAnimationTime(st, step.start + 0.999 * (step.end - step.start));
    }
    if (done) ImGui::PopStyleColor();
    if (int(i) == cur && an.playing) ImGui::SetScrollHereY(0.5f);
  }
  ImGui::EndChild();
  ImGui::End();
}

} // namespace mw::ui
