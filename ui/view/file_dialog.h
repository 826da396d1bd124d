// The file browser dialog (view side): draws ui/state/file_browser.h's FileBrowser for File >
// Open, Save As, Export STL and Export BOM, and calls submitPrompt / cancelPrompt.
#pragma once

#include "ui/view/panel_context.h"

namespace mw::ui {

void drawFileDialog(PanelContext& ctx);

} // namespace mw::ui
