// Mouse gestures on the workspace while the part editor is open: the same orbit, pan and zoom as
// the design's workspace (workspace_input.h), a click picks a box or a screw, and the arrows of
// the widget move the selected box or screw (or pull the box's max corner in Resize mode).
// Pure logic: the frame loop fills PointerState from ImGui's IO.
#pragma once

#include "ui/scene/workspace_input.h"

namespace mw::ui {

// Updates camera, hover, selection and the edited part; true when the view must be redrawn.
bool handlePartEditorPointer(AppState& state, WorkspaceInput& input, const PointerState& pointer,
                             const Rect& workspace, const WorkspaceInputOptions& options = {});

} // namespace mw::ui
