// What the workspace shows while the part editor is open: the part alone in its own frame, its
// boxes (body and port colours), its screws, each port's access corridor (translucent green, as
// far out as its reach) and its slide. The selected item glows, the one the loader complains about
// is red. Pure logic.
#pragma once

#include "ui/scene/scene.h"
#include "ui/state/part_draft.h"
#include "ui/state/part_editor_state.h"

namespace mw::ui {

struct PartSceneOptions {
  PartSelection selection;
  PartSelection hovered;
  ProblemSite problem;
  double defaultReach = 4.0; // an access without reach: the spec's wall_thickness + 2 for 2 mm walls
};

glm::vec4 accessColor(); // translucent green

// Clears the scene and adds the part's; bumps both revisions.
void buildPartScene(const PartDraft& draft, const PartSceneOptions& options, Scene& scene);
// Only the highlights (selection, hover, problem) of a scene buildPartScene made; bumps the revision.
void highlightPartScene(const PartSceneOptions& options, Scene& scene);

// Which box or screw a scene item is (None for corridors and the like).
PartSelection partItemOf(const Scene& scene, int item);

// The corridor the access of `box` keeps free, component frame: the port box grown by clearance
// across dir and stretched `reach` beyond its face.
Aabb accessCorridor(const Aabb& box, const AccessDraft& access, double defaultReach);

} // namespace mw::ui
