// What the background analyses found, shown beside the design: the check's warnings (loose
// parts, tool access, the plan notice), the export's progress and preview legend, and the
// selected part's insertion-direction map.
#pragma once

#include "ui/view/panel_context.h"

namespace mw::ui {

void drawCheckWarnings(PanelContext& ctx); // inside the inspector: loose parts, tool access, plan notice
void drawExportPanel(PanelContext& ctx);   // over the workspace: export progress, then the preview's legend
void drawInsertionMapPanel(PanelContext& ctx); // over the workspace: the selected part's direction map

} // namespace mw::ui
