// Immobilization once the lids are closed: can any part move? The kinematic test of the thesis
// (§3.3-3.5): each part gets an infinitesimal twist v_i = (t_i, w_i); at every contact point c
// between bodies A and B with normal n (from A into B) non-penetration requires
//     n . (v_B(c) - v_A(c)) >= 0,   v(c) = t + w x (c - o)            (eq. 3.7-3.9)
// The enclosure (walls and closed lids: the planes of the inner volume) and the mounts (printed
// onto the walls) are fixed. A fastener whose tip lies in its component's mount binds the part
// to it: head and tip move with the mount (bilateral), and a tightened screw also clamps the
// rotation about its axis (option). A part is immobilized when every twist satisfying all
// constraints gives it zero motion. The linear programs run on Clp (core/base/lp_solver.h):
//  1. the thesis's global test (eq. 3.19): maximize the total separation sum t_k, 0 <= t_k <= 1,
//     B v >= t; zero, with [B; E] of full column rank (its rank test for motions tangent to every
//     contact), means nothing moves at all;
//  2. otherwise, for each part not yet known to move, maximize each of the 12 signed components of
//     its twist over the constraint cone (|v| <= 1); every part moved by a solution is movable.
// Parts fixed by their screws alone (one clamped screw, or two on different lines) skip step 2.
//
// Contacts are sampled as in thesis §3.1 for planar contacts: the vertices of each contact
// polygon (face against face, clipped), edge and vertex contacts as their end points.
#pragma once

#include "core/model/design.h"
#include "core/model/device.h"

#include <string>
#include <vector>

namespace mw {

class CancelToken; // core/optim/cancel_token.h

struct ContactSample {
  int a = -1, b = -1; // bodies: component index, or -1 for the fixed enclosure / mounts
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::Zero(); // unit, from a into b
  std::string what;           // "floor/wall 3", "lid 0", "mount of battery", "cell"
};

struct ImmobilizationOptions {
  double contactTolerance = 0.1; // gap (mm) up to which two surfaces count as touching
  bool fastenersBind = true;     // false: judge the parts as if unscrewed (what would rattle)
  bool screwClampsRotation = true;
  bool holdingsBind = true;   // a seated panel part and a part in a sound clip are fixed (component.h)
  double tipTolerance = 0.05; // a fastener tip this close to its mount counts as in it
  // A per-part program's optimum above this (LP units: twists are scaled to |v| <= 1) is a motion;
  // well above the solver's 1e-7 feasibility tolerance. The global separation test and the marking
  // of other parts moved by a solution use 100 times this.
  double motionEpsilon = 1e-5;
  const CancelToken* cancel = nullptr; // checked between the linear programs; none: never cancelled
};

struct PartMobility {
  int component = -1;
  bool movable = false; // some motion of the closed assembly moves it (it rattles)
  bool canDrop = false; // ... with a downward (-z, gravity) translation
  int contacts = 0;     // contact samples on it
  int bindingFasteners = 0;
  std::string heldBy;              // a holding that fixes it: "its panel nut in face 3", "its printed clip"
  Vec3 translation = Vec3::Zero(); // one free motion: velocity of the part's centre (mm per unit)
  Vec3 rotation = Vec3::Zero();    // and its angular velocity (rad per unit)
  std::string description;         // "free to translate along (0, 0, 1)", "held"
};

struct ImmobilizationReport {
  bool available = false; // an LP backend was built in
  std::string backend;
  std::string message;             // why the test did not run, when it did not
  std::vector<PartMobility> parts; // by component (placed ones)
  std::vector<ContactSample> contacts;
  int variables = 0, constraints = 0, lpSolves = 0;
  bool cancelled = false; // stopped by the token: `parts` is incomplete, do not use it
  double seconds = 0.0;
  bool immobilized() const;
  std::vector<int> movableParts() const;
};

// Contact samples between every two touching bodies of the final layout (lids closed).
std::vector<ContactSample> sampleContacts(const Device& device, const Design& design, double tolerance = 0.1);

ImmobilizationReport analyzeImmobilization(const Device& device, const Design& design,
                                           const ImmobilizationOptions& opt = {});

} // namespace mw
