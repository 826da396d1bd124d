// The part the part editor works on: a component (core/model/component.h) that may be invalid
// while it is being edited (a box with max <= min, a screw off every box), how it is written and
// read (the component object of assets/components), and the one validation there is: the
// loader's (parseComponent), run on the object the editor would save. Pure logic.
//
// A port's access (spec rule 6) and a box's name are carried next to the component here, behind
// boxName / boxAccess and their setters, because core's ComponentBox does not hold them yet (they
// are being added to core/model/component.h). They travel as the loader's keys ("name", "access"
// on a box), so files and devices already carry them; once ComponentBox has the fields, only
// these accessors and the JSON glue change.
#pragma once

#include "core/base/result.h"
#include "core/io/json.h"
#include "core/model/component.h"

#include <optional>
#include <string>
#include <vector>

namespace mw::ui {

// Spec rule 6, on a port box: reachable from outside along `dir` once the device is closed.
struct AccessDraft {
  Vec3 dir = Vec3(1, 0, 0);    // one of the six axis directions, component frame
  double clearance = 0.0;      // grows the port box across dir (mm); the spec's default
  std::optional<double> reach; // unset: the spec's default, wall_thickness + 2
};

struct PartDraft {
  Component part;
  struct BoxExtra {
    std::string name;
    std::optional<AccessDraft> access;
  };
  std::vector<BoxExtra> extras; // parallel to part.boxes (kept so by the edit functions)
};

// ---- Accessors (the small interface the editor uses for what ComponentBox lacks) --------------
const std::string& boxName(const PartDraft& d, size_t box);
void setBoxName(PartDraft& d, size_t box, std::string name);
const std::optional<AccessDraft>& boxAccess(const PartDraft& d, size_t box);
void setBoxAccess(PartDraft& d, size_t box, std::optional<AccessDraft> access);
// Box list edits that keep the extras parallel.
void addBox(PartDraft& d, const ComponentBox& box);
void removeBox(PartDraft& d, size_t box);

// ---- The six axis directions (access, fastener and slide directions) --------------------------
// 0 +x, 1 -x, 2 +y, 3 -y, 4 +z, 5 -z.
Vec3 axisDirection(int index);
// The index of the axis direction closest to `dir` (a unit axis gives its own).
int axisDirectionIndex(const Vec3& dir);
const char* axisDirectionName(int index); // "+x", "-z"

// ---- File format ------------------------------------------------------------------------------
// The component object (assets/components format): componentToJson plus "name" and "access" on
// the boxes that have them.
json::Value draftToJson(const PartDraft& d);
// Reads a component object the loader accepts; `where` prefixes messages, as in parseComponent.
Result<PartDraft> draftFromJson(const json::Value& v, const std::string& where);
Result<PartDraft> readDraftFile(const std::string& path);
// A draft of an already valid component (no names, no access).
PartDraft draftOf(const Component& c);

// ---- Validation -------------------------------------------------------------------------------
// What the loader says about the part (parseComponent on draftToJson): empty when it would load.
// The same message a file with this content gets (".. 'id': boxes[1].max: must exceed min ...").
std::string validateDraft(const PartDraft& d);

// The box or fastener a loader message is about ("boxes[2]" / "fasteners[0]" in it), for the red
// highlight. kind: 0 none, 1 box, 2 fastener.
struct ProblemSite {
  int kind = 0;
  int index = -1;
};
ProblemSite problemSite(const std::string& message);

// ---- Building blocks --------------------------------------------------------------------------
// The screws the editor offers: ISO metric, the capsule's radius half the nominal diameter (as in
// assets/components: M3 -> 1.5), a length that goes through a board into a printed pillar.
struct FastenerPreset {
  const char* name;
  double diameter; // mm
  double length;   // mm
};
const std::vector<FastenerPreset>& fastenerPresets(); // M2, M2.5, M3, M4

// A screw of preset `preset` driven down (-z) into the top face of `box`: the k-th screw on a box
// goes to its k-th corner (k = screws already there), set in from the edges by a head's width.
Fastener presetFastener(const PartDraft& d, int preset, size_t box);

// The access a port box gets when it is made reachable: out of the side of the part it is
// nearest to (a socket at the board's +x edge points +x), no clearance, the default reach.
AccessDraft defaultAccess(const PartDraft& d, size_t box);

// A new part: one 50 x 30 x 1.6 mm board, mount true, z4 rotations, id `id`.
PartDraft newPartDraft(const std::string& id);

} // namespace mw::ui
