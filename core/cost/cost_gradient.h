// The analytic gradient of J (issue 13) with respect to the continuous variables of a design
// state: each component's position and its approach angles alpha, beta (through the path points).
//
// Each term is o(delta) of a signed distance or a slack, so dJ/dv = sum of o'(delta) d(delta)/dv.
// d(delta) comes from the separating axis and the support features of the pair
// (signedDistanceWitness, Danskin's theorem): a shape's translation t changes delta by -+ normal . t,
// a swept box's or corridor's segment end by the same when that end supports it. How each shape
// moves with the variables (ShapeRole) closes the chain rule:
//   - body boxes, screws and screw sweeps translate with the position;
//   - the sweeps of path segment g are box (+) [P_g, P_g+1]; the path points' Jacobians are those of
//     buildPath (the start point backs off along u(alpha, beta) until it clears the hull);
//   - an access corridor's near end translates with the position, its far end also moves with the
//     exit distance along its direction; the rule-6 reach slack moves with the exit distance, whose
//     gradient is that of the face or keep-out plane the ray leaves or enters by (piecewise linear);
//   - a component's own mount pieces deform with its position (mount_motion.h): each is a box in its
//     screw's or cradle's frame whose coordinates translate with the position except the far end on
//     the wall, which slides along the wall; d delta = -d h(-n) of the piece's support function
//     (Danskin again). One extra mount build per component whose mount is in some term.
// ownMountDifferences / exitDifferences restore the central differences these replaced (session 12).
// Where J is not C^1 the result is one subgradient: at a tie of separating axes or of the path's
// supporting box / hull vertex, where a core passes through another (witness.smooth false), where
// the start point's back-off changes between zero and positive, where the mount builder switches a
// discrete choice (a pillar's direction or wall, its bite into the wall, its far end between the
// wall and the part's own extent; only ties are seen, PieceMotion::kink), at a tie of the exit
// distance's nearest face or plane, and where an overlap ends exactly at the margin of the contact
// terms (C^1 there, fine).
// GradientReport::nonSmooth names the components where the code saw such a tie.
#pragma once

#include "core/cost/cost_model.h"

#include <Eigen/Core>
#include <vector>

namespace mw {

// One continuous variable of a design state.
struct StateVar {
  int comp = 0;
  int which = 0; // 0..2 position axis (mm), 3 alpha, 4 beta (radians)
};

struct GradientOptions {
  bool ownMountDifferences = false; // own-mount terms by central differences in the position (the
                                    // session-12 baseline) instead of the pieces' motion
  bool exitDifferences = false;     // exit distance by central differences instead of its face
  double mountStep = 1e-4; // mm: central-difference step of the own-mount terms (ownMountDifferences)
  double exitStep = 1e-6;  // mm: central-difference step of the exit distance (exitDifferences)
  double mountNear = 0.1;  // mm beyond the margin within which a mount pair is differentiated
                           // (ownMountDifferences)
};

struct GradientReport {
  std::vector<int> nonSmooth;   // components where a tie made the gradient a subgradient
  uint64_t witnesses = 0;       // shape pairs differentiated analytically
  uint64_t mountPlacements = 0; // component placements spent on own-mount differences
  uint64_t mountBuilds = 0;     // mount builds for the pieces' motion (one per component at most)
};

// dJ/dv for each of `vars` (per mm and per radian), J the cached total of `cache` at `state`
// (the state the cache was last updated to). Components of `vars` must be active.
Eigen::VectorXd costGradient(const CostCache& cache, const DesignState& state,
                             const std::vector<StateVar>& vars, const GradientOptions& opt = {},
                             GradientReport* report = nullptr);

// dJ/dv by central differences of the component terms (2 evaluations of them per variable): the
// reference the analytic gradient is tested against, and the baseline of bench/gradient_bench.
Eigen::VectorXd numericCostGradient(const CostCache& cache, const DesignState& state,
                                    const std::vector<StateVar>& vars, double positionStep = 1e-3,
                                    double angleStep = 1e-5);

} // namespace mw
