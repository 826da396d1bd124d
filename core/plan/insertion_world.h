// The fixed layout of a design seen as obstacles for straight insertions: every component in its
// final pose (boxes and fastener capsules), every mount piece (mounts exist from the start) and
// the solid walls. Sweeps a component's straight insertion (approach along a direction, then its
// slide) and its fasteners' insertions against them with the one blocking rule the checker uses
// (core/check/blocking_rule.h: walls include the keep-out walls K+), and says which parts block
// them. The planner and the insertion-direction map share it.
//
// A sweep's blockers are listed against *all* other parts; whether a blocker matters depends on
// which parts are present (inserted earlier), which the caller decides. This is the directional
// blocking graph of the thesis (§3.5.2) for finite translations: component A has an edge to B
// for direction u when A's insertion sweep along u meets B in its final pose.
#pragma once

#include "core/check/blocking_rule.h"
#include "core/model/design.h"
#include "core/model/device.h"
#include "core/model/placed_geometry.h"

#include <optional>
#include <string>
#include <vector>

namespace mw {

// What a sweep meets. `wall` and `mountOwner` are fixed obstacles (they are there whatever the
// order); `parts` are the components whose final boxes or fasteners it meets (sorted, unique).
struct SweepHits {
  bool wall = false;
  int wallFace = -1;     // enclosure face of the first wall hit (-1 for a keep-out wall)
  int wallIndex = -1;    // index into Enclosure::walls() of the first wall hit
  int mountOwner = -1;   // owner of the first mount piece hit (-1: none)
  bool ownScrew = false; // a fastener sweep meets an earlier fastener of the same component
  std::vector<int> parts;

  bool fixedBlocked() const { return wall || mountOwner >= 0 || ownScrew; }
  // Free when no fixed obstacle is met and no blocker is present.
  bool freeGiven(const std::vector<char>& present) const {
    if (fixedBlocked()) return false;
    for (int b : parts)
      if (present[size_t(b)]) return false;
    return true;
  }
  std::vector<int> presentBlockers(const std::vector<char>& present) const {
    std::vector<int> r;
    for (int b : parts)
      if (present[size_t(b)]) r.push_back(b);
    return r;
  }
  void merge(const SweepHits& o);
};

struct InsertionWorldOptions {
  // Penetration still counted as touching. Below the spec's 0.05 mm so that what the planner
  // accepts is accepted by the checkers with room for rounding.
  double tolerance = 0.02;
  PathOptions path;
};

class InsertionWorld {
public:
  // `layout` must place every component once with an axis rotation (see validateLayout).
  InsertionWorld(const Device& device, const Design& layout, const InsertionWorldOptions& opt = {});
  InsertionWorld(const InsertionWorld&) = delete; // shapes point into its own storage
  InsertionWorld& operator=(const InsertionWorld&) = delete;

  // Empty when the design can serve as a fixed layout; otherwise the reason (names the part).
  static std::string validateLayout(const Device& device, const Design& layout);

  const Device& device() const { return dev_; }
  int size() const { return int(parts_.size()); }
  const PlacedComponent& part(int c) const { return parts_[size_t(c)]; }
  const Design& layout() const { return layout_; }
  double tolerance() const { return tol_; }

  // The world vector of the component's slide (zero without one).
  Vec3 slideVector(int c) const;
  // The straight path for insertion direction u (travel direction): start outside the hull,
  // approach along u, then the slide. As buildPath.
  std::vector<Vec3> path(int c, const Vec3& u) const;

  // The approach segment along u (fixed obstacles first: `complete` = false stops at the first
  // wall or mount hit without listing parts).
  SweepHits approach(int c, const Vec3& u, bool complete = false) const;
  // The slide segment (direction independent; empty hits without a slide).
  SweepHits slide(int c) const;
  // All the component's fastener insertions (direction independent).
  SweepHits fasteners(int c) const;
  // Per fastener (for messages).
  SweepHits fastener(int c, size_t k) const;

  // The approach direction of the component's path in `design` (the last segment before the
  // slide), or zero when the path has none.
  static Vec3 approachOf(const Device& device, const Placement& p);

  const ObstacleSet& obstacles() const { return *world_; }
  const std::vector<Obstacle>& wallObstacles() const { return world_->walls(); }
  const std::vector<Obstacle>& mountObstacles() const { return world_->mounts(); }
  const std::vector<Obstacle>& partObstacles(int c) const {
    return world_->parts(c);
  } // boxes, then fasteners

private:
  SweepHits sweepSegment(int c, const Vec3& from, const Vec3& delta, bool last, bool complete) const;

  const Device& dev_;
  Design layout_;
  double tol_;
  PathOptions pathOpt_;
  std::vector<PlacedComponent> parts_;
  std::optional<ObstacleSet> world_; // built once parts_ is final (it points into it)
};

// One candidate insertion direction and where it comes from ("lid 0", "cone of lid 0", "+x", ...).
struct CandidateDirection {
  Vec3 u;
  std::string label;
};

struct CandidateOptions {
  bool lidNormals = true;       // straight in through each lid: -n
  bool cubeDirections = true;   // the 26 directions of the cube: +-x, +-y, +-z, face and body diagonals
  double coneHalfAngleDeg = 60; // sampled directions within this angle of each lid's -n
  double coneStepDeg = 5;       // ring spacing and azimuth spacing on the sphere
};

// Deterministic, unit, without duplicates; lid normals first, then cone samples by increasing
// angle from the nearest lid (main lid first on ties), then the cube directions.
std::vector<CandidateDirection> candidateDirections(const Device& device, const CandidateOptions& opt = {});

// "(0.000, 0.000, -1.000)"
std::string formatDirection(const Vec3& u);

// How well u points in through a lid: the largest u . (inward lid normal); without lids, the
// alignment with straight down. Plans try directions in decreasing order of it.
double lidAlignment(const Enclosure& enc, const Vec3& u);

} // namespace mw
