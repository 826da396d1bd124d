// Small vector icons drawn with ImGui draw lists (no image files): part categories for the palette
// and the tool-bar actions. View side.
#pragma once

#include "ui/scene/part_icon.h"
#include "ui/state/actions.h"

#include <imgui.h>

namespace mw::ui {

// In the square [p, p + size].
void drawPartIcon(ImDrawList* dl, ImVec2 p, float size, PartIcon icon);
// `state` changes a few icons: Pause/Resume shows a play triangle while paused.
void drawActionIcon(ImDrawList* dl, ImVec2 p, float size, Action action, ImU32 color, bool state = false);

ImU32 toImColor(const glm::vec4& c, float alphaScale = 1.0f);

} // namespace mw::ui
