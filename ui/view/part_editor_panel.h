// The part editor's panels (view side, ImGui): the editor in the left panel (part settings, the
// box and screw lists, the selected item's numeric fields, Save and Close, the loader's verdict),
// the labels over the workspace and the "discard changes?" dialog. They call ui/state/part_editor.h.
#pragma once

#include "ui/view/panel_context.h"

namespace mw::ui {

// Inside the left panel's window, below its menu bar, while the editor is open.
void drawPartEditorPanel(PanelContext& ctx);
// Box names and numbers over the workspace, and the part's title strip.
void drawPartEditorOverlay(PanelContext& ctx);
void drawPartEditorDialogs(PanelContext& ctx);

// Remembers where a named button was drawn this frame (the end-to-end test's trace).
void noteWidget(PanelContext& ctx, const char* name);

} // namespace mw::ui
