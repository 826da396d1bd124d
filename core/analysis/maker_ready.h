// "Maker-ready" (`mountwise check --strict`, the GUI's strict setting, the optimizer's final
// acceptance test): a design a maker can print and build and that holds together. It asks more than
// the shared spec's validity (rules 1-6, which plain `check` keeps exactly):
//   1. spec-valid (checkDesign);
//   2. immobilized: no part can rattle or fall once the lids are closed (analyzeImmobilization,
//      with each part's holding: screws, panel nut, clip, cradle or wedge);
//   3. drivable: every fastener's screwdriver reaches it (checkToolAccess).
// The requirements are judged in that order; 2 and 3 need a spec-valid layout and are not run
// otherwise (they would judge overlapping parts).
#pragma once

#include "core/analysis/immobilization.h"
#include "core/analysis/tool_access.h"
#include "core/check/checker.h"

#include <string>
#include <vector>

namespace mw {

struct MakerReadyOptions {
  CheckOptions check;                   // the spec's tolerance
  ImmobilizationOptions immobilization; // fasteners bind, screws clamp rotation
  ToolAccessOptions tool;               // the screwdriver that fits each screw, 120 mm long
};

enum class MakerRequirement { SpecValid, Immobilized, Drivable };
const char* makerRequirementName(MakerRequirement r); // "spec", "immobilization", "tool access"

struct MakerReadyReport {
  CheckReport spec;
  bool analysesRun = false; // immobilization and tool access ran (the layout was spec-valid)
  ImmobilizationReport immobilization;
  std::vector<ToolAccessIssue> tool;
  std::vector<PartMobility> loose; // movable parts, by component order
  int dropping = 0;                // of them, the ones that can fall (a downward motion)

  bool specValid() const { return spec.valid(); }
  // Every requirement holds. An immobilization test that could not run (no LP backend) fails.
  bool makerReady() const { return failed().empty(); }
  // The requirements that fail, in the order above.
  std::vector<MakerRequirement> failed() const;
  // One line per problem beyond the spec's issues: "immobilization: battery can rattle (free to
  // translate along (0, 0, 1))", "tool access: ...".
  std::vector<std::string> warnings(const Device& device) const;
};

MakerReadyReport checkMakerReady(const Device& device, const Design& design,
                                 const MakerReadyOptions& opt = {});

} // namespace mw
