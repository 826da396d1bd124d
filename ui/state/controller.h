// Applies actions to the AppState: the shell's behaviour, with no GL, GLFW or ImGui, so every
// menu and tool-bar path is unit tested. The panels ask isEnabled/isChecked to draw themselves
// and call apply() when clicked; the frame loop applies them before the scene is rendered.
#pragma once

#include "ui/state/app_state.h"

#include <glm/vec3.hpp>

namespace mw::ui {

bool isEnabled(const AppState& state, const DocumentServices& services, Action action);
// Tools and view toggles: whether to draw them as pressed / ticked.
bool isChecked(const AppState& state, Action action);
// One line for the tooltip of a greyed-out action; "" when enabled.
const char* disabledReason(const AppState& state, const DocumentServices& services, Action action);

// Does nothing (beyond a status line) for a disabled action.
void apply(AppState& state, const DocumentServices& services, Action action);

// The path dialog's OK and Cancel.
void submitPrompt(AppState& state, const DocumentServices& services);
void cancelPrompt(AppState& state);
// The "unsaved changes" dialog's answer. Save: saves (through Save As when the design was never
// saved) and then does what was asked (New, Open, Quit); Discard: drops the changes and does it;
// Cancel: nothing.
enum class UnsavedAnswer { Save, Discard, Cancel };
void answerUnsaved(AppState& state, const DocumentServices& services, UnsavedAnswer answer);
void answerDiscard(AppState& state, const DocumentServices& services, bool discard); // Discard or Cancel
// File > Export BOM: the bill of materials of the document as CSV (core/io/bom.h), atomically.
Status exportBom(AppState& state, const std::string& path);

// A palette part dropped on the workspace at `where` (world, on the ground plane). Starts a new
// document when none is open.
void dropPart(AppState& state, const DocumentServices& services, const PartInfo& part,
              const glm::vec3& where);

// Re-analyzes the document (check included), rebuilds the scene and re-applies highlights.
void refreshScene(AppState& state, const DocumentServices& services);
// Sets each item's highlight from the selection, the hovered item and the infeasible components.
// Precedence: selected, infeasible (red), costly (orange), loose (yellow: rattles), hovered.
void applyHighlights(Scene& scene, const Selection& selection, int hoveredItem,
                     const std::vector<int>& infeasible, const std::vector<int>& costly = {},
                     const std::vector<int>& loose = {});
// Points the camera at the whole scene, or at a 200 mm work area when it is empty.
void frameScene(AppState& state);

} // namespace mw::ui
