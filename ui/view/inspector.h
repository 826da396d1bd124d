// The selected part and the assembly order (inside the tool panel), and the two panels over the
// workspace that follow a running process: automatic mode and the assembly animation.
#pragma once

#include "ui/view/panel_context.h"

namespace mw::ui {

void drawInspector(PanelContext& ctx);      // inside the tool panel: the selected part, the order
void drawAutomaticPanel(PanelContext& ctx); // over the workspace: stage, cost, time, stall notice
void drawAnimationPanel(PanelContext& ctx); // over the workspace: play, scrub, speed, steps

} // namespace mw::ui
