// The enclosure (seed paper eq. 5): a convex polytope with solid walls of a thickness and
// removable lid faces, made concave by optional keep-outs (spec "Keep-outs"). Derived data (planes,
// walls, inner volume, keep-out walls) is computed once by build().
#pragma once

#include "core/base/result.h"
#include "core/geometry/convex_hull.h"
#include "core/geometry/polytope.h"

#include <string>
#include <vector>

namespace mw {

struct EnclosureFace {
  Vec3 normal;   // outward unit normal
  double offset; // normal . x <= offset inside the hull
  bool isLid = false;
};

// A solid (printed, non-lid) wall: a hull face's slab, or a keep-out's wall K+.
struct Wall {
  int face = -1;    // index into faces(); -1 for a keep-out wall
  int keepout = -1; // index into keepouts() for a keep-out wall K+; -1 for a hull face's wall
  Polytope solid;   // the part of the hull within wallThickness of the face plane, or K+
};

// The thinnest keep-out accepted (mm across, along each of its face normals). Thinner ones are bad
// input: on hulls whose points lie within about 1e-3 mm of a plane, ../shared/tools/verify_design.py's
// feature detection (tolerances 1e-7, normals rounded to 6 digits) can drop edges and then
// under-estimate a distance to K by tenths of a millimetre, i.e. report a mount piece entering K
// that does not (docs/benchmarks.md, session 17, "near-flat hulls"). 0.05 mm is the spec's
// penetration tolerance: no printed notch or slot is that thin, and K+ is 2 walls thicker anyway.
inline constexpr double kMinKeepoutWidth = 0.05;

// A keep-out: a convex region K of the hull that is outside the device (the notch of an L, a wheel
// well). Its wall K+ (K's face planes moved outward by the wall thickness) is printed and is a solid
// wall like the hull's (spec rules 2, 4, 5); rule 6's reach ends where a ray enters K.
struct Keepout {
  std::vector<Vec3> points; // as given
  ConvexHull hull;          // K: planes and volume
  Polytope solid;           // K
  Polytope wall;            // K+ (whole; only its part inside the hull is printed)
  double innerShare = 0.0;  // volume of K+ within the inner volume (the checker's fill ratio)
};

class Enclosure {
public:
  // Fails with a message naming the field: too few or non-finite points, a flat hull, a
  // non-positive wall thickness, a thickness that leaves no inner volume, a lid normal that
  // matches no face (within 2.6 degrees, as the checker), or no solid wall at all; a keep-out with
  // fewer than 4 or non-finite points, a flat one or one thinner than kMinKeepoutWidth, or one that
  // does not cut into the hull.
  static Result<Enclosure> build(std::vector<Vec3> hullPoints, double wallThickness,
                                 std::vector<Vec3> lidNormals, std::vector<std::vector<Vec3>> keepouts = {});

  const std::vector<Vec3>& hullPoints() const { return points_; } // as given
  const std::vector<Vec3>& lidNormals() const { return lids_; }   // as given
  double wallThickness() const { return thickness_; }

  const ConvexHull& hull() const { return hull_; }
  const Polytope& hullPolytope() const { return hullPoly_; }
  const std::vector<EnclosureFace>& faces() const { return faces_; }
  // Every solid wall: the hull's non-lid faces (face order), then each keep-out's wall K+.
  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<Keepout>& keepouts() const { return keepouts_; }
  const ConvexHull& inner() const { return inner_; } // the inner volume
  // Plane k of the inner volume: faces()[k].normal . x <= innerOffset(k).
  double innerOffset(size_t k) const { return faces_[k].offset - thickness_; }
  Aabb bounds() const { return hullPoly_.bounds; }
  double diameter() const { return bounds().size().norm(); }
  double innerVolume() const { return inner_.volume; }
  // The inner volume less each keep-out wall's share of it (the checker's fill-ratio denominator).
  double usableVolume() const;

  // Spec rule 6 (reach): the distance from c along the unit direction u to the outside of the
  // device, where the ray leaves the hull or enters a keep-out K, whichever comes first; 0 when c
  // is already outside the hull. Exactly verify_design.py's exit_distance.
  double exitDistance(const Vec3& c, const Vec3& u) const;

  // The lid the heuristic order measures depth from: the largest lid face (lowest index on ties).
  int mainLid() const { return mainLid_; }
  std::vector<int> lidFaces() const;
  // Largest excess of p over the inner planes (<= 0 inside the inner volume).
  double innerExcess(const Vec3& p) const;

private:
  static Result<Keepout> buildKeepout(const Enclosure& e, std::vector<Vec3> points, const std::string& where);

  std::vector<Vec3> points_, lids_;
  double thickness_ = 0.0;
  ConvexHull hull_;
  Polytope hullPoly_;
  std::vector<EnclosureFace> faces_;
  std::vector<Wall> walls_;
  std::vector<Keepout> keepouts_;
  ConvexHull inner_;
  int mainLid_ = -1;
};

} // namespace mw
