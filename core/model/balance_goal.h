// The balance goal of a device (the seed paper's future work: "a desired center of mass for
// Clumsy"): where the design's centre of mass should be, per-axis weights, and the goal's weight
// against the clearance cost J. An extension key of the device file ("balance"); the shared
// checker ignores it. docs/balance.md describes the format and the refiner that uses it.
#pragma once

#include "core/base/math.h"

namespace mw {

struct BalanceGoal {
  Vec3 target = Vec3::Zero(); // world, mm
  // Per-axis weights, each >= 0 and not all zero: [1, 1, 2] counts height twice, [0, 0, 1] asks only
  // for a low centre of mass.
  Vec3 axes = Vec3::Ones();
  // Units of J per mm^2 of weighted squared distance: the refiner minimises weight * d^2 + J, so a
  // larger weight gives up more clearance (J's margin band) for balance. It never trades validity.
  double weight = 1.0;

  // The weighted distance d = sqrt(sum_i axes_i (c_i - target_i)^2), in mm.
  double distance(const Vec3& center) const {
    return std::sqrt((axes.array() * (center - target).array().square()).sum());
  }
};

} // namespace mw
