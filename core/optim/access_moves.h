// Proposals for access ports and keep-outs (spec rule 6, keep-outs), used by the optimizer's moves
// and its initial placements:
//   - a targeted turn: a rotation whose world access direction is the outward normal of an enclosure
//     face (a wall or a lid) or points into a keep-out, with the part moved so that the port's face
//     sits within its reach of that surface while its body stays in the inner volume;
//   - a test that a pose keeps the body and screws out of every keep-out wall K+, so that position
//     sampling spends no proposals there.
#pragma once

#include "core/base/rng.h"
#include "core/model/design.h"
#include "core/model/device.h"

namespace mw {

struct AccessMoveOptions {
  double alignment = 0.7;       // a face counts when the access direction is within ~45 deg of its normal
  double lateralResample = 0.5; // probability of a new spot along the chosen surface (else: keep it)
};

// Turns component c (state `cs`) so that one of its access ports faces a surface, and moves it there.
// False when c has no access port, its rotation is locked to one that faces nothing, or every axis the
// move needs is locked. Deterministic in `rng`.
bool proposeAccessPose(const Device& device, int c, ComponentState& cs, Rng& rng, const Aabb& innerBox,
                       const AccessMoveOptions& opt = {});

// True when component c at `cs`'s pose has a body box or a screw inside a keep-out wall K+.
bool entersKeepoutWall(const Device& device, int c, const ComponentState& cs);

} // namespace mw
