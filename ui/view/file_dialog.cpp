#include "ui/view/file_dialog.h"

#include "ui/state/controller.h"

#include <imgui.h>
#include <imgui_stdlib.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace mw::ui {
namespace {

namespace fs = std::filesystem;

const ImVec4 kError(0.96f, 0.42f, 0.40f, 1.0f);

std::string sizeText(uintmax_t bytes) {
  char buf[32];
  if (bytes < 1024)
    std::snprintf(buf, sizeof buf, "%ju B", bytes);
  else if (bytes < 1024 * 1024)
    std::snprintf(buf, sizeof buf, "%.1f KB", double(bytes) / 1024.0);
  else
    std::snprintf(buf, sizeof buf, "%.1f MB", double(bytes) / (1024.0 * 1024.0));
  return buf;
}

// A left-column link: a folder to go to, or a recent file to pick.
bool sideLink(const char* label, const std::string& tooltip) {
  const bool clicked = ImGui::Selectable(label, false);
  if (ImGui::IsItemHovered() && !tooltip.empty()) ImGui::SetTooltip("%s", tooltip.c_str());
  return clicked;
}

} // namespace

void drawFileDialog(PanelContext& ctx) {
  AppState& st = ctx.state;
  if (!st.prompt.isOpen()) return;
  const float s = ctx.uiScale;
  FileBrowser& b = st.prompt.browser;
  const Action purpose = st.prompt.purpose;
  const char* title = purpose == Action::FileOpen     ? "Open###prompt"
                      : purpose == Action::FileSaveAs ? "Save As###prompt"
                      : purpose == Action::ExportBom  ? "Export Bill of Materials###prompt"
                                                      : "Export STL###prompt";
  if (!ImGui::IsPopupOpen("###prompt")) ImGui::OpenPopup(title);
  ImGui::SetNextWindowPos(ImGui::GetMainViewport()->GetCenter(), ImGuiCond_Appearing, ImVec2(0.5f, 0.5f));
  ImGui::SetNextWindowSize(ImVec2(820.0f * s, 0.0f), ImGuiCond_Appearing);
  if (!ImGui::BeginPopupModal(title, nullptr, ImGuiWindowFlags_NoSavedSettings)) return;
  bool submit = false;

  // Path bar: up, then the folder.
  if (ImGui::Button("Up")) browseUp(b);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("The folder above");
  ImGui::SameLine();
  ImGui::TextUnformatted(b.folder.c_str());
  if (!b.listError.empty()) ImGui::TextColored(kError, "%s", b.listError.c_str());

  // Left: recent files and places; right: the folder's entries.
  const float listH = 300.0f * s;
  ImGui::BeginChild("##side", ImVec2(220.0f * s, listH), true);
  if (!st.recent.paths.empty() && purpose == Action::FileOpen) {
    ImGui::TextDisabled("RECENT");
    for (size_t i = 0; i < st.recent.paths.size(); ++i) {
      const std::string& p = st.recent.paths[i];
      ImGui::PushID(int(i));
      if (sideLink(fs::path(p).filename().string().c_str(), p)) {
        browseTo(b, fs::path(p).parent_path().string());
        b.name = fs::path(p).filename().string();
      }
      if (ImGui::IsItemHovered() && ImGui::IsMouseDoubleClicked(0)) submit = true;
      ImGui::PopID();
    }
    ImGui::Spacing();
  }
  ImGui::TextDisabled("PLACES");
  if (st.document && !st.document->path.empty()) {
    const std::string dir = fs::path(st.document->path).parent_path().string();
    if (sideLink("Project folder", dir)) browseTo(b, dir);
  }
  if (const char* home = std::getenv("HOME"); home && *home)
    if (sideLink("Home", home)) browseTo(b, home);
  if (!st.library.assetsDir.empty()) {
    const std::string ex = st.library.assetsDir + "/devices";
    if (sideLink("Examples", ex)) browseTo(b, ex);
  }
  {
    std::error_code ec;
    const std::string cwd = fs::current_path(ec).string();
    if (!cwd.empty() && sideLink("Working folder", cwd)) browseTo(b, cwd);
  }
  ImGui::EndChild();
  ImGui::SameLine();
  ImGui::BeginChild("##entries", ImVec2(0, listH), true);
  if (b.entries.empty()) ImGui::TextDisabled(b.mode == BrowseMode::ChooseFolder ? "(no folders)" : "(empty)");
  const std::vector<FileEntry> entries = b.entries; // clickEntry may list another folder
  for (size_t i = 0; i < entries.size(); ++i) {
    const FileEntry& e = entries[i];
    ImGui::PushID(int(i));
    const std::string label = (e.folder ? "[folder]  " : "") + e.name;
    const bool selected = !e.folder && e.name == b.name;
    if (ImGui::Selectable(label.c_str(), selected, ImGuiSelectableFlags_AllowDoubleClick)) {
      if (e.folder) {
        clickEntry(b, e);
        if (b.mode != BrowseMode::ChooseFolder) b.name.clear();
      } else {
        clickEntry(b, e);
        if (ImGui::IsMouseDoubleClicked(0)) submit = true;
      }
    }
    if (!e.folder) {
      const std::string size = sizeText(e.bytes);
      ImGui::SameLine(ImGui::GetWindowContentRegionMax().x - ImGui::CalcTextSize(size.c_str()).x);
      ImGui::TextDisabled("%s", size.c_str());
    }
    ImGui::PopID();
  }
  ImGui::EndChild();

  // The name (or a whole path) and the type.
  ImGui::TextUnformatted(b.mode == BrowseMode::ChooseFolder ? "Folder:" : "Name:");
  ImGui::SameLine();
  const float typeW = b.types.size() > 1 ? 300.0f * s : 0.0f;
  ImGui::SetNextItemWidth(typeW > 0 ? -typeW - 8.0f * s : -1.0f);
  // The name field takes the keyboard with its text selected, so that typing replaces it. ImGui
  // selects it only for a field it has not edited last (it keeps the old cursor of a recycled
  // field), so each opening of the dialog gets a field of its own. UI thread only.
  static int opening = 0;
  if (ImGui::IsWindowAppearing()) {
    ++opening;
    ImGui::SetKeyboardFocusHere();
  }
  ImGui::PushID(opening);
  submit |= ImGui::InputText("##name", &b.name, ImGuiInputTextFlags_EnterReturnsTrue);
  ImGui::PopID();
  if (ImGui::IsItemHovered())
    ImGui::SetTooltip(b.mode == BrowseMode::ChooseFolder
                          ? "A folder inside the one shown (made if new), or a whole path"
                          : "A name in the folder shown, or a whole path (~/ for home)");
  if (b.types.size() > 1) {
    ImGui::SameLine();
    ImGui::SetNextItemWidth(-1.0f);
    if (ImGui::BeginCombo("##type", b.types[size_t(b.type)].label.c_str())) {
      for (size_t i = 0; i < b.types.size(); ++i)
        if (ImGui::Selectable(b.types[i].label.c_str(), int(i) == b.type)) {
          b.type = int(i);
          refreshListing(b);
        }
      ImGui::EndCombo();
    }
  } else if (b.types.size() == 1) {
    ImGui::TextDisabled("%s", b.types[0].label.c_str());
  }
  const std::string target = st.prompt.path();
  if (!target.empty() && purpose != Action::FileOpen) ImGui::TextDisabled("Writes %s", target.c_str());
  if (purpose == Action::ExportStl) {
    ImGui::TextDisabled("enclosure.stl, lid_K.stl and print.3mf go into that folder (made if new).");
    if (!st.analysis.valid) {
      ImGui::TextColored(kError, "The check reports %zu issue(s).", st.analysis.report.issues.size());
      ImGui::Checkbox("Export anyway", &st.exportAnyway);
    }
  }
  if (!st.prompt.error.empty()) {
    ImGui::PushTextWrapPos(0.0f);
    ImGui::TextColored(kError, "%s", st.prompt.error.c_str());
    ImGui::PopTextWrapPos();
  }
  for (const auto& kp : ctx.keyPresses) submit |= kp.first == 257 || kp.first == 335; // Enter, keypad Enter
  ImGui::Spacing();
  submit |= ImGui::Button(purpose == Action::FileOpen                                    ? "Open"
                          : purpose == Action::ExportStl || purpose == Action::ExportBom ? "Export"
                                                                                         : "Save",
                          ImVec2(110.0f * s, 0));
  ImGui::SameLine();
  if (ImGui::Button("Cancel", ImVec2(110.0f * s, 0)) ||
      ImGui::IsKeyPressed(ImGui::GetKeyIndex(ImGuiKey_Escape)))
    cancelPrompt(st);
  else if (submit)
    submitPrompt(st, ctx.services);
  if (!st.prompt.isOpen()) ImGui::CloseCurrentPopup();
  ImGui::EndPopup();
}

} // namespace mw::ui
