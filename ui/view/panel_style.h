// The text colours the panels share (ImGui, view side): warnings, issues, good news.
#pragma once

#include <imgui.h>

namespace mw::ui {

inline const ImVec4 kRedText(0.98f, 0.45f, 0.42f, 1.0f);    // blocked, invalid, errors
inline const ImVec4 kOrangeText(1.0f, 0.70f, 0.30f, 1.0f);  // tool access, warnings
inline const ImVec4 kYellowText(0.98f, 0.86f, 0.30f, 1.0f); // loose parts (they rattle)
inline const ImVec4 kGreenText(0.45f, 0.85f, 0.50f, 1.0f);  // valid, free

} // namespace mw::ui
