// Local moves toward a maker-ready design (core/analysis/maker_ready.h), one per problem the report
// names, for the optimizer's final-stage acceptance test (DesignJob):
//   - a loose part is pushed along its free motion (both ways) until it touches the nearest wall,
//     part or mount: wedged; a rotating part is tried along the six axes;
//   - a panel part that is not seated moves along its port's direction into its wall;
//   - a screwdriver blocked by a part: that part goes after the screw's part in the order, or
//     moves out of the driver's way (across the screw axis);
//   - a screwdriver blocked by the part's own mount: its mount directions change;
//   - a screwdriver that hits a wall: the part slides across the screw axis (both ways of each
//     axis) by the penetration plus the clearance, or turns (another allowed rotation);
//   - a screwdriver that cannot reach out: the part turns.
// Locks are applied to every candidate. The caller judges them (spec first, then maker-ready).
#pragma once

#include "core/analysis/maker_ready.h"
#include "core/base/rng.h"
#include "core/model/design.h"
#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

struct MakerMoveOptions {
  size_t maxCandidates = 12; // per call, the first problems first
  double moveSlack = 0.0;    // mm short of the contact a push stops (0: touching; the spec's
                             // 0.05 mm tolerance and immobilization's 0.1 mm contact gap allow it)
  double clearance = 0.5;    // mm a part moved out of a screwdriver's way clears it by
};

struct MakerCandidate {
  DesignState state;
  std::string what; // "push battery along (0, 0, 1) by 3.20 mm", for the log
};

std::vector<MakerCandidate> makerFixCandidates(const Device& device, const DesignState& state,
                                               const Design& design, const MakerReadyReport& report, Rng& rng,
                                               const MakerMoveOptions& opt = {});

// The search's score of a spec-valid design: loose parts plus tool access problems (0: maker-ready).
int makerProblemCount(const MakerReadyReport& report);

} // namespace mw
