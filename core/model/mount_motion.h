// How a component's printed mount moves with the component's position (issue 13: the analytic
// gradient of the own-mount terms). Between switches of the mount builder's discrete choices (which
// direction and wall a pillar takes, which bite into the wall fits, whether the wall reach or the
// part's own extent bounds a pillar's far end), every piece is a box [lo, hi] in an orthonormal
// frame (the screw's or the cradle's), and each of its six coordinates is an affine function of the
// position x: the coordinates the part's own geometry sets (tip, footprint, the start at the part's
// face or beyond a corridor) translate with x; the far end on the wall moves by
// a - n / (n . a) per unit of x (a: the frame axis it grows along, n: the wall's normal), which is
// zero on a wall square to the pillar (its top moves with the part, its bottom stays on the floor).
#pragma once

#include "core/model/mount_builder.h"

#include <vector>

namespace mw {

struct PieceMotion {
  Vec3 axis[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()}; // the piece's frame
  Vec3 dlo[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // d lo_j / d x
  Vec3 dhi[3] = {Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // d hi_j / d x
  int attempt = 0;    // which bite into the wall extendToWall kept (0..3): a discrete choice
  int reachAxis = -1; // frame axis whose far end sits on the wall, -1 when none does
  bool kink = false;  // the build sat at a tie of a discrete choice: one-sided motion

  // d h(m) / d x, h(m) = max over the piece of m . p (its support function along m).
  Vec3 supportGradient(const Vec3& m) const {
    Vec3 g = Vec3::Zero();
    for (int j = 0; j < 3; ++j) {
      const double s = m.dot(axis[j]);
      g += s * (s > 0 ? dhi[j] : dlo[j]);
    }
    return g;
  }
};

// buildMount (the same pieces, in the same order) and each piece's motion. For the gradient; the
// optimizer's placements call the plain buildMount.
void buildMountWithMotion(const Device& device, int component, const Vec3& position, int rotation,
                          const std::vector<uint8_t>& choices, const MountOptions& opt, ComponentMount& out,
                          std::vector<PieceMotion>& motion);

} // namespace mw
