// The open design session and the core services it uses. Pure logic (no GL, GLFW or ImGui).
//
// A document is a device (an enclosure and the components put into it) and the editable design
// state (pose, approach angles and assembly order of each component). The device is shared and
// immutable: an edit that changes it (a part added, a lock set) makes a new one, so undo
// snapshots of a Document are cheap. What is derived from it (the realized design with paths and
// mounts, and the checker's verdict) lives in Analysis and is recomputed after every edit.
//
// On disk a project is the interchange pair: "<name>.device.json" and "<name>.design.json"
// (../shared/spec/device-format.md), so `mountwise check` reads what the app saves.
#pragma once

#include "core/base/result.h"
#include "core/check/checker.h"
#include "core/model/design.h"
#include "core/model/device.h"
#include "ui/scene/part_library.h"

#include <glm/vec3.hpp>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace mw::ui {

class Scene;

struct Document {
  std::string path;                     // the design file it was read from or saved to; empty: never saved
  std::string name = "Untitled";        // shown in the status bar
  bool dirty = false;                   // changed since the last save
  bool hasEnclosure = false;            // device != nullptr (kept as a flag for the action rules)
  bool hasPlan = false;                 // at least one component: the realized design has paths to animate
  std::shared_ptr<const Device> device; // null until an enclosure is added
  DesignState state;                    // indexed by device->components
  std::string enclosureName;            // "Box 120 x 80 x 50", for the inspector
  std::string openNotice;               // why a file next to the opened one was not used ("" none)
  std::string dropNotice; // what addPart did beyond adding (a part pushed out of a keep-out); the caller
                          // shows it on the status line and clears it
  // Maker-ready (core/analysis/maker_ready.h): the inspector's verdict also asks that nothing
  // rattles and every screw can be driven, and Automatic searches on until it holds. On for every
  // new document; saved in and read back from the project file (ui/state/project_settings.h).
  bool strict = true;

  int componentCount() const { return device ? int(device->components.size()) : 0; }
  void syncFlags() {
    hasEnclosure = device != nullptr;
    hasPlan = componentCount() > 0;
  }
};

// The realized design and its check: what the workspace draws, red parts included.
struct Analysis {
  bool valid = false; // a device exists and the check found nothing
  Design design;      // paths and mounts built from the state
  CheckReport report;
  std::vector<int> conflicts; // report.componentsInConflict()
  double seconds = 0.0;       // time the check took (shown in the status bar for big devices)
  // Issues naming `component` (as the part or the other part), for the hover tooltip.
  std::vector<const Infeasibility*> issuesOf(int component) const;
};

Analysis analyze(const Document& doc);

// ---- Files -------------------------------------------------------------------------------------

// Opens a device file (and its "<stem>.design.json" sibling when that design is this device's:
// same device name, a placement per component; otherwise the device opens alone and openNotice
// says why), or a design file (with its "<stem>.device.json" sibling, which must match it: an
// error naming the field otherwise). A device without a design starts from initialState.
Result<Document> openDocument(const std::string& path);
// "x.design.json" -> "x.device.json"; "x.json" -> "x.device.json".
std::string devicePathFor(const std::string& designPath);
// The design file a save writes: "robot", "robot.json" and "robot.device.json" all become
// "robot.design.json" (next to "robot.device.json"), so the pair always opens together.
std::string normalizeDesignPath(const std::string& path);
// Whether `design` is one of `device` (the same device name when both have one, a placement per
// component); the message names the field.
Status designBelongsTo(const Design& design, const Device& device, const std::string& designPath);
// Writes both files atomically (writeFileAtomic): normalizeDesignPath(path) and its device file,
// and the project file with the app's settings (projectSettingsPathFor).
Status saveDocument(const Document& doc, const std::string& path);

// ---- The palette -------------------------------------------------------------------------------

// Built-in enclosure shapes listed in the palette with paths "builtin:box" and so on: box,
// trapezoid, hexagonal prism and an owl-like hull.
void addBuiltinEnclosures(PartLibrary& library);
// The enclosure of a palette entry: a built-in shape, an enclosure JSON ({"hull", "wall_thickness",
// "lids"} or a device-style {"enclosure": {...}}), or an STL or glTF mesh whose convex hull is
// taken (2 mm walls, the lid on top; core/io/mesh_import.h), less keep-outs where a closed mesh is
// concave (core/export/concave_import.h, in builds with CGAL).
Result<Enclosure> loadEnclosure(const std::string& path, std::string* name = nullptr);

// Makes `enclosure` the document's (a new device when there is none); parts keep their poses.
void setEnclosure(Document& doc, Enclosure enclosure, const std::string& name);

// Adds a palette part. An enclosure replaces the current one (parts keep their poses); a component
// gets a unique id and is placed with its centre near `where` (world), pulled inside the inner
// volume, inserted from the main lid, last in the assembly order. Returns the new component index
// (or -1 for an enclosure).
// `where` is the point the part was dropped on: its footprint is centred there, and it rests on
// the floor of the inner volume, or at where.z when that is higher (dropped on another part).
Result<int> addPart(Document& doc, const PartInfo& part, const glm::vec3& where);
Result<int> addComponent(Document& doc, Component c, const glm::vec3& where);
// Copies of components (Edit > Paste, Duplicate) posed as `states` shifted by `offset`, pulled
// inside the inner volume: new unique ids, no position locks (a copy locked onto its original
// could never move off it), last in the assembly order. Returns the new indices.
Result<std::vector<int>> addComponentCopies(Document& doc, const std::vector<Component>& components,
                                            const std::vector<ComponentState>& states, const Vec3& offset);
// The inner volume's bounding box.
Aabb innerBounds(const Enclosure& enclosure);

// ---- Assembly planning -------------------------------------------------------------------------

struct PlanOutcome {
  bool found = false;
  std::string summary;              // one line for the status bar, naming the blocked parts
  std::vector<std::string> details; // the planner's explanation, a line each
  std::vector<int> stuck;           // parts it could not take out
  int checkIssues = 0;              // issues the check still reports after a found plan
};

// Plans the order and straight paths of the document's layout (planState: poses and mounts kept).
// Found: the state's order and approach angles are replaced and Ok is returned; otherwise the
// state is left as it was and the status carries the summary.
Status planDocument(Document& doc, PlanOutcome& outcome);

// Hooks the controller uses; the GUI fills them with the real functions above, tests may fake them.
struct DocumentServices {
  std::function<Result<Document>(const std::string& path)> open;
  std::function<Status(Document& doc, const std::string& path)> save; // the caller updates path/dirty
  std::function<Status(Document& doc)> startAutomatic;
  std::function<void(bool paused)> pauseAutomatic;
  std::function<Status(Document& doc, PlanOutcome& outcome)> plan;
  std::function<Status(Document& doc, const PartInfo& part, const glm::vec3& where)> addPart;
};

// The services backed by the functions above (automatic mode is wired by the app).
DocumentServices defaultServices();

} // namespace mw::ui
