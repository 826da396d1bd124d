// The assembly planner for a fixed layout (`mountwise plan`): assembly by disassembly over
// directional blocking graphs (thesis §2.1.2, §3.5.2), for sequential, monotone, linear plans in
// which every part comes in along one straight approach (then its slide) and its fasteners follow
// it straight along their axes.
//
// Disassembly starts from the finished layout. A part can be taken out of the set of parts still
// present when, for some candidate direction u, its approach sweep along u meets no wall, no
// mount and no present part, its slide meets none, and its fasteners' sweeps meet no present
// part. Taking a part out never blocks another, so greedy removal is complete for this class and
// these directions: if it gets stuck, no such plan exists with these directions. The assembly
// order is the reverse of the removal order. Directions, in three stages: (1) the input's own
// approach, the lids' inward normals, samples of the cone around them and the 26 cube directions;
// only when (1) leaves every remaining part stuck, (2) the uncovered vertices of the arrangement of
// blocked regions on the sphere (core/plan/arrangement.h) for the parts present; then (3) a fine
// latitude-longitude grid over the whole sphere. See docs/planning.md.
#pragma once

#include "core/check/checker.h"
#include "core/plan/arrangement.h"
#include "core/plan/insertion_world.h"

#include <string>
#include <vector>

namespace mw {

struct PlanOptions {
  InsertionWorldOptions world;
  CandidateOptions candidates;
  bool preferInputDirections = true; // try the design's own approach direction first
  bool keepInputOrder = true;        // of the removable parts, take out the latest in the input first
  bool arrangement = true;           // when stuck, try the vertices of the blocked-region arrangement
  ArrangementOptions arrangementOptions;
  bool fineSearch = true; // when still stuck, try a latitude-longitude grid over the sphere
  double fineStepDeg = 3.0;
  bool buildMissingMounts = true; // a "mount": true part without pieces gets built ones
  // When stuck: name what blocks each remaining part (StuckPart::reason, blockers, the
  // explanation), and check the best-effort design. That searches every direction again for every
  // part left; the optimizer's plan moves, which only need found / not found, turn it off (then a
  // failed plan lists the stuck parts only, `design` is the layout and `check` stays empty).
  bool explainStuck = true;
  MountOptions mount;
};

struct PlanStep {
  int component = -1;
  Vec3 direction = Vec3::Zero(); // approach travel direction (into the enclosure)
  std::string source;            // which candidate: "input", "through lid 0", "grid", ...
};

struct StuckPart {
  int component = -1;
  std::string reason;        // one line naming what blocks it
  std::vector<int> blockers; // present parts that block its least-blocked direction, slide or screws
  bool noOrderHelps = false; // walls or mounts block it in every searched direction (or its screws/slide)
};

struct PlanResult {
  bool found = false;
  Design design;                // the layout with the planned order and paths; best effort when !found
  CheckReport check;            // checkDesign of `design`
  std::vector<PlanStep> steps;  // in assembly order (for !found: the stuck parts first, unplanned)
  std::vector<StuckPart> stuck; // the parts left when disassembly got stuck
  std::string explanation;      // several lines naming the blocked parts; empty when found
  std::vector<std::string> notes;
  // Statistics.
  int candidateCount = 0;
  int sweeps = 0;            // approach sweeps evaluated over the candidate directions
  int arrangementSweeps = 0; // approach sweeps on arrangement vertices
  int fineSweeps = 0;        // approach sweeps on the fine grid
  double seconds = 0.0;
};

// Fails (bad input) when the design does not place every component once with an axis rotation.
Result<PlanResult> planAssembly(const Device& device, const Design& layout, const PlanOptions& opt = {});

// The optimizer's and the editor's entry: plans the layout of `state` (its poses and mount choices,
// realized with opt.mount and opt.world.path) and writes the plan back as the state's order and
// approach angles. Returns false, leaving the state as it was, when no plan is found. `out`, when
// given, receives the full result.
bool planState(const Device& device, DesignState& state, const PlanOptions& opt = {},
               PlanResult* out = nullptr);

// The directional blocking graph for one insertion direction u: blockedBy[a] lists the parts whose
// final pose a's insertion along u (approach and slide) meets, i.e. the edges a -> b ("a is blocked
// by b"; in assembly terms b must come after a). fixed[a] is set when a wall or a mount blocks it.
struct BlockingGraph {
  Vec3 u = Vec3::Zero();
  std::vector<std::vector<int>> blockedBy;
  std::vector<char> fixed;
  int edgeCount() const;
};
BlockingGraph blockingGraph(const InsertionWorld& world, const Vec3& u);

// Cell centres of a latitude-longitude grid of the sphere (approach angles alpha, beta of eq. 7),
// row-major from alpha = -90 deg, beta = -180 deg; rows = round(180 / step), columns = 2 rows.
std::vector<Vec3> sphereGrid(double stepDeg);

} // namespace mw
