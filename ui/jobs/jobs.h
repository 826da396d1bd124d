// The UI thread's side of the background work other than the optimizer: the rattle / tool-access
// analysis after each check, the insertion-direction map of the selected part, the STL export
// and its preview. Requests take immutable copies of the document (shared_ptr<const Device>, the
// realized Design); results are keyed by the document revision they belong to, so a result that
// arrives after a newer edit is replaced by a fresh request rather than shown as current.
// Pure logic (no GL), unit tested in tests/ui.
#pragma once

#include "ui/state/app_state.h"

#include <cstdint>
#include <string>
#include <vector>

namespace mw::ui {

// Once a frame: collects finished tasks and starts those that are due (extras after a check,
// the map for the selected part). Never waits.
void pollBackground(AppState& state);
// Something is still computing (screenshots wait for it; bounded by the caller).
bool backgroundBusy(const AppState& state);
// Waits (sleeping, for tests and scripted runs only) until nothing is computing or `seconds` pass.
bool waitForBackground(AppState& state, double seconds);

// The loose parts to draw yellow (none while the optimizer runs or when the extras are stale in a
// way that could misname parts).
std::vector<int> loosePartsShown(const AppState& state);

// ---- Insertion-direction map -------------------------------------------------------------------
void openInsertionMap(AppState& state); // for the selected component
void closeInsertionMap(AppState& state);
// The sphere's placement in the workspace for the map's component (false: none to draw).
bool insertionSphereFrame(const AppState& state, glm::vec3& centre, float& radius);

// ---- A mesh dropped as the enclosure ------------------------------------------------------------
// Starts reading `path` (loadEnclosure: the convex hull, less keep-outs where the mesh is concave)
// on a worker; pollBackground makes it the enclosure, one undo step, when it is done. A second
// drop replaces a running import.
void startEnclosureImport(AppState& state, const std::string& path);

// ---- Export ------------------------------------------------------------------------------------
// Starts exporting the document's realized design into `directory` (the worker writes
// enclosure.stl, lid_K.stl and print.3mf there).
Status startExport(AppState& state, const std::string& directory);
// Shows the bodies of a finished export in the workspace (read back from the written STL files).
void showExportPreview(AppState& state, ExportOutcome outcome);
void closeExportPreview(AppState& state);
void setPreviewShowsParts(AppState& state, bool show);
// The written files that are not a previewed body (print.3mf, the print-bed layout), with sizes.
struct ExportFileRow {
  std::string name; // file name
  uintmax_t bytes = 0;
  std::string what; // "every body laid out for the print bed"
};
std::vector<ExportFileRow> otherExportFiles(const ExportPreview& preview);

} // namespace mw::ui
