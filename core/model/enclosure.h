// The enclosure (seed paper eq. 5): a convex polytope with solid walls of a thickness and
// removable lid faces. Derived data (planes, walls, inner volume) is computed once by build().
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

struct Wall {
  int face = -1;  // index into faces()
  Polytope solid; // the part of the hull within wallThickness of the face plane
};

class Enclosure {
public:
  // Fails with a message naming the field: too few or non-finite points, a flat hull, a
  // non-positive wall thickness, a thickness that leaves no inner volume, a lid normal that
  // matches no face (within 2.6 degrees, as the checker), or no solid wall at all.
  static Result<Enclosure> build(std::vector<Vec3> hullPoints, double wallThickness,
                                 std::vector<Vec3> lidNormals);

  const std::vector<Vec3>& hullPoints() const { return points_; } // as given
  const std::vector<Vec3>& lidNormals() const { return lids_; }   // as given
  double wallThickness() const { return thickness_; }

  const ConvexHull& hull() const { return hull_; }
  const Polytope& hullPolytope() const { return hullPoly_; }
  const std::vector<EnclosureFace>& faces() const { return faces_; }
  const std::vector<Wall>& walls() const { return walls_; } // solid faces only
  const ConvexHull& inner() const { return inner_; }        // the inner volume
  // Plane k of the inner volume: faces()[k].normal . x <= innerOffset(k).
  double innerOffset(size_t k) const { return faces_[k].offset - thickness_; }
  Aabb bounds() const { return hullPoly_.bounds; }
  double diameter() const { return bounds().size().norm(); }
  double innerVolume() const { return inner_.volume; }

  // The lid the heuristic order measures depth from: the largest lid face (lowest index on ties).
  int mainLid() const { return mainLid_; }
  std::vector<int> lidFaces() const;
  // Largest excess of p over the inner planes (<= 0 inside the inner volume).
  double innerExcess(const Vec3& p) const;

private:
  std::vector<Vec3> points_, lids_;
  double thickness_ = 0.0;
  ConvexHull hull_;
  Polytope hullPoly_;
  std::vector<EnclosureFace> faces_;
  std::vector<Wall> walls_;
  ConvexHull inner_;
  int mainLid_ = -1;
};

} // namespace mw
