// Fills a Scene from a device and a realized design: the enclosure as glass with its keep-outs
// as darker solids, each component's boxes (body and port colours), its fasteners, its printed
// mount, its access corridors (hidden until selected) and its assembly path. Pure logic.
#pragma once

#include "core/check/checker.h"
#include "core/model/design.h"
#include "core/model/device.h"
#include "ui/jobs/export_runner.h"
#include "ui/scene/scene.h"

#include <vector>

namespace mw::ui {

struct SceneBuildOptions {
  bool paths = true;
  bool enclosure = true;
  // The design's centre of mass (core/analysis/center_of_mass.h) as a marker: a ball with a plumb
  // line down to the floor, and the device's balance goal, when it has one, as a smaller ball.
  bool centerOfMass = true;
  // The check of this very design, or null. Each blocked insertion it reports (an Insertion issue
  // with its segment and box, a Fastener issue with its screw) adds the swept volume the checker
  // tested as a hidden ItemRole::Sweep item, one per sweep with every blocker it runs into;
  // showCollidingSweeps reveals them.
  const CheckReport* report = nullptr;
};

// Colours the workspace uses (also in the user guide's legend).
glm::vec4 bodyColor(const Component& c);
glm::vec4 portColor();
glm::vec4 fastenerColor();
glm::vec4 mountColor();
glm::vec4 enclosureColor();
glm::vec4 printColor();           // the exported bodies: a PLA-like warm white
glm::vec4 sweepColor();           // a colliding swept volume: translucent red
glm::vec4 keepoutColor();         // a keep-out: dark translucent slate, darker than the glass
glm::vec4 corridorColor();        // an access corridor: translucent green
glm::vec4 blockedCorridorColor(); // an access corridor of a port whose access fails: translucent red
glm::vec4 centerOfMassColor();    // the centre-of-mass marker: magenta, unlike any part
glm::vec4 balanceGoalColor();     // the balance goal's marker: green

// The export preview: the exported bodies replace the glass enclosure (and, unless `showParts`,
// the components, their screws and mounts: the mounts are part of the printed enclosure). Lids
// ("lid_K", K in the device's lid order) are lifted off along their outward normals so that the
// inside shows. Not pickable. Bumps both revisions.
void addExportPreview(const Device& device, const std::vector<PreviewBody>& bodies, bool showParts,
                      Scene& scene);

// Clears the items and paths and adds the design's; bumps both revisions.
void buildScene(const Device& device, const Design& design, Scene& scene, const SceneBuildOptions& opt = {});
// Only the enclosure (an empty design).
void buildEnclosureScene(const Device& device, Scene& scene, const SceneBuildOptions& opt = {});

// Shows the colliding sweeps that involve one of `components` (as the blocked part or as what it
// runs into) and hides every other sweep; marks what the shown sweeps run into (the blocker's
// boxes and screws, or its mount) Highlight::Blocking, a selected part staying Selected. Call
// after applyHighlights, with no components to hide them all. Bumps the revision only.
void showCollidingSweeps(Scene& scene, const std::vector<int>& components);

// Shows the access corridors (ItemRole::Corridor, one per port with access, built hidden by
// buildScene) of `components` and hides every other. Bumps the revision only.
void showAccessCorridors(Scene& scene, const std::vector<int>& components);

// World bounds of a component's items (false when it has none).
bool componentBounds(const Scene& scene, int component, glm::vec3& lo, glm::vec3& hi);

} // namespace mw::ui
